"""pair_style plantcell/segment: a wall particle against the other cells' wall segments (eqn 23
on the distance to the nearest point of a segment), doc/pair_plantcell_segment.rst.

    c = a + t (b - a) the nearest point of segment (a, b) to p, d = |p - c| < r0:
    F_p = f0 [(r0/d)^8 - (r0/d)^4] / d^2 (p - c),  F_a = -(1 - t) F_p,  F_b = -t F_p
    U = f0 [((r0/d)^8 - 1)/8 - ((r0/d)^4 - 1)/4]

Hand-computed forces and energy, bad input, and the 24-particle tissue that the
particle-particle contact cannot run. The standard checks (central differences of the energy,
third law, restart, data file, si against micro, 1 against 2 ranks) are the row
``pair-segment-cells`` of test_style_checks.py.
"""

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI

F0, R0, L = 1e-8, 2e-6, 30e-6
# cell 1: a triangle of wall particles 1-2-3 (its segments 1-2, 2-3, 3-1); cell 2: 4-5-6, whose
# particle 4 is 1.5 um below the middle part of segment 1-2 (t = 0.4); no other particle is
# within r0 of another cell's segment
CELL1 = [(0.0, 0.0), (10e-6, 0.0), (5e-6, 8e-6)]
CELL2 = [(4e-6, -1.5e-6), (4e-6, -20e-6), (10e-6, -20e-6)]


def scene(positions=None, newton="on", extra="", start_apart=True):
    """The six particles at ``positions``. start_apart: the first force evaluation sees
    particle 4 at (15, -10) um, away from cell 1 (the style refuses cells in contact at the
    first step of a run)."""
    pos = positions if positions is not None else CELL1 + CELL2
    first = [(15e-6, -10e-6) if k == 3 and start_apart else q for k, q in enumerate(pos)]
    atoms = "".join(f"create_atoms 1 single {x!r} {y!r} 0 units box\n" for x, y in first)
    text = (f"newton {newton}\n" + scenes.box_commands(SI, 50e-6, ntypes=1) + atoms
            + "set atom 1*3 mol 1\nset atom 4*6 mol 2\nmass * 1e-12\n"
            + f"pair_style plantcell/segment\npair_coeff 1 1 {F0!r} {R0!r} {L!r}\n" + extra)
    if start_apart and newton == "on":
        text += f"run 0 post no\nset atom 4 x {pos[3][0]!r} y {pos[3][1]!r}\n"
    return text


def hand(pos):
    """Forces (N) and energy (J) of the one contact of particle 4 with segment 1-2 (the
    formulas of the doc, written out here)."""
    p, a, b = (np.array(pos[k]) for k in (3, 0, 1))
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    c = a + t * (b - a)
    d = np.linalg.norm(p - c)
    s = R0 / d
    fp = F0 * (s ** 8 - s ** 4) / d ** 2 * (p - c)
    f = np.zeros((6, 3))
    f[3, :2], f[0, :2], f[1, :2] = fp, -(1.0 - t) * fp, -t * fp
    return f, F0 * ((s ** 8 - 1) / 8 - (s ** 4 - 1) / 4), t


def test_hand_computed_contact():
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, scene())
        f, e = pt.forces_energy(lmp)
    finally:
        lmp.close()
    fh, eh, t = hand(CELL1 + CELL2)
    assert t == pytest.approx(0.4)
    np.testing.assert_allclose(f, fh, rtol=0, atol=1e-12 * np.abs(fh).max())
    assert e == pytest.approx(eh, rel=1e-12)
    assert np.abs(f.sum(axis=0)).max() < 1e-14 * np.abs(fh).max()    # third law over three


BAD = [
    ("pair_coeff 1 1 -1e-8 2e-6 3e-5", "f0 must be > 0"),
    ("pair_coeff 1 1 1e-8 0 3e-5", "r0 must be > 0"),
    ("pair_coeff 1 1 1e-8 2e-6", "expected I J f0 r0 L or I J none, got 4 values"),
    ("pair_coeff 1 1 1e-8 2e-6 x", "L must be a finite number, got 'x'"),
    ("pair_style plantcell/segment 2.5", "takes no arguments, got '2.5'"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[c for c, _ in BAD])
def test_bad_input(command, message):
    text = pt.assert_fails(command, message, setup=scene())
    assert "Pair plantcell/segment:" in text


def test_newton_off_refused():
    pt.assert_fails("run 0", "needs 'newton on'", setup=scene(newton="off"))


def test_ring_ids_must_be_consecutive():
    # cell 1 made of atoms 1, 2 and 4: its IDs skip 3
    setup = scene(start_apart=False) + "set atom 3 mol 2\nset atom 4 mol 1\n"
    pt.assert_fails("run 0", "the wall particles of cell 1 do not have consecutive IDs", setup=setup)


def test_particles_start_in_contact_refused():
    """Particle 4 at 0.5 um from segment 1-2 (< 0.9 r0) at the first step of a fresh run:
    without a tissue (no fix plantcell/fluid) the style stops at once."""
    pos = CELL1 + [(4e-6, -0.5e-6)] + CELL2[1:]
    pt.assert_fails("run 0", "the cells start in contact", setup=scene(pos, start_apart=False))


def test_coarse_tissue_runs_with_segment_contact(tmp_path):
    """tissue7 at 24 wall particles per cell: the particle contact (range 0.65 L0 = 13 um)
    reaches the pectin partners 8 um apart and stops at once (test_stop_causes.py); with
    --contact segment (range T_p/2) it runs, and no wall crosses another (no leak or
    intrusion at the end of the state)."""
    from plantcell.scenes import cell as cs
    data, _ = cs.make_cell(tmp_path, n_wall=24, rings=1, contact="segment")
    deck = cs.read_tissue_commands(data, contact="segment") + f"""
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix drying all plantcell/drying states 1.0 0.6 steps 3000 internal pc_internal &
    output {tmp_path / 'run.csv'}
fix nve all nve
fix 2d all enforce2d
timestep 8e-9
run 6000 post no
"""
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, deck)
    finally:
        lmp.close()
    import csv
    rows = list(csv.DictReader(open(tmp_path / "run.csv")))
    assert [r["state"] for r in rows] == ["1", "2"]
    assert all(r["leaks"] == "0" and r["intrusions"] == "0" for r in rows)
    assert float(rows[1]["A"]) < 0.95          # the cells dried
