"""The irregular tissue builder (tools/plantcell/irregular.py, ``python3 -m plantcell.tissue
--voronoi N``): reproducible from its seed, the requested number of cells, their mean area, the
achieved elongation and orientation, pectin pairs exactly T_p long between different cells,
wall spacing within [0.5 s, 1.5 s], walls that do not overlap, the space fraction, the
coefficient include, data files LAMMPS reads and runs, and the command line's bad input."""

import math
import pathlib

import numpy as np
import pytest
from matplotlib.path import Path
from scipy.spatial import cKDTree

from plantcell import coefficients, irregular, tissue
from plantcell import testing as pt
from plantcell.scenes import cell as cs

ROOT = pathlib.Path(__file__).resolve().parents[2]
A0 = math.pi * 150e-6 ** 2 / 4          # the mean cell area inside the walls (D0 150 um)
T_P = 8e-6


def walls(t):
    """Each cell's wall particles (counter-clockwise), by cell ID."""
    return [t.positions[(t.molecules == c) & (t.types == 1)] for c in range(1, t.ncell + 1)]


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


@pytest.fixture(scope="module")
def built():
    """The tissues the tests share (coarse walls only unless said; each well under a second)."""
    kw = dict(n_wall=48, sph_cells=[])
    return {
        "plain": irregular.build_irregular(60, seed=3, regularity=4, **kw),
        "spaces": irregular.build_irregular(60, seed=3, regularity=4, elongation=1.3,
                                            orientation=30, spaces=0.05, **kw),
        "poisson": irregular.build_irregular(60, seed=7, regularity=0, elongation=1.5,
                                             orientation=-20, spaces=0.1, **kw),
        "regular": irregular.build_irregular(100, seed=1, regularity=20, elongation=1.5,
                                             orientation=30, **kw),
        "round": irregular.build_irregular(100, seed=1, regularity=20, **kw),
        "coarse24": irregular.build_irregular(40, seed=2, regularity=1, elongation=2.5,
                                              orientation=51, n_wall=24, sph_cells=[]),
    }


# ------------------------------------------------------------------ the builder -------------

def test_same_seed_same_data_file_other_seed_other(tmp_path):
    files = []
    for k, seed in enumerate((3, 3, 4)):
        t = irregular.build_irregular(30, seed=seed, regularity=2, elongation=1.2, spaces=0.02,
                                      n_wall=36, sph_cells=[1])
        path = tmp_path / f"t{k}.data"
        tissue.write_data(t, path)
        coefficients.write_coefficients(t, str(path) + ".coeffs")
        files.append((path.read_bytes(), pathlib.Path(str(path) + ".coeffs").read_bytes()))
    assert files[0] == files[1]
    assert files[0][0] != files[2][0]


@pytest.mark.parametrize("name,ncell", [("plain", 60), ("regular", 100), ("coarse24", 40)])
def test_number_of_cells_and_internal_cells(built, name, ncell):
    """The cells asked for; cell 1 the one nearest the centre; the outer cells (ring 1, not
    internal) those whose outline reaches the disc's border."""
    t = built[name]
    assert t.ncell == ncell and set(np.unique(t.molecules)) == set(range(1, ncell + 1))
    r = np.hypot(t.centres[:, 0], t.centres[:, 1])
    assert r[0] == r.min()
    radius = math.sqrt(t.region_area / math.pi)
    outer = {c for c, o in enumerate(t.outlines, start=1)
             if np.hypot(o[:, 0], o[:, 1]).max() > 0.99 * radius}
    assert outer == {c for c, k in t.rings.items() if k == 1}
    assert set(t.internal_cells()) == set(range(1, ncell + 1)) - outer
    assert 0 < len(outer) < ncell


def test_voids_are_left_out():
    t = irregular.build_irregular(30, seed=3, regularity=2, n_wall=24, sph_cells=[], voids=[0, 5])
    assert t.ncell == 28


