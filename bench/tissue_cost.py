#!/usr/bin/env python3
"""Cost per particle-step of the full-resolution 19-cell tissue and of the fluid box (issue #8).

(a) examples/tissue19 at full resolution (96 wall particles per cell, 12,996 particles: fix
plantcell/fluid + plantcell/osmosis + plantcell/drying, SPH + LJ contacts, wall and pectin
bonds, bending, fix nve + enforce2d) and (b) the fluid box of sph_fluid.py (pair
plantcell/sph + fix plantcell/fluid, 14,400 particles), both at 1 rank under callgrind:
instructions per particle-step of the run loop (valgrind --toggle-collect on Verlet::run),
counted over a warm-up run plus a measured run, minus the same deck with a 0-step measured run
(so set-up, the warm-up and the first run's one-off work cancel), divided by atoms x steps.
Also the instructions grouped by where they go (pair styles, each fix, bonds, angles,
neighbour lists, ...) from the call graph. Optionally (c) LAMMPS loop time per particle-step
at 1 and 2 ranks, best of 3 interleaved repeats.

The tissue deck is examples/tissue19/tissue19.in as it is (its recipe examples/common/drying.in
builds the tissue and defines everything) with 'nstates 0' (the recipe's own run is 0 steps),
'images no', no thermo output but at the end of each run, and a first state 4 x warm-up steps
long, followed by 'run <warm-up>' and 'run <steps>': the warm-up is the state's settling
quarter, the measured steps are the part of a state with bending and wall contraction on.
Per-atom rho/P output (compute plantcell/rho/atom) is not requested by this deck, so it costs
nothing here; the breakdown shows it (0) next to the rest.

Writes results/tissue_cost.csv (the numbers) and results/tissue_cost_breakdown.csv; LAMMPS
runs in a temporary folder.

    . build/env.sh && /usr/bin/python3 bench/tissue_cost.py [--steps 200] [--warmup 100]
        [--time-steps 1500] [--repeats 3] [--no-timing] [--nwall 96] [--out CSV]
"""

import argparse
import collections
import csv
import os
import pathlib
import re
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
import sph_fluid  # noqa: E402  (the fluid box deck, next to this script: shared so the two benches run the same box)

TISSUE = ROOT / "examples" / "tissue19" / "tissue19.in"
RECIPE = ROOT / "examples" / "common" / "drying.in"
TOGGLE = "LAMMPS_NS::Verlet::run(int)"


NWALL = 96    # wall particles per cell of the tissue cases (--nwall)


def tissue_deck(warmup, steps, recipe=RECIPE):
    """examples/tissue19/tissue19.in with its recipe included by absolute path, its own run
    made 0 steps, then 'run warmup' and 'run steps'. The first state is made 4 x warmup steps
    long, so the warm-up is exactly its settling phase (the first quarter of every state:
    bending and wall contraction off) and the measured steps are the rest of the state
    (bending on, contraction ramped in over the next quarter), as for 3/4 of every run of the
    example. Thermo output only at the last step of each run (as in the fluid box deck)."""
    if steps > 3 * warmup:
        raise SystemExit(f"tissue19: {steps} measured steps need a warm-up of at least "
                         f"{-(-steps // 3)} (the first state is 4 x warm-up steps long)")
    text = TISSUE.read_text().replace("../common/drying.in", str(recipe))
    if str(recipe) not in text:
        raise SystemExit(f"{TISSUE} does not include ../common/drying.in any more")
    # the recipe's defaults run states to steady state with dt auto and one settling state;
    # here: states of fixed length, each settling a quarter, at the examples' former 2 ns
    head = (f"variable nwall index {NWALL}\nvariable nstates index 0\nvariable images index no\n"
            f"variable steps index {4 * warmup}\nvariable thermo_every index 1000000000\n"
            "variable steady_tol index 0\nvariable settle index 0.25\nvariable dt index 2e-9\n")
    return head + text + f"\nrun {warmup}\nrun {steps}\n"


