"""fix plantcell/drying: the moisture schedule (states of X/X0, turgor and wall mass per state,
case hardening, the per-state tables), the 'water mass' option with fix plantcell/osmosis, bad
input, and the 7-cell drying curves at 1 and 2 ranks. Restart of a schedule is in
test_drying_restart.py."""

import csv
import re

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import cell as cs
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI


def run_schedule(tmp_path, extra="", rings=1, n_wall=48, steps=1500, states="1.0 0.6",
                 osmosis="fix osmosis all plantcell/osmosis permeability 2.5e-6"):
    data, t = cs.make_cell(tmp_path, n_wall=n_wall, rings=rings)
    lmp = pt.new_lammps()
    pt.run_commands(lmp, cs.read_tissue_commands(data) + f"""
comm_modify vel yes
neighbor 1e-6 bin
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4
{osmosis}
fix drying all plantcell/drying states {states} steps {steps} internal pc_internal &
    output {tmp_path / 'run.csv'} {extra}
fix nve all nve
fix 2d all enforce2d
compute cell all plantcell/cell
timestep 4e-9
""")
    return lmp, t


def test_schedule_sets_turgor_mass_and_records_states(tmp_path):
    lmp, t = run_schedule(tmp_path)
    try:
        lmp.command("run 1501 post no")          # state 2 started at step 1500
        n = lmp.extract_global("nlocal")
        typ = lmp.numpy.extract_atom("type")[:n]
        rmass = lmp.numpy.extract_atom("rmass")[:n]
        np.testing.assert_allclose(rmass[typ == 1], 0.6 * t.masses[1], rtol=1e-12)
        assert lmp.extract_compute("cell", 0, 2)[0][6] == pytest.approx(0.6)   # X/X0 cell 1
        lmp.command("run 1499 post no")
    finally:
        lmp.close()
    rows = list(csv.DictReader(open(tmp_path / "run.csv")))
    assert [float(r["X_nominal"]) for r in rows] == [1.0, 0.6]
    assert [float(r["P_T"]) for r in rows] == [200e3, 120e3]
    assert float(rows[0]["A"]) == 1.0                         # the fresh state normalizes
    assert float(rows[1]["A"]) < 0.97                         # drier cells are smaller
    assert all(int(r["leaks"]) == 0 and int(r["intrusions"]) == 0 for r in rows)
    cells = list(csv.DictReader(open(str(tmp_path / "run.csv") + ".cells")))
    assert len(cells) == 2 * 7


def test_transition_moves_the_moisture_linearly(tmp_path):
    """'transition 400': state 2 (X/X0 1 -> 0.6, started at the end of step 1500) moves X_c and
    P_T = X_c P_T0 by (step - 1500) / 400 of the way: at step 1600 X_c = 1 - 0.25 x 0.4 = 0.9
    (hand calculation), at 1900 and after 0.6; the wall mass drops at the state's start."""
    lmp, t = run_schedule(tmp_path, extra="transition 400")
    try:
        lmp.command("run 1600 post no")
        assert lmp.extract_compute("cell", 0, 2)[0][6] == pytest.approx(0.9, rel=1e-12)
        n = lmp.extract_global("nlocal")
        typ = lmp.numpy.extract_atom("type")[:n]
        rmass = lmp.numpy.extract_atom("rmass")[:n]
        np.testing.assert_allclose(rmass[typ == 1], 0.6 * t.masses[1], rtol=1e-12)
        lmp.command("run 300 post no")
        assert lmp.extract_compute("cell", 0, 2)[0][6] == pytest.approx(0.6, rel=1e-12)
    finally:
        lmp.close()


def test_case_hardening_dries_outer_cells_first(tmp_path):
    lmp, _ = run_schedule(tmp_path, extra="hardening 0.5", steps=200)
    try:
        lmp.command("run 201 post no")
        arr = lmp.extract_compute("cell", 0, 2)
        x = [arr[c][6] for c in range(7)]
    finally:
        lmp.close()
    assert x[0] == pytest.approx(0.6, rel=1e-12)               # centre cell
    for xo in x[1:]:                                            # outer ring: radial position 1
        assert xo == pytest.approx(0.6 * (1 - 0.5 * 0.4), rel=1e-9)


def fluid_mass(lmp):
    """Total mass of the fluid particles (type 2), summed from the atoms (1 rank)."""
    n = lmp.extract_global("nlocal")
    typ = lmp.numpy.extract_atom("type")[:n]
    return float(lmp.numpy.extract_atom("rmass")[:n][typ == 2].sum())


