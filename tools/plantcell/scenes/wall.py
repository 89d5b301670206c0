"""Small wall scenes shared by the wall, bend and contact tests and the contact benchmark
(pure functions + LAMMPS text; no LAMMPS needed to import): units, the Table 1 wall, rings of
wall particles, boxes, setting positions and velocities, and the pressurized ring.

Units: every builder takes a :class:`Units` so the same scene runs in ``units si`` and
``units micro``; parameters are given in SI and converted.
"""

import math
from dataclasses import dataclass

from ..predict import alpha  # noqa: F401  eqn (3), once in Python (plantcell.predict)


@dataclass(frozen=True)
class Units:
    """Conversion factors from SI to a LAMMPS unit system (value_lammps = value_si / factor)."""

    name: str
    length: float
    mass: float
    time: float

    @property
    def force(self):
        return self.mass * self.length / self.time ** 2

    @property
    def energy(self):
        return self.force * self.length

    @property
    def pressure(self):
        return self.force / self.length ** 2

    def to(self, value, kind):
        """Convert an SI value of the given kind ('length', 'force', 'stiffness', ...)."""
        factors = {
            "length": self.length, "mass": self.mass, "time": self.time,
            "force": self.force, "energy": self.energy, "pressure": self.pressure,
            "stiffness": self.force / self.length,          # N/m
            "damping": self.force * self.time / self.length,  # N s/m
            "force_length": self.force * self.length,        # N m (LJ f0, k_b)
            "velocity": self.length / self.time,
            "density": self.mass / self.length ** 3,         # kg/m^3
            "viscosity": self.pressure * self.time,          # Pa s
        }
        return value / factors[kind]


SI = Units("si", 1.0, 1.0, 1.0)
MICRO = Units("micro", 1e-6, 1e-15, 1e-6)

# Table 1 wall values (SI)
G, Z0, T0 = 18e6, 100e-6, 6e-6
GAMMA, K_WC = 5e-6, 4e4
D0 = 150e-6
M_WALL = 1.77e-10
K_B = 1e-12          # N m, bending stiffness


def wall_force(lam, beta=0.5, g=G, z0=Z0, t0=T0):
    """Neo-Hookean tension F^e of a wall element at stretch lambda, eqn (2), in N."""
    return g * z0 * t0 * (lam - 1.0 / (alpha(lam, beta) ** 2 * lam ** 5))


