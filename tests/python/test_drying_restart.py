"""Restart is part of the design: fix plantcell/fluid, plantcell/osmosis and plantcell/drying
each write and read what they own, so a tissue7 schedule continued from a restart file
written anywhere (inside a settling phase, after it, at a state boundary, in the last state)
ends every state as the uninterrupted run does, and its per-state table has every row once;
``run N`` twice equals ``run 2N``; and write_data -> read_data in the middle of a schedule
continues it.

Schedule: 7 cells, 48 wall particles per cell, X/X0 = 1.0, 0.8, 0.6 with 1000 steps of 3 ns
per state (settling 250 steps, contraction ramp 250 steps).

With 'steady' (states that end at the steady-state criterion): a single cell, X/X0 = 1.0, 0.8,
0.6, 'settle 0.05 first steady 3e-4 1000', cap 100,000 steps per state (settling 5,000 steps
in the first state only); restarted in the last window before the check that ends a state,
so that the state's end depends on the reference values the restart file carries.
"""

import csv

import pytest

from plantcell import testing as pt
from plantcell.scenes import cell as cs

STEPS = 1000
STATES = "1.0 0.8 0.6"
TOTAL = 3 * STEPS


def fixes(csv_path):
    """The schedule's fixes and settings (re-issued after read_restart)."""
    return cs.schedule_fixes(csv_path, states=STATES, steps=STEPS)


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def assert_same_table(got, ref, rel):
    """Same rows (state by state), every number within rel (the model the same word); centroids (0 for the centre cell
    up to round-off) within rel of the cell size (1e-4 m)."""
    assert [r["state"] for r in got] == [r["state"] for r in ref]
    for rg, rr in zip(got, ref):
        for key in rr:
            if key == "model":                      # the cell's fluid model, a word
                assert rg[key] == rr[key], (rr["state"], key)
                continue
            floor = rel * 1e-4 if key in ("cx", "cy") else 1e-300
            # nan: the area change over the last 10 % of a state that ended before 90 % of N
            assert float(rg[key]) == pytest.approx(float(rr[key]), rel=rel, abs=floor,
                                                   nan_ok=True), (rr["state"], key)


def assert_same_tables(out, ref, rel=1e-8):
    """The per-state table ``out`` and its per-cell table (``out``.cells) equal the reference
    pair ``ref``."""
    assert_same_table(rows(out), ref[0], rel)
    assert_same_table(rows(str(out) + ".cells"), ref[1], rel)


def run_fresh(text, *commands):
    """Input text, then each command, in a fresh instance that is closed afterwards."""
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, text)
        for command in commands:
            lmp.command(command)
    finally:
        lmp.close()


def reference(tmp, schedule):
    """The data file, the folder and the uninterrupted run's tables with the fixes
    ``schedule(csv_path)``."""
    data, _ = cs.make_cell(tmp, n_wall=48, rings=1)
    run_fresh(cs.read_tissue_commands(data) + schedule(tmp / "ref.csv"), f"run {TOTAL} post no")
    return data, tmp, (rows(tmp / "ref.csv"), rows(str(tmp / "ref.csv") + ".cells"))


def continue_from(restart, data, schedule, out, steps):
    """read_restart, then the styles' coefficients and the fixes again, and run on."""
    # hybrid pair and bond styles keep no coefficients in restart files: re-read them
    run_fresh(f"read_restart {restart}\nvariable pot getenv LAMMPS_POTENTIALS\n"
              f"include ${{pot}}/apple.plantcell\ninclude {data}.coeffs\n" + schedule(out),
              f"run {steps} post no")


@pytest.fixture(scope="module")
def tissue(tmp_path_factory):
    """The data file and the uninterrupted run's tables."""
    return reference(tmp_path_factory.mktemp("restart"), fixes)


@pytest.mark.parametrize("stop", [100, 400, STEPS, 2 * STEPS + 600],
                         ids=["inside-settling", "after-settling", "state-boundary", "last-state"])
def test_restart_continues_the_schedule(tissue, stop):
    data, tmp, ref = tissue
    out = tmp / f"stop{stop}.csv"
    restart = tmp / f"stop{stop}.restart"
    # rows written after the restart file...
    run_fresh(cs.read_tissue_commands(data) + fixes(out), f"run {stop} post no",
              f"write_restart {restart}", f"run {STEPS // 4} post no")
    continue_from(restart, data, fixes, out, TOTAL - stop)
    # ... are dropped on resume: every state once, values as the uninterrupted run's
    assert_same_tables(out, ref)


@pytest.fixture(scope="module")
def auto_tissue(tmp_path_factory):
    """As ``tissue`` with 'dt auto 0.7': the uninterrupted run's tables."""
    return reference(tmp_path_factory.mktemp("restart-auto"), auto_fixes)


def auto_fixes(csv_path):
    return cs.schedule_fixes(csv_path, states=STATES, steps=STEPS, fluid_options="dt auto 0.7")