def test_water_mass_drains_below_turgor(tmp_path):
    """water mass: the 7-cell tissue dried 1.0 -> 0.6 with 2000 steps per state. Eqn (19) then
    drains each cell towards 0.6 of its fresh mass: it ends with less water, a lower pressure
    and a smaller area than the same run with the paper's water turgor; mass is conserved
    against the exchanged mass to round-off."""
    res = {}
    for water in ("turgor", "mass"):
        out = tmp_path / water
        out.mkdir()
        lmp, _ = run_schedule(out, extra=f"water {water}", steps=2000)
        try:
            lmp.command("run 0 post no")
            total0 = fluid_mass(lmp)
            lmp.command("run 4000 post no")
            exchanged = lmp.extract_fix("osmosis", 0, 0)
            assert fluid_mass(lmp) == pytest.approx(total0 + exchanged, rel=1e-12)
        finally:
            lmp.close()
        res[water] = list(csv.DictReader(open(out / "run.csv")))[1]
    turgor, mass = res["turgor"], res["mass"]
    assert float(mass["moisture"]) < float(turgor["moisture"]) - 0.02
    assert float(mass["P_mean"]) < 0.7 * float(turgor["P_mean"])
    assert float(mass["A"]) < float(turgor["A"]) - 0.01
    assert int(mass["leaks"]) == 0 and int(mass["intrusions"]) == 0


BAD_FIX = [
    ("states 1.0 1.2 steps 10", "moisture state X/X0 must be in (0, 1], got 1.2"),
    ("states 0 steps 10", "moisture state X/X0 must be in (0, 1], got 0"),
    ("states steps 10", "keyword 'states' needs a list of X/X0 values"),
    ("states 1.0 0.5", "keyword 'states' needs 'steps'"),
    ("states 1.0 steps 0", "steps (per state) must be an integer in [1, 1e15], got 0"),
    ("states 1.0 steps 1e30", "steps (per state) must be an integer in [1, 1e15], got 1e+30"),
    ("states 1.0 steps 2.5", "steps (per state) must be an integer in [1, 1e15], got 2.5"),
    ("states 1.0 steps 10 settle 1.0", "settle (fraction of a state) must be in [0, 1)"),
    ("states 1.0 steps 10 hardening 2", "hardening must be in [0, 1]"),
    ("states 1.0 steps 10 wall_mass heavy", "wall_mass must be scale or fixed"),
    ("states 1.0 steps 10 internal nosuchgroup", "group 'nosuchgroup' does not exist"),
    ("states 1.0 steps 10 colour red", "unknown keyword 'colour'"),
    ("output run.csv", "keyword 'states' (the X/X0 list) is required"),
    ("steps 100", "keyword 'states' (the X/X0 list) is required"),
    ("states 1.0 steps 10 water wet", "water must be turgor or mass, got 'wet'"),
    ("states 1.0 steps 10 steady 0 5", "steady: tolerance TOL must be in (0, 1), got 0"),
    ("states 1.0 steps 10 steady -1e-3 5", "steady: tolerance TOL must be in (0, 1), got -0.001"),
    ("states 1.0 steps 10 steady 1 5", "steady: tolerance TOL must be in (0, 1), got 1"),
    ("states 1.0 steps 10 steady tight 5", "steady TOL must be a finite number, got 'tight'"),
    ("states 1.0 steps 10 steady 1e-4", "keyword 'steady' needs TOL and WINDOW (steps)"),
    ("states 1.0 steps 10 steady 1e-4 0", "steady: WINDOW (steps) must be an integer in [1, 1e15], "
                                          "got 0"),
    ("states 1.0 steps 10 steady 1e-4 2.5",
     "WINDOW (steps) must be an integer in [1, 1e15], got 2.5"),
    ("states 1.0 steps 10 steady 1e-4 halt", "steady WINDOW must be a finite number, got 'halt'"),
    ("states 1.0 steps 100 settle 0 steady 1e-4 200",
     "steady: WINDOW 200 is longer than a state's cap (steps 100)"),
    ("states 1.0 steps 100 steady 1e-4 60",
     "steady: WINDOW 60 + state 1's settling and ramp (50 steps) > cap 100"),
    ("states 1.0 0.5 steps 100 settle 0 water mass steady 1e-4 60",
     "WINDOW 60 + state 2's settling and ramp (50 steps) > cap 100"),
    ("states 1.0 steps 10 halt maybe", "halt must be yes, no or state, got 'maybe'"),
    ("states 1.0 steps 10 settle 0.25 second", "unknown keyword 'second'"),
    ("states 1.0 0.5 steps 100 transition -5", "transition (steps) must be an integer in [0, 1e15], "
                                               "got -5"),
    ("states 1.0 0.5 steps 100 transition 2.5", "transition (steps) must be an integer"),
    ("states 1.0 0.5 steps 100 transition fast", "transition must be a finite number, got 'fast'"),
    ("states 1.0 0.5 steps 100 transition 200", "transition 200 is longer than a state (steps 100)"),
]

