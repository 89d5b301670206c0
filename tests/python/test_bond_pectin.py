"""bond_style plantcell/pectin: the pectin-layer spring of eqn (22).

    U(r) = 1/2 k_pectin (r - T_p)^2,   F_1 = -dU/dr * (x_1 - x_2)/r,   F_2 = -F_1

Every scene here is small (2-7 atoms). Values are in SI unless a test says otherwise. The
standard checks (central differences, third law, newton on/off, restart, data file, si vs micro,
1 vs 2 ranks) run on plantcell.scenes.styles.pectin_chain in test_style_checks.py.
"""

import math
import os
import subprocess

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import styles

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


def test_single_equals_compute(lmp):
    """compute bond/local (calls single()) gives U = k (r - T_p)^2 / 2 and the force k |r - T_p|
    per bond of the chain of plantcell.scenes.styles: 4 bonds of type 1, 3 of type 2."""
    pt.run_commands(lmp, styles.pectin_chain() + """
compute bl all bond/local dist engpot force
run 0 post no
""")
    arr = lmp.numpy.extract_compute("bl", 2, 2)
    dist, eng, force = arr[:, 0], arr[:, 1], arr[:, 2]
    assert len(dist) == 7
    types = []
    for d, u, fo in zip(dist, eng, force):
        for btype, (kk, t) in enumerate(styles.PECTIN_COEFFS, start=1):
            if (math.isclose(0.5 * kk * (d - t) ** 2, u, rel_tol=1e-12)
                    and math.isclose(-kk * (d - t), fo, rel_tol=1e-12)):
                types.append(btype)
                break
        else:
            raise AssertionError(f"bond r={d}: U={u}, F={fo} fit neither type")
    assert sorted(types) == [1, 1, 1, 1, 2, 2, 2]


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
