"""Tissues: the builder (tools/plantcell/tissue.py), the moisture schedule of fix
plantcell/fluid, fix plantcell/osmosis, fix plantcell/drying and compute plantcell/cell
(shape metrics with exact answers)."""

import csv
import math
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell import tissue
from plantcell.scenes import cell as cs
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI

ROOT = pathlib.Path(__file__).resolve().parents[2]


# ---------------------------------------------------------------- builder -----------------

def test_hexagon_has_the_area_of_the_circle():
    s = tissue.hexagon_side(150e-6)
    assert 1.5 * math.sqrt(3) * s * s == pytest.approx(math.pi * 75e-6 ** 2, rel=1e-14)


@pytest.mark.parametrize("rings,voids,ncell", [(0, (), 1), (1, (), 7), (2, (), 19), (3, (), 37),
                                               (2, (0,), 18), (3, (0,), 36)])
def test_cell_counts_and_particles(rings, voids, ncell):
    t = tissue.build(rings=rings, voids=voids)
    assert t.ncell == ncell
    for c in range(1, ncell + 1):
        assert t.count(1, c) == 96
        assert t.count(2, c) == t.count(2, 1)
    assert len([b for b in t.bonds if b[0] == 1]) == 96 * ncell
    assert len(t.angles) == 96 * ncell


def test_wall_spacing_and_fluid_clearance():
    t = tissue.build(rings=1)
    p = t.positions
    for typ, a, b in t.bonds:
        if typ == 1:
            assert np.linalg.norm(p[a - 1] - p[b - 1]) == pytest.approx(t.spacing, rel=1e-12)
    w, f = p[t.types == 1], p[t.types == 2]
    d = np.min(np.linalg.norm(f[:, None] - w[None], axis=2))
    assert d >= 0.95 * t.spacing * (1 - 1e-9)
    assert t.spacing == pytest.approx(6 * tissue.hexagon_side(150e-6) / 96, rel=1e-14)


def test_pectin_pairs_and_triple_junctions():
    """7 cells: 12 shared edges of 17 particles each; every pectin bond exactly T_p long; the
    three corner particles at each of the 6 triple junctions are joined pairwise."""
    t = tissue.build(rings=1)
    pect = [(a, b) for typ, a, b in t.bonds if typ == 2]
    assert len(pect) == 12 * 17
    p = t.positions
    for a, b in pect:
        assert np.linalg.norm(p[a - 1] - p[b - 1]) == pytest.approx(8e-6, rel=1e-9)
        assert t.molecules[a - 1] != t.molecules[b - 1]
    deg = {}
    for a, b in pect:
        deg[a] = deg.get(a, 0) + 1
        deg[b] = deg.get(b, 0) + 1
    assert max(deg.values()) == 2
    assert sum(1 for v in deg.values() if v == 2) == 6 * 3


def test_wall_ids_consecutive_counter_clockwise():
    t = tissue.build(rings=1)
    for c in range(1, t.ncell + 1):
        ids = np.nonzero((t.molecules == c) & (t.types == 1))[0]
        assert np.all(np.diff(ids) == 1)
        w = t.positions[ids]
        area = 0.5 * np.sum(w[:, 0] * np.roll(w[:, 1], -1) - np.roll(w[:, 0], -1) * w[:, 1])
        assert area > 0


def test_data_file_read_by_lammps(tmp_path, lmp):
    data, t = cs.make_cell(tmp_path, n_wall=48, rings=1)
    pt.run_commands(lmp, cs.read_tissue_commands(data))
    assert lmp.get_natoms() == len(t.positions)
    assert lmp.extract_global("nbonds") == len(t.bonds)
    assert lmp.extract_global("nangles") == len(t.angles)
    mol = lmp.numpy.extract_atom("molecule")[: lmp.extract_global("nlocal")]
    assert set(np.unique(mol)) == set(range(1, 8))


@pytest.mark.parametrize("args,message", [
    (["--rings", "-1"], "rings must be >= 0"),
    (["--n-wall", "50"], "n_wall must be a positive multiple of 6"),
    (["--rings", "1", "--voids", "7"], "void index 7 outside 0-6"),
    (["--diameter", "0"], "must be > 0"),
], ids=["rings", "n_wall", "voids", "diameter"])
def test_builder_cli_rejects_bad_input(tmp_path, args, message):
    proc = subprocess.run([sys.executable, "-m", "plantcell.tissue", *args, "--out",
                           str(tmp_path / "x.data")], capture_output=True, text=True,
                          cwd=ROOT / "tools")
    assert proc.returncode == 2 and message in proc.stderr


def test_builder_cli_help():
    proc = subprocess.run([sys.executable, "-m", "plantcell.tissue", "--help"],
                          capture_output=True, text=True, cwd=ROOT / "tools")
    assert proc.returncode == 0 and "--pectin-gap" in proc.stdout


# -------------------------------------------------------- shape metrics (exact) -----------

