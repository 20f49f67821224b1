# SPDX-License-Identifier: GPL-3.0-or-later
"""Rows and report of tests/benchmarks/meshConvergence/run.

    meshConvergence.py row case avgFrom seed cells setting   # one CSV row
    meshConvergence.py report runs.csv outDir                # table, chart

The spread of a setting is max/min - 1 of its seed-mean velocities over
2, 4 and 8 cells across (16 reported beside it)."""
import csv
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402

SPREAD_CELLS = (2, 4, 8)
DRIFT_LIMIT = 0.05


def bandwidth_of(setting):
    """Coarse-graining length in grain diameters (0: none) and whether the
    exchange is coarse-grained too"""
    if not setting.startswith("diffusion-bw"):
        return 0.0, False
    rest = setting[len("diffusion-bw"):]
    return float(rest.split("-")[0]), rest.endswith("-exchange")


def row(case, avg_from, seed, cells, setting):
    times, execs = [], []
    with open(os.path.join(case, "log.slurryDemFoam")) as log:
        for line in log:
            if line.startswith("Time = "):
                times.append(float(line.split()[2]))
            elif line.startswith("ExecutionTime = "):
                execs.append(float(line.split()[2]))
    n = min(len(times), len(execs))
    cost = (execs[n - 1] - execs[0]) / (times[n - 1] - times[0])
    columns = slurryfoam.read_dat(slurryfoam.dat_path(case))
    late = columns["time"] >= float(avg_from) - 1e-9
    sand, fluid = columns["sand"][late], columns["fluid"][late]
    k = max(1, len(sand) // 3)
    drift = sand[-k:].mean() / sand[:k].mean() - 1
    bw, exchange = bandwidth_of(setting)
    print(f"{seed},{cells},{setting},{bw:g},{int(exchange)},{cost:.4g},"
          f"{sand.mean():.6g},{fluid.mean():.6g},{drift:.4f}")


def spread(values):
    return max(values) / min(values) - 1 if values and min(values) > 0 else float("nan")


def report(runs, out_dir):
    rows = list(csv.DictReader(open(runs)))
    by = defaultdict(list)            # (setting, cells) -> rows of the seeds
    for r in rows:
        by[(r["setting"], int(r["cells"]))].append(r)
    settings = sorted({s for s, _ in by}, key=lambda s: (bandwidth_of(s)[1], bandwidth_of(s)[0]))
    cells = sorted({n for _, n in by})

    def mean(setting, n, key):
        rs = by.get((setting, n), [])
        return sum(float(r[key]) for r in rs) / len(rs) if rs else None

    lines = ["| cells | setting | seed | sand m/s | fluid m/s | CPU s/s | sand drift |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for s in settings:
        for n in cells:
            for r in sorted(by.get((s, n), []), key=lambda r: r["seed"]):
                lines.append(f"| {n} | {s} | {r['seed']} | {float(r['sandVelocity']):.3f} | "
                             f"{float(r['fluidVelocity']):.3f} | {float(r['cpuSecondsPerSimSecond']):.1f} | "
                             f"{100 * float(r['sandDrift']):+.1f} % |")
    lines += ["", "Seed means and spread (max/min - 1 over " + ", ".join(map(str, SPREAD_CELLS))
              + " cells across; with 16 in brackets):", "",
              "| setting | length (d) | " + " | ".join(f"{n} cells sand / fluid" for n in cells)
              + " | sand spread | fluid spread |",
              "| --- | --- | " + " | ".join("---" for _ in cells) + " | --- | --- |"]
    summary = []
    for s in settings:
        bw, ex = bandwidth_of(s)
        cellsText = []
        for n in cells:
            a, b = mean(s, n, "sandVelocity"), mean(s, n, "fluidVelocity")
            cellsText.append(f"{a:.3f} / {b:.3f}" if a is not None else "-")
        spreads = []
        for key in ("sandVelocity", "fluidVelocity"):
            v = [mean(s, n, key) for n in SPREAD_CELLS]
            v = [x for x in v if x is not None]
            v16 = v + [x for x in [mean(s, 16, key)] if x is not None]
            complete = len(v) == len(SPREAD_CELLS)
            spreads.append((spread(v) if complete else float("nan"), spread(v16) if complete else float("nan")))
        summary.append((s, bw, ex, spreads))
        lines.append(f"| {s} | {bw:g} | " + " | ".join(cellsText) + " | "
                     + " | ".join(f"{100 * a:.1f} % ({100 * b:.1f} %)" for a, b in spreads) + " |")
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(out_dir, "results.md"), "w") as f:
        f.write(text + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    for ex, colour, label in ((False, "C0", "porosity coarse-grained"),
                              (True, "C3", "porosity and exchange coarse-grained")):
        pts = sorted((bw, sp) for s, bw, e, sp in summary if e == ex or bw == 0)
        pts = [p for p in pts if p[1][0][0] == p[1][0][0]]
        if all(bw == 0 for bw, _ in pts):
            continue
        x = [p[0] for p in pts]
        ax.plot(x, [100 * p[1][0][0] for p in pts], "o-", color=colour, label=label + ", sand")
        ax.plot(x, [100 * p[1][1][0] for p in pts], "s--", color=colour, label=label + ", fluid")
    ax.axhline(5, color="k", lw=0.8, ls=":")
    ax.text(0.02, 5.5, "5 % target", fontsize=7)
    ax.set_xlabel("coarse-graining length (grain diameters; 0: divided)")
    ax.set_ylabel("spread over 2, 4, 8 cells across (%)")
    ax.set_title("spread over the meshes, seed means", fontsize=9)
    fig.suptitle("4 mm periodic segment, cv 0.28, 2000 Pa/m: mesh convergence of the coupling", fontsize=10)
    ax.legend(fontsize=7)
    for k, s in enumerate(settings):
        ns = [n for n in cells if (s, n) in by]
        sand = [mean(s, n, "sandVelocity") for n in ns]
        fluid = [mean(s, n, "fluidVelocity") for n in ns]
        bx.plot(ns, sand, "-", color=f"C{k}", label=s + " sand")
        bx.plot(ns, fluid, "--", color=f"C{k}", alpha=0.6)
        # hollow: still drifting (sand mean of the window's last third
        # against its first third beyond DRIFT_LIMIT, either seed)
        for n, a, b in zip(ns, sand, fluid):
            moving = any(abs(float(r["sandDrift"])) > DRIFT_LIMIT for r in by[(s, n)])
            face = "none" if moving else f"C{k}"
            bx.plot([n], [a], "o", color=f"C{k}", mfc=face)
            bx.plot([n], [b], "s", color=f"C{k}", mfc=face, alpha=0.6)
    bx.set_xscale("log", base=2)
    bx.set_xticks(cells)
    bx.set_xticklabels([str(n) for n in cells])
    bx.set_xlabel("cells across the 4 mm channel")
    bx.set_ylabel("velocity (m/s)")
    bx.set_title("sand solid, fluid dashed; hollow: sand still drifting > 5 %", fontsize=9)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "meshConvergence.png"), dpi=110)


if __name__ == "__main__":
    if sys.argv[1] == "row":
        row(*sys.argv[2:7])
    else:
        report(sys.argv[2], sys.argv[3])
