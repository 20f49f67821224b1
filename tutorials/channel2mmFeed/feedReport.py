#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Report of a fed channel run (tutorials/channel2mmFeed/Allrun):
#   feedReport.py [caseDir]
# - the fed concentration: the volume of the grains fed (statistics/fed of
#   the last particles file x their volume, fixed diameter) over the mixture
#   volume in through the inlet since the feed's startTime (the inletFlow
#   function object's phi, integrated by the trapezoidal rule), and the
#   feed model's own figures (last "DEM feed" line of log.slurryDemFoam);
# - the sand front at each write time: the x below which 99 % of the grains
#   lie (robust to a stray grain ahead), with the count inside;
# - the counts: every "DEM counts" line balanced, and at the end
#   inside = at start + fed - left.
# When the front reached the outlet or stopped, the packs and clogs and the
# flow state are channelFlowState's (etc/tools/plotChannelFlow.py prints
# its summary).
# Exit code 1 when a count is not balanced or nothing was fed.
import glob
import math
import os
import re
import sys


def entry(text, key):
    """Value text of a top-level 'key value;' entry, or None."""
    m = re.search(r"^\s*%s\s+([^;]*);" % key, text, re.M)
    return m.group(1).strip() if m else None


def vectors(text, key):
    """The vectors of list entry key (any OpenFOAM list layout)."""
    m = re.search(r"^%s\s+(?:List<vector>\s*)?\d+\s*\(" % key, text, re.M)
    if not m:
        return []
    depth, i = 1, m.end()
    while depth:
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        i += 1
    nums = [float(w) for w in re.findall(r"[-+0-9.eE]+", text[m.end():i - 1])]
    return [nums[k:k + 3] for k in range(0, len(nums), 3)]


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    os.chdir(case)
    coupling = open("constant/couplingProperties").read()
    feed = coupling[coupling.index("feedCoeffs"):]
    cv = float(entry(feed, "concentration"))
    start = float(entry(feed, "startTime") or 0)
    d = float(re.search(r"diameter\s*\{[^}]*value\s+([-+0-9.eE]+)", feed).group(1))
    grain = math.pi / 6 * d ** 3

    times = sorted((float(t), t) for t in os.listdir(".")
                   if re.fullmatch(r"[0-9.eE+-]+", t) and os.path.isfile(os.path.join(t, "particles")))
    print("sand front (x below which 99 % of the grains lie), grains inside:")
    last = None
    for value, name in times:
        text = open(os.path.join(name, "particles")).read()
        x = sorted(p[0] for p in vectors(text, "position"))
        front = x[min(len(x) - 1, int(0.99 * len(x)))] if x else 0.0
        print("  t %-8g front %.4f m  grains %d" % (value, front, len(x)))
        last = text
    stats = last[last.index("statistics"):]
    fed, left = int(entry(stats, "fed")), int(entry(stats, "left"))
    inside = int(entry(last, "nParticles"))

    rows = []
    for path in glob.glob("postProcessing/inletFlow/*/surfaceFieldValue.dat"):
        for line in open(path):
            if line.strip() and not line.startswith("#"):
                t, q = line.split()[:2]
                rows.append((float(t), -float(q)))
    rows.sort()
    inflow = 0.0
    for (t0, q0), (t1, q1) in zip(rows, rows[1:]):
        if t1 > start:
            inflow += 0.5 * (q0 + q1) * (t1 - max(t0, start))

    log = open("log.slurryDemFoam").read()
    counts = re.findall(r"^DEM counts: inside (\d+), in (\d+), out (\d+) since the start \((\d+) then\): (\w+)", log, re.M)
    unbalanced = sum(1 for c in counts if c[4] != "balanced")
    start_count = int(counts[0][3]) if counts else inside
    feedLines = re.findall(r"^DEM feed: .*$", log, re.M)
    print("fed concentration: %d grains (%.4g m3) over the inflow %.4g m3 since t = %g s: cv %.4f"
          " (set %.4g, ramp included)" % (fed, fed * grain, inflow, start, fed * grain / inflow if inflow else 0, cv))
    if feedLines:
        print("feed model, last step: " + feedLines[-1][len("DEM feed: "):])
    ok = unbalanced == 0 and counts and inside == start_count + fed - left
    # one check a step, two with the implicit pressure force (after the
    # substeps and after its correction)
    print("counts: %d checks (one or two a step), %d unbalanced; at the end %d inside = %d at the start + %d fed - %d left: %s"
          % (len(counts), unbalanced, inside, start_count, fed, left, "exact" if ok else "NOT BALANCED"))
    return 0 if ok and fed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
