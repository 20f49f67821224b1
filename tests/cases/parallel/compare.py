#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Compare two particles files (and optionally two cell fields) of a serial
# and a parallel run: same ids exactly, largest position and velocity
# differences, and the field's largest difference.
#   compare.py serialCase parallelCase time [--field porosity]
#              [--position-tol m] [--field-tol x]
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402


def read_particles(path):
    try:
        return slurryfoam.read_particles(path)
    except (OSError, ValueError) as e:
        raise SystemExit("%s: %s" % (path, e))


def particles(path):
    """{id: (position, velocity)} of a particles file"""
    p = read_particles(path)
    return {int(i): (tuple(x), tuple(v)) for i, x, v in zip(p["id"], p["position"], p["velocity"])}


def field(path):
    """internalField of a volScalarField file as a list (one value if uniform)"""
    value = slurryfoam.read_entry(path, "internalField", None)
    if value is None:
        return None
    kind, _, rest = value.partition(" ")
    if kind == "uniform":
        return [float(rest)]
    return [float(x) for x in slurryfoam.parse_list(rest)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("serial")
    ap.add_argument("parallel")
    ap.add_argument("time")
    ap.add_argument("--field", action="append", default=[])
    ap.add_argument("--position-tol", type=float, default=None)
    ap.add_argument("--field-tol", type=float, default=None,
                    help="largest difference relative to the field's largest magnitude")
    ap.add_argument("--straddle", type=float, default=None,
                    help="x of the processor boundary: count the particles across it")
    a = ap.parse_args()
    s = particles("%s/%s/particles" % (a.serial, a.time))
    p = particles("%s/%s/particles" % (a.parallel, a.time))
    ok = sorted(s) == sorted(p)
    dx = dv = 0.0
    if ok:
        for k in s:
            dx = max(dx, max(abs(x - y) for x, y in zip(s[k][0], p[k][0])))
            dv = max(dv, max(abs(x - y) for x, y in zip(s[k][1], p[k][1])))
    print("t = %s: %d particles serial, %d parallel, same ids: %s; largest position difference"
          " %.3g m, velocity difference %.3g m/s" % (a.time, len(s), len(p), ok, dx, dv))
    if a.position_tol is not None and not (ok and dx <= a.position_tol):
        print("FAILED: position tolerance %g m" % a.position_tol)
        ok = False
    if a.straddle is not None:
        serial = read_particles("%s/%s/particles" % (a.serial, a.time))
        n = sum(1 for i, ri in zip(serial["id"], serial["radius"]) if abs(s[int(i)][0][0] - a.straddle) < ri)
        print("t = %s: %d particles straddle the processor boundary x = %g" % (a.time, n, a.straddle))
    for name in a.field:
        fs = field("%s/%s/%s" % (a.serial, a.time, name))
        fp = field("%s/%s/%s" % (a.parallel, a.time, name))
        if fs is None or fp is None or len(fs) != len(fp):
            print("FAILED: field %s missing or of different size" % name)
            ok = False
            continue
        d = max(abs(x - y) for x, y in zip(fs, fp))
        scale = max(abs(x) for x in fs) or 1.0
        print("t = %s: field %s, %d cells, largest difference %.3g, relative to its largest"
              " value %.3g: %.3g" % (a.time, name, len(fs), d, scale, d/scale))
        if a.field_tol is not None and d > a.field_tol*scale:
            print("FAILED: field tolerance %g" % a.field_tol)
            ok = False
    sys.exit(0 if ok else 1)


main()
