"""Irregular plant-tissue builder for PLANTCELL: cells from a (centroidal) Voronoi tessellation.

    python3 -m plantcell.tissue --voronoi 60 --seed 3 --regularity 4 --elongation 1.3 \\
        --orientation 30 --spaces 0.03 --n-wall 48 --fluid coarse --out t.data

:func:`build_irregular` returns the same :class:`plantcell.tissue.Tissue` as the hexagonal
builder (same numbering, types, bonds and angles), written by the same ``write_data`` and
``write_coefficients``. The construction, in order:

1. **Seeds**: ``cells`` points uniform in a disc (numpy ``default_rng(seed)``: the same seed
   gives the same tissue), at least ``HARD_CORE`` x D0 apart (a seed closer to another is drawn
   again), so that no sliver cell is thinner than the wall resolution can follow; apart from
   that the seeds are Poisson.
2. **Tessellation**: ``scipy.spatial.Voronoi`` of the seeds and a ring of far ghost points (every
   real cell bounded), each cell clipped to the disc (a polygon of edges of about half a wall
   spacing) by convex (Sutherland-Hodgman) clipping. ``regularity`` K: K Lloyd iterations
   (seeds -> centroids of their clipped cells; a fractional part is a partial last step): 0 is a
   Poisson-Voronoi tissue (wide spread of sizes), 20 is near-regular. ``area_cv`` instead finds
   the regularity whose cells have that coefficient of variation of area.
3. **Elongation**: the tessellation is built in a stretched frame (rotated by -orientation, x
   divided by sqrt(e), y multiplied by it) and mapped back; the map is affine with determinant 1
   (areas kept, cells stay convex), so a cell that is near-regular in the stretched frame is
   elongated about e times along the orientation in the tissue.
4. **Intercellular spaces**: every corner of a cell outline that is a junction of three or more
   cells is cut by a chamfer, both cut points at the same distance c from the corner (at most
   ``CHAMFER_CAP`` of the edge, the same on both sides of a face, so neighbouring outlines stay
   flush); c is found by bisection so that the area fraction of the disc outside every outline
   is ``spaces``.
5. **Size**: the outlines (a cell with its half of the pectin layer) are scaled so that the mean
   cell area inside the walls is pi D0^2 / 4, as a hexagon of the hexagonal builder has; the
   disc then has the area of the cells, their pectin layers and the spaces.
6. **Walls**: each outline shrunk by T_p/2 (every edge line moved inwards, half-plane
   intersection: edges that vanish drop out), and its corners sharper than ``BLUNT`` (100 deg)
   cut at about a wall spacing (a sharp corner of a coarse cell buckles under its pressure;
   border cells meet the disc at such angles). Two neighbouring cells' walls are then T_p
   apart along their shared face and at least T_p apart everywhere else. Each shared face is sampled
   once and the samples are offset to both sides along the face normal: the pectin partners are
   exactly T_p apart (bond_style plantcell/pectin has one rest length per type). Every wall corner
   gets a particle (corners closer than 0.75 s merge), the rest of the wall is filled at about
   the wall spacing s = (mean wall perimeter) / n_wall: consecutive wall particles are 0.75-1.5 s
   apart, cells have different particle counts (IDs consecutive and counter-clockwise per
   cell).
7. **Fluid**: square-grid SPH particles at spacing s inside each wall, at least ``clearance`` x s
   from its wall particles (as the hexagonal builder); none for cells left to fix
   plantcell/coarse.

Cell 1 is the cell nearest the centre, IDs increase outwards; ``rings`` is 1 for the cells on the
disc's border (the tissue's outer cells), 0 for the internal ones. The wall mass per particle is
the hexagonal convention's, ``wall_mass_fraction x rho0 x (pi D0^2/4) x Z0 / n_wall``: the mean
cell's wall has 10 % of its fluid mass, and every cell's wall the same mass per unit length.
"""

import math
import operator
import time

import numpy as np

from .tissue import (BuildError, Size, Tissue, _positive_finite, _sph_cells, fill_clear_of,
                     hexagon_side)

MAX_CELLS = 100_000
MAX_ELONGATION = 4.0
MAX_SPACES = 0.3
MAX_REGULARITY = 200.0
HARD_CORE = 0.3          # seeds at least 0.3 D0 apart
CHAMFER_CAP = 0.45       # a chamfer cuts at most this fraction of an edge
SPACING_MIN = 0.75       # consecutive wall particles 0.75 s ... 1.5 s apart
SPACING_MAX = 1.5
MIN_WALL = 6             # fewest wall particles a cell may have
SNAP = 0.25              # a pectin particle this close (x s) to a wall corner replaces it
BLUNT = 100.0            # wall corners sharper than this (interior, degrees) are cut at ~ s
MERGE = 0.5              # wall corners closer than this (x s) merge

BOUNDARY = -1            # edge labels: a neighbour cell (0-based), the disc, a space, a ghost
SPACE = -2
GHOST = -3


# ------------------------------------------------------------------ polygons -----------------
# small convex polygons as lists of (x, y) tuples with a label per edge (edge k: vertex k to
# k + 1); plain Python floats are faster than numpy for a handful of vertices

def _area(poly):
    a = 0.0
    n = len(poly)
    for k in range(n):
        x0, y0 = poly[k]
        x1, y1 = poly[(k + 1) % n]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def _perimeter(poly):
    n = len(poly)
    return sum(math.hypot(poly[(k + 1) % n][0] - poly[k][0], poly[(k + 1) % n][1] - poly[k][1])
               for k in range(n))


def _centroid(poly):
    a = cx = cy = 0.0
    n = len(poly)
    x0r, y0r = poly[0]
    for k in range(n):
        x0, y0 = poly[k][0] - x0r, poly[k][1] - y0r
        x1, y1 = poly[(k + 1) % n][0] - x0r, poly[(k + 1) % n][1] - y0r
        c = x0 * y1 - x1 * y0
        a += c
        cx += (x0 + x1) * c
        cy += (y0 + y1) * c
    return (x0r + cx / (3.0 * a), y0r + cy / (3.0 * a))


def _clip(poly, labels, nx, ny, d, label):
    """Sutherland-Hodgman: the part of the convex polygon with nx x + ny y <= d; the new edge
    along the line gets ``label``, the others keep theirs."""
    out, lab = [], []
    n = len(poly)
    for k in range(n):
        px, py = poly[k]
        qx, qy = poly[(k + 1) % n]
        sp = nx * px + ny * py - d
        sq = nx * qx + ny * qy - d
        if sp <= 0.0:
            out.append((px, py))
            lab.append(labels[k])
            if sq > 0.0:
                f = sp / (sp - sq)
                out.append((px + f * (qx - px), py + f * (qy - py)))
                lab.append(label)
        elif sq <= 0.0:
            f = sp / (sp - sq)
            out.append((px + f * (qx - px), py + f * (qy - py)))
            lab.append(labels[k])
    return out, lab


def _edge_line(p, q):
    """Outward unit normal (n, for a counter-clockwise polygon) and offset d of the edge p -> q:
    the polygon lies where n . x <= d."""
    dx, dy = q[0] - p[0], q[1] - p[1]
    ln = math.hypot(dx, dy)
    nx, ny = dy / ln, -dx / ln
    return nx, ny, nx * p[0] + ny * p[1]


