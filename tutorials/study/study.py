# SPDX-License-Identifier: GPL-3.0-or-later
"""The reference study (Tomac & Gutierrez), reproduced and extended: the
case plan, a resumable job pool, the CSV. Run through ./Allrun, which sets
the environment; `Allrun -h` lists the options.

Cases are copies of the tutorials with only the swept quantities changed:
  periodic  20 mm segment made by etc/tools/makeSegment
            (dictionaries of tutorials/channel4mm, controlDict of
            tutorials/channel4mmPeriodic), driven by dp / 0.5 m
  full      tutorials/channel2mm or channel4mm (0.5 m, fixed pressures)
Swept: W, dp, cv, seed, lubrication (on/off), and the run control (endTime,
writes, stopAtClog true, a stop after the steady state). Concentrations
above what seedParticles' random insertion reaches are packed by
densePack.py.

A case directory is finished when its result.json is complete (written
last, atomically); finished cases are skipped on the next invocation,
failed ones too unless -retry-failed.
"""
import argparse
import csv
import gzip
import json
import math
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "etc", "python"))
import densePack  # noqa: E402
import slurryfoam  # noqa: E402

ROOT = os.environ.get("SLURRY_PROJECT_DIR", os.path.abspath(os.path.join(HERE, "..", "..")))
TUT = os.path.join(ROOT, "tutorials")
REF_LENGTH = 0.5          # [m] the reference channel length: dp is over it
SEGMENT = 0.02            # [m] periodic segment length (the tutorials')
RHO = 1000.0              # water, as in the tutorials' transportProperties
D = 0.6e-3                # 30-mesh sand (seedParticlesDict)
DEPTH = 0.6e-3            # slab thickness (blockMeshDict)
AVG_TIME = 0.8            # [s] averaging window at the end of a run
AFTER_STEADY = 0.6        # [s] run on after channelStats reports steady
MIN_TIME = 2.0            # [s] never stop a flowing case earlier
JAM_RATIO = 0.02          # sand/fluid below this for JAM_TIME: jammed
JAM_TIME = 0.3            # [s] (after 0.2 s; clog detection has no
                          # reference when the sand never moved)
SEED_LIMIT = 0.3647       # seedParticles' reachable cv (RSA jamming, slab)

CV_GRID = [0.10, 0.14, 0.18, 0.28, 0.39, 0.49]
DP_GRID = [100, 500, 1000, 2500, 5000]
W_GRID = [2e-3, 4e-3]
DP_LIMIT = 1000           # pressure of the clog-limit search (seeds, bisection)

CSV_COLUMNS = [
    "name", "group", "kind", "W_mm", "dp_Pa", "gradient_Pa_per_m", "cv", "seed", "lubrication",
    "status", "outcome", "flows", "clogged", "time_to_clog_s", "steady_time_s",
    "sand_velocity", "fluid_velocity", "ratio", "sand_std", "fluid_std", "drift_sand",
    "cv_measured", "area_fraction", "n_particles", "coordination_pp", "coordination_pw",
    "granular_temperature", "fluctuation_energy_J", "sim_time_s", "avg_from_s",
    "cpu_s", "wall_s", "started_utc", "load_start", "load_end", "seeding", "solver_build", "error",
    # fed channels (kind fed): channelFlowState's flow state and the feed
    "flow_state", "front_m", "travelled_m", "front_at_outlet_s", "packs_formed", "front_restarts",
    "clog_formed_s", "clog_from_m", "clog_to_m", "fed_cv", "blocked_steps",
    # dictionary overrides of the case ("file:entry=value", ';'-separated)
    "sets"]


def fmt_cv(cv):
    return f"{cv:.3f}"


def case_name(s):
    name = (f"{s['kind']}-W{s['W'] * 1e3:g}mm-dp{s['dp']:g}-cv{fmt_cv(s['cv'])}"
            f"-s{s['seed']}-{'lub' if s['lub'] else 'nolub'}")
    if s.get("sets"):
        import hashlib
        name += "-x" + hashlib.sha1("\n".join(s["sets"]).encode()).hexdigest()[:8]
    return name


def fed_end_time(dp):
    """Simulated time of a fed channel at most (the driver stops it once its
    flow state is decided): the sand needs about L / u_s to cross the
    channel, u_s falling with dp"""
    return 5.0 if dp < 300 else 4.0 if dp < 800 else 3.0


def make_spec(kind, W, dp, cv, seed=1, lub=True, group="grid", end=None, sets=()):
    """A case: kind periodic (segment), full (prefilled 0.5 m channel,
    grains re-injected) or fed (clear 0.5 m channel, sand fed at the inlet);
    sets: dictionary overrides "file:entry=value" (foamDictionary -entry
    syntax, e.g. "constant/demProperties:contact/frictionCoefficient=0.3")"""
    if kind not in ("periodic", "full", "fed"):
        raise ValueError(f"kind {kind!r}: expected periodic, full or fed")
    if end is None:
        end = ((5.0 if W > 3e-3 else 4.0) if kind == "periodic"
               else fed_end_time(dp) if kind == "fed" else 1.0)
    for item in sets:
        if not re.fullmatch(r"[\w./]+:[\w/]+\+?=.+", item):
            raise ValueError(f"override {item!r}: expected file:entry=value (or file:entry+=value to add one)")
    return dict(kind=kind, W=W, dp=float(dp), cv=round(cv, 4), seed=int(seed),
                lub=bool(lub), group=group, endTime=float(end), sets=sorted(sets))


def spec_key(s):
    """What makes a result reusable (the group is only a label)"""
    key = {k: s[k] for k in ("kind", "W", "dp", "cv", "seed", "lub", "endTime")}
    if s.get("sets"):
        key["sets"] = list(s["sets"])
    return key


def grains(s):
    L = SEGMENT if s["kind"] == "periodic" else REF_LENGTH
    n = densePack.particle_count(s["W"], L, DEPTH, D, s["cv"])
    # a fed channel fills from clear water: about half full on average
    return n // 2 if s["kind"] == "fed" else n


def estimate_cpu(s):
    """A priori CPU seconds (rough model from the first measurements: per
    simulated second about 6 + 0.23 N on a segment, 20 + 0.21 N on a full
    channel); corrected on the fly by the measured/estimated ratio"""
    n = grains(s)
    if s["kind"] == "periodic":
        return (6 + 0.23 * n) * expected_time(s)
    return (20 + 0.21 * n) * expected_time(s)


def expected_time(s):
    """Simulated time a case is expected to need (segments stop after their
    steady state, near 3 s)"""
    if s["kind"] == "periodic":
        return min(s["endTime"], 3.5 if s["W"] > 3e-3 else 3.0)
    return s["endTime"]


# ---------------------------------------------------------------- dictionaries

def set_entry(path, key, value):
    """Top-level `key value;` of a dictionary (as etc/functions' slurrySetEntry)"""
    text = open(path).read()
    new, n = re.subn(rf"(?m)^{re.escape(key)}\s+[^;]*;", f"{key} {value};", text)
    if n == 0:
        raise RuntimeError(f"no top-level entry {key} in {path}")
    open(path, "w").write(new)


def sub_once(path, pattern, repl):
    text = open(path).read()
    new, n = re.subn(pattern, repl, text, count=1)
    if n != 1:
        raise RuntimeError(f"{path}: pattern {pattern!r} not found")
    open(path, "w").write(new)


RUN_ENV = None   # the environment of the case tools: the snapshots' (main())


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=RUN_ENV)
    if r.returncode != 0:
        raise CaseError(f"{' '.join(cmd)} failed (exit {r.returncode}): {fatal_message(os.path.join(cwd, log))}")


class CaseError(RuntimeError):
    pass


def fatal_message(log):
    """The FOAM FATAL ERROR text of a log, on one line"""
    try:
        lines = open(log, errors="replace").read().splitlines()
    except OSError:
        return "no log"
    for i, line in enumerate(lines):
        if "FOAM FATAL" in line:
            text = " ".join(l.strip() for l in lines[i + 1:i + 6] if l.strip())
            return text[:400]
    tail = [l.strip() for l in lines[-5:] if l.strip()]
    return " ".join(tail)[:400]


