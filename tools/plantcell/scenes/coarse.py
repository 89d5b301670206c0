"""A coarse cell (fix plantcell/coarse: its fluid one mass per cell, no fluid particles) on a
regular ring of Table 1 wall particles, and the closed forms it must reach.

Closed form (hand calculation for a regular n-gon of circumradius R = lambda r0): each wall
element of length L carries P Z L along its normal, half to each end, so a corner gets
P Z L cos(pi/n) radially; two tensions F^e(lambda) pull it in by 2 F^e sin(pi/n), and
L = 2 R sin(pi/n): F^e(lambda) = P Z R cos(pi/n), with Z = alpha(lambda) lambda Z0 (eqn 18),
A = lambda^2 A0 and P of eqn (14) at rho = m / (A Z).
"""

import math

from . import wall as w

RHO0, K_EOS, P_T, L_P = 1000.0, 20e6, 200e3, 2.5e-6      # Table 1 (SI)
R0 = 75e-6                                               # ring radius (m)


def area0(n, r0=R0):
    """Area of the regular n-gon of circumradius r0."""
    return 0.5 * n * r0 * r0 * math.sin(2.0 * math.pi / n)


def eos(rho, turgor=P_T):
    """Eqn (14)."""
    return turgor + K_EOS * ((rho / RHO0) ** 7 - 1.0)


def closed_form(n, mass=None, pressure=None, r0=R0):
    """The steady ring: (area, pressure, fluid mass). Either the fluid ``mass`` is fixed (no
    osmosis; default: the ring's fluid at rho0, rho0 A0 Z0) or the ``pressure`` is (osmosis
    brings it to -Pi = P_T)."""
    if mass is None and pressure is None:
        mass = RHO0 * area0(n, r0) * w.Z0

    def height(lam):
        return w.alpha(lam) * lam * w.Z0

    def load(lam):
        if pressure is not None:
            return pressure
        return eos(mass / (lam * lam * area0(n, r0) * height(lam)))

    def residual(lam):
        return w.wall_force(lam) - load(lam) * height(lam) * lam * r0 * math.cos(math.pi / n)

    lam = w.bisect(residual, 1.0, 1.5)
    area = lam * lam * area0(n, r0)
    p = load(lam)
    m = mass if mass is not None else RHO0 * area * height(lam) * (1.0 + (p - P_T) / K_EOS) ** (1 / 7)
    return area, p, m


def ring(n, osmosis=False, eos_keyword=True, u=w.SI):
    """Input text: a ring of n wall particles (type 1; type 2 is the fluid type, no atoms) with
    bond plantcell/wall, fix plantcell/fluid ``fluid`` and fix plantcell/coarse ``coarse``
    (optionally fix plantcell/osmosis); variables A, Z, m, P of cell 1. SI units."""
    coarse = f" eos {RHO0!r} {K_EOS!r}" if eos_keyword else ""
    text = w.header_commands(u) + """
region box block -150e-6 150e-6 -150e-6 150e-6 -1e-6 1e-6 units box
create_box 2 box bond/types 1 extra/bond/per/atom 3 angle/types 1 extra/angle/per/atom 3 extra/special/per/atom 8
""" + w.settings_commands(u) + w.ring_commands(u, n, R0) + f"""
mass 1 {w.M_WALL / n!r}
mass 2 1.0
bond_style plantcell/wall
bond_coeff 1 {w.wall_coeff(u)}
fix fluid all plantcell/fluid fluid 2 wall 1 turgor {P_T!r} height {w.Z0!r}
fix coarse all plantcell/coarse{coarse}
"""
    if osmosis:
        text += f"fix osm all plantcell/osmosis permeability {L_P!r}\n"
    return text + """
variable A equal f_fluid[1][1]
variable Z equal f_fluid[1][4]
variable m equal f_coarse[1][1]
variable P equal f_coarse[1][2]
thermo_style custom step pe f_coarse v_A v_m v_P
"""


def dynamics(dt=2e-9):
    """Velocity Verlet with a light drag on the wall (reaches the steady ring sooner)."""
    return w.motion_commands(w.SI, dt) + "fix damp all viscous 2e-5\n"


def run_to_steady(lmp, block=5000, tol=1e-10, max_blocks=40):
    """Run blocks of ``block`` steps until A and m change by less than ``tol`` (relative) over
    a block; returns the steps taken (raises if not steady within max_blocks)."""
    last = None
    for k in range(1, max_blocks + 1):
        lmp.command(f"run {block} post no")
        now = (lmp.extract_variable("A"), lmp.extract_variable("m"))
        if last and all(abs(a - b) <= tol * abs(b) for a, b in zip(now, last)):
            return k * block
        last = now
    raise AssertionError(f"not steady after {max_blocks * block} steps: A, m = {now}")