def _shrink(poly, labels, h):
    """The convex polygon with every edge line moved inwards by h (half-plane intersection;
    edges that vanish drop out; edges shorter than 1e-12 of the perimeter are skipped as
    lines). Returns (polygon, labels), empty if nothing is left."""
    lines = []
    n = len(poly)
    tiny = 1e-12 * _perimeter(poly)
    for k in range(n):
        p, q = poly[k], poly[(k + 1) % n]
        if math.hypot(q[0] - p[0], q[1] - p[1]) > tiny:
            lines.append((_edge_line(p, q), labels[k]))
    out, lab = list(poly), list(labels)
    for (nx, ny, d), label in lines:
        out, lab = _clip(out, lab, nx, ny, d - h, label)
        if len(out) < 3:
            return [], []
    # drop the zero-length edges clipping can leave where a line passes through a vertex
    keep_p, keep_l = [], []
    m = len(out)
    for k in range(m):
        q = out[(k + 1) % m]
        if math.hypot(q[0] - out[k][0], q[1] - out[k][1]) > tiny:
            keep_p.append(out[k])
            keep_l.append(lab[k])
    if len(keep_p) < 3 or _area(keep_p) <= 0.0:
        return [], []
    return keep_p, keep_l


def shape(poly):
    """Area, perimeter, elongation EL (major / minor axis of the ellipse with the polygon's
    second moments, as compute plantcell/cell), orientation of the major axis (radians, in
    (-pi/2, pi/2]), roundness 4 pi A / P^2 and compactness D / major axis of a polygon (an
    (n, 2) array or list of points, counter-clockwise)."""
    p = np.asarray(poly, dtype=float)
    c0 = p.mean(axis=0)
    x, y = (p - c0).T
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    a = 0.5 * cr.sum()
    cx = ((x + x1) * cr).sum() / (6 * a)
    cy = ((y + y1) * cr).sum() / (6 * a)
    ixx = ((x * x + x * x1 + x1 * x1) * cr).sum() / 12 / a - cx * cx
    iyy = ((y * y + y * y1 + y1 * y1) * cr).sum() / 12 / a - cy * cy
    ixy = ((x * y1 + 2 * x * y + 2 * x1 * y1 + x1 * y) * cr).sum() / 24 / a - cx * cy
    mean, half = 0.5 * (ixx + iyy), math.hypot(0.5 * (ixx - iyy), ixy)
    l1, l2 = mean + half, max(mean - half, 0.0)
    per = float(np.hypot(x1 - x, y1 - y).sum())
    el = math.sqrt(l1 / l2) if l2 > 0 else math.inf
    theta = 0.5 * math.atan2(2 * ixy, ixx - iyy)
    d = math.sqrt(4 * a / math.pi)
    return dict(area=a, perimeter=per, elongation=el, orientation=theta,
                roundness=4 * math.pi * a / per ** 2, compactness=d / (4 * math.sqrt(l1)))


# ------------------------------------------------------------------ the tessellation ---------

def _stretch(elongation, orientation_deg):
    """The map to the stretched frame (2 x 2, determinant 1) and back."""
    t = math.radians(orientation_deg)
    rot = np.array([[math.cos(t), math.sin(t)], [-math.sin(t), math.cos(t)]])    # by -theta
    s = math.sqrt(elongation)
    fwd = np.diag([1.0 / s, s]) @ rot
    return fwd, np.linalg.inv(fwd)


def _disc(radius, n):
    """A regular n-gon with the area of the disc of ``radius`` (counter-clockwise)."""
    r = radius * math.sqrt(2 * math.pi / (n * math.sin(2 * math.pi / n)))
    ang = 2 * math.pi * np.arange(n) / n
    return np.column_stack([r * np.cos(ang), r * np.sin(ang)])


def _seeds(rng, n, radius, fwd):
    """``n`` seeds uniform in the disc of ``radius`` (tissue frame), mapped to the stretched
    frame, at least HARD_CORE apart there."""
    from scipy.spatial import cKDTree

    def draw(k):
        rr = radius * np.sqrt(rng.random(k))
        phi = 2 * math.pi * rng.random(k)
        return np.column_stack([rr * np.cos(phi), rr * np.sin(phi)]) @ fwd.T

    pts = draw(n)
    for _ in range(10000):
        pairs = cKDTree(pts).query_pairs(HARD_CORE, output_type="ndarray")
        if len(pairs) == 0:
            return pts
        again = np.unique(pairs[:, 1])
        pts[again] = draw(len(again))
    raise BuildError("cells", f"cannot place {n} seeds {HARD_CORE} D0 apart")   # not reached


class _Region:
    """The disc polygon in the stretched frame: its edge lines for clipping; ``inv`` maps to
    the tissue frame, where the disc polygon holds the circle of radius ``inner``."""

    def __init__(self, poly, inv, inner):
        self.poly = poly
        self.inv = inv
        self.inner = inner
        q = np.roll(poly, -1, axis=0)
        e = q - poly
        ln = np.hypot(e[:, 0], e[:, 1])
        self.n = np.column_stack([e[:, 1] / ln, -e[:, 0] / ln])
        self.d = np.einsum("ij,ij->i", self.n, poly)
        self.area = _area([tuple(p) for p in poly])
        # a 32-gon around the disc polygon (tangent at its corners' radius), which trims the
        # far-reaching cells of the border seeds before the fine edges clip them
        ang = 2 * math.pi * (np.arange(32) + 0.5) / 32
        outer = np.hypot(*(poly[0] @ inv.T))
        self.cn = np.column_stack([np.cos(ang), np.sin(ang)]) @ inv
        self.cd = np.full(32, outer)

    def clip(self, poly, labels):
        """A convex polygon clipped to the region (only the lines some vertex is beyond)."""
        v = np.asarray(poly)
        w = v @ self.inv.T
        if np.max(w[:, 0] ** 2 + w[:, 1] ** 2) < self.inner ** 2:
            return poly, labels
        for nrm, d in ((self.cn, self.cd), (self.n, self.d)):
            over = np.max(np.asarray(poly) @ nrm.T - d, axis=0)
            for k in np.nonzero(over > 0)[0]:
                poly, labels = _clip(poly, labels, nrm[k, 0], nrm[k, 1], d[k], BOUNDARY)
                if len(poly) < 3:
                    return [], []
        return poly, labels


