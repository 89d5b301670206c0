"""compute plantcell/cell: per-cell shape metrics (area, equivalent diameter, perimeter,
roundness, elongation, compactness) of wall-only cells with exact answers, and bad input."""

import math

import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI


def polygon_cell(lmp, points):
    """A wall-only cell on the given counter-clockwise polygon, fix + compute, run 0."""
    pt.run_commands(lmp, scenes.box_commands(SI, 200e-6, ntypes=2))
    for x, y in points:
        lmp.command(f"create_atoms 1 single {x!r} {y!r} 0 units box")
    n = len(points)
    lmp.command(f"set atom 1*{n} mol 1")
    for k in range(n):
        lmp.command(f"create_bonds single/bond 1 {k + 1} {(k + 1) % n + 1} special no")
    pt.run_commands(lmp, """
special_bonds lj 1 1 1
mass * 1e-12
bond_style zero
bond_coeff 1
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 0 height 1e-4
compute cell all plantcell/cell
run 0 post no
""")
    return [lmp.extract_compute("cell", 0, 2)[0][k] for k in range(6)]   # A D P R EL C


def test_regular_hexagon_exact(lmp):
    s = 60e-6
    pts = [(s * math.cos(k * math.pi / 3), s * math.sin(k * math.pi / 3)) for k in range(6)]
    a, d, p, r, el, c = polygon_cell(lmp, pts)
    area = 1.5 * math.sqrt(3) * s * s
    assert a == pytest.approx(area, rel=1e-13)
    assert p == pytest.approx(6 * s, rel=1e-13)
    assert r == pytest.approx(math.pi * math.sqrt(3) / 6, rel=1e-13)
    assert el == pytest.approx(1.0, rel=1e-12)
    major = 4 * s * math.sqrt(5 / 24)      # <x^2> = 5 s^2 / 24 for the hexagon
    assert c == pytest.approx(math.sqrt(4 * area / math.pi) / major, rel=1e-12)
    assert d == pytest.approx(math.sqrt(4 * area / math.pi), rel=1e-13)


def test_square_and_rectangle_exact(lmp):
    a = 50e-6
    pts = [(0, 0), (a, 0), (a, a), (0, a)]
    area, d, p, r, el, c = polygon_cell(lmp, pts)
    assert (area, p, r, el) == pytest.approx((a * a, 4 * a, math.pi / 4, 1.0), rel=1e-12)
    assert c == pytest.approx(math.sqrt(4 / math.pi) / (4 / math.sqrt(12)), rel=1e-12)
    rect = pt.new_lammps()
    try:
        _, _, _, _, el2, _ = polygon_cell(rect, [(0, 0), (2 * a, 0), (2 * a, a), (0, a)])
    finally:
        rect.close()
    assert el2 == pytest.approx(2.0, rel=1e-12)


@pytest.mark.parametrize("n", [12, 48, 384])
def test_regular_ngon_approaches_circle(lmp, n):
    rad = 70e-6
    pts = [(rad * math.cos(2 * math.pi * k / n), rad * math.sin(2 * math.pi * k / n)) for k in range(n)]
    a, d, p, r, el, c = polygon_cell(lmp, pts)
    assert r == pytest.approx(math.pi / (n * math.tan(math.pi / n)), rel=1e-12)
    assert abs(1 - r) < 10.0 / n ** 2 and el == pytest.approx(1.0, abs=1e-9)
    assert abs(1 - c) < 10.0 / n ** 2


def test_compute_bad_input():
    setup = scenes.box_commands(SI, 50e-6, ntypes=2) + \
        "create_atoms 1 single 0 0 0 units box\nset atom 1 mol 1\n"
    pt.assert_fails("compute c all plantcell/cell", "needs fix plantcell/fluid", setup=setup)
    pt.assert_fails("fix d all plantcell/fluid wall 1 fluid 2 turgor 2e5 height "
                    "1e-4\ncompute c all plantcell/cell extra", "takes no arguments", setup=setup)