def polygon_cell(lmp, points):
    """A wall-only cell on the given counter-clockwise polygon, fix + compute, run 0."""
    pt.run_commands(lmp, scenes.box_commands(SI, 200e-6, ntypes=2))
    for x, y in points:
        lmp.command(f"create_atoms 1 single {x!r} {y!r} 0 units box")
    n = len(points)
    lmp.command(f"set atom 1*{n} mol 1")
    for k in range(n):
        lmp.command(f"create_bonds single/bond 1 {k + 1} {(k + 1) % n + 1} special no")
    pt.run_commands(lmp, """
special_bonds lj 1 1 1
mass * 1e-12
bond_style zero
bond_coeff 1
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 0 height 1e-4
compute cell all plantcell/cell
run 0 post no
""")
    return [lmp.extract_compute("cell", 0, 2)[0][k] for k in range(6)]   # A D P R EL C


def test_regular_hexagon_exact(lmp):
    s = 60e-6
    pts = [(s * math.cos(k * math.pi / 3), s * math.sin(k * math.pi / 3)) for k in range(6)]
    a, d, p, r, el, c = polygon_cell(lmp, pts)
    area = 1.5 * math.sqrt(3) * s * s
    assert a == pytest.approx(area, rel=1e-13)
    assert p == pytest.approx(6 * s, rel=1e-13)
    assert r == pytest.approx(math.pi * math.sqrt(3) / 6, rel=1e-13)
    assert el == pytest.approx(1.0, rel=1e-12)
    major = 4 * s * math.sqrt(5 / 24)      # <x^2> = 5 s^2 / 24 for the hexagon
    assert c == pytest.approx(math.sqrt(4 * area / math.pi) / major, rel=1e-12)
    assert d == pytest.approx(math.sqrt(4 * area / math.pi), rel=1e-13)


def test_square_and_rectangle_exact(lmp):
    a = 50e-6
    pts = [(0, 0), (a, 0), (a, a), (0, a)]
    area, d, p, r, el, c = polygon_cell(lmp, pts)
    assert (area, p, r, el) == pytest.approx((a * a, 4 * a, math.pi / 4, 1.0), rel=1e-12)
    assert c == pytest.approx(math.sqrt(4 / math.pi) / (4 / math.sqrt(12)), rel=1e-12)
    rect = pt.new_lammps()
    try:
        _, _, _, _, el2, _ = polygon_cell(rect, [(0, 0), (2 * a, 0), (2 * a, a), (0, a)])
    finally:
        rect.close()
    assert el2 == pytest.approx(2.0, rel=1e-12)


@pytest.mark.parametrize("n", [12, 48, 384])
def test_regular_ngon_approaches_circle(lmp, n):
    rad = 70e-6
    pts = [(rad * math.cos(2 * math.pi * k / n), rad * math.sin(2 * math.pi * k / n)) for k in range(n)]
    a, d, p, r, el, c = polygon_cell(lmp, pts)
    assert r == pytest.approx(math.pi / (n * math.tan(math.pi / n)), rel=1e-12)
    assert abs(1 - r) < 10.0 / n ** 2 and el == pytest.approx(1.0, abs=1e-9)
    assert abs(1 - c) < 10.0 / n ** 2


# ------------------------------------------------------------ the schedule ----------------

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
    setup = SCHEDULE_BOX + "mass * 1e-12\nfix fluid all plantcell/fluid fluid 2 height 1e-4\n"
    pt.assert_fails("fix d all plantcell/drying states 1.0 steps 5 wall_mass fixed\nrun 0",
                    "a moisture schedule needs the wall atom type", setup=setup)


def test_water_mass_needs_osmosis(tmp_path):
    lmp, _ = run_schedule(tmp_path, extra="water mass", osmosis="")
    try:
        with pytest.raises(Exception, match="'water mass' drains the cells through eqn"):
            lmp.command("run 0 post no")
    finally:
        lmp.close()


def test_compute_bad_input():
    setup = scenes.box_commands(SI, 50e-6, ntypes=2) + \
        "create_atoms 1 single 0 0 0 units box\nset atom 1 mol 1\n"
    pt.assert_fails("compute c all plantcell/cell", "needs fix plantcell/fluid", setup=setup)
    pt.assert_fails("fix d all plantcell/fluid wall 1 fluid 2 turgor 2e5 height "
                    "1e-4\ncompute c all plantcell/cell extra", "takes no arguments", setup=setup)


def test_wall_ids_not_consecutive_fail(lmp):
    pts = [(0, 0), (5e-5, 0), (5e-5, 5e-5), (0, 5e-5)]
    pt.run_commands(lmp, scenes.box_commands(SI, 200e-6, ntypes=2))
    for x, y in pts:
        lmp.command(f"create_atoms 1 single {x!r} {y!r} 0 units box")
    lmp.command("create_atoms 1 single 1e-4 1e-4 0 units box")
    lmp.command("create_atoms 1 single -1e-5 2e-5 0 units box")
    pt.run_commands(lmp, "set atom 1*4 mol 1\nset atom 5 mol 2\nset atom 6 mol 1")
    with pytest.raises(Exception, match="need consecutive atom IDs"):
        pt.run_commands(lmp, """
mass * 1e-12
bond_style zero
bond_coeff 1
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 0 height 1e-4
run 0 post no
""")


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