def _voronoi(seeds, ghosts, region):
    """The cells of ``seeds`` clipped to the region: (polygons, edge labels); an edge's label is
    the neighbour's index, BOUNDARY on the region's border."""
    from scipy.spatial import Voronoi

    n = len(seeds)
    vor = Voronoi(np.vstack([seeds, ghosts]))
    across = {}
    for (p, q), (a, b) in zip(vor.ridge_points, vor.ridge_vertices):
        if p < n or q < n:
            key = (a, b) if a < b else (b, a)
            across[(key, p)] = q if q < n else GHOST
            across[(key, q)] = p if p < n else GHOST
    polys, labels = [], []
    verts = vor.vertices
    for i in range(n):
        idx = vor.regions[vor.point_region[i]]
        if -1 in idx or len(idx) < 3:
            raise BuildError("cells", "a cell of the tessellation is unbounded (internal error)")
        v = verts[idx]
        order = np.argsort(np.arctan2(v[:, 1] - seeds[i, 1], v[:, 0] - seeds[i, 0]))
        idx = [idx[k] for k in order]
        poly = [tuple(verts[k]) for k in idx]
        lab = []
        for k in range(len(idx)):
            a, b = idx[k], idx[(k + 1) % len(idx)]
            lab.append(across.get(((a, b) if a < b else (b, a), i), GHOST))
        poly, lab = region.clip(poly, lab)
        if GHOST in lab or len(poly) < 3:
            raise BuildError("cells", "a cell reaches the ghost points (internal error)")
        polys.append(poly)
        labels.append(lab)
    total = sum(_area(p) for p in polys)
    if abs(total - region.area) > 1e-9 * region.area:
        raise BuildError("cells", f"the cells cover {total / region.area:.12f} of the region "
                                  "(internal error)")
    return polys, labels


def _relax(seeds, ghosts, region, steps):
    """Lloyd iterations: ``steps`` (a float; its fractional part a partial last step)."""
    full = int(math.floor(steps))
    frac = steps - full
    for k in range(full + (1 if frac > 1e-12 else 0)):
        polys, _ = _voronoi(seeds, ghosts, region)
        cen = np.array([_centroid(p) for p in polys])
        w = 1.0 if k < full else frac
        seeds = seeds + w * (cen - seeds)
    return seeds


# ------------------------------------------------------------------ spaces, size, walls ------

def _junctions(polys, labels):
    """For every cell the corners that are junctions of 3+ cells: (cell, vertex, interior
    angle, incoming edge length, outgoing edge length)."""
    out = []
    for i, (p, lab) in enumerate(zip(polys, labels)):
        n = len(p)
        for k in range(n):
            if lab[k - 1] >= 0 and lab[k] >= 0:
                a, v, b = p[k - 1], p[k], p[(k + 1) % n]
                u = (a[0] - v[0], a[1] - v[1])
                w = (b[0] - v[0], b[1] - v[1])
                lu, lw = math.hypot(*u), math.hypot(*w)
                sin = abs(u[0] * w[1] - u[1] * w[0]) / (lu * lw)
                out.append((i, k, sin, lu, lw))
    return out


def _chamfer(polys, labels, corners, c):
    """Cut each junction corner at distance c along both edges (at most CHAMFER_CAP of each
    edge); the cut edge is labelled SPACE."""
    by_cell = {}
    for i, k, _, lu, lw in corners:
        by_cell.setdefault(i, {})[k] = (min(c, CHAMFER_CAP * lu), min(c, CHAMFER_CAP * lw))
    out_p, out_l = [], []
    for i, (p, lab) in enumerate(zip(polys, labels)):
        cuts = by_cell.get(i)
        if not cuts or c <= 0:
            out_p.append(p)
            out_l.append(lab)
            continue
        n = len(p)
        q, ql = [], []
        for k in range(n):
            if k in cuts:
                cu, cw = cuts[k]
                a, v, b = p[k - 1], p[k], p[(k + 1) % n]
                lu = math.hypot(a[0] - v[0], a[1] - v[1])
                lw = math.hypot(b[0] - v[0], b[1] - v[1])
                q.append((v[0] + (a[0] - v[0]) * cu / lu, v[1] + (a[1] - v[1]) * cu / lu))
                ql.append(SPACE)
                q.append((v[0] + (b[0] - v[0]) * cw / lw, v[1] + (b[1] - v[1]) * cw / lw))
                ql.append(lab[k])
            else:
                q.append(p[k])
                ql.append(lab[k])
        out_p.append(q)
        out_l.append(ql)
    return out_p, out_l


def _space_fraction(corners, c, region_area):
    """Area fraction the chamfers at distance c remove (a triangle per cut corner)."""
    return sum(0.5 * min(c, CHAMFER_CAP * lu) * min(c, CHAMFER_CAP * lw) * s
               for _, _, s, lu, lw in corners) / region_area


def _chamfer_distance(corners, spaces, region_area):
    """c giving the space fraction ``spaces`` (bisection); BuildError if out of reach."""
    if spaces <= 0:
        return 0.0
    hi = max(max(lu, lw) for _, _, _, lu, lw in corners) if corners else 0.0
    top = _space_fraction(corners, hi, region_area)
    if top < spaces * (1 - 1e-9):
        raise BuildError("spaces", f"cutting the cell corners reaches at most {top:.4f} of the "
                                   f"area as spaces in this tissue, asked for {spaces}")
    lo = 0.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if _space_fraction(corners, mid, region_area) < spaces:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-15 * hi:
            break
    return 0.5 * (lo + hi)


def _blunt(poly, labels, cut):
    """The wall polygon with every corner sharper than BLUNT degrees (interior) cut at the
    same distance along both sides (``cut``, at most 0.4 of the side up to the next corner;
    the corners of the fine polygon along the disc's border do not count as corners); the
    new edges are labelled SPACE. A wall may be cut anywhere (it only moves away from its
    neighbours): a blunt corner does not buckle under the cell's pressure as a sharp one
    does."""
    n = len(poly)
    if n < 3:
        return poly, labels
    soft = [labels[k - 1] == labels[k] == BOUNDARY for k in range(n)]
    hard = [k for k in range(n) if not soft[k]]
    if len(hard) < 3:
        return poly, labels

    def direction(k, step):
        """Unit vector from corner k along the side towards k + step (its first edge)."""
        q = poly[(k + step) % n]
        dx, dy = q[0] - poly[k][0], q[1] - poly[k][1]
        ln = math.hypot(dx, dy)
        return dx / ln, dy / ln

    def walk(k, step, dist):
        """The point ``dist`` along the wall from corner k (step -1: backwards) and the index
        of the last vertex passed."""
        j = k
        while True:
            q = (j + step) % n
            ln = math.hypot(poly[q][0] - poly[j][0], poly[q][1] - poly[j][1])
            if dist <= ln or not soft[q]:
                f = min(dist / ln, 1.0)
                return (poly[j][0] + f * (poly[q][0] - poly[j][0]),
                        poly[j][1] + f * (poly[q][1] - poly[j][1])), j
            dist -= ln
            j = q

    def side(k, step):
        """The length of the wall from corner k to the next corner (step +1 or -1)."""
        total, j = 0.0, k
        while True:
            q = (j + step) % n
            total += math.hypot(poly[q][0] - poly[j][0], poly[q][1] - poly[j][1])
            if not soft[q]:
                return total
            j = q

    cuts = {}
    for k in hard:
        ux, uy = direction(k, -1)
        wx, wy = direction(k, 1)
        if ux * wx + uy * wy > math.cos(math.radians(BLUNT)):
            d = min(cut, 0.4 * side(k, -1), 0.4 * side(k, 1))
            a, ja = walk(k, -1, d)      # a on the edge (ja - 1, ja)
            b, jb = walk(k, 1, d)       # b on the edge (jb, jb + 1)
            cuts[ja] = (a, b, jb)
    if not cuts:
        return poly, labels
    drop = set()
    for ja, (_, _, jb) in cuts.items():
        j = ja
        drop.add(j)
        while j != jb:
            j = (j + 1) % n
            drop.add(j)
    out, lab = [], []
    for k in range(n):
        if k in cuts:
            a, b, jb = cuts[k]
            out += [a, b]
            lab += [SPACE, labels[jb]]
        if k not in drop:
            out.append(poly[k])
            lab.append(labels[k])
    return out, lab


