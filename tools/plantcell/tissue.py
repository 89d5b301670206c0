"""Hexagonal plant-tissue builder for PLANTCELL (LAMMPS data file + coefficient include).

Cells are regular hexagons (flat top) whose area equals that of a circle of diameter D0, laid
out in rings around a centre cell (1, 7, 19, 37 cells for 0-3 rings) with a pectin gap T_p
between neighbouring walls; cells may be removed to make voids. Each cell has N_w wall
particles evenly spaced along its perimeter (N_w divisible by 6, so a particle sits on every
corner) and fluid particles on a triangular lattice of the same area per particle (or a square
grid at the same spacing, ``lattice="square"``).

Numbering and types: cell c is molecule c; its wall particles have consecutive atom IDs running
counter-clockwise (fix plantcell/drying relies on this), followed by its fluid particles.
Atom types: 1 wall, 2 fluid. Bond types: 1 wall element (k -> k+1), 2 pectin. Angle type 1:
bending (k-1, k, k+1).

Pectin pairing rule: two neighbouring cells have parallel facing edges whose particles lie
exactly opposite each other, T_p apart; each such pair gets a pectin bond. A corner particle
ends two edges and so is paired across each of them: at a triple junction the three corner
particles are joined pairwise (three bonds).

    python3 -m plantcell.tissue --rings 2 --out tissue19.data

The command line checks its arguments (bounds, a writable --out) before any work and reports
bad input in one line with exit status 2; above 100,000 particles it prints the size and
memory the tissue needs before building it (``--estimate`` prints that only), and it refuses
more than 50 million particles, or more memory than the machine has free, unless ``--force``.
"""

import math
import operator
import pathlib
import sys
from dataclasses import dataclass, field

import numpy as np


# command-line limits: --rings and --n-wall bounds, the size above which the estimate is
# printed first and the size refused without --force
MAX_RINGS = 10000
MAX_N_WALL = 3000
ESTIMATE_ABOVE = 100_000
MAX_PARTICLES = 50_000_000

# bytes per particle: the builder's Python lists and arrays (measured about 350 at the peak,
# while writing the data file) and a LAMMPS run (about 1 KiB with neighbour lists)
BUILDER_BYTES = 400
LAMMPS_BYTES = 1024


# axial directions of the six neighbours of a flat-top hexagon cell
_AXIAL = [(1, 0), (0, 1), (-1, 1), (-1, 0), (0, -1), (1, -1)]

# The hexagonal cells' wall-fluid contact ('length' formulation, plantcell.coefficients) and
# fluid fill, in wall spacings L0. The contact's range: the least that holds the fluid in with
# a margin (measured at 24 wall particles per cell: 0.6 leaks in a steady state, 0.7 in the
# state change of tests/python/test_fix_drying.py, 0.85 in none); the paper's one spacing
# keeps the fluid about a spacing inside the wall line, so the turgor acts on a smaller
# radius than the wall's. The clearance of the triangular lattice: its fill of the fresh cell
# (24 wall particles: 37 fluid particles at 0.7, 27 at 0.75-0.95). Together: the dried single
# cell's A/A0 within 0.12 % (24) and 0.07 % (48) of its closed form, against 0.78 % and 0.13 %
# with the square grid at 0.95 and one spacing. The fluid starts inside the range: the first
# steps push it off the wall.
WALL_FLUID_RANGE = 0.85
FLUID_CLEARANCE = 0.7
LATTICES = ("hex", "square")


def fluid_defaults(formulation="length"):
    """The hexagonal builder's fluid (lattice, clearance) for a formulation of the wall laws:
    the triangular lattice at FLUID_CLEARANCE, or with 'paper' PLANTCELL 0.1's square grid at
    0.95 spacings (the model that reproduces the paper's numbers)."""
    return ("square", 0.95) if formulation == "paper" else ("hex", FLUID_CLEARANCE)


class BuildError(ValueError):
    """A build parameter out of range; ``parameter`` is the keyword of :func:`build` at fault
    (the command line names the matching option)."""

    def __init__(self, parameter, message):
        super().__init__(message)
        self.parameter = parameter


