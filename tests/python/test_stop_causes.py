"""A run that goes wrong stops with its true cause named, before any NaN, at 1 and 2 ranks,
and the message is in log.lammps when the screen output goes to a file.

The 7-cell tissue (48 wall particles per cell unless stated) under `mpirun lmp`, one case per
cause: a time step above the fluid's CFL bound, a turgor too high for the wall, a wall bond
across two cells, a tissue drifting out of its box, a tissue too coarse for its pectin gap (cells start in contact), a
blown-up fluid density, and (one drying cell) a wall that blows up in the driest state.
"""

import os
import pathlib
import re
import subprocess

import pytest

from plantcell import testing as pt
from plantcell.scenes import cell as cs

pytestmark = pytest.mark.mpi

FIXES = """
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor {turgor} height 1e-4
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix nve all nve
fix 2d all enforce2d
timestep {dt}
thermo 50
run {steps}
"""


def run_failing(tmp_path, nprocs, n_wall=48, turgor=200e3, dt=3e-9, steps=2000, extra="",
                formulation="length", deck=None):
    """Run the deck (default: the 7-cell tissue with FIXES) with screen output to a file;
    return (log text, screen text)."""
    if deck is None:
        data, _ = cs.make_cell(tmp_path, n_wall=n_wall, rings=1, formulation=formulation)
        deck = (cs.read_tissue_commands(data).replace("extra/special",
                                                      "extra/bond/per/atom 2 extra/special")
                + extra + FIXES.format(turgor=repr(turgor), dt=repr(dt), steps=steps))
    wd = pathlib.Path(tmp_path) / f"np{nprocs}"
    wd.mkdir(exist_ok=True)
    (wd / "in.deck").write_text(deck)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    with open(wd / "screen.txt", "w") as screen:
        proc = subprocess.run(["mpirun", "-np", str(nprocs), pt.lmp_executable(), "-in", "in.deck",
                               "-log", "log.lammps", "-nocite"], cwd=wd, env=env, stdout=screen,
                              stderr=subprocess.STDOUT, timeout=600)
    assert proc.returncode != 0, "the run should have stopped"
    return (wd / "log.lammps").read_text(), (wd / "screen.txt").read_text()


def assert_stopped(log, *phrases):
    errors = [line for line in log.splitlines() if line.startswith("ERROR")]
    assert errors, "no ERROR line in log.lammps"
    for p in phrases:
        assert p in errors[0], (p, errors[0])
    # stopped before NaN reached the output: no thermo value is nan or inf
    assert "nan" not in log.lower().replace("plantcell", "") and " inf " not in log


NPROCS = [1, 2]


@pytest.mark.parametrize("nprocs", NPROCS)
def test_time_step_too_large(tmp_path, nprocs):
    log, _ = run_failing(tmp_path, nprocs, dt=2e-8)
    assert_stopped(log, "Fix plantcell/fluid:", "the time step 2e-08 exceeds", "bound of the fluid")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_turgor_too_high(tmp_path, nprocs):
    log, _ = run_failing(tmp_path, nprocs, turgor=50e6, dt=1e-9, steps=2000)
    assert_stopped(log, "Fix plantcell/fluid:", "too high for the wall")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_wall_blows_up_in_the_driest_state(tmp_path, nprocs):
    # one 24-particle cell, Table 1's k_wc per element: dt = 8 ns is below the wall bound of
    # the fresh wall (13.2 ns) but above that of the wall at X/X0 = 0.4 (its mass x 0.4):
    # 7.24 ns. Without the motion check, a wall particle leaves the box ("Bond atoms missing")
    deck = pt.shared_deck(name="cell", rings=0, nwall=24, dt=8e-9, steps=30000, images="no",
                          formulation="paper", steady_tol=0, settle=0.25)
    log, _ = run_failing(tmp_path, nprocs, deck=deck)
    # found by the motion check (a particle moving more than the skin; or one that nears the
    # box's fixed face first, not as fast as the tissue's centre of mass), or, earlier, by pair
    # plantcell/sph (a drying cell outgrowing the cutoff it started the state's run with: in
    # the state before, at X/X0 = 0.6, where dt is 0.96 x the wall's bound 8.37 ns): either way
    # the run is blowing up and the cause named is the time step against the wall's bound
    assert_stopped(log, "blowing up", "the time step 8e-09 ", "bound of the wall")
    first_error = next(line for line in log.splitlines() if line.startswith("ERROR"))
    assert ("Fix plantcell/fluid:" in first_error and "more than the neighbour skin" in first_error
            or "Fix plantcell/fluid:" in first_error and "box's fixed" in first_error
            or "Pair plantcell/sph:" in first_error and "past the cutoff's" in first_error)


