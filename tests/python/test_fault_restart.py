"""Fault test: a tissue run killed with SIGKILL in the middle of a state, continued from its
last restart file, ends with the same per-state table as an uninterrupted run (to 1e-8
relative: the neighbour lists of the continued run are built at other steps, so sums are
reordered), and the killed run's output files are complete up to their last row."""

import csv
import os
import signal
import subprocess
import time

import pytest

from plantcell import testing as pt
from plantcell.scenes import cell as cs

pytestmark = pytest.mark.mpi

STEPS = 1000
TOTAL = 3 * STEPS


def fixes():
    return cs.schedule_fixes("run.csv", steps=STEPS) + "thermo 100\nthermo_modify flush yes\n"


def start(wd, deck, nprocs=1):
    wd.mkdir(parents=True, exist_ok=True)
    (wd / "in.deck").write_text(deck)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    screen = open(wd / "screen.txt", "a")
    # one rank, lmp itself (no launcher): SIGKILL reaches the process that writes the files
    launcher = ["mpirun", "-np", str(nprocs)] if nprocs > 1 else []
    return subprocess.Popen(launcher + [pt.lmp_executable(), "-in", "in.deck", "-log",
                                        "log.lammps", "-nocite"], cwd=wd, env=env,
                            stdout=screen, stderr=subprocess.STDOUT, start_new_session=True)


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_killed_run_continues_from_its_last_restart(tmp_path):
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=1)
    head = cs.read_tissue_commands(data) + fixes()
    ref = start(tmp_path / "ref", head + f"run {TOTAL}\n")
    assert ref.wait(timeout=600) == 0

    # the run to kill: restart files every 500 steps, alternating between two names
    victim_dir = tmp_path / "victim"
    victim = start(victim_dir, head + f"restart 500 a.restart b.restart\nrun {TOTAL}\n")
    log = victim_dir / "log.lammps"
    deadline = time.time() + 600
    while time.time() < deadline:            # kill inside state 2, after a restart at 1500
        text = log.read_text() if log.exists() else ""
        steps = [int(line.split()[0]) for line in text.splitlines()
                 if line.strip() and line.split()[0].isdigit() and len(line.split()) > 3]
        if steps and steps[-1] >= 1600:
            break
        time.sleep(0.05)
    os.killpg(victim.pid, signal.SIGKILL)
    victim.wait(timeout=60)
    # killed before the end, its table complete up to its last row (no partial line)
    killed = (victim_dir / "run.csv").read_text()
    assert killed.endswith("\n") and 1 <= len(rows(victim_dir / "run.csv")) < 3
    # and the per-cell table: whole rows, 7 per finished state, each with every column
    cells = rows(victim_dir / "run.csv.cells")
    assert (victim_dir / "run.csv.cells").read_text().endswith("\n")
    assert len(cells) == 7 * len(rows(victim_dir / "run.csv"))
    assert all(None not in r.values() and "" not in r.values() for r in cells)

    newest = max((victim_dir / n for n in ("a.restart", "b.restart") if (victim_dir / n).exists()),
                 key=lambda p: p.stat().st_mtime)
    (victim_dir / "log.lammps").rename(victim_dir / "log.killed")
    cont = start(victim_dir, f"read_restart {newest.name}\n"
                 "variable pot getenv LAMMPS_POTENTIALS\ninclude ${pot}/apple.plantcell\n"
                 f"include {data}.coeffs\n" + fixes() + f"run {TOTAL} upto\n")
    assert cont.wait(timeout=600) == 0

    got, want = rows(victim_dir / "run.csv"), rows(tmp_path / "ref" / "run.csv")
    assert [r["state"] for r in got] == ["1", "2", "3"] == [r["state"] for r in want]
    for rg, rw in zip(got, want):
        for key in rw:
            floor = 1e-12 if key in ("cx", "cy") else 1e-300
            assert float(rg[key]) == pytest.approx(float(rw[key]), rel=1e-8, abs=floor), key
