# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots and REPORT.md of the reference's protocol (study.py -protocol):
sand fed into full 0.5 m channels, beside the periodic segments of the
main study (tutorials/study/study.csv) and the reference's figures.
    protocol.py protocol/study.csv outDir [workDir [segmentCsv]]
Every number of the report is computed here from the CSVs; nothing is typed
in but the reference's published limits."""
import csv
import math
import os
import subprocess
import sys
import time

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("SLURRY_PROJECT_DIR", os.path.abspath(os.path.join(HERE, "..", "..")))
sys.path.insert(0, HERE)
from analyse import REFERENCE_LIMIT, fmt, load, pct  # noqa: E402
from study import (DP_GRID, DP_LIMIT, FED_CV_GRID, FED_DP_CV, FED_HOLD, FED_OUTLET,  # noqa: E402
                   FED_WINDOW, REF_LENGTH, case_name, fed_end_time, make_spec)


def limits(rows, kind, dp=DP_LIMIT):
    """W -> the flowing fraction by cv over every seed at dp, the largest cv
    below which every tried cv flows in more than half its seeds (the
    driver's rule), the first cv that does not"""
    out = {}
    for W in sorted({r["W_mm"] for r in rows if r["kind"] == kind}):
        by = {}
        for r in rows:
            if r["kind"] == kind and r["ok"] and r["lub"] and r["W_mm"] == W and r["dp_Pa"] == dp \
                    and not r.get("sets"):
                by.setdefault(r["cv"], []).append(1.0 if r["flowing"] else 0.0)
        cvs = sorted(by)
        f = [float(np.mean(by[c])) for c in cvs]
        lo = first = None
        for c, v in zip(cvs, f):
            if v > 0.5:
                lo = c
            else:
                first = c
                break
        out[W] = dict(cvs=cvs, f=f, n=[len(by[c]) for c in cvs], lo=lo, first=first)
    return out


def fed_cv_at(rows, W, cv):
    v = [r["fed_cv"] for r in rows if r["kind"] == "fed" and r["W_mm"] == W and abs(r["cv"] - cv) < 1e-9
         and r["ok"] and math.isfinite(r["fed_cv"])]
    return float(np.mean(v)) if v else math.nan


def fig_limit(fed, seg, rows, out):
    Ws = sorted(fed)
    fig, axes = plt.subplots(1, len(Ws), figsize=(5.5 * len(Ws), 4.2), squeeze=False)
    for ax, W in zip(axes[0], Ws):
        lf = fed[W]
        ax.plot(lf["cvs"], lf["f"], "o-", color="C0", label="fed 0.5 m channel (set cv)")
        fedcv = [fed_cv_at(rows, W, c) for c in lf["cvs"]]
        ax.plot(fedcv, lf["f"], "o", mfc="none", color="C0", label="the same, at the fed cv")
        if W in seg:
            ls = seg[W]
            ax.plot(ls["cvs"], ls["f"], "s--", color="C1", label="20 mm periodic segment")
        if W in REFERENCE_LIMIT:
            ax.axvline(REFERENCE_LIMIT[W], color="k", ls=":", label="the reference's limit")
        for c, v, n in zip(lf["cvs"], lf["f"], lf["n"]):
            ax.annotate(f"{n}", (c, v), textcoords="offset points", xytext=(3, 4), fontsize=7)
        ax.set_xlabel("sand concentration cv (slab convention)")
        ax.set_ylabel("fraction of seeds flowing")
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(f"W = {W:g} mm, dp = {DP_LIMIT} Pa")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "fed_clog_limit.png"), dpi=110)
    plt.close(fig)


def fig_dp(rows, seg_rows, out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for i, W in enumerate(sorted({r["W_mm"] for r in rows})):
        for kind, src, mk, lab in (("fed", rows, "o-", "fed channel"),
                                   ("periodic", seg_rows, "s--", "segment")):
            rs = sorted((r for r in src if r["kind"] == kind and r["W_mm"] == W and r["ok"] and r["lub"]
                         and abs(r["cv"] - FED_DP_CV) < 1e-9 and r["seed"] == 1 and not r.get("sets")
                         and r["flowing"]), key=lambda r: r["dp_Pa"])
            if not rs:
                continue
            dp = [r["dp_Pa"] for r in rs]
            axes[0].loglog(dp, [r["sand_velocity"] for r in rs], mk, color=f"C{i}",
                           label=f"W {W:g} mm, {lab}")
            axes[1].semilogx(dp, [r["ratio"] for r in rs], mk, color=f"C{i}", label=f"W {W:g} mm, {lab}")
    axes[0].set_ylabel("sand velocity (m/s)")
    axes[1].set_ylabel("sand / fluid velocity")
    for ax in axes:
        ax.set_xlabel("pressure difference over 0.5 m (Pa)")
        ax.legend(fontsize=7)
        ax.set_title(f"cv {FED_DP_CV:g}, flowing cases, seed 1")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "fed_velocity_vs_dp.png"), dpi=110)
    plt.close(fig)