def _scale(polys, labels, h, area0, cut):
    """The factor (m per unit) that gives the walls (outlines shrunk by h, sharp corners cut
    at ``cut`` x the factor) a mean area of ``area0``; the walls and their labels at that
    scale."""
    lam = math.sqrt(area0 / np.mean([_area(p) for p in polys]))
    for _ in range(60):
        walls = [_blunt(*_shrink(p, lab, h / lam), cut) for p, lab in zip(polys, labels)]
        if any(not w for w, _ in walls):
            lam *= 1.5     # a cell vanished: grow until it is back
            continue
        g = np.mean([_area(w) for w, _ in walls])
        new = math.sqrt(area0 / g)
        done = abs(new - lam) <= 1e-13 * lam
        lam = new
        if done:
            break
    walls = [_blunt(*_shrink([(x * lam, y * lam) for x, y in p], lab, h), cut * lam)
             for p, lab in zip(polys, labels)]
    for c, (w, _) in enumerate(walls, start=1):
        if not w:
            raise BuildError("pectin_gap", f"cell {c} vanishes when its wall is set T_p/2 inside "
                                           "its outline: the pectin gap is too large for the cells")
    return lam, walls


def _segments(length, s):
    """How many equal pieces to cut ``length`` into: each SPACING_MIN-SPACING_MAX x s, nearest
    s (one piece if the length is shorter)."""
    lo = max(1, math.ceil(length / (SPACING_MAX * s) - 1e-9))
    hi = max(lo, math.floor(length / (SPACING_MIN * s) + 1e-9))
    return min(max(int(round(length / s)), lo), hi)


def _pectin_samples(lo, hi, s, tol, ok):
    """Positions u in [lo, hi] along a face for the pectin pairs, about s apart, for which
    ``ok(u)`` holds (each particle at least SPACING_MIN x s from every wall corner of its cell,
    or within SNAP x s of it: the corner then gives way to the pectin particle). lo and hi
    are wall corners, so the pairs reach the ends of the face where the two cells' corners
    are close."""
    dmin = SPACING_MIN * s
    start = lo if ok(lo) else lo + dmin
    end = hi if ok(hi) else hi - dmin
    if end < start - tol:
        return []
    if end - start < dmin:
        mid = 0.5 * (start + end)
        return [u for u in (mid, start, end) if ok(u)][:1]
    n = _segments(end - start, s)
    return [u for u in (start + (end - start) * k / n for k in range(n + 1)) if ok(u)]


def _wall_points(wall, labels, fixed, s, tol, soft=None):
    """Wall particles of one cell: every corner of ``wall`` (closer than MERGE x s ones
    merged) but those between two edges on the disc's border (a fine polygon of the circle;
    or those ``soft`` says),
    the ``fixed`` points (arc position, (x, y), pectin keys) and points filling the rest at
    about s. Returns [(x, y, keys)] counter-clockwise."""
    n = len(wall)
    cum = [0.0]
    for k in range(n):
        q = wall[(k + 1) % n]
        cum.append(cum[-1] + math.hypot(q[0] - wall[k][0], q[1] - wall[k][1]))
    per = cum[-1]

    def at(t):
        t %= per
        k = min(max(np.searchsorted(cum, t, side="right") - 1, 0), n - 1)
        f = (t - cum[k]) / (cum[k + 1] - cum[k])
        p, q = wall[k], wall[(k + 1) % n]
        return (p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]))

    # breakpoints: [arc position, (x, y), keys or None (a corner)]
    if soft is None:
        soft = [labels[k - 1] == labels[k] == BOUNDARY for k in range(n)]
    pts = [[cum[k], wall[k], None] for k in range(n) if not soft[k]] or [[0.0, wall[0], None]]
    pts += [[t, xy, list(keys)] for t, xy, keys in fixed]
    pts.sort(key=lambda b: b[0])
    # a pectin point on a corner replaces it; pectin points on one spot are one particle
    merged = []
    for b in pts:
        if merged and b[0] - merged[-1][0] <= tol:
            last = merged[-1]
            if b[2] is not None:
                if last[2] is None:
                    last[1], last[2] = b[1], list(b[2])
                else:
                    last[2].extend(b[2])
            continue
        merged.append(b)
    if len(merged) > 1 and merged[0][0] + per - merged[-1][0] <= tol:
        first, last = merged[0], merged.pop()
        if last[2] is not None:
            if first[2] is None:
                first[1], first[2] = last[1], list(last[2])
            else:
                first[2].extend(last[2])
    pts = merged
    dmerge = MERGE * s
    # corners closer than MERGE x s to a neighbour (straight distance): two corners merge
    # half-way along the wall, a corner next to a pectin point goes
    while len(pts) > 3:
        m = len(pts)
        gaps = [(math.hypot(pts[(k + 1) % m][1][0] - pts[k][1][0],
                            pts[(k + 1) % m][1][1] - pts[k][1][1]), k) for k in range(m)
                if pts[k][2] is None or pts[(k + 1) % m][2] is None]
        if not gaps or min(gaps)[0] >= dmerge:
            break
        _, k = min(gaps)
        a, b = pts[k], pts[(k + 1) % m]
        if a[2] is None and b[2] is None:
            t = a[0] + 0.5 * ((b[0] - a[0]) % per)
            a[0], a[1] = t % per, at(t)
            pts.pop((k + 1) % m)
        elif a[2] is None:
            pts.pop(k)
        else:
            pts.pop((k + 1) % m)
        pts.sort(key=lambda b: b[0])
    out = []
    m = len(pts)
    for k in range(m):
        t0 = pts[k][0]
        gap = (pts[(k + 1) % m][0] - t0) % per if m > 1 else per
        out.append((pts[k][1][0], pts[k][1][1], pts[k][2] or []))
        pieces = _segments(gap, s)
        for j in range(1, pieces):
            x, y = at(t0 + gap * j / pieces)
            out.append((x, y, []))
    # across a sharp corner that gave way, two particles may come closer than MERGE x s: the
    # one without pectin goes if its neighbours stay within SPACING_MAX x s
    def dist(a, b):
        return math.hypot(a[0] - b[0], a[1] - b[1])

    changed = True
    while changed and len(out) > MIN_WALL:
        changed = False
        m = len(out)
        for k in range(m):
            a, b = out[k], out[(k + 1) % m]
            if dist(a, b) >= MERGE * s:
                continue
            for drop in ((k + 1) % m, k):
                if not out[drop][2] and dist(out[drop - 1], out[(drop + 1) % m]) <= SPACING_MAX * s:
                    out.pop(drop)
                    changed = True
                    break
            if changed:
                break
    return out