def bisect(fun, lo, hi):
    """Root of a function that changes sign once on [lo, hi], by 200 bisections."""
    flo = fun(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        fmid = fun(mid)
        if (fmid > 0) == (flo > 0):
            lo, flo = mid, fmid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def wall_coeff(u, gamma=GAMMA, k_wc=K_WC, moisture=None):
    """bond_coeff arguments (after the type) for the Table 1 wall in units ``u``."""
    text = (f"{u.to(G, 'pressure')!r} {u.to(Z0, 'length')!r} {u.to(T0, 'length')!r} "
            f"{u.to(gamma, 'damping')!r} {u.to(k_wc, 'stiffness')!r}")
    if moisture is not None:
        text += f" moisture {moisture!r}"
    return text


def ring_points(n, radius, centre=(0.0, 0.0)):
    """The ``n`` corners (SI metres) of a regular polygon, counter-clockwise from angle 0."""
    return [(centre[0] + radius * math.cos(2.0 * math.pi * k / n),
             centre[1] + radius * math.sin(2.0 * math.pi * k / n)) for k in range(n)]


def ring_commands(u, n, radius, mol=1, first_id=1, centre=(0.0, 0.0), bonds=True, angles=False):
    """Commands creating a closed counter-clockwise ring of ``n`` wall particles (type 1).

    Atom k sits at angle 2 pi k / n; bond type 1 joins k -> k+1, angle type 1 is (k-1, k, k+1).
    ``radius`` and ``centre`` are in SI metres.
    """
    lines = []
    for x, y in ring_points(n, radius, centre):
        lines.append(f"create_atoms 1 single {u.to(x, 'length')!r} {u.to(y, 'length')!r} 0.0 units box")
    ids = [first_id + k for k in range(n)]
    lines.append(f"set atom {ids[0]}*{ids[-1]} mol {mol}")
    if bonds:
        for k in range(n):
            lines.append(f"create_bonds single/bond 1 {ids[k]} {ids[(k + 1) % n]} special no")
    if angles:
        for k in range(n):
            lines.append(f"create_bonds single/angle 1 {ids[k - 1]} {ids[k]} {ids[(k + 1) % n]} "
                         "special no")
    if bonds or angles:
        lines.append("special_bonds lj 0.0 1.0 1.0")
    return "\n".join(lines) + "\n"


def header_commands(u, periodic=False):
    """units, dimension 2, atom_style angle, boundary: what read_data or create_box needs first."""
    bnd = "p p p" if periodic else "f f p"
    return f"""
units {u.name}
dimension 2
atom_style angle
boundary {bnd}
atom_modify map array
"""


def settings_commands(u):
    """Neighbour skin and communication for wall scenes (neither is kept in restart files)."""
    return f"""
neighbor {u.to(2e-6, 'length')!r} bin
comm_modify vel yes cutoff {u.to(14e-6, 'length')!r}
"""


def box_commands(u, half_width, ntypes=1, bond_types=1, angle_types=1, periodic=False):
    """Header, a box of +-half_width (SI metres) in x and y, and the settings."""
    h = u.to(half_width, "length")
    dz = u.to(1e-6, "length")
    return header_commands(u, periodic) + f"""
region box block {-h!r} {h!r} {-h!r} {h!r} {-dz!r} {dz!r} units box
create_box {ntypes} box bond/types {bond_types} extra/bond/per/atom 3 angle/types {angle_types} extra/angle/per/atom 3 extra/special/per/atom 8
""" + settings_commands(u)


def state_commands(u, positions, velocities=None, first_id=1):
    """``set`` commands moving atoms first_id, first_id + 1, ... to ``positions`` (SI metres,
    2 or 3 columns) and giving them ``velocities`` (SI m/s); the same on any number of ranks."""
    names = ("x", "y", "z")
    lines = []
    for k, p in enumerate(positions):
        values = " ".join(f"{names[d]} {u.to(float(c), 'length')!r}" for d, c in enumerate(p))
        if velocities is not None:
            values += " " + " ".join(f"v{names[d]} {u.to(float(c), 'velocity')!r}"
                                     for d, c in enumerate(velocities[k]))
        lines.append(f"set atom {first_id + k} {values}")
    return "\n".join(lines) + "\n"


def motion_commands(u=None, dt=None):
    """Velocity Verlet in the plane, with the time step (SI seconds) when given; restart files
    keep the time step but no fixes, so this is also what a restarted wall scene re-issues."""
    text = "fix nve all nve\nfix 2d all enforce2d\n"
    return text + (f"timestep {u.to(dt, 'time')!r}\n" if dt is not None else "")


LOADED_RING = """
mass 1 {m!r}
bond_style plantcell/wall
bond_coeff 1 {coeff}
variable P equal {p!r}
variable c equal v_P*{z0!r}*sin(2*PI/{n})
variable fx atom v_c*(x-xcm(all,x))
variable fy atom v_c*(y-xcm(all,y))
variable rr atom sqrt((x-xcm(all,x))^2+(y-xcm(all,y))^2)
compute rr all reduce ave v_rr
fix load all addforce v_fx v_fy 0.0
fix damp all viscous {visc!r}
thermo 5000
thermo_style custom step pe c_rr
"""


def loaded_ring(u, pressure, n=96, radius=75e-6, half_width=120e-6):
    """A ring of ``n`` Table 1 wall particles (radius in SI metres, total mass M_WALL) under a
    uniform internal pressure (SI Pa), applied as a radial load P Z0 sin(2 pi/n) (x - x_cm) per
    particle by fix addforce (variable P, in units u), damped; compute rr: the mean radius."""
    return box_commands(u, half_width) + ring_commands(u, n, radius) + LOADED_RING.format(
        m=u.to(M_WALL / n, "mass"), coeff=wall_coeff(u), p=u.to(pressure, "pressure"),
        z0=u.to(Z0, "length"), n=n, visc=u.to(2e-5, "damping")) + motion_commands(u, 2e-9)