@pytest.mark.parametrize("stop", [150, STEPS], ids=["between-checks", "state-boundary"])
def test_restart_with_automatic_time_step(auto_tissue, stop):
    """dt is set at fixed steps (every 100, and when a state changes the wall mass) and is in
    the restart file: a restart between two checks or where the wall mass changes continues
    with the uninterrupted run's steps."""
    data, tmp, ref = auto_tissue
    out = tmp / f"stop{stop}.csv"
    restart = tmp / f"stop{stop}.restart"
    run_fresh(cs.read_tissue_commands(data) + auto_fixes(out), f"run {stop} post no",
              f"write_restart {restart}")
    continue_from(restart, data, auto_fixes, out, TOTAL - stop)
    assert_same_tables(out, ref)


def test_two_runs_equal_one(tissue):
    """run N + run N = run 2N, to the round-off of the neighbour-list rebuild at the second
    run's setup (the schedule's values for a step depend on the step alone)."""
    data, tmp, ref = tissue
    out = tmp / "split.csv"
    run_fresh(cs.read_tissue_commands(data) + fixes(out), f"run {TOTAL // 2} post no",
              f"run {TOTAL // 2} post no")
    assert_same_tables(out, ref)


def test_data_file_mid_schedule_continues(tissue):
    """write_data inside state 2, read_data into a fresh instance, continue: the schedule
    restarts there (a data file holds no schedule), the run completes without a leak and the
    per-atom fluid state (rho*, masses) comes back through the data file's fix section."""
    data, tmp, _ = tissue
    mid = tmp / "mid.data"
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, cs.read_tissue_commands(data) + fixes(tmp / "mid.csv"))
        lmp.command(f"run {STEPS + 150} post no")
        lmp.command(f"write_data {mid}")
        n = lmp.extract_global("nlocal")
        rho_before = sorted(lmp.numpy.extract_atom("d_pc_rhostar")[:n])
    finally:
        lmp.close()
    lmp = pt.new_lammps()
    try:
        text = cs.read_tissue_commands(data).replace(
            f"read_data {data}", f"read_data {mid} fix PLANTCELL_ATOM NULL PLANTCELL_ATOM")
        pt.run_commands(lmp, text + fixes(tmp / "cont.csv"))
        lmp.command("run 0 post no")
        n = lmp.extract_global("nlocal")
        rho_after = sorted(lmp.numpy.extract_atom("d_pc_rhostar")[:n])
        # 29Sep2021 writes the values with 6 digits (%g)
        assert rho_after == pytest.approx(rho_before, rel=1e-5)
        lmp.command(f"run {STEPS} post no")
        assert pt.fluid_value(lmp, "leaks") == 0     # no leak
    finally:
        lmp.close()
    assert [r["state"] for r in rows(tmp / "cont.csv")] == ["1"]


STEADY_CAP = 100000
WINDOW = 1000


def steady_fixes(csv_path):
    """A single cell's schedule whose states end at the steady-state criterion."""
    text = cs.schedule_fixes(csv_path, states=STATES, steps=STEADY_CAP, dt=4e-9)
    assert f" output {csv_path}" in text
    return text.replace(f" output {csv_path}",
                        f" settle 0.05 first steady 3e-4 {WINDOW} output {csv_path}")


@pytest.fixture(scope="module")
def steady_cell(tmp_path_factory):
    """The single cell's data file and the uninterrupted run's tables (every state ended by
    the criterion, each after at least three windows)."""
    tmp = tmp_path_factory.mktemp("steady")
    data, _ = cs.make_cell(tmp, n_wall=48, rings=0)
    run_fresh(cs.read_tissue_commands(data) + steady_fixes(tmp / "ref.csv"),
              f"run {3 * STEADY_CAP} post no")
    ref = (rows(tmp / "ref.csv"), rows(str(tmp / "ref.csv") + ".cells"))
    assert [r["steady"] for r in ref[0]] == ["1", "1", "1"]
    assert all(int(r["steps"]) >= 3 * WINDOW for r in ref[0])
    return data, tmp, ref


@pytest.mark.parametrize("state", [1, 2], ids=["state-1", "state-2"])
def test_restart_in_the_last_window_of_a_steady_state(steady_cell, state):
    """Restart half a window before the check at which the criterion ends state 1 (after its
    settling and ramp) or state 2 (no settling): the check that ends the state compares with
    the reference values of the check before the restart, which only the restart file holds.
    The continued run ends every state at the step the uninterrupted run did, with the same
    table to 1e-8, and halts when the schedule is complete."""
    data, tmp, ref = steady_cell
    steps = [int(r["steps"]) for r in ref[0]]
    stop = sum(steps[:state]) - WINDOW // 2
    where = f"state{state}"
    out = tmp / f"{where}.csv"
    restart = tmp / f"{where}.restart"
    run_fresh(cs.read_tissue_commands(data) + steady_fixes(out), f"run {stop} post no",
              f"write_restart {restart}", f"run {3 * WINDOW} post no")
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, f"read_restart {restart}\nvariable pot getenv LAMMPS_POTENTIALS\n"
                        f"include ${{pot}}/apple.plantcell\ninclude {data}.coeffs\n"
                        + steady_fixes(out))
        lmp.command(f"run {3 * STEADY_CAP - stop} post no")
        assert lmp.extract_global("ntimestep") == sum(steps)
    finally:
        lmp.close()
    assert_same_tables(out, ref)
