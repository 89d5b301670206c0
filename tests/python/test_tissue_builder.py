"""The tissue builder (tools/plantcell/tissue.py, ``python3 -m plantcell.tissue``): cells,
particles, wall spacing, pectin pairs and triple junctions, a data file LAMMPS reads, and its
command line."""

import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell import tissue
from plantcell.scenes import cell as cs

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_hexagon_has_the_area_of_the_circle():
    s = tissue.hexagon_side(150e-6)
    assert 1.5 * math.sqrt(3) * s * s == pytest.approx(math.pi * 75e-6 ** 2, rel=1e-14)


@pytest.mark.parametrize("rings,voids,ncell", [(0, (), 1), (1, (), 7), (2, (), 19), (3, (), 37),
                                               (2, (0,), 18), (3, (0,), 36)])
def test_cell_counts_and_particles(rings, voids, ncell):
    t = tissue.build(rings=rings, voids=voids)
    assert t.ncell == ncell
    for c in range(1, ncell + 1):
        assert t.count(1, c) == 96
        assert t.count(2, c) == t.count(2, 1)
    assert len([b for b in t.bonds if b[0] == 1]) == 96 * ncell
    assert len(t.angles) == 96 * ncell


def test_wall_spacing_and_fluid_clearance():
    t = tissue.build(rings=1)
    p = t.positions
    for typ, a, b in t.bonds:
        if typ == 1:
            assert np.linalg.norm(p[a - 1] - p[b - 1]) == pytest.approx(t.spacing, rel=1e-12)
    w, f = p[t.types == 1], p[t.types == 2]
    d = np.min(np.linalg.norm(f[:, None] - w[None], axis=2))
    assert d >= tissue.FLUID_CLEARANCE * t.spacing * (1 - 1e-9)
    # the paper formulation's fluid: the square grid, 0.95 spacings from the wall
    lattice, clearance = tissue.fluid_defaults("paper")
    t = tissue.build(rings=1, lattice=lattice, clearance=clearance)
    w, f = t.positions[t.types == 1], t.positions[t.types == 2]
    assert np.min(np.linalg.norm(f[:, None] - w[None], axis=2)) >= 0.95 * t.spacing * (1 - 1e-9)
    assert t.count(2, 1) == 588
    assert t.spacing == pytest.approx(6 * tissue.hexagon_side(150e-6) / 96, rel=1e-14)


def test_pectin_pairs_and_triple_junctions():
    """7 cells: 12 shared edges of 17 particles each; every pectin bond exactly T_p long; the
    three corner particles at each of the 6 triple junctions are joined pairwise."""
    t = tissue.build(rings=1)
    pect = [(a, b) for typ, a, b in t.bonds if typ == 2]
    assert len(pect) == 12 * 17
    p = t.positions
    for a, b in pect:
        assert np.linalg.norm(p[a - 1] - p[b - 1]) == pytest.approx(8e-6, rel=1e-9)
        assert t.molecules[a - 1] != t.molecules[b - 1]
    deg = {}
    for a, b in pect:
        deg[a] = deg.get(a, 0) + 1
        deg[b] = deg.get(b, 0) + 1
    assert max(deg.values()) == 2
    assert sum(1 for v in deg.values() if v == 2) == 6 * 3


def test_wall_ids_consecutive_counter_clockwise():
    t = tissue.build(rings=1)
    for c in range(1, t.ncell + 1):
        ids = np.nonzero((t.molecules == c) & (t.types == 1))[0]
        assert np.all(np.diff(ids) == 1)
        w = t.positions[ids]
        area = 0.5 * np.sum(w[:, 0] * np.roll(w[:, 1], -1) - np.roll(w[:, 0], -1) * w[:, 1])
        assert area > 0


def test_data_file_read_by_lammps(tmp_path, lmp):
    data, t = cs.make_cell(tmp_path, n_wall=48, rings=1)
    pt.run_commands(lmp, cs.read_tissue_commands(data))
    assert lmp.get_natoms() == len(t.positions)
    assert lmp.extract_global("nbonds") == len(t.bonds)
    assert lmp.extract_global("nangles") == len(t.angles)
    mol = lmp.numpy.extract_atom("molecule")[: lmp.extract_global("nlocal")]
    assert set(np.unique(mol)) == set(range(1, 8))