@pytest.mark.parametrize("name", ["plain", "spaces", "poisson", "regular"])
def test_mean_cell_area_and_region(built, name):
    """The mean area inside the walls (the wall particles' polygons) is pi D0^2/4 as for a
    hexagon of the hexagonal builder (the corners that give way to a neighbour cut a little):
    the region holds the cells with their half of the pectin layer (the outlines) and the
    spaces, so N x (mean outline area) = (1 - F) x region area."""
    t = built[name]
    areas = [polygon_area(w) for w in walls(t)]
    assert np.mean(areas) == pytest.approx(A0, rel=5e-3)
    outline = sum(polygon_area(o) for o in t.outlines)
    f = t.stats["requested_spaces"]
    assert outline == pytest.approx((1 - f) * t.region_area, rel=1e-9)
    # each outline holds its wall at least T_p/2 inside (more at the corners cut blunt)
    for w, o in zip(walls(t), t.outlines):
        per = np.sum(np.hypot(*(np.roll(w, -1, axis=0) - w).T))
        assert Path(o).contains_points(w).all()
        assert polygon_area(o) - polygon_area(w) > 0.5 * T_P * per * 0.95


def test_area_spread_falls_with_the_regularity(built):
    cv = {k: built[k].stats["internal"]["area_sd"] / built[k].stats["internal"]["area"]
          for k in ("poisson", "plain", "round")}
    assert cv["poisson"] > 0.35 and cv["round"] < 0.18 and cv["poisson"] > cv["plain"] > cv["round"]


def test_area_cv_is_reached():
    t = irregular.build_irregular(40, seed=2, area_cv=0.25, n_wall=24, sph_cells=[])
    st = t.stats["internal"]
    assert st["area_sd"] / st["area"] == pytest.approx(0.25, rel=0.01)
    assert 0 < t.stats["regularity"] < 20


def test_elongation_and_orientation(built):
    """Near-regular cells (20 Lloyd iterations) stretched 1.5 along 30 deg: the mean elongation
    of the internal cells (major/minor axis of the polygon's second moments) within 10 % of
    1.5, the mean orientation within 10 deg of 30 and the cells aligned; unstretched ones are
    round and point anywhere."""
    st = built["regular"].stats["internal"]
    assert st["elongation"] == pytest.approx(1.5, rel=0.1)
    assert abs(st["orientation"] - 30) < 10 and st["orientation_order"] > 0.9
    st = built["round"].stats["internal"]
    assert st["elongation"] < 1.25 and st["orientation_order"] < 0.4
    st = built["poisson"].stats["internal"]
    assert abs(st["orientation"] - -20) < 10


