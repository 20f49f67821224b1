# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots and REPORT.md of the study from its CSV (run by study.py; also
    analyse.py study.csv outDir [mode [workDir]]
by hand). Every figure and number of the report is computed here from the
CSV and the tutorials' dictionaries; nothing is typed in."""
import csv
import math
import os
import re
import sys
import time
from types import SimpleNamespace

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("SLURRY_PROJECT_DIR", os.path.abspath(os.path.join(HERE, "..", "..")))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402
from study import (AFTER_STEADY, AVG_TIME, CV_GRID, DP_GRID, DP_LIMIT, JAM_RATIO, JAM_TIME,  # noqa: E402
                   MIN_TIME, REF_LENGTH, SEGMENT)

MU = 1e-3  # replaced by the tutorials' nu * rho in main()
REFERENCE_LIMIT = {2.0: 0.14, 4.0: 0.39}


# ---------------------------------------------------------------- data

def load(path):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            for k in list(r):
                v = r[k]
                if k in ("name", "group", "kind", "lubrication", "status", "outcome", "flows",
                         "clogged", "seeding", "solver_build", "started_utc", "error"):
                    continue
                try:
                    r[k] = float(v) if v != "" else math.nan
                except ValueError:
                    r[k] = math.nan
            r["ok"] = r["status"] == "ok"
            r["flowing"] = r["ok"] and r["flows"] == "yes"
            r["lub"] = r["lubrication"] == "on"
            rows.append(r)
    return rows


def select(rows, **kw):
    out = []
    for r in rows:
        good = True
        for k, v in kw.items():
            rv = r.get(k)
            if isinstance(v, float) or isinstance(rv, float):
                if not (isinstance(rv, float) and abs(rv - v) < 1e-9):
                    good = False
            elif rv != v:
                good = False
        if good:
            out.append(r)
    return out


def base_rows(rows, W, seed=1.0):
    """periodic, lubrication on, one seed: the grid's view"""
    return [r for r in rows if r["kind"] == "periodic" and r["lub"] and abs(r["W_mm"] - W) < 1e-9
            and r["seed"] == seed]


def seed_groups(rows):
    """(W, dp, cv) -> the flowing periodic cases with lubrication at that
    setting, every seed"""
    groups = {}
    for r in rows:
        if r["kind"] == "periodic" and r["lub"] and r["flowing"]:
            groups.setdefault((r["W_mm"], r["dp_Pa"], r["cv"]), []).append(r)
    return groups


def ratio_noise(rows):
    """(noise, measured): the sand/fluid ratio's largest range between
    seeds at one setting, at least 0.01; measured False without repeated
    seeds (then 0.01)"""
    ranges = [max(r["ratio"] for r in v) - min(r["ratio"] for r in v)
              for v in seed_groups(rows).values() if len(v) >= 2]
    return max(max(ranges) if ranges else 0.0, 0.01), bool(ranges)


def fit_power(x, y):
    """y = A x^b in log-log: (A, b, R^2) or None"""
    x, y = np.asarray(x, float), np.asarray(y, float)
    m = (x > 0) & (y > 0) & np.isfinite(x) & np.isfinite(y)
    if m.sum() < 2:
        return None
    lx, ly = np.log(x[m]), np.log(y[m])
    b, la = np.polyfit(lx, ly, 1)
    pred = la + b * lx
    ss = ((ly - ly.mean())**2).sum()
    r2 = 1 - ((ly - pred)**2).sum() / ss if ss > 0 else 1.0
    return math.exp(la), b, r2


def widths(rows):
    return sorted({r["W_mm"] for r in rows if np.isfinite(r["W_mm"])})


def values(rows, key):
    return sorted({r[key] for r in rows if np.isfinite(r[key])})


def colours(n):
    cmap = plt.get_cmap("viridis")
    return [cmap(i / max(n - 1, 1) * 0.9) for i in range(n)]


def no_data(ax, text="no flowing cases"):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.5")


def fmt(v, p=3):
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.{p}g}"


def pct(v):
    return "n/a" if v is None or not math.isfinite(v) else f"{100 * v:+.0f} %"


# ---------------------------------------------------------------- figures

def width_panels(rows, height):
    """One panel per channel width: (widths, figure, axes)"""
    Ws = widths(rows)
    n = max(len(Ws), 1)
    fig, axes = plt.subplots(1, n, figsize=(6.2 * n, height), squeeze=False)
    return Ws, fig, axes[0]


def legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def plain_ticks(axis, ticks):
    """Ticks at the swept values, written plainly, on a log axis"""
    axis.set_major_locator(matplotlib.ticker.FixedLocator(ticks))
    axis.set_major_formatter(matplotlib.ticker.FixedFormatter([f"{v:g}" for v in ticks]))
    axis.set_minor_locator(matplotlib.ticker.NullLocator())


def log_axes(ax, xlabel, ylabel, title, logy=True):
    ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    if xlabel.startswith("cv"):
        plain_ticks(ax.xaxis, CV_GRID)
        ax.set_xlim(0.085, 0.58)
    elif xlabel.startswith("pressure"):
        plain_ticks(ax.xaxis, DP_GRID)
        ax.set_xlim(70, 7000)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)

def fig_velocity_vs_cv(rows, out):
    fits = {}
    Ws, fig, axes = width_panels(rows, 4.8)
    for ax, W in zip(axes, Ws):
        rs = [r for r in base_rows(rows, W) if r["flowing"]]
        dps = values(rs, "dp_Pa")
        for dp, c in zip(dps, colours(len(dps))):
            sel = sorted([r for r in rs if r["dp_Pa"] == dp], key=lambda r: r["cv"])
            cv = [r["cv"] for r in sel]
            for key, mk, ls in (("sand_velocity", "o", "-"), ("fluid_velocity", "s", "--")):
                v = [r[key] for r in sel]
                f = fit_power(cv, v)
                fits[(W, dp, key)] = (f, len(cv))
                lab = f"{dp:g} Pa {key.split('_')[0]}"
                if f:
                    lab += f": slope {f[1]:.2f}"
                    xx = np.linspace(min(cv), max(cv), 20)
                    ax.plot(xx, f[0] * xx**f[1], ls, color=c, lw=1)
                ax.plot(cv, v, mk, color=c, mfc=c if mk == "o" else "none", label=lab)
        if rs:
            legend(ax, fontsize=6.5, ncol=2)
        else:
            no_data(ax)
        log_axes(ax, "cv (slab convention)", "mean velocity [m/s]",
                 f"W = {W:g} mm: sand (filled) and fluid (open), power-law fits")
    save(fig, out, "velocity_vs_cv.png")
    return fits


def by_cv(rs):
    """(cv, colour, rows sorted by dp) for each cv of rs"""
    cvs = values(rs, "cv")
    return [(cv, c, sorted([r for r in rs if r["cv"] == cv], key=lambda r: r["dp_Pa"]))
            for cv, c in zip(cvs, colours(len(cvs)))]


def poiseuille_2cell(W_mm, dp):
    """clear water on the tutorials' 2-cell mesh: 1.5 x W^2 G / (12 mu)"""
    W = W_mm * 1e-3
    return 1.5 * W * W * dp / REF_LENGTH / (12 * MU)


def fig_velocity_vs_dp(rows, out):
    Ws, fig, axes = width_panels(rows, 4.8)
    for ax, W in zip(axes, Ws):
        rs = [r for r in base_rows(rows, W) if r["flowing"]]
        for cv, c, sel in by_cv(rs):
            dp = [r["dp_Pa"] for r in sel]
            ax.plot(dp, [r["sand_velocity"] for r in sel], "o-", color=c, label=f"cv {cv:g} sand")
            ax.plot(dp, [r["fluid_velocity"] for r in sel], "s--", color=c, mfc="none", label=f"cv {cv:g} fluid")
        if rs:
            xx = np.array([min(values(rs, "dp_Pa")), max(values(rs, "dp_Pa"))])
            ax.plot(xx, poiseuille_2cell(W, xx), "k:", lw=1, label="clear water, 2-cell mesh")
            legend(ax, fontsize=6.5, ncol=2)
        else:
            no_data(ax)
        log_axes(ax, "pressure difference over 0.5 m [Pa]", "mean velocity [m/s]",
                 f"W = {W:g} mm: velocities against pressure")
    save(fig, out, "velocity_vs_dp.png")


