#!/usr/bin/env python3
"""Cost of fix plantcell/drying's water options: the 7-cell tissue (48 wall particles per
cell) dried 1.0 -> 0.6 with 'water turgor' (the paper's) and 'water mass' (cells drained to
their moisture), the same deck otherwise (examples/common/drying.in), at 1 and 2 ranks,
interleaved, best of 3. Reports the LAMMPS loop time per particle-step and the ratio mass /
turgor, and what each run reached (moisture, A/A0, wall solidity). Writes
results/water_options.csv.

    . build/env.sh && /usr/bin/python3 bench/water_options.py
"""

import csv
import os
import pathlib
import re
import subprocess
import sys
import tempfile

from plantcell import dump, wrinkle
from plantcell.scenes import cell as cs

HERE = pathlib.Path(__file__).resolve().parent

STEPS, REPEATS = 5000, 3


def run(water, nprocs, wd):
    """One run; returns (loop seconds, steps, atoms, last CSV row, mean internal solidity)."""
    (wd / "in.t7").write_text(cs.drying_deck(water, steps=STEPS, dt=3e-9))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    subprocess.run(["mpirun", "-np", str(nprocs), "lmp", "-in", "in.t7", "-log", "log.lammps",
                    "-nocite", "-screen", "none"], cwd=wd, env=env, check=True)
    log = (wd / "log.lammps").read_text()
    m = re.search(r"Loop time of ([\d.e+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", log)
    last = list(csv.DictReader(open(wd / "t7.csv")))[-1]
    frames = list(dump.frames(wd / "t7.dump"))
    keep = wrinkle.internal_cells(wd / "t7.csv.cells")
    sol = [v[0] for c, v in wrinkle.frame_measures(frames[-1][1]).items() if c in keep]
    return float(m.group(1)), int(m.group(2)), int(m.group(3)), last, sum(sol) / len(sol)


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for nprocs in (1, 2):
            best = {}
            for rep in range(REPEATS):
                for water in ("turgor", "mass"):
                    wd = pathlib.Path(tmp) / f"{water}-{nprocs}-{rep}"
                    wd.mkdir()
                    res = run(water, nprocs, wd)
                    if water not in best or res[0] < best[water][0]:
                        best[water] = res
            for water in ("turgor", "mass"):
                sec, steps, atoms, last, sol = best[water]
                ns = sec / (steps * atoms) * 1e9
                rows.append(dict(ranks=nprocs, water=water, ns_per_particle_step=round(ns, 1),
                                 ratio_to_turgor=round(sec / best["turgor"][0], 3),
                                 moisture=round(float(last["moisture"]), 4),
                                 A=round(float(last["A"]), 4), solidity=round(sol, 4)))
                print(rows[-1])
    out = HERE / "results" / "water_options.csv"
    with open(out, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
