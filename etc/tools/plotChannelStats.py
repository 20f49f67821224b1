#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Plot the channelStats time series of a channel case to a PNG (headless,
# matplotlib Agg). Shared by tutorials/channel2mm and tutorials/channel4mm.
#   plotChannelStats.py [caseDir] [-o out.png] [--title TEXT] [--name channelStats]
#                       [--report FRACTION]
# --report f also prints the means of the last fraction f of the rows
# (sand, fluid, their ratio, cv, sand flux) and the steady/clog lines.
# Reads postProcessing/<name>/<startTime>/<name>.dat (every start time, in
# time order, so a restarted run is one series) and marks the steady state
# (steadyState.dat) and a clog (clog.dat) when the run reported them.
# Panels: sand and fluid velocity in the window; their ratio; cv in the
# window (2D slab convention) with the 2D area fraction; sand flux through
# the section.
import argparse
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slurryfoam  # noqa: E402


def read_dat(path):
    """Column names and rows of an OpenFOAM-style .dat"""
    try:
        s = slurryfoam.read_dat(path)
    except ValueError as e:
        sys.exit(str(e))
    names = list(s)
    return names, [[float(s[n][k]) for n in names] for k in range(len(s["time"]))]


def first_data_line(path):
    """First data row of a steadyState.dat / clog.dat, or None."""
    if not os.path.exists(path):
        return None
    names, rows = read_dat(path)
    return rows[0] if rows else None


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("-o", "--output", default=None,
                    help="PNG to write (default <case>/plots/channelStats.png)")
    ap.add_argument("--title", default=None)
    ap.add_argument("--name", default="channelStats",
                    help="function object name (postProcessing/<name>)")
    ap.add_argument("--report", type=float, default=0, metavar="FRACTION",
                    help="print the means over the last FRACTION of the rows")
    a = ap.parse_args()

    dats = glob.glob(os.path.join(a.case, "postProcessing", a.name, "*", a.name + ".dat"))
    if not dats:
        sys.exit("no postProcessing/%s/*/%s.dat in %s" % (a.name, a.name, a.case))
    series = {}
    names = None
    for d in dats:
        names, rows = read_dat(d)
        for r in rows:
            series[r[0]] = r  # a restart overwrites the overlapping times
    rows = [series[t] for t in sorted(series)]
    if not rows:
        sys.exit("%s: header only, no rows yet" % dats[0])
    col = {n: [r[i] for r in rows] for i, n in enumerate(names)}
    t = col["time"]

    steady = clog = None
    for d in dats:
        steady = steady or first_data_line(os.path.join(os.path.dirname(d), "steadyState.dat"))
        clog = clog or first_data_line(os.path.join(os.path.dirname(d), "clog.dat"))

    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, col["fluid"], label="fluid (window, porosity-weighted)")
    ax[0].plot(t, col["sand"], label="sand (window mean)")
    ax[0].set_ylabel("velocity [m/s]")
    ax[1].plot(t, col["ratio"], color="C2")
    ax[1].set_ylabel("sand / fluid")
    ax[2].plot(t, col["cv"], color="C3", label="cv (slab convention)")
    if "area" in col and any(col["area"]):
        ax[2].plot(t, col["area"], color="C4", label="2D area fraction")
    ax[2].set_ylabel("concentration\nin window")
    ax[3].plot(t, col["volumeFlux"], color="C5")
    ax[3].set_ylabel("sand flux through\nsection [m$^3$/s]")
    ax[3].set_xlabel("time [s]")
    for x in ax:
        x.grid(True, alpha=0.3)
    if steady:
        for x in ax:
            x.axvline(steady[0], color="k", ls="--", lw=0.8)
        ax[0].text(steady[0], ax[0].get_ylim()[1], " steady", va="top", fontsize=8)
    if clog:
        for x in ax:
            x.axvline(clog[0], color="r", ls=":", lw=1.2)
        ax[0].text(clog[0], ax[0].get_ylim()[1], " clog", va="top", color="r", fontsize=8)
    ax[0].legend(loc="lower right", fontsize=8)
    ax[2].legend(loc="lower right", fontsize=8)
    case = os.path.basename(os.path.abspath(a.case))
    fig.suptitle(a.title or "%s: channelStats" % case)
    fig.tight_layout()
    out = a.output or os.path.join(a.case, "plots", "channelStats.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=100)
    print("wrote %s (%d rows, t = %g to %g s)" % (out, len(rows), t[0], t[-1]))
    if a.report > 0:
        report(col, a.report, steady, clog)


def report(col, fraction, steady, clog):
    t = col["time"]
    n = max(1, int(round(fraction*len(t))))
    mean = lambda k: sum(col[k][-n:])/n
    sand, fluid = mean("sand"), mean("fluid")
    print("window means over the last %d rows (t = %g to %g s): sand %.4g m/s, "
          "fluid %.4g m/s, sand/fluid %.4g (ratio of the means), cv %.4g, "
          "sand flux %.4g m3/s (%.4g grains/s)"
          % (n, t[-n], t[-1], sand, fluid, sand/fluid if fluid else float("nan"),
             mean("cv"), mean("volumeFlux"), mean("particleFlux")))
    if steady:
        print("steady state at t = %g s: sand %.4g m/s, fluid %.4g m/s, ratio %.4g"
              % tuple(steady[:4]))
    else:
        print("no steady state reported by t = %g s" % t[-1])
    print("clog at t = %g s" % clog[0] if clog else "no clog reported by t = %g s" % t[-1])


if __name__ == "__main__":
    main()