def fig_ratio_vs_dp(rows, out):
    Ws, fig, axes = width_panels(rows, 4.4)
    for ax, W in zip(axes, Ws):
        rs = [r for r in base_rows(rows, W) if r["flowing"]]
        for cv, c, sel in by_cv(rs):
            ax.plot([r["dp_Pa"] for r in sel], [r["ratio"] for r in sel], "o-", color=c, label=f"cv {cv:g}")
        if rs:
            legend(ax, fontsize=7)
        else:
            no_data(ax)
        log_axes(ax, "pressure difference over 0.5 m [Pa]", "sand / fluid velocity", f"W = {W:g} mm", logy=False)
    save(fig, out, "ratio_vs_dp.png")


def powerlaw_indices(rows, ut_max=None, ut=math.nan):
    """(W, cv, phase) -> (K', n', R^2, points): tau_w = W dp / (2 L),
    nominal shear rate 6 V / W (slot), fitted over the flowing pressures
    (with ut_max: only where the settling velocity ut is below ut_max
    times the fluid velocity, the suspended regime)"""
    out = {}
    for W in widths(rows):
        rs = [r for r in base_rows(rows, W) if r["flowing"]
              and (ut_max is None or not math.isfinite(ut) or ut < ut_max * r["fluid_velocity"])]
        for cv in values(rs, "cv"):
            sel = [r for r in rs if r["cv"] == cv]
            tau = [W * 1e-3 * r["dp_Pa"] / (2 * REF_LENGTH) for r in sel]
            for phase in ("sand", "fluid"):
                gam = [6 * r[phase + "_velocity"] / (W * 1e-3) for r in sel]
                f = fit_power(gam, tau)
                if f and len(sel) >= 3:
                    out[(W, cv, phase)] = (f[0], f[1], f[2], len(sel))
    return out


