"""Small wall scenes shared by the wall, bend and contact tests and the contact benchmark
(pure functions + LAMMPS text; no LAMMPS needed to import).

Units: every builder takes a :class:`Units` so the same scene runs in ``units si`` and
``units micro``; parameters are given in SI and converted.
"""

import math
from dataclasses import dataclass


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
        }
        return value / factors[kind]


SI = Units("si", 1.0, 1.0, 1.0)
MICRO = Units("micro", 1e-6, 1e-15, 1e-6)

# Table 1 wall values (SI)
G, Z0, T0 = 18e6, 100e-6, 6e-6
GAMMA, K_WC = 5e-6, 4e4
D0 = 150e-6
M_WALL = 1.77e-10


def wall_coeff(u, gamma=GAMMA, k_wc=K_WC, moisture=None):
    """bond_coeff arguments (after the type) for the Table 1 wall in units ``u``."""
    text = (f"{u.to(G, 'pressure')!r} {u.to(Z0, 'length')!r} {u.to(T0, 'length')!r} "
            f"{u.to(gamma, 'damping')!r} {u.to(k_wc, 'stiffness')!r}")
    if moisture is not None:
        text += f" moisture {moisture!r}"
    return text


def ring_commands(u, n, radius, mol=1, first_id=1, centre=(0.0, 0.0), bonds=True, angles=False):
    """Commands creating a closed counter-clockwise ring of ``n`` wall particles (type 1).

    Atom k sits at angle 2 pi k / n; bond type 1 joins k -> k+1, angle type 1 is (k-1, k, k+1).
    ``radius`` and ``centre`` are in SI metres.
    """
    lines = []
    for k in range(n):
        phi = 2.0 * math.pi * k / n
        x = u.to(centre[0] + radius * math.cos(phi), "length")
        y = u.to(centre[1] + radius * math.sin(phi), "length")
        lines.append(f"create_atoms 1 single {x!r} {y!r} 0.0 units box")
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
