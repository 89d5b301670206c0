"""The micrograph tissue builder (tools/plantcell/micrograph.py, ``python3 -m plantcell.tissue
--micrograph LABELS --pixel-size M``) on the test label image tests/data/apple-labels.png (made
by tests/data/make_labels.py: 30 cells at 5 um per pixel, 3 of them cut by the image's edge).
Expected values come from scikit-image's ``regionprops`` and plain numpy on the same image: each
built outline's area, centroid, second moments (so elongation and orientation) and perimeter;
which cells touch; which cells the edge cuts. Then the builder's own rules (pectin pairs T_p
long, wall spacing, walls that do not overlap), LAMMPS reading and drying the tissue, and bad
input."""

import csv
import math
import pathlib

import numpy as np
import pytest
from matplotlib.path import Path
from scipy.spatial import cKDTree

measure = pytest.importorskip("skimage.measure")
io = pytest.importorskip("skimage.io")

from plantcell import micrograph, tissue        # noqa: E402
from plantcell import coefficients               # noqa: E402
from plantcell import testing as pt              # noqa: E402
from plantcell.irregular import shape            # noqa: E402
from plantcell.scenes import cell as cs          # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
IMAGE = ROOT / "tests" / "data" / "apple-labels.png"
PIXEL = 5e-6
T_P = 8e-6


@pytest.fixture(scope="module")
def image():
    return io.imread(str(IMAGE))


@pytest.fixture(scope="module")
def built():
    return micrograph.build_micrograph(IMAGE, PIXEL, n_wall=48, sph_cells=[])


def walls(t):
    return [t.positions[(t.molecules == c) & (t.types == 1)] for c in range(1, t.ncell + 1)]


def moments(poly):
    """Area, centroid and covariance of a polygon (any orientation), plain numpy."""
    p = np.asarray(poly, float)
    x, y = p[:, 0] - p[:, 0].mean(), p[:, 1] - p[:, 1].mean()
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    a = cr.sum() / 2
    cx, cy = ((x + x1) * cr).sum() / (6 * a), ((y + y1) * cr).sum() / (6 * a)
    sxx = ((x * x + x * x1 + x1 * x1) * cr).sum() / (12 * a) - cx * cx
    syy = ((y * y + y * y1 + y1 * y1) * cr).sum() / (12 * a) - cy * cy
    sxy = ((x * y1 + 2 * x * y + 2 * x1 * y1 + x1 * y) * cr).sum() / (24 * a) - cx * cy
    return abs(a), (cx + p[:, 0].mean(), cy + p[:, 1].mean()), np.array([[sxx, sxy], [sxy, syy]])


# ------------------------------------------------------------------ against regionprops ------

def test_cells_and_the_ones_the_edge_cuts(built, image):
    """Every label but those with a pixel on the image's edge becomes a cell, once."""
    edge = set(np.unique(np.concatenate([image[0], image[-1], image[:, 0], image[:, -1]])))
    edge.discard(0)
    all_labels = set(np.unique(image)) - {0}
    assert len(all_labels) == 30 and len(edge) == 3
    assert sorted(built.stats["labels"]) == sorted(all_labels - edge)
    assert set(built.stats["dropped"]) == edge
    kept = micrograph.build_micrograph(IMAGE, PIXEL, n_wall=48, sph_cells=[], keep_border=True)
    assert kept.ncell == 30