def test_coarse_and_mixed_tissues_place_fluid_only_in_the_sph_cells():
    """--fluid coarse: no fluid particles; --sph-cells: only in those cells (the same grid as
    an SPH tissue's); walls, bonds and the estimate's counts unchanged."""
    full = tissue.build(rings=1, n_wall=48)
    coarse = tissue.build(rings=1, n_wall=48, sph_cells=[])
    mixed = tissue.build(rings=1, n_wall=48, sph_cells=[1, 5])
    assert coarse.count(2) == 0 and coarse.count(1) == full.count(1)
    # the same walls and pectin (atom IDs shift: each cell's fluid follows its wall)
    assert [b[0] for b in coarse.bonds] == [b[0] for b in full.bonds]
    assert len(coarse.angles) == len(full.angles)
    assert np.array_equal(coarse.positions, full.positions[full.types == 1])
    assert [mixed.count(2, c) for c in range(1, 8)] == [full.count(2, 1), 0, 0, 0,
                                                       full.count(2, 5), 0, 0]
    assert tissue.estimate(rings=1, n_wall=48, sph_cells=[1, 5]).fluid == mixed.count(2)


def test_slab_of_cells_with_a_void():
    """--slab 5x4 with cell 6 a void: 19 cells, each with its six neighbours where the slab has
    them (pectin bonds exactly T_p long, between different cells), the 5 interior cells
    internal, and the estimate's counts."""
    t = tissue.build(n_wall=12, slab=(5, 4), voids=(6,))
    assert t.ncell == 19
    assert t.internal_cells() == [c for c, k in sorted(t.rings.items()) if k == 0]
    assert len(t.internal_cells()) == 5
    p = t.positions
    pect = [(a, b) for typ, a, b in t.bonds if typ == 2]
    for a, b in pect:
        assert np.linalg.norm(p[a - 1] - p[b - 1]) == pytest.approx(8e-6, rel=1e-9)
        assert t.molecules[a - 1] != t.molecules[b - 1]
    # neighbour pairs of a 5 x 4 offset grid by hand: 5 x 3 within the columns, 4 x 7 across
    # the 4 column boundaries (4 + 3 each), 43 in all, less the 6 of the interior void; each
    # pair joined by n_wall/6 + 1 = 3 bonds
    assert len(pect) == (5 * 3 + 4 * 7 - 6) * 3
    e = tissue.estimate(n_wall=12, slab=(5, 4), voids=(6,))
    assert (e.cells, e.bonds, e.wall) == (t.ncell, len(t.bonds), t.count(1))


@pytest.mark.parametrize("args,message", [
    (["--rings", "-1"], "rings must be >= 0"),
    (["--rings", "1", "--fluid", "coarse", "--sph-cells", "8"],
     "--sph-cells: SPH cell 8 outside 1-7"),
    (["--rings", "1", "--sph-cells", "1"], "--sph-cells needs --fluid coarse"),
    (["--fluid", "none"], "--fluid"),
    (["--n-wall", "50"], "n_wall must be a positive multiple of 6"),
    (["--rings", "1", "--voids", "7"], "void index 7 outside 0-6"),
    (["--diameter", "0"], "must be > 0"),
], ids=["rings", "sph_cells", "sph_cells_without_coarse", "fluid", "n_wall", "voids",
        "diameter"])
def test_builder_cli_rejects_bad_input(tmp_path, args, message):
    proc = subprocess.run([sys.executable, "-m", "plantcell.tissue", *args, "--out",
                           str(tmp_path / "x.data")], capture_output=True, text=True,
                          cwd=ROOT / "tools")
    assert proc.returncode == 2 and message in proc.stderr


def test_builder_cli_help():
    proc = subprocess.run([sys.executable, "-m", "plantcell.tissue", "--help"],
                          capture_output=True, text=True, cwd=ROOT / "tools")
    assert proc.returncode == 0 and "--pectin-gap" in proc.stdout