SCHEDULE_BOX = scenes.box_commands(SI, 50e-6, ntypes=2) + \
    "create_atoms 1 single 0 0 0 units box\nset atom 1 mol 1\n"


@pytest.mark.parametrize("extra,message", BAD_FIX, ids=[m[:36] for _, m in BAD_FIX])
def test_bad_schedule_input(extra, message):
    setup = SCHEDULE_BOX + "fix fluid all plantcell/fluid wall 1 fluid 2 turgor 2e5 height 1e-4\n"
    cmd = f"fix d all plantcell/drying {extra}"
    assert "Fix plantcell/drying:" in pt.assert_fails(cmd, message, setup=setup)


def test_schedule_needs_the_fluid_fix():
    pt.assert_fails("fix d all plantcell/drying states 1.0 steps 5",
                    "needs fix plantcell/fluid (the registry), defined first", setup=SCHEDULE_BOX)


def test_schedule_without_wall_type_fails():
    # the lone atom is fluid (an atom neither fluid nor wall stops fix plantcell/fluid first)
    setup = SCHEDULE_BOX + ("set atom 1 type 2\nmass * 1e-12\npair_style plantcell/sph\n"
                            "pair_coeff * * none\npair_coeff 2 2 1000 20e6 0.1 6e-6\n"
                            "fix fluid all plantcell/fluid fluid 2 height 1e-4\n")
    pt.assert_fails("fix d all plantcell/drying states 1.0 steps 5 wall_mass fixed\nrun 0",
                    "a moisture schedule needs the wall atom type", setup=setup)


def test_water_mass_needs_osmosis(tmp_path):
    lmp, _ = run_schedule(tmp_path, extra="water mass", osmosis="")
    try:
        with pytest.raises(Exception, match="'water mass' drains the cells through eqn"):
            lmp.command("run 0 post no")
    finally:
        lmp.close()


@pytest.mark.mpi
@pytest.mark.parametrize("water", ["turgor", "mass"])
def test_tissue_curves_one_vs_two_ranks(tmp_path, water):
    """The 7-cell tissue (48 wall particles per cell) dried 1.0 -> 0.6 at 1 and 2 ranks, with
    either water option: the same curves within 0.5 % (summation order differs between
    decompositions, so the runs are not bitwise equal; the steady states agree), and the
    perimeter the wall law implies at the measured pressure."""
    res = {}
    for n in (1, 2):
        wd = tmp_path / f"np{n}" / "run"
        wd.mkdir(parents=True)
        pt.run_deck_mpi(cs.drying_deck(water), wd, n, dump=None)
        res[n] = list(csv.DictReader(open(wd / "t7.csv")))
    assert len(res[1]) == len(res[2]) == 2
    for r1, r2 in zip(res[1], res[2]):
        for q in ("A", "D", "P", "R", "moisture"):
            assert float(r2[q]) == pytest.approx(float(r1[q]), rel=5e-3), q
        assert int(r1["leaks"]) == int(r2["leaks"]) == 0
        assert int(r1["intrusions"]) == int(r2["intrusions"]) == 0
    assert float(res[1][1]["A"]) < 0.97
    # the perimeter the wall law implies (plantcell.predict), within 0.02
    from plantcell import plot as pplot
    d = pplot.read_run(tmp_path / "np1" / "run" / "t7.csv")
    pplot.add_prediction(tmp_path / "np1" / "run" / "t7.csv", d, n_wall=48)
    np.testing.assert_allclose(d["P"], d["P_predicted"], atol=0.02)


# --- states that run to steady state: 'steady TOL WINDOW', the step cap, 'halt' ---------------

