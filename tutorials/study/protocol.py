# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots and REPORT.md of the reference's protocol (study.py -protocol):
sand fed into full 0.5 m channels, beside the periodic segments of the
main study (tutorials/study/study.csv) and the reference's figures; and of
the sensitivity table (study.py -sensitivity): each unknown of the
reference one at a time.
    protocol.py protocol/study.csv outDir [workDir [segmentCsv]]
    protocol.py -sensitivity sensitivity/study.csv outDir
Every number of the reports is computed here from the CSVs; nothing is
typed in but the reference's published limits."""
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
                   FED_PACK_VELOCITY, FED_RUNAWAY, FED_WIDTHS, FED_SHORT, FED_WINDOW, clear_water_velocity, SENS_CV_GRID, SENS_DP, SENS_W, SENSITIVITY, fed_end_time)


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
        lo_all = None   # the stricter rule: every seed of it and of every lower cv flows
        for c, v in zip(cvs, f):
            if v < 1.0:
                break
            lo_all = c
        out[W] = dict(cvs=cvs, f=f, n=[len(by[c]) for c in cvs], lo=lo, first=first, lo_all=lo_all)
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
    for old in os.listdir(os.path.join(out, "plots")):   # pictures of an earlier report
        if old.startswith("spacetime-"):
            os.remove(os.path.join(out, "plots", old))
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
    # the limit of the protocol's widths; a width left out (FED_WIDTHS) keeps
    # its cases in the tables below, as evidence of why
    fed = {W: v for W, v in limits(rows, "fed").items() if any(abs(W - 1e3 * w) < 1e-9 for w in FED_WIDTHS)}
    left_out = sorted({r["W_mm"] for r in rows if r["kind"] == "fed"} - set(fed))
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
      "mean sand velocity within 2 %, no pack, no front stall) with the front at the outlet and the set cv "
      f"fed (at least {FED_SHORT:g} of it). A clog, a stop, an intermittent flow, a front short of the outlet "
      "at the end, or a feed blocked at the inlet so that the channel took less than that (*inlet-limited*: "
      "the grains pile up behind the inlet, the channel carries the fed cv, not the set one) is not flowing.")
    w(f"- A pack (`channelFlowState`): bins of cv >= 0.25 whose sand moves at most {FED_PACK_VELOCITY:g} times "
      "clear water's velocity at the case's dp (the tutorial's 0.05 m/s at 1000 Pa in 2 mm; an absolute "
      "0.05 m/s would make a pack of any dense bin at 100 Pa, where clear water flows at 0.067 m/s).")
    w(f"- Velocities: `channelStats`' window 0.1-0.4 m, means over the last {FED_WINDOW:g} s.")
    grid = "; ".join(f"{W * 1e3:g} mm: {', '.join(f'{c:g}' for c in cvs)}" for W, cvs in FED_CV_GRID.items())
    w(f"- The clog limit: seed 1 over cv ({grid}) at {DP_LIMIT} Pa, seeds "
      "2 and 3 at the last flowing and the first non-flowing cv, then one bisection with 3 seeds; a cv flows "
      "when more than half its seeds do.")
    w("")
    w("## Clog limit at 1000 Pa: fed channels, segments and the reference")
    w("")
    w("A cv flows when more than half its seeds flow (the bisection's rule); `every seed` is the stricter "
      "rule of the main study's report (that cv and every lower one flowed in every seed).")
    w("")
    w("| W mm | fed: last flowing set cv | fed: first not flowing | fed cv reached there | fed: every seed "
      "| segment: last flowing | segment: first not flowing | segment: every seed | reference |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for W in sorted(fed):
        lf, ls = fed[W], seg.get(W, {})
        w(f"| {W:g} | {fmt(lf['lo'])} | {fmt(lf['first'])} | "
          f"{fmt(fed_cv_at(rows, W, lf['first'])) if lf['first'] else '-'} | {fmt(lf['lo_all'])} | "
          f"{fmt(ls.get('lo'))} | {fmt(ls.get('first'))} | {fmt(ls.get('lo_all'))} | "
          f"{REFERENCE_LIMIT.get(W, '-')} |")
    w("")
    for W in left_out:
        w(f"W {W:g} mm is not in the protocol: its fed channel runs away (below, \"Where the fed channel "
          "fails\"); its cases are listed as evidence.")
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
    w("`fed cv`: the feed's grains over the inflow since t = 0; `cv in window`: the cv measured in 0.1-0.4 m "
      "over the last 0.4 s (above the fed one where the sand is slower than the water: a flux cv u_f carried at "
      "u_s holds about cv u_f / u_s).")
    w("")
    w("| case | fed cv | cv in window | state | flows | front m (travelled) | front at outlet s | clog | sand m/s | "
      "fluid m/s | ratio | blocked steps | simulated s | CPU s |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in sorted(rows, key=lambda r: (r["W_mm"], r["dp_Pa"], r["cv"], r["seed"])):
        if r["kind"] != "fed":
            continue
        if not r["ok"]:
            w(f"| {r['name']} | - | - | {r['status']}: {r['error'][:80]} | | | | | | | | | | |")
            continue
        clog = (f"{r['clog_from_m']:.3f}-{r['clog_to_m']:.3f} m at {r['clog_formed_s']:.2f} s"
                if r["flow_state"] == "clogged" else "-")
        arr = f"{r['front_at_outlet_s']:.2f}" if r["front_at_outlet_s"] >= 0 else "-"
        w(f"| {r['name']}{' ' + r['sets'] if r.get('sets') else ''} | {fmt(r['fed_cv'])} | {fmt(r['cv_measured'])} | {r['outcome']} | "
          f"{'yes' if r['flowing'] else 'no'} | {r['front_m']:.3f} ({r['travelled_m']:.3f}) | {arr} | {clog} | "
          f"{fmt(r['sand_velocity'])} | {fmt(r['fluid_velocity'])} | {fmt(r['ratio'])} | "
          f"{int(r['blocked_steps'])} | {r['sim_time_s']:.2f} | {r['cpu_s']:.0f} |")
    w("")
    w("## Which concentration: fed, in the channel, and the segment's")
    w("")
    w("A fed channel has two concentrations: the incoming slurry's (the fed cv) and the one the channel holds "
      "(cv in the window). Where the sand is slower than the water they differ: the sand flux cv_fed u_f "
      "travels at u_s, so the channel holds about cv_fed u_f / u_s. A segment has only the second: its cv is "
      "what the channel holds. And the channel cannot take every fed cv: above a capacity the feed is "
      "blocked at the inlet (the grains pile up behind it) and the fed cv stays below the set one.")
    w("")
    w("| W mm | case | set cv | fed cv | cv in window | fed cv x fluid / sand velocity | outcome |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    cap = {}
    for r in sorted(rows, key=lambda r: (r["W_mm"], r["cv"], r["seed"])):
        if r["kind"] != "fed" or not r["ok"] or r["dp_Pa"] != DP_LIMIT or r.get("sets"):
            continue
        est = (r["fed_cv"] * r["fluid_velocity"] / r["sand_velocity"]
               if r["sand_velocity"] > 0 and math.isfinite(r["fed_cv"]) else math.nan)
        w(f"| {r['W_mm']:g} | {r['name']} | {r['cv']:g} | {fmt(r['fed_cv'])} | {fmt(r['cv_measured'])} | "
          f"{fmt(est)} | {r['outcome']} |")
        c = cap.setdefault(r["W_mm"], dict(fed=0.0, window=0.0))
        if math.isfinite(r["fed_cv"]):
            c["fed"] = max(c["fed"], r["fed_cv"])
        if math.isfinite(r["cv_measured"]):
            c["window"] = max(c["window"], r["cv_measured"])
    w("")
    for W in sorted(cap):
        ls = seg.get(W, {})
        w(f"- W {W:g} mm at {DP_LIMIT} Pa: the largest fed cv the channel took is {cap[W]['fed']:.3f}, the largest "
          f"cv it held in the window {cap[W]['window']:.3f}; the segment (whose cv is the held one) flows in "
          f"more than half its seeds up to {fmt(ls.get('lo'))} (in every seed up to {fmt(ls.get('lo_all'))}) "
          f"and first fails to at {fmt(ls.get('first'))}; the reference's limit is "
          f"{REFERENCE_LIMIT.get(W, '-')}.")
    w("")
    runaway = [r for r in rows if r["kind"] == "fed" and r["ok"] and r["outcome"] == "runaway"]
    w("## Where the fed channel fails: the feed's momentum")
    w("")
    w("The feed enters its grains at the fluid's velocity of their cell, at a rate proportional to the "
      "inflow (the defaults of `feedCoeffs`). The grains then bring the momentum flux rho_s cv u^2 A into the "
      "channel, which the pressure force dp A does not pay for, and a faster flow feeds more of it. Where "
      "M = rho_s cv u0^2 / dp (u0 clear water's velocity at that dp) is of order one or more, the feed can "
      f"drive the channel: a case whose water ends faster than {FED_RUNAWAY:g} times clear water at the same "
      "dp is marked *runaway* and tells nothing about the slurry. `feedCoeffs { velocity (u 0 0); }` sets the "
      "grains' entry velocity and a feed rate cv u A independent of the flow.")
    w("")
    w("| case | M = rho_s cv u0^2 / dp | clear water m/s | fluid m/s at the end | outcome |")
    w("| --- | --- | --- | --- | --- |")
    for r in sorted(rows, key=lambda r: (r["W_mm"], r["dp_Pa"], r["cv"], r["seed"])):
        if r["kind"] != "fed" or not r["ok"]:
            continue
        u0 = clear_water_velocity(r["W_mm"] * 1e-3, r["dp_Pa"])
        M = 2650.0 * r["cv"] * u0 ** 2 / r["dp_Pa"]
        w(f"| {r['name']} | {M:.3g} | {u0:.3g} | {fmt(r['fluid_velocity'])} | {r['outcome']} |")
    w("")
    if runaway:
        w(f"{len(runaway)} case(s) ran away: " + ", ".join(f"`{r['name']}` (water {r['fluid_velocity']:.3g} m/s)"
                                                            for r in runaway) + ".")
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


def sensitivity_report(rows, out):
    """The table: per unknown, the segment's clog limit at DP_LIMIT and the
    ratio at cv 0.10 over SENS_DP, against the tutorial settings' row"""
    W = SENS_W * 1e3
    ref = REFERENCE_LIMIT.get(W)
    table = []
    for i, (label, sets, levels) in enumerate(SENSITIVITY):
        rs = [r for r in rows if r["group"] == f"sens{i:02d}"]
        lim = limits([dict(r, sets="") for r in rs], "periodic").get(W, dict(cvs=[], f=[], n=[], lo=None,
                                                                               first=None))
        ratio = {}
        for dp in SENS_DP:
            m = [r for r in rs if r["dp_Pa"] == dp and abs(r["cv"] - 0.10) < 1e-9 and r["seed"] == 1]
            if m and m[0]["ok"]:
                ratio[dp] = (m[0]["ratio"] if m[0]["flowing"] else math.nan, m[0]["outcome"])
        cpu = sum(r["cpu_s"] for r in rs if math.isfinite(r["cpu_s"]))
        sim = sum(r["sim_time_s"] for r in rs if r["ok"] and math.isfinite(r["sim_time_s"]))
        table.append(dict(label=label, sets=sets, levels=levels, lim=lim, ratio=ratio, cpu=cpu, sim=sim,
                          n=len(rs), failed=[r for r in rs if not r["ok"]]))
    base = table[0]
    os.makedirs(out, exist_ok=True)

    def mid(lim):
        """the limit as one number: midway between the last flowing and the
        first non-flowing cv"""
        if lim["lo"] is None or lim["first"] is None:
            return math.nan
        return 0.5 * (lim["lo"] + lim["first"])

    def trend(rt):
        a, b = rt.get(SENS_DP[0], (math.nan,))[0], rt.get(SENS_DP[-1], (math.nan,))[0]
        return b - a

    L = []
    w = L.append
    w("<!-- SPDX-License-Identifier: GPL-3.0-or-later -->")
    w("# Sensitivity: the reference's unknowns, one at a time")
    w("")
    w(f"Generated by `protocol.py -sensitivity` from `study.csv` here (made by `../Allrun -sensitivity`) on "
      f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}. Do not edit by hand.")
    w("")
    w(f"Each row changes one setting of the tutorials (`tutorials/channel4mm`'s dictionaries, the study's "
      f"{W:g} mm periodic segment: 20 mm, started as a random pack at rest, driven by dp / 0.5 m). Per row: "
      f"the clog limit at {DP_LIMIT} Pa (seed 1 over cv {', '.join(f'{c:g}' for c in SENS_CV_GRID)}, seeds 2 "
      "and 3 at the bracket, then the row's bisections with 3 seeds; a cv flows when more than half its seeds "
      f"flow at constant velocity, the main study's rule) and the sand/fluid velocity ratio at cv 0.10 at "
      f"{', '.join(f'{d:g}' for d in SENS_DP)} Pa (seed 1). The reference's {W:g} mm limit is {ref}; its "
      "ratio falls as the pressure rises, then levels off.")
    w("")
    w("These are segments, not the reference's fed channels (`../protocol/REPORT.md`): a row says how far "
      "a setting moves the segment's figures, the direction a fed channel would be expected to move too; "
      "the segment's own difference from the fed channel is in that report.")
    w("")
    w(f"| setting | clog limit: last flowing cv / first not (flowing fraction there) | change of the limit | "
      + " | ".join(f"ratio at {d:g} Pa" for d in SENS_DP)
      + f" | ratio {SENS_DP[-1]:g} - {SENS_DP[0]:g} Pa | toward the reference? | cases (failed) | CPU min |")
    w("| --- | --- | --- | " + " | ".join("---" for _ in SENS_DP) + " | --- | --- | --- | --- |")
    for row in table:
        lim = row["lim"]
        fr = dict(zip(lim["cvs"], lim["f"]))
        lo = f"{lim['lo']:g}" if lim["lo"] is not None else "none"
        first = (f"{lim['first']:g} ({fr[lim['first']]:.2g})" if lim["first"] is not None
                 else "none tried" if lim["cvs"] else "-")
        d = mid(lim) - mid(base["lim"])
        change = "-" if row is base else (f"{d:+.3f}" if math.isfinite(d) else "-")
        rat = []
        for dp in SENS_DP:
            v = row["ratio"].get(dp)
            rat.append("-" if v is None else (fmt(v[0]) if math.isfinite(v[0]) else v[1]))
        tr = trend(row["ratio"])
        toward = []
        if row is not base and math.isfinite(d) and d != 0 and ref is not None:
            toward.append("limit: yes" if abs(mid(lim) - ref) < abs(mid(base["lim"]) - ref) else "limit: no")
        if row is not base and math.isfinite(tr) and math.isfinite(trend(base["ratio"])):
            toward.append("ratio trend: yes" if tr < trend(base["ratio"]) else "ratio trend: no")
        trend_text = f"{tr:+.3f}" if math.isfinite(tr) else "-"
        w(f"| {row['label']} | {lo} / {first} | {change} | " + " | ".join(rat)
          + f" | {trend_text} | {', '.join(toward) or '-'} | {row['n']} ({len(row['failed'])}) | "
          f"{row['cpu'] / 60:.1f} |")
    w("")
    w("- Settings, as dictionary overrides (`file:entry=value`): " + "; ".join(
        f"{row['label']}: {', '.join('`' + s + '`' for s in row['sets']) or 'none'}" for row in table) + ".")
    w("- The concentration convention needs no run: the slab convention (sphere volume over slab volume) is "
      "2/3 of the disc area fraction of the same grains, so a limit in area fraction is 1.5 times the one "
      f"above (the tutorial settings' bracket {base['lim']['lo']} / {base['lim']['first']} is "
      + (f"{1.5 * base['lim']['lo']:.3g} / {1.5 * base['lim']['first']:.3g}"
         if base['lim']['lo'] is not None and base['lim']['first'] is not None else "-")
      + f" in area fraction); read as an area fraction, the reference's {ref} is {ref / 1.5:.3g} in ours, "
      "further from our limit, not nearer.")
    for row in table:
        for r in row["failed"]:
            w(f"- {row['label']}: `{r['name']}` {r['status']}: {r['error'][:200]}")
    open(os.path.join(out, "REPORT.md"), "w").write("\n".join(L) + "\n")
    print(f"sensitivity: wrote {os.path.join(out, 'REPORT.md')}")
    return 0


def main(argv):
    if len(argv) > 1 and argv[1] == "-sensitivity":
        if len(argv) < 4:
            sys.exit(__doc__)
        rows = load(argv[2])
        return sensitivity_report(rows, argv[3])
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