def _fluid(wall, spacing, clearance):
    """Square-grid fluid points (pitch ``spacing``) inside the wall polygon, at least
    ``clearance`` x spacing from every wall particle: the grid centred on the centroid (between
    four points, or on one), cut at the smallest margin from the wall's edge lines that keeps
    clear (bisection over steps of 0.01 spacing up to 1.5), the offset with more points kept
    (the rule of the hexagonal builder's fluid_points)."""
    w = np.asarray(wall, dtype=float)
    q = np.roll(w, -1, axis=0)
    e = q - w
    ln = np.hypot(e[:, 0], e[:, 1])
    nrm = np.column_stack([e[:, 1] / ln, -e[:, 0] / ln])
    off = np.einsum("ij,ij->i", nrm, w)
    c = np.array(_centroid([tuple(p) for p in w]))
    half = np.max(np.abs(w - c)) / spacing
    n = int(math.ceil(half)) + 2
    limit = clearance * spacing * (1 - 1e-9)
    margins = np.linspace(0.0, 1.5, 151) * spacing
    best = None
    for ox, oy in ((0.5, 0.5), (0.0, 0.0)):
        gx, gy = np.meshgrid((np.arange(-n, n + 1) + ox) * spacing,
                             (np.arange(-n, n + 1) + oy) * spacing)
        grid = np.column_stack([gx.ravel(), gy.ravel()]) + c
        depth = np.min(off[None, :] - grid @ nrm.T, axis=1)   # distance inside every edge line

        def inside(margin):
            return depth >= margin

        def near(mask):
            # a point at least `limit` inside every edge line is that far from every particle
            return grid[mask & (depth < limit * (1 + 1e-6))]

        sel = fill_clear_of(grid, inside, near, w, limit, margins)
        if sel is not None and (best is None or len(sel) > len(best)):
            best = sel
    return best if best is not None else np.zeros((0, 2))


# ------------------------------------------------------------------ checks, estimate ---------

def check_irregular(cells, seed=1, regularity=4.0, area_cv=None, elongation=1.0, orientation=0.0,
                    spaces=0.0, diameter=150e-6, n_wall=96, clearance=0.95, pectin_gap=8e-6,
                    height=100e-6, rho0=1000.0, wall_mass_fraction=0.1, voids=()):
    """Check the parameters of :func:`build_irregular`; raise :class:`BuildError` naming the
    first one out of range. Returns (cells, seed, n_wall, voids) as Python ints."""
    def whole(name, value, lo, hi, what):
        try:
            value = operator.index(value)
        except TypeError:
            raise BuildError(name, f"{name} must be a whole number, got {value!r}") from None
        if not lo <= value <= hi:
            raise BuildError(name, f"{name} must be {what}, got {value}")
        return value

    cells = whole("cells", cells, 1, MAX_CELLS, f"1-{MAX_CELLS:,} (the number of cells)")
    seed = whole("seed", seed, 0, 2 ** 63 - 1, ">= 0")
    n_wall = whole("n_wall", n_wall, 6, 100000, ">= 6 (the mean wall particles per cell)")

    def real(name, value, lo, hi, what):
        try:
            ok = math.isfinite(value) and lo(value) and hi(value)
        except TypeError:
            ok = False
        if not ok:
            raise BuildError(name, f"{name} must be {what}, got {value!r}")

    if area_cv is None:
        real("regularity", regularity, lambda v: v >= 0, lambda v: v <= MAX_REGULARITY,
             f"in [0, {MAX_REGULARITY:g}] (Lloyd iterations)")
    else:
        real("area_cv", area_cv, lambda v: v > 0, lambda v: v < 1, "in (0, 1)")
    real("elongation", elongation, lambda v: v >= 1, lambda v: v <= MAX_ELONGATION,
         f"in [1, {MAX_ELONGATION:g}] (major / minor axis; --orientation gives the direction)")
    real("orientation", orientation, lambda v: True, lambda v: True, "a finite angle in degrees")
    real("spaces", spaces, lambda v: v >= 0, lambda v: v < MAX_SPACES,
         f"in [0, {MAX_SPACES:g}) (area fraction)")
    for name, value in (("diameter", diameter), ("pectin_gap", pectin_gap), ("height", height),
                        ("rho0", rho0), ("wall_mass_fraction", wall_mass_fraction),
                        ("clearance", clearance)):
        _positive_finite(name, value)
    try:
        voids = sorted({operator.index(v) for v in voids})
    except TypeError:
        raise BuildError("voids", f"void indices must be whole numbers, got {voids!r}") from None
    for v in voids:
        if not 0 <= v < cells:
            raise BuildError("voids", f"void index {v} outside 0-{cells - 1}")
    if len(voids) == cells:
        raise BuildError("voids", f"every cell is a void (voids {' '.join(map(str, voids))}): "
                                  "nothing to build")
    if not (hexagon_side(diameter) > 0 and math.isfinite(hexagon_side(diameter) / diameter)):
        raise BuildError("diameter", f"diameter {diameter!r} m gives no usable cell")
    return cells, seed, n_wall, voids