def steady_deck(tmp_path, states, steps, extra):
    """A single cell (48 wall particles, 147 fluid) under the schedule ``states`` with ``steps``
    per state (the cap with 'steady') and the fix options ``extra``; dt 4 ns. Writes
    run.csv and run.csv.cells in ``tmp_path``."""
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=0)
    return cs.read_tissue_commands(data) + f"""
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix drying all plantcell/drying states {states} steps {steps} internal pc_internal &
    output {tmp_path / 'run.csv'} {extra}
fix nve all nve
fix 2d all enforce2d
timestep 4e-9
"""


def steady_cell(tmp_path, states, steps, extra, log=None):
    """An in-process instance with :func:`steady_deck` read (log file ``log``, else none)."""
    lmp = pt.new_lammps(["-log", str(log)] if log else None)
    pt.run_commands(lmp, steady_deck(tmp_path, states, steps, extra))
    return lmp


def run_two_states(tmp_path, cap, extra, run_steps, log=None):
    """States 1.0 and 0.8 of :func:`steady_cell` with a cap of ``cap`` steps, one ``run
    run_steps``: the step the run ended at and the rows of the per-state table."""
    lmp = steady_cell(tmp_path, "1.0 0.8", cap, extra, log=log)
    try:
        lmp.command(f"run {run_steps} post no")
        step = lmp.extract_global("ntimestep")
    finally:
        lmp.close()
    return step, table(tmp_path)[0]


def table(tmp_path):
    with open(tmp_path / "run.csv") as f:
        rows = list(csv.DictReader(f))
    with open(tmp_path / "run.csv.cells") as f:
        return rows, list(csv.DictReader(f))


def k_wc_element(lmp):
    """The contraction coefficient k_wc per wall element (N/m) the builder's coefficients set:
    pc_k_wc_e where the builder defines it (wall laws per unit length), else Table 1's pc_k_wc."""
    for name in ("pc_k_wc_e", "pc_k_wc"):
        value = lmp.extract_variable(name)
        if value is not None:
            return value
    raise AssertionError("no pc_k_wc_e or pc_k_wc variable")


def closed_form_misses(cells, k_wc):
    """How far a single cell's table is from the closed-form steady state of each state:
    relative misses of (state 1) the mean pressure against P_T (eqn 19 drives the cell to its
    turgor) and the diameter against the hoop balance at P_T (plantcell.scenes.cell), (state 2,
    X/X0 = 0.6) the mean pressure against 0.6 P_T and the perimeter ratio against the wall law
    with contraction at 0.6 P_T (plantcell.predict, fresh stretch from state 1)."""
    from plantcell import predict, tissue
    fresh, dried = cells
    d_hoop, _ = cs.hoop_prediction(48, 200e3)
    lam_t = float(fresh["P"]) / (6 * tissue.hexagon_side(150e-6))
    ratio = (predict.perimeter_ratio(0.6, lam_t, n_wall=48, pressure=120e3, k_wc=k_wc)
             / predict.perimeter_ratio(1.0, lam_t, n_wall=48, pressure=200e3, k_wc=k_wc))
    return {"P_mean 1": abs(float(fresh["P_mean"]) / 200e3 - 1),
            "D 1": abs(float(fresh["D"]) / d_hoop - 1),
            "P_mean 2": abs(float(dried["P_mean"]) / 120e3 - 1),
            "P/P0 2": abs(float(dried["P"]) / float(fresh["P"]) / ratio - 1)}


STEADY_TOLERANCE = {"P_mean 1": 3e-3, "D 1": 5e-3, "P_mean 2": 1e-2, "P/P0 2": 5e-3}


