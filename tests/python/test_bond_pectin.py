"""bond_style plantcell/pectin: the pectin-layer spring of eqn (22).

    U(r) = 1/2 k_pectin (r - T_p)^2,   F_1 = -dU/dr * (x_1 - x_2)/r,   F_2 = -F_1

Every scene here is small (2-12 atoms). Values are in SI unless a test says otherwise.
"""

import os
import re
import subprocess

import numpy as np
import pytest

from plantcell import testing as pt

K_SI, TP_SI = 20.0, 8e-6          # N/m, m (Table 1)
# units micro: force 1e-9 N, distance 1e-6 m -> stiffness unit 1e-3 N/m
K_MICRO, TP_MICRO = K_SI / 1e-3, TP_SI / 1e-6

TWO_ATOMS = """
units {units}
atom_style bond
boundary f f f
region box block -50 50 -50 50 -50 50 units box
create_box 1 box bond/types 1 extra/bond/per/atom 1
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {r} 0 0 units box
mass 1 1.0
bond_style plantcell/pectin
bond_coeff 1 {k} {tp}
create_bonds single/bond 1 1 2
"""


def two_atoms(lmp, units, r, k, tp):
    """Two atoms on the x axis, 0 and r apart, one pectin bond (box 100 length units wide)."""
    text = TWO_ATOMS.format(units=units, r=r, k=k, tp=tp)
    if units == "si":  # the same box in metres
        text = text.replace("-50 50 -50 50 -50 50", "-50e-6 50e-6 -50e-6 50e-6 -50e-6 50e-6")
    pt.run_commands(lmp, text)


@pytest.mark.parametrize("units,r,k,tp,f_expect,e_expect", [
    # r = 10 um, T_p = 8 um: stretched by 2 um -> F = 20 N/m * 2e-6 m = 4e-5 N, U = 4e-11 J
    ("si", 10e-6, K_SI, TP_SI, 4e-5, 4e-11),
    # the same scene in units micro: force unit 1e-9 N, energy unit 1e-15 J
    ("micro", 10.0, K_MICRO, TP_MICRO, 4e-5 / 1e-9, 4e-11 / 1e-15),
    # compressed by 3 um -> pushes apart with 6e-5 N
    ("si", 5e-6, K_SI, TP_SI, -6e-5, 9e-11),
], ids=["si-stretched", "micro-stretched", "si-compressed"])
def test_hand_computed_two_particles(lmp, units, r, k, tp, f_expect, e_expect):
    """o-----o  atom 1 at 0, atom 2 at r on x: atom 1 is pulled to +x by k (r - T_p)."""
    two_atoms(lmp, units, r, k, tp)
    f, e = pt.forces_energy(lmp)
    assert e == pytest.approx(e_expect, rel=1e-12)
    assert f[0, 0] == pytest.approx(f_expect, rel=1e-12)
    assert f[1, 0] == pytest.approx(-f_expect, rel=1e-12)
    assert np.all(f[:, 1:] == 0.0)


def test_same_scene_two_unit_systems_normalized():
    """Energy and force of one scene in si and micro agree after unit conversion."""
    res = {}
    for units, r, k, tp in (("si", 9.5e-6, K_SI, TP_SI), ("micro", 9.5, K_MICRO, TP_MICRO)):
        lmp = pt.new_lammps()
        try:
            two_atoms(lmp, units, r, k, tp)
            res[units] = pt.forces_energy(lmp)
        finally:
            lmp.close()
    np.testing.assert_allclose(res["micro"][0] * 1e-9, res["si"][0], rtol=1e-12)
    assert res["micro"][1] * 1e-15 == pytest.approx(res["si"][1], rel=1e-12)


