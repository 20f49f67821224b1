#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Independent check of a particle file written by seedParticles in a 2D
plane channel [0, L] x [0, W] x [0, depth] (walls at y = 0 and y = W, empty
z): the format contract, the concentration (slab convention: sphere volume
over L W depth), no overlaps (across the x-period with --periodic), no wall
overlap, centres inside the mesh on the mid-plane, diameters within range.
Prints the figures; exit code 0 when every check holds."""
import argparse
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("file")
p.add_argument("--L", type=float, required=True)
p.add_argument("--W", type=float, required=True)
p.add_argument("--depth", type=float, required=True)
p.add_argument("--cv", type=float, required=True, help="requested cv")
p.add_argument("--tol", type=float, default=1.0, help="cv tolerance, %% of cv")
p.add_argument("--dmin", type=float, help="smallest allowed diameter")
p.add_argument("--dmax", type=float, help="largest allowed diameter")
p.add_argument("--periodic", action="store_true", help="x-periodic channel")
p.add_argument("--xmin", type=float, default=-math.inf, help="region box")
p.add_argument("--xmax", type=float, default=math.inf, help="region box")
a = p.parse_args()
# The region: the box clipped to the channel
x0, x1 = max(a.xmin, 0.0), min(a.xmax, a.L)

text = open(a.file).read()
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


check(re.search(r"class\s+dictionary;", text) is not None, "class dictionary")
check(re.search(r"object\s+particles;", text) is not None, "object particles")
# The contract: every list written out in full, `key List<T> N (` and one
# item a line, never OpenFOAM's short N(...) or uniform N{...} forms
for key, kind in (("id", "label"), ("position", "vector"), ("velocity", "vector"),
                  ("angularVelocity", "vector"), ("radius", "scalar")):
    check(re.search(r"^%s\s+List<%s>\s+\d+\s*\n\(\n" % (key, kind), text, re.M) is not None,
          "entry %s List<%s> N (...) missing or not written out" % (key, kind))
try:
    particles = slurryfoam.read_particles(a.file)
except ValueError as e:
    sys.exit("FAILED: %s" % e)
n = particles.get("nParticles")
check(isinstance(n, int), "entry nParticles missing")
n = n if isinstance(n, int) else -1
check(particles.get("nextId") == n, "nextId != nParticles")
ids = particles["id"].tolist()
pos = [tuple(x) for x in particles["position"].tolist()]
omega = particles.get("angularVelocity")
check(omega is not None and len(omega) == n, "angularVelocity missing or not of nParticles items")
rad = particles["radius"].tolist()
check(ids == list(range(n)), "ids are not 0..N-1")
check(omega is not None and not omega.any(), "angularVelocity not zero")

# Concentration, slab convention, and the 2D area fraction
V = (x1 - x0) * a.W * a.depth
solid = sum(4.0 / 3.0 * math.pi * r**3 for r in rad)
cv = solid / V
area = sum(math.pi * r * r for r in rad) / ((x1 - x0) * a.W)
err = 100.0 * (cv - a.cv) / a.cv
print("particles %d, cv %.6f (requested %.6f, error %+.3f%%, tolerance %g%%),"
      " 2D area fraction %.6f, solid volume %.6g m3"
      % (n, cv, a.cv, err, a.tol, area, solid))
check(abs(err) <= a.tol, "cv %.6f off the requested %.6f by %+.3f%%" % (cv, a.cv, err))

# Diameters
dmin = 2 * min(rad) if rad else 0
dmax = 2 * max(rad) if rad else 0
print("diameter min %.6g max %.6g m" % (dmin, dmax))
if a.dmin is not None:
    check(dmin >= a.dmin, "diameter %.9g below min %.9g" % (dmin, a.dmin))
if a.dmax is not None:
    check(dmax <= a.dmax, "diameter %.9g above max %.9g" % (dmax, a.dmax))

# Inside the mesh, on the mid-plane, clear of the walls (and of the open
# inlet/outlet unless periodic)
eps = 1e-12
worstWall = math.inf
for (x, y, z), r in zip(pos, rad):
    worstWall = min(worstWall, (y - r) / r, (a.W - y - r) / r)
    check(abs(z - 0.5 * a.depth) <= eps * a.depth, "centre off the mid-plane z %.17g" % z)
    if a.periodic and (x0, x1) == (0.0, a.L):
        check(0 <= x <= a.L, "centre x %.17g outside [0, L]" % x)
    else:
        check(x - r >= x0 - eps * r and x + r <= x1 + eps * r,
              "sphere at x %.17g crosses the region's or the mesh's end" % x)
if pos:
    print("smallest wall gap %.3g radii" % worstWall)
check(worstWall >= -eps, "a sphere overlaps a wall (gap %.3g radii)" % worstWall)

# Overlaps: sweep in x, with the periodic images near the ends
pts = [(x, y, r, i) for i, ((x, y, z), r) in enumerate(zip(pos, rad))]
reach = 2 * max(rad) if rad else 0
if a.periodic:
    pts += [(x + a.L, y, r, i) for x, y, r, i in pts if x < reach]
    pts += [(x - a.L, y, r, i) for x, y, r, i in pts if a.L - reach < x <= a.L]
pts.sort()
worst = math.inf
for k, (x, y, r, i) in enumerate(pts):
    for x2, y2, r2, j in pts[k + 1:]:
        if x2 - x >= reach:
            break
        if i == j:
            continue
        gap = math.hypot(x2 - x, y2 - y) / (r + r2) - 1
        worst = min(worst, gap)
if len(pts) > 1:
    print("smallest pair gap %.3g (fraction of the sum of radii)" % worst)
check(worst >= -eps, "two spheres overlap (gap %.3g)" % worst)

for f in failures[:10]:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
