"""One small scene per PLANTCELL force style, for the standard checks every style passes
(tests/python/test_style_checks.py): a few particles, every term of the style in play, moving.

Each builder returns LAMMPS input text in units ``u`` (:class:`plantcell.scenes.wall.Units`;
parameters are SI and converted), so the same scene runs in-process, in ``units si`` and
``units micro``, and as a deck under ``mpirun``: random displacements and velocities are drawn
here (numpy, fixed seed) and written as ``set`` commands, never by LAMMPS' own random numbers,
whose sequence depends on the decomposition.

pectin_chain  bond plantcell/pectin: seven atoms, two bond types, one bond across the boundary
wall_hexagon  bond plantcell/wall: six wall particles, stretched, contraction and damping on
bend_ring     angle plantcell/bend: eight wall particles bent off their captured reference
lj_cluster    pair plantcell/lj: nine particles of two types and three cells, every term
(the fluid box of pair plantcell/sph is plantcell.scenes.sph.fluid_box_commands)
"""

import numpy as np

from .wall import (SI, GAMMA, K_B, box_commands, motion_commands, ring_commands, ring_points,
                   settings_commands, state_commands, wall_coeff)

# ------------------------------------------------------------------ bond plantcell/pectin --

# Seven atoms (um) in a periodic 6 um box, two bond types; bond 7-1 crosses the boundary in x,
# so that ghost atoms (and hence newton on/off) matter.
#
#      3 ----- 4          1-2, 2-3, 3-4, 4-5 (type 1);  5-6, 6-7, 7-1 (type 2, 7-1 wraps x)
#     /         \
#    2           5 -- 6 --|-- 7 ...
#    |                    periodic boundary
#    1
CHAIN = [(0.3, 1.0, 3.0), (0.5, 2.1, 3.2), (1.4, 2.9, 2.8), (2.6, 3.1, 3.1), (3.5, 2.2, 2.9),
         (4.6, 2.0, 3.3), (5.6, 1.4, 3.0)]
CHAIN_BONDS = [(1, 1, 2), (1, 2, 3), (1, 3, 4), (1, 4, 5), (2, 5, 6), (2, 6, 7), (2, 7, 1)]
PECTIN_COEFFS = [(2.5, 1.0e-6), (4.0, 1.3e-6)]      # k_pectin (N/m), T_p (m) of types 1, 2


def pectin_settings(u):
    """The chain's neighbour settings (not kept in restart files): a 0.3 um skin."""
    return f"neighbor {u.to(0.3e-6, 'length')!r} bin\n"


def pectin_chain(u=SI, seed=11):
    """The seven-atom chain (3-d, no pair forces) with random velocities (~0.5 m/s)."""
    rng = np.random.default_rng(seed)
    box = u.to(6e-6, "length")
    lines = [f"""
units {u.name}
atom_style bond
boundary p p p
atom_modify map array
region box block 0 {box!r} 0 {box!r} 0 {box!r} units box
create_box 2 box bond/types 2 extra/bond/per/atom 3 extra/special/per/atom 6
"""]
    for k, p in enumerate(CHAIN):
        x, y, z = (u.to(c * 1e-6, "length") for c in p)
        lines.append(f"create_atoms {1 if k < 3 else 2} single {x!r} {y!r} {z!r} units box\n")
    lines.append(f"mass * {u.to(1e-12, 'mass')!r}\n"
                 f"pair_style zero {u.to(2.5e-6, 'length')!r}\npair_coeff * *\n"
                 "bond_style plantcell/pectin\n")
    for btype, (k, tp) in enumerate(PECTIN_COEFFS, start=1):
        lines.append(f"bond_coeff {btype} {u.to(k, 'stiffness')!r} {u.to(tp, 'length')!r}\n")
    lines += [f"create_bonds single/bond {t} {a} {b}\n" for t, a, b in CHAIN_BONDS]
    lines.append(state_commands(u, 1e-6 * np.array(CHAIN), 0.5 * rng.standard_normal((7, 3))))
    lines.append(pectin_settings(u) + f"fix nve all nve\ntimestep {u.to(2e-9, 'time')!r}\n")
    return "".join(lines)


# --------------------------------------------------- wall particles on a captured ring -----

M_PARTICLE = 1.84e-12      # kg, a wall particle of the small scenes


