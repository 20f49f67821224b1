# SPDX-License-Identifier: GPL-3.0-or-later
"""Chart of the stable region from tests/benchmarks/stability/run.

    python3 stability.py stability.csv stability.png

One panel per drag coupling and pressure coupling (a CSV without the
pressure column is the explicit pressure force): fluid step (log) against the seeded
concentration, each run marked by its outcome, with the explicit
coupling's linear limit deltaT = 2 tau_m at the start (grains at rest, the
seeded concentration; deltaT / (first step's deltaT/(2 tau_m)) of the
explicit runs), and at the densest packing the runs reached (deltaT over
the largest deltaT/(2 tau_m) of a run, smallest over the stable runs). Prints, per
concentration and coupling, the largest stable and the smallest unstable
fluid step.
"""
import csv
import sys
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    r.setdefault("pressure", "explicit")
out = sys.argv[2]
panels = [(c, p) for p in ("explicit", "implicit") for c in ("explicit", "semiImplicit")
          if any(r["coupling"] == c and r["pressure"] == p for r in rows)]
styles = {
    "stable": dict(marker="o", color="tab:green", label="stable (ran to the end, finite)"),
    "diverged": dict(marker="x", color="tab:red", label="diverged: stopped by the explicit-drag check"),
    "continuity": dict(marker="v", color="tab:purple",
                       label="stopped: continuity error above maxContinuityError"),
    "stopped": dict(marker="^", color="tab:orange", label="stopped by another check"),
    "nonFinite": dict(marker="s", color="black", label="NaN/Inf (a defect)"),
}

# The explicit limit at the start, per concentration
limit = defaultdict(list)
for r in rows:
    if r["coupling"] == "explicit" and r["firstRatio"]:
        limit[float(r["cv"])].append(float(r["deltaT"])/float(r["firstRatio"]))
limitCv = sorted(limit)
limitDt = [sorted(limit[c])[len(limit[c])//2] for c in limitCv]
# ... and at the densest state the runs reached (grains settle across the
# channel): the smallest deltaT / (largest deltaT/(2 tau_m)) of a run that
# stayed stable (a diverging run's slip inflates K, and the ratio, itself)
dense = defaultdict(list)
for r in rows:
    if r["coupling"] == "explicit" and r["largestRatio"] and r["outcome"] == "stable":
        dense[float(r["cv"])].append(float(r["deltaT"])/float(r["largestRatio"]))
denseCv = sorted(dense)
denseDt = [min(dense[c]) for c in denseCv]

nRows = (len(panels) + 1)//2
fig, axesGrid = plt.subplots(nRows, 2, figsize=(10, 0.8 + 4.0*nRows), sharey=True, squeeze=False)
axes = [a for row in axesGrid for a in row]
for ax in axes[len(panels):]:
    ax.set_visible(False)
for ax, (coupling, pressure) in zip(axes, panels):
    seen = set()
    for r in rows:
        if r["coupling"] != coupling or r["pressure"] != pressure:
            continue
        s = styles[r["outcome"]]
        lab = s["label"] if r["outcome"] not in seen else None
        seen.add(r["outcome"])
        ax.scatter(float(r["cv"]), float(r["deltaT"]), marker=s["marker"], color=s["color"],
                   s=45, label=lab)
    if limitCv:
        ax.plot(limitCv, limitDt, "k--", lw=1,
                label="explicit limit 2 tau_m, seeded packing")
    if denseCv:
        ax.plot(denseCv, denseDt, "k:", lw=1.2,
                label="explicit limit 2 tau_m, densest packing reached")
    ax.set_yscale("log")
    ax.set_xlabel("seeded sand concentration cv")
    ax.set_title(f"dragCoupling {coupling}, pressureCoupling {pressure}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
for row in axesGrid:
    row[0].set_ylabel("fluid step deltaT [s]")
handles, labels = [], []
for ax in axes:
    for h, l in zip(*ax.get_legend_handles_labels()):
        if l not in labels:
            handles.append(h)
            labels.append(l)
fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8)
n = rows[0]["stepsAsked"] if rows else "?"
fig.suptitle(f"Stable region of the drag coupling: periodic 4 mm x 10 mm box, {n} fluid steps per run",
             fontsize=10)
fig.tight_layout(rect=(0, 0.1/nRows, 1, 1))
fig.savefig(out, dpi=120)

print(f"{'coupling':13s} {'pressure':9s} {'cv':>5s} {'largest stable dt':>18s} {'smallest unstable dt':>21s} "
      f"{'2 tau_m seeded':>15s} {'2 tau_m densest':>16s}")
for coupling, pressure in panels:
    for cv in sorted({float(r["cv"]) for r in rows}):
        sel = [r for r in rows if r["coupling"] == coupling and r["pressure"] == pressure
               and float(r["cv"]) == cv]
        ok = [float(r["deltaT"]) for r in sel if r["outcome"] == "stable"]
        bad = [float(r["deltaT"]) for r in sel if r["outcome"] != "stable"]
        lim = limitDt[limitCv.index(cv)] if cv in limitCv else float("nan")
        den = denseDt[denseCv.index(cv)] if cv in denseCv else float("nan")
        print(f"{coupling:13s} {pressure:9s} {cv:5.2f} {max(ok) if ok else float('nan'):18.3g} "
              f"{min(bad) if bad else float('nan'):21.3g} {lim:15.3g} {den:16.3g}")
print(f"wrote {out}")