# Seven atoms in a small periodic box, two bond types, bonds crossing the periodic boundary so
# that ghost atoms (and hence newton on/off) matter.        lj units, T_p = 1.0 and 1.3
#
#      3 ----- 4          1-2, 2-3, 3-4, 4-5 (type 1);  5-6, 6-7, 7-1 (type 2, 7-1 wraps x)
#     /         \
#    2           5 -- 6 --|-- 7 ...
#    |                    periodic boundary
#    1
SEVEN = """
units lj
atom_style bond
boundary p p p
region box block 0 6 0 6 0 6
create_box 2 box bond/types 2 extra/bond/per/atom 3 extra/special/per/atom 6
create_atoms 1 single 0.3 1.0 3.0
create_atoms 1 single 0.5 2.1 3.2
create_atoms 1 single 1.4 2.9 2.8
create_atoms 2 single 2.6 3.1 3.1
create_atoms 2 single 3.5 2.2 2.9
create_atoms 2 single 4.6 2.0 3.3
create_atoms 2 single 5.6 1.4 3.0
mass * 1.0
pair_style zero 2.5
pair_coeff * *
bond_style plantcell/pectin
bond_coeff 1 2.5 1.0
bond_coeff 2 4.0 1.3
create_bonds single/bond 1 1 2
create_bonds single/bond 1 2 3
create_bonds single/bond 1 3 4
create_bonds single/bond 1 4 5
create_bonds single/bond 2 5 6
create_bonds single/bond 2 6 7
create_bonds single/bond 2 7 1
velocity all create 0.5 4928459 loop geom
fix nve all nve
timestep 0.002
"""


def seven(lmp):
    pt.run_commands(lmp, SEVEN)


def test_central_difference_matches_force(lmp):
    seven(lmp)
    f, _ = pt.forces_energy(lmp)
    fd = pt.central_difference(lmp, 1e-5)
    scale = np.max(np.abs(f))
    np.testing.assert_allclose(fd, f, rtol=0, atol=1e-6 * scale)


def test_newtons_third_law_and_energy_sum(lmp):
    seven(lmp)
    f, e = pt.forces_energy(lmp)
    assert np.abs(f.sum(axis=0)).max() < 1e-13 * np.abs(f).max()
    # energy equals the sum of per-bond energies from single(), via compute bond/local
    pt.run_commands(lmp, """
compute bl all bond/local dist engpot force
run 0 post no
""")
    assert pt.local_sum(lmp, "bl", column=1) == pytest.approx(e, rel=1e-13)


def test_single_equals_compute(lmp):
    """compute bond/local (calls single()) gives the force magnitude k |r - T_p| per bond."""
    seven(lmp)
    pt.run_commands(lmp, """
compute bl all bond/local dist engpot force
run 0 post no
""")
    arr = lmp.numpy.extract_compute("bl", 2, 2)
    dist, eng, force = arr[:, 0], arr[:, 1], arr[:, 2]
    assert len(dist) == 7
    # each bond is of type 1 (k 2.5, T_p 1.0) or type 2 (k 4.0, T_p 1.3): 4 and 3 of them
    types = []
    for d, u, fo in zip(dist, eng, force):
        for btype, (kk, t) in enumerate(((2.5, 1.0), (4.0, 1.3)), start=1):
            if abs(0.5 * kk * (d - t) ** 2 - u) < 1e-12 and abs(-kk * (d - t) - fo) < 1e-12:
                types.append(btype)
                break
        else:
            raise AssertionError(f"bond r={d}: U={u}, F={fo} fit neither type")
    assert sorted(types) == [1, 1, 1, 1, 2, 2, 2]