def box_deck(warmup, steps, n=120):
    """The fluid box of sph_fluid.py (pair plantcell/sph + fix plantcell/fluid), its warm-up
    run made `warmup` steps."""
    deck = sph_fluid.OURS.format(n=n, steps=steps)
    if "run             100\n" not in deck:
        raise SystemExit("sph_fluid.OURS has no 'run 100' warm-up any more")
    return deck.replace("run             100\n", f"run             {warmup}\n", 1)


def lmp_env(libdir=None):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    if libdir:
        env["LD_LIBRARY_PATH"] = f"{libdir}:{env.get('LD_LIBRARY_PATH', '')}"
    return env


def build_id():
    """The source the build on PATH should come from: commit, and whether src/ has changes."""
    try:
        head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--", "src"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return head + ("+src changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def mpi_transport():
    """Open MPI's shared-memory settings the timed runs inherit (build/env.sh sets them)"""
    keys = ("OMPI_MCA_btl_vader_single_copy_mechanism", "OMPI_MCA_btl_vader_eager_limit")
    return " ".join(f"{k[len('OMPI_MCA_btl_vader_'):]}={os.environ[k]}" for k in keys
                    if k in os.environ) or "Open MPI defaults"


def last_loop(log):
    loop = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                      log)[-1]
    return float(loop[0]), int(loop[2]), int(loop[3])


# ---------------------------------------------------------------------------------------------
# callgrind


def parse_callgrind(path):
    """Self cost per function name, inclusive cost and number of calls per call edge (caller,
    callee) from a callgrind output file (one event, Ir; names may be compressed)."""
    names, self_cost, edges = {}, collections.Counter(), collections.Counter()
    calls = collections.Counter()
    fn = cfn = None
    pending_call = False
    total = None

    def name_of(value):
        m = re.match(r"\((\d+)\)(?: (.*))?$", value)
        if not m:
            return value
        if m.group(2) is not None:
            names[m.group(1)] = m.group(2)
        return names[m.group(1)]

    with open(path, errors="replace") as fh:
        for line in fh:
            c = line[:1]
            if c.isdigit() or c in "+-*":
                parts = line.split()
                cost = int(parts[1]) if len(parts) > 1 else 0
                if pending_call:
                    edges[(fn, cfn)] += cost
                    pending_call = False
                else:
                    self_cost[fn] += cost
            elif line.startswith("fn="):
                fn = name_of(line[3:].rstrip("\n"))
            elif line.startswith("cfn="):
                cfn = name_of(line[4:].rstrip("\n"))
            elif line.startswith("calls="):
                pending_call = True
                calls[(fn, cfn)] += int(line[6:].split()[0])
            elif line.startswith(("summary:", "totals:")):
                total = int(line.split()[1])
    return total, self_cost, edges, calls


