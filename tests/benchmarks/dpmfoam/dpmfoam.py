#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of tests/benchmarks/dpmfoam/run (standard library; slurryFoam's
particles file through etc/python/slurryfoam.py).

  dpmfoam.py contact [key=value ...]   constant/contactParameters for DPMFoam
  dpmfoam.py positions PARTICLES OUT   slurryFoam <time>/particles -> positions
  dpmfoam.py slurry CASE TIME          mean sand / fluid x-velocity, slurryDemFoam
  dpmfoam.py dpm CASE TIME             the same for DPMFoam
  dpmfoam.py subcycles LOG             DPMFoam collision subcycles per fluid step
  dpmfoam.py loop LOG                  time-loop CPU and wall s per simulated s
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "python"))
import slurryfoam  # noqa: E402

NUM = r"[-+0-9.eE]+"
VEC = re.compile(r"\(\s*(" + NUM + r")\s+(" + NUM + r")\s+(" + NUM + r")\s*\)")


def restitution(c):
    """Restitution of x'' = -x - c x^(1/4) x', x(0) = 0, x'(0) = 1 (RK4).

    This is OpenFOAM's spring-slider-dashpot normal force with b = 1,
    F = kN d + alpha sqrt(M kN) d^(1/4) d', in units of the undamped
    contact (time sqrt(M/kN), overlap v sqrt(M/kN)), with
    c = alpha (v sqrt(M/kN))^(1/4)."""
    def acc(x, v):
        return -x - c*max(x, 0.0)**0.25*v
    x, v, h = 0.0, 1.0, 1e-4
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + 0.5*h*k1v, acc(x + 0.5*h*k1x, v + 0.5*h*k1v)
        k3x, k3v = v + 0.5*h*k2v, acc(x + 0.5*h*k2x, v + 0.5*h*k2v)
        k4x, k4v = v + h*k3v, acc(x + h*k3x, v + h*k3v)
        xn = x + h*(k1x + 2*k2x + 2*k3x + k4x)/6
        vn = v + h*(k1v + 2*k2v + 2*k3v + k4v)/6
        if xn <= 0.0 and v < 0.0:
            return -vn
        x, v = xn, vn


def cFor(e):
    lo, hi = 0.0, 10.0
    for _ in range(50):
        mid = 0.5*(lo + hi)
        if restitution(mid) > e:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def contact(args):
    p = dict(k=1e4, e=0.9, mu=0.5, d=6e-4, rho=2650.0, nu=0.3,
             dt=1.2e-6, fluidDt=1.2e-4, impact=0.05, umax=0.3)
    for a in args:
        key, val = a.split("=")
        p[key] = float(val)
    k, d, nu = p["k"], p["d"], p["nu"]
    m = p["rho"]*math.pi/6*d**3
    # Pair: kN = 4/3 sqrt(R) E*, R = d/4 (two equal spheres),
    # E* = E/(2(1 - nu^2))  ->  E of the particles.
    EstarPair = k/(4.0/3.0*math.sqrt(d/4))
    Ep = 2*(1 - nu*nu)*EstarPair
    # Wall: kN = 4/3 sqrt(r) E*, r = d/2, 1/E* = (1-nu^2)/Ep + (1-nu^2)/Ew
    EstarWall = k/(4.0/3.0*math.sqrt(d/2))
    Ew = (1 - nu*nu)/(1/EstarWall - (1 - nu*nu)/Ep)
    c = cFor(p["e"])
    v = p["impact"]
    pairAlpha = c/(v*math.sqrt(0.5*m/k))**0.25
    wallAlpha = c/(v*math.sqrt(m/k))**0.25
    # OpenFOAM's subcycle count (Hertz contact time estimate), pair and
    # wall; choose the resolution steps that give fluidDt/dt at umax.
    target = p["fluidDt"]/p["dt"]
    u = p["umax"]
    dtPair = 5.429675*(d/4)*(p["rho"]/(EstarPair*math.sqrt(2*u)))**0.4
    dtWall = 5.429675*(d/2)*(p["rho"]/(EstarWall*math.sqrt(u)))**0.4
    steps = target*min(dtPair, dtWall)/p["fluidDt"]
    print("// written by tests/benchmarks/dpmfoam/dpmfoam.py contact " + " ".join(args))
    print("// linear k = %g N/m, e = %g at %g m/s impact, mu = %g, d = %g m" % (k, p["e"], v, p["mu"], d))
    print("diameter                 %.6g;" % d)
    print("poissonsRatio            %.6g;" % nu)
    print("particleYoungsModulus    %.8g;   // pair kN = %.6g N/m" % (Ep, 4.0/3.0*math.sqrt(d/4)*EstarPair))
    print("wallYoungsModulus        %.8g;   // wall kN = %.6g N/m" % (Ew, 4.0/3.0*math.sqrt(d/2)*EstarWall))
    print("pairAlpha                %.6g;   // c = %.5g" % (pairAlpha, c))
    print("wallAlpha                %.6g;" % wallAlpha)
    print("restitution              %.6g;" % p["e"])
    print("friction                 %.6g;" % p["mu"])
    print("collisionResolutionSteps %.6g;   // %g subcycles at |U|max = %g m/s" % (steps, target, u))


