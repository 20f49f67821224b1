# SPDX-License-Identifier: GPL-3.0-or-later
"""Accuracy against cost from the runs of tests/benchmarks/pareto/run.

    python3 pareto.py raw.csv outDir

raw.csv has one row per (seed, axis, setting). Writes outDir/results.csv
(seed-averaged: axis, setting, cpuSecondsPerSimSecond, sandVelocity,
fluidVelocity, sandError, fluidError, plus the seed spread) and
outDir/pareto.png (error against cost, log-log, Pareto front marked), and
prints a summary: per axis the cheapest setting within 2 % of the reference
on both velocities, and whether that difference is resolved by the
seed-to-seed spread.
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402

raw, out = sys.argv[1], sys.argv[2]
work = sys.argv[3] if len(sys.argv) > 3 else os.path.dirname(os.path.abspath(raw))
rows = [r for r in csv.DictReader(open(raw)) if r["sandVelocity"] not in ("", "sandVelocity")]


def drift(r):
    """Relative change of the sand velocity across the averaging window of
    run r: mean of its last third against its first third. Large values mean
    the setting had not reached its own steady state: its error is then a
    lower bound."""
    case = os.path.join(work, f"seed{r['seed']}", f"{r['axis']}-{r['setting']}")
    if not os.path.isdir(case):
        case = os.path.join(work, f"seed{r['seed']}", "default-tutorial")
    # the sweep's own file (extend writes channelStats_<time>.dat beside it)
    path = slurryfoam.dat_path(case)
    s = slurryfoam.read_dat(path) if path else {}
    if not s or len(s["time"]) == 0:
        return float("nan")
    t = s["time"]
    sand = [float(v) for v in s["sand"][t >= t[-1] - float(avgTime) + 1e-9]]
    k = max(1, len(sand)//3)
    a = sum(sand[:k])/k
    b = sum(sand[-k:])/k
    return b/a - 1


avgTime = os.environ.get("PARETO_AVG_TIME", "0.6")
for r in rows:
    r["drift"] = drift(r)
axes = []
by = defaultdict(list)
for r in rows:
    if r["axis"] == "default":
        continue
    if r["axis"] not in axes:
        axes.append(r["axis"])
    by[(r["axis"], r["setting"])].append(r)

# Error of each seed against the same seed's reference (the runs share the
# seed's developed state), then the mean over seeds; spread = half the range
# of the seeds' velocities at one setting (two seeds: |a - b| / 2 relative)
ref = {}
for (axis, setting), rs in by.items():
    if rs[0]["reference"] == "1":
        ref[axis] = {r["seed"]: r for r in rs}

results = []
for (axis, setting), rs in by.items():
    n = len(rs)
    cost = sum(float(r["cpuSecondsPerSimSecond"]) for r in rs) / n
    sand = sum(float(r["sandVelocity"]) for r in rs) / n
    fluid = sum(float(r["fluidVelocity"]) for r in rs) / n
    se, fe = [], []
    for r in rs:
        rr = ref.get(axis, {}).get(r["seed"])
        if rr is None:
            continue
        se.append(abs(float(r["sandVelocity"]) / float(rr["sandVelocity"]) - 1))
        fe.append(abs(float(r["fluidVelocity"]) / float(rr["fluidVelocity"]) - 1))
    sv = [float(r["sandVelocity"]) for r in rs]
    fv = [float(r["fluidVelocity"]) for r in rs]
    results.append(dict(
        axis=axis, setting=setting, reference=rs[0]["reference"],
        cpuSecondsPerSimSecond=cost, sandVelocity=sand, fluidVelocity=fluid,
        sandError=sum(se) / len(se) if se else float("nan"),
        fluidError=sum(fe) / len(fe) if fe else float("nan"),
        seeds=n,
        sandSeedSpread=(max(sv) - min(sv)) / 2 / sand if n > 1 else float("nan"),
        fluidSeedSpread=(max(fv) - min(fv)) / 2 / fluid if n > 1 else float("nan"),
        costMin=min(float(r["cpuSecondsPerSimSecond"]) for r in rs),
        costMax=max(float(r["cpuSecondsPerSimSecond"]) for r in rs),
        sandDrift=max((r["drift"] for r in rs), key=abs),
        nSubsteps=rs[0]["nSubsteps"], deltaT=rs[0]["deltaT"],
        demStepOverCritical=rs[0]["demStepOverCritical"]))
results.sort(key=lambda d: (axes.index(d["axis"]), d["cpuSecondsPerSimSecond"]))

keys = ["axis", "setting", "cpuSecondsPerSimSecond", "sandVelocity", "fluidVelocity",
        "sandError", "fluidError", "reference", "seeds", "sandSeedSpread", "fluidSeedSpread", "sandDrift", "costMin", "costMax",
        "nSubsteps", "deltaT", "demStepOverCritical"]
with open(f"{out}/results.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(keys)
    for d in results:
        w.writerow([f"{d[k]:.4g}" if isinstance(d[k], float) else d[k] for k in keys])

# The seeds' spread of the default (tutorial) setting: what "resolved" means
dflt = [r for r in rows if r["axis"] == "default"]
noise = float("nan")
if len(dflt) > 1:
    s = [float(r["sandVelocity"]) for r in dflt]
    noise = (max(s) - min(s)) / 2 / (sum(s) / len(s))


def pareto(points):
    """Indices of the points no other point beats on both cost and error."""
    front = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e) for c2, e2 in points):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


fig, panels = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
markers = dict(substeps="o", critical="s", cells="^", porosity="D", contact="v")
floor = 1e-4  # the reference itself has zero error: drawn on the axis floor
for ax, key, name in ((panels[0], "sandError", "sand"), (panels[1], "fluidError", "fluid")):
    for k, axis in enumerate(axes):
        ds = [d for d in results if d["axis"] == axis]
        pts = [(d["cpuSecondsPerSimSecond"], max(d[key], floor)) for d in ds]
        for d, (c, e) in zip(ds, pts):
            ax.loglog(c, e, markers.get(axis, "x"), color=f"C{k}", ms=8,
                      mfc="none" if d["reference"] == "1" else f"C{k}")
            ax.plot([d["costMin"], d["costMax"]], [e, e], "-", color=f"C{k}", lw=0.8)  # seeds' cost range
            ax.annotate(d["setting"], (c, e), fontsize=7, xytext=(4, 3), textcoords="offset points")
        # the Pareto front of each axis (its settings against its reference)
        front = pareto(pts)
        ax.loglog([pts[i][0] for i in front], [pts[i][1] for i in front], "--", color=f"C{k}", lw=1,
                  marker=markers.get(axis, "x"), ms=8, mfc="none", label=f"{axis} (front dashed)")
    ax.axhline(0.02, color="grey", lw=0.8, ls=":", label="2 %")
    if noise == noise:
        ax.axhline(max(noise, floor), color="red", lw=0.8, ls="-.", label="seed spread (default)")
    ax.set_xlabel("CPU seconds per simulated second (bar: range over seeds; shared VM)")
    ax.set_title(f"mean {name} velocity: relative error against each axis' reference")
    ax.grid(True, which="both", alpha=0.3)
panels[0].set_ylabel(f"relative error (reference: hollow marker, drawn at {floor:g})")
panels[0].legend(fontsize=8)
fig.suptitle("slurryDemFoam, periodic 4 mm segment, cv 0.28, 2000 Pa/m "
             f"({len(set(r['seed'] for r in rows))} seed(s), errors averaged over seeds)", fontsize=10)
fig.tight_layout()
fig.savefig(f"{out}/pareto.png", dpi=120)

print(f"seed spread of the default's sand velocity: {noise:.3g}")
for axis in axes:
    cands = [d for d in results if d["axis"] == axis]
    ok = [d for d in cands if d["sandError"] <= 0.02 and d["fluidError"] <= 0.02]
    cheapest = min(ok, key=lambda d: d["cpuSecondsPerSimSecond"]) if ok else None
    refd = next(d for d in cands if d["reference"] == "1")
    for d in cands:
        spread = max(x for x in (noise, d["sandSeedSpread"], d["fluidSeedSpread"]) if x == x) \
            if any(x == x for x in (noise, d["sandSeedSpread"])) else float("nan")
        resolved = "" if d["reference"] == "1" or spread != spread else (
            " (below seed spread: not resolved)" if max(d["sandError"], d["fluidError"]) < spread
            else " (above seed spread)")
        if abs(d["sandDrift"]) > 0.02:
            resolved += f" [still drifting: {100*d['sandDrift']:+.1f} % across the window]"
        print(f"{axis:9s} {d['setting']:14s} cost {d['cpuSecondsPerSimSecond']:6.3g}"
              f" ({d['costMin']:.3g}-{d['costMax']:.3g})  sand {d['sandVelocity']:.4g}"
              f" ({100*d['sandError']:.2f} %)  fluid {d['fluidVelocity']:.4g} ({100*d['fluidError']:.2f} %){resolved}")
    if cheapest:
        print(f"  -> cheapest within 2 % of {refd['setting']}: {cheapest['setting']}"
              f" ({cheapest['cpuSecondsPerSimSecond']:.3g} against {refd['cpuSecondsPerSimSecond']:.3g} CPU s/s)")
