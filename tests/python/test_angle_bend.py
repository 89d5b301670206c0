"""angle_style plantcell/bend: wall bending stiffness, eqn (7), from U = -2 k_b ln cos(dphi/2).

phi is the signed external (turning) angle of the wall at the centre atom, in the x-y plane;
dphi = phi - phi0. The end particles feel k_b tan(dphi/2) / L perpendicular to their element,
the centre particle the balancing force.

Hand-computed forces and energies, the reference capture and bad input; the standard checks
run on plantcell.scenes.styles.bend_ring in test_style_checks.py.
"""

import math

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI, K_B as KB
L = 5e-6        # m


def three_atoms(lmp, u=SI, phi=math.radians(20), kb=KB, ref="straight", l1=L, l2=L):
    """Wall corner:   1 o------o 2        atom 3 at angle phi from the +x axis, seen from 2
                                 \\ phi
                                  o 3
    """
    x3 = (l2 * math.cos(phi), l2 * math.sin(phi))
    ref_arg = "" if ref is None else f" reference {ref}"
    pt.run_commands(lmp, scenes.box_commands(u, 50e-6) + f"""
create_atoms 1 single {u.to(-l1, 'length')!r} 0 0 units box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {u.to(x3[0], 'length')!r} {u.to(x3[1], 'length')!r} 0 units box
set atom 1*3 mol 1
mass 1 {u.to(1.84e-12, 'mass')!r}
angle_style plantcell/bend
angle_coeff 1 {u.to(kb, 'force_length')!r}{ref_arg}
create_bonds single/angle 1 1 2 3
""")


def expected(phi, phi0=0.0, kb=KB, l1=L, l2=L):
    """Forces on atoms 1, 2, 3 and the energy, by hand."""
    d = phi - phi0
    g = kb * math.tan(d / 2)
    # dphi/dx1 = (-a_y, a_x)/|a|^2 with a = x2 - x1 = (l1, 0); dphi/dx3 = (-b_y, b_x)/|b|^2
    b = (l2 * math.cos(phi), l2 * math.sin(phi))
    f1 = np.array([0.0, -g / l1])
    f3 = -g * np.array([-b[1], b[0]]) / l2 ** 2
    return f1, -(f1 + f3), f3, -2 * kb * math.log(math.cos(d / 2))


@pytest.mark.parametrize("phi_deg", [20.0, -35.0, 90.0])
def test_hand_computed_straight_reference(lmp, phi_deg):
    phi = math.radians(phi_deg)
    three_atoms(lmp, phi=phi)
    f, e = pt.forces_energy(lmp)
    f1, f2, f3, ee = expected(phi)
    assert e == pytest.approx(ee, rel=1e-12)
    np.testing.assert_allclose(f[0, :2], f1, rtol=1e-12, atol=1e-20)
    np.testing.assert_allclose(f[1, :2], f2, rtol=1e-12, atol=1e-20)
    np.testing.assert_allclose(f[2, :2], f3, rtol=1e-12, atol=1e-20)
    # eqn (7): magnitude on an end particle is k_b tan(dphi/2) / L
    assert np.linalg.norm(f[2, :2]) == pytest.approx(KB * math.tan(abs(phi) / 2) / L, rel=1e-12)


def test_unequal_elements_and_fixed_reference(lmp):
    phi, phi0 = math.radians(30), math.radians(10)
    three_atoms(lmp, phi=phi, ref="10", l1=4e-6, l2=7e-6)
    f, e = pt.forces_energy(lmp)
    f1, f2, f3, ee = expected(phi, phi0, l1=4e-6, l2=7e-6)
    assert e == pytest.approx(ee, rel=1e-12)
    np.testing.assert_allclose(f[:, :2], np.array([f1, f2, f3]), rtol=1e-12, atol=1e-20)


def test_sign_matters_convex_vs_concave(lmp):
    """A reference of +20 deg and a wall bent to -20 deg (a wrinkle) is strained by 40 deg."""
    three_atoms(lmp, phi=math.radians(-20), ref="20")
    _, e = pt.forces_energy(lmp)
    assert e == pytest.approx(expected(math.radians(-20), math.radians(20))[3], rel=1e-12)
    assert e > 0


def test_capture_skips_settling_with_kb_zero(lmp):
    """k_b = 0 (settling): nothing captured; k_b > 0 later captures the shape of that step."""
    three_atoms(lmp, phi=math.radians(25), kb=0.0, ref=None)
    f, e = pt.forces_energy(lmp)
    assert np.all(f == 0.0) and e == 0.0
    x = lmp.numpy.extract_atom("x")
    ids = np.array(lmp.numpy.extract_atom("id"))[:3]
    i3 = int(np.nonzero(ids == 3)[0][0])
    x[i3, :2] = [L * math.cos(math.radians(15)), L * math.sin(math.radians(15))]
    lmp.command(f"angle_coeff 1 {KB!r}")            # bending on: captures phi0 = 15 deg
    f, e = pt.forces_energy(lmp)
    # zero to round-off: the reference is kept as (sin, cos) of phi0/2 (one rounding)
    assert np.abs(f).max() < 1e-14 * KB / L and abs(e) < 1e-26 * KB
    x = lmp.numpy.extract_atom("x")
    x[i3, :2] = [L * math.cos(math.radians(40)), L * math.sin(math.radians(40))]
    f, e = pt.forces_energy(lmp)
    assert e == pytest.approx(expected(math.radians(40), math.radians(15))[3], rel=1e-12)
    # switching off and on again keeps the captured reference
    lmp.command("angle_coeff 1 0.0")
    assert pt.forces_energy(lmp)[1] == 0.0
    lmp.command(f"angle_coeff 1 {KB!r}")
    assert pt.forces_energy(lmp)[1] == pytest.approx(e, rel=1e-12)


