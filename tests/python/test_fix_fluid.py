"""fix plantcell/fluid: the fluid's integrator (eqns 16-17) and the cells' registry (their
wall geometry, Z of eqn 18, mean pressure and health): fluid at rest at its turgor, the
density check that stops an unstable run, bad input.

The pair (pair plantcell/sph), osmosis (fix plantcell/osmosis) and the schedule (fix
plantcell/drying) have their own files; restart of the registry is in test_drying_restart.py.
"""

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import sph as ss
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI


def max_speed(lmp):
    n = lmp.extract_global("nlocal")
    return float(np.max(np.linalg.norm(lmp.numpy.extract_atom("v")[:n, :2], axis=1)))


def test_fluid_at_rest_with_turgor_stays_at_rest(lmp):
    """400 particles on a periodic lattice, P_T = 200 kPa: 10,000 steps later still at rest
    (max speed < 1e-9 m/s; the sound speed is 374 m/s) and the mean pressure is P_T."""
    ss.fluid_box(lmp)
    lmp.command("run 10000 post no")
    assert max_speed(lmp) < 1e-9
    assert pt.fluid_value(lmp, "pressure") == pytest.approx(200e3, rel=1e-12)
    assert pt.fluid_value(lmp, "deviation") < 1e-12       # density deviation


def test_fluid_box_needs_only_the_fluid_fix_and_the_pair(lmp):
    """A plain periodic fluid box: pair plantcell/sph + fix plantcell/fluid, no osmosis, no
    schedule; at rest with P_T = 0 the mean pressure stays 0 and the density rho0."""
    ss.fluid_box(lmp, turgor=0.0)
    lmp.command("run 100 post no")
    assert pt.fluid_value(lmp, "deviation") < 1e-12
    assert abs(pt.fluid_value(lmp, "pressure")) < 1e-6


def test_unstable_time_step_stops_before_nan(lmp):
    """dt five times the CFL limit: stopped by the density check, which names the cause, at a
    step where every value is still finite."""
    ss.fluid_box(lmp, nx=12, ny=12, jitter=0.2, dt=5 * 0.25 * 6e-6 / 374.0)
    with pytest.raises(Exception) as err:
        lmp.command("run 2000 post no")
    text = str(err.value)
    # the cause follows ("the time step ... exceeds the ... bound"); the library's error
    # message is cut at 100 characters, the log has it whole (test_stop_causes.py)
    assert "density off by" in text and "the time step" in text
    assert "non-finite" not in text


FIX_BAD = [
    ("fix d all plantcell/fluid height 1e-4", "keyword 'fluid' (fluid atom type) is required"),
    ("fix d all plantcell/fluid fluid 1", "keyword 'height' (Z0) is required"),
    ("fix d all plantcell/fluid fluid 3 height 1e-4", "fluid type must be an atom type 1-1, got '3'"),
    ("fix d all plantcell/fluid fluid 1 wall 1 height 1e-4", "wall and fluid must be different atom types"),
    ("fix d all plantcell/fluid fluid 1 turgor -5 height 1e-4", "turgor P_T must be >= 0, got -5"),
    ("fix d all plantcell/fluid fluid 1 height -1e-4", "height Z0 must be > 0, got -0.0001"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 beta 2", "beta must be in [0, 1], got 2"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 check -1", "check must be an integer in [0, 2e9]"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 check 1e12", "check must be an integer in [0, 2e9]"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 colour red", "unknown keyword 'colour'"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 density_tolerance 2", "density_tolerance must be in (0, 1)"),
    ("fix d all plantcell/fluid fluid 1 height", "keyword 'height' needs a value"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 dt auto", "'dt auto' needs a safety factor F"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 dt auto 0", "dt auto safety factor must be in (0, 1], got 0"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 dt auto 1.5", "dt auto safety factor must be in (0, 1], got 1.5"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 dt auto x", "dt auto"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 dt adaptive", "dt must be 'fixed' or 'auto F', got 'adaptive'"),
]



@pytest.mark.parametrize("command,message", FIX_BAD, ids=[m[:40] for _, m in FIX_BAD])
def test_bad_fluid_fix_input(command, message):
    assert "Fix plantcell/fluid:" in pt.assert_fails(command, message, setup=ss.lone_particle())


def test_needs_a_2d_box_and_molecule_ids():
    fix = "fix d all plantcell/fluid fluid 1 turgor 2e5 height 1e-4"
    pt.assert_fails(fix, "the cell model is 2-d: use 'dimension 2'",
                    setup=ss.lone_particle(dimension=3))
    pt.assert_fails(fix, "needs molecule IDs", setup=ss.lone_particle(atom_style="atomic"))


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


def ring_with_wall_bond(lmp, bond_beta, fix_args, n=12, radius=50e-6, bond_types=1):
    """A wall-only ring under bond plantcell/wall (beta `bond_beta` per type), the fluid fix."""
    pt.run_commands(lmp, scenes.box_commands(SI, 200e-6, ntypes=2, bond_types=bond_types))
    pt.run_commands(lmp, scenes.ring_commands(SI, n, radius))
    coeffs = "".join(f"bond_coeff {t + 1} {scenes.wall_coeff(SI, gamma=0.0, k_wc=0.0)} beta {b}\n"
                     for t, b in enumerate(bond_beta))
    pt.run_commands(lmp, f"""
mass * 1e-12
bond_style plantcell/wall
{coeffs}fix fluid all plantcell/fluid wall 1 fluid 2 turgor 0 {fix_args or ""}
run 0 post no
""")


def test_cell_height_takes_the_wall_bonds_beta(lmp):
    """Without its own 'beta' the fix takes bond plantcell/wall's for Z of eqn 18: a ring
    stretched by 1.2 has Z = alpha(1.2, 0.3) 1.2 Z0 (eqn 3, closed form), not alpha(1.2, 0.5)."""
    n, radius, lam = 12, 50e-6, 1.2
    ring_with_wall_bond(lmp, [0.3], f"height {scenes.Z0!r}", n=n, radius=radius)
    for k, (x, y) in enumerate(scenes.ring_points(n, lam * radius)):
        lmp.command(f"set atom {k + 1} x {x!r} y {y!r}")
    lmp.command("run 0 post no")
    z = lmp.extract_fix("fluid", 0, 2, 0, 3)
    assert z == pytest.approx(scenes.alpha(lam, 0.3) * lam * scenes.Z0, rel=1e-12)
    assert abs(scenes.alpha(lam, 0.3) - scenes.alpha(lam, 0.5)) > 1e-3   # the two betas differ


@pytest.mark.parametrize("bond_beta,fix_args,message", [
    ([0.3], "height 1e-4 beta 0.5", "beta 0.5 differs from bond plantcell/wall type 1's 0.3"),
    ([0.5], "height 2e-4", "height 0.0002 differs from bond plantcell/wall type 1's Z0 0.0001"),
    ([0.3, 0.6], "height 1e-4", "bond plantcell/wall types 1 and 2 have beta 0.3 and 0.6"),
], ids=["fix and bond beta differ", "heights differ", "two wall types differ"])
def test_one_beta_for_the_cell_height(bond_beta, fix_args, message):
    lmp = pt.new_lammps()
    try:
        with pytest.raises(Exception, match="Fix plantcell/fluid") as err:
            ring_with_wall_bond(lmp, bond_beta, fix_args, bond_types=len(bond_beta))
        assert message in str(err.value)
    finally:
        lmp.close()