STOP_FO = """functions
{
    // tutorials/study: stop (and write) when the driver creates STOP,
    // shortly after channelStats reports the steady state
    studyStop
    {
        type    abort;
        libs    (utilityFunctionObjects);
        file    "<case>/STOP";
        action  writeNow;
    }
"""


FED_TUTORIAL = "channel2mmFeed"   # the fed channel's dictionaries
FED_PACK_VELOCITY = 0.075         # a pack's sand velocity, of clear water's at dp


def prepare_fed(s, d):
    """A fed channel: tutorials/channel2mmFeed (clear water, sand fed at the
    inlet, grains removed at the outlet, channelFlowState) with the study's
    physics of tutorials/channel2mm|4mm (the coarse-mesh wall law) and the
    width W; the water starts at the clear-water plane-Poiseuille velocity
    of dp, the feed at t = 0 (ramped over 0.01 s)"""
    src = os.path.join(TUT, FED_TUTORIAL)
    for sub in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(src, sub), os.path.join(d, sub))
    for f in ("feedReport.py",):
        shutil.copy(os.path.join(src, f), d)
    # the width (blockMeshDict's W) and the walls of the channels the
    # periodic and full cases copy
    set_entry(os.path.join(d, "system", "blockMeshDict"), "W", f"{s['W']:g}")
    ref = os.path.join(TUT, f"channel{s['W'] * 1e3:g}mm")
    if not os.path.isdir(ref):
        raise CaseError(f"fed channels exist for W = 2 and 4 mm only (no {ref})")
    walls = re.search(r"(?m)^\s*walls\s*\{[^}]*\}", open(os.path.join(ref, "0.orig", "U")).read())
    U = os.path.join(d, "0.orig", "U")
    sub_once(U, r"(?m)^\s*walls\s*\{[^}]*\}", walls.group(0).replace("\\", "\\\\"))
    nu = slurryfoam.read_scalar(os.path.join(d, "constant", "transportProperties"), "nu")
    u0 = s["W"] ** 2 * s["dp"] / (12 * nu * RHO * REF_LENGTH)
    sub_once(U, r"(?m)^internalField\s+[^;]*;", f"internalField   uniform ({u0:.6g} 0 0);")
    set_entry(os.path.join(d, "0.orig", "p"), "pInlet", f"{s['dp'] / RHO:.10g}")
    cp = os.path.join(d, "constant", "couplingProperties")
    sub_once(cp, r"(?m)^(\s*concentration\s+)[^;]*;", rf"\g<1>{s['cv']:g};")
    sub_once(cp, r"(?m)^(\s*seed\s+)[^;]*;", rf"\g<1>{s['seed']};")
    cd = os.path.join(d, "system", "controlDict")
    # channelFlowState's pack: sand at most FED_PACK_VELOCITY of clear
    # water's velocity (the tutorial's 0.05 m/s at 1000 Pa in 2 mm); an
    # absolute 0.05 m/s would call the whole channel a pack at 100 Pa, where
    # clear water flows at 0.067 m/s
    sub_once(cd, r"(?m)^(\s*packVelocity\s+)[^;]*;", rf"\g<1>{FED_PACK_VELOCITY * u0:.6g};")
    return cd


def apply_sets(s, d):
    """The spec's dictionary overrides, by foamDictionary: entry=value sets
    an entry that must exist (an override never silently misses), entry+=value
    adds one that must not (the solver's keyword check then judges it)"""
    for item in s.get("sets", ()):
        path, rest = item.split(":", 1)
        entry, value = rest.split("=", 1)
        add = entry.endswith("+")
        entry = entry.rstrip("+")
        f = os.path.join(d, path)
        if not os.path.isfile(f):
            raise CaseError(f"override {item!r}: no file {path} in the case")
        r = subprocess.run(["foamDictionary", "-entry", entry, f], capture_output=True, text=True)
        if (r.returncode == 0) == add:
            raise CaseError(f"override {item!r}: " + (f"{entry} is already in {path} (use =)" if add
                                                       else f"no entry {entry} in {path}"))
        run(["foamDictionary", "-entry", entry, "-add" if add else "-set", value, f], d, "log.foamDictionary")


def prepare(s, d):
    """Build the case directory d from the tutorials"""
    os.makedirs(os.path.join(d, "system"))
    W_mm = s["W"] * 1e3
    if s["kind"] == "fed":
        shutil.rmtree(os.path.join(d, "system"))
        stats = cd = prepare_fed(s, d)
    elif s["kind"] == "periodic":
        shutil.copy(os.path.join(TUT, "channel4mmPeriodic", "system", "controlDict"),
                    os.path.join(d, "system"))
        run([os.path.join(ROOT, "etc", "tools", "makeSegment"), f"{s['W']:g}", f"{s['cv']:g}",
             f"{SEGMENT:g}", f"{s['dp']:g}", f"{REF_LENGTH:g}"], d, "log.makeSegment")
        stats = os.path.join(d, "system", "controlDict")
    else:
        src = os.path.join(TUT, f"channel{W_mm:g}mm")
        if not os.path.isdir(src):
            raise CaseError(f"full channels exist for W = 2 and 4 mm only (no {src})")
        shutil.rmtree(os.path.join(d, "system"))
        for sub in ("0.orig", "constant", "system"):
            shutil.copytree(os.path.join(src, sub), os.path.join(d, sub))
        stats = os.path.join(d, "system", "controlDict")
        if os.path.isfile(os.path.join(src, "channelStats")):
            shutil.copy(os.path.join(src, "channelStats"), d)
            stats = os.path.join(d, "channelStats")
        set_entry(os.path.join(d, "0.orig", "p"), "pInlet", f"{s['dp'] / RHO:.10g}")
        set_entry(os.path.join(d, "system", "seedParticlesDict"), "concentration", f"{s['cv']:g}")
        set_entry(os.path.join(d, "system", "controlDict"), "startFrom", "startTime")
    cd = os.path.join(d, "system", "controlDict")
    set_entry(cd, "endTime", f"{s['endTime']:g}")
    set_entry(cd, "writeInterval", "0.1")
    set_entry(cd, "purgeWrite", "10")
    if s["kind"] != "fed":   # a fed channel's clog is channelFlowState's (the driver stops it)
        sub_once(stats, r"(?m)^(\s*stopAtClog\s+)\w+;", r"\1true;")
    sub_once(cd, r"(?m)^functions\s*\n\{\n", STOP_FO)
    set_entry(os.path.join(d, "system", "seedParticlesDict"), "seed", str(s["seed"]))
    if not s["lub"]:
        sub_once(os.path.join(d, "constant", "demProperties"),
                 r"(?m)^(\s*lubrication\s+)\w+;", r"\1false;")
    apply_sets(s, d)
    shutil.copytree(os.path.join(d, "0.orig"), os.path.join(d, "0"))
    run(["blockMesh"], d, "log.blockMesh")
    if s["kind"] == "fed":
        return "fed"
    # seedParticles where random insertion reaches cv, densePack above
    seeding = "seedParticles"
    if s["cv"] < SEED_LIMIT:
        try:
            run(["seedParticles"], d, "log.seedParticles")
        except CaseError as e:
            if "cannot be seeded" not in str(e) and "jammed" not in str(e):
                raise
            seeding = "densePack"
    else:
        seeding = "densePack"
    if seeding == "densePack":
        L = SEGMENT if s["kind"] == "periodic" else REF_LENGTH
        try:
            centres = densePack.pack(s["W"], L, DEPTH, D, s["cv"], s["seed"], s["kind"] == "periodic")
        except densePack.PackError as e:
            raise CaseError(f"densePack: {e}") from None
        densePack.write_particles(os.path.join(d, "0", "particles"), centres, D)
    return seeding


# ---------------------------------------------------------------- measurements

def read_stats(d):
    """postProcessing/channelStats/0 of case d and the columns of its
    channelStats.dat by name ({} while the file has no header yet)"""
    base = os.path.join(d, "postProcessing", "channelStats", "0")
    path = os.path.join(base, "channelStats.dat")
    try:
        return base, slurryfoam.read_dat(path)
    except (OSError, ValueError):
        return base, {}