def space_time(rows, work, out):
    """plotChannelFlow.py's picture of the densest flowing and the first
    clogging fed case of each width at DP_LIMIT (seed 1)"""
    made = []
    for W in sorted({r["W_mm"] for r in rows}):
        rs = [r for r in rows if r["kind"] == "fed" and r["W_mm"] == W and r["dp_Pa"] == DP_LIMIT
              and r["seed"] == 1 and r["ok"] and not r.get("sets")]
        flow = [r for r in rs if r["flowing"]]
        stop = [r for r in rs if not r["flowing"]]
        picks = ([max(flow, key=lambda r: r["cv"])] if flow else []) + \
                ([min(stop, key=lambda r: r["cv"])] if stop else [])
        for r in picks:
            d = os.path.join(work, "cases", r["name"])
            png = os.path.join(out, "plots", f"spacetime-{r['name']}.png")
            if not os.path.isdir(d):
                continue
            res = subprocess.run([sys.executable, os.path.join(ROOT, "etc", "tools", "plotChannelFlow.py"),
                                  d, "-o", png, "--title",
                                  f"fed, W {W:g} mm, dp {DP_LIMIT} Pa, cv {r['cv']:g} (seed 1)"],
                                 capture_output=True, text=True)
            if res.returncode == 0:
                made.append((r, os.path.basename(png)))
    return made


