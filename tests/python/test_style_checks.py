"""The standard checks of every PLANTCELL style, one table row per style scene.

    check               asserts
    central_difference  forces = -dU/dx by central differences of the total energy
    third_law           the forces sum to zero (momentum is conserved)
    energy_sum          the total energy is the sum of the per-interaction energies of single()
    newton              newton on and off give the same run
    restart             a run continued from write_restart/read_restart is the uninterrupted one
    data_file           write_data -> read_data gives the same positions, forces and energy
    si_vs_micro         the scene in units si and units micro: the same, converted to SI
    ranks (mpi)         1 and 2 MPI ranks give the same run

A row names its scene (plantcell.scenes, or below; a function of the units), the checks that
apply and their tolerances, and what a restart or a data file needs re-issued. What is
particular to a style (hand-computed forces and energies, its physics, bad input) stays in its
own file.
"""

import re
from dataclasses import dataclass
from functools import partial
from typing import Callable, Optional

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import sph, styles
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI
from plantcell.testing import Tol

CHECKS = ("central_difference", "third_law", "energy_sum", "newton", "restart", "data_file",
          "si_vs_micro", "ranks")

# write_data of 29Sep2021 writes property/atom values (the captured per-element state) with %g
EXACT_PROPERTY_ATOM = 20230208


@dataclass(frozen=True)
class Style:
    """A style scene and how the standard checks apply to it."""

    id: str
    scene: Callable[..., str]            # scene(u) -> LAMMPS input text in units u
    checks: frozenset
    periodic_scene: Optional[Callable[..., str]] = None   # newton, restart, ranks (default: scene)
    energy_scene: Optional[Callable[..., str]] = None     # central_difference, energy_sum
    # central_difference: displacement (SI m), directions, |fd - f| <= fd * max|f|
    delta: float = 1e-11
    dims: tuple = (0, 1)
    fd: float = 1e-6
    momentum: float = 1e-12              # third_law: |sum f| <= momentum * max|f|
    local: tuple = ()                    # energy_sum: (compute */local and values, energy column)
    local_rel: float = 1e-12
    newton_steps: int = 200
    newton: Tol = Tol(x=1e-13, f=1e-10, e=1e-12)
    restart_steps: int = 100
    rerun: str = ""                      # restart: re-issued after read_restart
    restart: Tol = Tol(x=1e-15, f=1e-12, e=1e-12)
    data_before: str = ""                # data_file: before read_data (units, styles)
    data_after: str = ""                 # ... and after it (settings, fixes)
    data_read: str = ""                  # read_data keywords
    data_write: str = ""                 # write_data keywords
    data: Tol = Tol(f=1e-14, e=1e-14)
    data_g: Optional[Tol] = None         # ... with 29Sep2021's %g property/atom (default: data)
    data_text: tuple = ()                # regular expressions the data file matches
    micro_steps: int = 0
    micro: Tol = Tol(x=1e-12, f=1e-9, e=1e-9)
    ranks_steps: int = 300
    ranks: Tol = Tol(x=1e-12, f=1e-9, e=None)


# ---------------------------------------------------------------- pair plantcell/segment ---

SEG_F0, SEG_R0, SEG_L = 3e-13, 2e-6, 12e-6      # N m, m, m: f0, r0, longest segment
SEG_R, SEG_GAP, SEG_DY = 8e-6, 1.85e-6, 0.6e-6   # m: ring radius, gap, offset of ring 2 in y


