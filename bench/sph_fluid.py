#!/usr/bin/env python3
"""Fluid cost benchmark: pair plantcell/sph against the stock sph/taitwater/morris.

The same 2-d periodic box of N = n x n particles (default 120 x 120 = 14,400; spacing 5 um,
h = 1.2 spacing: kernel support 2.4 spacings, ~20 neighbours), jittered and moving, in the
same script run: cost per particle-step of each style at 1 and 2 MPI ranks, their ratio and
LAMMPS' own breakdown (Pair / Neigh / Comm / Modify). Writes results/sph_fluid.csv.

    . build/env.sh && /usr/bin/python3 bench/sph_fluid.py [--n 120] [--steps 2000]
"""

import argparse
import csv
import os
import pathlib
import re
import subprocess
import tempfile

HERE = pathlib.Path(__file__).resolve().parent

COMMON = """
variable        n index {n}
variable        dx equal 5e-6
units           si
dimension       2
boundary        p p p
atom_modify     map array
lattice         sq ${{dx}}
region          box block 0 ${{n}} 0 ${{n}} -0.5 0.5
"""

OURS = COMMON + """
atom_style      angle
pair_style      plantcell/sph
create_box      1 box
create_atoms    1 box
displace_atoms  all random 0.2e-6 0.2e-6 0 4711 units box
set             type 1 mol 1
mass            1 $(1000*v_dx^2*1e-4)
pair_coeff      1 1 1000 20e6 0.1 $(1.2*v_dx) hmax 1.0
comm_modify     vel yes
neighbor        1.5e-6 bin
fix             fluid all plantcell/fluid fluid 1 turgor 200e3 height 1e-4 check 0 density_tolerance 0.5
fix             nve all nve
fix             2d all enforce2d
velocity        all create 1e13 4928 dist gaussian
timestep        1e-9
run             100
run             {steps}
"""

STOCK = COMMON + """
atom_style      sph
create_box      1 box
create_atoms    1 box
displace_atoms  all random 0.2e-6 0.2e-6 0 4711 units box
mass            1 $(1000*v_dx^2)
set             group all sph/rho 1000
pair_style      sph/taitwater/morris
pair_coeff      1 1 1000 374.17 0.1 $(2.4*v_dx)
comm_modify     vel yes
neighbor        1.5e-6 bin
fix             integrate all sph
fix             2d all enforce2d
velocity        all create 1e13 4928 dist gaussian
timestep        1e-9
run             100
run             {steps}
"""


def run(deck, nprocs, workdir):
    (workdir / "in.bench").write_text(deck)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = ["mpirun", "-np", str(nprocs), "lmp", "-in", "in.bench", "-log", "log.bench", "-nocite",
           "-screen", "none"]
    subprocess.run(cmd, cwd=workdir, env=env, check=True)
    log = (workdir / "log.bench").read_text()
    loop = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)[-1]
    t, _, steps, atoms = float(loop[0]), loop[1], int(loop[2]), int(loop[3])
    tail = log[log.rindex("Loop time of"):]
    parts = {}
    for name in ("Pair", "Neigh", "Comm", "Modify", "Output", "Other"):
        m = re.search(rf"^{name}\s*\|.*\|\s*([\d.]+)\s*$", tail, re.M)
        parts[name] = float(m.group(1)) if m else 0.0
    nb = re.search(r"Ave neighs/atom = (\S+)", tail)
    return dict(seconds=t, steps=steps, atoms=atoms, ns_per_particle_step=1e9 * t / (steps * atoms),
                neighbours=float(nb.group(1)) if nb else float("nan"), **{f"pct_{k}": v for k, v in parts.items()})


def instructions(deck, workdir):
    """Instructions of the timed run (excluding set-up) under callgrind: repeatable, unlike
    seconds on a shared 2-core machine. Single rank."""
    (workdir / "in.bench").write_text(deck)
    env = dict(os.environ)
    out = workdir / "callgrind.out"
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                    "--toggle-collect=LAMMPS_NS::Verlet::run(int)", "lmp", "-in", "in.bench",
                    "-log", "none", "-screen", "none", "-nocite"],
                   cwd=workdir, env=env, check=True, capture_output=True)
    text = out.read_text(errors="replace")
    m = re.search(r"^summary:\s+(\d+)", text, re.M) or re.search(r"^totals:\s+(\d+)", text, re.M)
    return int(m.group(1))


def best_times(styles, n, steps, repeats, nprocs, tmp):
    """Each (name, deck) of styles run `repeats` times at nprocs ranks, interleaved (the
    machine's background load varies): the fastest run of each, by name."""
    res = {}
    for rep in range(repeats):
        for name, deck in styles:
            wd = pathlib.Path(tmp) / f"{name.replace('/', '_')}_{nprocs}_{rep}"
            wd.mkdir()
            r = run(deck.format(n=n, steps=steps), nprocs, wd)
            if name not in res or r["seconds"] < res[name]["seconds"]:
                res[name] = r
    return res


def box_arguments(ap, callgrind_steps, out):
    """The options of a fluid-box benchmark: box size, steps, repeats, callgrind, output"""
    ap.add_argument("--n", type=int, default=120, help="particles per side")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--callgrind-steps", type=int, default=callgrind_steps,
                    help="instructions of this many steps under callgrind, 1 rank (0: skip)")
    ap.add_argument("--out", type=pathlib.Path, default=out)
    return ap


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args = box_arguments(ap, 0, HERE / "results" / "sph_fluid.csv").parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for nprocs in (1, 2):
            res = best_times((("plantcell/sph", OURS), ("sph/taitwater/morris", STOCK)),
                             args.n, args.steps, args.repeats, nprocs, tmp)
            for name in res:
                rows.append(dict(style=name, ranks=nprocs, repeats=args.repeats, **res[name]))
                print(rows[-1], flush=True)
            ratio = res["plantcell/sph"]["ns_per_particle_step"] / res["sph/taitwater/morris"]["ns_per_particle_step"]
            rows[-2]["ratio_to_stock"] = rows[-1]["ratio_to_stock"] = round(ratio, 3)
            print(f"ranks {nprocs}: plantcell/sph / stock = {ratio:.3f}", flush=True)
        if args.callgrind_steps:
            counts = {}
            for name, deck in (("plantcell/sph", OURS), ("sph/taitwater/morris", STOCK)):
                wd = pathlib.Path(tmp) / f"cg_{name.replace('/', '_')}"
                wd.mkdir()
                # both runs (warm-up and timed) are counted: subtract a 0-step run
                full = instructions(deck.format(n=args.n, steps=args.callgrind_steps), wd)
                base = instructions(deck.format(n=args.n, steps=0), wd)
                counts[name] = (full - base) / (args.callgrind_steps * args.n * args.n)
            ratio = counts["plantcell/sph"] / counts["sph/taitwater/morris"]
            for name, c in counts.items():
                rows.append(dict(style=name, ranks=1, repeats="callgrind",
                                 instructions_per_particle_step=round(c, 1),
                                 ratio_to_stock=round(ratio, 3)))
                print(rows[-1], flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    keys = [k for r in rows for k in r]
    with args.out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(dict.fromkeys(keys)))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