def test_parameter_file_contraction_factors_reach_the_wall(tmp_path, lmp):
    """The coefficients file passes the parameter file's beta (eqn 3) and a, b (eqn 8) to bond
    plantcell/wall: changing pc_beta, pc_a_wc, pc_b_wc changes the model (the bond's own
    defaults are the same numbers, so this is what a user editing the file relies on)."""
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=0)
    log = tmp_path / "log.lammps"
    text = cs.read_tissue_commands(data).replace(
        "include ${pot}/apple.plantcell\n",
        "include ${pot}/apple.plantcell\nvariable pc_beta equal 0.4\n"
        "variable pc_a_wc equal 0.35\nvariable pc_b_wc equal 0.7\n")
    pt.run_commands(lmp, f"log {log}\n" + text + cs.TISSUE_FLUID + "fix nve all nve\nrun 0\n")
    lines = [s for s in log.read_text().splitlines()
             if s.startswith("Bond plantcell/wall: bond type 1")]
    assert lines and "beta = 0.4, a = 0.35, b = 0.7," in lines[0]


@pytest.mark.parametrize("n_wall", [24, 48, 96])
def test_triangular_fluid_lattice_holds_the_cell_round(n_wall):
    """The default fluid lattice, centred on a lattice point or on a triangle's centre, is
    invariant under 120-degree rotations about the cell's centre (as the hexagonal cell is),
    so its second moments are isotropic (an elongation of exactly 1); the
    square grid is only mirror-symmetric in a hexagon (at 24 wall particles its 28 points
    have moments 4 % apart, which held the fresh SPH cell at EL 1.11). One particle per
    spacing^2 on both (the particle mass rho0 spacing^2 Z0)."""
    def moments(t):
        f = t.positions[t.types == 2] - t.centres[0]
        ev = np.linalg.eigvalsh(f.T @ f / len(f))
        return ev[1] / ev[0] - 1.0

    t = tissue.build(rings=0, n_wall=n_wall)
    assert moments(t) < 1e-12
    rot = np.array([[-0.5, -np.sqrt(3) / 2], [np.sqrt(3) / 2, -0.5]])
    f = t.positions[t.types == 2]
    turned = f @ rot.T
    d = np.min(np.linalg.norm(turned[:, None] - f[None], axis=2), axis=1)
    assert d.max() < 1e-12 * t.side                 # the same points after 120 degrees
    assert t.count(2) == {24: 37, 48: 147, 96: 631}[n_wall]
    assert t.masses[2] == pytest.approx(1000.0 * t.spacing ** 2 * 100e-6, rel=1e-14)
    if n_wall == 24:
        sq = tissue.build(rings=0, n_wall=24, lattice="square", clearance=0.95)
        assert sq.count(2) == 28 and moments(sq) > 0.03


def test_unknown_fluid_lattice_refused():
    with pytest.raises(ValueError, match="fluid lattice must be one of hex, square, got 'tri'"):
        tissue.build(lattice="tri")


@pytest.mark.parametrize("n_wall,contact", [(24, "segment"), (36, "segment"), (42, "particle"),
                                            (48, "particle")])
def test_default_contact_follows_the_wall_spacing(tmp_path, n_wall, contact):
    """The include's default cell-cell contact: the particle contact's range is at least
    0.65 L0, which reaches the pectin partners T_p = 8 um apart when L0 = 494.8 um / N_w >=
    12.3 um, i.e. below 42 wall particles per cell (D0 150 um): there the segment contact
    (range T_p/2 at any spacing); a single cell has no cell-cell contact to choose."""
    from plantcell import coefficients
    t = tissue.build(rings=1, n_wall=n_wall)
    path = tmp_path / "t.coeffs"
    coefficients.write_coefficients(t, path)
    assert f"variable pc_contact string {contact}" in path.read_text()
    one = tissue.build(rings=0, n_wall=24)
    coefficients.write_coefficients(one, path)
    assert "variable pc_contact string particle" in path.read_text()