def test_outlines_match_regionprops(built, image):
    """Each outline (pixels, the image's frame) against regionprops of its label: area within
    0.5 %, centroid within 0.1 pixel, second moments within 1 % of the major one (pixel
    moments + 1/12, a pixel's own), so elongation within 1 % and orientation within 1 deg;
    perimeter within 4 % (regionprops' own estimate of the length of a pixel boundary). The
    cells are about 30 pixels across: the smoothing (1 pixel) and simplification (0.25)
    make the remaining difference (0 for a staircase outline, smooth 0, tolerance 0)."""
    props = {p.label: p for p in measure.regionprops(image)}
    worst = dict(area=0.0, centroid=0.0, cov=0.0, el=0.0, angle=0.0, perimeter=0.0)
    for lab, outline in zip(built.stats["labels"], built.stats["outlines_px"]):
        pr = props[lab]
        a, (cx, cy), cov = moments(outline)
        # regionprops works in (row, col) of pixel centres; the outline in (x = col, y = row)
        # of pixel corners: a pixel's centre is at (col + 0.5, row + 0.5)
        r0, c0 = pr.centroid
        mu = pr.moments_central
        cov_img = np.array([[mu[0, 2], mu[1, 1]], [mu[1, 1], mu[2, 0]]]) / mu[0, 0] + np.eye(2) / 12
        ev, vec = np.linalg.eigh(cov)
        ev_i, vec_i = np.linalg.eigh(cov_img)
        angle = abs(math.remainder(math.atan2(vec[1, 1], vec[0, 1]) -
                                   math.atan2(vec_i[1, 1], vec_i[0, 1]), math.pi))
        per = np.hypot(*(np.roll(outline, -1, axis=0) - outline).T).sum()
        worst["area"] = max(worst["area"], abs(a / pr.area - 1))
        worst["centroid"] = max(worst["centroid"], math.hypot(cx - 0.5 - c0, cy - 0.5 - r0))
        worst["cov"] = max(worst["cov"], np.abs(cov - cov_img).max() / ev_i[1])
        worst["el"] = max(worst["el"], abs(math.sqrt(ev[1] / ev[0]) /
                                           math.sqrt(ev_i[1] / ev_i[0]) - 1))
        if ev_i[1] > 1.1 * ev_i[0]:         # an orientation to compare
            worst["angle"] = max(worst["angle"], math.degrees(angle))
        worst["perimeter"] = max(worst["perimeter"], abs(per / pr.perimeter - 1))
    assert worst["area"] < 0.005, worst
    assert worst["centroid"] < 0.1, worst
    assert worst["cov"] < 0.01, worst
    assert worst["el"] < 0.01, worst
    assert worst["angle"] < 1.0, worst
    assert worst["perimeter"] < 0.04, worst


def test_unsmoothed_outlines_are_the_pixel_boundaries(image):
    """With smooth 0 and tolerance 0 each outline is its label's pixel boundary: area, centroid
    and second moments those of regionprops to round-off, perimeter the number of pixel edges
    between the label and the rest (numpy). (Pixels of 50 um: the staircase's steps are longer
    than the pectin gap, so the walls can be set inside it.)"""
    t = micrograph.build_micrograph(image, 50e-6, smooth=0, tolerance=0, n_wall=96, sph_cells=[])
    for lab, outline in zip(t.stats["labels"], t.stats["outlines_px"]):
        pr = measure.regionprops((image == lab).astype(np.uint8))[0]
        a, (cx, cy), cov = moments(outline)
        mu = pr.moments_central
        cov_img = np.array([[mu[0, 2], mu[1, 1]], [mu[1, 1], mu[2, 0]]]) / mu[0, 0] + np.eye(2) / 12
        assert a == pytest.approx(pr.area, rel=1e-12)
        assert (cy - 0.5, cx - 0.5) == pytest.approx(pr.centroid, abs=1e-9)
        assert np.abs(cov - cov_img).max() < 1e-9 * cov_img.max()
        m = np.pad(image == lab, 1)
        edges = np.count_nonzero(m[:, 1:] != m[:, :-1]) + np.count_nonzero(m[1:, :] != m[:-1, :])
        per = np.hypot(*(np.roll(outline, -1, axis=0) - outline).T).sum()
        assert per == pytest.approx(edges, rel=1e-12)


def test_walls_are_the_outlines_t_p_2_inside(built):
    """The wall polygon's area is the outline's less about P T_p/2 (an offset curve: A - P h
    + O(h^2)), within 3 %."""
    h = T_P / 2
    for c, w in enumerate(walls(built)):
        o = np.asarray(built.outlines[c])
        a_o, p_o = shape(o)["area"], shape(o)["perimeter"]
        assert shape(w)["area"] == pytest.approx(a_o - p_o * h, rel=0.03), c + 1