def report(rows, seg_rows, out, work):
    fed = limits(rows, "fed")
    seg = limits(seg_rows, "periodic")
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    fig_limit(fed, seg, rows, out)
    fig_dp(rows, seg_rows, out)
    pictures = space_time(rows, work, out) if work else []
    L = []
    w = L.append
    w("<!-- SPDX-License-Identifier: GPL-3.0-or-later -->")
    w("# The reference's protocol: sand fed into full 0.5 m channels")
    w("")
    w(f"Generated by `protocol.py` from `study.csv` here (made by `../Allrun -protocol`) on "
      f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; the periodic segments' figures from "
      "`../study.csv` (the main study). Do not edit by hand.")
    w("")
    w("## Protocol")
    w("")
    w(f"- Each case is `tutorials/channel2mmFeed` (0.5 m, two cells across, the coarse-mesh wall law "
      "`poiseuilleWall` of the other study cases) at the width W: clear water starts at the plane-Poiseuille "
      "velocity of dp, sand (d = 0.6 mm) enters through the inlet from t = 0 at the set cv of the incoming "
      "slurry (`particleBoundaryModel feed`, ramped over 0.01 s), grains are removed at the outlet.")
    w(f"- The outcome is `channelFlowState`'s flow state at the end (doc/physics.md): the driver stops a case "
      f"once it is clogged, or has been stopped or flowing for {FED_HOLD:g} s with the front at the outlet "
      f"(within {FED_OUTLET * 1e3:g} mm); at most {fed_end_time(DP_LIMIT):g} s at {DP_LIMIT} Pa "
      f"({fed_end_time(100):g} s below 300 Pa, {fed_end_time(500):g} s below 800 Pa).")
    w("- **Flows** (the reference's \"able to flow with a constant velocity\"): flowing (two 0.2 s windows' "
      "mean sand velocity within 2 %, no pack, no front stall) with the front at the outlet. A clog, a stop, "
      "an intermittent flow or a front short of the outlet at the end is not flowing.")
    w(f"- Velocities: `channelStats`' window 0.1-0.4 m, means over the last {FED_WINDOW:g} s.")
    w(f"- The clog limit: seed 1 over cv {', '.join(f'{c:g}' for c in FED_CV_GRID)} at {DP_LIMIT} Pa, seeds "
      "2 and 3 at the last flowing and the first non-flowing cv, then one bisection with 3 seeds; a cv flows "
      "when more than half its seeds do.")
    w("")
    w("## Clog limit at 1000 Pa: fed channels, segments and the reference")
    w("")
    w("| W mm | fed: last flowing cv | fed: first not flowing | fed cv reached there | segment: last "
      "flowing | segment: first not flowing | reference |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    for W in sorted(fed):
        lf, ls = fed[W], seg.get(W, {})
        w(f"| {W:g} | {fmt(lf['lo'])} | {fmt(lf['first'])} | "
          f"{fmt(fed_cv_at(rows, W, lf['first'])) if lf['first'] else '-'} | {fmt(ls.get('lo'))} | "
          f"{fmt(ls.get('first'))} | {REFERENCE_LIMIT.get(W, '-')} |")
    w("")
    w("Flowing fraction by cv (seeds tried):")
    w("")
    for W in sorted(fed):
        lf = fed[W]
        w(f"- W {W:g} mm, fed: " + ", ".join(f"cv {c:g}: {v:.2g} ({n})" for c, v, n in
                                              zip(lf["cvs"], lf["f"], lf["n"])))
        if W in seg:
            ls = seg[W]
            w(f"- W {W:g} mm, segment: " + ", ".join(f"cv {c:g}: {v:.2g} ({n})" for c, v, n in
                                                      zip(ls["cvs"], ls["f"], ls["n"])))
    w("")
    w("![clog limit](plots/fed_clog_limit.png)")
    w("")
    w("## Every fed case")
    w("")
    w("| case | fed cv | state | flows | front m (travelled) | front at outlet s | clog | sand m/s | "
      "fluid m/s | ratio | blocked steps | simulated s | CPU s |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in sorted(rows, key=lambda r: (r["W_mm"], r["dp_Pa"], r["cv"], r["seed"])):
        if r["kind"] != "fed":
            continue
        if not r["ok"]:
            w(f"| {r['name']} | - | {r['status']}: {r['error'][:80]} | | | | | | | | | | |")
            continue
        clog = (f"{r['clog_from_m']:.3f}-{r['clog_to_m']:.3f} m at {r['clog_formed_s']:.2f} s"
                if r["flow_state"] == "clogged" else "-")
        arr = f"{r['front_at_outlet_s']:.2f}" if r["front_at_outlet_s"] >= 0 else "-"
        w(f"| {r['name']}{' ' + r['sets'] if r.get('sets') else ''} | {fmt(r['fed_cv'])} | {r['flow_state']} | "
          f"{'yes' if r['flowing'] else 'no'} | {r['front_m']:.3f} ({r['travelled_m']:.3f}) | {arr} | {clog} | "
          f"{fmt(r['sand_velocity'])} | {fmt(r['fluid_velocity'])} | {fmt(r['ratio'])} | "
          f"{int(r['blocked_steps'])} | {r['sim_time_s']:.2f} | {r['cpu_s']:.0f} |")
    w("")
    w(f"## Velocities over the pressure range at cv {FED_DP_CV:g}, fed channel against segment")
    w("")
    w("| W mm | dp Pa | fed: sand | fluid | ratio | segment: sand | fluid | ratio | sand: fed vs segment |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for W in sorted({r["W_mm"] for r in rows}):
        for dp in DP_GRID:
            f = [r for r in rows if r["kind"] == "fed" and r["W_mm"] == W and r["dp_Pa"] == dp and r["seed"] == 1
                 and abs(r["cv"] - FED_DP_CV) < 1e-9 and r["ok"] and not r.get("sets")]
            s = [r for r in seg_rows if r["kind"] == "periodic" and r["W_mm"] == W and r["dp_Pa"] == dp
                 and r["seed"] == 1 and abs(r["cv"] - FED_DP_CV) < 1e-9 and r["ok"] and r["lub"]]
            if not f:
                continue
            f = f[0]
            fs = (f"{fmt(f['sand_velocity'])} | {fmt(f['fluid_velocity'])} | {fmt(f['ratio'])}"
                  if f["flowing"] else f"{f['flow_state']} | - | -")
            if s and s[0]["flowing"]:
                s = s[0]
                ss = f"{fmt(s['sand_velocity'])} | {fmt(s['fluid_velocity'])} | {fmt(s['ratio'])}"
                diff = pct(f["sand_velocity"] / s["sand_velocity"] - 1) if f["flowing"] else "-"
            else:
                ss, diff = "- | - | -", "-"
            w(f"| {W:g} | {dp:g} | {fs} | {ss} | {diff} |")
    w("")
    w("![velocity against dp](plots/fed_velocity_vs_dp.png)")
    w("")
    if pictures:
        w("## Along the channel")
        w("")
        for r, png in pictures:
            w(f"`{r['name']}`: {r['flow_state']}, the sand travelled {r['travelled_m']:.3f} m.")
            w("")
            w(f"![{r['name']}](plots/{png})")
            w("")
    cpu = sum(r["cpu_s"] for r in rows if r["kind"] == "fed" and math.isfinite(r["cpu_s"]))
    sim = sum(r["sim_time_s"] for r in rows if r["kind"] == "fed" and r["ok"])
    w("## Cost")
    w("")
    w(f"{sum(1 for r in rows if r['kind'] == 'fed')} fed cases, {sim:.1f} simulated s, {cpu / 60:.1f} solver "
      f"CPU min ({cpu / max(sim, 1e-9):.0f} CPU s per simulated s on average; builds "
      f"{', '.join(sorted({r['solver_build'] for r in rows if r['kind'] == 'fed'}))}).")
    open(os.path.join(out, "REPORT.md"), "w").write("\n".join(L) + "\n")
    print(f"protocol: wrote {os.path.join(out, 'REPORT.md')} and plots/fed_*.png")
    return 0


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    csv_path, out = argv[1], argv[2]
    work = argv[3] if len(argv) > 3 else None
    seg_csv = argv[4] if len(argv) > 4 else os.path.join(HERE, "study.csv")
    rows = load(csv_path)
    with open(csv_path, newline="") as f:   # the text columns analyse.load reads as numbers
        for r, raw in zip(rows, csv.DictReader(f)):
            for k in ("flow_state", "sets"):
                r[k] = raw.get(k) or ""
    seg_rows = load(seg_csv) if os.path.isfile(seg_csv) else []
    return report(rows, seg_rows, out, work)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
