#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""How many grains of a 2D channel state could skip the DEM substeps of one
fluid step: the ceiling of exact free flight (src/dem FreeFlight.hpp) for
that state, with the most generous bounds, in the frame of the grains
themselves (relative motion only, as a Verlet list in the sand's moving
frame would allow).

A grain is counted isolated when, over one fluid step t,
  - every other grain stays beyond the interaction reach: the gap between
    their apparent radii exceeds |v_i - v_j| t (+ margin), and
  - both walls (y = 0 and y = W) stay beyond it: the distance to the wall
    less the apparent radius exceeds |v_y| t (+ margin).
Velocities are taken constant over the step (drag and forces ignored), so
the counts are an upper bound for what any exact scheme could freeze.

    isolation.py particlesFile [-W 4e-3] [-t 1.2e-4] [-r 1.05]

Prints the shares for margins 0, 2 % and 5 % of the apparent radius.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402


def isolated(x, v, reach, W, t, margin):
    """Boolean arrays: clear of the walls, clear of every other grain"""
    y, vy = x[:, 1], np.abs(v[:, 1])
    walls = (y - reach > vy * t + margin) & (W - y - reach > vy * t + margin)
    order = np.argsort(x[:, 0])
    xs, vs, rs = x[order], v[order], reach[order]
    near = np.zeros(len(x), bool)
    # pairs sorted along the channel: neighbours within the reach lie close
    # in this order; stop once the x gap alone exceeds the largest reach
    reachMax = 2 * reach.max() + margin
    for k in range(1, len(x)):
        dx = xs[k:, 0] - xs[:-k, 0]
        if dx.size == 0 or dx.min() > reachMax + np.abs(vs).max() * 2 * t:
            break
        d = xs[k:] - xs[:-k]
        dv = vs[k:] - vs[:-k]
        gap = np.hypot(d[:, 0], d[:, 1]) - rs[k:] - rs[:-k]
        hit = gap <= np.hypot(dv[:, 0], dv[:, 1]) * t + margin
        near[k:] |= hit
        near[:-k] |= hit
    pairs = np.ones(len(x), bool)
    pairs[order] = ~near
    return walls, pairs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("particles", help="a particles file of a 2D run (e.g. <case>/<time>/particles)")
    ap.add_argument("-W", type=float, default=4e-3, help="channel width, walls at y = 0 and W [m]")
    ap.add_argument("-t", type=float, default=1.2e-4, help="fluid step [s]")
    ap.add_argument("-r", type=float, default=1.05, help="apparent radius ratio (demProperties)")
    a = ap.parse_args()
    p = slurryfoam.read_particles(a.particles)
    x, v = p["position"][:, :2], p["velocity"][:, :2]
    reach = a.r * p["radius"]
    print(f"{a.particles}: {len(x)} grains, mean velocity ({v[:, 0].mean():.4g}, {v[:, 1].mean():.4g}) m/s, "
          f"fluid step {a.t:g} s, apparent radius ratio {a.r:g}")
    for f in (0.0, 0.02, 0.05):
        walls, pairs = isolated(x, v, reach, a.W, a.t, f * reach.mean())
        print(f"margin {f:4.0%} of the apparent radius: clear of the walls {walls.mean():.1%}, "
              f"of every grain {pairs.mean():.1%}, of both {(walls & pairs).mean():.1%}")


if __name__ == "__main__":
    main()