@dataclass
class Tissue:
    """A built tissue. Lengths in metres, masses in kg (SI)."""

    positions: np.ndarray          # (N, 2)
    types: np.ndarray              # (N,) 1 wall, 2 fluid
    molecules: np.ndarray          # (N,) cell IDs 1..ncell
    bonds: list                    # (type, id1, id2), 1-based IDs
    angles: list                   # (type, id1, id2, id3)
    masses: dict                   # type -> mass
    spacing: float                 # wall particle spacing L0 (= fluid grid spacing)
    side: float                    # hexagon side
    centres: np.ndarray            # (ncell, 2)
    rings: dict = field(default_factory=dict)   # cell ID -> ring index (0 = centre)
    pectin_gap: float = 8e-6       # T_p
    # irregular tissues (plantcell.irregular), None for hexagons: metres of shared wall per
    # pectin bond (the include's pectin stiffness per bond), each cell's outline (its polygon
    # with its half of the pectin layer), the area of the tissue's disc, achieved statistics
    pectin_share: float = None
    outlines: list = None
    region_area: float = None
    stats: dict = None

    @property
    def ncell(self):
        return len(self.centres)

    def internal_cells(self):
        """Cell IDs without the outermost ring (all cells of a single-ring-free tissue)."""
        outer = max(self.rings.values()) if self.rings else 0
        cells = [c for c, k in sorted(self.rings.items()) if k < outer]
        return cells or sorted(self.rings)

    def count(self, atom_type, cell=None):
        sel = self.types == atom_type
        if cell is not None:
            sel &= self.molecules == cell
        return int(sel.sum())


def hexagon_side(diameter):
    """Side of the regular hexagon whose area equals that of a circle of ``diameter``."""
    area = math.pi * diameter ** 2 / 4.0
    return math.sqrt(2.0 * area / (3.0 * math.sqrt(3.0)))


def hexagon_vertices(side, centre=(0.0, 0.0)):
    """Vertices of a flat-top hexagon, counter-clockwise from angle 0."""
    ang = np.arange(6) * math.pi / 3.0
    return np.column_stack([centre[0] + side * np.cos(ang), centre[1] + side * np.sin(ang)])


def wall_points(side, n_wall, centre=(0.0, 0.0)):
    """``n_wall`` points evenly spaced counter-clockwise along the hexagon, one on each corner."""
    if n_wall % 6 != 0 or n_wall < 6:
        raise BuildError("n_wall", f"n_wall must be a positive multiple of 6, got {n_wall}")
    v = hexagon_vertices(side, centre)
    per = n_wall // 6
    pts = []
    for k in range(6):
        a, b = v[k], v[(k + 1) % 6]
        for j in range(per):
            pts.append(a + (b - a) * j / per)
    return np.array(pts)


def inside_hexagon(points, side, centre, margin):
    """Points at least ``margin`` inside a flat-top hexagon."""
    p = points - np.asarray(centre)
    apothem = side * math.sqrt(3.0) / 2.0
    normals = np.array([[math.cos(a), math.sin(a)] for a in (np.arange(6) * math.pi / 3 + math.pi / 6)])
    d = p @ normals.T
    return np.all(d <= apothem - margin, axis=1)


def lattice_grids(lattice, spacing, extent):
    """The candidate fluid lattices of :func:`fluid_points` about the origin, each an (n, 2)
    array covering a square of half-width ``extent``, one fluid particle per area spacing^2
    (the particle mass rho0 spacing^2 Z0 is the same on both lattices).

    ``"hex"``: a triangular lattice of nearest distance spacing sqrt(2/sqrt(3)) (1.0746
    spacings), one row along x, centred on a lattice point (6-fold symmetric about the cell's
    centre, like the hexagonal cell) or on a triangle's centre (3-fold); either way the fresh
    fluid's second moments are isotropic and it holds the cell round. ``"square"``: the grid
    of pitch spacing centred between four points or on one (2-fold in a hexagon: 28 fluid
    particles hold the 24-particle cell at EL 1.11)."""
    if lattice == "hex":
        d = spacing * math.sqrt(2.0 / math.sqrt(3.0))
        a1, a2 = np.array([d, 0.0]), np.array([0.5 * d, 0.5 * math.sqrt(3.0) * d])
        offsets, n = ((0.0, 0.0), (1.0 / 3.0, 1.0 / 3.0)), int(math.ceil(2.0 * extent / d)) + 2
    elif lattice == "square":
        a1, a2 = np.array([spacing, 0.0]), np.array([0.0, spacing])
        offsets, n = ((0.5, 0.5), (0.0, 0.0)), int(math.ceil(extent / spacing)) + 2
    else:
        raise BuildError("lattice", f"fluid lattice must be one of {', '.join(LATTICES)}, "
                                    f"got {lattice!r}")
    grids = []
    for oi, oj in offsets:
        i, j = np.meshgrid(np.arange(-n, n + 1) + oi, np.arange(-n, n + 1) + oj)
        grids.append(np.outer(i.ravel(), a1) + np.outer(j.ravel(), a2))
    return grids