def vectorsIn(text):
    return [(float(a), float(b), float(c)) for a, b, c in VEC.findall(text)]


def internalVectors(path):
    text = open(path).read()
    body = text.split("internalField", 1)[1].split("boundaryField", 1)[0]
    m = re.match(r"\s*uniform\s*" + VEC.pattern, body)
    if m:
        return None, tuple(float(g) for g in m.groups())
    return vectorsIn(body), None


def internalScalars(path):
    text = open(path).read()
    body = text.split("internalField", 1)[1].split("boundaryField", 1)[0]
    m = re.match(r"\s*uniform\s+(" + NUM + ")", body)
    if m:
        return None, float(m.group(1))
    inner = body[body.index("(") + 1:body.rindex(")")]
    return [float(x) for x in inner.split()], None


def fluidMeans(U, eps):
    """Cell mean of Ux and the fluid-volume weighted mean sum(eps Ux)/sum(eps)
    (the cells of the channel mesh are equal)."""
    vals, uni = internalVectors(U)
    if vals is None:
        return uni[0], uni[0]
    ux = [v[0] for v in vals]
    mean = sum(ux)/len(ux)
    try:
        e, euni = internalScalars(eps)
    except (OSError, IndexError, ValueError):
        return mean, float("nan")
    if e is None:
        e = [euni]*len(ux)
    return mean, sum(a*b for a, b in zip(e, ux))/sum(e)


def slurry(case, time):
    v = [tuple(x) for x in slurryfoam.read_particles("%s/%s/particles" % (case, time))["velocity"].tolist()]
    sand = sum(x[0] for x in v)/len(v)
    mean, weighted = fluidMeans("%s/%s/U" % (case, time), "%s/%s/porosity" % (case, time))
    print(len(v), sand, mean, weighted, max(math.sqrt(x[0]**2 + x[1]**2 + x[2]**2) for x in v))


def dpm(case, time):
    v = vectorsIn(open("%s/%s/lagrangian/kinematicCloud/U" % (case, time)).read().split("\n(", 1)[1])
    sand = sum(x[0] for x in v)/len(v) if v else float("nan")
    mean, weighted = fluidMeans("%s/%s/U.water" % (case, time), "%s/%s/alpha.water" % (case, time))
    print(len(v), sand, mean, weighted, max((math.sqrt(x[0]**2 + x[1]**2 + x[2]**2) for x in v), default=0))


def subcycles(log):
    """Fluid steps, mean/min/max move-collide subcycles (1 when not printed)."""
    counts, current = [], None
    for line in open(log):
        if line.startswith("Time = "):
            if current is not None:
                counts.append(current)
            current = 1
        else:
            m = re.match(r"\s*(\d+) move-collide subCycles", line)
            if m and current is not None:
                current = int(m.group(1))
    if current is not None:
        counts.append(current)
    print(len(counts), sum(counts)/max(len(counts), 1), min(counts, default=0), max(counts, default=0))


def loop(log):
    """CPU (ExecutionTime) and wall (ClockTime, whole seconds) per simulated
    second from the first to the last time step of a log: the time loop
    without start-up (mesh, fields, seeding or injection set-up)."""
    rows, t = [], None
    for line in open(log):
        m = re.match(r"Time = (" + NUM + r")\s*$", line)
        if m:
            t = float(m.group(1))
        m = re.match(r"ExecutionTime = (" + NUM + r") s\s+ClockTime = (" + NUM + r") s", line)
        if m and t is not None:
            rows.append((t, float(m.group(1)), float(m.group(2))))
    (t0, c0, w0), (t1, c1, w1) = rows[0], rows[-1]
    print((c1 - c0)/(t1 - t0), (w1 - w0)/(t1 - t0))


def positions(particles, out):
    p = [tuple(x) for x in slurryfoam.read_particles(particles)["position"].tolist()]
    with open(out, "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n"
                "    object kinematicCloudPositions;\n}\n")
        f.write("// %d particle centres from %s\n%d\n(\n" % (len(p), particles, len(p)))
        for x in p:
            f.write("(%.17g %.17g %.17g)\n" % x)
        f.write(")\n")
    print(len(p))


if __name__ == "__main__":
    cmd, rest = sys.argv[1], sys.argv[2:]
    {"contact": lambda: contact(rest), "positions": lambda: positions(*rest),
     "slurry": lambda: slurry(*rest), "dpm": lambda: dpm(*rest),
     "subcycles": lambda: subcycles(*rest), "loop": lambda: loop(*rest)}[cmd]()