FED_HOLD = 0.4     # [s] a fed channel's state held this long decides it
FED_OUTLET = 0.02  # [m] the front within this of the outlet: arrived
FED_WINDOW = 0.4   # [s] a fed channel's velocities: the last FED_WINDOW s
FED_SHORT = 0.9    # fed cv below this of the set one: the channel did not take it
FED_RUNAWAY = 2.0  # the water faster than this times clear water at the same dp: runaway
NU = 1e-6          # the tutorials' water (transportProperties), for clear water's velocity


def clear_water_velocity(W, dp):
    """Plane Poiseuille mean velocity W^2 dp / (12 mu L) of clear water"""
    return W ** 2 * dp / (12 * NU * RHO * REF_LENGTH)
FLOW_STATES = {0: "undecided", 1: "flowing", 2: "intermittent", 3: "clogged", 4: "stopped"}


def read_flow_state(d):
    """channelFlowState.dat of case d by column ({} without rows)"""
    try:
        return slurryfoam.read_dat(os.path.join(d, "postProcessing", "channelFlowState", "0",
                                                "channelFlowState.dat"))
    except (OSError, ValueError):
        return {}


def fed_measurements(d, stats):
    """What a fed channel adds (channelFlowState's flowState dictionary, the
    feed's last log line), and its outcome: the flow state at the end of the
    run; flows = flowing with the front at the outlet (the reference's "able
    to flow with a constant velocity" through the channel)"""
    res = {}
    fs = os.path.join(d, "postProcessing", "channelFlowState", "0", "flowState")
    try:
        state = slurryfoam.read_entry(fs, "state")
        get = lambda k: float(slurryfoam.read_entry(fs, k))
        res.update(flow_state=state, front_m=get("front"), travelled_m=get("travelled"),
                   front_at_outlet_s=get("frontAtOutlet"), packs_formed=int(get("packsFormed")),
                   front_restarts=int(get("frontRestarts")), clog_formed_s=get("clogFormed"),
                   clog_from_m=get("clogFrom"), clog_to_m=get("clogTo"))
    except (OSError, ValueError, KeyError) as e:
        raise CaseError(f"no flow state of channelFlowState ({e})")
    feed = ""
    for name in ("log.slurryDemFoam", "log.slurryDemFoam.gz"):
        p = os.path.join(d, name)
        if os.path.isfile(p):
            opener = gzip.open if name.endswith(".gz") else open
            with opener(p, "rt", errors="replace") as f:
                for line in f:
                    if line.startswith("DEM feed:"):
                        feed = line
            break
    m = re.search(r"fed cv ([-+0-9.eE]+)\), due .* blocked steps (\d+)", feed)
    res["fed_cv"] = float(m.group(1)) if m else math.nan
    res["blocked_steps"] = int(m.group(2)) if m else -1
    if state == "clogged":
        res["time_to_clog_s"] = res["clog_formed_s"]
    return res


def fed_outcome(res):
    """A fed channel's outcome: channelFlowState's state, except
    "inlet-limited" when it flows but the feed delivered less than FED_SHORT
    of the set cv (blocked at the inlet: the channel did not take the set
    concentration). flows = flowing, the front at the outlet, and the set cv
    fed (the reference's "able to flow with a constant velocity")."""
    state = res.get("flow_state", "undecided")
    arrived = res.get("travelled_m", 0.0) >= REF_LENGTH - FED_OUTLET
    fed = res.get("fed_cv", math.nan)
    short = not (fed >= FED_SHORT * res["cv"])
    runaway = res.get("fluid_velocity", 0.0) > FED_RUNAWAY * clear_water_velocity(res["W"], res["dp"])
    outcome = ("runaway" if runaway else "inlet-limited" if state == "flowing" and short else state)
    return dict(outcome=outcome, clogged=state == "clogged" and not runaway,
                flows=state == "flowing" and arrived and not short and not runaway)


def report_time(path):
    """time of a channelStats report file (steadyState.dat, clog.dat)"""
    try:
        t = slurryfoam.read_dat(path)["time"]
    except (OSError, ValueError):
        return None
    return float(t[0]) if len(t) else None


def read_particles(path):
    """a particles file's arrays (position, velocity, ...), None if unreadable"""
    try:
        return slurryfoam.read_particles(path)
    except (OSError, ValueError):
        return None


def fluctuations(d, t_from, W):
    """Granular temperature: mean of |v - <v>(y)|^2 / 2 over the grains
    (mean velocity in 4 bins across the width) of the particle snapshots
    written after t_from, and the fluctuation kinetic energy per grain"""
    temps = []
    for name in os.listdir(d):
        try:
            t = float(name)
        except ValueError:
            continue
        p = os.path.join(d, name, "particles")
        if t < t_from - 1e-9 or t <= 0 or not os.path.isfile(p):
            continue
        data = read_particles(p)
        if data is None or len(data["velocity"]) < 2:
            continue
        v, y = data["velocity"][:, :2], data["position"][:, 1]
        bins = np.clip((y / W * 4).astype(int), 0, 3)
        dv = v.copy()
        for b in range(4):
            sel = bins == b
            if sel.any():
                dv[sel] -= v[sel].mean(axis=0)
        temps.append(0.5 * (dv**2).sum(axis=1).mean())
    if not temps:
        return math.nan, math.nan
    T = float(np.mean(temps))
    mass = 2650 * math.pi / 6 * D**3
    return T, mass * T


def cpu_seconds(log):
    """ExecutionTime of the last step in the solver log (read from its end)"""
    try:
        with open(log, "rb") as f:
            f.seek(0, 2)
            f.seek(max(0, f.tell() - 20000))
            tail = f.read().decode(errors="replace")
    except OSError:
        return math.nan
    m = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", tail)
    return float(m[-1]) if m else math.nan


def analyse_case(s, d, seeding, wall, loads, solver_ok, returncode):
    base, stats = read_stats(d)
    res = dict(spec_key(s), name=case_name(s), group=s["group"], seeding=seeding,
               wall_s=wall, load_start=loads[0], load_end=loads[1], error="")
    res["cpu_s"] = cpu_seconds(os.path.join(d, "log.slurryDemFoam"))
    t_clog = report_time(os.path.join(base, "clog.dat"))
    t_steady = report_time(os.path.join(base, "steadyState.dat"))
    solver_error = ""
    if not solver_ok:
        solver_error = (f"slurryDemFoam exit {returncode}"
                        + (f" (signal {-returncode})" if returncode < 0 else "") + ": "
                        + fatal_message(os.path.join(d, "log.slurryDemFoam")))
    if not stats or len(stats["time"]) == 0:
        raise CaseError(solver_error or "no channelStats rows")
    t = stats["time"]
    t_end = float(t[-1])
    t_from = max(t_end - (FED_WINDOW if s["kind"] == "fed" else AVG_TIME), 0.0)
    sel = t > t_from - 1e-9
    w = {name: column[sel] for name, column in stats.items()}
    sand, fluid = w["sand"], w["fluid"]
    n = max(len(sand) // 3, 1)
    drift = (sand[-n:].mean() - sand[:n].mean()) / abs(sand.mean()) if abs(sand.mean()) > 0 else math.nan
    N = w["N"]
    res.update(
        sim_time_s=t_end, avg_from_s=t_from, sand_velocity=float(sand.mean()),
        fluid_velocity=float(fluid.mean()),
        ratio=float(sand.mean() / fluid.mean()) if fluid.mean() != 0 else math.nan,
        sand_std=float(sand.std()), fluid_std=float(fluid.std()), drift_sand=float(drift),
        cv_measured=float(w["cv"].mean()),
        area_fraction=float(w["area"].mean()) if "area" in w else math.nan,
        n_particles=int(N[-1]),
        coordination_pp=float((2 * w["pp"] / np.maximum(N, 1)).mean()),
        coordination_pw=float((w["pw"] / np.maximum(N, 1)).mean()),
        time_to_clog_s=t_clog if t_clog is not None else math.nan,
        steady_time_s=t_steady if t_steady is not None else math.nan)
    T, E = fluctuations(d, t_from, s["W"])
    res.update(granular_temperature=T, fluctuation_energy_J=E)
    # outcome: clogged (channelStats' clog, or the sand at rest against a
    # moving fluid from the start, when the clog detector has no reference)
    if t_clog is None and Runner.jammed(base):
        res["time_to_clog_s"] = float(t[np.argmax(stats["sand"] < JAM_RATIO * np.maximum(stats["fluid"], 1e-30))])
        res["jammed"] = True
    if s["kind"] == "fed":
        res.update(fed_measurements(d, stats))
    res.update(classify(res))
    res["status"] = "ok" if solver_ok else "failed"
    res["error"] = solver_error
    return res


# ---------------------------------------------------------------- the build

def build_source(exe, lib):
    """One line: the tree's commit and whether its sources differed from it,
    and the binaries' modification times (the report states it)"""
    def git(*args):
        r = subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True, text=True)
        return r.stdout.strip() if r.returncode == 0 else ""
    head = git("log", "-1", "--format=%h (%ad)", "--date=format:%Y-%m-%d %H:%M")
    dirty = git("status", "--porcelain", "--", "src", "applications")
    stamp = lambda f: time.strftime("%H:%M:%S UTC", time.gmtime(os.path.getmtime(f)))
    return (f"tree at commit {head or 'unknown'}"
            + (" with uncommitted changes in src/ or applications/" if dirty else "")
            + f"; slurryDemFoam built {stamp(exe)}, libslurryCoupling.so {stamp(lib)}")


