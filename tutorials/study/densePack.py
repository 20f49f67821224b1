# SPDX-License-Identifier: GPL-3.0-or-later
"""Random dense packs of equal spheres in a 2D channel, for concentrations
that seedParticles' random sequential insertion cannot reach (it stops near
area fraction 0.547, cv 0.365 in the slab convention).

Method: centres are drawn uniformly at random (overlaps allowed) with the
same wall clearance as seedParticles (centre at least one radius from each
wall), then pushed apart by repeated half-overlap displacements along the
centre line (and away from the walls) until no pair overlaps by more than
1e-6 of a diameter; periodic along x when the channel is periodic. The
particle count is seedParticles' (cv times the region volume over one
sphere's volume, rounded). Same seed, same pack. Velocities start at zero.

    densePack.py W L depth d cv seed periodic(0|1) outFile
"""
import sys

import numpy as np

GAP = 1e-6          # relative clearance kept between surfaces (of d)
MAX_SWEEPS = 40000


class PackError(RuntimeError):
    """The concentration cannot be packed by this method"""


def particle_count(W, L, depth, d, cv):
    return int(round(cv * W * L * depth / (np.pi / 6 * d**3)))


def pack(W, L, depth, d, cv, seed, periodic):
    """Centres (n x 3) of a non-overlapping random pack at cv"""
    n = particle_count(W, L, depth, d, cv)
    r = d / 2
    area = n * np.pi * r**2 / (W * L)
    # densest arrangement of discs in the plane: hexagonal, 0.9069; narrow
    # channels hold less (the rows must fit the width)
    if area >= 0.9069:
        raise PackError(f"cv {cv} is area fraction {area:.3f}, above the densest packing of discs (0.9069)")
    rng = np.random.default_rng(seed)
    ylo, yhi = r * (1 + GAP), W - r * (1 + GAP)
    if yhi <= ylo:
        raise PackError(f"channel width {W} m narrower than one diameter {d} m")
    x = rng.uniform(0, L, n) if periodic else rng.uniform(r * (1 + GAP), L - r * (1 + GAP), n)
    y = rng.uniform(ylo, yhi, n)
    contact = d * (1 + 2 * GAP)
    iu = np.triu_indices(n, 1)
    for sweep in range(MAX_SWEEPS):
        dx = x[:, None] - x[None, :]
        if periodic:
            dx -= L * np.round(dx / L)
        dy = y[:, None] - y[None, :]
        dist = np.hypot(dx, dy)
        np.fill_diagonal(dist, np.inf)
        overlap = np.clip(contact - dist, 0, None)
        worst = overlap[iu].max() if n > 1 else 0.0
        if worst <= 1e-6 * d:
            break
        # each particle moves by half of every overlap, away from the other
        # (a small random jitter breaks symmetric deadlocks)
        with np.errstate(invalid="ignore", divide="ignore"):
            push = np.where(dist > 0, 0.5 * overlap / dist, 0.0)
        x += (push * dx).sum(axis=1)
        y += (push * dy).sum(axis=1)
        if sweep % 50 == 49:
            jitter = 1e-3 * d
            x += rng.uniform(-jitter, jitter, n)
            y += rng.uniform(-jitter, jitter, n)
        y = np.clip(y, ylo, yhi)
        if periodic:
            x %= L
        else:
            x = np.clip(x, r * (1 + GAP), L - r * (1 + GAP))
    else:
        raise PackError(
            f"cv {cv} (area fraction {area:.3f}, {n} spheres of {d} m in {W} x {L} m): "
            f"still overlapping by {worst / d:.2e} d after {MAX_SWEEPS} sweeps; too dense for a random pack here")
    return np.column_stack([x, y, np.full(n, depth / 2)])


def write_particles(path, centres, d):
    n = len(centres)
    lines = [
        "/*--------------------------------*- C++ -*----------------------------------*\\",
        "  slurryFoam tutorials/study/densePack.py     SPDX-License-Identifier: GPL-3.0-or-later",
        "\\*---------------------------------------------------------------------------*/",
        "FoamFile", "{", "    version     2.0;", "    format      ascii;",
        "    class       dictionary;", '    location    "0";', "    object      particles;", "}",
        "", f"nParticles      {n};", f"nextId          {n};", "",
        f"id              List<label> {n}", "("]
    lines += [str(i) for i in range(n)]
    lines += [");", "", f"position        List<vector> {n}", "("]
    lines += [f"({p[0]:.17g} {p[1]:.17g} {p[2]:.17g})" for p in centres]
    lines += [");", "", f"velocity        List<vector> {n}", "("]
    lines += ["(0 0 0)"] * n
    lines += [");", "", f"angularVelocity List<vector> {n}", "("]
    lines += ["(0 0 0)"] * n
    lines += [");", "", f"radius          List<scalar> {n}", "("]
    lines += [f"{d / 2:.17g}"] * n
    lines += [");", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def main(argv):
    if len(argv) != 9:
        sys.stderr.write(__doc__)
        return 2
    W, L, depth, d, cv = (float(a) for a in argv[1:6])
    seed, periodic, out = int(argv[6]), argv[7] == "1", argv[8]
    try:
        centres = pack(W, L, depth, d, cv, seed, periodic)
    except PackError as e:
        sys.stderr.write(f"densePack: {e}\n")
        return 1
    write_particles(out, centres, d)
    area = len(centres) * np.pi * (d / 2)**2 / (W * L)
    print(f"densePack: {len(centres)} spheres, cv {cv}, area fraction {area:.4f}, seed {seed}, {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