def fluid_points(side, spacing, centre=(0.0, 0.0), clearance=FLUID_CLEARANCE, wall=None,
                 lattice="hex"):
    """Fluid points on a lattice (:func:`lattice_grids`: ``"hex"``, the default, or
    ``"square"``) inside the hexagon.

    Each candidate lattice, centred on the cell, is cut at a distance from the wall line; of
    the candidates the one with the most points is taken whose every point keeps at least
    ``clearance`` x spacing from every wall particle. The default FLUID_CLEARANCE = 0.7 fills
    the cell closer to its wall than the wall-fluid range (WALL_FLUID_RANGE = 0.85 spacings;
    pair plantcell/lj balances the turgor near r0/r = 1.1), so the first steps push the outer
    fluid off the wall; it gives 37 / 147 / 631 fluid particles for cells of 24 / 48 / 96 wall
    particles (the paper packs 656 in its 96-particle cell, half a spacing from the wall). The
    paper formulation's square grid at 0.95, which keeps the fluid outside its range of one
    spacing at the start, gives 28 / 128 / 588.

    The margins from the wall line are tried in steps of 0.01 spacing up to 1.5; the smallest
    that keeps clear is found by bisection (a larger margin keeps a subset of the points), and
    only the points near the wall line are measured, so a fine wall (thousands of particles)
    costs little time and memory.
    """
    if wall is None:
        raise ValueError("fluid_points needs the wall particle positions")
    wall = np.asarray(wall, dtype=float)
    apothem = side * math.sqrt(3.0) / 2.0
    normals = np.array([[math.cos(a), math.sin(a)] for a in (np.arange(6) * math.pi / 3 + math.pi / 6)])
    limit = clearance * spacing * (1 - 1e-9)
    tol = 1e-9 * apothem       # how far off the hexagon's lines a wall particle may lie
    on_lines = len(wall) == 0 or bool(
        np.min(np.max((wall - np.asarray(centre)) @ normals.T, axis=1)) >= apothem - tol)
    best = None
    for grid in lattice_grids(lattice, spacing, side):
        grid = grid + np.asarray(centre)
        # the test of inside_hexagon, for every margin at once: the largest projection
        reach = np.max((grid - np.asarray(centre)) @ normals.T, axis=1)
        margins = np.linspace(0.0, 1.5, 151) * spacing

        def inside(margin):
            return reach <= apothem - margin

        def near(mask):
            # a point inside, at least `limit` from the hexagon's lines, is that far from every
            # wall particle on or outside them: only the band along the wall is measured
            return grid[mask & (apothem - reach < limit + 2 * tol)] if on_lines else grid[mask]

        sel = fill_clear_of(grid, inside, near, wall, limit, margins)
        if sel is not None and (best is None or len(sel) > len(best)):
            best = sel
    if best is None:
        raise BuildError("clearance", f"no fluid grid keeps {clearance} spacings from the wall")
    return best


def fill_clear_of(grid, inside, near, wall, limit, margins):
    """The grid points inside the cell at the smallest of ``margins`` from its wall lines that
    keeps every point ``limit`` from every wall particle, or None if none does. ``inside(m)``:
    the mask of the points at least m inside; ``near(mask)``: the points of a mask that need
    measuring. A larger margin keeps a subset of the points, so both tests are monotonic and
    bisection finds it (the hexagonal and the irregular builder's fluid)."""
    def clear(margin):
        return _clear_of(near(inside(margin)), wall, limit)

    def filled(k):
        return bool(np.any(inside(margins[k])))

    if not filled(0):
        return None
    last = len(margins) - 1               # the last margin with points
    if not filled(last):
        lo = 0
        while last - lo > 1:
            mid = (lo + last) // 2
            lo, last = (mid, last) if filled(mid) else (lo, mid)
        last = lo
    if not clear(margins[last]):
        return None
    lo, hi = -1, last                      # first clear margin in (lo, hi]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if clear(margins[mid]) else (mid, hi)
    return grid[inside(margins[hi])]