SNAPSHOT_TUTORIALS = ("channel2mm", "channel4mm", "channel4mmPeriodic", FED_TUTORIAL, "dropTest")


def snapshot_tutorials(work, env):
    """Copy the tutorials the cases are made from into work/tutorials (the
    dictionaries of this invocation: an edit of the tree's tutorials during
    a sweep, e.g. a new keyword the snapshot solver does not know, cannot
    reach its cases), and point TUT and FOAM_TUTORIALS (etc/tools/makeSegment)
    there"""
    global TUT
    d = os.path.join(work, "tutorials")
    tmp = d + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    skip = shutil.ignore_patterns("postProcessing", "VTK", "processor*", "log.*", "plots", "[1-9]*", "0")
    for name in SNAPSHOT_TUTORIALS:
        shutil.copytree(os.path.join(TUT, name), os.path.join(tmp, name), ignore=skip)
    shutil.rmtree(d, ignore_errors=True)
    os.replace(tmp, d)
    TUT = d
    env["FOAM_TUTORIALS"] = d
    return env


def source_tag():
    """A hash of what makes a case's result (the solver's sources, etc/,
    the tutorials the cases are made from and this driver, as git tracks
    them, with any uncommitted change): the same in every clone of the
    same tree, unlike the binaries (their paths differ). None without git.
    SLURRY_STUDY_SOURCE_TAG=src-<name> sets it instead (the smoke test)."""
    import hashlib
    forced = os.environ.get("SLURRY_STUDY_SOURCE_TAG", "")
    if forced:
        if not forced.startswith("src-") or not forced[4:].replace("-", "").isalnum():
            sys.exit(f"study: SLURRY_STUDY_SOURCE_TAG={forced}: valid src-<letters, digits, ->")
        return forced
    def git(*args):
        r = subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True)
        return r.stdout if r.returncode == 0 else None
    # what makes a case's result: the solver, the tools that make the
    # cases (etc/), the tutorials they are copied from, and this driver
    # (analyse_case); not the reports
    paths = ["src", "applications", "etc", "tutorials/study/study.py",
             "tutorials/study/densePack.py"] + ["tutorials/" + t for t in SNAPSHOT_TUTORIALS]
    files = git("ls-files", "-s", "--", *paths)
    diff = git("diff", "HEAD", "--", *paths)
    if not files or diff is None:
        return None
    untracked = git("ls-files", "--others", "--exclude-standard", "--", *paths) or b""
    h = hashlib.sha1(files + diff)
    for f in sorted(untracked.decode().split()):
        try:
            h.update(f.encode() + open(os.path.join(ROOT, f), "rb").read())
        except OSError:
            pass
    return "src-" + h.hexdigest()[:10]


def snapshot_build(work):
    """Copy slurryDemFoam and libslurryCoupling.so into work/build-<hash>
    and run every case of this invocation with that copy: a rebuild of the
    tree during a sweep (the linker rewrites the library in place) would
    otherwise crash the running solvers or mix versions. Returns (env,
    short hash); the hash goes into the CSV (column solver_build). The tag
    is the hash of the sources (source_tag(): the same from any clone of
    the tree, so that finished cases committed in <out>/results are
    reused by a later run of the same sources), else of the binaries."""
    import hashlib
    exe = shutil.which("slurryDemFoam")
    lib = os.path.join(os.environ.get("FOAM_USER_LIBBIN", ""), "libslurryCoupling.so")
    if not exe or not os.path.isfile(lib):
        sys.exit("study: slurryDemFoam or libslurryCoupling.so not found: build first (./Allwmake)")
    h = hashlib.sha1()
    for f in (exe, lib):
        with open(f, "rb") as fh:
            h.update(fh.read())
    tag = source_tag() or h.hexdigest()[:10]
    d = os.path.join(work, f"build-{tag}")
    if not os.path.isdir(d):
        tmp = d + ".tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        os.makedirs(os.path.join(tmp, "bin"))
        os.makedirs(os.path.join(tmp, "lib"))
        shutil.copy2(exe, os.path.join(tmp, "bin"))
        shutil.copy2(lib, os.path.join(tmp, "lib"))
        with open(os.path.join(tmp, "SOURCE"), "w") as f:
            f.write(build_source(exe, lib) + "\n")
        os.replace(tmp, d)
    env = dict(os.environ)
    env["PATH"] = os.path.join(d, "bin") + os.pathsep + env["PATH"]
    env["LD_LIBRARY_PATH"] = os.path.join(d, "lib") + os.pathsep + env.get("LD_LIBRARY_PATH", "")
    return env, tag


def classify(res):
    """Outcome of a finished run from its measurements:
      clogged       channelStats' clog, or the sand at rest from the start
      steady        channelStats' steady state
      intermittent  no steady state, the sand velocity fluctuating by more
                    than 10 % (std/mean over the averaging window)
      slowing, accelerating  no steady state, the sand drifting by more
                    than 5 % across the averaging window
      unsettled     none of these (still within 5 %, not yet steady)
    flows = flows at constant velocity, the reference's criterion: steady,
    accelerating (spinning up at endTime) or unsettled."""
    if res.get("kind") == "fed":
        return fed_outcome(res)
    def num(k):
        v = res.get(k)
        return float(v) if isinstance(v, (int, float)) else math.nan
    if math.isfinite(num("time_to_clog_s")) or res.get("jammed"):
        outcome = "clogged"
    elif math.isfinite(num("steady_time_s")):
        outcome = "steady"
    elif abs(num("sand_std")) > 0.1 * abs(num("sand_velocity")):
        outcome = "intermittent"
    elif num("drift_sand") < -0.05:
        outcome = "slowing"
    elif num("drift_sand") > 0.05:
        outcome = "accelerating"
    else:
        outcome = "unsettled"
    return dict(outcome=outcome, clogged=outcome == "clogged",
                flows=outcome in ("steady", "accelerating", "unsettled"))


# ---------------------------------------------------------------- one case