def test_neighbours_are_the_touching_labels(built, image):
    """Pectin bonds join exactly the cells whose labels touch in the image (4-neighbour pixel
    adjacency, numpy) along more than 3 wall spacings; none joins cells that do not touch."""
    a, b = image[:, :-1].ravel(), image[:, 1:].ravel()
    c, d = image[:-1, :].ravel(), image[1:, :].ravel()
    lo = np.concatenate([np.minimum(a, b), np.minimum(c, d)])
    hi = np.concatenate([np.maximum(a, b), np.maximum(c, d)])
    sel = (lo > 0) & (lo != hi)
    pairs, counts = np.unique(np.column_stack([lo[sel], hi[sel]]), axis=0, return_counts=True)
    touch = {(int(p), int(q)): n * PIXEL for (p, q), n in zip(pairs, counts)}
    lab = {c: int(lab_) for c, lab_ in enumerate(built.stats["labels"], start=1)}
    bonded = set()
    for typ, i, j in built.bonds:
        if typ == 2:
            p, q = lab[built.molecules[i - 1]], lab[built.molecules[j - 1]]
            bonded.add((min(p, q), max(p, q)))
    kept = set(lab.values())
    long_faces = {k for k, length in touch.items() if length > 3 * built.spacing
                  and k[0] in kept and k[1] in kept}
    assert long_faces <= bonded
    assert bonded <= set(touch)
    assert len(long_faces) > 40


def test_pectin_exactly_t_p_spacing_and_no_overlap(built):
    t = built
    for typ, i, j in t.bonds:
        if typ == 2:
            assert t.molecules[i - 1] != t.molecules[j - 1]
            assert np.hypot(*(t.positions[i - 1] - t.positions[j - 1])) == pytest.approx(T_P, rel=1e-9)
    w = walls(t)
    for x in w:
        gaps = np.hypot(*(np.roll(x, -1, axis=0) - x).T) / t.spacing
        assert 0.5 - 1e-9 <= gaps.min() and gaps.max() <= 1.5 + 1e-9
    paths = [Path(x) for x in w]
    for i in range(t.ncell):
        for j in range(t.ncell):
            if i != j:
                assert not paths[j].contains_points(w[i]).any(), (i + 1, j + 1)
    pairs = cKDTree(t.positions).query_pairs(T_P * (1 - 1e-9), output_type="ndarray")
    if len(pairs):
        assert np.all(t.molecules[pairs[:, 0]] == t.molecules[pairs[:, 1]])
    assert t.stats["wall_particles"][1] == pytest.approx(48, rel=0.05)


def test_sph_fluid_inside_its_walls_and_clear_of_them():
    """With SPH fluid in every cell: each fluid particle inside its own cell's wall polygon
    and 0.95 s from every wall particle; at least half of each cell's grid squares filled."""
    t = micrograph.build_micrograph(IMAGE, PIXEL, n_wall=48)
    wall, fluid = t.types == 1, t.types == 2
    d, _ = cKDTree(t.positions[wall]).query(t.positions[fluid])
    assert d.min() >= 0.95 * t.spacing * (1 - 1e-9)
    for c, w in enumerate(walls(t), start=1):
        f = t.positions[fluid & (t.molecules == c)]
        assert Path(w).contains_points(f).all(), c
        assert len(f) > 0.5 * shape(w)["area"] / t.spacing ** 2, c


def test_expand_closes_thin_lines_between_cells(image):
    """The same cells with a 1-pixel line of 0 drawn between every two labels (as a watershed
    with lines gives): without --expand no cell touches another (no pectin); with --expand 1
    every long face of the original image is bonded again."""
    lined = image.copy()
    edge = np.zeros(image.shape, bool)
    edge[:, 1:] |= (image[:, 1:] != image[:, :-1]) & (image[:, :-1] > 0)
    edge[1:, :] |= (image[1:, :] != image[:-1, :]) & (image[:-1, :] > 0)
    lined[edge & (image > 0)] = 0
    apart = micrograph.build_micrograph(lined, PIXEL, n_wall=48, sph_cells=[])
    assert not any(b[0] == 2 for b in apart.bonds)
    joined = micrograph.build_micrograph(lined, PIXEL, n_wall=48, sph_cells=[], expand=1)
    n_orig = sum(1 for b in micrograph.build_micrograph(image, PIXEL, n_wall=48,
                                                        sph_cells=[]).bonds if b[0] == 2)
    # growing into 0 also narrows the spaces (by a pixel on each side): more shared faces
    assert n_orig <= sum(1 for b in joined.bonds if b[0] == 2) < 1.2 * n_orig


