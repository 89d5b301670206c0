"""The wrinkling measures of tools/plantcell/wrinkle.py: solidity and inward folds, on shapes
with exact answers and on a dump LAMMPS writes of a built tissue."""

import math

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell import tissue, wrinkle
from plantcell.dump import frames as dump_frames
from plantcell.scenes import cell as cs


def ring(r, n=96):
    t = 2 * math.pi * np.arange(n) / n
    return np.column_stack([r(t) * np.cos(t), r(t) * np.sin(t)])


def test_convex_shapes_have_solidity_one_and_no_folds():
    hexagon = np.array(tissue.hexagon_vertices(1.0))
    assert wrinkle.wall_measures(hexagon) == (pytest.approx(1.0, abs=1e-14), 0)
    wall = np.array(tissue.wall_points(tissue.hexagon_side(150e-6), 96))
    assert wrinkle.wall_measures(wall) == (pytest.approx(1.0, abs=1e-12), 0)
    s, f = wrinkle.wall_measures(ring(lambda t: 1.0 + 0.0 * t))
    assert (s, f) == (pytest.approx(1.0, abs=1e-14), 0)


def test_square_with_a_notch():
    """(0,0) (2,0) (2,2) (1,1) (0,2): area 3, hull the square of area 4, one fold of 90 deg."""
    p = np.array([(0, 0), (2, 0), (2, 2), (1, 1), (0, 2)], dtype=float)
    assert wrinkle.polygon_area(p) == pytest.approx(3.0, rel=1e-15)
    assert wrinkle.polygon_area(wrinkle.convex_hull(p)) == pytest.approx(4.0, rel=1e-15)
    assert wrinkle.wall_measures(p) == (pytest.approx(0.75, rel=1e-15), 1)
    assert wrinkle.folds(p, fold_deg=91.0) == 0           # 90 deg is not enough for 91
    assert wrinkle.turning_angles(p).sum() == pytest.approx(2 * math.pi, rel=1e-14)


@pytest.mark.parametrize("k,deep", [(3, False), (5, False), (8, True), (12, True)])
def test_sinusoidal_wall_has_one_fold_per_wave(k, deep):
    """r = 1 + 0.05 cos(k t) is concave near its troughs when 0.05 k^2 > 0.95 (k >= 5): k
    concave stretches; those of k = 5 turn inwards by 3 deg only, below the default 10 deg of
    a fold, those of k = 8 by 24 deg. A 3-wave wall is convex (solidity 1)."""
    p = ring(lambda t: 1.0 + 0.05 * np.cos(k * t), n=384)
    concave = 0.05 * k * k > 0.95
    assert wrinkle.folds(p, fold_deg=0.0) == (k if concave else 0)
    s, f = wrinkle.wall_measures(p)
    assert f == (k if deep else 0)
    assert (s < 1.0 - 1e-3) == concave


def test_dump_of_a_built_tissue(tmp_path, lmp):
    """LAMMPS writes the builder's 7-cell tissue (6 digits, as the examples dump): every wall
    is convex to that precision, with no folds."""
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=1)
    dump = tmp_path / "t.dump"
    pt.run_commands(lmp, cs.read_tissue_commands(data) +
                    f"write_dump all custom {dump} id mol type x y z modify sort id\n")
    frames = list(dump_frames(dump))
    assert [f[0] for f in frames] == [0]
    m = wrinkle.frame_measures(frames[0][1])
    assert sorted(m) == list(range(1, 8))
    for s, f in m.values():
        assert s == pytest.approx(1.0, abs=1e-5) and f == 0