def test_newton_on_off_identical():
    (f_on, e_on, x_on), (f_off, e_off, x_off) = pt.run_both_newton(seven, steps=50)
    np.testing.assert_allclose(x_on, x_off, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(f_on, f_off, rtol=1e-11, atol=1e-12)
    assert e_on == pytest.approx(e_off, rel=1e-12)


def test_restart_roundtrip(tmp_path):
    ref, got = pt.restart_roundtrip(seven, tmp_path, steps=25,
                                    after_read="pair_coeff * *\nfix nve all nve\n")
    np.testing.assert_allclose(got[0], ref[0], rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(got[1], ref[1], rtol=1e-11, atol=1e-12)
    assert got[2] == pytest.approx(ref[2], rel=1e-12)


def test_write_data_roundtrip(tmp_path):
    before = "units lj\natom_style bond\nbond_style plantcell/pectin\npair_style zero 2.5\n"
    ref, got = pt.data_roundtrip(seven, tmp_path, before, after_read="pair_coeff * *\n")
    np.testing.assert_array_equal(got[2], ref[2])
    np.testing.assert_allclose(got[0], ref[0], rtol=1e-14, atol=1e-15)
    assert got[1] == pytest.approx(ref[1], rel=1e-14)
    text = (tmp_path / "roundtrip.data").read_text()
    assert re.search(r"Bond Coeffs # plantcell/pectin\s+1 2\.5 1\s+2 4 1\.3", text), text


def test_coefficients_changed_after_setup(lmp):
    """bond_coeff re-issued after a run, and fix adapt, both take effect at the next step."""
    two_atoms(lmp, "si", 10e-6, K_SI, TP_SI)
    f1, _ = pt.forces_energy(lmp)
    lmp.command(f"bond_coeff 1 {2 * K_SI} {TP_SI}")
    f2, _ = pt.forces_energy(lmp)
    np.testing.assert_allclose(f2, 2 * f1, rtol=1e-13)
    # fix adapt ramps k_pectin through extract(); reset to 3 k at setup
    pt.run_commands(lmp, f"""
variable kk equal {3 * K_SI}
fix ad all adapt 1 bond plantcell/pectin k_pectin 1 v_kk
""")
    f3, _ = pt.forces_energy(lmp)
    np.testing.assert_allclose(f3, 3 * f1, rtol=1e-13)


def test_known_to_lmp_and_python(lmp):
    assert lmp.has_style("bond", "plantcell/pectin")
    out = subprocess.run([pt.lmp_executable(), "-h"], capture_output=True, text=True).stdout
    bond_section = out.split("* Bond styles:")[1].split("* Angle styles:")[0]
    assert "plantcell/pectin" in bond_section.split()


def test_plugin_loads_and_registers():
    plugin = os.environ.get("PLANTCELL_PLUGIN")
    assert plugin and os.path.exists(plugin), "PLANTCELL_PLUGIN must point to plantcellplugin.so"
    lmp = pt.new_lammps()
    try:
        lmp.command(f"plugin load {plugin}")
        assert ("bond", "plantcell/pectin") in [tuple(p) for p in lmp.available_plugins("")]
        two_atoms(lmp, "si", 10e-6, K_SI, TP_SI)
        f, e = pt.forces_energy(lmp)
        assert e == pytest.approx(4e-11, rel=1e-12)
        assert f[0, 0] == pytest.approx(4e-5, rel=1e-12)
    finally:
        lmp.close()


BAD = [
    ("bond_coeff 1 20.0", "expected 3 arguments (bond type, k_pectin, T_p), got 2"),
    ("bond_coeff 1", "expected 3 arguments (bond type, k_pectin, T_p), got 1"),
    ("bond_coeff 1 20.0 8e-6 3", "expected 3 arguments (bond type, k_pectin, T_p), got 4"),
    ("bond_coeff 1 stiff 8e-6", "k_pectin must be a finite number, got 'stiff'"),
    ("bond_coeff 1 20.0 8um", "T_p must be a finite number, got '8um'"),
    ("bond_coeff 1 nan 8e-6", "k_pectin must be a finite number, got 'nan'"),
    ("bond_coeff 1 -1 8e-6", "k_pectin must be >= 0, got -1"),
    ("bond_coeff 1 20.0 0", "T_p must be > 0, got 0"),
    ("bond_coeff 1 20.0 -8e-6", "T_p must be > 0, got -8e-06"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[m.split(",")[0] for _, m in BAD])
def test_bad_coefficients_raise_clear_errors(command, message):
    setup = TWO_ATOMS.format(units="lj", r=1.0, k=1.0, tp=1.0)
    text = pt.assert_fails(command, message, setup=setup)
    assert text.startswith("Bond plantcell/pectin:") or "Bond plantcell/pectin:" in text


def test_bad_type_range_and_missing_coefficients():
    setup = TWO_ATOMS.format(units="lj", r=1.0, k=1.0, tp=1.0)
    pt.assert_fails("bond_coeff 3 20.0 1.0", "Numeric index 3 is out of bounds", setup=setup)
    no_coeff = setup.replace("bond_coeff 1 1.0 1.0\n", "")
    pt.assert_fails("run 0", "Bond coeffs are not set", setup=no_coeff)


@pytest.mark.mpi
def test_one_vs_two_ranks_same_trajectory(tmp_path):
    deck = SEVEN + """
run 200
write_dump all custom final.dump id x y z fx fy fz modify sort id format float %.17g
"""
    _, one = pt.run_deck_mpi(deck, tmp_path / "np1", 1)
    _, two = pt.run_deck_mpi(deck, tmp_path / "np2", 2)
    pt.assert_decomposed(tmp_path / "np2")
    np.testing.assert_allclose(two[:, :3], one[:, :3], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(two[:, 3:], one[:, 3:], rtol=1e-9, atol=1e-10)