def test_steady_states_reach_the_closed_form(tmp_path):
    """A single cell dried 1.0 -> 0.6 with 'steady 1e-4 2000' (the first state settling 7,500
    steps), cap 150,000 steps per state: each state ends at the criterion well before the cap,
    at the closed-form steady state (see closed_form_misses): the turgor reached to 0.3 % in
    state 1 (the pressure's tolerance is 10 x TOL per window) and to 1 % in state 2, the hoop balance's diameter and the wall law's perimeter
    ratio to 0.5 % (measured: 0.3 %, 0.3 %; the pressure of state 2 to 1e-5 with the builder's
    per-length wall laws, to 0.8 % with Table 1's per-element ones, whose dried cell buckles
    and takes up water slowly: the criterion bounds the rate of change, not the distance to
    the steady state). The same schedule with states of 3,000 steps (settle 0.25, no
    criterion) misses every one by more than 2x its tolerance: cut short, the states are not
    steady."""
    misses = {}
    for name, steps, extra in (("steady", 150000, "settle 0.05 first steady 1e-4 2000"),
                               ("fixed", 3000, "settle 0.25")):
        out = tmp_path / name
        out.mkdir()
        lmp = steady_cell(out, "1.0 0.6", steps, extra)
        try:
            lmp.command(f"run {2 * steps} post no")
            end = lmp.extract_global("ntimestep")
            k_wc = k_wc_element(lmp)
        finally:
            lmp.close()
        rows, cells = table(out)
        assert [int(r["leaks"]) for r in rows] == [0, 0]
        if name == "steady":
            assert [r["steady"] for r in rows] == ["1", "1"]
            taken = [int(r["steps"]) for r in rows]
            assert all(2 * 2000 < n < steps // 2 for n in taken), taken
            assert end == sum(taken)                    # halted when the schedule completed
            # the area to TOL, the pressure to 10 x TOL (fix plantcell/drying: PRESSURE_TOL_FACTOR)
            assert all(0 <= float(r["window_dA"]) < 1e-4 for r in rows)
            assert all(0 <= float(r["window_dP"]) < 1e-3 for r in rows)
        misses[name] = closed_form_misses(cells, k_wc)
    for key, tol in STEADY_TOLERANCE.items():
        assert misses["steady"][key] < tol, (key, misses)
    for key, tol in STEADY_TOLERANCE.items():     # measured: 3.0-7 x (P/P0 of state 2 least)
        assert misses["fixed"][key] > 2 * tol, (key, misses["fixed"][key])


def test_state_at_the_cap_reports_cap(tmp_path):
    """A criterion that cannot be met (TOL 1e-9) within a cap of 3,000 steps: both states end at
    the cap, the table says so (steps 3000, steady 0, the last window's changes > TOL) and so
    does the log line; the run still halts when the schedule completes."""
    log = tmp_path / "log.lammps"
    step, rows = run_two_states(tmp_path, 3000, "settle 0.05 first steady 1e-9 500", 10000, log=log)
    assert step == 6000
    assert [(r["steps"], r["steady"]) for r in rows] == [("3000", "0"), ("3000", "0")]
    assert all(float(r["window_dA"]) > 1e-9 or float(r["window_dP"]) > 1e-9 for r in rows)
    text = log.read_text()
    for i in (1, 2):
        assert re.search(rf"end of state {i} \(X/X0 = [\d.]+\) after 3000 steps, cap reached "
                         r"\(criterion not met: largest change over the last 500 steps", text)
    assert "run stopped at step 6000: the schedule is complete (halt yes)" in text


def state_ends(path, nstates):
    """The step at which each state ended, from a 'fix print' of f_drying[1] every step (a
    state ends at the end of the step that first prints the next state's number)."""
    seen = {}
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            continue
        step, current = line.split()
        seen.setdefault(int(float(current)), int(step))
    return [seen[i] for i in range(2, nstates + 2)]


def halting_cell(tmp_path, halt):
    """The single cell of the halt tests in its own folder: 1.0 0.8 0.6, cap 30,000,
    'settle 0.05 first steady 1e-3 500 halt <halt>'. Returns (folder, instance)."""
    out = tmp_path / halt
    out.mkdir()
    return out, steady_cell(out, "1.0 0.8 0.6", 30000,
                            f"settle 0.05 first steady 1e-3 500 halt {halt}")


def test_steps_column_is_the_steps_taken_and_the_run_halts(tmp_path):
    """Single cell, 1.0 0.8 0.6, 'steady 1e-3 500', cap 30,000: the steps column of every state
    equals the steps between the state changes seen by a 'fix print' of f_drying[1] at every
    step (and the time column, step x dt); the run of the upper bound 3 x 30,000 steps stops
    when the last state ends (halt yes is the default with steady); a later run takes no step;
    with 'halt no' the same schedule gives the same table and the run goes on to the bound."""
    ends = {}
    for halt in ("yes", "no"):
        out, lmp = halting_cell(tmp_path, halt)
        try:
            lmp.command(f'fix trace all print 1 "$(step) $(f_drying[1])" file {out / "trace.txt"} '
                        "screen no")
            lmp.command("run 90000 post no")
            ends[halt] = lmp.extract_global("ntimestep")
            lmp.command("run 1000 post no")
            after = lmp.extract_global("ntimestep")
        finally:
            lmp.close()
        rows, _ = table(out)
        steps = [int(r["steps"]) for r in rows]
        assert [r["steady"] for r in rows] == ["1", "1", "1"]
        assert all(0 < n < 30000 for n in steps)
        boundaries = list(np.cumsum(steps))
        assert state_ends(out / "trace.txt", 3) == boundaries
        np.testing.assert_allclose([float(r["time"]) for r in rows], np.array(boundaries) * 4e-9,
                                   rtol=1e-12)
        if halt == "yes":
            assert ends[halt] == boundaries[-1] == after      # halted; the next run took no step
            first = rows
        else:
            assert ends[halt] == 90000 and after == 91000
            assert [r["steps"] for r in rows] == [r["steps"] for r in first]
            for r, f in zip(rows, first):
                assert float(r["A"]) == pytest.approx(float(f["A"]), rel=1e-12)


def test_fixed_states_report_their_steps(tmp_path):
    """Without 'steady' a state runs exactly N steps as before: the table reports steps N,
    steady 0 and no window (-1), and the run is not stopped at the end of the schedule."""
    step, rows = run_two_states(tmp_path, 300, "", 1000)
    assert step == 1000
    assert [(r["steps"], r["steady"], r["window_dA"], r["window_dP"]) for r in rows] == \
        [("300", "0", "-1", "-1")] * 2
    assert all(np.isfinite(float(r["area_change_last10pct"])) for r in rows)


@pytest.mark.mpi
def test_steady_states_one_vs_two_ranks(tmp_path):
    """The criterion decides alike on every rank (rank 0's changes are broadcast): the single
    cell dried 1.0 -> 0.8 with 'steady 1e-4 2000' at 1 and 2 ranks ends both states at the
    criterion and halts at the end of the schedule; the states take the same steps within four
    windows and end at the same area and pressure within 0.1 % (the runs are not bitwise equal:
    the summation order differs between decompositions, and where the window's pressure change
    hovers near its tolerance the two cross it at different windows: measured 6,000 and
    12,000 steps for the state at 0.8, the area then the same to 2e-5)."""
    res = {}
    for n in (1, 2):
        wd = tmp_path / f"np{n}"
        wd.mkdir()
        deck = steady_deck(wd, "1.0 0.8", 150000, "settle 0.05 first steady 1e-4 2000")
        pt.run_deck_mpi(deck + "run 300000\n", wd, n, dump=None)
        rows, _ = table(wd)
        log = (wd / "log.lammps").read_text()
        end = sum(int(r["steps"]) for r in rows)
        assert f"run stopped at step {end}: the schedule is complete" in log
        assert [r["steady"] for r in rows] == ["1", "1"]
        res[n] = rows
    pt.assert_decomposed(tmp_path / "np2")
    for r1, r2 in zip(res[1], res[2]):
        assert abs(int(r1["steps"]) - int(r2["steps"])) <= 4 * 2000
        for q in ("A", "P", "P_mean"):
            assert float(r2[q]) == pytest.approx(float(r1[q]), rel=1e-3), q


def test_halt_state_stops_each_run_where_its_state_ends(tmp_path):
    """'halt state': each 'run' of the upper bound stops at the step at which a state ends
    (the steps column's running sum), the next run goes on to the next state's end, and the
    table equals that of one run ('halt yes'): a run continued at the step another stopped
    at is exact. After the last state the loop's condition, f_drying[1] > 3, holds."""
    tables = {}
    for halt in ("yes", "state"):
        out, lmp = halting_cell(tmp_path, halt)
        try:
            stops = []
            for _ in range(3 if halt == "state" else 1):
                lmp.command("run 90000 post no")
                stops.append(lmp.extract_global("ntimestep"))
            current = lmp.extract_fix("drying", 0, 1, 0)
        finally:
            lmp.close()
        rows, _ = table(out)
        tables[halt] = rows
        boundaries = list(np.cumsum([int(r["steps"]) for r in rows]))
        assert stops == (boundaries if halt == "state" else boundaries[-1:])
        assert current == 4
    for r, f in zip(tables["state"], tables["yes"]):
        for key in ("steps", "A", "P", "time", "P_mean"):
            assert float(r[key]) == pytest.approx(float(f[key]), rel=1e-10), key


def test_unwritable_output_refused(tmp_path):
    """An output path in a directory that does not exist: the run stops at its setup, naming
    the style and the path (the later 'output' keyword wins over the deck's)."""
    deck = steady_deck(tmp_path, "1.0 0.8", 300, "output /nonexistent-dir/run.csv")
    text = pt.assert_fails("run 0", "cannot open output file '/nonexistent-dir/run.csv'",
                           setup=deck)
    assert "Fix plantcell/drying:" in text
