#!/usr/bin/env python3
"""Cost of the SPH neighbour cutoff in a dried state: 'cutoff fixed' (2 h0 hmax) against
'cutoff follow' (2 h0 x the largest D/D0 + 5 %), issue #9 item 9.

examples/tissue7 at 48 wall particles per cell (1,232 particles) is dried by its own deck
(examples/common/drying.in: every state to steady state, dt auto) to X/X0 = 0.3 and a restart
file is written. From that restart, for each cutoff setting, a warm-up run (the first run after
read_restart has no wall geometry yet, so both use hmax) and a measured run (the setting in
effect) under callgrind: instructions per particle-step of the measured run (warm-up + N minus
warm-up + 0, as bench/tissue_cost.py), grouped by where they go, and the SPH neighbour pairs
per fluid particle of each setting (counted from the neighbour list with the Python module).
Both settings run in the same script run on the same restart.

Writes results/sph_cutoff.csv.

    . build/env.sh && /usr/bin/python3 bench/sph_cutoff.py [--steps 300] [--warmup 100]
"""

import argparse
import csv
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import tissue_cost  # noqa: E402  (next to this script: the callgrind runner and its breakdown)

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


def dry_tissue(workdir):
    """Run examples/tissue7 (quick) in workdir and write dried.restart at its end."""
    (workdir / "common").mkdir(parents=True)
    shutil.copy(ROOT / "examples" / "common" / "drying.in", workdir / "common")
    run = workdir / "tissue7"
    run.mkdir()
    deck = (ROOT / "examples" / "tissue7" / "tissue7.in").read_text()
    (run / "in.dry").write_text("variable images index no\nvariable nwall index 48\n" + deck
                                + "\nwrite_restart dried.restart\n")
    subprocess.run(["lmp", "-in", "in.dry", "-log", "log.dry", "-screen", "none", "-nocite"],
                   cwd=run, env=tissue_cost.lmp_env(), check=True)
    return run


def measure_deck(run, mode):
    """The dried state from the restart, the shared deck's fixes (the schedule complete:
    'halt no'), the pair style with 'cutoff <mode>'; runs appended by the caller."""
    return f"""variable pot getenv LAMMPS_POTENTIALS
read_restart    {run / 'dried.restart'}
include         ${{pot}}/apple.plantcell
pair_style      hybrid/overlay plantcell/sph cutoff {mode} plantcell/lj
include         {run / 'tissue7.data.coeffs'}
comm_modify     vel yes
neighbor        1e-6 bin
neigh_modify    delay 0 every 1 check yes
fix             fluid all plantcell/fluid fluid 2 wall 1 turgor ${{pc_P_T}} height ${{pc_Z0}} dt auto 0.7
fix             osmosis all plantcell/osmosis permeability ${{pc_L_p}}
fix             drying all plantcell/drying states 1.0 0.8 0.6 0.4 0.3 steps 200000 internal pc_internal &
                settle 0.05 first steady 1e-4 2000 halt no
fix             nve all nve
fix             2d all enforce2d
thermo          1000000000
"""


def pairs_per_fluid_particle(run, mode, warmup):
    """SPH neighbour pairs per fluid particle after the warm-up and one more 'run 0' (the
    setting in effect), from the pair's neighbour list."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
    try:
        lmp.commands_string(measure_deck(run, mode) + f"run {warmup}\nrun 0\n")
        idx = lmp.find_pair_neighlist("plantcell/sph")
        nlist = lmp.numpy.get_neighlist(idx)
        types = lmp.numpy.extract_atom("type")
        nfluid = pairs = 0
        for k in range(len(nlist)):
            i, neigh = nlist.get(k)
            if types[i] == 2:
                nfluid += 1
                pairs += sum(1 for j in neigh if types[j] == 2)
        return pairs / nfluid
    finally:
        lmp.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=300, help="measured steps under callgrind")
    ap.add_argument("--warmup", type=int, default=100, help="steps run before the measured run")
    ap.add_argument("--out", type=pathlib.Path, default=HERE / "results" / "sph_cutoff.csv")
    args = ap.parse_args()
    if not shutil.which("valgrind"):
        raise SystemExit("sph_cutoff.py: valgrind is not installed (apt-get install valgrind)")
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="plantcell-cutoff-"))
    try:
        run = dry_tissue(tmp)
        rows = []
        for mode in ("fixed", "follow"):
            def deck_of(warmup, steps, mode=mode):
                return measure_deck(run, mode) + f"run {warmup}\nrun {steps}\n"
            cost = tissue_cost.per_step_cost(deck_of, args.steps, args.warmup, tmp, mode)
            row = dict(cutoff=mode, build=tissue_cost.build_id(),
                       pairs_per_fluid_particle=pairs_per_fluid_particle(run, mode, args.warmup),
                       instructions_per_particle_step=cost["per_particle_step"],
                       sph_pair=cost["groups"].get("SPH pair", 0.0),
                       neighbour_lists=cost["groups"].get("neighbour lists", 0.0),
                       atoms=cost["atoms"], steps=cost["steps"])
            rows.append(row)
            print(f"cutoff {mode}: {row['pairs_per_fluid_particle']:.2f} SPH pairs per fluid "
                  f"particle, {row['instructions_per_particle_step']:.1f} instructions per "
                  f"particle-step (SPH pair {row['sph_pair']:.1f}, neighbour lists "
                  f"{row['neighbour_lists']:.1f})", flush=True)
        ratio = rows[1]["instructions_per_particle_step"] / rows[0]["instructions_per_particle_step"]
        print(f"follow / fixed: {ratio:.3f} in instructions per particle-step")
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with open(args.out, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {args.out}")
    finally:
        if not os.environ.get("PLANTCELL_KEEP"):
            shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
