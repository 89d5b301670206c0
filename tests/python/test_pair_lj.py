"""pair_style plantcell/lj: LJ-type contacts of eqns (5)-(6), (20)-(21), (23).

    F_ij = f0 [(r0/r)^8 - (r0/r)^4] / r^2 (x_i - x_j)
    repulsive term:  r < r0;   attractive term: r0 < r < rc;   energy zero at the branch end
    each term acts between particles of the same cell, of different cells, or any (molecule ID)
"""

import re

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI, MICRO

F0, R0, RC = 7e-10, 5e-6, 8e-6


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
    """o ... o  atom 1 at the origin, atom 2 at x = r (SI metres), molecules 1 and mol2."""
    pt.run_commands(lmp, scenes.box_commands(u, 50e-6, ntypes=2) + f"""
create_atoms {types[0]} single 0 0 0 units box
create_atoms {types[1]} single {u.to(r, 'length')!r} 0 0 units box
set atom 1 mol 1
set atom 2 mol {mol2}
mass * {u.to(1e-12, 'mass')!r}
pair_style plantcell/lj
pair_coeff * * none
pair_coeff {min(types)} {max(types)} {coeff}
{special}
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


def cluster(lmp, u=SI, periodic=False, seed=7):
    """Nine particles of two types and three cells in a 3 x 3 arrangement, jittered, moving;
    every term in play (wall-wall same/other, wall-fluid repulsive + attractive)."""
    rng = np.random.default_rng(seed)
    pt.run_commands(lmp, scenes.box_commands(u, 9e-6 if periodic else 50e-6, ntypes=2,
                                             periodic=periodic))
    k = 1
    for i in range(3):
        for j in range(3):
            x = u.to(-4.4e-6 + 4.4e-6 * i + 0.4e-6 * rng.standard_normal(), "length")
            y = u.to(-4.4e-6 + 4.4e-6 * j + 0.4e-6 * rng.standard_normal(), "length")
            lmp.command(f"create_atoms {1 + (k % 2)} single {x!r} {y!r} 0 units box")
            lmp.command(f"set atom {k} mol {1 + (k % 3)}")
            k += 1
    f0 = u.to(F0, "force_length")
    r0, rc = u.to(R0, "length"), u.to(RC, "length")
    pt.run_commands(lmp, f"""
mass * {u.to(1e-12, 'mass')!r}
pair_style plantcell/lj
pair_coeff 1 1 repulsive {f0 / 10!r} {r0!r} cells same repulsive {f0!r} {0.8 * r0!r} cells other
pair_coeff 1 2 repulsive {f0!r} {r0!r} cells same attractive {2 * f0!r} {r0!r} {rc!r} cells same
pair_coeff 2 2 none
velocity all set {u.to(0.05, 'velocity')!r} {u.to(-0.03, 'velocity')!r} 0
fix nve all nve
fix 2d all enforce2d
timestep {u.to(1e-10, 'time')!r}
""")


def test_central_difference_matches_force(lmp):
    cluster(lmp)
    f, _ = pt.forces_energy(lmp)
    assert np.abs(f).max() > 0
    fd = pt.central_difference(lmp, 1e-12, dims=(0, 1))
    np.testing.assert_allclose(fd, f, rtol=0, atol=1e-6 * np.abs(f).max())


def test_third_law_and_single(lmp):
    cluster(lmp)
    f, e = pt.forces_energy(lmp)
    assert np.abs(f.sum(axis=0)).max() < 1e-12 * np.abs(f).max()
    pt.run_commands(lmp, "compute pl all pair/local eng fx\nrun 0 post no\n")
    assert pt.local_sum(lmp, "pl", column=0) == pytest.approx(e, rel=1e-12)


def test_newton_on_off_identical():
    (f1, e1, x1), (f2, e2, x2) = pt.run_both_newton(lambda l: cluster(l, periodic=True), 300)
    np.testing.assert_allclose(x1, x2, rtol=0, atol=1e-18)
    np.testing.assert_allclose(f1, f2, rtol=1e-10, atol=1e-12 * np.abs(f1).max())
    assert e1 == pytest.approx(e2, rel=1e-11)


def test_restart_roundtrip(tmp_path):
    ref, got = pt.restart_roundtrip(lambda l: cluster(l, periodic=True), tmp_path, steps=100,
                                    after_read=scenes.settings_commands(SI) + "fix nve all nve\nfix 2d all enforce2d\n")
    np.testing.assert_allclose(got[0], ref[0], rtol=0, atol=1e-20)
    np.testing.assert_allclose(got[1], ref[1], rtol=1e-12, atol=1e-14 * np.abs(ref[1]).max())


def test_write_data_pair_ij_roundtrip(tmp_path):
    before = scenes.header_commands(SI) + "pair_style plantcell/lj\n"
    lmp = pt.new_lammps()
    try:
        cluster(lmp)
        f_ref, e_ref = pt.forces_energy(lmp)
        lmp.command(f"write_data {tmp_path / 'ij.data'} pair ij")
    finally:
        lmp.close()
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, before)
        lmp.command(f"read_data {tmp_path / 'ij.data'}")
        pt.run_commands(lmp, scenes.settings_commands(SI))
        f, e = pt.forces_energy(lmp)
    finally:
        lmp.close()
    np.testing.assert_allclose(f, f_ref, rtol=1e-14, atol=1e-14 * np.abs(f_ref).max())
    assert e == pytest.approx(e_ref, rel=1e-14)
    assert re.search(r"1 2 repulsive 7e-10 5e-06 cells same attractive", (tmp_path / "ij.data").read_text())


def test_same_in_si_and_micro():
    res = {}
    for u in (SI, MICRO):
        lmp = pt.new_lammps()
        try:
            cluster(lmp, u)
            f, e = pt.forces_energy(lmp)
            res[u.name] = (f * u.force, e * u.energy)
        finally:
            lmp.close()
    np.testing.assert_allclose(res["micro"][0], res["si"][0], rtol=1e-9,
                               atol=1e-9 * np.abs(res["si"][0]).max())
    assert res["micro"][1] == pytest.approx(res["si"][1], rel=1e-9)


@pytest.mark.mpi
def test_one_vs_two_ranks(tmp_path):
    # the cluster as a deck (positions from a fixed list)
    rng = np.random.default_rng(7)
    lines = [scenes.box_commands(SI, 9e-6, ntypes=2, periodic=True)]
    k = 1
    for i in range(3):
        for j in range(3):
            x = -4.4e-6 + 4.4e-6 * i + 0.4e-6 * rng.standard_normal()
            y = -4.4e-6 + 4.4e-6 * j + 0.4e-6 * rng.standard_normal()
            lines.append(f"create_atoms {1 + (k % 2)} single {x!r} {y!r} 0 units box\n"
                         f"set atom {k} mol {1 + (k % 3)}")
            k += 1
    lines.append(f"""
mass * 1e-12
pair_style plantcell/lj
pair_coeff 1 1 repulsive {F0 / 10!r} {R0!r} cells same repulsive {F0!r} {0.8 * R0!r} cells other
pair_coeff 1 2 repulsive {F0!r} {R0!r} cells same attractive {2 * F0!r} {R0!r} {RC!r} cells same
pair_coeff 2 2 none
velocity all set 0.05 -0.03 0
fix nve all nve
fix 2d all enforce2d
timestep 1e-10
run 500
write_dump all custom final.dump id x y z fx fy fz modify sort id format float %.17g
""")
    text = "\n".join(lines)
    _, one = pt.run_deck_mpi(text, tmp_path / "np1", 1)
    _, two = pt.run_deck_mpi(text, tmp_path / "np2", 2)
    pt.assert_decomposed(tmp_path / "np2")
    pt.assert_same_run(one, two)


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