class Runner:
    def __init__(self, work, retry_failed, nice, env=None, build="", rerun_other_builds=False,
                 results=None):
        self.work = work
        # <out>/results/<case>.json: every finished case's result, kept with
        # the outputs (to be committed), and taken for a case that has none
        # in work when made by the same sources (solver_build "src-...")
        self.results = results
        self.rerun_other_builds = rerun_other_builds
        self.env, self.build = env, build
        self.retry_failed = retry_failed
        self.nice = nice
        self.progress = {}     # name -> simulated time reached
        self.lock = threading.Lock()

    def case_dir(self, s):
        return os.path.join(self.work, "cases", case_name(s))

    def kept(self, s):
        """The committed result of case s, if the same sources made it"""
        if not self.results or not str(self.build).startswith("src-"):
            return None
        try:
            res = json.load(open(os.path.join(self.results, case_name(s) + ".json")))
        except (OSError, ValueError):
            return None
        if res.get("solver_build") != self.build:
            return None
        res["kept_from"] = "results"
        return res

    def keep(self, res):
        """Copy a finished result to <out>/results (atomically)"""
        if not self.results:
            return
        os.makedirs(self.results, exist_ok=True)
        path = os.path.join(self.results, res["name"] + ".json")
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            json.dump({k: v for k, v in res.items() if k not in ("skipped", "kept_from")}, f,
                      indent=1, sort_keys=True, default=float)
        os.replace(tmp, path)

    def cached(self, s):
        """The result of a finished case, or None"""
        path = os.path.join(self.case_dir(s), "result.json")
        try:
            res = json.load(open(path))
        except (OSError, ValueError):
            res = self.kept(s)
            if res is None:
                return None
        if not res.get("complete") or {k: res.get(k) for k in spec_key(s)} != spec_key(s):
            return None
        if res.get("status") != "ok" and self.retry_failed:
            return None
        if self.rerun_other_builds and res.get("solver_build") != self.build:
            return None
        return res

    def run(self, s):
        d = self.case_dir(s)
        res = self.cached(s)
        if res is not None:
            res["skipped"] = True
            if res.get("complete") and res.get("name") and not res.get("kept_from"):
                self.keep(res)
            return res
        if os.path.exists(d):
            shutil.rmtree(d)
        os.makedirs(d)
        start = time.time()
        started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(start))
        loads = [os.getloadavg()[0], math.nan]
        seeding = ""
        try:
            seeding = prepare(s, d)
            ok, rc = self.solve(s, d)
            loads[1] = os.getloadavg()[0]
            res = analyse_case(s, d, seeding, time.time() - start, loads, ok, rc)
        except Exception as e:   # recorded, never stops the other cases
            loads[1] = os.getloadavg()[0]
            res = dict(spec_key(s), name=case_name(s), group=s["group"], seeding=seeding,
                       status="unpackable" if "densePack" in str(e) else "failed",
                       error=str(e).replace("\n", " ")[:500], wall_s=time.time() - start,
                       load_start=loads[0], load_end=loads[1],
                       cpu_s=cpu_seconds(os.path.join(d, "log.slurryDemFoam")))
        self.compress_log(d)
        res["solver_build"] = self.build
        res["started_utc"] = started
        res["complete"] = True
        tmp = os.path.join(d, "result.json.tmp")
        with open(tmp, "w") as f:
            json.dump(res, f, indent=1, default=float)
        os.replace(tmp, os.path.join(d, "result.json"))
        if res.get("name"):
            self.keep(res)
        with self.lock:
            self.progress.pop(case_name(s), None)
        return res

    def solve(self, s, d):
        """slurryDemFoam; STOP after the steady state (+AFTER_STEADY s)"""
        log = open(os.path.join(d, "log.slurryDemFoam"), "w")
        pre = ["nice", "-n", str(self.nice)] if self.nice else []
        proc = subprocess.Popen(pre + ["slurryDemFoam"], cwd=d, stdout=log, stderr=subprocess.STDOUT,
                                env=self.env)
        base = os.path.join(d, "postProcessing", "channelStats", "0")
        stopped = False
        while proc.poll() is None:
            time.sleep(2)
            t_now = self.last_time(os.path.join(base, "channelStats.dat"))
            with self.lock:
                self.progress[case_name(s)] = (t_now, s["endTime"])
            if stopped or s["kind"] == "full":
                continue
            if s["kind"] == "fed":
                if self.fed_decided(d):
                    open(os.path.join(d, "STOP"), "w").close()
                    stopped = True
                continue
            t_s = report_time(os.path.join(base, "steadyState.dat"))
            if (t_s is not None and t_now >= max(t_s + AFTER_STEADY, MIN_TIME)) or self.jammed(base):
                open(os.path.join(d, "STOP"), "w").close()
                stopped = True
        log.close()
        return proc.returncode == 0, proc.returncode

    @staticmethod
    def fed_decided(d):
        """A fed channel's flow state is decided (channelFlowState.dat, last
        rows): clogged (state 3), stopped (4) for FED_HOLD s, or flowing (1)
        for FED_HOLD s after the front reached the outlet"""
        rows = read_flow_state(d)
        if not rows or len(rows["time"]) < 2:
            return False
        _, stats = read_stats(d)   # runaway: no answer will come (fed_outcome)
        if stats and len(stats["fluid"]) and stats["fluid"][-1] > FED_RUNAWAY * clear_water_velocity(
                *Runner.case_W_dp(d)):
            return True
        t, state = rows["time"], rows["state"]
        now = t[-1]
        if state[-1] == 3:
            return True
        held = t >= now - FED_HOLD
        if t[0] > now - FED_HOLD:
            return False
        if state[-1] == 4 and np.all(state[held] == 4):
            return True
        at_outlet = rows["travelled"] >= REF_LENGTH - FED_OUTLET
        return bool(state[-1] == 1 and np.all(state[held] == 1) and np.all(at_outlet[held]))

    @staticmethod
    def case_W_dp(d):
        """W and dp of case d from its name (case_name's format)"""
        m = re.search(r"-W([0-9.]+)mm-dp([0-9.e+]+)-", os.path.basename(d))
        return float(m.group(1)) * 1e-3, float(m.group(2))

    @staticmethod
    def jammed(base):
        """sand/fluid below JAM_RATIO over the last JAM_TIME s (after 0.2 s)"""
        _, stats = read_stats(os.path.dirname(os.path.dirname(os.path.dirname(base))))
        if not stats or len(stats["time"]) < 3 or stats["time"][-1] < 0.2 + JAM_TIME:
            return False
        recent = stats["time"] >= stats["time"][-1] - JAM_TIME
        return bool(np.all(np.abs(stats["sand"][recent])
                           < JAM_RATIO * np.maximum(np.abs(stats["fluid"][recent]), 1e-30)))

    @staticmethod
    def last_time(path):
        try:
            with open(path, "rb") as f:
                f.seek(0, 2)
                f.seek(max(0, f.tell() - 600))
                lines = f.read().decode(errors="replace").splitlines()
            for line in reversed(lines):
                if line and not line.startswith("#"):
                    return float(line.split()[0])
        except (OSError, ValueError, IndexError):
            pass
        return 0.0

    @staticmethod
    def compress_log(d):
        log = os.path.join(d, "log.slurryDemFoam")
        if os.path.isfile(log):
            with open(log, "rb") as fi, gzip.open(log + ".gz", "wb", compresslevel=3) as fo:
                shutil.copyfileobj(fi, fo)
            os.remove(log)


# ---------------------------------------------------------------- the plan

