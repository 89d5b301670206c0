"""pair_style plantcell/lj: LJ-type contacts of eqns (5)-(6), (20)-(21), (23).

    F_ij = f0 [(r0/r)^8 - (r0/r)^4] / r^2 (x_i - x_j)
    repulsive term:  r < r0;   attractive term: r0 < r < rc;   energy zero at the branch end
    each term acts between particles of the same cell, of different cells, or any (molecule ID)

Hand-computed forces and energies, the cell filter and bad input; the standard checks run on
plantcell.scenes.styles.lj_cluster in test_style_checks.py.
"""

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.styles import LJ_F0 as F0, LJ_R0 as R0, LJ_RC as RC
from plantcell.scenes.wall import SI


def u_rep(r, f0=F0, r0=R0):
    s = r0 / r
    return f0 * ((s ** 8 - 1) / 8 - (s ** 4 - 1) / 4) if r < r0 else 0.0


def u_att(r, f0=F0, r0=R0, rc=RC):
    sc = r0 / rc
    s = min(r0 / r, 1.0) if r < rc else sc
    return f0 * ((s ** 8 - sc ** 8) / 8 - (s ** 4 - sc ** 4) / 4)


def f_scalar(r, f0=F0, r0=R0):
    s = r0 / r
    return f0 * (s ** 8 - s ** 4) / r ** 2


def pair(lmp, r, coeff, u=SI, mol2=1, types=(1, 1), special=""):
    """o ... o  atom 1 at the origin, atom 2 at x = r (SI metres), molecules 1 and mol2.

    The first force evaluation sees atom 2 40 um away: at the first step the style refuses
    cells already inside each other's repulsion (a tissue that starts in contact)."""
    pt.run_commands(lmp, scenes.box_commands(u, 50e-6, ntypes=2) + f"""
create_atoms {types[0]} single 0 0 0 units box
create_atoms {types[1]} single {u.to(40e-6, 'length')!r} 0 0 units box
set atom 1 mol 1
set atom 2 mol {mol2}
mass * {u.to(1e-12, 'mass')!r}
pair_style plantcell/lj
pair_coeff * * none
pair_coeff {min(types)} {max(types)} {coeff}
{special}
run 0 post no
set atom 2 x {u.to(r, 'length')!r}
""")


@pytest.mark.parametrize("r", [3e-6, 4.5e-6, 4.99e-6, 5.0e-6, 6e-6])
def test_repulsive_hand_computed(lmp, r):
    pair(lmp, r, f"repulsive {F0!r} {R0!r}")
    f, e = pt.forces_energy(lmp)
    fx = f_scalar(r) * (-r) if r < R0 else 0.0     # on atom 1: (x1 - x2) = -r
    assert f[0, 0] == pytest.approx(fx, rel=1e-12, abs=1e-30)
    assert f[1, 0] == pytest.approx(-fx, rel=1e-12, abs=1e-30)
    assert e == pytest.approx(u_rep(r), rel=1e-12, abs=1e-40)
    if r < R0:
        assert f[0, 0] < 0     # pushed away from atom 2


@pytest.mark.parametrize("r", [3e-6, 5.0e-6, 6e-6, 7.9e-6, 8.5e-6])
def test_attractive_hand_computed(lmp, r):
    pair(lmp, r, f"attractive {F0!r} {R0!r} {RC!r}")
    f, e = pt.forces_energy(lmp)
    fx = f_scalar(r) * (-r) if R0 < r < RC else 0.0
    assert f[0, 0] == pytest.approx(fx, rel=1e-12, abs=1e-30)
    assert e == pytest.approx(u_att(r), rel=1e-12, abs=1e-40)
    if R0 < r < RC:
        assert f[0, 0] > 0     # pulled towards atom 2


def test_calibrated_strength_holds_turgor_load(lmp):
    """README item 5: f0 = 7e-10 N m gives ~1e-4 N (P L0 Z0 at 200 kPa) at r0/r = 1.1."""
    r0 = 5.16e-6
    pair(lmp, r0 / 1.1, f"repulsive {F0!r} {r0!r}")
    f, _ = pt.forces_energy(lmp)
    assert abs(f[0, 0]) == pytest.approx(200e3 * r0 * 100e-6, rel=0.02)


@pytest.mark.parametrize("cells,mol2,active", [
    ("same", 1, True), ("same", 2, False), ("other", 2, True), ("other", 1, False),
    ("any", 1, True), ("any", 2, True)], ids=lambda v: str(v))
