"""pair_style plantcell/segment: a wall particle against the other cells' wall segments (eqn 23
on the distance to the nearest point of a segment), doc/pair_plantcell_segment.rst.

    c = a + t (b - a) the nearest point of segment (a, b) to p, d = |p - c| < r0:
    F_p = f0 [(r0/d)^8 - (r0/d)^4] / d^2 (p - c),  F_a = -(1 - t) F_p,  F_b = -t F_p
    U = f0 [((r0/d)^8 - 1)/8 - ((r0/d)^4 - 1)/4]

Hand-computed forces and energy, central differences of the energy, bad input, and the
24-particle tissue that the particle-particle contact cannot run.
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


@pytest.mark.parametrize("shift", [(0.0, 0.0), (-3.5e-6, 0.4e-6), (6.5e-6, 0.3e-6)],
                         ids=["middle", "near-end-a", "past-end-b"])
def test_forces_are_minus_the_energy_gradient(shift):
    """Central differences of the energy in x and y of every particle, with the contact in the
    middle of the segment, near its end a (t small), and past its end b (t = 1: the point
    contact of b, with particle 2's other segment 2-3 out of reach)."""
    pos = CELL1 + [(CELL2[0][0] + shift[0], CELL2[0][1] + shift[1])] + CELL2[1:]
    h = 1e-11
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, scene(pos))
        f, _ = pt.forces_energy(lmp)
        num = np.zeros_like(f)
        for k in range(6):
            for ax, name in ((0, "x"), (1, "y")):
                e = []
                for sign in (1, -1):
                    moved = [list(q) for q in pos]
                    moved[k][ax] += sign * h
                    lmp.command(f"set atom {k + 1} {name} {moved[k][ax]!r}")
                    e.append(pt.forces_energy(lmp)[1])
                lmp.command(f"set atom {k + 1} {name} {pos[k][ax]!r}")
                num[k, ax] = -(e[0] - e[1]) / (2 * h)
    finally:
        lmp.close()
    assert np.abs(f).max() > 0
    np.testing.assert_allclose(f, num, rtol=0, atol=1e-6 * np.abs(f).max())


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


@pytest.mark.mpi
def test_coarse_tissue_one_vs_two_ranks(tmp_path):
    """tissue7 at 24 wall particles per cell with the segment contact, dried 1.0 -> 0.6 by the
    shared deck at 1 and 2 ranks (segment ends found as ghosts across the decomposition): the
    same state table within 0.5 %, no leak or intrusion. Every state settles (settle 0.25):
    at 24 the contraction switched on at once in the second state blows the wall up (the
    motion check stops it; measured with dt 8 ns and with dt auto 0.7)."""
    import csv
    from plantcell.scenes import cell as cs
    res = {}
    for n in (1, 2):
        wd = tmp_path / f"np{n}"
        wd.mkdir()
        deck = "variable settle index 0.25\n" + cs.drying_deck(nwall=24, contact="segment", dt=8e-9)
        pt.run_deck_mpi(deck, wd, n, dump=None)
        res[n] = list(csv.DictReader(open(wd / "t7.csv")))
    assert len(res[1]) == len(res[2]) == 2
    for r1, r2 in zip(res[1], res[2]):
        for q in ("A", "D", "P", "R"):
            assert float(r2[q]) == pytest.approx(float(r1[q]), rel=5e-3), q
        assert r1["leaks"] == r2["leaks"] == "0" and r1["intrusions"] == r2["intrusions"] == "0"
    assert float(res[1][1]["A"]) < 0.97