def _captured_ring(u, n, radius, half_width, periodic, styles, moved, speeds, after="",
                   **ring):
    """A ring of ``n`` wall particles whose rest state (L0, phi0) ``run 0`` captures on the
    regular polygon; then moved to ``moved`` (SI) with velocities ``speeds``, ``after`` issued
    and integrated with nve in the plane (dt 2 ns)."""
    return (box_commands(u, half_width, periodic=periodic) + ring_commands(u, n, radius, **ring)
            + f"mass 1 {u.to(M_PARTICLE, 'mass')!r}\n" + styles + "run 0 post no\n"
            + state_commands(u, moved, speeds) + after + motion_commands(u, 2e-9))


def wall_hexagon(u=SI, periodic=False, gamma=GAMMA, moisture=0.7, seed=1):
    """Six wall particles on a slightly irregular hexagon (radius 8 um), contraction active.

        o---o        L0 captured at the first run; the ring is then stretched by 3 %, jittered
       /     \\       and X/X0 set to ``moisture``, so L'0 is captured in the stretched state
      o       o      and the contraction pulls the ring back in. ``gamma`` 0: no dashpot (only
       \\     /       conservative terms). Periodic: a 24 um box the ring nearly fills.
        o---o
    """
    rng = np.random.default_rng(seed)
    moved = 1.03 * np.array(ring_points(6, 8e-6)) + 0.2e-6 * rng.standard_normal((6, 2))
    speeds = 0.05 * rng.standard_normal((6, 2))
    styles = f"bond_style plantcell/wall\nbond_coeff 1 {wall_coeff(u, gamma=gamma)}\n"
    after = f"bond_coeff 1 {wall_coeff(u, gamma=gamma, moisture=moisture)}\n"
    return _captured_ring(u, 6, 8e-6, 12e-6 if periodic else 50e-6, periodic, styles, moved,
                          speeds, after)


def bend_ring(u=SI, periodic=False, seed=3):
    """An 8-particle wall ring (radius 10 um), angles only: reference captured on the regular
    octagon, then every particle displaced at random by up to 0.5 um and given a random
    velocity. Periodic: a 32 um box."""
    rng = np.random.default_rng(seed)
    moved = np.array(ring_points(8, 10e-6)) + 0.5e-6 * rng.uniform(-1, 1, (8, 2))
    speeds = 0.01 * rng.standard_normal((8, 2))
    styles = f"angle_style plantcell/bend\nangle_coeff 1 {u.to(K_B, 'force_length')!r}\n"
    return _captured_ring(u, 8, 10e-6, 16e-6 if periodic else 50e-6, periodic, styles, moved,
                          speeds, bonds=False, angles=True)


# ------------------------------------------------------------------- pair plantcell/lj -----

LJ_F0, LJ_R0, LJ_RC = 7e-10, 5e-6, 8e-6     # N m, m, m: f0 (calibrated wall-wall), r0, rc


def lj_cluster(u=SI, periodic=False, seed=7):
    """Nine particles of two types and three cells in a jittered 3 x 3 arrangement (4.4 um
    apart), moving; every term in play (wall-wall same/other, wall-fluid repulsive +
    attractive). Periodic: an 18 um box."""
    rng = np.random.default_rng(seed)
    lines = [box_commands(u, 9e-6 if periodic else 50e-6, ntypes=2, periodic=periodic)]
    k = 1
    for i in range(3):
        for j in range(3):
            x = u.to(-4.4e-6 + 4.4e-6 * i + 0.4e-6 * rng.standard_normal(), "length")
            y = u.to(-4.4e-6 + 4.4e-6 * j + 0.4e-6 * rng.standard_normal(), "length")
            lines.append(f"create_atoms {1 + (k % 2)} single {x!r} {y!r} 0 units box\n"
                         f"set atom {k} mol {1 + (k % 3)}\n")
            k += 1
    f0 = u.to(LJ_F0, "force_length")
    r0, rc = u.to(LJ_R0, "length"), u.to(LJ_RC, "length")
    lines.append(f"""
mass * {u.to(1e-12, 'mass')!r}
pair_style plantcell/lj
pair_coeff 1 1 repulsive {f0 / 10!r} {r0!r} cells same repulsive {f0!r} {0.8 * r0!r} cells other
pair_coeff 1 2 repulsive {f0!r} {r0!r} cells same attractive {2 * f0!r} {r0!r} {rc!r} cells same
pair_coeff 2 2 none
velocity all set {u.to(0.05, 'velocity')!r} {u.to(-0.03, 'velocity')!r} 0
""" + motion_commands(u, 1e-10))
    return "".join(lines)


def wall_rerun():
    """What a restarted wall scene (hexagon, bend ring, LJ cluster) re-issues in SI: neighbour
    and communication settings and the integrators (restart files keep neither)."""
    return settings_commands(SI) + motion_commands()