def test_cells_filter_by_molecule(lmp, cells, mol2, active):
    pair(lmp, 4e-6, f"repulsive {F0!r} {R0!r} cells {cells}", mol2=mol2)
    f, _ = pt.forces_energy(lmp)
    assert (abs(f[0, 0]) > 0) == active


def test_two_terms_on_one_pair(lmp):
    """wall-wall: same-cell repulsion r0 = 5 um and cell-cell repulsion r0 = T_p/2 = 4 um."""
    coeff = f"repulsive 1e-12 {R0!r} cells same repulsive 1e-10 4e-6 cells other"
    pair(lmp, 3.5e-6, coeff, mol2=2)
    f, e = pt.forces_energy(lmp)
    assert f[0, 0] == pytest.approx(-f_scalar(3.5e-6, 1e-10, 4e-6) * 3.5e-6, rel=1e-12)
    assert e == pytest.approx(u_rep(3.5e-6, 1e-10, 4e-6), rel=1e-12)


def test_bonded_neighbours_excluded_by_special_bonds(lmp):
    pt.run_commands(lmp, scenes.box_commands(SI, 50e-6) + f"""
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 4e-6 0 0 units box
set atom 1*2 mol 1
mass * 1e-12
pair_style plantcell/lj
pair_coeff 1 1 repulsive {F0!r} {R0!r}
bond_style zero
bond_coeff 1
create_bonds single/bond 1 1 2
special_bonds lj 1.0 1.0 1.0
""")
    f, _ = pt.forces_energy(lmp)
    assert f[0, 0] != 0.0                   # 1-2 pairs kept: the bonded pair interacts
    lmp.command("special_bonds lj 0.0 1.0 1.0")
    f, _ = pt.forces_energy(lmp)
    assert np.all(f == 0.0)


BAD = [
    ("pair_coeff 1 1", "expected I J 'none' or terms"),
    ("pair_coeff 1 1 repulsive 1e-10", "term 'repulsive' needs f0 r0"),
    ("pair_coeff 1 1 attractive 1e-10 5e-6", "term 'attractive' needs f0 r0 rc"),
    ("pair_coeff 1 1 sticky 1e-10 5e-6", "unknown term 'sticky'"),
    ("pair_coeff 1 1 repulsive strong 5e-6", "f0 must be a finite number, got 'strong'"),
    ("pair_coeff 1 1 repulsive -1e-10 5e-6", "f0 must be > 0, got -1e-10"),
    ("pair_coeff 1 1 repulsive 1e-10 0", "r0 must be > 0, got 0"),
    ("pair_coeff 1 1 attractive 1e-10 5e-6 4e-6", "attractive term needs rc > r0"),
    ("pair_coeff 1 1 repulsive 1e-10 5e-6 cells mine", "cells must be same, other or any, got 'mine'"),
    ("pair_coeff 1 1 repulsive 1e-10 5e-6 repulsive 1e-10 4e-6", "two repulsive terms act on the same pairs"),
    ("pair_coeff 1 1 none 1e-10", "'none' takes no further values"),
    ("pair_style plantcell/lj 2.5", "takes no arguments, got '2.5'"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[c.split(" ", 3)[-1][:40] for c, _ in BAD])
def test_bad_input(command, message):
    setup = scenes.box_commands(SI, 50e-6) + "pair_style plantcell/lj\n"
    assert "Pair plantcell/lj:" in pt.assert_fails(command, message, setup=setup)


def test_missing_cross_coefficients_and_molecules():
    setup = scenes.box_commands(SI, 50e-6, ntypes=2) + """
create_atoms 1 single 0 0 0 units box
mass * 1e-12
pair_style plantcell/lj
pair_coeff 1 1 repulsive 1e-10 5e-6
pair_coeff 2 2 none
"""
    pt.assert_fails("run 0", "types 1 2 not set", setup=setup)
    setup = """
units si
atom_style atomic
region box block -1e-5 1e-5 -1e-5 1e-5 -1e-5 1e-5 units box
create_box 1 box
create_atoms 1 single 0 0 0 units box
mass 1 1e-12
pair_style plantcell/lj
pair_coeff 1 1 repulsive 1e-10 5e-6 cells other
"""
    pt.assert_fails("run 0", "'cells same/other' needs molecule IDs", setup=setup)