class LimitSearch:
    """Largest flowing cv of one width at DP_LIMIT: the grid's bracket
    (seed 1) gets seeds 2 and 3, then `levels` bisections with 3 seeds; a
    cv whose clog fraction is below 1/2 counts as flowing"""

    def __init__(self, W, cvs, levels, seeds=(1, 2, 3), dp=DP_LIMIT, end=None, kind="periodic",
                 group="limit", sets=()):
        self.W, self.cvs, self.levels, self.seeds, self.dp, self.end = W, cvs, levels, seeds, dp, end
        self.kind, self.group, self.sets = kind, group, tuple(sets)
        self.stage = "grid"
        self.level = 0
        self.done = False
        self.note = ""

    def spec(self, cv, seed):
        return make_spec(self.kind, self.W, self.dp, cv, seed, True, self.group, self.end, self.sets)

    def clog_fraction(self, results, cv, seeds):
        out = []
        for sd in seeds:
            r = results.get(case_name(self.spec(cv, sd)))
            if r is None:
                return None
            if r.get("status") != "ok":
                continue
            out.append(0.0 if classify(r)["flows"] else 1.0)
        return float(np.mean(out)) if out else math.nan

    def next_jobs(self, results):
        """New specs once the previous stage is complete, [] while waiting.
        grid: the bracket from seed 1 (the last grid cv before the first
        that does not flow); bracket: seeds 2 and 3 at both ends, moving the
        bracket down (up) a grid step while its lower (upper) end clogs in
        half the seeds or more (flows in more than half); bisect: `levels`
        midpoints with every seed"""
        if self.done:
            return []
        if self.stage == "grid":
            p = [self.clog_fraction(results, cv, (1,)) for cv in self.cvs]
            if any(v is None for v in p):
                return []
            lo = None
            for cv, v in zip(self.cvs, p):
                if v == 0.0:
                    lo = cv
                else:
                    break
            if lo is None or lo == self.cvs[-1]:
                self.done = True
                self.note = "no flowing grid cv" if lo is None else "every grid cv flows"
                return []
            self.lo, self.hi = lo, self.cvs[self.cvs.index(lo) + 1]
            self.stage = "bracket"
        if self.stage == "bracket":
            need = [self.spec(cv, sd) for cv in (self.lo, self.hi) for sd in self.seeds
                    if case_name(self.spec(cv, sd)) not in results]
            if need:
                return need
            plo = self.clog_fraction(results, self.lo, self.seeds)
            phi = self.clog_fraction(results, self.hi, self.seeds)
            i = self.cvs.index(self.lo) if self.lo in self.cvs else None
            if plo >= 0.5 and i is not None and i > 0:
                self.lo, self.hi = self.cvs[i - 1], self.lo
                return self.next_jobs(results)
            if plo >= 0.5:
                self.done = True
                self.note = f"the lowest cv {self.lo} clogs in half the seeds or more"
                return []
            j = self.cvs.index(self.hi) if self.hi in self.cvs else None
            if phi < 0.5 and j is not None and j + 1 < len(self.cvs):
                self.lo, self.hi = self.hi, self.cvs[j + 1]
                return self.next_jobs(results)
            if phi < 0.5:
                self.done = True
                self.note = f"the largest cv {self.hi} clogs in fewer than half the seeds"
                return []
            self.stage = "bisect"
            self.mid = None
        if self.stage == "bisect":
            if self.mid is not None:
                p = self.clog_fraction(results, self.mid, self.seeds)
                if p is None:
                    return []
                if not math.isnan(p):
                    if p < 0.5:
                        self.lo = self.mid
                    else:
                        self.hi = self.mid
            if self.level >= self.levels:
                self.done = True
                return []
            self.level += 1
            self.mid = round(0.5 * (self.lo + self.hi), 3)
            return [self.spec(self.mid, sd) for sd in self.seeds]
        return []


# seed 1 at these cv per width (a 4 mm fed channel costs about 300 CPU s
# at cv 0.28, so its grid starts higher: cv 0.28 flows)
FED_CV_GRID = {2e-3: [0.06, 0.10, 0.14, 0.18, 0.28, 0.39], 4e-3: [0.10, 0.18, 0.28, 0.39]}
FED_DP_CV = 0.10          # the fed channels' pressure sweep at this cv
FED_DP_WIDTHS = [2e-3]    # ... in these widths (4 mm at 5000 Pa: clear water at 13 m/s)
# The fed grains' momentum is taken from the water of their cell
# (feedCoeffs momentum fromFluid), so that the pressure difference alone
# drives the channel. With the feed's default (momentum added: the grains
# bring their momentum from outside) the 4 mm channel ran away at cv 0.18
# (the water from 2.7 to 4.6 m/s in 0.1 s, to 19 m/s before): the grains
# enter at the water's speed and slow to the sand's, and their momentum
# flux rho_s cv u0^2 is 3.4 times dp there (0.1 in the 2 mm channel); with
# fromFluid the same case flows, steady from 2.2 s (water 0.962, sand 0.677
# m/s, cv 0.225 held). The committed protocol/ runs (2 mm only) predate
# this setting.
FED_SETS = ("constant/couplingProperties:feedCoeffs/momentum+=fromFluid",)
FED_WIDTHS = [2e-3, 4e-3]
# The clog limit at an end of the pressure range as well, (W, dp): 2 mm
# at 5000 Pa. Not at 100 Pa: there the 2 mm channel's sand front travels
# 0.17 m in 5 s (cv 0.10, 2026-12-24), so a case needs about 15 s
# simulated to reach the outlet (about 4 CPU min, 1 h for the 3-seed
# search); 4 mm at 5000 Pa is turbulent (clear water at 13 m/s)
FED_END_LIMITS = [(2e-3, 5000)]


def protocol_plan():
    """The reference's protocol (issue 14): 0.5 m channels of clear water
    with sand fed at the inlet at cv. Per width: the clog limit at
    DP_LIMIT, and in FED_END_LIMITS at the pressure range's end, with
    every seed of the search at every tried cv (seeds 1-3 over
    FED_CV_GRID, then one bisection with 3 seeds); and the velocities over
    the pressure range at FED_DP_CV"""
    specs, searches = [], []
    limits = [(W, DP_LIMIT) for W in FED_WIDTHS] + FED_END_LIMITS
    for W, dp in limits:
        search = LimitSearch(W, FED_CV_GRID[W], 1, dp=dp, kind="fed", group="fedlimit",
                             sets=FED_SETS)
        searches.append(search)
        # the search starts from these: every seed at every grid cv
        specs += [search.spec(cv, sd) for cv in FED_CV_GRID[W] for sd in search.seeds]
    for W in FED_DP_WIDTHS:
        for dp in DP_GRID:
            if (W, dp) not in limits:
                specs.append(make_spec("fed", W, dp, FED_DP_CV, 1, True, "fedgrid", None, FED_SETS))
    return specs, searches


# The reference's unknowns, one at a time from the tutorials' settings:
# (label, dictionary overrides, bisection levels: one for every row, so
# the limits compare; the stiffer rows cost 4-6 CPU min, 2026-12-17). The DEM substep follows
# the stiffer contacts (the time-step guard's critical step: 3.85e-7 s at
# 1e5 N/m, 1.84e-7 s for Hertz at 70 GPa and 1 m/s, against 1.2e-6 s).
DEM = "constant/demProperties:"
SENSITIVITY = [
    ("tutorial settings", (), 1),
    ("gravity none", ("constant/g:value=(0 0 0)",), 1),
    ("gravity along the flow", ("constant/g:value=(9.81 0 0)",), 1),
    ("apparent radius 1.1", (DEM + "apparentRadiusRatio=1.1",), 1),
    ("apparent radius 1.25", (DEM + "apparentRadiusRatio=1.25",), 1),
    ("apparent radius 1.5", (DEM + "apparentRadiusRatio=1.5",), 1),
    ("pair lubrication radius: grain", (DEM + "contact/lubricationRadius=grain",), 1),
    ("lubrication off", (DEM + "contact/lubrication=false",), 1),
    ("friction 0.3", (DEM + "contact/frictionCoefficient=0.3",), 1),
    ("friction 0.7", (DEM + "contact/frictionCoefficient=0.7",), 1),
    ("noSlip walls (no wall law)", ("0.orig/U:boundaryField/walls/type=noSlip",), 1),
    ("normal stiffness 1e5 N/m", (DEM + "contact/normalStiffness=1e5",
                                  "constant/couplingProperties:nSubsteps=320"), 1),
    ("Hertz (E 70 GPa)", (DEM + "contact/normalModel=hertz",
                          "constant/couplingProperties:nSubsteps=660"), 1),
]
SENS_W = 2e-3
SENS_CV_GRID = [0.10, 0.18, 0.28, 0.39, 0.49]
SENS_DP = [100, 1000, 5000]   # the ratio's change with pressure, at cv 0.10


def sensitivity_plan():
    """Each unknown of SENSITIVITY on the W = SENS_W periodic segment: the
    clog limit at DP_LIMIT (seed 1 over SENS_CV_GRID, 3 seeds at the
    bracket, `levels` bisections) and the ratio at cv 0.10 over SENS_DP"""
    specs, searches = [], []
    for i, (label, sets, levels) in enumerate(SENSITIVITY):
        group = f"sens{i:02d}"
        search = LimitSearch(SENS_W, SENS_CV_GRID, levels, group=group, sets=sets)
        searches.append(search)
        specs += [search.spec(cv, 1) for cv in SENS_CV_GRID]
        specs += [make_spec("periodic", SENS_W, dp, 0.10, 1, True, group, None, sets)
                  for dp in SENS_DP if dp != DP_LIMIT]
    return specs, searches