def estimate_irregular(cells, n_wall=96, diameter=150e-6, clearance=0.95, sph_cells=None,
                       voids=()):
    """About the :class:`Size` of an irregular tissue (without building it): n_wall wall
    particles a cell, the fluid of a hexagon of the same area at a 6 % larger spacing (an
    irregular cell's perimeter is longer), three faces a cell with about n_wall/6 pectin bonds
    each."""
    from .tissue import fluid_points, wall_points

    ncell = cells - len(set(voids))
    side = hexagon_side(diameter)
    nw6 = max(6, 6 * round(n_wall / 6))
    spacing = 6 * side / nw6
    fluid = len(fluid_points(side, spacing, (0.0, 0.0), clearance, wall_points(side, nw6),
                             "square"))    # the irregular cells' grid (_fluid)
    fluid = int(round(fluid / 1.06 ** 2))
    n_sph = ncell if sph_cells is None else len(set(sph_cells))
    pectin = 3 * ncell * (n_wall // 6)
    return Size(ncell, ncell * n_wall, n_sph * fluid, ncell * n_wall + pectin, ncell * n_wall)


# ------------------------------------------------------------------ the builder --------------

def _geometry(seeds, ghosts, region, inv, spaces, h, area0, voids, tol_cells, cut):
    """From seeds (stretched frame) to the cells: outlines (tissue frame, metres), their edge
    labels (in the builder's cell order), the walls with labels, the scale, the chamfer
    distance (units of the tessellation) and the region's area (m^2)."""
    polys, labels = _voronoi(seeds, ghosts, region)
    polys = [[tuple(inv @ np.array(v)) for v in p] for p in polys]    # back to the tissue frame
    corners = _junctions(polys, labels)
    c = _chamfer_distance(corners, spaces, region.area)
    polys, labels = _chamfer(polys, labels, corners, c)
    # cell order: outwards from the centre (cell 1 nearest); voids go, their faces are spaces
    cen = np.array([_centroid(p) for p in polys])
    order = np.lexsort((cen[:, 1], cen[:, 0], np.round(np.hypot(cen[:, 0], cen[:, 1]) / tol_cells)))
    gone = {int(order[v]) for v in voids}
    keep = [int(i) for i in order if int(i) not in gone]
    new_id = {old: k for k, old in enumerate(keep)}
    out_p = [polys[i] for i in keep]
    out_l = [[new_id.get(l, SPACE) if l >= 0 else l for l in labels[i]] for i in keep]
    lam, walls = _scale(out_p, out_l, h, area0, cut)
    outlines = [[(x * lam, y * lam) for x, y in p] for p in out_p]
    return outlines, out_l, walls, lam, c, region.area * lam * lam


def _cv(walls, outline_labels):
    """Coefficient of variation of the wall areas of the internal cells (all if none is)."""
    a = np.array([_area(w) for w, _ in walls])
    inner = np.array([BOUNDARY not in lab for lab in outline_labels])
    sel = a[inner] if inner.sum() >= 2 else a
    return float(np.std(sel) / np.mean(sel)) if len(sel) > 1 else 0.0


def build_irregular(cells, seed=1, regularity=4.0, area_cv=None, elongation=1.0, orientation=0.0,
                    spaces=0.0, diameter=150e-6, n_wall=96, clearance=0.95, pectin_gap=8e-6,
                    height=100e-6, rho0=1000.0, wall_mass_fraction=0.1, sph_cells=None,
                    voids=()):
    """Build an irregular tissue of ``cells`` cells (SI units; see the module's description).

    Parameters
    ----------
    cells : int
        Number of cells of the tessellation (before ``voids`` are removed).
    seed : int
        Seed of numpy's default_rng: the same seed and parameters give the same tissue.
    regularity : float
        Lloyd iterations K (0: Poisson-Voronoi; 4: moderately irregular; 20: near-regular); a
        fractional part is a partial last step. Ignored if ``area_cv`` is given.
    area_cv : None or float
        The coefficient of variation of the internal cells' areas to reach (the regularity is
        found by bisection between Lloyd iterations); BuildError if out of reach.
    elongation, orientation : float
        Stretch e >= 1 of the tessellation along the direction ``orientation`` (degrees from
        x): regular cells get a major / minor axis ratio of e along it.
    spaces : float
        Area fraction of the tissue's disc in intercellular spaces (cut junction corners).
    diameter : float
        D0 (m): the mean cell area inside the walls is pi D0^2 / 4.
    n_wall : int
        Mean wall particles per cell: the wall spacing is the mean wall perimeter / n_wall.
    clearance, pectin_gap, height, rho0, wall_mass_fraction, sph_cells :
        As for :func:`plantcell.tissue.build` (``sph_cells``: molecule IDs, 1 = the centre cell).
    voids : sequence of int
        Cells left out (indices in the builder's order, 0 = the centre cell).

    The returned :class:`Tissue` has ``pectin_share`` (metres of shared wall per pectin bond,
    for the coefficient include), ``outlines`` (each cell's polygon with its half of the pectin
    layer), ``region_area`` (the disc's) and ``stats``
    (the achieved statistics, see :func:`statistics`).
    """
    t_start = time.perf_counter()
    cells, seed, n_wall, voids = check_irregular(
        cells, seed, regularity, area_cv, elongation, orientation, spaces, diameter, n_wall,
        clearance, pectin_gap, height, rho0, wall_mass_fraction, voids)
    area0 = math.pi * diameter ** 2 / 4.0
    h = 0.5 * pectin_gap
    # work in units of D0 until the scale is set; the disc holds the cells' outlines (mean area
    # about pi/4 with the pectin layer) and the spaces
    radius = math.sqrt(cells / 4.0 / (1.0 - spaces))
    s_est = 6 * hexagon_side(1.0) * 1.05 / n_wall
    # the disc: edges of about half a wall spacing (its corners get no particle of their own)
    n_disc = max(64, int(math.ceil(2 * math.pi * radius / (0.5 * s_est))))
    fwd, inv = _stretch(elongation, orientation)
    disc = _disc(radius, n_disc)
    inner = np.hypot(*disc[0]) * math.cos(math.pi / n_disc) * (1 - 1e-12)
    region = _Region(disc @ fwd.T, inv, inner)
    ring = 4.0 * radius * math.sqrt(elongation)
    n_ghost = max(32, int(math.ceil(2 * math.pi * ring / (2.0 * radius))) * 4)
    ang = 2 * math.pi * np.arange(n_ghost) / n_ghost
    ghosts = np.column_stack([ring * np.cos(ang), ring * np.sin(ang)])
    rng = np.random.default_rng(seed)
    seeds = _seeds(rng, cells, radius, fwd)

    tol_cells = 1e-9 * max(radius, 1.0)
    args = (ghosts, region, inv, spaces, h, area0, voids, tol_cells, s_est)
    if area_cv is None:
        seeds = _relax(seeds, ghosts, region, regularity)
        geo = _geometry(seeds, *args)
    else:
        regularity, seeds, geo = _fit_cv(seeds, args, area_cv)
    outlines, out_labels, walls, lam, chamfer, region_area = geo
    t, nwalls, n_pectin, shared = _assemble(outlines, out_labels, walls, n_wall, h, clearance,
                                            sph_cells, rho0, area0, height,
                                            wall_mass_fraction, diameter, region_area)
    t.stats = statistics(t, nwalls)
    t.stats.update(seed=seed, regularity=regularity, requested_elongation=elongation,
                   requested_orientation=orientation, requested_spaces=spaces, chamfer=chamfer * lam,
                   pectin_bonds=n_pectin, shared_wall=shared, seconds=time.perf_counter() - t_start)
    return t


def _face_edge(wall, other, ax, ay, tx, ty, length):
    """The edge of a cell's wall (polygon, labels) that runs along the outline's face with the
    cell ``other`` (from (ax, ay) along the unit vector (tx, ty), ``length`` long): the only
    edge labelled ``other`` (a Voronoi cell shares one face with a neighbour); else, of those
    parallel to the face (a wall is its outline moved inwards), the one whose projection
    overlaps the face most (a traced face is a polyline). None if there is none."""
    w, lab = wall
    cand = [k for k in range(len(lab)) if lab[k] == other]
    if len(cand) <= 1:
        return cand[0] if cand else None
    best, best_k = 0.0, None
    for k in cand:
        p, q = w[k], w[(k + 1) % len(w)]
        dx, dy = q[0] - p[0], q[1] - p[1]
        ln = math.hypot(dx, dy)
        if ln == 0.0 or abs(dx * tx + dy * ty) < 0.99 * ln:
            continue
        u = sorted(((r[0] - ax) * tx + (r[1] - ay) * ty) for r in (p, q))
        over = min(u[1], length) - max(u[0], 0.0)
        if over > best:
            best, best_k = over, k
    return best_k


def _runs(labels):
    """The faces of an outline: [(label, [edge indices])], each a run of consecutive edges with
    one label (a Voronoi face is one edge, a traced one a polyline), in order; a run across
    the outline's start is one run."""
    n = len(labels)
    start = next((k for k in range(n) if labels[k] != labels[k - 1]), 0)
    runs = []
    for m in range(n):
        k = (start + m) % n
        if runs and labels[k] == runs[-1][0]:
            runs[-1][1].append(k)
        else:
            runs.append((labels[k], [k]))
    return runs


def _face_pectin(edges, wi, wj, corners_i, corners_j, arcs_i, arcs_j, fixed_i, fixed_j, h, s, tol,
                 npairs):
    """The pectin pairs along one face between cells i and j: ``edges`` its consecutive edges
    from cell i's side (A, unit direction t, outward normal n, length, the wall edge of each
    cell along it). Samples u along the face (arc length from its first corner) from where both
    walls begin to where both end, about s apart, each pair u -/+ h n about the face point (so
    exactly T_p apart), kept clear of the walls' corners (``_pectin_samples``); appended to the
    cells' fixed points with their arc positions on the walls. Returns (pairs so far, length
    sampled)."""
    starts = [0.0]
    for e in edges[:-1]:
        starts.append(starts[-1] + e[6])

    def ends(e, wi=wi, wj=wj):
        ax, ay, tx, ty, _, _, _, ki, kj = e
        ui = sorted(((q[0] - ax) * tx + (q[1] - ay) * ty) for q in (wi[ki], wi[(ki + 1) % len(wi)]))
        uj = sorted(((q[0] - ax) * tx + (q[1] - ay) * ty) for q in (wj[kj], wj[(kj + 1) % len(wj)]))
        return max(ui[0], uj[0]), min(ui[1], uj[1])

    lo = ends(edges[0])[0]
    hi = starts[-1] + ends(edges[-1])[1]
    if hi <= lo:
        return npairs, 0.0

    def at(u):
        """The face edge holding u and u's distance along it."""
        e = 0
        while e + 1 < len(edges) and u >= starts[e + 1]:
            e += 1
        return edges[e], u - starts[e]

    def ok(u):
        (ax, ay, tx, ty, nx, ny, _, _, _), v = at(u)
        cx, cy = ax + v * tx, ay + v * ty
        for (px, py), cs in (((cx - h * nx, cy - h * ny), corners_i),
                             ((cx + h * nx, cy + h * ny), corners_j)):
            for qx, qy in cs:
                d = math.hypot(px - qx, py - qy)
                if SNAP * s < d < SPACING_MIN * s - tol:
                    return False
        return True

    for u in _pectin_samples(lo, hi, s, tol, ok):
        (ax, ay, tx, ty, nx, ny, _, ki, kj), v = at(u)
        # arc positions: cell i runs along +t from its wall edge's start, cell j along -t
        u_i0 = (wi[ki][0] - ax) * tx + (wi[ki][1] - ay) * ty
        u_j0 = (wj[kj][0] - ax) * tx + (wj[kj][1] - ay) * ty
        key = npairs
        npairs += 1
        cx, cy = ax + v * tx, ay + v * ty
        fixed_i.append((arcs_i[ki] + (v - u_i0), (cx - h * nx, cy - h * ny), [("a", key)]))
        fixed_j.append((arcs_j[kj] + (u_j0 - v), (cx + h * nx, cy + h * ny), [("b", key)]))
    return npairs, hi - lo


def _assemble(outlines, out_labels, walls, n_wall, h, clearance, sph_cells, rho0, area0, height,
              wall_mass_fraction, diameter, region_area, soft_of=None):
    """From the cells' outlines (with their edge labels) and walls to the :class:`Tissue`: the
    pectin pairs along every shared face, the wall particles, the fluid, bonds and angles
    (shared by the Voronoi and the micrograph builder). ``soft_of(wall, labels)``: per wall
    vertex, True where it is no corner (no particle of its own, no corner for the pectin to
    keep clear of); None: the Voronoi rule (only the disc's fine polygon is soft). Returns
    (tissue, wall polygons, pectin bonds, metres of shared wall)."""
    ncell = len(outlines)
    # wall spacing from the mean wall perimeter
    s = float(np.mean([_perimeter(w) for w, _ in walls])) / n_wall
    tol = 1e-9 * s
    fixed = [[] for _ in range(ncell)]          # per cell: (arc position, (x, y), keys)
    arcs = []
    for w, lab in walls:
        cum = [0.0]
        for k in range(len(w)):
            q = w[(k + 1) % len(w)]
            cum.append(cum[-1] + math.hypot(q[0] - w[k][0], q[1] - w[k][1]))
        arcs.append(cum)
    soft = [soft_of(w, lab) if soft_of else None for w, lab in walls]
    # the wall corners a pectin particle keeps clear of (all vertices of a Voronoi wall)
    corners = [list(w) if sf is None else [q for q, x in zip(w, sf) if not x]
               for (w, _), sf in zip(walls, soft)]
    shared, npairs = 0.0, 0
    for i in range(ncell):
        p, lab = outlines[i], out_labels[i]
        for j, run in _runs(lab):
            if j <= i:
                continue
            # the face, from cell i's side, edge by edge: A -> B, outward normal, the two
            # cells' wall edges along it; a face vanished in one of the walls is cut there
            pieces, cur = [], []
            for k in run:
                ax, ay = p[k]
                bx, by = p[(k + 1) % len(p)]
                ln = math.hypot(bx - ax, by - ay)
                tx, ty = (bx - ax) / ln, (by - ay) / ln
                ki = _face_edge(walls[i], j, ax, ay, tx, ty, ln)
                kj = _face_edge(walls[j], i, ax, ay, tx, ty, ln)
                if ki is None or kj is None:
                    if cur:
                        pieces.append(cur)
                    cur = []
                    continue
                cur.append((ax, ay, tx, ty, ty, -tx, ln, ki, kj))
            if cur:
                pieces.append(cur)
            for edges in pieces:
                npairs, length = _face_pectin(edges, walls[i][0], walls[j][0], corners[i],
                                              corners[j], arcs[i], arcs[j], fixed[i], fixed[j],
                                              h, s, tol, npairs)
                shared += length

    # two pectin particles of a cell closer than SPACING_MIN x s (each snapped to the other
    # cell's corner on either side of a junction): the second pair goes
    removed = set()
    for c in range(ncell):
        per = arcs[c][-1]
        ps = sorted((t % per, keys[0][1]) for t, _, keys in fixed[c] if keys[0][1] not in removed)
        last = None
        for t, key in ps + ps[:1]:
            if key in removed:
                continue
            if last is not None:
                gap = (t - last) % per
                if tol < gap < SPACING_MIN * s - tol:
                    removed.add(key)
                    continue
            last = t
    if removed:
        fixed = [[f for f in cell if f[2][0][1] not in removed] for cell in fixed]

    with_fluid = _sph_cells(sph_cells, ncell)
    pos, typ, mol, bonds, angles = [], [], [], [], []
    partner = {}
    centres = []
    nwalls = []
    for c in range(1, ncell + 1):
        pts = _wall_points(walls[c - 1][0], walls[c - 1][1], fixed[c - 1], s, tol, soft[c - 1])
        if len(pts) < MIN_WALL:
            raise BuildError("n_wall", f"cell {c} gets only {len(pts)} wall particles at "
                                       f"--n-wall {n_wall} (at least {MIN_WALL}): raise n_wall "
                                       "or the regularity")
        first = len(pos) + 1
        ids = list(range(first, first + len(pts)))
        for pid, (x, y, keys) in zip(ids, pts):
            for key in keys:
                partner[key] = pid
        wall_xy = np.array([(x, y) for x, y, _ in pts])
        nwalls.append(wall_xy)
        centres.append(_centroid([tuple(q) for q in wall_xy]))
        pos.extend(wall_xy)
        typ.extend([1] * len(pts))
        mol.extend([c] * len(pts))
        n = len(pts)
        for k in range(n):
            bonds.append((1, ids[k], ids[(k + 1) % n]))
            angles.append((1, ids[k - 1], ids[k], ids[(k + 1) % n]))
        f = _fluid(wall_xy, s, clearance) if c in with_fluid else np.zeros((0, 2))
        if c in with_fluid and len(f) == 0:
            raise BuildError("clearance", f"no fluid grid in cell {c} keeps {clearance} "
                                          "spacings from its wall")
        pos.extend(f)
        typ.extend([2] * len(f))
        mol.extend([c] * len(f))
    seen = set()
    for key in range(npairs):
        a, b = partner.get(("a", key)), partner.get(("b", key))
        if a is None or b is None:
            continue
        pair = (min(a, b), max(a, b))
        if pair not in seen:
            seen.add(pair)
            bonds.append((2, pair[0], pair[1]))
    n_pectin = len(seen)

    m_fluid_table = rho0 * area0 * height
    masses = {1: wall_mass_fraction * m_fluid_table / n_wall, 2: rho0 * s ** 2 * height}
    rings = {c: int(BOUNDARY in out_labels[c - 1]) for c in range(1, ncell + 1)}
    t = Tissue(np.array(pos).reshape(-1, 2), np.array(typ), np.array(mol), bonds, angles, masses,
               s, hexagon_side(diameter), np.array(centres), rings, 2.0 * h,
               pectin_share=shared / n_pectin if n_pectin else None,
               outlines=[np.array(p) for p in outlines], region_area=region_area)
    return t, nwalls, n_pectin, shared


def _fit_cv(seeds, args, target):
    """The regularity whose internal cells have the area CV ``target``: whole Lloyd steps until
    the CV falls below it, then bisection on the last step's fraction."""
    ghosts, region = args[0], args[1]
    prev_seeds, prev_geo = seeds, _geometry(seeds, *args)
    prev_cv = _cv(prev_geo[2], prev_geo[1])
    if prev_cv <= target:
        raise BuildError("area_cv", f"the Poisson-Voronoi tissue (regularity 0) has an area CV of "
                                    f"{prev_cv:.3f} already, below the target {target}")
    for k in range(int(MAX_REGULARITY)):
        polys, _ = _voronoi(prev_seeds, ghosts, region)
        step = np.array([_centroid(p) for p in polys]) - prev_seeds
        nxt = prev_seeds + step
        geo = _geometry(nxt, *args)
        cv = _cv(geo[2], geo[1])
        if cv <= target:
            lo, hi = 0.0, 1.0
            best = (k + 1.0, nxt, geo, cv)
            for _ in range(30):
                mid = 0.5 * (lo + hi)
                g = _geometry(prev_seeds + mid * step, *args)
                c = _cv(g[2], g[1])
                if c > target:
                    lo = mid
                else:
                    hi = mid
                    best = (k + mid, prev_seeds + mid * step, g, c)
                if abs(c - target) < 2e-3 * target:
                    best = (k + mid, prev_seeds + mid * step, g, c)
                    break
            return best[0], best[1], best[2]
        if k > 10 and cv > 0.98 * prev_cv:
            break                       # no longer falling
        prev_seeds, prev_geo, prev_cv = nxt, geo, cv
    raise BuildError("area_cv", f"Lloyd iterations bring the area CV of this tissue down to "
                                f"{prev_cv:.3f}, not to {target}")


def statistics(tissue, walls=None):
    """The achieved statistics of an irregular tissue's cells (their wall-particle polygons):
    means and standard deviations of area, elongation, roundness, compactness, the mean
    orientation (degrees, from the doubled-angle mean) and its order parameter |<exp 2i phi>|
    (1: all aligned), for the internal cells (all if none is) and all cells; the space fraction
    of the disc (outside every outline), the particle counts per cell and the wall spacings
    (min, max, in units of the spacing s)."""
    if walls is None:
        walls = [tissue.positions[(tissue.molecules == c) & (tissue.types == 1)]
                 for c in range(1, tissue.ncell + 1)]
    shapes = [shape(w) for w in walls]
    inner = [c for c in range(1, tissue.ncell + 1) if tissue.rings.get(c, 0) == 0]
    if not inner:
        inner = list(range(1, tissue.ncell + 1))
    out = {}
    for name, sel in (("internal", inner), ("all", list(range(1, tissue.ncell + 1)))):
        sh = [shapes[c - 1] for c in sel]
        d = {}
        for q in ("area", "perimeter", "elongation", "roundness", "compactness"):
            v = np.array([x[q] for x in sh])
            d[q] = float(v.mean())
            d[q + "_sd"] = float(v.std())
        z = np.mean([math.cos(2 * x["orientation"]) + 1j * math.sin(2 * x["orientation"])
                     for x in sh])
        d["orientation"] = math.degrees(0.5 * math.atan2(z.imag, z.real))
        d["orientation_order"] = float(abs(z))
        d["cells"] = len(sel)
        out[name] = d
    gaps = []
    counts = []
    for w in walls:
        g = np.hypot(*(np.roll(w, -1, axis=0) - w).T)
        gaps.append((g.min(), g.max()))
        counts.append(len(w))
    out["wall_spacing"] = (min(g[0] for g in gaps) / tissue.spacing,
                           max(g[1] for g in gaps) / tissue.spacing)
    out["wall_particles"] = (min(counts), float(np.mean(counts)), max(counts))
    outlines = getattr(tissue, "outlines", None)
    area = getattr(tissue, "region_area", None)
    if outlines is not None and area:
        out["spaces"] = max(0.0, 1.0 - sum(_area([tuple(p) for p in o]) for o in outlines) / area)
    return out


def summary(tissue):
    """The statistics as a few printed lines."""
    st = tissue.stats
    a, b = st["internal"], st["all"]
    lines = [f"  irregular: seed {st['seed']}, regularity {st['regularity']:.3g}, disc radius "
             f"{math.sqrt(tissue.region_area / math.pi) * 1e6:.1f} um, {a['cells']} internal cells; "
             f"built in {st['seconds']:.2f} s",
             f"  area (internal / all): mean {a['area'] * 1e12:,.0f} / {b['area'] * 1e12:,.0f} um^2, "
             f"CV {a['area_sd'] / a['area']:.3f} / {b['area_sd'] / b['area']:.3f}",
             f"  elongation: mean {a['elongation']:.3f} sd {a['elongation_sd']:.3f} (requested "
             f"stretch {st['requested_elongation']:g}); orientation {a['orientation']:.1f} deg, "
             f"order {a['orientation_order']:.2f} (requested {st['requested_orientation']:g})",
             f"  roundness {a['roundness']:.3f}, compactness {a['compactness']:.3f}; spaces "
             f"{st.get('spaces', 0.0):.4f} (requested {st['requested_spaces']:g})",
             f"  wall spacing s {tissue.spacing * 1e6:.3f} um, consecutive {st['wall_spacing'][0]:.2f}"
             f"-{st['wall_spacing'][1]:.2f} s; wall particles per cell {st['wall_particles'][0]}-"
             f"{st['wall_particles'][2]} (mean {st['wall_particles'][1]:.1f}); "
             f"{st['pectin_bonds']} pectin bonds, "
             + (f"{tissue.pectin_share * 1e6:.3f} um of shared wall each"
                if tissue.pectin_share else "none")]
    return "\n".join(lines)