def callgrind(deck, workdir, tag, lmp=("lmp",), libdir=None):
    """Run the deck under callgrind, collecting only inside Verlet::run; return
    (instructions, atoms, self costs, call edges)."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / f"in.{tag}").write_text(deck)
    out = workdir / f"callgrind.{tag}"
    proc = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                           f"--toggle-collect={TOGGLE}", *lmp, "-in", f"in.{tag}", "-log",
                           f"log.{tag}", "-screen", "none", "-nocite"],
                          cwd=workdir, env=lmp_env(libdir), capture_output=True, text=True)
    if proc.returncode != 0:
        log = workdir / f"log.{tag}"
        tail = log.read_text().splitlines()[-5:] if log.exists() else []
        raise SystemExit(f"callgrind run failed in {workdir}:\n" + "\n".join(tail)
                         + "\n" + proc.stderr[-2000:])
    _, _, atoms = last_loop((workdir / f"log.{tag}").read_text())
    total, self_cost, edges, _ = parse_callgrind(out)
    return total, atoms, self_cost, edges


# where the instructions go: each call made by the integrator's dispatchers (Verlet::run,
# Modify::*, PairHybrid::compute) is charged, with everything below it, to the group of the
# function called; the dispatchers' own instructions are 'integrator'. Calls from one plantcell
# fix into another (fix plantcell/fluid's final_integrate -> osmosis' exchange) are moved to the
# callee's group.
DISPATCH = re.compile(r"^LAMMPS_NS::(Verlet::run\(int\)|Modify::|PairHybrid::compute\()")
GROUPS = [
    ("SPH pair", r"PairPlantCellSPH::"),
    ("LJ contacts", r"PairPlantCellLJ::"),
    ("fix plantcell/fluid", r"FixPlantCellFluid::"),
    ("fix plantcell/osmosis", r"FixPlantCellOsmosis::"),
    ("fix plantcell/drying", r"FixPlantCellDrying::"),
    ("compute plantcell/rho/atom", r"ComputePlantCellRhoAtom::"),
    ("bonds (wall, pectin)", r"Bond"),
    ("angles (bending)", r"Angle"),
    ("fix nve + enforce2d", r"FixNVE::|FixEnforce2D::"),
    ("neighbour lists", r"Neighbor::|NPair|NBin|NStencil|NTopo"),
    ("comm + pbc", r"Comm|Domain::|Irregular"),
    ("force clear", r"Verlet::force_clear"),
    ("output (thermo at the run's last step)", r"Output::|Thermo::|Dump"),
    ("timers, ev_set", r"Timer::|Integrate::ev_set|Pair::ev_|ev_setup"),
]
GROUPS = [(g, re.compile(p)) for g, p in GROUPS]


def group_of(name):
    for g, pat in GROUPS:
        if pat.search(name):
            return g
    return "other"


def breakdown(self_cost, edges):
    """Instructions per group, and per (group, entry function) for the detail."""
    groups, entries = collections.Counter(), collections.Counter()
    for name, cost in self_cost.items():
        if name and DISPATCH.search(name):
            groups["integrator"] += cost
    for (caller, callee), cost in edges.items():
        if caller and DISPATCH.search(caller) and not DISPATCH.search(callee):
            g = group_of(callee)
            groups[g] += cost
            entries[(g, callee)] += cost
    # a plantcell fix's entry calling into another plantcell fix: charged to the one called
    entry_fns = {fn for (_, fn) in entries}
    for (caller, callee), cost in edges.items():
        gc, gd = group_of(caller), group_of(callee)
        if (caller in entry_fns and gc.startswith("fix plantcell")
                and gd.startswith("fix plantcell") and gc != gd):
            groups[gc] -= cost
            groups[gd] += cost
            entries[(gd, f"{callee} (from {caller.split('::')[-1].split('(')[0]})")] += cost
    return groups, entries


def helpers(self_cost, edges, pattern=r"PlantCell(Wall|Fluid|Osmosis|Drying|Health|Registry)"):
    """Inclusive cost of every call made by a plantcell fix function to a helper or to MPI /
    libc, for the detail of the fixes (geometry, health checks, forward comm, ...)."""
    pat = re.compile(pattern)
    out = collections.Counter()
    for (caller, callee), cost in edges.items():
        if caller and pat.search(caller) and group_of(callee) in ("other", "comm + pbc"):
            out[(caller, callee)] += cost
    for name, cost in self_cost.items():
        if name and pat.search(name):
            out[(name, "(self)")] += cost
    return out


def per_step_cost(deck_of, steps, warmup, workdir, tag, **kw):
    """Instructions per particle-step of `steps` steps: (warm-up + steps) minus (warm-up + 0)."""
    full, atoms, s1, e1 = callgrind(deck_of(warmup, steps), workdir / tag, "full", **kw)
    base, _, s0, e0 = callgrind(deck_of(warmup, 0), workdir / tag, "base", **kw)
    norm = float(steps * atoms)
    g1, d1 = breakdown(s1, e1)
    g0, d0 = breakdown(s0, e0)
    h1, h0 = helpers(s1, e1), helpers(s0, e0)
    per = lambda a, b: {k: (a[k] - b.get(k, 0)) / norm for k in a}  # noqa: E731
    return dict(per_particle_step=(full - base) / norm, atoms=atoms, steps=steps,
                full=full, base=base, groups=per(g1, g0), entries=per(d1, d0),
                helpers=per(h1, h0))


# ---------------------------------------------------------------------------------------------
# wall time


SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


def sections(log):
    """The last run's MPI task timing breakdown: average seconds per section (LAMMPS' timers;
    with 2 ranks a section's average includes its waits for the other rank)."""
    out = {}
    if "MPI task timing breakdown" not in log:    # e.g. 'timer off'
        return out
    table = log[log.rindex("MPI task timing breakdown"):]
    for name in SECTIONS:    # min | avg | max ...; Other has its average only
        pat = (r"^Other\s*\|\s*\|\s*(\S+)" if name == "Other"
               else rf"^{name}\s*\|\s*\S+\s*\|\s*(\S+)\s*\|")
        m = re.search(pat, table, re.M)
        if m:
            out[name] = float(m.group(1))
    return out