def segment_cells(u=SI, periodic=False, seed=5):
    """pair plantcell/segment: two hexagonal rings of wall particles (radius 8 um, no bonds),
    flat side to flat side 1.85 um apart across x = 0, ring 2 0.6 um higher, approaching at
    1 m/s each (+-0.05 m/s at random):

        ring 1: 1-6, counter-clockwise from 30 deg       1 o   o 8    ring 2: 7-12, clockwise
        (the closing segment 6-1 faces ring 2)             |   |      from 210 deg (7-8 faces
                                                         6 o   o 7    ring 1)

    Eight contacts: 1 against 7-8 (t = 0.92) and 8-9 (t = 0), 7 against 6-1 (t = 0.08) and
    5-6 (t = 1), 6 against both segments at corner 7 (7-8 at t = 0, 12-7 at t = 1), 8 against
    both at corner 1 (6-1 at t = 1, 1-2 at t = 0), all starting between 0.9 r0 (what the style
    refuses at a run's first step) and r0.
    With dt 2 ns the rings press in to 0.68 r0 and rebound: all eight contacts are still on
    after 300 steps (the ranks check), none after 400. Periodic: a 40 um box with the contact
    across its x boundary (the segment ends are images)."""
    rng = np.random.default_rng(seed)
    cx = SEG_R * np.cos(np.pi / 6) + 0.5 * SEG_GAP
    th1 = np.radians(30.0 + 60.0 * np.arange(6))
    th2 = np.radians(210.0 - 60.0 * np.arange(6))
    pos = np.vstack([np.c_[-cx + SEG_R * np.cos(th1), SEG_R * np.sin(th1)],
                     np.c_[cx + SEG_R * np.cos(th2), SEG_DY + SEG_R * np.sin(th2)]])
    pos += 0.02e-6 * rng.uniform(-1.0, 1.0, pos.shape)
    vel = 0.05 * rng.standard_normal(pos.shape)
    vel[:6, 0] += 1.0
    vel[6:, 0] -= 1.0
    half = 20e-6 if periodic else 50e-6
    if periodic:
        pos[:, 0] = np.mod(pos[:, 0] + 2.0 * half, 2.0 * half) - half
    lines = [scenes.box_commands(u, half, periodic=periodic)]
    for x, y in pos:
        lines.append(f"create_atoms 1 single {u.to(x, 'length')!r} {u.to(y, 'length')!r} 0 "
                     "units box\n")
    lines.append(f"""set atom 1*6 mol 1
set atom 7*12 mol 2
mass * {u.to(1e-12, 'mass')!r}
pair_style plantcell/segment
pair_coeff 1 1 {u.to(SEG_F0, 'force_length')!r} {u.to(SEG_R0, 'length')!r} {u.to(SEG_L, 'length')!r}
""")
    lines.append(scenes.state_commands(u, pos, vel) + scenes.motion_commands(u, 2e-9))
    return "".join(lines)


ALL = frozenset(CHECKS)
WALL_DATA = scenes.header_commands(SI)
PLANTCELL_ATOM = "fix PLANTCELL_ATOM NULL PLANTCELL_ATOM"

STYLES = [
    Style("bond-pectin-chain", styles.pectin_chain, ALL, dims=(0, 1, 2),
          momentum=1e-13, local=("bond/local dist engpot", 1), local_rel=1e-13, newton_steps=50,
          newton=Tol(x=1e-13, f=1e-11, e=1e-12), restart_steps=25,
          rerun=styles.pectin_settings(SI) + "fix nve all nve\n",
          restart=Tol(x=1e-13, f=1e-11, e=1e-12),
          data_before="units si\natom_style bond\natom_modify map array\n"
                      "bond_style plantcell/pectin\npair_style zero 2.5e-06\n",
          data_after="pair_coeff * *\n" + styles.pectin_settings(SI),
          data_text=(r"Bond Coeffs # plantcell/pectin\s+1 2\.5 1e-06\s+2 4 1\.3e-06",),
          micro=Tol(x=1e-12, f=1e-12, e=1e-12), ranks_steps=200),
    Style("bond-wall-hexagon", styles.wall_hexagon, ALL,
          periodic_scene=partial(styles.wall_hexagon, periodic=True),
          energy_scene=partial(styles.wall_hexagon, gamma=0.0),
          local=("bond/local dist engpot", 1), rerun=styles.wall_rerun(),
          data_before=WALL_DATA + "bond_style plantcell/wall\ncomm_modify vel yes\n",
          data_read=PLANTCELL_ATOM, data=Tol(f=1e-12, e=1e-11), data_g=Tol(f=2e-5, e=2e-4),
          data_text=("PLANTCELL_ATOM", "d_pcwall_L0")),
    Style("angle-bend-ring", styles.bend_ring, ALL,
          periodic_scene=partial(styles.bend_ring, periodic=True), delta=1e-12,
          local=("angle/local theta eng", 1), newton_steps=300,
          newton=Tol(x=1e-13, f=1e-10, e=1e-11), rerun=styles.wall_rerun(),
          data_before=WALL_DATA + "angle_style plantcell/bend\n", data_read=PLANTCELL_ATOM,
          data=Tol(f=1e-12, e=1e-11), data_g=Tol(f=1e-4, e=1e-3),
          data_text=("reference capture",), ranks_steps=400),
    Style("pair-lj-cluster", styles.lj_cluster, ALL,
          periodic_scene=partial(styles.lj_cluster, periodic=True), delta=1e-12,
          local=("pair/local eng fx", 0), newton_steps=300,
          newton=Tol(x=1e-13, f=1e-10, e=1e-11), rerun=styles.wall_rerun(),
          data_before=WALL_DATA + "pair_style plantcell/lj\n",
          data_after=scenes.settings_commands(SI), data_write="pair ij",
          data_text=(r"1 2 repulsive 7e-10 5e-06 cells same attractive",), ranks_steps=500),
    Style("pair-sph-box", partial(sph.fluid_box_commands, nx=8, ny=8, jitter=0.1),
          frozenset({"third_law", "newton", "restart", "data_file", "si_vs_micro", "ranks"}),
          momentum=1e-10, newton=Tol(x=1e-13, f=1e-9, e=None), rerun=sph.fluid_settings(SI),
          restart=Tol(x=1e-15, f=1e-12, e=None),
          data_before=scenes.header_commands(SI, periodic=True) + "pair_style plantcell/sph\n",
          data_after=sph.fluid_settings(SI), data_read=PLANTCELL_ATOM,
          data=Tol(f=1e-12, e=None), data_text=("PLANTCELL_ATOM", "d_pc_rhostar"), micro=Tol(x=1e-12, f=1e-9, e=None),
          ranks_steps=200),
    # no newton (the style refuses newton off: test_pair_segment.py), no energy_sum (no single())
    Style("pair-segment-cells", segment_cells,
          frozenset({"central_difference", "third_law", "restart", "data_file", "si_vs_micro",
                     "ranks"}),
          periodic_scene=partial(segment_cells, periodic=True), rerun=styles.wall_rerun(),
          data_before=WALL_DATA + "pair_style plantcell/segment\n",
          data_after=scenes.settings_commands(SI),
          data_text=(r"Pair Coeffs # plantcell/segment\s+1 3e-13 2e-06 1\.2e-05",)),
    Style("bond-wall-loaded-ring", partial(scenes.loaded_ring, pressure=200e3),
          frozenset({"si_vs_micro"}), micro_steps=10000, micro=Tol(x=1e-9, f=None, e=1e-9)),
]