def plan(mode):
    """(list of specs, list of LimitSearch) for a mode"""
    specs, searches = [], []
    if mode == "protocol":
        return protocol_plan()
    if mode == "sensitivity":
        return sensitivity_plan()
    if mode == "smoke":
        specs.append(make_spec("periodic", 2e-3, 1000, 0.10, 1, True, "smoke", 0.3))
        specs.append(make_spec("periodic", 4e-3, 1000, 0.28, 1, True, "smoke", 0.3))
        return specs, searches
    cvs = CV_GRID if mode == "full" else [0.10, 0.28, 0.49]
    dps = DP_GRID if mode == "full" else [100, 1000, 5000]
    for W in W_GRID:
        for dp in dps:
            for cv in cvs:
                specs.append(make_spec("periodic", W, dp, cv, group="grid"))
        searches.append(LimitSearch(W, cvs, 2 if mode == "full" else 1))
    # lubrication off beside the grid's lubrication-on cases
    lub = [(2e-3, 1000, 0.10), (2e-3, 1000, 0.14), (2e-3, 1000, 0.18), (2e-3, 5000, 0.10),
           (4e-3, 1000, 0.28), (4e-3, 1000, 0.39), (4e-3, 1000, 0.49), (4e-3, 5000, 0.28)]
    if mode != "full":
        lub = [(2e-3, 1000, 0.10), (4e-3, 1000, 0.28)]
    for W, dp, cv in lub:
        specs.append(make_spec("periodic", W, dp, cv, 1, False, "lubrication"))
    # full-length channels: where both apply, against the segments
    if mode == "full":
        specs.append(make_spec("full", 2e-3, 1000, 0.10, 1, True, "full", 3.0))
        specs.append(make_spec("full", 2e-3, 1000, 0.28, 1, True, "full", 1.0))
    return specs, searches


def priority(s):
    """Lower runs first, so that a partial run already holds every finding:
    the limit search (it waits for the grid at DP_LIMIT, which comes
    next), the lowest and highest pressures, lubrication off, the full
    channels, the other pressures; longest first within a rank"""
    g = s["group"]
    if g in ("limit", "fedlimit"):
        rank = 0
    elif g.startswith("sens"):   # row by row, the limit first
        rank = int(g[4:]) + (0.5 if s["dp"] != DP_LIMIT else 0.0)
    elif g == "grid":
        rank = 1 if s["dp"] == DP_LIMIT else 2 if s["dp"] in (min(DP_GRID), max(DP_GRID)) else 5
    else:
        rank = {"lubrication": 3, "full": 4}.get(g, 2)
    return (rank, -estimate_cpu(s))


# ---------------------------------------------------------------- CSV

def write_csv(results, path):
    rows = sorted(results.values(), key=lambda r: (r["kind"], r["W"], r["dp"], r["cv"], r["seed"], not r["lub"]))
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(CSV_COLUMNS)
        for r in rows:
            if r.get("status") == "ok":
                r = dict(r, **classify(r))   # results of older drivers too
            out = []
            for c in CSV_COLUMNS:
                if c == "W_mm":
                    v = r["W"] * 1e3
                elif c == "dp_Pa":
                    v = r["dp"]
                elif c == "gradient_Pa_per_m":
                    v = r["dp"] / REF_LENGTH
                elif c == "lubrication":
                    v = "on" if r["lub"] else "off"
                elif c in ("clogged", "flows"):
                    v = "" if c not in r else ("yes" if r[c] else "no")
                elif c == "sets":
                    v = ";".join(r.get("sets", []))
                else:
                    v = r.get(c, "")
                if isinstance(v, float):
                    v = "" if math.isnan(v) else f"{v:.6g}"
                out.append(v)
            w.writerow(out)
    os.replace(tmp, path)


# ---------------------------------------------------------------- main

def hms(s):
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def parse_custom(text):
    """-case kind=periodic,W=2,dp=1000,cv=0.1,seed=1,lub=1,end=0.3 (W in mm)"""
    items = [item.split("=", 1) for item in text.split(",") if item]
    sets = [v for k, v in items if k == "set"]
    kv = {k: v for k, v in items if k != "set"}
    known = {"kind", "W", "dp", "cv", "seed", "lub", "end", "group"}
    try:
        if set(kv) - known:
            raise ValueError(f"unknown key(s) {', '.join(sorted(set(kv) - known))}")
        return make_spec(kv.get("kind", "periodic"), float(kv["W"]) * 1e-3, float(kv["dp"]),
                         float(kv["cv"]), int(kv.get("seed", 1)), kv.get("lub", "1") in ("1", "on", "true"),
                         kv.get("group", "custom"), float(kv["end"]) if "end" in kv else None, sets)
    except (KeyError, ValueError) as e:
        sys.exit(f"study: -case {text!r}: {e}; expected kind=periodic|full|fed,W=<mm>,dp=<Pa>,cv=<0-1>"
                 "[,seed=,lub=0|1,end=<s>,set=<file>:<entry>=<value>...]")


