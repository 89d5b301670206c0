#!/usr/bin/env python3
"""Cost of a coarse step: the coarse tissue19's drying series (examples/tissue19/tissue19.in
-var fluid coarse, 96 wall particles per cell, the deck's defaults, every state to its steady
state) at 1 rank, the run loops' time over their steps (LAMMPS' "Loop time" lines of the log),
for one or more LAMMPS builds run in turn (interleaved repeats, so that a build compared with
another shares the machine's state). The step counts are printed too: builds that differ at
round-off end their states at other windows of the steady criterion.

    . build/env.sh && /usr/bin/python3 bench/coarse_step.py [--lmp PATH ...] [--repeats 2]
        [--nwall 96] [--rings 2] [--var NAME VALUE ...]

--lmp: an lmp executable (default: lmp on PATH); its folder's liblammps goes first on
LD_LIBRARY_PATH, so a copied build (lmp + liblammps.so.0 in one folder) runs as itself.
"""

import argparse
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

import tissue_cost  # next to this script: the tissue deck's paths and lmp_env


def loop_totals(log_text):
    """Summed loop seconds and steps of every run in a LAMMPS log."""
    seconds = steps = 0
    for m in re.finditer(r"^Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log_text,
                         re.MULTILINE):
        seconds += float(m.group(1))
        steps += int(m.group(2))
    return seconds, steps


def run_once(lmp, args, extra, collect=None):
    """Loop seconds and steps of one run; with `collect`, also what it returns for the run's
    folder (before the folder goes)."""
    with tempfile.TemporaryDirectory(prefix="coarse_step_") as tmp:
        work = pathlib.Path(tmp) / "tissue19"
        work.mkdir()
        shutil.copy(tissue_cost.TISSUE, work)
        (pathlib.Path(tmp) / "common").symlink_to(tissue_cost.RECIPE.parent)
        env = tissue_cost.lmp_env(pathlib.Path(lmp).resolve().parent)
        cmd = [lmp, "-in", "tissue19.in", "-var", "name", "tissue", "-var", "fluid", "coarse",
               "-var", "nwall", str(args.nwall), "-var", "rings", str(args.rings),
               "-var", "images", "no", "-log", "log.lammps", "-nocite"] + extra
        done = subprocess.run(cmd, cwd=work, env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True)
        text = (work / "log.lammps").read_text() if (work / "log.lammps").exists() else ""
        if done.returncode != 0:
            sys.exit(f"{lmp}: exit {done.returncode}: {done.stderr.strip()[-400:]}")
        seconds, steps = loop_totals(text)
        if steps == 0:
            sys.exit(f"{lmp}: no run loop in {work / 'log.lammps'}")
        return (seconds, steps) if collect is None else (seconds, steps, collect(work))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", action="append", help="lmp executable (repeatable)")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--nwall", type=int, default=96)
    ap.add_argument("--rings", type=int, default=2)
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="a deck variable (repeatable)")
    args = ap.parse_args()
    builds = args.lmp or ["lmp"]
    resolved = []
    for b in builds:
        path = shutil.which(b)
        if path is None:
            ap.error(f"--lmp {b}: no such executable (source build/env.sh)")
        resolved.append(path)
    extra = [x for name, value in args.var for x in ("-var", name, value)]
    print("| build | repeat | loop s | steps | us a step |")
    print("|---|---|---|---|---|")
    for rep in range(args.repeats):
        for b in resolved:
            seconds, steps = run_once(b, args, extra)
            print(f"| {b} | {rep + 1} | {seconds:.2f} | {steps} | {1e6 * seconds / steps:.1f} |",
                  flush=True)


if __name__ == "__main__":
    main()