def test_elongation_measure_agrees_with_a_rasterised_cell(built):
    """The polygon's second moments against the pixel moments of the cell rasterised at a
    tenth of the wall spacing (and against skimage's regionprops where it is installed)."""
    t = built["regular"]
    w = walls(t)[0]
    sh = irregular.shape(w)
    px = t.spacing / 10
    lo, hi = w.min(axis=0) - px, w.max(axis=0) + px
    xs = np.arange(lo[0], hi[0], px)
    ys = np.arange(lo[1], hi[1], px)
    gx, gy = np.meshgrid(xs, ys)
    mask = Path(w).contains_points(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
    x, y = gx[mask], gy[mask]
    cov = np.cov(np.vstack([x, y]), bias=True)
    ev, vec = np.linalg.eigh(cov)
    assert math.sqrt(ev[1] / ev[0]) == pytest.approx(sh["elongation"], rel=0.01)
    major = math.atan2(vec[1, 1], vec[0, 1])
    assert abs(math.remainder(major - sh["orientation"], math.pi)) < math.radians(1)
    assert mask.sum() * px * px == pytest.approx(sh["area"], rel=0.01)
    measure = pytest.importorskip("skimage.measure")
    props = measure.regionprops(mask.astype(int))[0]
    assert props.major_axis_length / props.minor_axis_length == pytest.approx(sh["elongation"],
                                                                              rel=0.01)


@pytest.mark.parametrize("name", ["plain", "spaces", "poisson", "regular", "coarse24"])
def test_pectin_bonds_exactly_t_p_between_different_cells(built, name):
    t = built[name]
    p = t.positions
    pect = np.array([(a, b) for typ, a, b in t.bonds if typ == 2]) - 1
    assert len(pect) == t.stats["pectin_bonds"] > 0
    length = np.hypot(*(p[pect[:, 0]] - p[pect[:, 1]]).T)
    assert np.max(np.abs(length / T_P - 1)) < 1e-12
    assert np.all(t.molecules[pect[:, 0]] != t.molecules[pect[:, 1]])
    assert np.all(t.types[pect] == 1)
    # the include's stiffness share: the shared wall over the bonds, about one wall spacing
    assert t.pectin_share * len(pect) == pytest.approx(t.stats["shared_wall"], rel=1e-12)
    assert 0.7 * t.spacing < t.pectin_share < 1.3 * t.spacing


def test_every_long_shared_face_gets_pectin(built):
    """Two cells with more than four wall particles within 1.05 T_p of the other's wall (a
    face of about four wall spacings) are joined by pectin."""
    t = built["plain"]
    joined = {tuple(sorted((t.molecules[a - 1], t.molecules[b - 1])))
              for typ, a, b in t.bonds if typ == 2}
    w = walls(t)
    tree = [cKDTree(x) for x in w]
    for i in range(t.ncell):
        for j in range(i + 1, t.ncell):
            near = tree[i].query_ball_tree(tree[j], 1.05 * T_P)
            if sum(1 for n in near if n) > 4:
                assert (i + 1, j + 1) in joined


@pytest.mark.parametrize("name", ["plain", "spaces", "poisson", "regular", "coarse24"])
def test_walls_rings_angles_and_spacing(built, name):
    """Wall IDs consecutive and counter-clockwise per cell, ring bonds type 1 closing each
    ring, an angle type 1 at every wall particle, and consecutive wall particles 0.5-1.5 s
    apart (s: the tissue's spacing); the mean count per cell is about n_wall."""
    t = built[name]
    ring = {(a, b) for typ, a, b in t.bonds if typ == 1}
    centre = {b for _, a, b, c in t.angles}
    n_all = []
    for c in range(1, t.ncell + 1):
        ids = np.nonzero((t.molecules == c) & (t.types == 1))[0] + 1
        assert np.all(np.diff(ids) == 1)
        w = t.positions[ids - 1]
        assert polygon_area(w) > 0
        gaps = np.hypot(*(np.roll(w, -1, axis=0) - w).T) / t.spacing
        assert gaps.min() >= 0.5 and gaps.max() <= 1.5, (c, gaps.min(), gaps.max())
        assert all((ids[k], ids[(k + 1) % len(ids)]) in ring for k in range(len(ids)))
        assert set(ids) <= centre
        n_all.append(len(ids))
    assert len(ring) == len(t.angles) == t.count(1)
    n_wall = round(t.count(1) / t.ncell / 6) * 6
    assert np.mean(n_all) == pytest.approx(n_wall, rel=0.05)


@pytest.mark.parametrize("name", ["spaces", "poisson", "coarse24"])
def test_no_wall_inside_another_cell(built, name):
    """No wall particle of one cell inside another cell's wall polygon, and walls of different
    cells at least T_p apart (the pectin partners exactly)."""
    t = built[name]
    w = walls(t)
    paths = [Path(x) for x in w]
    cen = np.array([x.mean(axis=0) for x in w])
    reach = np.array([np.max(np.hypot(*(x - c).T)) for x, c in zip(w, cen)])
    for i in range(t.ncell):
        for j in range(t.ncell):
            if i != j and np.hypot(*(cen[i] - cen[j])) < reach[i] + reach[j]:
                assert not paths[j].contains_points(w[i]).any(), (i + 1, j + 1)
    pairs = cKDTree(t.positions).query_pairs(T_P * (1 - 1e-9), output_type="ndarray")
    if len(pairs):
        assert np.all(t.molecules[pairs[:, 0]] == t.molecules[pairs[:, 1]])


@pytest.mark.parametrize("name,f", [("plain", 0.0), ("spaces", 0.05), ("poisson", 0.1)])
def test_space_fraction(built, name, f):
    """The area fraction of the disc outside every cell outline, counted on a 400 x 400 grid."""
    t = built[name]
    r = math.sqrt(t.region_area / math.pi)
    g = np.linspace(-r, r, 400)
    gx, gy = np.meshgrid(g, g)
    pts = np.column_stack([gx.ravel(), gy.ravel()])
    pts = pts[np.hypot(pts[:, 0], pts[:, 1]) < r * (1 - 2 / 400)]
    covered = np.zeros(len(pts), dtype=int)
    for o in t.outlines:
        covered += Path(o).contains_points(pts)
    assert covered.max() == 1                      # outlines do not overlap
    assert 1 - covered.mean() == pytest.approx(f, abs=0.005)
    assert t.stats["spaces"] == pytest.approx(f, abs=1e-9)


def test_sph_fluid_keeps_clear_of_the_walls():
    t = irregular.build_irregular(7, seed=1, regularity=4, n_wall=48, spaces=0.0)
    w, f = t.positions[t.types == 1], t.positions[t.types == 2]
    assert len(f) > 7 * 0.5 * A0 / t.spacing ** 2          # half of each cell's grid squares
    hexagon = tissue.build(n_wall=48)
    assert len(f) / 7 == pytest.approx(hexagon.count(2) * (hexagon.spacing / t.spacing) ** 2,
                                       rel=0.2)
    d, _ = cKDTree(w).query(f)
    assert d.min() >= 0.95 * t.spacing * (1 - 1e-9)
    for c in range(1, 8):
        fc = t.positions[(t.molecules == c) & (t.types == 2)]
        assert Path(walls(t)[c - 1]).contains_points(fc).all()
        # a square grid at the wall spacing
        assert cKDTree(fc).query(fc, k=2)[0][:, 1].min() == pytest.approx(t.spacing, rel=1e-9)
    assert t.masses[2] == pytest.approx(1000.0 * t.spacing ** 2 * 100e-6, rel=1e-14)
    assert t.masses[1] == pytest.approx(0.1 * 1000.0 * A0 * 100e-6 / 48, rel=1e-14)


def test_coefficients_pectin_share_and_hexagons_unchanged(tmp_path, built):
    t = built["plain"]
    text = coefficients.write_coefficients(t, tmp_path / "i.coeffs").read_text()
    assert f"variable pc_k_pectin_e equal v_pc_k_pectin_L*{t.pectin_share!r}\n" in text
    h = tissue.build(rings=1, n_wall=48)
    assert h.pectin_share is None
    text = coefficients.write_coefficients(h, tmp_path / "h.coeffs").read_text()
    assert f"variable pc_k_pectin_e equal v_pc_k_pectin_L*{h.side!r}/9\n" in text


# ------------------------------------------------------------------ LAMMPS -------------------

FLUID = cs.TISSUE_FLUID


def write(t, path):
    tissue.write_data(t, path)
    coefficients.write_coefficients(t, str(path) + ".coeffs")
    return path


@pytest.mark.parametrize("fluid", ["sph", "coarse"])
def test_lammps_reads_and_runs_zero_steps(tmp_path, lmp, fluid):
    """run 0 with fix plantcell/fluid (and fix plantcell/coarse): the cells it registers have
    the builder's wall polygon areas."""
    t = irregular.build_irregular(12, seed=4, regularity=3, elongation=1.2, orientation=10,
                                  spaces=0.03, n_wall=48, sph_cells=None if fluid == "sph" else [])
    data = write(t, tmp_path / "t.data")
    coarse = "fix coarse all plantcell/coarse damp 0.1\n" if fluid == "coarse" else ""
    pt.run_commands(lmp, cs.read_tissue_commands(data, contact="segment") + FLUID + coarse +
                    "fix nve all nve\nfix 2d all enforce2d\nrun 0\n")
    assert lmp.get_natoms() == len(t.positions)
    assert lmp.extract_global("nbonds") == len(t.bonds)
    assert lmp.extract_global("nangles") == len(t.angles)
    for c, w in enumerate(walls(t), start=1):
        assert cs.registry(lmp, "area", c) == pytest.approx(polygon_area(w), rel=1e-9)


def test_coarse_tissue_dries_200_steps(tmp_path, lmp):
    """20 coarse cells with the drying deck's fixes: 200 steps through X/X0 1.0 -> 0.8, no
    leak or intrusion, every cell's area within 5 % of its start."""
    t = irregular.build_irregular(20, seed=5, regularity=4, elongation=1.3, orientation=30,
                                  spaces=0.03, n_wall=48, sph_cells=[])
    data = write(t, tmp_path / "t.data")
    rows = cs.dry_coarse_tissue(lmp, data, tmp_path / "t.csv")
    x = lmp.numpy.extract_atom("x")[: lmp.extract_global("nlocal")]
    assert np.all(np.isfinite(x))
    for c, w in enumerate(walls(t), start=1):
        assert cs.registry(lmp, "area", c) == pytest.approx(polygon_area(w), rel=0.05)
    assert len(rows) == 2
    for r in rows:
        assert r["leaks"] == "0" and r["intrusions"] == "0"


# ------------------------------------------------------------------ the command line ---------

def run_tool(args, cwd):
    return pt.run_tool("tissue", args, cwd)


def test_cli_builds_and_prints_the_statistics(tmp_path):
    out = tmp_path / "t.data"
    proc = run_tool(["--voronoi", "30", "--seed", "3", "--regularity", "4", "--elongation", "1.3",
                     "--orientation", "30", "--spaces", "0.03", "--n-wall", "40", "--fluid",
                     "coarse", "--out", str(out)], ROOT / "tools")
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith(f"{out}: 30 cells, ") and " 0 fluid)" in lines[0]
    assert "elongation: mean" in proc.stdout and "spaces 0.0300 (requested 0.03)" in proc.stdout
    text = out.read_text()
    assert "v_pc_k_pectin_L*" in pathlib.Path(str(out) + ".coeffs").read_text()
    t = irregular.build_irregular(30, seed=3, regularity=4, elongation=1.3, orientation=30,
                                  spaces=0.03, n_wall=40, sph_cells=[])
    assert f"\n{len(t.positions)} atoms\n" in text and f"\n{len(t.bonds)} bonds\n" in text


# (arguments, option named, value named)
BAD = [
    ("--voronoi 0", "--voronoi", "0"),
    ("--voronoi -3", "--voronoi", "-3"),
    ("--voronoi 2.5", "--voronoi", "2.5"),
    ("--voronoi 1000000", "--voronoi", "1000000"),
    ("--voronoi 10 --elongation 0.5", "--elongation", "0.5"),
    ("--voronoi 10 --elongation 9", "--elongation", "9"),
    ("--voronoi 10 --spaces 0.3", "--spaces", "0.3"),
    ("--voronoi 10 --spaces -0.01", "--spaces", "-0.01"),
    ("--voronoi 10 --regularity -1", "--regularity", "-1"),
    ("--voronoi 10 --regularity nan", "--regularity", "nan"),
    ("--voronoi 10 --area-cv 0", "--area-cv", "0"),
    ("--voronoi 10 --area-cv 0.2 --regularity 3", "--area-cv", "0.2"),
    ("--voronoi 10 --seed -1", "--seed", "-1"),
    ("--voronoi 10 --orientation inf", "--orientation", "inf"),
    ("--voronoi 10 --n-wall 5", "--n-wall", "5"),
    ("--voronoi 10 --rings 2", "--voronoi", "--rings 2"),
    ("--voronoi 10 --slab 3x3", "--voronoi", "--slab 3x3"),
    ("--voronoi 5 --voids 5", "--voids", "5"),
    ("--voronoi 8 --fluid coarse --sph-cells 9", "--sph-cells", "9"),
    ("--voronoi 8 --sph-cells 2", "--sph-cells", "2"),
    ("--seed 3", "--seed", "3"),
    ("--rings 1 --spaces 0.1", "--spaces", "0.1"),
    ("--voronoi 30 --spaces 0.29 --regularity 20 --elongation 4 --fluid coarse", "--spaces", "0.29"),
    ("--voronoi 30 --n-wall 6 --regularity 0 --fluid coarse", "--n-wall", "6"),
    # irregular walls at 48 particles: elements up to 1.5 L0, too long for the particle contact
    ("--voronoi 10 --n-wall 48 --fluid coarse --contact particle", "--contact", "particle"),
]


@pytest.fixture(scope="module")
def bad_runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("irregular_cli")
    runs = pt.run_tools([("tissue", c[0].split() + ["--out", str(d / "never.data")]) for c in BAD],
                        ROOT / "tools")
    return d, dict(zip((c[0] for c in BAD), runs))


@pytest.mark.parametrize("case", BAD, ids=[c[0] for c in BAD])
def test_cli_bad_input_exits_2_with_one_line(bad_runs, case):
    d, runs = bad_runs
    args, option, value = case
    pt.assert_one_line_failure(runs[args], "tissue", option, value, d / "never.data")


def test_cli_hexagons_still_want_multiples_of_six(tmp_path):
    proc = run_tool(["--n-wall", "50", "--out", str(tmp_path / "x.data")], ROOT / "tools")
    assert proc.returncode == 2
    assert proc.stderr == ("plantcell.tissue: --n-wall: n_wall must be a positive multiple of 6 "
                           "up to 3000, got 50\n")