@pytest.mark.parametrize("nprocs", NPROCS)
def test_tissue_drifting_out_of_its_box(tmp_path, nprocs):
    # the whole tissue moving at 50 m/s (0.15 um a step, within the skin): it reaches the box's
    # fixed upper x face (127 um away) after some 850 steps, where LAMMPS would lose its atoms
    # ("Bond atoms missing"); the run stops first, naming the face and the centre of mass's
    # velocity (50 m/s: a drift of the whole tissue)
    log, _ = run_failing(tmp_path, nprocs, extra="velocity all set 50.0 0.0 0.0\n")
    assert_stopped(log, "Fix plantcell/fluid:", "of the box's fixed upper x face",
                   "centre of mass moves at (50, ", "a drift of the whole tissue")
    assert "Bond atoms" not in log and "Lost atoms" not in log


def pectin_pair(n_wall=48):
    """Two wall particles of neighbouring cells that a pectin spring (bond type 2) joins."""
    t = cs.tissue.build(rings=1, n_wall=n_wall)
    btype, a, b = next(bond for bond in t.bonds if bond[0] == 2)
    return a, b, t.molecules[a - 1], t.molecules[b - 1]


@pytest.mark.parametrize("nprocs", NPROCS)
def test_wall_bond_across_cells(tmp_path, nprocs):
    # a plantcell/wall bond (type 1) across the pectin gap, between two cells
    a, b, ca, cb = pectin_pair()
    log, _ = run_failing(tmp_path, nprocs, extra=f"create_bonds single/bond 1 {a} {b} special no\n")
    assert_stopped(log, "Bond plantcell/wall:", f"joins cells {ca} and {cb}")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_tissue_too_coarse(tmp_path, nprocs):
    # the cell-cell range max(T_p/2, 0.65 L0) reaches the pectin partners (both formulations)
    log, _ = run_failing(tmp_path, nprocs, n_wall=24, formulation="paper")
    assert_stopped(log, "Pair plantcell/lj:", "the cells start in contact")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_density_blown_up(tmp_path, nprocs):
    # one fluid particle (the first of cell 1, atom 49 is wall of cell 2: use the last atom)
    extra = "variable last equal count(all)\nset atom ${last} d_pc_rhostar 0.2\n"
    log, _ = run_failing(tmp_path, nprocs, extra=extra)
    # the atom named is that one, whichever rank owns it (its ID sent from there)
    last = re.search(r"^set atom (\d+) d_pc_rhostar", log, re.M).group(1)
    assert_stopped(log, "Fix plantcell/fluid:", "density off by", f"at atom {last} ")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_fluid_outside_its_wall(tmp_path, nprocs):
    # the last atom (a fluid particle of the last cell) labelled as cell 1's: it sits outside
    # cell 1's wall, and the first leak count (step 0) finds it; its density is unchanged
    # (rho* is integrated), so the density check does not fire first
    t = cs.tissue.build(rings=1, n_wall=48)
    last = len(t.molecules)
    log, _ = run_failing(tmp_path, nprocs, extra=f"set atom {last} mol 1\n")
    assert_stopped(log, "Fix plantcell/fluid:", "leak: 1 fluid particle(s) outside",
                   f"first: fluid atom {last} of cell 1 at (", "most likely fluid crossing a wall")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_leak_count_near_the_wall(tmp_path, nprocs):
    # the leak count against skimage's points_in_poly on the wall polygon, for fluid atoms put
    # just inside the wall's corners (inside, but beyond the disc the check takes as inside
    # without testing the edges) and just outside its edges' midpoints (outside, though inside
    # the circle through the corners), plus some deep inside and far out. No integrator: the
    # atoms stay where they are put, and the check runs at the setup of 'run 1' (check 1).
    measure = pytest.importorskip("skimage.measure")
    np = pytest.importorskip("numpy")
    data, t = cs.make_cell(tmp_path, n_wall=48, rings=0)
    types = np.asarray(t.types)
    pos = np.asarray(t.positions)[:, :2]
    wall = pos[types == 1]                      # counter-clockwise, in ID order
    fluid_ids = np.flatnonzero(types == 2) + 1
    centre = wall.mean(axis=0)
    mids = 0.5 * (wall + np.roll(wall, -1, axis=0))
    # the point of the wall nearest the centre (on the edges that set the disc's radius), and
    # 1e-7 of its distance beyond: outside, but inside a disc whose margin had the wrong sign
    d = np.roll(wall, -1, axis=0) - wall
    t = np.clip(((centre - wall) * d).sum(axis=1) / (d * d).sum(axis=1), 0.0, 1.0)
    foot = wall + t[:, None] * d
    dist = np.hypot(*(foot - centre).T)
    nearest = foot[dist < dist.min() * (1 + 1e-9)]
    points = np.vstack([centre + 0.999 * (wall[::3] - centre),      # inside, near corners
                        centre + 1.001 * (mids[1::3] - centre),     # outside, near edges
                        centre + (1 + 1e-7) * (nearest - centre),   # outside, just beyond
                        centre + 0.3 * (wall[::8] - centre),        # deep inside
                        centre + 1.5 * (wall[::12] - centre)])      # far out
    expected = int((~measure.points_in_poly(points, wall)).sum())
    assert 0 < expected < len(points)
    assert len(fluid_ids) >= len(points)
    moves = "".join(f"set atom {i} x {x!r} y {y!r}\n"
                    for i, (x, y) in zip(fluid_ids[:len(points)], points))
    deck = (cs.read_tissue_commands(data) + moves + """
comm_modify vel yes
neighbor 1e-6 bin
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4 check 1
timestep 1e-9
run 1
""")
    log, _ = run_failing(tmp_path, nprocs, deck=deck)
    assert_stopped(log, "Fix plantcell/fluid:", f"leak: {expected} fluid particle(s) outside")


@pytest.mark.parametrize("nprocs", NPROCS)
def test_walls_alone_failure_reaches_the_log(tmp_path, nprocs):
    # walls without fix plantcell/fluid (no registry to defer to): the wall bond across two
    # cells is found by the rank that owns it, and still stops all ranks with it in log.lammps
    a, b, ca, cb = pectin_pair()
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=1)
    deck = (cs.read_tissue_commands(data).replace("extra/special",
                                                  "extra/bond/per/atom 2 extra/special")
            + "comm_modify vel yes\nneighbor 1e-6 bin\npair_style zero 1e-5\npair_coeff * *\n"
            + "group fluid type 2\ndelete_atoms group fluid\n"
            + f"create_bonds single/bond 1 {a} {b} special no\n"
            + "fix nve all nve\nfix 2d all enforce2d\ntimestep 1e-9\nrun 100\n")
    log, _ = run_failing(tmp_path, nprocs, deck=deck)
    assert_stopped(log, "Bond plantcell/wall:", f"joins cells {ca} and {cb}")
    assert "PLANTCELL stops the run" in log
