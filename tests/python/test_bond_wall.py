"""bond_style plantcell/wall: neo-Hookean wall element (2)-(3), dashpot (4), contraction (8).

    F^e  = G Z0 T0 (lambda - 1/(alpha^2 lambda^5)),  lambda = L / L0
    alpha = sqrt((beta + sqrt(beta^2 - 4 (beta - 1) / lambda^6)) / 2)
    F^wc = k_wc (L - L'0 [1 - (a/b)(1 - X/X0)])   (once L'0 is captured)
    F^d  = -gamma (v_kj . e) e  (default "damping bond"), or -gamma v_kj ("damping full")

Hand-computed forces and energies, the keywords and bad input; the standard checks run on
plantcell.scenes.styles.wall_hexagon (and the pressurized ring for si vs micro) in
test_style_checks.py.
"""


import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import styles
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI, G, Z0, T0, GAMMA, K_WC

GZT = G * Z0 * T0


def f_stiff(lam, beta=0.5):
    return scenes.wall_force(lam, beta)


def u_stiff(lam, l0, beta=0.5, n=200001):
    """Energy of eqn (2) by the trapezoidal rule on a fine grid (independent of the style)."""
    s = np.linspace(1.0, lam, n)
    f = np.array([f_stiff(v, beta) for v in s])
    return l0 * float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(s)))


def two_wall_atoms(lmp, u=SI, r=5e-6, coeff=None, style="plantcell/wall", mass=1.84e-12):
    """o----o  atoms 1 (origin) and 2 (x = r, SI metres), one wall bond."""
    pt.run_commands(lmp, scenes.box_commands(u, 50e-6) + f"""
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {u.to(r, 'length')!r} 0 0 units box
set atom 1*2 mol 1
mass 1 {u.to(mass, 'mass')!r}
bond_style {style}
bond_coeff 1 {coeff or scenes.wall_coeff(u, gamma=0.0, k_wc=0.0)}
create_bonds single/bond 1 1 2
""")


def set_x(lmp, tag, value):
    ids = np.array(lmp.numpy.extract_atom("id"))[: lmp.extract_global("nlocal")]
    i = int(np.nonzero(ids == tag)[0][0])
    lmp.numpy.extract_atom("x")[i, 0] = value


def test_alpha_and_force_at_rest_and_slope(lmp):
    """alpha(1) = 1, F(lambda = 1) = 0 and dF/dlambda(1) = 4 G Z0 T0 (README item 2)."""
    assert scenes.alpha(1.0) == pytest.approx(1.0, abs=1e-15)
    two_wall_atoms(lmp, r=5e-6)
    f, e = pt.forces_energy(lmp)        # first run: L0 := 5 um
    assert np.abs(f).max() == 0.0 and e == 0.0
    h = 1e-6
    set_x(lmp, 2, 5e-6 * (1 + h))
    fp, _ = pt.forces_energy(lmp)
    set_x(lmp, 2, 5e-6 * (1 - h))
    fm, _ = pt.forces_energy(lmp)
    slope = (fp[0, 0] - fm[0, 0]) / (2 * h)    # atom 1 is pulled to +x by the tension
    assert slope == pytest.approx(4 * GZT, rel=1e-6)


@pytest.mark.parametrize("lam", [1.1, 0.9, 1.5, 0.7])
def test_hand_computed_stiff_force_and_energy(lmp, lam):
    two_wall_atoms(lmp, r=5e-6)
    pt.forces_energy(lmp)
    set_x(lmp, 2, 5e-6 * lam)
    f, e = pt.forces_energy(lmp)
    assert f[0, 0] == pytest.approx(f_stiff(lam), rel=1e-12)
    assert f[1, 0] == pytest.approx(-f_stiff(lam), rel=1e-12)
    assert e == pytest.approx(u_stiff(lam, 5e-6), rel=1e-8)


def test_beta_keyword_changes_alpha(lmp):
    coeff = scenes.wall_coeff(SI, gamma=0.0, k_wc=0.0) + " beta 0.8"
    two_wall_atoms(lmp, r=5e-6, coeff=coeff)
    pt.forces_energy(lmp)
    set_x(lmp, 2, 6e-6)
    f, _ = pt.forces_energy(lmp)
    assert f[0, 0] == pytest.approx(f_stiff(1.2, beta=0.8), rel=1e-12)


def test_contraction_captures_turgid_width_and_pulls(lmp):
    """L'0 is captured at the first step with X/X0 < 1; then F^wc = k_wc (L - L'0 c)."""
    two_wall_atoms(lmp, r=5e-6, coeff=scenes.wall_coeff(SI, gamma=0.0))
    pt.forces_energy(lmp)                       # L0 = 5.0 um, X/X0 = 1: no contraction
    set_x(lmp, 2, 5.2e-6)
    f1, _ = pt.forces_energy(lmp)
    assert f1[0, 0] == pytest.approx(f_stiff(1.04), rel=1e-12)
    lmp.command(f"bond_coeff 1 {scenes.wall_coeff(SI, gamma=0.0, moisture=0.6)}")
    f2, e2 = pt.forces_energy(lmp)              # captures L'0 = 5.2 um
    c = 1 - 0.2 / 0.9 * (1 - 0.6)
    expect = f_stiff(1.04) + K_WC * (5.2e-6 - 5.2e-6 * c)
    assert f2[0, 0] == pytest.approx(expect, rel=1e-12)
    assert e2 == pytest.approx(u_stiff(1.04, 5e-6) + 0.5 * K_WC * (5.2e-6 * (1 - c)) ** 2,
                               rel=1e-8)
    # back at X/X0 = 1 the contraction holds the element at its turgid width: no effect there
    lmp.command(f"bond_coeff 1 {scenes.wall_coeff(SI, gamma=0.0, moisture=1.0)}")
    f3, _ = pt.forces_energy(lmp)
    assert f3[0, 0] == pytest.approx(f_stiff(1.04), rel=1e-12)


