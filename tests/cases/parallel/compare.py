#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Compare two particles files (and optionally two cell fields) of a serial
# and a parallel run: same ids exactly, largest position and velocity
# differences, and the field's largest difference.
#   compare.py serialCase parallelCase time [--field porosity]
#              [--position-tol m] [--field-tol x]
import argparse
import re
import sys


def entry(path, key):
    """The list entry 'key' of an OpenFOAM dictionary file (ASCII), in any
    of its forms: N(...), List<T> N (...), N{uniform value}: a list of
    tuples."""
    text = open(path).read()
    m = re.search(r"^%s\s+(?:List<\w+>\s*)?(\d+)\s*([({])(.*?)[)}]\s*;\s*$" % re.escape(key),
                  text, re.S | re.M)
    if not m:
        raise SystemExit("%s: no list entry %s" % (path, key))
    n, bracket, body = int(m.group(1)), m.group(2), m.group(3)
    items = re.findall(r"\(([^()]*)\)", body) if "(" in body else body.split()
    values = [tuple(float(x) for x in t.split()) for t in items]
    return values*n if bracket == "{" else values


def particles(path):
    ids = [int(v[0]) for v in entry(path, "id")]
    pos = entry(path, "position")
    vel = entry(path, "velocity")
    if len(ids) != len(pos) or len(ids) != len(vel):
        raise SystemExit("%s: lists of different lengths" % path)
    return {i: (p, v) for i, p, v in zip(ids, pos, vel)}


def field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m:
        return [float(x) for x in m.group(2).split()]
    m = re.search(r"internalField\s+uniform\s+(\S+);", text)
    return None if not m else [float(m.group(1))]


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
        r = [float(v[0]) for v in entry("%s/%s/particles" % (a.serial, a.time), "radius")]
        r = r*len(s) if len(r) == 1 else r
        ids = [int(v[0]) for v in entry("%s/%s/particles" % (a.serial, a.time), "id")]
        n = sum(1 for i, ri in zip(ids, r) if abs(s[i][0][0] - a.straddle) < ri)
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