def main():
    global RUN_ENV
    ap = argparse.ArgumentParser(prog="Allrun", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-smoke", action="store_true", help="two tiny cases (0.3 s each), outputs in work/smoke")
    ap.add_argument("-quick", action="store_true", help="3 cv x 3 dp x 2 W, one bisection, outputs in work/quick")
    ap.add_argument("-protocol", action="store_true",
                    help="the reference's protocol: sand fed into full 0.5 m channels (clog limit at "
                         f"{DP_LIMIT} Pa with 3 seeds, velocities over {DP_GRID[0]}-{DP_GRID[-1]} Pa); "
                         "outputs in tutorials/study/protocol")
    ap.add_argument("-sensitivity", action="store_true",
                    help="the reference's unknowns one at a time on the 2 mm segment (clog limit at "
                         f"{DP_LIMIT} Pa with 3 seeds, the ratio at cv 0.10 over {SENS_DP[0]}-{SENS_DP[-1]} Pa); "
                         "outputs in tutorials/study/sensitivity")
    ap.add_argument("-j", type=int, default=os.cpu_count() or 1, help="concurrent cases (default nproc)")
    ap.add_argument("-w", dest="work", help="work folder (default tutorials/study/work/<mode>)")
    ap.add_argument("-o", dest="out", help="CSV, plots and REPORT.md folder (default: tutorials/study for the full study, the work folder otherwise)")
    ap.add_argument("-case", action="append", default=[], metavar="SPEC",
                    help="run these cases instead of a plan: kind=periodic|full|fed,W=2,dp=1000,cv=0.1"
                         "[,seed=1,lub=1,end=0.3,set=constant/g:value=(0 0 0)]")
    ap.add_argument("-retry-failed", action="store_true", help="run failed cases again")
    ap.add_argument("-rerun-other-builds", action="store_true",
                    help="run again the finished cases made by another solver build (column solver_build)")
    ap.add_argument("-nice", type=int, default=0, help="nice level of the solvers (default 0)")
    ap.add_argument("-report-only", action="store_true", help="CSV, plots and report from the finished cases")
    ap.add_argument("-no-report", action="store_true", help="CSV only")
    a = ap.parse_args()
    mode = ("custom" if a.case else "smoke" if a.smoke else "quick" if a.quick
            else "protocol" if a.protocol else "sensitivity" if a.sensitivity else "full")
    work = os.path.abspath(a.work or os.path.join(HERE, "work", mode))
    out = os.path.abspath(a.out or (HERE if mode == "full" else os.path.join(HERE, mode)
                                    if mode in ("protocol", "sensitivity") else work))
    os.makedirs(os.path.join(work, "cases"), exist_ok=True)
    os.makedirs(out, exist_ok=True)
    if a.case:
        specs, searches = [parse_custom(c) for c in a.case], []
    else:
        specs, searches = plan(mode)
    env, build = snapshot_build(work) if not a.report_only else (None, "")
    if env is not None:
        env = RUN_ENV = snapshot_tutorials(work, env)
    runner = Runner(work, a.retry_failed, a.nice, env, build, a.rerun_other_builds,
                    results=os.path.join(out, "results"))
    csv_path = os.path.join(out, "study.csv")

    results = {}
    queue = {}
    for s in specs:
        queue.setdefault(case_name(s), s)
    if a.report_only:
        for name in os.listdir(os.path.join(work, "cases")):
            try:
                r = json.load(open(os.path.join(work, "cases", name, "result.json")))
            except (OSError, ValueError):
                continue
            if r.get("complete"):
                results[name] = r
        # and the committed results of these sources (an earlier session's)
        tag, kept = source_tag(), os.path.join(out, "results")
        if tag and os.path.isdir(kept):
            for f in sorted(os.listdir(kept)):
                if not f.endswith(".json") or f[:-5] in results:
                    continue
                try:
                    r = json.load(open(os.path.join(kept, f)))
                except (OSError, ValueError):
                    continue
                if r.get("complete") and r.get("solver_build") == tag:
                    results[f[:-5]] = r
        write_csv(results, csv_path)
        return report(out, csv_path, mode, a, work)

    print(f"study ({mode}): {len(queue)} planned cases" + (" + the clog-limit search" if searches else "")
          + f", {a.j} at a time; work {work}; solver build {build} (a copy); "
          f"load average {os.getloadavg()[0]:.2f}", flush=True)
    t0 = time.time()
    load0 = os.getloadavg()[0]
    done_est = 0.0
    n_done = n_run = n_fail = 0
    failures = []
    running = {}
    last_beat = time.time()
    with ThreadPoolExecutor(max_workers=a.j) as pool:
        while True:
            for se in searches:
                for s in se.next_jobs(results):
                    name = case_name(s)
                    if name not in results and name not in running:
                        queue.setdefault(name, s)
            while queue and len(running) < a.j:
                name = min(queue, key=lambda k: priority(queue[k]))
                s = queue.pop(name)
                running[name] = (pool.submit(runner.run, s), s, time.time())
            if not running:
                break
            finished, _ = wait([f for f, _, _ in running.values()], timeout=60, return_when=FIRST_COMPLETED)
            for name in [k for k, v in running.items() if v[0] in finished]:
                fut, s, started = running.pop(name)
                try:
                    r = fut.result()
                except Exception as e:    # a bug of the driver itself: recorded
                    r = dict(spec_key(s), name=name, group=s["group"], status="failed",
                             error=f"driver: {e}", complete=True)
                results[name] = r
                n_done += 1
                if r.get("status") != "ok":
                    n_fail += 1
                    failures.append(name)
                if not r.get("skipped"):
                    n_run += 1
                    done_est += estimate_cpu(s)
                # ETA: the a-priori estimates of what is left (queued, and
                # the rest of the running cases), scaled by the wall time so
                # far per estimate consumed
                elapsed = time.time() - t0
                left, consumed = sum(estimate_cpu(q) for q in queue.values()), done_est
                for rn, (_, rs, _) in running.items():
                    t_now = runner.progress.get(rn, (0.0, 0.0))[0]
                    frac = min(1.0, t_now / expected_time(rs))
                    left += estimate_cpu(rs) * (1 - frac)
                    consumed += estimate_cpu(rs) * frac
                scale = elapsed / consumed if n_run and consumed > 0 else None
                pending = sum(0 if se.done else 1 for se in searches)
                eta = f"~{hms(left * scale)}" if scale else "estimating"
                what = classify(r)["outcome"] if r.get("status") == "ok" else f"{r.get('status')}: {r.get('error', '')[:160]}"
                vel = (f" sand {r['sand_velocity']:.4g} fluid {r['fluid_velocity']:.4g} ratio {r['ratio']:.3f}"
                       if r.get("status") == "ok" else "")
                took = "" if r.get("skipped") else f" ({hms(r.get('wall_s', 0))} wall)"
                print(f"[{n_done}/{n_done + len(queue) + len(running)}{'+' if pending else ''}] "
                      f"{'kept ' if r.get('skipped') else ''}{name}: {what}{vel}{took}"
                      f" | elapsed {hms(elapsed)}, left {eta}, load {os.getloadavg()[0]:.1f}", flush=True)
                write_csv(results, csv_path)
            if time.time() - last_beat > 120 and running:
                last_beat = time.time()
                states = ", ".join(f"{k} t={runner.progress.get(k, (0, 0))[0]:.2f}s" for k in running)
                print(f"  running: {states}", flush=True)
    write_csv(results, csv_path)
    # one line per invocation (a resumed study has several): the report
    # states the sweep's wall time from these
    inv = os.path.join(work, "invocations.csv")
    new_file = not os.path.isfile(inv)
    with open(inv, "a") as f:
        if new_file:
            f.write("start_utc,wall_s,cases_run,cases_kept,not_ok,jobs,nproc,load_start,load_end,solver_build\n")
        f.write(f"{time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime(t0))},{time.time() - t0:.0f},{n_run},"
                f"{n_done - n_run},{n_fail},{a.j},{os.cpu_count()},{load0:.2f},{os.getloadavg()[0]:.2f},{build}\n")
    for se in searches:
        if se.note:
            print(f"clog limit W {se.W * 1e3:g} mm: {se.note}")
    print(f"study: {n_done} cases ({n_run} run, {n_done - n_run} kept), {n_fail} not ok"
          f"{': ' + ', '.join(failures) if failures else ''}; {hms(time.time() - t0)} wall; CSV {csv_path}")
    if not a.no_report:
        if mode in ("full", "quick"):
            drop_test(work, out)
        rc = report(out, csv_path, mode, a, work)
        if rc:
            return rc
    return 0


def drop_test(work, out):
    """tutorials/dropTest in a copy (about 2 s): immersed restitution
    against St for the report, plots/dropTest.png and plots/dropTest.txt"""
    d = os.path.join(work, "dropTest")
    if os.path.exists(d):
        shutil.rmtree(d)
    shutil.copytree(os.path.join(TUT, "dropTest"), d)
    with open(os.path.join(d, "log.Allrun"), "w") as f:
        r = subprocess.run([os.path.join(d, "Allrun")], cwd=d, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        print(f"study: tutorials/dropTest failed (see {d}/log.Allrun); no restitution figure")
        return
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    shutil.copy(os.path.join(d, "dropTest.png"), os.path.join(out, "plots", "dropTest.png"))
    lines = []
    for name, label in (("dropTest.csv", "d = 0.25 mm"), ("dropTestPair.csv", "d = 0.6 mm (the study's sand)")):
        rows = list(csv.DictReader(open(os.path.join(d, name))))
        st = np.array([float(r["St"]) for r in rows])
        e = np.array([float(r["e_over_e_dry"]) for r in rows])
        rebound = st[e > 0]
        band = (st >= 30) & (st <= 1000)
        dev = np.abs(e[band] - np.exp(-35 / st[band])).max() if band.any() else math.nan
        lines.append(f"{label}: {len(st)} impacts, St {st.min():.3g}-{st.max():.3g}; no rebound up to St "
                     f"{st[e <= 0].max() if (e <= 0).any() else math.nan:.3g}, first rebound at St "
                     f"{rebound.min() if len(rebound) else math.nan:.3g}; e/e_dry within {dev:.2f} of "
                     f"exp(-35/St) for 30 <= St <= 1000; e/e_dry at the largest St {e[np.argmax(st)]:.2f}")
    with open(os.path.join(out, "plots", "dropTest.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


def report(out, csv_path, mode, a, work):
    if a.no_report:
        return 0
    if mode == "protocol":
        cmd = [sys.executable, os.path.join(HERE, "protocol.py"), csv_path, out, work]
    elif mode == "sensitivity":
        cmd = [sys.executable, os.path.join(HERE, "protocol.py"), "-sensitivity", csv_path, out]
    else:
        cmd = [sys.executable, os.path.join(HERE, "analyse.py"), csv_path, out, mode, work]
    return subprocess.run(cmd).returncode


if __name__ == "__main__":
    sys.exit(main())
