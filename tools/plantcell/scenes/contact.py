"""Cell-cell contact: two turgid 96-particle rings (R0 = 75 um, Table 1 wall, 200 kPa as a
radial load) T_p apart, pressed together by a body force on every particle. Shared by
tests/python/test_wall_mechanics.py and bench/contact_calibration.py."""

import math

import numpy as np

from .. import testing as pt
from . import wall as scenes
from .wall import SI, Z0, M_WALL

N = 96
R0 = 75e-6


def inside(points, polygon):
    """Even-odd rule: which of ``points`` (M, 2) lie inside the closed ``polygon`` (N, 2)."""
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    x1, y1 = polygon[:, 0][None, :], polygon[:, 1][None, :]
    x2, y2 = np.roll(polygon[:, 0], -1)[None, :], np.roll(polygon[:, 1], -1)[None, :]
    crosses = ((y1 > y) != (y2 > y)) & (x < x1 + (y - y1) * (x2 - x1) / (y2 - y1 + 1e-300))
    return crosses.sum(axis=1) % 2 == 1


T_P = 8e-6
F0_RW = 7e-10       # N m, wall-wall (same cell), calibrated (README item 5)
F0_C = 1e-8         # N m, cell-cell, calibrated here (Table 1: 1e-10)
LOAD_TURGOR = 200e3 * (2 * R0 * math.sin(math.pi / N)) * Z0   # P L0 Z0 per wall element, ~1e-4 N


def press_rings(lmp, f0_c, press=15.0, blocks=10, steps=2000):
    """Two turgid rings T_p apart driven together by a body force on every particle (in total
    `press` x P D Z0 per ring). Returns (max particles inside the other ring, mean contact load
    per contacting particle, smallest cell-cell gap) over `blocks` checks."""
    dx = R0 + T_P / 2
    pt.run_commands(lmp, scenes.box_commands(SI, 200e-6))
    pt.run_commands(lmp, scenes.ring_commands(SI, N, R0, mol=1, centre=(-dx, 0.0)))
    pt.run_commands(lmp, scenes.ring_commands(SI, N, R0, mol=2, first_id=N + 1, centre=(dx, 0.0)))
    l0 = 2 * R0 * math.sin(math.pi / N)
    total = press * 200e3 * 2 * R0 * Z0
    pt.run_commands(lmp, f"""
mass 1 {M_WALL / N!r}
bond_style plantcell/wall
bond_coeff 1 {scenes.wall_coeff(SI)}
pair_style plantcell/lj
pair_coeff 1 1 repulsive {F0_RW!r} {l0!r} cells same repulsive {f0_c!r} {T_P / 2!r} cells other
group left molecule 1
group right molecule 2
variable c equal 200e3*{Z0!r}*sin(2*PI/{N})
variable fxl atom v_c*(x-xcm(left,x))+{total / N!r}
variable fyl atom v_c*(y-xcm(left,y))
variable fxr atom v_c*(x-xcm(right,x))-{total / N!r}
variable fyr atom v_c*(y-xcm(right,y))
fix turgl left addforce v_fxl v_fyl 0.0
fix turgr right addforce v_fxr v_fyr 0.0
fix nve all nve
fix damp all viscous 2e-5
fix 2d all enforce2d
timestep 2e-9
""")
    worst, load, gap = 0, np.inf, np.inf
    for _ in range(blocks):
        lmp.command(f"run {steps} post no")
        x = pt.positions(lmp)[:, :2]
        a, b = x[:N], x[N:]
        worst = max(worst, int(inside(a, b).sum() + inside(b, a).sum()))
        dist = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
        gap = min(gap, dist.min())
        ncontact = int((dist.min(axis=1) < T_P / 2).sum())
        load = min(load, total / max(ncontact, 1))
    return worst, load, gap
