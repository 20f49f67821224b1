#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plot e/e_dry against St for demDropTest CSV files, with the master curve
exp(-35/St) (Legendre et al. 2005) and the no-rebound limit St ~ 10 of
Joseph et al. 2001.

    plotDropTest.py OUT.png CSV=LABEL [CSV=LABEL ...]
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend choice)


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return ([float(r["St"]) for r in rows], [float(r["e_over_e_dry"]) for r in rows])


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        sys.exit(__doc__)
    out, series = argv[0], [a.split("=", 1) for a in argv[1:]]

    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    st = [10 ** (k / 100) for k in range(-10, 311)]
    ax.plot(st, [math.exp(-35 / s) for s in st], "k-", lw=1.5,
            label=r"$\exp(-35/St)$ (Legendre et al. 2005)")
    band = [s for s in st if 30 <= s <= 1000]
    ax.fill_between(band, [math.exp(-35 / s) - 0.15 for s in band],
                    [min(1.0, math.exp(-35 / s) + 0.15) for s in band], color="0.85",
                    label=r"$\pm 0.15$, $30 \leq St \leq 1000$ (checked)")
    for (path, label), marker in zip(series, "os^dv"):
        x, y = read_series(path)
        ax.plot(x, y, marker, ls="--", lw=0.8, ms=5, mfc="none", label=label)

    ax.axvspan(st[0], 10, color="tab:red", alpha=0.08)
    ax.annotate("no rebound below St ~ 10\n(Joseph et al. 2001)", xy=(10, 0.05),
                xytext=(1.2, 0.45), fontsize=9,
                arrowprops=dict(arrowstyle="->", color="tab:red"))
    ax.set_xscale("log")
    ax.set_xlim(st[0], st[-1])
    ax.set_ylim(-0.03, 1.05)
    ax.set_xlabel(r"Stokes number $St = \rho_p d v / (9 \mu)$")
    ax.set_ylabel(r"$e / e_{dry}$")
    ax.set_title("Immersed sphere-wall impact, lubrication contact model (demDropTest)",
                 fontsize=10)
    ax.grid(True, which="both", lw=0.3, color="0.8")
    ax.legend(loc="upper left", fontsize=8, framealpha=0.9, bbox_to_anchor=(0.0, 0.93))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plotDropTest: written {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
