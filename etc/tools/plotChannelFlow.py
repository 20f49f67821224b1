#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# The picture of a channel run along the channel (headless, matplotlib Agg):
#   - x against t coloured by cv (channelProfile's channelProfile.dat), the
#     packs of channelFlowState (packs.dat) outlined, the front on top;
#   - x against t coloured by the sand's mean velocity (sandVelocity.dat);
#   - the front's position and the travelled length over time
#     (channelFlowState's .dat; channelProfile's front without it), the
#     time the front reached the outlet and the clog marked;
# and prints channelFlowState's one-line classification (the summary of its
# flowState file): state, front position or the clog's place and time,
# travelled length.
#   plotChannelFlow.py [caseDir] [-o out.png] [--profile channelProfile]
#                      [--state channelFlowState] [--title TEXT]
# Reads every start time's files in time order (a restarted run is one
# picture); a case without channelFlowState gets the pictures alone.
import argparse
import glob
import os
import sys
import textwrap

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slurryfoam  # noqa: E402


def start_dirs(case, name):
    """postProcessing/<name>/<startTime> folders in time order"""
    dirs = glob.glob(os.path.join(case, "postProcessing", name, "*"))
    out = []
    for d in dirs:
        try:
            out.append((float(os.path.basename(d)), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


def read_bins(path):
    """Bin centres (the '# centres' header line) and the rows of a
    channelProfile file (its header names a range of columns, so not
    slurryfoam.read_dat)"""
    centres, rows = None, []
    for line in open(path):
        if line.startswith("# centres"):
            centres = [float(w) for w in line.split()[2:]]
        elif line.strip() and not line.startswith("#"):
            try:
                rows.append([float(w) for w in line.split()])
            except ValueError:
                pass  # a line being written
    n = max((len(r) for r in rows), default=0)
    return centres, [r for r in rows if len(r) == n]


def series(case, name, file):
    centres, rows = None, []
    for d in start_dirs(case, name):
        path = os.path.join(d, file)
        if not os.path.isfile(path):
            continue
        c, r = read_bins(path)
        centres = centres or c
        rows += [row for row in r if not rows or row[0] > rows[-1][0]]
    return centres, np.array(rows)


def flow_state(case, name):
    """channelFlowState's columns (time-ordered), packs and flowState
    entries of the latest start time, or Nones"""
    cols, packs, state = None, [], None
    for d in start_dirs(case, name):
        dat = os.path.join(d, name + ".dat")
        if os.path.isfile(dat):
            c = slurryfoam.read_dat(dat)
            if cols is None:
                cols = c
            else:
                keep = c["time"] > cols["time"][-1]
                cols = {k: np.concatenate([cols[k], c[k][keep]]) for k in cols}
        p = os.path.join(d, "packs.dat")
        if os.path.isfile(p) and os.path.getsize(p):
            t = slurryfoam.read_dat(p)
            packs += [{k: t[k][i] for k in t} for i in range(len(t["time"]))]
        s = os.path.join(d, "flowState")
        if os.path.isfile(s):
            state = slurryfoam.read_dictionary(s)
    return cols, packs, state


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("-o", "--output", default=None,
                    help="PNG to write (default <case>/plots/channelFlow.png)")
    ap.add_argument("--profile", default="channelProfile", help="channelProfile's name")
    ap.add_argument("--state", default="channelFlowState", help="channelFlowState's name")
    ap.add_argument("--title", default=None)
    a = ap.parse_args()
    centres, cv = series(a.case, a.profile, a.profile + ".dat")
    _, vel = series(a.case, a.profile, "sandVelocity.dat")
    if not len(cv):
        sys.exit("no rows in %s/postProcessing/%s" % (a.case, a.profile))
    cols, packs, state = flow_state(a.case, a.state)
    t = cv[:, 0]
    ds = centres[1] - centres[0] if len(centres) > 1 else 1.0
    x0, x1 = centres[0] - ds / 2, centres[-1] + ds / 2
    extent = [t[0], t[-1], x0, x1]
    tf, front = (cols["time"], cols["front"]) if cols else (t, cv[:, 1])

    # a column for the colour bars, so that the three time axes line up
    fig, grid = plt.subplots(3, 2, figsize=(8, 10), sharex="col",
                             gridspec_kw={"width_ratios": [40, 1]})
    ax = grid[:, 0]
    grid[2, 1].axis("off")
    for axis, bar, data, label, cmap in (
            (ax[0], grid[0, 1], cv[:, 3:].T, "cv (sphere volume / bin volume)", "viridis"),
            (ax[1], grid[1, 1], vel[:, 1:].T, "sand velocity along the channel [m/s]", "magma")):
        im = axis.imshow(data, origin="lower", aspect="auto", extent=extent, cmap=cmap,
                         interpolation="nearest")
        axis.plot(tf, front, "w-", lw=1.2, label="front")
        axis.set_ylabel("x [m]")
        fig.colorbar(im, cax=bar, label=label)
    for k, p in enumerate(packs):
        end = p["released"] if p["released"] >= 0 else t[-1]
        ax[0].add_patch(plt.Rectangle((p["time"], p["from"]), end - p["time"], p["length"],
                                      fill=False, ec="red" if p["clog"] else "orange", lw=1.2,
                                      label=("clog" if p["clog"] else "pack") if k < 2 else None))
    for axis in ax[:2]:
        axis.legend(loc="upper left", fontsize=8)
    ax[2].plot(tf, front, label="front")
    if cols:
        ax[2].plot(cols["time"], cols["travelled"] + x0, "--", label="travelled (furthest front)")
    if state and float(state.get("frontAtOutlet", -1)) >= 0:
        ax[2].axvline(float(state["frontAtOutlet"]), color="g", lw=0.8, label="front at the outlet")
    if state and float(state.get("clogFormed", -1)) >= 0:
        ax[2].axvline(float(state["clogFormed"]), color="r", lw=0.8, label="clog formed")
    ax[2].set_xlim(t[0], t[-1])
    ax[2].set_ylim(x0, x1)
    ax[2].set_ylabel("front x [m]")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="lower right", fontsize=8)
    title = a.title or "channel: %s" % os.path.abspath(a.case)
    if state:
        title += "\n" + "\n".join(textwrap.wrap(state["summary"].strip('"'), 95))
    ax[0].set_title(title, fontsize=9)
    out = a.output or os.path.join(a.case, "plots", "channelFlow.png")
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote %s (%d rows, t = %g to %g s, front %.4g m at the end)" % (out, len(t), t[0], t[-1], front[-1]))
    if state:
        print("flow state: " + state["summary"].strip('"'))


if __name__ == "__main__":
    main()
