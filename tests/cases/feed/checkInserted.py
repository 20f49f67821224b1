#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# No grain new in a step overlaps another grain or a wall of the channel
# (walls at y = 0 and y = W), read from the particles files of every time
# directory of a case written at every step:
#   checkInserted.py caseDir W [--plant]
# A grain is new at a time when its id is not in the previous time's file;
# the grains fed in a step are written where they were placed (the feed
# runs after the DEM substeps, the file is written after it). Tolerance:
# 1e-12 of the radii sum (round-off of the 17-digit positions).
# --plant moves the last new grain onto the centre of another grain first:
# the check must then fail (the checker catches what it is meant to).
import math
import os
import re
import sys


def read_list(text, key):
    """The numbers of list entry key: N(...), N{v} or List<T> N(...)."""
    m = re.search(r"^%s\s+(?:List<\w+>\s*)?(\d+)\s*([({])" % key, text, re.M)
    if not m:
        sys.exit("no list %s" % key)
    n, i = int(m.group(1)), m.end()
    if m.group(2) == "{":
        j = text.index("}", i)
        return n, [float(w) for w in re.findall(r"[-+0-9.eE]+", text[i:j])] * n
    depth = 1
    while depth:
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        i += 1
    return n, [float(w) for w in re.findall(r"[-+0-9.eE]+", text[m.end():i - 1])]


def grains(path):
    text = open(path).read()
    n, ids = read_list(text, "id")
    _, pos = read_list(text, "position")
    _, rad = read_list(text, "radius")
    if not (len(ids) == n and len(pos) == 3 * n and len(rad) == n):
        sys.exit("%s: list sizes do not match nParticles" % path)
    return {int(ids[k]): (pos[3 * k], pos[3 * k + 1], rad[k]) for k in range(n)}


def main():
    case, W = sys.argv[1], float(sys.argv[2])
    plant = "--plant" in sys.argv
    times = sorted((float(t), t) for t in os.listdir(case)
                   if re.fullmatch(r"[0-9.eE+-]+", t) and os.path.isfile(os.path.join(case, t, "particles")))
    previous, checked, new_total, worst, bad = None, 0, 0, math.inf, []
    frames = [(name, grains(os.path.join(case, name, "particles"))) for _, name in times]
    if plant:
        for k in range(len(frames) - 1, 0, -1):
            g = frames[k][1]
            new = [i for i in g if i not in frames[k - 1][1]]
            if new and len(g) > 1:
                x, y, _ = g[next(i for i in g if i != new[-1])]
                g[new[-1]] = (x, y, g[new[-1]][2])
                break
    for name, g in frames:
        if previous is not None:
            for i in (i for i in g if i not in previous):
                new_total += 1
                xi, yi, ri = g[i]
                gap = min(yi - ri, W - yi - ri) / ri
                for j, (xj, yj, rj) in g.items():
                    if j != i:
                        gap = min(gap, (math.hypot(xi - xj, yi - yj) - ri - rj) / (ri + rj))
                worst = min(worst, gap)
                if gap < -1e-12:
                    bad.append("t %s: grain %d overlaps by %.3g of the radii sum" % (name, i, -gap))
        checked += 1
        previous = g
    print("%d times, %d grains new in a step; smallest gap of a new grain to a grain or wall %.3g"
          " (relative); %d overlaps" % (checked, new_total, worst, len(bad)))
    for line in bad[:5]:
        print("  " + line)
    return 0 if new_total > 0 and not bad else 1


if __name__ == "__main__":
    sys.exit(main())