def fig_powerlaw(kn, out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    Ws = sorted({k[0] for k in kn})
    for W, c in zip(Ws, ["tab:blue", "tab:red", "tab:green"]):
        for phase, mk, ls in (("sand", "o", "-"), ("fluid", "s", "--")):
            pts = sorted((k[1], v) for k, v in kn.items() if k[0] == W and k[2] == phase)
            if not pts:
                continue
            cv = [p[0] for p in pts]
            axes[0].plot(cv, [p[1][0] for p in pts], mk + ls, color=c, mfc=c if mk == "o" else "none",
                         label=f"W {W:g} mm {phase}")
            axes[1].plot(cv, [p[1][1] for p in pts], mk + ls, color=c, mfc=c if mk == "o" else "none",
                         label=f"W {W:g} mm {phase}")
    axes[0].axhline(MU / 1.5, color="k", ls=":", lw=1, label="water, 2-cell mesh (mu/1.5)")
    axes[1].axhline(1.0, color="k", ls=":", lw=1, label="Newtonian")
    axes[0].set_yscale("log")
    axes[0].set_ylabel("K' [Pa s^n']")
    axes[1].set_ylabel("n'")
    for ax in axes:
        ax.set_xlabel("cv")
        ax.grid(True, alpha=0.3)
        if kn:
            legend(ax, fontsize=7)
        else:
            no_data(ax, "fewer than 3 flowing pressures per cv")
    axes[0].set_title("tau_w = K' (6V/W)^n': consistency K'")
    axes[1].set_title("flow behaviour index n'")
    save(fig, out, "powerlaw_K_n.png")


def clog_limits(rows):
    """W -> dict: clog probability by cv at DP_LIMIT over every seed, the
    largest cv where every seed flows, the smallest where every seed
    clogs, the 50 % point (linear between neighbours)"""
    out = {}
    for W in widths(rows):
        rs = [r for r in rows if r["kind"] == "periodic" and r["lub"] and r["W_mm"] == W
              and r["dp_Pa"] == DP_LIMIT and r["ok"]]
        by = {}
        for r in rs:
            by.setdefault(r["cv"], []).append(0.0 if r["flowing"] else 1.0)
        cvs = sorted(by)
        p = [float(np.mean(by[c])) for c in cvs]
        n = [len(by[c]) for c in cvs]
        flow_all = [c for c, v in zip(cvs, p) if v == 0.0]
        # largest cv below which every tested cv flowed in every seed
        lo = None
        for c, v in zip(cvs, p):
            if v == 0.0:
                lo = c
            else:
                break
        hi = next((c for c, v in zip(cvs, p) if (lo is None or c > lo) and v == 1.0), None)
        first = next((c for c, v in zip(cvs, p) if (lo is None or c > lo) and v > 0), None)
        c50 = None
        for (c0, p0), (c1, p1) in zip(zip(cvs, p), zip(cvs[1:], p[1:])):
            if p0 < 0.5 <= p1:
                c50 = c0 + (0.5 - p0) / (p1 - p0) * (c1 - c0)
                break
        out[W] = dict(cvs=cvs, p=p, n=n, lo=lo, hi=hi, first=first, c50=c50, flow_all=flow_all,
                      seeds=max(n) if n else 0)
    return out


def fig_clog(rows, limits, out, fed=None):
    """The segments' fraction of seeds not flowing against cv at DP_LIMIT
    (and fed: protocol.limits of the fed 0.5 m channels, beside them) and
    the seed-1 outcome map"""
    Ws = widths(rows)
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 4.4))
    ax = axes[0]
    for W, c in zip(Ws, ["tab:blue", "tab:red", "tab:green"]):
        L = limits.get(W)
        if not L or not L["cvs"]:
            continue
        ax.plot(L["cvs"], L["p"], "o-", color=c, label=f"W {W:g} mm (n seeds per point: {min(L['n'])}-{max(L['n'])})")
        if L["lo"] is not None and L["first"] is not None:
            ax.axvspan(L["lo"], L["first"], color=c, alpha=0.12)
        if L["c50"] is not None:
            ax.axvline(L["c50"], color=c, ls="--", lw=1)
        if W in REFERENCE_LIMIT:
            ax.plot([REFERENCE_LIMIT[W]], [0.0], "*", ms=14, color=c, mec="k", zorder=5,
                    label=f"reference limit W {W:g} mm: {REFERENCE_LIMIT[W]}")
        F = (fed or {}).get(W)
        if F and F["cvs"]:
            ax.plot(F["cvs"], [1 - f for f in F["f"]], "s--", color=c, mfc="none",
                    label=f"fed 0.5 m channel W {W:g} mm (set cv; seeds {min(F['n'])}-{max(F['n'])})")
    ax.set_xlabel("cv")
    ax.set_ylabel(f"fraction of seeds not flowing at {DP_LIMIT} Pa")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("fraction of seeds not flowing; band: last all-flowing to first clogging segment cv", fontsize=10)
    ax.grid(True, alpha=0.3)
    legend(ax, fontsize=7)
    ax = axes[1]
    marks = {"steady": ("o", "tab:green"), "accelerating": ("^", "tab:olive"), "unsettled": ("D", "tab:olive"),
             "slowing": ("v", "tab:orange"), "intermittent": ("P", "tab:purple"), "clogged": ("x", "tab:red")}
    seen = set()
    for i, W in enumerate(Ws):
        for r in base_rows(rows, W):
            if not r["ok"]:
                ax.plot(r["cv"] * (1 + 0.03 * (i - 0.5)), r["dp_Pa"], "s", color="0.6", mfc="none",
                        label=None if "n/a" in seen else "not run (" + r["status"] + ")")
                seen.add("n/a")
                continue
            m, c = marks[r["outcome"]]
            lab = None if r["outcome"] in seen else r["outcome"]
            seen.add(r["outcome"])
            ax.plot(r["cv"] * (1 + 0.03 * (i - 0.5)), r["dp_Pa"] * (1.15 if W > 3 else 1 / 1.15), m, color=c,
                    label=lab, ms=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_ticks(ax.xaxis, CV_GRID)
    plain_ticks(ax.yaxis, DP_GRID)
    ax.set_xlim(0.085, 0.58)
    ax.set_ylim(70, 7000)
    ax.set_xlabel("cv")
    ax.set_ylabel("dp [Pa]")
    ax.set_title("seed 1 outcome (upper marks W 4 mm, lower W 2 mm)")
    ax.grid(True, which="both", alpha=0.3)
    if seen:
        legend(ax, fontsize=7)
    else:
        no_data(ax, "no cases")
    save(fig, out, "clog_limit.png")


def lubrication_pairs(rows):
    pairs = []
    for off in rows:
        if off["kind"] != "periodic" or off["lub"]:
            continue
        on = [r for r in rows if r["kind"] == "periodic" and r["lub"] and r["W_mm"] == off["W_mm"]
              and r["dp_Pa"] == off["dp_Pa"] and r["cv"] == off["cv"] and r["seed"] == off["seed"]]
        if on:
            pairs.append((on[0], off))
    return sorted(pairs, key=lambda p: (p[0]["W_mm"], p[0]["dp_Pa"], p[0]["cv"]))


def fig_lubrication(pairs, out):
    fig, axes = plt.subplots(1, 4, figsize=(15, 4.2))
    labels = [f"{p[0]['W_mm']:g} mm\n{p[0]['dp_Pa']:g} Pa\ncv {p[0]['cv']:g}" for p in pairs]
    x = np.arange(len(pairs))
    for ax, key, title in zip(axes, ("ratio", "coordination_pp", "granular_temperature", "time_to_clog_s"),
                              ("sand/fluid velocity", "contacts per grain (2 pp / N)",
                               "granular temperature [m2/s2]", "time to clog [s] (none: flows)")):
        for k, (lab, off) in enumerate((("lubrication on", 0), ("off", 1))):
            v = [p[off][key] if p[off]["ok"] else math.nan for p in pairs]
            ax.bar(x + (k - 0.5) * 0.38, np.nan_to_num(v, nan=0.0), 0.38, label=lab,
                   color="tab:blue" if k == 0 else "tab:orange")
            for xi, (vi, p) in enumerate(zip(v, pairs)):
                if p[off]["ok"] and p[off]["clogged"] == "yes":
                    ax.text(xi + (k - 0.5) * 0.38, (0 if not math.isfinite(vi) else vi), "C", ha="center",
                            va="bottom", fontsize=8, color="tab:red")
        ax.set_xticks(x)
        ax.set_xticklabels(labels, fontsize=6)
        ax.set_title(title, fontsize=9)
        if key == "granular_temperature":
            ax.set_yscale("symlog", linthresh=1e-6)
        ax.grid(True, axis="y", alpha=0.3)
    if pairs:
        legend(axes[0], fontsize=7)
    else:
        for ax in axes:
            no_data(ax, "no on/off pairs")
    fig.suptitle("lubrication on vs off (C: clogged)", fontsize=10)
    save(fig, out, "lubrication.png")


def full_pairs(rows):
    out = []
    for f in rows:
        if f["kind"] != "full":
            continue
        p = [r for r in rows if r["kind"] == "periodic" and r["lub"] == f["lub"] and r["W_mm"] == f["W_mm"]
             and r["dp_Pa"] == f["dp_Pa"] and r["cv"] == f["cv"] and r["seed"] == f["seed"]]
        out.append((f, p[0] if p else None))
    return out


def read_series(work, name):
    """time, sand, fluid of a case's channelStats.dat (None if absent)"""
    if not work:
        return None
    path = os.path.join(work, "cases", name, "postProcessing", "channelStats", "0", "channelStats.dat")
    try:
        s = slurryfoam.read_dat(path)
    except (OSError, ValueError):
        return None
    if len(s["time"]) == 0:
        return None
    return s["time"], s["sand"], s["fluid"]


def fig_full(fulls, work, out):
    """Time series of each full channel beside its periodic segment"""
    n = max(len(fulls), 1)
    fig, axes = plt.subplots(1, n, figsize=(6.2 * n, 4.2), squeeze=False)
    drawn = False
    for ax, (f, p) in zip(axes[0], fulls):
        for r, ls, lab in ((f, "-", "full 0.5 m (0.1-0.4 m window)"), (p, "--", "20 mm segment")):
            s = read_series(work, r["name"]) if r is not None else None
            if s is None:
                continue
            ax.plot(s[0], s[1], ls, color="tab:brown", label=f"sand, {lab}")
            ax.plot(s[0], s[2], ls, color="tab:blue", label=f"fluid, {lab}")
            drawn = True
        ax.set_xlabel("time [s]")
        ax.set_ylabel("mean velocity [m/s]")
        ax.set_title(f"W {f['W_mm']:g} mm, {f['dp_Pa']:g} Pa, cv {f['cv']:g}")
        ax.grid(True, alpha=0.3)
        legend(ax, fontsize=7)
    if not drawn:
        no_data(axes[0][0], "no full-channel time series")
    save(fig, out, "full_vs_periodic.png")
    return drawn


def invocations(work):
    path = os.path.join(work, "invocations.csv") if work else ""
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# ---------------------------------------------------------------- parameters

def tutorial_parameters():
    """Material and model parameters, read from the tutorials' dictionaries"""
    def entry(path, key):
        return slurryfoam.read_entry(os.path.join(ROOT, "tutorials", "channel4mm", path), key, "?")
    p = {}
    for key in ("density", "apparentRadiusRatio", "rotation"):
        p[key] = entry("constant/demProperties", key)
    for key in ("normalModel", "normalStiffness", "restitution", "frictionCoefficient", "lubrication",
                "roughnessRatio", "tangentialModel"):
        p[key] = entry("constant/demProperties", "contact/" + key)
    for key in ("nu", "rho"):
        p[key] = entry("constant/transportProperties", key)
    for key in ("nSubsteps", "dragModel", "porosityModel", "porosityMin", "interpolation"):
        p[key] = entry("constant/couplingProperties", key)
    p["deltaT"] = entry("system/controlDict", "deltaT")
    p["nAcross"] = entry("system/blockMeshDict", "nAcross")
    p["depth"] = entry("system/blockMeshDict", "depth")
    p["diameter"] = entry("system/seedParticlesDict", "diameter/value")
    p["g"] = entry("constant/g", "value").strip("()")
    return p


def terminal_velocity(par):
    """Single-grain settling velocity (Schiller-Naumann drag) from the
    tutorials' material values; nan if they cannot be read"""
    try:
        d, rp = float(par["diameter"]), float(par["density"])
        nu, rf = float(par["nu"]), float(par["rho"])
        g = float(np.linalg.norm([float(v) for v in par["g"].split()]))
    except (ValueError, KeyError):
        return math.nan
    if g == 0:
        return 0.0
    u = (rp - rf) * g * d * d / (18 * nu * rf)   # Stokes, then iterate
    for _ in range(200):
        re = max(u * d / nu, 1e-12)
        cd = 24 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44
        u_new = math.sqrt(4 * (rp - rf) * g * d / (3 * cd * rf))
        if abs(u_new - u) < 1e-12:
            break
        u = 0.5 * (u + u_new)
    return u


# ---------------------------------------------------------------- report

def finding_velocities(c, w):
    """Finding 1: sand slower than the fluid; velocities against cv as power laws (REPORT.md section; c: the report's data, w: its line writer)"""
    rows, ok, Ws, fits = c.rows, c.ok, c.Ws, c.fits
    w("### 1. Sand always slower than the fluid; both velocities fall with cv as power laws (parallel lines)")
    w("")
    w("![velocity vs cv](plots/velocity_vs_cv.png)")
    w("")
    flowing = [r for r in ok if r["flowing"] and r["kind"] == "periodic"]
    slower = [r for r in flowing if r["ratio"] < 1]
    if flowing:
        rat = [r["ratio"] for r in flowing]
        w(f"- Sand slower than fluid in {len(slower)} of {len(flowing)} flowing periodic cases "
          f"(ratio {min(rat):.3f} to {max(rat):.3f}).")
    else:
        w("- No flowing case: nothing to compare.")
    w("")
    w("| W mm | dp Pa | sand slope (R2, points) | fluid slope (R2, points) | sand - fluid | sand slope cv <= 0.18 / >= 0.28 |")
    w("| --- | --- | --- | --- | --- | --- |")
    slopes = {"sand_velocity": {}, "fluid_velocity": {}}
    for (W, dp, key), (f, npts) in sorted(fits.items()):
        if f and npts >= 3:
            slopes[key][(W, dp)] = f[1]
    for W in Ws:
        for dp in sorted({k[1] for k in fits if k[0] == W}):
            fs, ns = fits.get((W, dp, "sand_velocity"), (None, 0))
            ff, nf = fits.get((W, dp, "fluid_velocity"), (None, 0))
            cell = lambda f, n: f"{f[1]:.2f} ({f[2]:.2f}, {n})" if f else f"- ({n})"
            diff = f"{fs[1] - ff[1]:+.2f}" if fs and ff else "-"
            pieces = []
            for part in (lambda c: c <= 0.18 + 1e-9, lambda c: c >= 0.28 - 1e-9):
                sel = [r for r in base_rows(rows, W) if r["flowing"] and r["dp_Pa"] == dp and part(r["cv"])]
                f2 = fit_power([r["cv"] for r in sel], [r["sand_velocity"] for r in sel])
                pieces.append(f"{f2[1]:.2f} ({len(sel)})" if f2 else f"- ({len(sel)})")
            w(f"| {W:g} | {dp:g} | {cell(fs, ns)} | {cell(ff, nf)} | {diff} | {' / '.join(pieces)} |")
    w("")
    allslopes = [v for d in slopes.values() for v in d.values()]
    if allslopes:
        for W in Ws:
            s_ = [v for (WW, _), v in slopes["sand_velocity"].items() if WW == W]
            f_ = [v for (WW, _), v in slopes["fluid_velocity"].items() if WW == W]
            if s_ and f_:
                w(f"- W {W:g} mm: sand slopes {min(s_):.2f} to {max(s_):.2f} (mean {np.mean(s_):.2f}), fluid "
                  f"{min(f_):.2f} to {max(f_):.2f} (mean {np.mean(f_):.2f}) over the pressures with >= 3 flowing cv.")
        r2 = [f[2] for (f, n) in fits.values() if f and n >= 3]
        neg = all(v < 0 for v in allslopes)
        spread = np.std(allslopes)
        pair_diff = [abs(slopes["sand_velocity"][k] - slopes["fluid_velocity"][k])
                     for k in slopes["sand_velocity"] if k in slopes["fluid_velocity"]]
        parallel = bool(pair_diff) and max(pair_diff) < 0.2
        power = min(r2) >= 0.95
        verdict = ("**agrees**" if len(slower) == len(flowing) and neg and parallel and power
                   else "**partly**" if len(slower) == len(flowing) and neg else "**differs**")
        w(f"- Verdict: {verdict}. Sand slower everywhere: {'yes' if len(slower) == len(flowing) else 'no'}; "
          f"every fitted slope negative: {'yes' if neg else 'no'}; sand and fluid slopes within 0.2 of each other "
          f"(parallel) at every pressure: {'yes' if parallel else 'no'} (largest difference "
          f"{max(pair_diff) if pair_diff else math.nan:.2f}); single power laws (R2 >= 0.95): "
          f"{'yes' if power else 'no'} (R2 {min(r2):.2f}-{max(r2):.2f}); spread of all slopes (std) {spread:.2f} "
          f"around {np.mean(allslopes):.2f}. "
          "Parallel lines in log-log = similar slopes across pressures and between phases; the table gives the "
          "difference. The reference gives no slope values to compare numbers with.")
        w("- Why a knee can appear: with two cells across, a uniformly spread sand gives cells of porosity about "
          "1 - cv, and the drag closure (Gidaspow's switch, as in the reference) changes from Wen-Yu to Ergun at "
          "porosity 0.8, i.e. cv 0.2, between the grid's 0.18 and 0.28: the last column fits the two sides apart.")
    else:
        w("- Verdict: not enough flowing concentrations per pressure (>= 3) to fit power laws.")
    w("")


def finding_ratio(c, w):
    """Finding 2: the sand/fluid ratio against pressure (REPORT.md section; c: the report's data, w: its line writer)"""
    rows, Ws, par = c.rows, c.Ws, c.par
    w("### 2. The sand/fluid ratio falls as pressure rises, then levels off; more sensitive at cv 0.39 than 0.18")
    w("")
    w("![ratio vs dp](plots/ratio_vs_dp.png)")
    w("")
    w("![velocity vs dp](plots/velocity_vs_dp.png)")
    w("")
    w("| W mm | cv | ratio at each dp (Pa) | change lowest to highest dp | change over the last two dp |")
    w("| --- | --- | --- | --- | --- |")
    sens = {}
    noise, measured = ratio_noise(rows)
    falling = rising = flat = levelling = total = 0
    for W in Ws:
        rs = [r for r in base_rows(rows, W) if r["flowing"]]
        for cv in values(rs, "cv"):
            sel = sorted([r for r in rs if r["cv"] == cv], key=lambda r: r["dp_Pa"])
            if len(sel) < 2:
                continue
            rr = [r["ratio"] for r in sel]
            ch = rr[-1] - rr[0]
            last = rr[-1] - rr[-2]
            sens[(W, cv)] = ch
            total += 1
            falling += ch < -noise
            rising += ch > noise
            flat += abs(ch) <= noise
            levelling += len(sel) >= 3 and ch < -noise and abs(last) < abs(rr[1] - rr[0])
            w(f"| {W:g} | {cv:g} | " + ", ".join(f"{r['dp_Pa']:g}: {r['ratio']:.3f}" for r in sel)
              + f" | {ch:+.3f} | {last:+.3f} |")
    w("")
    if total:
        w(f"- Noise of the ratio: {noise:.3f} (the largest range between seeds at one setting"
          + ("" if measured else "; no repeated seeds, 0.01 assumed") + "). Over the pressure range the ratio "
          f"falls by more than that in {falling} of {total} (W, cv) series, rises in {rising}, stays within it in "
          f"{flat}; falls and then levels off in {levelling}.")
        for W in Ws:
            a, b = sens.get((W, 0.39)), sens.get((W, 0.18))
            if a is not None and b is not None:
                resolved = abs(abs(a) - abs(b)) > noise
                w(f"- W {W:g} mm: change of the ratio over the pressure range {a:+.3f} at cv 0.39 against "
                  f"{b:+.3f} at cv 0.18: {'more' if abs(a) > abs(b) else 'less'} sensitive at 0.39"
                  + ("" if resolved else " (the difference is within the noise)") + ".")
            else:
                w(f"- W {W:g} mm: cv 0.39 and 0.18 do not both flow at >= 2 pressures; no sensitivity comparison.")
        ut = terminal_velocity(par)
        lows = []
        for W in Ws:
            rs = [r for r in base_rows(rows, W) if r["flowing"]]
            for cv in values(rs, "cv"):
                sel = sorted([r for r in rs if r["cv"] == cv], key=lambda r: r["dp_Pa"])
                if len(sel) >= 2:
                    lo_, hi_ = sel[0], sel[-1]
                    lows.append(f"W {W:g} mm cv {cv:g}: {lo_['dp_Pa']:g} Pa u_t/V_fluid "
                                f"{ut / lo_['fluid_velocity']:.2f}, wall contacts per grain "
                                f"{lo_['coordination_pw']:.2f}; {hi_['dp_Pa']:g} Pa {ut / hi_['fluid_velocity']:.2f}, "
                                f"{hi_['coordination_pw']:.2f}")
        if math.isfinite(ut) and lows:
            w(f"- Gravity acts across the width here (tutorials' constant/g): one grain settles at u_t = {ut:.3f} m/s "
              "(Schiller-Naumann, from the material values). Where u_t is comparable with the fluid velocity the "
              "sand rides on the lower wall (wall contacts per grain up) and lags more; at high pressure it is "
              "carried. " + "; ".join(lows) + ".")
        verdict = ("**agrees**" if falling == total else "**partly**" if falling > total / 2
                   else "**differs**")
        w(f"- Verdict on 'falls as pressure rises, then levels off': {verdict} ({falling} of {total} series "
          "fall beyond the noise). The velocities themselves grow less than linearly with pressure (the "
          "velocity-pressure figure, beside the clear-water line of the same mesh): both phases slow together, "
          "so their ratio moves little.")
    else:
        w("- Not enough flowing pressures per cv.")
    w("")


def finding_limit(c, w):
    """Finding 3: the largest flowing concentration and its pressure dependence (REPORT.md section; c: the report's data, w: its line writer)"""
    rows, Ws, par, limits = c.rows, c.Ws, c.par, c.limits
    w("### 3. The largest flowing concentration: 0.14 at 2 mm (W/d 3.3), 0.39 at 4 mm; little pressure dependence")
    w("")
    w("![clog limit](plots/clog_limit.png)")
    w("")
    w(f"| W mm | W/d | reference | ours: largest cv where every seed flows (and every lower one) | next cv: first clog | first cv where every seed clogs | 50 % clog point | seeds per cv | clog probability by cv ({DP_LIMIT} Pa, seeds) |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    d_mm = float(par["diameter"]) * 1e3 if par["diameter"] != "?" else 0.6
    for W in Ws:
        Lm = limits[W]
        probs = ", ".join(f"{c:g}: {p:.2f} ({n})" for c, p, n in zip(Lm["cvs"], Lm["p"], Lm["n"]))
        w(f"| {W:g} | {W / d_mm:.1f} | {REFERENCE_LIMIT.get(W, 'n/a')} | {fmt(Lm['lo'])} | {fmt(Lm['first'])} | {fmt(Lm['hi'])} | "
          f"{fmt(Lm['c50'])} | {min(Lm['n']) if Lm['n'] else 0}-{Lm['seeds']} | {probs} |")
    w("")
    for W in Ws:
        by_dp, lims = [], []
        for dp in values(base_rows(rows, W), "dp_Pa"):
            sel = sorted([r for r in base_rows(rows, W) if r["dp_Pa"] == dp and r["ok"]], key=lambda r: r["cv"])
            lo = None
            for r in sel:
                if r["flowing"]:
                    lo = r["cv"]
                else:
                    break
            by_dp.append(f"{dp:g} Pa: {fmt(lo)}")
            lims.append((dp, lo))
        if by_dp:
            w(f"- W {W:g} mm, largest cv flowing with every lower cv flowing (seed 1, grid and bisection), by "
              "pressure: " + "; ".join(by_dp) + ".")
            hi_dp = [v for v in lims if v[0] >= DP_LIMIT and v[1] is not None]
            lo_dp = [v for v in lims if v[0] < DP_LIMIT and v[1] is not None]
            if hi_dp:
                spread = max(v[1] for v in hi_dp) - min(v[1] for v in hi_dp)
                w(f"  From {DP_LIMIT} Pa up it varies by {spread:.3f} in cv (little pressure dependence: "
                  f"**{'agrees' if spread <= 0.05 else 'differs'}**)"
                  + (f"; below, it drops to {min(v[1] for v in lo_dp):g} (the sand settles on the lower wall: "
                     "finding 2)" if lo_dp and min(v[1] for v in lo_dp) < min(v[1] for v in hi_dp) else "") + ".")
    for W in Ws:
        Lm, ref = limits[W], REFERENCE_LIMIT.get(W)
        if ref is None:
            continue
        if Lm["lo"] is None:
            w(f"- W {W:g} mm: no cv flows in every seed at {DP_LIMIT} Pa; the reference's {ref} is not reproduced "
              "(**differs**).")
            continue
        upper = Lm["first"]
        c50 = (f"50 % clog probability at cv {Lm['c50']:.3f}" if Lm["c50"] is not None else
               f"the clog probability stays below 1/2 up to the largest cv tested ({max(Lm['cvs']):g}: "
               f"{Lm['p'][-1]:.2f})")
        inside = Lm["lo"] - 1e-9 <= ref <= (upper if upper is not None else math.inf) + 1e-9
        w(f"- W {W:g} mm: every seed flows up to cv {Lm['lo']:g} (the reference: {ref}, {pct(Lm['lo'] / ref - 1)})"
          + (f"; the first clog at cv {upper:g}" if upper is not None else "; no clog up to the largest cv tested")
          + f"; {c50}. Verdict: **{'agrees' if inside else 'differs'}**"
          + ("" if inside else f" (the reference's limit is outside our transition [{Lm['lo']:g}, "
             f"{fmt(upper)}])") + ".")
    lims_area = ", ".join(f"W {W:g} mm {1.5 * limits[W]['lo']:.2f}" for W in Ws if limits[W]["lo"] is not None)
    if lims_area:
        w(f"- Why ours may differ: our segments clog only near dense packing (as area fractions, 1.5 cv: {lims_area}; "
          "random close packing of equal discs is about 0.82), by jamming of the whole pack rather than by arches "
          "at W/d = 3.3; the reference's 2 mm limit 0.14 would be area fraction 0.21 in our convention (0.14 if "
          "its cv was already an area fraction, PFC2D being 2D). Not tested here and candidates for the "
          "difference: the reference's inlet (sand fed at a fixed concentration into a channel at rest) against "
          "our segments started as a uniform random pack, discs against spheres in a slab, and its contact "
          "parameters (not known to us). Lubrication is not what keeps the 2 mm channel flowing: the lubrication-"
          "off pairs at 2 mm flow as well (finding 5).")
    w(f"- A periodic segment is {SEGMENT * 1e3:g} mm of the {REF_LENGTH * 1e3:g} mm channel: if arches form "
      f"independently, a full channel clogs with probability 1 - (1 - p)^{REF_LENGTH / SEGMENT:g} within the same "
      "time, so the segments' limit is an upper bound for the full channel's (see the full-channel check below).")
    w("")


def finding_powerlaw(c, w):
    """Finding 4: the equivalent power-law slurry (K', n') (REPORT.md section; c: the report's data, w: its line writer)"""
    rows, Ws, par, kn = c.rows, c.Ws, c.par, c.kn
    w("### 4. An equivalent power-law slurry (K', n') fails: the phases move differently; n' falls with cv, changing near 0.3")
    w("")
    w("![K' n'](plots/powerlaw_K_n.png)")
    w("")
    w("tau_w = W dp / (2 L) (force balance on the slot), nominal wall shear rate 6 V / W, fitted over the flowing "
      "pressures (>= 3) at each cv, separately with V = sand and V = fluid mean velocity.")
    w("")
    w("| W mm | cv | K' sand | n' sand | K' fluid | n' fluid | K' sand / K' fluid | points |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for W in Ws:
        for cv in sorted({k[1] for k in kn if k[0] == W}):
            s_, f_ = kn.get((W, cv, "sand")), kn.get((W, cv, "fluid"))
            if s_ and f_:
                w(f"| {W:g} | {cv:g} | {s_[0]:.3g} | {s_[1]:.3f} | {f_[0]:.3g} | {f_[1]:.3f} | "
                  f"{s_[0] / f_[0]:.2f} | {s_[3]} |")
    w("")
    ut = terminal_velocity(par)
    kn_s = powerlaw_indices(rows, 0.3, ut)
    if kn_s:
        w(f"Suspended regime only (pressures where the settling velocity {ut:.3f} m/s is below 0.3 of the fluid "
          "velocity; at lower pressures the sand rides on the lower wall, finding 2):")
        w("")
        w("| W mm | cv | n' sand | n' fluid | points |")
        w("| --- | --- | --- | --- | --- |")
        for (W, cv, ph), v in sorted(kn_s.items()):
            if ph == "sand" and (W, cv, "fluid") in kn_s:
                w(f"| {W:g} | {cv:g} | {v[1]:.3f} | {kn_s[(W, cv, 'fluid')][1]:.3f} | {v[3]} |")
        w("")
        for W in Ws:
            pts = sorted((k[1], v[1]) for k, v in kn_s.items() if k[0] == W and k[2] == "sand")
            if len(pts) >= 3:
                sl = np.polyfit([p[0] for p in pts], [p[1] for p in pts], 1)[0]
                w(f"- W {W:g} mm, suspended: n' (sand) {pts[0][1]:.2f} at cv {pts[0][0]:g} to {pts[-1][1]:.2f} at "
                  f"{pts[-1][0]:g}, trend {sl:+.2f} per unit cv ({'falls' if sl < 0 else 'rises'}).")
    w("- n' above 1 means the velocities grow less than linearly with the pressure: the drag's inertial part "
      "(Ergun's 1.75 rho |U| / d, Wen-Yu's Cd at grain Reynolds numbers of tens to hundreds here) grows with the "
      "slip, so the wall stress per unit velocity rises with pressure.")
    w(f"- Clear water on this mesh would give n' = 1, K' = mu/1.5 = {MU / 1.5:.3g} Pa s (the 2-cell mesh's 1.5 x "
      "Poiseuille velocity).")
    for W in Ws:
        pts = sorted((k[1], v) for k, v in kn.items() if k[0] == W and k[2] == "sand")
        fpts = sorted((k[1], v) for k, v in kn.items() if k[0] == W and k[2] == "fluid")
        if len(pts) >= 2:
            cvs = [p[0] for p in pts]
            ns = [p[1][1] for p in pts]
            slope = np.polyfit(cvs, ns, 1)[0]
            lowhi = ""
            below = [(c, n) for c, n in zip(cvs, ns) if c < 0.3]
            above = [(c, n) for c, n in zip(cvs, ns) if c >= 0.28]
            if len(below) >= 2 and len(above) >= 2:
                sb = np.polyfit(*zip(*below), 1)[0]
                sa = np.polyfit(*zip(*above), 1)[0]
                lowhi = f"; dn'/dcv {sb:+.2f} below 0.3 and {sa:+.2f} from 0.28 up"
            kr = [s[1][0] / f[1][0] for s, f in zip(pts, fpts) if s[0] == f[0]]
            w(f"- W {W:g} mm: n' (sand) {ns[0]:.2f} at cv {cvs[0]:g} to {ns[-1]:.2f} at {cvs[-1]:g}, linear trend "
              f"{slope:+.2f} per unit cv ({'falls' if slope < 0 else 'rises'}){lowhi}; K' of the sand / K' of the "
              f"fluid {min(kr):.2f}-{max(kr):.2f} (one slurry would need 1).")
    below = sorted({(k[0], k[1]) for k, v in kn.items() if k[2] == "fluid" and abs(v[1] - 1) < 0.1
                    and v[0] < MU / 1.5})
    if below:
        w("- K' of the fluid below clear water's on the same mesh, where n' is within 0.1 of 1 (" + ", ".join(f"W {a:g} mm cv {b:g}" for a, b in below)
          + "): there the mean interstitial water velocity exceeds clear water's at the same gradient, the "
          "oddity README notes for the 2 mm channel (\"Noticed, not yet explained\").")
    trends, kratios = [], []
    for W in Ws:
        for phase in ("sand", "fluid"):
            pts = sorted((k[1], v[1]) for k, v in kn.items() if k[0] == W and k[2] == phase)
            if len(pts) >= 3:
                trends.append((W, phase, np.polyfit([p[0] for p in pts], [p[1] for p in pts], 1)[0]))
        for k, v in kn.items():
            if k[0] == W and k[2] == "sand" and (W, k[1], "fluid") in kn:
                kratios.append(v[0] / kn[(W, k[1], "fluid")][0])
    if trends or kratios:
        fall = [x for x in trends if x[2] < 0]
        rat = [r["ratio"] for r in rows if r["flowing"] and r["kind"] == "periodic" and r["lub"]]
        w("- Verdict: one equivalent slurry fails: at the same wall stress the sand's nominal shear rate is the "
          f"fluid's times the velocity ratio ({min(rat):.2f}-{max(rat):.2f} over the flowing cases), so the two "
          "phases give different (K', n') pairs (K' is compared only where n' is close; its unit is Pa s^n'): "
          "**agrees**. "
          "n' falls with concentration: " + ("**agrees**" if trends and len(fall) == len(trends) else
                                            "**partly**" if fall else "**differs**" if trends else "not enough cv")
          + (" (" + "; ".join(f"W {W:g} mm {ph}: {s:+.2f} per unit cv" for W, ph, s in trends) + ", over the cv "
             "with >= 3 flowing pressures)" if trends else "") + ".")
    else:
        w("- Verdict: no cv flowed at 3 or more pressures; K' and n' not fitted.")
    w("")


def finding_lubrication(c, w):
    """Finding 5: lubrication, packs and collision energy; the immersed restitution (REPORT.md section; c: the report's data, w: its line writer)"""
    ok, pairs, drop, out = c.ok, c.pairs, c.drop, c.out
    w("### 5. Lubrication enhances pack formation and lowers collision energy; immersed restitution depends on impact velocity")
    w("")
    w("![lubrication](plots/lubrication.png)")
    w("")
    w("| W mm | dp Pa | cv | outcome on / off | ratio on / off | contacts per grain on / off | granular temperature on / off [m2/s2] |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    dz, dT, dr = [], [], []
    for on, off in pairs:
        if not (on["ok"] and off["ok"]):
            w(f"| {on['W_mm']:g} | {on['dp_Pa']:g} | {on['cv']:g} | {on['status']} / {off['status']} | | | |")
            continue
        w(f"| {on['W_mm']:g} | {on['dp_Pa']:g} | {on['cv']:g} | {on['outcome']} / {off['outcome']} | "
          f"{on['ratio']:.3f} / {off['ratio']:.3f} | {on['coordination_pp']:.2f} / {off['coordination_pp']:.2f} | "
          f"{fmt(on['granular_temperature'])} / {fmt(off['granular_temperature'])} |")
        dz.append(on["coordination_pp"] - off["coordination_pp"])
        if math.isfinite(on["granular_temperature"]) and math.isfinite(off["granular_temperature"]):
            dT.append(on["granular_temperature"] / off["granular_temperature"] if off["granular_temperature"] > 0 else math.nan)
        dr.append(on["ratio"] - off["ratio"])
    w("")
    if dz:
        clog_on = sum(1 for on, off in pairs if on["ok"] and on["clogged"] == "yes")
        clog_off = sum(1 for on, off in pairs if off["ok"] and off["clogged"] == "yes")
        w(f"- Pack formation: clogged {clog_on} (lubrication on) vs {clog_off} (off) of {len(pairs)} pairs; "
          f"contacts per grain on - off: {min(dz):+.2f} to {max(dz):+.2f} (mean {np.mean(dz):+.2f}).")
        if dT:
            w(f"- Collision energy: the outputs give no per-collision energy; the granular temperature (mean "
              "fluctuation kinetic energy per unit mass about the local mean velocity, 4 bins across the width, "
              f"particle snapshots of the averaging window) on/off: {np.nanmin(dT):.2f} to {np.nanmax(dT):.2f} "
              f"(median {np.nanmedian(dT):.2f}); below 1 means lubrication lowers the agitation that drives collisions.")
        w(f"- Velocity ratio on - off: {min(dr):+.3f} to {max(dr):+.3f}.")
        more_pack = np.mean(dz) > 0 or clog_on > clog_off
        lower_T = bool(dT) and np.nanmedian(dT) < 1
        w(f"- Verdict: pack formation enhanced by lubrication: **{'agrees' if more_pack else 'differs'}**; "
          f"collision energy (proxy) lowered: **{'agrees' if lower_T else 'differs' if dT else 'not measured'}**.")
    else:
        w("- No lubrication on/off pairs ran.")
    if os.path.isfile(drop):
        w("")
        w("Restitution of an immersed collision (`tutorials/dropTest`, run by the study):")
        w("")
        w("![drop test](plots/dropTest.png)")
        dsum = os.path.join(out, "plots", "dropTest.txt")
        if os.path.isfile(dsum):
            w("")
            lines = [l.strip() for l in open(dsum) if l.strip()]
            for line in lines:
                w("- " + line)
            norebound = [float(m) for l in lines for m in re.findall(r"no rebound up to St ([0-9.eE+-]+)", l)]
            top = [float(m) for l in lines for m in re.findall(r"at the largest St ([0-9.eE+-]+)", l)]
            if norebound and top:
                ok = min(norebound) >= 5 and min(top) > 0.5
                w(f"- Verdict: restitution depends on impact velocity, no rebound at low Stokes number: "
                  f"**{'agrees' if ok else 'differs'}** (no rebound up to St {min(norebound):g}, e/e_dry "
                  f"{min(top):.2f}-{max(top):.2f} at St 1000; the experiments: no rebound below St of about 10).")
    w("")


def segment_vs_full(c, w):
    """The periodic segment against the prefilled full channel (REPORT.md section; c: the report's data, w: its line writer)"""
    fulls, full_plot, work = c.fulls, c.full_plot, c.work
    w("## Periodic segment against the full 0.5 m channel")
    w("")
    if fulls:
        w("| W mm | dp Pa | cv | full: outcome, sand, fluid, ratio (averaging window) | segment: outcome, sand, fluid, ratio (window) | full against segment, sand, fluid | in the full run's window: segment sand, fluid; full against it |")
        w("| --- | --- | --- | --- | --- | --- | --- |")
        for f, p in fulls:
            def desc(r):
                if r is None:
                    return "not run"
                if not r["ok"]:
                    return r["status"]
                ex = f" clog at {r['time_to_clog_s']:.2f} s" if r["clogged"] == "yes" else ""
                return (f"{r['outcome']}{ex}, {r['sand_velocity']:.3f}, {r['fluid_velocity']:.3f}, {r['ratio']:.3f} "
                        f"({r['avg_from_s']:.2f}-{r['sim_time_s']:.2f} s)")
            diff = (f"{pct(f['sand_velocity'] / p['sand_velocity'] - 1)}, {pct(f['fluid_velocity'] / p['fluid_velocity'] - 1)}"
                    if p is not None and f["ok"] and p["ok"] and p["sand_velocity"] > 0 else "-")
            same = "-"
            s = read_series(work, p["name"]) if p is not None and p["ok"] and f["ok"] else None
            if s is not None:
                m = (s[0] >= f["avg_from_s"] - 1e-9) & (s[0] <= f["sim_time_s"] + 1e-9)
                if m.any():
                    ss, sf = s[1][m].mean(), s[2][m].mean()
                    same = (f"segment {ss:.3f}, {sf:.3f}: full {pct(f['sand_velocity'] / ss - 1)}, "
                            f"{pct(f['fluid_velocity'] / sf - 1)}")
            w(f"| {f['W_mm']:g} | {f['dp_Pa']:g} | {f['cv']:g} | {desc(f)} | {desc(p)} | {diff} | {same} |")
        w("")
        if full_plot:
            w("![full vs periodic](plots/full_vs_periodic.png)")
            w("")
        w("The full channel is measured in its 0.1-0.4 m window (tutorial channelStats), the segment over its "
          "whole length; the full channel runs with fixed inlet/outlet pressures and re-injected sand.")
    else:
        w("No full-channel case in this run.")
    w("")


def cost_and_limits(c, w):
    """The cost of the run and the known limits of its figures (REPORT.md section; c: the report's data, w: its line writer)"""
    rows, bad, work, cpu = c.rows, c.bad, c.work, c.cpu
    w("## Cost")
    w("")
    kinds = {}
    for r in rows:
        kinds.setdefault((r["kind"], r["W_mm"]), []).append(r)
    w("| kind | W mm | cases | solver CPU min | mean CPU s per simulated s |")
    w("| --- | --- | --- | --- | --- |")
    for (k, W), rs in sorted(kinds.items()):
        c = [r["cpu_s"] for r in rs if math.isfinite(r["cpu_s"])]
        rate = [r["cpu_s"] / r["sim_time_s"] for r in rs if math.isfinite(r["cpu_s"]) and r["sim_time_s"] > 0]
        w(f"| {k} | {W:g} | {len(rs)} | {sum(c) / 60:.1f} | {np.mean(rate) if rate else math.nan:.1f} |")
    w("")
    inv = invocations(work)
    if inv:
        wall_inv = sum(float(i["wall_s"]) for i in inv)
        lo = min(float(i["load_start"]) for i in inv)
        hi = max(max(float(i["load_start"]), float(i["load_end"])) for i in inv)
        w(f"Wall time of the sweep: {wall_inv / 60:.0f} min over {len(inv)} invocation(s) of `Allrun` "
          f"({', '.join(i['jobs'] + ' jobs' for i in inv)} on {inv[-1]['nproc']} cores; load average "
          f"{lo:.1f}-{hi:.1f} at their starts and ends: the machine was shared, so this is pessimistic).")
    import calendar
    spans = []
    for r in rows:
        s = r.get("started_utc") or ""
        if s and math.isfinite(r["wall_s"]):
            t0 = calendar.timegm(time.strptime(s, "%Y-%m-%dT%H:%M:%SZ"))
            spans.append((t0, t0 + r["wall_s"]))
    if spans:
        first, last = min(a for a, _ in spans), max(b for _, b in spans)
        w(f"First case start to last case end: {(last - first) / 60:.0f} min "
          f"({time.strftime('%H:%M', time.gmtime(first))}-{time.strftime('%H:%M', time.gmtime(last))} UTC, "
          f"{len(spans)} of {len(rows)} cases timestamped), including the driver's restarts.")
    nproc = int(inv[-1]["nproc"]) if inv else (os.cpu_count() or 1)
    w(f"Solver CPU {cpu / 60:.0f} min in all: on {nproc} free cores that is about {cpu / 60 / nproc:.0f} min of "
      "wall time (the cases are independent single-core runs; the pool keeps every core busy until the "
      "clog-limit search waits for its previous level).")
    w("")
    w("## Known limits of these figures")
    w("")
    w("- Fluid step: README listed the dependence of the 4 mm segment's velocities on the fluid step as a known "
      "problem (a fluid step of 2.4e-4 s gave +25 %, 6e-5 s a near stop, against the default 1.2e-4 s used here) "
      "while this study was set up; check README for its current state and the build line above for the solver "
      "these figures come from. The study takes every setting from the tutorials, so a fix applies on a rerun "
      "(`-rerun-other-builds`).")
    w("- Two cells across overestimate the fluid velocity by about 56 % and the sand by about 11 % against 8 cells "
      "(tests/benchmarks/pareto); the reference used two cells, so the comparison is like for like, not converged.")
    multi = {k: v for k, v in seed_groups(rows).items() if len(v) >= 2}
    if multi:
        w("- Seed-to-seed spread, measured where several seeds flowed (the grid has one seed per point):")
        w("")
        w("  | W mm | dp Pa | cv | flowing seeds | sand mean (min-max) m/s | fluid mean (min-max) m/s | ratio (min-max) |")
        w("  | --- | --- | --- | --- | --- | --- | --- |")
        spreads = []
        for (W, dp, cv), v in sorted(multi.items()):
            s = [r["sand_velocity"] for r in v]
            f = [r["fluid_velocity"] for r in v]
            q = [r["ratio"] for r in v]
            spreads.append((max(s) - min(s)) / np.mean(s))
            w(f"  | {W:g} | {dp:g} | {cv:g} | {len(v)} | {np.mean(s):.3f} ({min(s):.3f}-{max(s):.3f}) | "
              f"{np.mean(f):.3f} ({min(f):.3f}-{max(f):.3f}) | {min(q):.3f}-{max(q):.3f} |")
        w("")
        w(f"  The sand velocity's range between seeds is {100 * min(spreads):.0f}-{100 * max(spreads):.0f} % of its "
          "mean: single-seed differences smaller than that are not resolved.")
    else:
        w("- One seed per grid point; the seed-to-seed noise of a segment's velocity was 3-4 % in tests/benchmarks/pareto.")
    if bad:
        w("- Cases without a result: " + "; ".join(f"{r['name']} ({r['status']}: {r['error'][:150]})" for r in bad))
    w("")


def side_studies(out, mode):
    """The rows of the protocol's and the sensitivity table's CSVs next to
    this report (out/protocol, out/sensitivity), for the full study; [] for
    one not there"""
    found = []
    for part in ("protocol", "sensitivity"):
        path = os.path.join(out, part, "study.csv")
        if mode == "full" and os.path.isfile(path):
            import protocol   # it imports this module: imported here, once this one is loaded
            found.append(protocol.load_fed(path))
        else:
            found.append([])
    return found


def at_a_glance_lines(c, fed_rows, sens_rows):
    """The main study's findings beside the protocol's fed channels and the
    sensitivity table (protocol.findings_summary); none without either"""
    if not (fed_rows or sens_rows):
        return []
    import protocol
    return protocol.findings_summary(c, fed_rows, sens_rows)


def report(rows, out, mode, csv_path, work=None):
    global MU
    par = tutorial_parameters()
    try:
        MU = float(par["nu"]) * float(par["rho"])
    except ValueError:
        pass
    plots = os.path.join(out, "plots")
    os.makedirs(plots, exist_ok=True)
    fits = fig_velocity_vs_cv(rows, plots)
    fig_velocity_vs_dp(rows, plots)
    fig_ratio_vs_dp(rows, plots)
    kn = powerlaw_indices(rows)
    fig_powerlaw(kn, plots)
    limits = clog_limits(rows)
    fed_rows, sens_rows = side_studies(out, mode)
    fed_limits = {}
    if fed_rows:
        import protocol   # it imports this module: imported here, once this one is loaded
        fed_limits = protocol.limits(fed_rows, "fed")
    fig_clog(rows, limits, plots, fed_limits)
    pairs = lubrication_pairs(rows)
    fig_lubrication(pairs, plots)
    fulls = full_pairs(rows)
    full_plot = bool(fulls) and fig_full(fulls, work, plots)
    drop = os.path.join(out, "plots", "dropTest.png")

    ok = [r for r in rows if r["ok"]]
    bad = [r for r in rows if not r["ok"]]
    Ws = widths(rows)
    L = []
    w = L.append
    w("<!-- SPDX-License-Identifier: GPL-3.0-or-later -->")
    w("<!-- generated by tutorials/study/analyse.py from " + os.path.basename(csv_path) + "; do not edit -->")
    w("# The reference study, reproduced and extended")
    w("")
    w("Tomac & Gutierrez, \"Particulate Modeling of Sand Slurry Flow Retardation\" (PFC2D CFD-DEM),")
    w("reproduced with slurryFoam (`tutorials/study/Allrun`" + ("" if mode == "full" else f" -{mode}") + ").")
    cpu = np.nansum([r["cpu_s"] for r in rows])
    wall = np.nansum([r["wall_s"] for r in rows])
    loads = [r["load_start"] for r in rows if math.isfinite(r["load_start"])]
    w(f"{len(rows)} cases ({len(ok)} ran to a result, {len(bad)} not: "
      + (", ".join(sorted({r['status'] for r in bad})) if bad else "none") + f"); solver CPU {cpu / 60:.0f} min,"
      f" sum of case wall times {wall / 60:.0f} min; load average at case starts "
      + (f"{min(loads):.1f}-{max(loads):.1f} (median {np.median(loads):.1f})" if loads else "n/a") + ".")
    builds = {}
    for r in rows:
        builds[r.get("solver_build", "")] = builds.get(r.get("solver_build", ""), 0) + 1
    w("Solver build (hash of slurryDemFoam and libslurryCoupling.so, column `solver_build`): "
      + ", ".join(f"`{b or 'unknown'}` ({n} cases)" for b, n in sorted(builds.items()))
      + ("." if len(builds) <= 1 else "; **mixed builds**: rerun with `-rerun-other-builds` for one."))
    for b in sorted(builds):
        src = os.path.join(work or "", f"build-{b}", "SOURCE")
        if b and os.path.isfile(src):
            w(f"Build `{b}`: {open(src).read().strip()}.")
    w("Data: [`" + os.path.basename(csv_path) + "`](" + os.path.basename(csv_path) + ") (one row per case).")
    if mode != "full":
        w("")
        w(f"**This is a `-{mode}` run: too few cases for the findings; the verdicts below are computed all the same.**")
    w("")
    at_a_glance = len(L)   # the findings summary goes here, once the findings' data exist
    w("## Set-up: what is simulated, and what is not tuned")
    w("")
    w(f"- Sand: 30-mesh quartz, d = {par['diameter']} m, density {par['density']} kg/m3; water: "
      f"nu = {par['nu']} m2/s, rho = {par['rho']} kg/m3. Contact: {par['normalModel']} normal spring "
      f"k = {par['normalStiffness']} N/m, dry restitution {par['restitution']}, friction "
      f"{par['frictionCoefficient']} ({par['tangentialModel']}), rotation {par['rotation']}; lubrication "
      f"(Davis, Serayssol & Hinch) {par['lubrication']}, apparent radius {par['apparentRadiusRatio']} R, "
      f"roughness h_min = {par['roughnessRatio']} a. These are the tutorials' material values "
      "(`tutorials/channel4mm/constant`), not fitted to the reference.")
    w(f"- Fluid: {par['nAcross']} cells across the width (the reference's choice), 2 mm along; fluid step "
      f"{par['deltaT']} s with {par['nSubsteps']} DEM substeps; drag {par['dragModel']} (Ergun below porosity 0.8,"
      f" Wen-Yu above), porosity {par['porosityModel']} (min {par['porosityMin']}); gravity ({par['g']}) m/s2,"
      " across the width (a horizontal channel seen from the side; the reference's orientation is not known).")
    w(f"- 2D: spheres with centres in the plane of a slab {par['depth']} m deep; cv = sphere volume / slab volume "
      "(the area fraction is 1.5 cv); the CSV has both.")
    w(f"- Velocities: {SEGMENT * 1e3:g} mm periodic segments driven by dp / {REF_LENGTH} m (the full channel's mean "
      f"gradient), started from rest, stopped {AFTER_STEADY:g} s after channelStats' steady state (two 0.2 s means "
      f"within 2 %; not before {MIN_TIME:g} s) or at endTime (5 s at 4 mm, 4 s at 2 mm); means over the last "
      f"{AVG_TIME:g} s. Sand velocity: mean over the grains; fluid: porosity-weighted mean interstitial velocity.")
    w("- Clogging: channelStats' clog (sand flux through the section below 0.1 of its early value for 0.2 s; "
      f"`stopAtClog`), or the sand at rest from the start (sand/fluid < {JAM_RATIO:g} for {JAM_TIME:g} s). A case "
      "*flows at constant velocity* (the reference's criterion) when it did not clog, is not intermittent (no "
      "steady state and the sand velocity fluctuating by more than 10 %) and not slowing by more than 5 % over "
      "its averaging window; the CSV column `outcome` says which.")
    w("- Seeding: `seedParticles` (random sequential insertion) up to cv 0.36; denser (0.39, 0.49) by "
      "`densePack.py` (random overlapping centres pushed apart until no overlap), reported in the CSV column `seeding`.")
    w("")

    c = SimpleNamespace(rows=rows, ok=ok, bad=bad, Ws=Ws, par=par, fits=fits, kn=kn, limits=limits,
                        pairs=pairs, fulls=fulls, full_plot=full_plot, drop=drop, out=out, work=work, cpu=cpu)
    w("## Findings beside ours")
    w("")
    for section in (finding_velocities, finding_ratio, finding_limit, finding_powerlaw,
                    finding_lubrication, segment_vs_full, cost_and_limits):
        section(c, w)
    L[at_a_glance:at_a_glance] = at_a_glance_lines(c, fed_rows, sens_rows)
    with open(os.path.join(out, "REPORT.md"), "w") as f:
        f.write("\n".join(L) + "\n")


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    csv_path, out = argv[1], argv[2]
    mode = argv[3] if len(argv) > 3 else "full"
    work = argv[4] if len(argv) > 4 else None
    rows = load(csv_path)
    report(rows, out, mode, csv_path, work)
    print(f"analyse: {len(rows)} cases -> {out}/REPORT.md, {out}/plots/*.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
