#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# The space-time picture of a channel run from the channelProfile function
# object (src/coupling/functionObjects/channelProfile): position along the
# channel against time coloured by cv (top) and by the sand's mean velocity
# (bottom), the front on top of both. Headless (matplotlib Agg).
#   plotChannelProfile.py [caseDir] [-o out.png] [--name channelProfile] [--title TEXT]
# Reads postProcessing/<name>/<startTime>/<name>.dat and sandVelocity.dat
# (every start time, in time order: a restarted run is one picture).
import argparse
import glob
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    """Bin centres (the '# centres' header line) and the rows."""
    centres, rows = None, []
    for line in open(path):
        if line.startswith("# centres"):
            centres = [float(w) for w in line.split()[2:]]
        elif line.strip() and not line.startswith("#"):
            rows.append([float(w) for w in line.split()])
    return centres, rows


def series(case, name, file):
    paths = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", file)),
                   key=lambda p: float(os.path.basename(os.path.dirname(p))))
    centres, rows = None, []
    for p in paths:
        c, r = read(p)
        centres = centres or c
        rows += [row for row in r if not rows or row[0] > rows[-1][0]]
    return centres, rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("-o", "--output", default=None)
    ap.add_argument("--name", default="channelProfile")
    ap.add_argument("--title", default=None)
    a = ap.parse_args()
    centres, rows = series(a.case, a.name, a.name + ".dat")
    _, vrows = series(a.case, a.name, "sandVelocity.dat")
    if not rows:
        raise SystemExit("no rows in postProcessing/%s" % a.name)
    t = [r[0] for r in rows]
    front = [r[1] for r in rows]
    ds = centres[1] - centres[0] if len(centres) > 1 else 1.0
    extent = [t[0], t[-1], centres[0] - ds / 2, centres[-1] + ds / 2]
    cv = list(map(list, zip(*[r[3:] for r in rows])))
    vel = list(map(list, zip(*[r[1:] for r in vrows])))
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for axis, data, label, cmap in ((ax[0], cv, "cv (sphere volume / bin volume)", "viridis"),
                                    (ax[1], vel, "sand velocity along the channel [m/s]", "magma")):
        im = axis.imshow(data, origin="lower", aspect="auto", extent=extent, cmap=cmap,
                         interpolation="nearest")
        axis.plot(t, front, "w-", lw=1.2, label="front")
        axis.set_ylabel("x [m]")
        fig.colorbar(im, ax=axis, label=label)
        axis.legend(loc="upper left", fontsize=8)
    ax[1].set_xlabel("t [s]")
    ax[0].set_title(a.title or "channelProfile: %s" % os.path.abspath(a.case))
    out = a.output or os.path.join(a.case, "plots", "channelProfile.png")
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote %s (%d rows, t = %g to %g s, front %.4g m at the end)" % (out, len(rows), t[0], t[-1], front[-1]))


if __name__ == "__main__":
    main()
