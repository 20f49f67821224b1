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


def numbers(text):
    return [float(t) for t in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", text)]


def entry(path, key):
    """The list entry 'key' of an OpenFOAM dictionary file (ASCII)."""
    text = open(path).read()
    m = re.search(r"^%s\s+(.*?);\s*$" % re.escape(key), text, re.M | re.S)
    if not m:
        raise SystemExit("%s: no entry %s" % (path, key))
    return m.group(1)


def vectors(text):
    body = text[text.index("(") + 1:text.rindex(")")]
    v = numbers(body.replace("(", " ").replace(")", " "))
    return [tuple(v[i:i + 3]) for i in range(0, len(v), 3)]


def particles(path):
    ids = [int(x) for x in numbers(entry(path, "id"))[1:]]
    pos = vectors(entry(path, "position"))
    vel = vectors(entry(path, "velocity"))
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
    ap.add_argument("--field-tol", type=float, default=None)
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
    for name in a.field:
        fs = field("%s/%s/%s" % (a.serial, a.time, name))
        fp = field("%s/%s/%s" % (a.parallel, a.time, name))
        if fs is None or fp is None or len(fs) != len(fp):
            print("FAILED: field %s missing or of different size" % name)
            ok = False
            continue
        d = max(abs(x - y) for x, y in zip(fs, fp))
        print("t = %s: field %s, %d cells, largest difference %.3g (min %.6g)" % (a.time, name, len(fs), d, min(fs)))
        if a.field_tol is not None and d > a.field_tol:
            print("FAILED: field tolerance %g" % a.field_tol)
            ok = False
    sys.exit(0 if ok else 1)


main()