def test_specks_are_dropped_and_holes_filled(image):
    img = image.copy()
    lab = int(img[img.shape[0] // 2, img.shape[1] // 2])
    rows, cols = np.nonzero(img == lab)
    r, c = int(rows.mean()), int(cols.mean())
    img[r - 1:r + 2, c - 1:c + 2] = 0                 # a hole: filled, the cell whole
    img[r + 5:r + 7, c + 5:c + 7] = 250               # a speck inside a cell: a cell in a cell
    with pytest.raises(tissue.BuildError, match=f"label 250 lies inside another cell "
                                                f"\\(label {lab} surrounds it\\)"):
        micrograph.build_micrograph(img, PIXEL, n_wall=48, sph_cells=[])
    img[r + 5:r + 7, c + 5:c + 7] = lab
    img[20, 3:5] = 251                                # a two-pixel speck in the background
    t = micrograph.build_micrograph(img, PIXEL, n_wall=48, sph_cells=[], keep_border=False)
    assert t.stats["dropped"][251].startswith("2 pixels, below 0.1 x the median")
    c_lab = t.stats["labels"].index(lab)
    a, _, _ = moments(t.stats["outlines_px"][c_lab])
    assert a == pytest.approx(np.count_nonzero(image == lab), rel=0.005)


# ------------------------------------------------------------------ LAMMPS -------------------

def write(t, path):
    tissue.write_data(t, path)
    coefficients.write_coefficients(t, str(path) + ".coeffs")
    return path


def test_lammps_reads_the_micrograph_tissue(tmp_path, lmp, built):
    """run 0: fix plantcell/fluid's cells have the builder's wall polygon areas."""
    data = write(built, tmp_path / "m.data")
    pt.run_commands(lmp, cs.read_tissue_commands(data, contact="segment") + cs.TISSUE_FLUID +
                    "fix coarse all plantcell/coarse damp 0.1\nrun 0\n")
    assert lmp.get_natoms() == len(built.positions)
    for c, x in enumerate(walls(built), start=1):
        assert cs.registry(lmp, "area", c) == pytest.approx(shape(x)["area"], rel=1e-9)


def test_lammps_dries_the_micrograph_tissue_200_steps(tmp_path, lmp, built):
    """Coarse cells with the drying deck's fixes, 200 steps through X/X0 1.0 -> 0.8: no leak
    or intrusion, every cell's area within 5 % of its start."""
    rows = cs.dry_coarse_tissue(lmp, write(built, tmp_path / "m.data"), tmp_path / "m.csv")
    x = lmp.numpy.extract_atom("x")[: lmp.extract_global("nlocal")]
    assert np.all(np.isfinite(x))
    for c, wc in enumerate(walls(built), start=1):
        assert cs.registry(lmp, "area", c) == pytest.approx(shape(wc)["area"], rel=0.05)
    assert len(rows) == 2
    for r in rows:
        assert r["leaks"] == "0" and r["intrusions"] == "0"


def test_the_shared_deck_runs_a_micrograph(tmp_path):
    """examples/common/drying.in with -var micrograph: the image's file name (with '.' and
    '-', no word LAMMPS' if can compare) reaches the builder and the deck's choices; 40 steps
    of the first state: a row per cell, every cell coarse (the deck's fluid coarse)."""
    deck = pt.shared_deck(name="m", micrograph=IMAGE, micrograph_args=f"--pixel-size {PIXEL!r}",
                          nwall=48, fluid="coarse", images="no", states="1.0", nstates=1,
                          steps=40, steady_tol=0)
    pt.run_deck_mpi(deck, tmp_path, 1, dump=None)
    rows = list(csv.DictReader(open(tmp_path / "m.csv.cells")))
    ncell = micrograph.build_micrograph(IMAGE, PIXEL, n_wall=48, sph_cells=[]).ncell
    assert len(rows) == ncell and {r["model"] for r in rows} == {"coarse"}


# ------------------------------------------------------------------ the command line ---------

def test_cli_builds_and_prints_the_statistics(tmp_path):
    out = tmp_path / "m.data"
    proc = pt.run_tool("tissue", ["--micrograph", str(IMAGE), "--pixel-size", "5e-6", "--n-wall",
                                  "48", "--fluid", "coarse", "--out", str(out)], ROOT / "tools")
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    assert proc.stdout.startswith(f"{out}: 27 cells, ")
    assert "dropped 3 cut by the edge, 0 specks" in proc.stdout
    assert "v_pc_k_pectin_L*" in pathlib.Path(str(out) + ".coeffs").read_text()


def _bad_images(d):
    """Image files that are not label images: colour, negative, fractional, all background,
    a cell inside another one."""
    rgb = np.zeros((20, 20, 3), np.uint8)
    rgb[5:10, 5:10] = (255, 0, 0)
    io.imsave(d / "rgb.png", rgb, check_contrast=False)
    io.imsave(d / "zero.png", np.zeros((20, 20), np.uint8), check_contrast=False)
    neg = np.zeros((20, 20), np.int16)
    neg[5:10, 5:10] = -3
    io.imsave(d / "neg.tif", neg, check_contrast=False)
    frac = np.zeros((20, 20), np.float32)
    frac[5:10, 5:10] = 1.5
    io.imsave(d / "frac.tif", frac, check_contrast=False)
    ring = np.zeros((40, 40), np.uint8)
    ring[5:35, 5:35] = 4
    ring[15:25, 15:25] = 9
    io.imsave(d / "ring.png", ring, check_contrast=False)


# (arguments, option named, value or words named)
BAD = [
    ("--micrograph {d}/none.png --pixel-size 1e-6", "--micrograph", "no such file"),
    ("--micrograph {img}", "--pixel-size", "needs the pixel size"),
    ("--micrograph {img} --pixel-size 0", "--pixel-size", "0"),
    ("--micrograph {img} --pixel-size -1e-6", "--pixel-size", "-1e-6"),
    ("--micrograph {img} --pixel-size nan", "--pixel-size", "nan"),
    ("--micrograph {img} --pixel-size 5e-6 --smooth -1", "--smooth", "-1"),
    ("--micrograph {img} --pixel-size 5e-6 --tolerance 20", "--tolerance", "20"),
    ("--micrograph {img} --pixel-size 5e-6 --expand 1.5", "--expand", "1.5"),
    ("--micrograph {img} --pixel-size 5e-6 --min-area 1", "--min-area", "1"),
    ("--micrograph {img} --pixel-size 5e-6 --voronoi 3", "--voronoi", "--voronoi"),
    ("--micrograph {img} --pixel-size 5e-6 --rings 2", "--rings", "--rings"),
    ("--micrograph {img} --pixel-size 5e-6 --seed 3", "--seed", "3"),
    ("--pixel-size 5e-6", "--pixel-size", "needs --micrograph"),
    ("--micrograph {img} --pixel-size 5e-6 --fluid coarse --sph-cells 40", "--sph-cells", "40"),
    ("--micrograph {d}/rgb.png --pixel-size 1e-6", "--micrograph", "not colours"),
    ("--micrograph {d}/zero.png --pixel-size 1e-6", "--micrograph", "no cell"),
    ("--micrograph {d}/neg.tif --pixel-size 1e-6", "--micrograph", "negative label -3"),
    ("--micrograph {d}/frac.tif --pixel-size 1e-6", "--micrograph", "not whole numbers"),
    ("--micrograph {d}/ring.png --pixel-size 5e-6", "--micrograph",
     "label 9 lies inside another cell (label 4 surrounds it)"),
    # 1 nm pixels: cells of about 30 nm, far thinner than the pectin gap
    ("--micrograph {img} --pixel-size 1e-9", "--pectin-gap", "too thin"),
]


@pytest.fixture(scope="module")
def bad_runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("micrograph_cli")
    _bad_images(d)
    runs = pt.run_tools([("tissue", c[0].format(d=d, img=IMAGE).split() +
                          ["--out", str(d / "never.data")]) for c in BAD], ROOT / "tools")
    return d, dict(zip((c[0] for c in BAD), runs))


@pytest.mark.parametrize("case", BAD, ids=[c[0].split("{")[0] + c[1] for c in BAD])
def test_cli_bad_input_exits_2_with_one_line(bad_runs, case):
    d, runs = bad_runs
    args, option, value = case
    pt.assert_one_line_failure(runs[args], "tissue", option, value, d / "never.data")
