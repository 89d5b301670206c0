"""fix plantcell/drying: the moisture schedule (states of X/X0, turgor and wall mass per state,
case hardening, the per-state tables), the 'water mass' option with fix plantcell/osmosis, bad
input, and the 7-cell drying curves at 1 and 2 ranks. Restart of a schedule is in
test_drying_restart.py."""

import csv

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
