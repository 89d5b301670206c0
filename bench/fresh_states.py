#!/usr/bin/env python3
"""The fresh tissue's two steady states (issue #10): the coarse tissue19 (examples/tissue19,
-var fluid coarse, 96 wall particles per cell) in its first, fresh state alone, taken to a steady
state by a criterion 10,000 times tighter than the deck's (steady_tol 1e-8: no internal cell's
area changes by more than 1e-8 over the window) along several paths: the deck's dynamics, the
same with coarse_drag 0.1, with the wall's mass alone (coarse_inertia none), with damp 3, the
short schedule, and FIRE from the built tissue (-var method quasistatic -var fresh minimize,
converged to the deck's force tolerance). All are steady states of the same forces (drag, damp
and inertia act on the motion only). Per path: the steps (FIRE: iterations), how the state
ended, the internal cells' mean area, the elongation EL of the centre cell and the mean EL of
the first ring's six cells, and the largest per-cell difference of A and EL from the first
path's (the deck's). Writes results/fresh_states.csv; LAMMPS runs in a temporary folder.

    . build/env.sh && /usr/bin/python3 bench/fresh_states.py [--nwall 96] [--lmp PATH]
"""

import argparse
import csv
import pathlib
import shutil

import coarse_step  # next to this script: one run of the coarse tissue19 deck
from plantcell.sweep import tables

HERE = pathlib.Path(__file__).resolve().parent

PATHS = [    # (label, deck variables)
    ("the deck's dynamics", []),
    ("coarse_drag 0.1", ["coarse_drag", "0.1"]),
    ("the wall's mass alone", ["coarse_inertia", "none"]),
    ("coarse_damp 3", ["coarse_damp", "3"]),
    ("schedule short", ["schedule", "short"]),
    ("FIRE from the built tissue", ["method", "quasistatic", "fresh", "minimize",
                                    "min_iter", "100000"]),
]
FRESH = ["states", "1.0", "nstates", "1", "steady_tol", "1e-8"]


def fresh_state(work):
    """The state's cells (cell: row of the .csv.cells), its steps and whether it ended steady
    (the drying fix's per-state table: a minimize's iterations, 1 if it converged), from a
    finished run's folder."""
    rows = {int(r["cell"]): r for r in csv.DictReader(open(work / "tissue.csv.cells"))
            if r["state"] == "1"}
    state = next(r for r in csv.DictReader(open(work / "tissue.csv")) if r["state"] == "1")
    return rows, int(state["steps"]), state["steady"] == "1"


def write(path, table):
    path.parent.mkdir(exist_ok=True)
    tables.write_csv(path, [{k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()}
                            for row in table])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--nwall", type=int, default=96)
    ap.add_argument("--lmp", default="lmp", help="lmp executable (default: lmp on PATH)")
    ap.add_argument("--out", type=pathlib.Path, default=HERE / "results" / "fresh_states.csv")
    args = ap.parse_args()
    args.rings = 2
    lmp = shutil.which(args.lmp)
    if lmp is None:
        ap.error(f"--lmp {args.lmp}: no such executable (source build/env.sh)")
    table, first = [], None
    for label, variables in PATHS:
        extra = []
        for name, value in zip(variables[::2] + FRESH[::2], variables[1::2] + FRESH[1::2]):
            extra += ["-var", name, value]
        _, _, (cells, steps, steady) = coarse_step.run_once(lmp, args, extra, fresh_state)
        minimized = "minimize" in variables    # fresh minimize: FIRE's iterations
        how = {(True, True): "converged", (True, False): "NOT converged",
               (False, True): "steady", (False, False): "cap reached"}[(minimized, steady)]
        internal = [c for c, r in cells.items() if r["internal"] == "1"]
        ring1 = [c for c in internal if c != 1]    # molecule 1: the centre cell
        first = first or cells
        row = {"path": label, "steps": steps, "ended": how,
               "A_internal_mean": sum(float(cells[c]["A"]) for c in internal) / len(internal),
               "EL_centre": float(cells[1]["EL"]),
               "EL_ring1_mean": sum(float(cells[c]["EL"]) for c in ring1) / len(ring1)}
        for q in ("A", "EL"):
            row[f"d{q}_max_pct"] = 100.0 * max(abs(float(cells[c][q]) / float(first[c][q]) - 1.0)
                                                for c in cells)
        table.append(row)
        write(args.out, table)    # after every path: a later failure keeps the earlier rows
        print(f"{label:28s} {steps:7d} {how:13s} A {row['A_internal_mean']:.6e}  EL centre "
              f"{row['EL_centre']:.5f} ring 1 {row['EL_ring1_mean']:.5f}  vs the deck's: A "
              f"{row['dA_max_pct']:.3f} %, EL {row['dEL_max_pct']:.3f} %", flush=True)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