def _clear_of(points, wall, limit, chunk=1_000_000):
    """Whether every point is at least ``limit`` from every wall particle (in blocks of about
    ``chunk`` distances, so that the memory stays small for fine walls)."""
    if len(points) == 0 or len(wall) == 0:
        return True
    rows = max(1, chunk // len(wall))
    for k in range(0, len(points), rows):
        d = np.linalg.norm(points[k:k + rows, None, :] - wall[None, :, :], axis=2)
        if np.min(d) < limit:
            return False
    return True


def cell_layout(rings, voids=()):
    """Axial coordinates of the cells: ``rings`` rings around a centre; ``voids`` removed
    (indices into the ring-ordered list, 0 = centre). Returns [(q, r, ring)]."""
    cells = [(0, 0, 0)]
    for k in range(1, rings + 1):
        q, r = -k, k          # start in direction 4 (-1, +1) scaled by k... walk the ring
        q, r = _AXIAL[4][0] * k, _AXIAL[4][1] * k
        for side in range(6):
            for _ in range(k):
                cells.append((q, r, k))
                q += _AXIAL[side][0]
                r += _AXIAL[side][1]
    for v in voids:
        if not 0 <= v < len(cells):
            raise BuildError("voids", f"void index {v} outside 0-{len(cells) - 1}")
    gone = set(voids)
    return [c for i, c in enumerate(cells) if i not in gone]


def slab_layout(cols, rows, voids=()):
    """Axial coordinates of a rectangular slab of ``cols`` x ``rows`` cells (flat-top hexagons,
    columns offset by half a cell), row by row from the lower left; ``voids`` removed (indices
    into that order). Returns [(q, r, edge)]: edge 1 for the cells on the slab's border, 0
    inside (the builder's internal cells)."""
    cells = []
    for row in range(rows):
        for col in range(cols):
            edge = int(col in (0, cols - 1) or row in (0, rows - 1))
            cells.append((col, row - (col - (col & 1)) // 2, edge))
    gone = set(voids)
    return [c for i, c in enumerate(cells) if i not in gone]


def cell_count(rings):
    """Cells of ``rings`` full rings around the centre: 1, 7, 19, 37, ..."""
    return 3 * rings * (rings + 1) + 1


def axial(index):
    """Axial coordinates (q, r) and ring of the cell ``index`` of :func:`cell_layout`'s order
    (before voids are removed), without building the layout."""
    if index == 0:
        return 0, 0, 0
    k = max(1, (math.isqrt(12 * index - 3) - 3) // 6)
    while 3 * k * (k + 1) < index:
        k += 1
    while k > 1 and 3 * (k - 1) * k >= index:
        k -= 1
    side, step = divmod(index - (3 * k * (k - 1) + 1), k)
    q, r = _AXIAL[4][0] * k, _AXIAL[4][1] * k
    for s in range(side):
        q, r = q + _AXIAL[s][0] * k, r + _AXIAL[s][1] * k
    return q + _AXIAL[side][0] * step, r + _AXIAL[side][1] * step, k


def _hex_distance(q, r):
    return max(abs(q), abs(r), abs(q + r))


def _positive_finite(name, value):
    try:
        ok = value > 0 and math.isfinite(value)
    except TypeError:
        ok = False
    if not ok:
        raise BuildError(name, f"{name} must be > 0 and finite, got {value!r}")


def check(rings=0, diameter=150e-6, n_wall=96, clearance=FLUID_CLEARANCE, pectin_gap=8e-6,
          voids=(), height=100e-6, rho0=1000.0, wall_mass_fraction=0.1, slab=None, lattice="hex"):
    """Check the parameters of :func:`build` (same meaning); raise :class:`BuildError` (a
    ``ValueError``) naming the first one out of range. Returns (rings, n_wall, voids, side,
    spacing) with rings, n_wall and voids as Python ints."""
    try:
        rings = operator.index(rings)
    except TypeError:
        raise BuildError("rings", f"rings must be a whole number, got {rings!r}") from None
    if rings < 0:
        raise BuildError("rings", f"rings must be >= 0, got {rings}")
    try:
        n_wall = operator.index(n_wall)
    except TypeError:
        raise BuildError("n_wall", f"n_wall must be a positive multiple of 6, got {n_wall!r}") from None
    if n_wall % 6 != 0 or n_wall < 6:
        raise BuildError("n_wall", f"n_wall must be a positive multiple of 6, got {n_wall}")
    for name, value in (("diameter", diameter), ("pectin_gap", pectin_gap), ("height", height),
                        ("rho0", rho0), ("wall_mass_fraction", wall_mass_fraction)):
        _positive_finite(name, value)
    if not (isinstance(clearance, (int, float, np.number)) and clearance > 0
            and math.isfinite(clearance)):
        raise BuildError("clearance", "clearance must be > 0 and finite (a fluid particle closer "
                                      f"than that to a wall particle overlaps it), got {clearance!r}")
    if lattice not in LATTICES:
        raise BuildError("lattice", f"fluid lattice must be one of {', '.join(LATTICES)}, "
                                    f"got {lattice!r}")
    try:
        voids = [operator.index(v) for v in voids]
    except TypeError:
        raise BuildError("voids", f"void indices must be whole numbers, got {voids!r}") from None
    ncell, what = cell_count(rings), f"{rings} ring(s)"
    if slab is not None:
        try:
            cols, rows = (operator.index(n) for n in slab)
        except (TypeError, ValueError):
            raise BuildError("slab", f"slab must be two whole numbers (columns, rows), got {slab!r}") from None
        if cols < 1 or rows < 1:
            raise BuildError("slab", f"slab needs at least 1 x 1 cells, got {cols} x {rows}")
        if rings:
            raise BuildError("slab", f"a slab has no rings: give rings 0, got {rings}")
        ncell, what = cols * rows, f"the {cols} x {rows} slab"
    for v in voids:
        if not 0 <= v < ncell:
            raise BuildError("voids", f"void index {v} outside 0-{ncell - 1}")
    if len(set(voids)) == ncell:
        raise BuildError("voids", f"every cell is a void (voids {' '.join(map(str, sorted(set(voids))))} "
                                  f"remove all {ncell} cells of {what}): nothing to build")
    side = hexagon_side(diameter)
    spacing = 6.0 * side / n_wall
    if not (side > 0 and math.isfinite(side) and spacing > 0 and math.isfinite(side / spacing)):
        raise BuildError("diameter", f"diameter {diameter!r} m gives no usable hexagon (side "
                                     f"{side!r} m)")
    return rings, n_wall, voids, side, spacing


@dataclass
class Size:
    """What :func:`estimate` expects a tissue to hold and need."""

    cells: int
    wall: int          # wall particles
    fluid: int         # fluid particles
    bonds: int         # wall elements and pectin bonds
    angles: int

    @property
    def particles(self):
        return self.wall + self.fluid

    @property
    def data_bytes(self):
        """About the size of the data file (measured: about 62 B an atom line, 18 a bond,
        24 an angle, with the coefficient include)."""
        return 62 * self.particles + 18 * self.bonds + 24 * self.angles + 4096

    @property
    def builder_bytes(self):
        """About the builder's peak memory (its lists and arrays, while writing)."""
        return BUILDER_BYTES * self.particles + 64 * (self.bonds + self.angles)

    @property
    def lammps_bytes(self):
        """About the memory of a LAMMPS run of the tissue (~1 KiB per particle)."""
        return LAMMPS_BYTES * self.particles

    def describe(self):
        mib = 1024.0 ** 2
        return (f"{self.particles:,} particles ({self.cells:,} cells: {self.wall:,} wall, "
                f"{self.fluid:,} fluid), {self.bonds:,} bonds, {self.angles:,} angles; data file "
                f"about {self.data_bytes / mib:,.0f} MiB, memory about "
                f"{self.builder_bytes / mib:,.0f} MiB to build and "
                f"{self.lammps_bytes / mib:,.0f} MiB in LAMMPS (~1 KiB per particle)")


def _sph_cells(sph_cells, ncell):
    """The set of molecule IDs with fluid particles (all for None); BuildError for IDs outside
    1-ncell."""
    if sph_cells is None:
        return set(range(1, ncell + 1))
    try:
        ids = {operator.index(c) for c in sph_cells}
    except TypeError:
        raise BuildError("sph_cells", f"SPH cells must be whole numbers, got {sph_cells!r}") from None
    bad = sorted(c for c in ids if not 1 <= c <= ncell)
    if bad:
        raise BuildError("sph_cells", f"SPH cell {bad[0]} outside 1-{ncell} (molecule IDs, 1 = "
                                      "the centre cell)")
    return ids


def estimate(rings=0, diameter=150e-6, n_wall=96, clearance=FLUID_CLEARANCE, pectin_gap=8e-6,
             voids=(), sph_cells=None, slab=None, lattice="hex"):
    """The :class:`Size` of ``build(rings, diameter, n_wall, clearance, pectin_gap, voids)``
    without building it: the counts are exact (the fluid of one cell is placed, the rest is
    counted). Raises :class:`BuildError` for parameters :func:`build` refuses."""
    rings, n_wall, voids, side, spacing = check(rings, diameter, n_wall, clearance, pectin_gap,
                                                voids, slab=slab, lattice=lattice)
    fluid = len(fluid_points(side, spacing, (0.0, 0.0), clearance, wall_points(side, n_wall),
                             lattice))
    if slab is not None:
        # the slab's neighbour pairs, counted on its layout (three directions: each pair once)
        present = {(q, r) for q, r, _ in slab_layout(*slab, voids)}
        cells = len(present)
        pairs = sum(1 for q, r in present for dq, dr in _AXIAL[:3] if (q + dq, r + dr) in present)
    else:
        gone = {axial(v)[:2] for v in set(voids)}
        cells = cell_count(rings) - len(gone)
        # neighbour pairs of a full hexagonal patch, 3r(3r+1), less those touching a void
        lost = set()
        for q, r in gone:
            for dq, dr in _AXIAL:
                other = (q + dq, r + dr)
                if _hex_distance(*other) <= rings:
                    lost.add(frozenset(((q, r), other)))
        pairs = 3 * rings * (3 * rings + 1) - len(lost)
    pectin = pairs * (n_wall // 6 + 1)
    n_sph = len(_sph_cells(sph_cells, cells))
    return Size(cells, cells * n_wall, n_sph * fluid, cells * n_wall + pectin, cells * n_wall)


def build(rings=0, diameter=150e-6, n_wall=96, clearance=FLUID_CLEARANCE, pectin_gap=8e-6,
          voids=(), height=100e-6, rho0=1000.0, wall_mass_fraction=0.1, seed=None,
          sph_cells=None, slab=None, lattice="hex"):
    """Build a tissue (SI units).

    Parameters
    ----------
    rings : int
        Rings of cells around the centre cell: 0, 1, 2, 3 give 1, 7, 19, 37 cells.
    diameter : float
        D0 (m): each hexagon has the area of a circle of this diameter.
    n_wall : int
        Wall particles per cell (multiple of 6).
    clearance : float
        Smallest distance of a fluid particle from a wall particle, in wall spacings (see
        :func:`fluid_points`; default FLUID_CLEARANCE).
    pectin_gap : float
        T_p (m), the gap between facing walls and the pectin bond rest length.
    voids : sequence of int
        Cells (ring-ordered indices, 0 = centre) left out.
    height, rho0, wall_mass_fraction : float
        Z0 (m), fluid density (kg/m^3), wall mass / fluid mass. A fluid particle gets the mass
        of its grid square, rho0 spacing^2 Z0 (SPH-consistent); the wall gets
        wall_mass_fraction x rho0 x (pi D0^2 / 4) x Z0 (Table 1: 10 % of the cell's fluid mass).
    seed : None
        Reserved (the layout is deterministic).
    sph_cells : None or sequence of int
        The cells (molecule IDs, 1 = centre) that get fluid particles; None: all. The others
        hold no fluid particles: fix plantcell/coarse gives them one fluid mass each.
    slab : None or (int, int)
        A rectangular slab of (columns, rows) cells instead of rings (``rings`` 0); ``voids``
        index its cells row by row from the lower left; its internal cells are those off its
        border.
    lattice : str
        The fluid's lattice, ``"hex"`` (default) or ``"square"`` (:func:`lattice_grids`).
    """
    rings, n_wall, voids, side, spacing = check(rings, diameter, n_wall, clearance, pectin_gap,
                                                voids, height, rho0, wall_mass_fraction, slab,
                                                lattice)
    pitch = math.sqrt(3.0) * side + pectin_gap      # centre-to-centre distance
    layout = slab_layout(*slab, voids) if slab is not None else cell_layout(rings, voids)
    cell_at = {(q, r): idx + 1 for idx, (q, r, _) in enumerate(layout)}
    centres, ring_of = [], {}
    for idx, (q, r, k) in enumerate(layout):
        # flat-top axial -> cartesian: neighbours at 30 deg + n 60 deg, distance `pitch`
        x = pitch * (math.sqrt(3.0) / 2.0 * q)
        y = pitch * (0.5 * q + r)
        centres.append((x, y))
        ring_of[idx + 1] = k
    centres = np.array(centres)
    with_fluid = _sph_cells(sph_cells, len(layout))

    pos, typ, mol, bonds, angles = [], [], [], [], []
    wall_ids = {}
    # every cell is the same hexagon: place its fluid once, then translate
    fluid0 = fluid_points(side, spacing, (0.0, 0.0), clearance, wall_points(side, n_wall),
                          lattice)
    for c, centre in enumerate(centres, start=1):
        w = wall_points(side, n_wall, centre)
        first = len(pos) + 1
        ids = list(range(first, first + n_wall))
        wall_ids[c] = (ids, w)
        pos.extend(w)
        typ.extend([1] * n_wall)
        mol.extend([c] * n_wall)
        for k in range(n_wall):
            bonds.append((1, ids[k], ids[(k + 1) % n_wall]))
            angles.append((1, ids[k - 1], ids[k], ids[(k + 1) % n_wall]))
        f = fluid0 + np.asarray(centre) if c in with_fluid else fluid0[:0]
        pos.extend(f)
        typ.extend([2] * len(f))
        mol.extend([c] * len(f))

    # pectin: wall particles of neighbouring cells exactly T_p apart (facing edges)
    tol = 1e-6 * pectin_gap
    seen = set()
    for ca, (q, r, _) in enumerate(layout, start=1):
        # the neighbours with higher IDs, in ID order (the cells `pitch` apart)
        for cb in sorted(c for c in (cell_at.get((q + dq, r + dr)) for dq, dr in _AXIAL)
                         if c is not None and c > ca):
            ida, wa = wall_ids[ca]
            idb, wb = wall_ids[cb]
            d = np.linalg.norm(wa[:, None, :] - wb[None, :, :], axis=2)
            for a, b in zip(*np.nonzero(np.abs(d - pectin_gap) < tol)):
                key = (min(ida[a], idb[b]), max(ida[a], idb[b]))
                if key not in seen:
                    seen.add(key)
                    bonds.append((2, key[0], key[1]))

    m_fluid_table = rho0 * math.pi * diameter ** 2 / 4.0 * height
    masses = {1: wall_mass_fraction * m_fluid_table / n_wall, 2: rho0 * spacing ** 2 * height}
    return Tissue(np.array(pos), np.array(typ), np.array(mol), bonds, angles, masses, spacing,
                  side, centres, ring_of, pectin_gap)


def write_data(tissue, path, title="PLANTCELL tissue", margin=None):
    """Write a LAMMPS data file (atom_style angle, 2-d, SI units)."""
    path = pathlib.Path(path)
    p = tissue.positions
    margin = margin if margin is not None else 0.25 * (p[:, 0].max() - p[:, 0].min()) + 20e-6
    lo, hi = p.min(axis=0) - margin, p.max(axis=0) + margin
    lines = [f"# {title} (written by plantcell.tissue, units si)", "",
             f"{len(p)} atoms", "2 atom types", f"{len(tissue.bonds)} bonds", "2 bond types",
             f"{len(tissue.angles)} angles", "1 angle types", "",
             f"{lo[0]!r} {hi[0]!r} xlo xhi", f"{lo[1]!r} {hi[1]!r} ylo yhi",
             "-1e-06 1e-06 zlo zhi", "", "Masses", ""]
    lines += [f"{t} {m!r}" for t, m in sorted(tissue.masses.items())]
    lines += ["", "Atoms # angle", ""]
    lines += [f"{i + 1} {tissue.molecules[i]} {tissue.types[i]} {p[i, 0]!r} {p[i, 1]!r} 0.0"
              for i in range(len(p))]
    lines += ["", "Bonds", ""]
    lines += [f"{k + 1} {t} {a} {b}" for k, (t, a, b) in enumerate(tissue.bonds)]
    lines += ["", "Angles", ""]
    lines += [f"{k + 1} {t} {a} {b} {c}" for k, (t, a, b, c) in enumerate(tissue.angles)]
    path.write_text("\n".join(lines) + "\n")
    return path


if __name__ == "__main__":
    from .tissue_cli import main   # the command line: plantcell/tissue_cli.py

    sys.exit(main())
