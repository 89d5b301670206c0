"""bond_style plantcell/wall: neo-Hookean wall element (2)-(3), dashpot (4), contraction (8).

    F^e  = G Z0 T0 (lambda - 1/(alpha^2 lambda^5)),  lambda = L / L0
    alpha = sqrt((beta + sqrt(beta^2 - 4 (beta - 1) / lambda^6)) / 2)
    F^wc = k_wc (L - L'0 [1 - (a/b)(1 - X/X0)])   (once L'0 is captured)
    F^d  = -gamma (v_kj . e) e  (default "damping bond"), or -gamma v_kj ("damping full")
"""

import math
import re

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI, MICRO, G, Z0, T0, GAMMA, K_WC

GZT = G * Z0 * T0


def alpha(lam, beta=0.5):
    return math.sqrt(0.5 * (beta + math.sqrt(beta * beta - 4.0 * (beta - 1.0) / lam ** 6)))


def f_stiff(lam, beta=0.5):
    return GZT * (lam - 1.0 / (alpha(lam, beta) ** 2 * lam ** 5))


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
    assert alpha(1.0) == pytest.approx(1.0, abs=1e-15)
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


HEX = """
mass 1 {m!r}
bond_style plantcell/wall
bond_coeff 1 {coeff}
"""


def hexagon(lmp, u=SI, moisture=0.7, gamma=GAMMA, seed=1, periodic=False, steps_fresh=0):
    """Six wall particles on a slightly irregular hexagon (radius 8 um), contraction active.

        o---o        L0 captured at the first run; the ring is then stretched by 3 % and
       /     \\       X/X0 set to `moisture`, so L'0 is captured in the stretched state and
      o       o      the contraction pulls the ring back in.
       \\     /
        o---o
    """
    rng = np.random.default_rng(seed)
    pt.run_commands(lmp, scenes.box_commands(u, 12e-6 if periodic else 50e-6, periodic=periodic))
    pt.run_commands(lmp, scenes.ring_commands(u, 6, 8e-6))
    pt.run_commands(lmp, HEX.format(m=u.to(1.84e-12, "mass"),
                                    coeff=scenes.wall_coeff(u, gamma=gamma)))
    lmp.command("run 0 post no")
    x = lmp.numpy.extract_atom("x")
    n = lmp.extract_global("nlocal")
    x[:n, :2] *= 1.03
    x[:n, :2] += u.to(0.2e-6, "length") * rng.standard_normal((n, 2))
    lmp.command(f"bond_coeff 1 {scenes.wall_coeff(u, gamma=gamma, moisture=moisture)}")
    v = lmp.numpy.extract_atom("v")
    v[:n, :2] = u.to(0.05, "velocity") * rng.standard_normal((n, 2))
    pt.run_commands(lmp, f"fix nve all nve\nfix 2d all enforce2d\ntimestep {u.to(2e-9, 'time')!r}\n")


def test_central_difference_all_conservative_terms(lmp):
    hexagon(lmp, gamma=0.0)
    f, _ = pt.forces_energy(lmp)
    fd = pt.central_difference(lmp, 1e-11, dims=(0, 1))
    np.testing.assert_allclose(fd, f, rtol=0, atol=1e-6 * np.abs(f).max())


def test_newtons_third_law_with_damping(lmp):
    hexagon(lmp)
    f, _ = pt.forces_energy(lmp)
    assert np.abs(f.sum(axis=0)).max() < 1e-12 * np.abs(f).max()


def test_single_equals_compute(lmp):
    hexagon(lmp, gamma=0.0)
    f, e = pt.forces_energy(lmp)
    pt.run_commands(lmp, "compute bl all bond/local dist engpot force\nrun 0 post no\n")
    assert pt.local_sum(lmp, "bl", column=1) == pytest.approx(e, rel=1e-12)
    arr = lmp.numpy.extract_compute("bl", 2, 2)
    assert arr.shape[0] == 6 and np.all(np.abs(arr[:, 2]) > 0)


def test_newton_on_off_identical():
    (f1, e1, x1), (f2, e2, x2) = pt.run_both_newton(lambda l: hexagon(l, periodic=True), steps=200)
    np.testing.assert_allclose(x1, x2, rtol=0, atol=1e-18)
    np.testing.assert_allclose(f1, f2, rtol=1e-10, atol=1e-12 * np.abs(f1).max())
    assert e1 == pytest.approx(e2, rel=1e-12)


def test_restart_roundtrip_keeps_rest_and_turgid_widths(tmp_path):
    ref, got = pt.restart_roundtrip(lambda l: hexagon(l, periodic=True), tmp_path, steps=100,
                                    after_read=scenes.settings_commands(SI) + "fix nve all nve\nfix 2d all enforce2d\n")
    np.testing.assert_allclose(got[0], ref[0], rtol=0, atol=1e-20)
    np.testing.assert_allclose(got[1], ref[1], rtol=1e-12, atol=1e-14)
    assert got[2] == pytest.approx(ref[2], rel=1e-12)


def test_write_data_roundtrip_keeps_rest_and_turgid_widths(tmp_path):
    """The per-bond state travels in the data file's PLANTCELL_ATOM section (its pcwall columns).

    LAMMPS 29Sep2021 writes property/atom values with %g (6 digits); later versions write them
    exactly. Forces agree to that precision, energies likewise.
    """
    before = scenes.header_commands(SI) + "bond_style plantcell/wall\n"
    ref, got = pt.data_roundtrip(hexagon, tmp_path, before + "comm_modify vel yes\n",
                                 read_args="fix PLANTCELL_ATOM NULL PLANTCELL_ATOM")
    text = (tmp_path / "roundtrip.data").read_text()
    assert "PLANTCELL_ATOM" in text and "d_pcwall_L0" in text
    version = pt.lammps_version()
    tol = 1e-12 if version >= 20230208 else 2e-5
    np.testing.assert_allclose(got[0], ref[0], rtol=0, atol=tol * np.abs(ref[0]).max())
    assert got[1] == pytest.approx(ref[1], rel=max(tol, 1e-12) * 10)


def test_reading_data_without_section_keyword_fails_clearly(tmp_path):
    lmp = pt.new_lammps()
    try:
        hexagon(lmp)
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


@pytest.mark.mpi
def test_one_vs_two_ranks(tmp_path):
    # the hexagon scene as a deck: random displacements by displace_atoms instead of numpy
    text = scenes.box_commands(SI, 12e-6, periodic=True) + scenes.ring_commands(SI, 6, 8e-6)
    text += HEX.format(m=1.84e-12, coeff=scenes.wall_coeff(SI))
    text += """
run 0 post no
variable xs atom 1.03*x
variable ys atom 1.03*y
set group all x v_xs y v_ys
displace_atoms all random 0.2e-6 0.2e-6 0 4929 units box
""" + f"bond_coeff 1 {scenes.wall_coeff(SI, moisture=0.7)}\n" + """
velocity all create 1e12 4711 loop geom
fix nve all nve
fix 2d all enforce2d
timestep 2e-9
run 300
write_dump all custom final.dump id x y z fx fy fz modify sort id format float %.17g
"""
    _, one = pt.run_deck_mpi(text, tmp_path / "np1", 1)
    _, two = pt.run_deck_mpi(text, tmp_path / "np2", 2)
    pt.assert_decomposed(tmp_path / "np2")
    pt.assert_same_run(one, two)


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
