# SPDX-License-Identifier: GPL-3.0-or-later
"""Shares of the coupled solver's time by concept, from
`perf report --children --stdio -g none` (tests/benchmarks/profile/run).

    python3 profile.py perf.txt

A concept's share is the inclusive ("children") share of the functions
that implement it; the rows under "DEM advance" and "coupling" are parts
of demCloud::evolve. Shares are of all samples of the process.
"""
import re
import sys

inclusive = {}
selfShare = {}
line_re = re.compile(r"^\s+([\d.]+)%\s+([\d.]+)%\s+\S+\s+\S+\s+\[.\]\s+(.*)$")
for line in open(sys.argv[1]):
    m = line_re.match(line)
    if not m:
        continue
    children, own, sym = float(m.group(1)), float(m.group(2)), m.group(3).strip()
    inclusive[sym] = max(inclusive.get(sym, 0.0), children)
    selfShare[sym] = selfShare.get(sym, 0.0) + own


def share(pattern, table=inclusive):
    """Largest inclusive share of the symbols matching (one function may
    appear under several template names: take the largest)."""
    r = re.compile(pattern)
    values = [v for s, v in table.items() if r.search(s)]
    return max(values) if values else 0.0


def summed(pattern, table=selfShare):
    r = re.compile(pattern)
    return sum(v for s, v in table.items() if r.search(s))


main = share(r"^main$")
evolve = share(r"demCloudImpl<\d>::evolve$")
startup = share(r"demCloud::New$")
advance = share(r"System<\d>::advance$")
rows = [
    ("whole process (main)", main, 0),
    ("start-up: demCloud construction (read, locate, checks)", startup, 1),
    ("demCloud::evolve (all the coupling and the DEM)", evolve, 1),
    ("DEM advance (substeps)", advance, 2),
    # self shares summed: the compiler inlines these loops into each other
    # and into advance under names that change with the build
    ("integration: kick-drift, drag relaxation", summed(r"System<\d>::kickDrift(Pass<\w+>)?$"), 3),
    ("contacts: particle-particle and wall forces",
     summed(r"ForceKernel<.*>::add(Pair|Wall|Contact)Forces(<\w+>)?$|closestPoint(Bounded)?<\d>$"
            r"|evaluatePlanar(Wall)?Pairs<.*>$"), 3),
    ("neighbour search: binning, lists, re-sort, active subsets",
     share(r"System<\d>::rebuild$") + summed(r"NeighbourList<\d>::selectActive$"), 3),
    ("drag and fluid interpolation to the grains", share(r"demCloudImpl<\d>::setFluidForces$"), 2),
    ("locating grains, outflow, re-injection",
     share(r"demCloudImpl<\d>::handleParticlesOutsideMesh$") + share(r"demCloudImpl<\d>::reinjectWaiting$"), 2),
    ("porosity mapping", share(r"demCloudImpl<\d>::mapPorosity$"), 2),
    ("particle source mapping", share(r"demCloudImpl<\d>::mapSource$"), 2),
    ("fluid solve, function objects, I/O, mesh (main - evolve - start-up)", main - evolve - startup, 1),
]
print("# share of all samples; indented rows are parts of the row above")
print(f"{'concept':72s} {'share':>7s}")
for name, value, depth in rows:
    print(f"{'  '*depth + name:72s} {value:6.1f}%")
kernel = summed(r"pvm_irq_enable|flush_tlb|smp_call_function")
print(f"{'of which in the kernel returning freed heap (brk/munmap, TLB flushes)':72s} {kernel:6.1f}%")
print(f"{'outside main (dynamic loading, exit)':72s} {100 - main:6.1f}%")
print("\n# largest self shares")
for sym, v in sorted(selfShare.items(), key=lambda kv: -kv[1])[:12]:
    print(f"{v:6.1f}%  {sym[:110]}")