def test_folded_wall_stops_with_message(lmp):
    three_atoms(lmp, phi=math.radians(179.9), ref="straight")
    with pytest.raises(Exception, match="wall folded at atom 2"):
        lmp.command("run 0 post no")


def bend_ring(lmp, n, radius, mass, kb):
    """A ring of n wall particles with bending only (bond_style zero), reference captured."""
    pt.run_commands(lmp, scenes.box_commands(SI, 2 * radius, ntypes=2)
                    + scenes.ring_commands(SI, n, radius, angles=True) + f"""
mass * {mass!r}
bond_style zero
bond_coeff 1
angle_style plantcell/bend
angle_coeff 1 {kb!r}
fix fluid all plantcell/fluid wall 1 fluid 2 height 1e-4 dt auto 1.0
fix nve all nve
fix 2d all enforce2d
run 0 post no
""")


def zigzag_growth(n, radius, mass, kb, dt, steps=400, amplitude=1e-5):
    """Largest radial deviation over `steps` of velocity Verlet at `dt` (or until it passes
    1000), per initial one, from the zig-zag mode (-1)^k of the ring's radius (an amplitude
    small enough for the linear mode: without stretching springs a larger one drifts)."""
    lmp = pt.new_lammps()
    try:
        bend_ring(lmp, n, radius, mass, kb)
        pt.run_commands(lmp, f"unfix fluid\ntimestep {dt!r}\n")
        delta = amplitude * 2 * radius * math.sin(math.pi / n)
        for k, (x, y) in enumerate(scenes.ring_points(n, radius)):
            r = 1 + (-1) ** k * delta / radius
            lmp.command(f"set atom {k + 1} x {x * r!r} y {y * r!r}")
        worst = 0.0
        for _ in range(steps // 5):
            lmp.command("run 5 post no")
            x = lmp.numpy.extract_atom("x")[:n, :2]
            worst = max(worst, float(np.max(np.abs(np.hypot(x[:, 0], x[:, 1]) - radius))) / delta)
            if worst > 1e3:
                break
        return worst
    finally:
        lmp.close()


def test_bending_time_step_bound_is_where_verlet_fails():
    """The bending bound of 'dt auto' (the wall's, with no stretching: bond_style zero) is
    sqrt(m L^2 / (2 k_b)), by hand from the zig-zag mode across the wall (dphi = 4 delta / L,
    U ~ k_b dphi^2 / 4: omega^2 = 8 k_b / (m L^2), Verlet stable for dt < 2 / omega); and it is
    where the integrator fails: the zig-zag stays at its amplitude at 0.9 x it and grows at 1.1 x."""
    n, radius, mass, kb = 48, 60e-6, 1e-12, 1e-12
    length = 2 * radius * math.sin(math.pi / n)
    bound = math.sqrt(mass * length ** 2 / (2 * kb))
    lmp = pt.new_lammps()
    try:
        bend_ring(lmp, n, radius, mass, kb)
        assert lmp.extract_global("dt") == pytest.approx(bound, rel=1e-9)
    finally:
        lmp.close()
    assert zigzag_growth(n, radius, mass, kb, 0.9 * bound) < 1.5
    assert zigzag_growth(n, radius, mass, kb, 1.1 * bound) > 1e3


BAD = [
    ("angle_coeff 1", "expected angle type, k_b"),
    ("angle_coeff 1 1e-12 reference", "expected angle type, k_b"),
    ("angle_coeff 1 bendy", "k_b must be a finite number, got 'bendy'"),
    ("angle_coeff 1 -1e-12", "k_b must be >= 0, got -1e-12"),
    ("angle_coeff 1 1e-12 ref straight", "unknown keyword 'ref'"),
    ("angle_coeff 1 1e-12 reference curved", "reference must be a finite number, got 'curved'"),
    ("angle_coeff 1 1e-12 reference 180", "must be in (-180, 180) degrees, got 180"),
    ("angle_style plantcell/bend soft", "takes no arguments, got 'soft'"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[c.split(" ", 1)[1] for c, _ in BAD])
def test_bad_input(command, message):
    setup = scenes.box_commands(SI, 50e-6) + "angle_style plantcell/bend\n"
    assert "Angle plantcell/bend:" in pt.assert_fails(command, message, setup=setup)


def test_three_dimensional_scene_fails():
    setup = """
units si
atom_style angle
region box block -1e-5 1e-5 -1e-5 1e-5 -1e-5 1e-5 units box
create_box 1 box angle/types 1 extra/angle/per/atom 1
create_atoms 1 single 0 0 0 units box
mass 1 1e-12
angle_style plantcell/bend
angle_coeff 1 1e-12
"""
    pt.assert_fails("run 0", "needs 'dimension 2'", setup=setup)