def rows(check):
    """pytest parameters: the rows that run ``check``, each with its id."""
    return [pytest.param(s, id=s.id) for s in STYLES if check in s.checks]


def set_up(lmp, scene):
    pt.run_commands(lmp, scene(SI))
    return pt.forces_energy(lmp)


@pytest.mark.parametrize("style", rows("central_difference"))
def test_central_difference(lmp, style):
    f, _ = set_up(lmp, style.energy_scene or style.scene)
    assert np.abs(f).max() > 0
    fd = pt.central_difference(lmp, style.delta, dims=style.dims)
    np.testing.assert_allclose(fd, f, rtol=0, atol=style.fd * np.abs(f).max())


@pytest.mark.parametrize("style", rows("third_law"))
def test_third_law(lmp, style):
    f, _ = set_up(lmp, style.scene)
    assert np.abs(f).max() > 0
    assert np.abs(f.sum(axis=0)).max() < style.momentum * np.abs(f).max()


@pytest.mark.parametrize("style", rows("energy_sum"))
def test_energy_sum(lmp, style):
    _, e = set_up(lmp, style.energy_scene or style.scene)
    assert e != 0.0
    values, column = style.local
    pt.run_commands(lmp, f"compute loc all {values}\nrun 0 post no\n")
    assert pt.local_sum(lmp, "loc", column=column) == pytest.approx(e, rel=style.local_rel)


@pytest.mark.parametrize("style", rows("newton"))
def test_newton(style):
    on, off = pt.run_both_newton((style.periodic_scene or style.scene)(SI), style.newton_steps)
    pt.assert_same_state(off, on, style.newton)


@pytest.mark.parametrize("style", rows("restart"))
def test_restart(tmp_path, style):
    ref, got = pt.restart_roundtrip((style.periodic_scene or style.scene)(SI), tmp_path,
                                    steps=style.restart_steps, after_read=style.rerun)
    pt.assert_same_state(got, ref, style.restart)


@pytest.mark.parametrize("style", rows("data_file"))
def test_data_file(tmp_path, style):
    ref, got = pt.data_roundtrip(style.scene(SI), tmp_path, style.data_before,
                                 after_read=style.data_after, read_args=style.data_read,
                                 write_args=style.data_write)
    exact = pt.lammps_version() >= EXACT_PROPERTY_ATOM
    pt.assert_same_state(got, ref, style.data if exact else (style.data_g or style.data))
    text = (tmp_path / "roundtrip.data").read_text()
    for pattern in style.data_text:
        assert re.search(pattern, text), pattern


@pytest.mark.parametrize("style", rows("si_vs_micro"))
def test_si_vs_micro(style):
    si, micro = pt.si_and_micro(style.scene, steps=style.micro_steps)
    pt.assert_same_state(micro, si, style.micro)


@pytest.mark.mpi
@pytest.mark.parametrize("style", rows("ranks"))
def test_ranks(tmp_path, style):
    one, two = pt.one_and_two_ranks((style.periodic_scene or style.scene)(SI), tmp_path,
                                    style.ranks_steps)
    pt.assert_same_state(two, one, style.ranks)


def test_every_row_names_known_checks():
    """A misspelt check would silently run nothing."""
    assert len({s.id for s in STYLES}) == len(STYLES)
    for s in STYLES:
        assert s.checks <= ALL, (s.id, s.checks - ALL)