def timed(deck, nprocs, workdir, env=None):
    """ns per particle-step of the deck's last run, and its sections in ns per particle-step
    (env: the runs' environment, lmp_env() by default)"""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.time").write_text(deck)
    subprocess.run(["mpirun", "-np", str(nprocs), "lmp", "-in", "in.time", "-log", "log.time",
                    "-nocite", "-screen", "none"], cwd=workdir,
                   env=lmp_env() if env is None else env, check=True)
    log = (workdir / "log.time").read_text()
    sec, steps, atoms = last_loop(log)
    norm = 1e9 / (steps * atoms)
    return sec * norm, {k: v * norm for k, v in sections(log).items()}


# ---------------------------------------------------------------------------------------------


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200, help="measured steps under callgrind")
    ap.add_argument("--warmup", type=int, default=100, help="steps run before the measured run")
    ap.add_argument("--time-steps", type=int, default=1500,
                    help="timed steps (c); the tissue's warm-up is then a third of them")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-timing", action="store_true", help="skip (c)")
    ap.add_argument("--nwall", type=int, default=96,
                    help="wall particles per cell of the tissue (default 96, full resolution)")
    ap.add_argument("--out", type=pathlib.Path, default=HERE / "results" / "tissue_cost.csv")
    args = ap.parse_args()
    global NWALL
    NWALL = args.nwall

    cases = (("tissue19", tissue_deck), ("fluid box", box_deck))
    rows, brows, cost = [], [], {}
    build = build_id()
    print(f"build: {build}; MPI transport: {mpi_transport()}", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        for name, deck_of in cases:
            r = per_step_cost(deck_of, args.steps, args.warmup, tmp, name.replace(" ", "_"))
            cost[name] = r
            rows.append(dict(case=name, build=build, atoms=r["atoms"],
                             nwall=NWALL if name.startswith("tissue") else "", ranks=1,
                             method="callgrind",
                             steps=args.steps, warmup=args.warmup,
                             value=round(r["per_particle_step"], 1),
                             unit="instructions per particle-step"))
            print(rows[-1], flush=True)
            for g, v in sorted(r["groups"].items(), key=lambda kv: -kv[1]):
                brows.append(dict(case=name, kind="group", group=g, name="", value=round(v, 2)))
            for (g, fn), v in sorted(r["entries"].items(), key=lambda kv: -kv[1]):
                if abs(v) >= 0.05:
                    brows.append(dict(case=name, kind="entry", group=g, name=fn, value=round(v, 2)))
            for (caller, callee), v in sorted(r["helpers"].items(), key=lambda kv: -kv[1]):
                if abs(v) >= 0.05:
                    brows.append(dict(case=name, kind="plantcell call", group=caller,
                                      name=callee, value=round(v, 2)))
        times, parts = {}, {}
        # the tissue's first state is 4 x warm-up steps long (tissue_deck): a third of the timed
        # steps as warm-up keeps the timed steps in the same part of the state as under callgrind
        warm = {name: -(-args.time_steps // 3) if name.startswith("tissue19") else args.warmup
                for name, _ in cases}
        if not args.no_timing:
            for nprocs in (1, 2):
                for rep in range(args.repeats):  # interleaved: the machine's load varies
                    for name, deck_of in cases:
                        ns, sec = timed(deck_of(warm[name], args.time_steps), nprocs,
                                        tmp / f"time_{name.replace(' ', '_')}_{nprocs}_{rep}")
                        key = (name, nprocs)
                        if ns < times.get(key, float("inf")):
                            times[key], parts[key] = ns, sec
            for (name, nprocs), ns in times.items():
                rows.append(dict(case=name, build=build, atoms=cost[name]["atoms"], ranks=nprocs,
                                 method=f"loop time, best of {args.repeats}",
                                 steps=args.time_steps, warmup=warm[name], value=round(ns, 1),
                                 unit="ns per particle-step",
                                 load_average=round(os.getloadavg()[0], 1),
                                 mpi_transport=mpi_transport()))
                print(rows[-1], flush=True)
                for sec_name, v in parts[(name, nprocs)].items():
                    brows.append(dict(case=name, kind=f"time section, {nprocs} ranks",
                                      group=sec_name, name="ns per particle-step",
                                      value=round(v, 2)))

    args.out.parent.mkdir(parents=True, exist_ok=True)
    with args.out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(dict.fromkeys(k for r in rows for k in r)))
        w.writeheader()
        w.writerows(rows)
    bout = args.out.with_name(args.out.stem + "_breakdown.csv")
    with bout.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(brows[0]))
        w.writeheader()
        w.writerows(brows)

    print("\n| case | particles | instructions per particle-step (callgrind, 1 rank) |"
          + ("" if args.no_timing else " ns per particle-step, 1 rank | 2 ranks |"))
    print("|---|---|---|" + ("" if args.no_timing else "---|---|"))
    for name, _ in cases:
        line = f"| {name} | {cost[name]['atoms']:,} | {cost[name]['per_particle_step']:,.0f} |"
        if not args.no_timing:
            line += f" {times[(name, 1)]:.1f} | {times[(name, 2)]:.1f} |"
        print(line)
    print("\n| where (instructions per particle-step) | "
          + " | ".join(name for name, _ in cases) + " |")
    print("|---|" + "---|" * len(cases))
    seen = {g for name, _ in cases for g in cost[name]["groups"]} | {g for g, _ in GROUPS}
    t19 = cost["tissue19"]["groups"]
    for g in sorted(seen, key=lambda g: (-t19.get(g, 0.0), g)):
        vals = [cost[name]["groups"].get(g, 0.0) for name, _ in cases]
        print(f"| {g} | " + " | ".join(f"{v:,.1f}" for v in vals) + " |")
    print("| **total** | " + " | ".join(f"**{cost[name]['per_particle_step']:,.0f}**"
                                       for name, _ in cases) + " |")
    if not args.no_timing:
        # 2-rank efficiency by section: where a 2-rank run loses against half the 1-rank time
        print("\n| LAMMPS timer section (best run), ns per particle-step | "
              + " | ".join(f"{name}, 1 rank | 2 ranks | speed-up" for name, _ in cases) + " |")
        print("|---|" + "---|---|---|" * len(cases))
        for sec_name in SECTIONS:
            cells = []
            for name, _ in cases:
                a = parts[(name, 1)].get(sec_name, 0.0)
                b = parts[(name, 2)].get(sec_name, 0.0)
                cells.append(f"{a:.1f} | {b:.1f} | " + (f"{a / b:.2f}" if b > 0 else ""))
            print(f"| {sec_name} | " + " | ".join(cells) + " |")
        print("| **loop** | " + " | ".join(
            f"**{times[(name, 1)]:.1f}** | **{times[(name, 2)]:.1f}** | "
            f"**{times[(name, 1)] / times[(name, 2)]:.2f}**" for name, _ in cases) + " |")
    print(f"\nwrote {args.out} and {bout}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