@pytest.mark.parametrize("mode", ["bond", "full"])
def test_damping_projection(lmp, mode):
    """v2 = (vx, vy) relative to atom 1: 'bond' damps only vx (along the bond), 'full' both."""
    two_wall_atoms(lmp, r=5e-6, coeff=scenes.wall_coeff(SI, k_wc=0.0),
                   style=f"plantcell/wall damping {mode}")
    lmp.command("velocity all set 0 0 0")
    lmp.command("group two id 2")
    lmp.command("velocity two set 0.3 0.4 0")
    f, _ = pt.forces_energy(lmp)
    assert f[1, 0] == pytest.approx(-GAMMA * 0.3, rel=1e-12)
    assert f[1, 1] == pytest.approx(-GAMMA * 0.4 if mode == "full" else 0.0, abs=1e-20)
    np.testing.assert_allclose(f.sum(axis=0), 0.0, atol=1e-20)


def test_compute_bond_local_gives_every_element_a_force(lmp):
    """One entry per wall element of the hexagon of plantcell.scenes.styles, each stretched."""
    pt.run_commands(lmp, styles.wall_hexagon(gamma=0.0) +
                    "compute bl all bond/local dist engpot force\nrun 0 post no\n")
    arr = lmp.numpy.extract_compute("bl", 2, 2)
    assert arr.shape[0] == 6 and np.all(np.abs(arr[:, 2]) > 0)


def test_reading_data_without_section_keyword_fails_clearly(tmp_path):
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, styles.wall_hexagon())
        lmp.command(f"write_data {tmp_path / 'w.data'}")
    finally:
        lmp.close()
    setup = scenes.header_commands(SI) + "bond_style plantcell/wall\n"
    pt.assert_fails(f"read_data {tmp_path / 'w.data'}", "PLANTCELL_ATOM", setup=setup)


def test_coefficients_changed_after_setup(lmp):
    two_wall_atoms(lmp, r=5e-6)
    pt.forces_energy(lmp)
    set_x(lmp, 2, 5.5e-6)
    f1, _ = pt.forces_energy(lmp)
    lmp.command(f"bond_coeff 1 {2 * G!r} {Z0!r} {T0!r} 0 0")
    f2, _ = pt.forces_energy(lmp)
    np.testing.assert_allclose(f2, 2 * f1, rtol=1e-13)
    pt.run_commands(lmp, f"variable gg equal {3 * G!r}\nfix ad all adapt 1 bond plantcell/wall G 1 v_gg\n")
    f3, _ = pt.forces_energy(lmp)
    np.testing.assert_allclose(f3, 3 * f1, rtol=1e-13)


BAD = [
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6", "expected bond type, G, Z0, T0, gamma, k_wc"),
    ("bond_coeff 1 soft 1e-4 6e-6 5e-6 4e4", "G must be a finite number, got 'soft'"),
    ("bond_coeff 1 -18e6 1e-4 6e-6 5e-6 4e4", "G must be > 0, got -18000000"),
    ("bond_coeff 1 18e6 0 6e-6 5e-6 4e4", "Z0 must be > 0, got 0"),
    ("bond_coeff 1 18e6 1e-4 -6e-6 5e-6 4e4", "T0 must be > 0, got -6e-06"),
    ("bond_coeff 1 18e6 1e-4 6e-6 -1 4e4", "gamma must be >= 0, got -1"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 -4e4", "k_wc must be >= 0, got -40000"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 moisture 0", "moisture X/X0 must be in (0, 1], got 0"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 moisture 1.2", "moisture X/X0 must be in (0, 1], got 1.2"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 beta 1.5", "beta must be in [0, 1], got 1.5"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 a 0.95", "a must not exceed b"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 b 0", "b must be > 0, got 0"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 stiffness 2", "unknown keyword 'stiffness'"),
    ("bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4 beta", "keyword 'beta' needs a value"),
    ("bond_style plantcell/wall damping sideways", "damping must be bond or full, got 'sideways'"),
    ("bond_style plantcell/wall viscous", "unknown keyword 'viscous'"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[c.split(" ", 2)[-1][:40] for c, _ in BAD])
def test_bad_input(command, message):
    lmp_setup = scenes.box_commands(SI, 50e-6) + """
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 5e-6 0 0 units box
mass 1 1e-12
bond_style plantcell/wall
"""
    text = pt.assert_fails(command, message, setup=lmp_setup)
    assert "Bond plantcell/wall:" in text


def test_damping_without_ghost_velocities_fails():
    setup = scenes.box_commands(SI, 50e-6).replace("comm_modify vel yes", "comm_modify") + """
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 5e-6 0 0 units box
mass 1 1e-12
bond_style plantcell/wall
bond_coeff 1 18e6 1e-4 6e-6 5e-6 4e4
create_bonds single/bond 1 1 2
"""
    pt.assert_fails("run 0", "needs 'comm_modify vel yes'", setup=setup)
