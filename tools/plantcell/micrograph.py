"""Tissues from a segmented micrograph for PLANTCELL: a label image (one integer per cell, 0 for
the spaces between cells) and its pixel size turned into cells.

    python3 -m plantcell.tissue --micrograph cells.png --pixel-size 5e-6 --n-wall 48 \\
        --fluid coarse --out t.data

:func:`build_micrograph` returns the same :class:`plantcell.tissue.Tissue` as the other builders
(numbering, types, bonds, angles; pectin pairs and wall particles by the irregular builder's
rules, :func:`plantcell.irregular._assemble`). The construction, in order:

1. **Labels**: the image (PNG or TIFF, one channel of whole numbers; ``skimage.io``) is read
   with row 0 at the top; ``expand`` pixels of label growth (``skimage.segmentation.
   expand_labels``) close the thin unlabelled lines some segmentations draw between cells. A
   region of 0 that touches the image's edge is outside the tissue; one that does not is an
   intercellular space. A cell is the largest 4-connected piece of its label (other pieces
   become space); a hole of 0 inside a cell is filled (a cell inside a cell is refused). Cells
   that touch the image's edge are cut by it and are dropped (``keep_border`` keeps them), as
   are specks smaller than ``min_area`` x the median cell area.
2. **Tracing**: the boundaries between pixels of different labels (the pixel edges) form a
   planar graph; a face is a chain of pixel edges between two junctions (a pixel corner where
   three labels meet or a cell meets itself diagonally) or a closed loop, with one label on
   each side: a cell, a space or the outside. Each face is traced once, so two neighbouring
   cells share its points exactly.
3. **Smoothing and resampling**: each face's staircase is smoothed along its length by a
   Gaussian of ``smooth`` pixels (its ends, the junctions, fixed) and simplified by Douglas-
   Peucker to within ``tolerance`` pixels (``skimage.measure.approximate_polygon``): the
   cell's outline, the polygon of its faces, is the cell with its half of the pectin layer,
   as the label image shows it (the boundary between two labels is the middle lamella).
4. **Walls**: each outline moved inwards by T_p / 2 (every edge line offset, consecutive lines
   intersected; edges that turn over drop out), corners sharper than 100 deg cut at about a
   wall spacing, then the irregular builder's pectin pairs (exactly T_p apart across every
   shared face, sampled along the face's polyline), wall particles (about the mean wall
   perimeter / ``n_wall`` apart; a bend of a face under 30 deg is no corner) and fluid (a
   square grid in each wall's kernel: the whole cell when it is convex).

Cell 1 is the cell nearest the tissue's centroid, IDs increase outwards; ``rings`` is 1 for
the cells that touch the outside (the tissue's border), 0 for the others; ``tissue.stats``
holds each cell's image label (``labels``), the dropped labels and the achieved statistics
(:func:`plantcell.irregular.statistics`). The coordinates are the image's (x to the right, y
up, the origin at the tissue's centroid), in metres.
"""

import math
import time

import numpy as np

from .irregular import (BOUNDARY, MIN_WALL, SPACE, _area, _assemble, _blunt, _centroid,
                        _perimeter, statistics)
from .tissue import BuildError, _positive_finite

MAX_PIXELS = 100_000_000
MAX_SMOOTH = 50.0
MAX_TOLERANCE = 10.0
MAX_EXPAND = 50


# ------------------------------------------------------------------ the image ----------------

def read_labels(path):
    """The label image at ``path`` as a 2-d integer array (row 0 at the top); BuildError
    naming the file when it is not one (colour, fractional or negative values)."""
    try:
        from skimage import io
    except ImportError as err:
        raise BuildError("micrograph", f"reading a label image needs scikit-image ({err}): "
                                       "apt-get install python3-skimage") from err
    try:
        img = io.imread(str(path))
    except (OSError, ValueError) as err:
        raise BuildError("micrograph", f"cannot read the label image {path} ({err})") from err
    img = np.asarray(img)
    if img.ndim == 3 and img.shape[2] in (3, 4) and all(
            np.array_equal(img[..., 0], img[..., k]) for k in (1, 2)):
        img = img[..., 0]      # a grey image saved as RGB(A): its first channel
    if img.ndim != 2:
        raise BuildError("micrograph", f"the label image {path} has shape {img.shape}: a label "
                                       "image has one channel of whole numbers (one per cell, "
                                       "0 for spaces), not colours")
    return check_labels(img, str(path))


def check_labels(labels, name="the label image"):
    """``labels`` as an int64 array after checking it is a 2-d image of whole numbers >= 0."""
    a = np.asarray(labels)
    if a.ndim != 2 or min(a.shape) < 3:
        raise BuildError("micrograph", f"{name} must be a 2-d image of at least 3 x 3 pixels, "
                                       f"got shape {a.shape}")
    if a.size > MAX_PIXELS:
        raise BuildError("micrograph", f"{name} has {a.size:,} pixels, more than "
                                       f"{MAX_PIXELS:,}")
    if a.dtype.kind == "f":
        if not np.all(np.isfinite(a)) or np.any(a != np.round(a)):
            raise BuildError("micrograph", f"{name} has values that are not whole numbers: a "
                                           "label image has one integer per cell")
    elif a.dtype.kind not in "iub":
        raise BuildError("micrograph", f"{name} has values of type {a.dtype}, not integers")
    a = a.astype(np.int64)
    if a.min() < 0:
        raise BuildError("micrograph", f"{name} has the negative label {int(a.min())}: labels "
                                       "are 0 (spaces) or a cell's number")
    return a


OUT = -1          # pixel classes after preparation: the outside, an intercellular space
GAP = 0


def _prepare(labels, expand, keep_border, min_area):
    """Cells as 1..n (a label per cell, y up, one pixel of outside around), spaces 0, outside
    -1; the image label of each cell; the labels dropped and why."""
    from scipy import ndimage
    a = labels
    if expand > 0:
        from skimage.segmentation import expand_labels
        a = expand_labels(a, distance=expand)
    dropped = {}
    ids = [int(v) for v in np.unique(a) if v != 0]
    if not ids:
        raise BuildError("micrograph", "the label image has no cell (every pixel is 0)")
    out = np.zeros(a.shape, dtype=np.int64)
    four = ndimage.generate_binary_structure(2, 1)
    objects = ndimage.find_objects(a)
    for lab in ids:
        sl = objects[lab - 1]
        mask = a[sl] == lab
        comp, n = ndimage.label(mask, structure=four)
        if n > 1:
            sizes = np.bincount(comp.ravel())[1:]
            mask = comp == (int(np.argmax(sizes)) + 1)
        filled = ndimage.binary_fill_holes(mask)
        inside = set(int(v) for v in np.unique(a[sl][filled & ~mask])) - {0, lab}
        if inside:
            raise BuildError("micrograph", f"label {min(inside)} lies inside another cell "
                                           f"(label {lab} surrounds it): merge the two or "
                                           "give the inner one label 0")
        sub = out[sl]
        sub[filled] = lab
    if not keep_border:
        edge = set(int(v) for v in np.unique(np.concatenate(
            [out[0], out[-1], out[:, 0], out[:, -1]])) if v != 0)
        for lab in edge:
            out[out == lab] = 0
            dropped[lab] = "cut by the image's edge"
    areas = np.bincount(out.ravel())
    kept = [lab for lab in ids if lab not in dropped]
    if not kept:
        raise BuildError("micrograph", "every cell of the label image touches its edge: none "
                                       "is whole (keep_border / --keep-border keeps them)")
    median = float(np.median(areas[kept]))
    for lab in kept:
        if areas[lab] < min_area * median:
            out[out == lab] = 0
            dropped[lab] = f"{areas[lab]} pixels, below {min_area:g} x the median {median:g}"
    kept = [lab for lab in kept if lab not in dropped]
    # 0 regions that reach the image's edge are outside the tissue
    gaps, n = ndimage.label(out == 0, structure=four)
    border = set(np.unique(np.concatenate([gaps[0], gaps[-1], gaps[:, 0], gaps[:, -1]])))
    border.discard(0)
    cls = np.where(out > 0, 0, GAP)
    if border:
        cls[np.isin(gaps, list(border))] = OUT
    index = {lab: k + 1 for k, lab in enumerate(kept)}
    lut = np.zeros(int(out.max()) + 1, dtype=np.int64)
    for lab, k in index.items():
        lut[lab] = k
    cls = np.where(out > 0, lut[out], cls)
    cls = np.pad(cls[::-1], 1, constant_values=OUT)          # y up, one pixel of outside
    return cls, kept, dropped


# ------------------------------------------------------------------ tracing ------------------

def _cracks(cls):
    """Every pixel edge between two classes, directed so that ``left`` is on its left (x to
    the right, y up; pixel (r, c) covers [c, c+1] x [r, r+1]): start and end corners as
    (x, y) integer arrays, left and right classes."""
    ny, nx = cls.shape
    # vertical edges at x = c between pixels (r, c-1) and (r, c), upwards: left is (r, c-1)
    r, c = np.nonzero(cls[:, 1:] != cls[:, :-1])
    c = c + 1
    v0 = np.column_stack([c, r])
    v1 = np.column_stack([c, r + 1])
    vl, vr = cls[r, c - 1], cls[r, c]
    # horizontal edges at y = r between pixels (r-1, c) and (r, c), to the right: left (r, c)
    r2, c2 = np.nonzero(cls[1:, :] != cls[:-1, :])
    r2 = r2 + 1
    h0 = np.column_stack([c2, r2])
    h1 = np.column_stack([c2 + 1, r2])
    hl, hr = cls[r2, c2], cls[r2 - 1, c2]
    return (np.vstack([v0, h0]), np.vstack([v1, h1]), np.concatenate([vl, hl]),
            np.concatenate([vr, hr]))


def _faces(cls):
    """The faces of the label graph: [(left, right, (m, 2) corner points, closed)], each face
    once, oriented so that ``left`` is on its left (an open face runs from junction to
    junction, a closed one lists its corners once); faces between two non-cells skipped."""
    start, end, left, right = _cracks(cls)
    keep = (left > 0) | (right > 0)
    start, end, left, right = start[keep], end[keep], left[keep], right[keep]
    width = cls.shape[1] + 1
    s_id = (start[:, 1] * width + start[:, 0]).tolist()
    e_id = (end[:, 1] * width + end[:, 0]).tolist()
    left, right = left.tolist(), right.tolist()
    inc = {}
    for k in range(len(s_id)):
        inc.setdefault(s_id[k], []).append(k)
        inc.setdefault(e_id[k], []).append(k)
    # a corner that ends a face: three or four pixel edges meet there (three classes, or a
    # class that touches itself diagonally)
    junction = {v for v, cr in inc.items() if len(cr) != 2}
    seen = [False] * len(s_id)

    def walk(k, forward):
        """From crack k (forward: out of its end) along its face: the corners reached, up to a
        junction (included), and whether the walk came back to crack k (a closed face). At a
        corner of two pixel edges the same two classes are on the same sides."""
        pts = []
        cur, fwd = k, forward
        while True:
            v = e_id[cur] if fwd else s_id[cur]
            pts.append(v)
            if v in junction:
                return pts, False
            a, b = inc[v]
            nxt = b if a == cur else a
            if nxt == k:
                return pts, True
            seen[nxt] = True
            cur, fwd = nxt, s_id[nxt] == v

    faces = []
    for k in range(len(s_id)):
        if seen[k]:
            continue
        seen[k] = True
        ahead, closed = walk(k, True)
        if closed:
            ids = [s_id[k]] + ahead[:-1]
        else:
            back, _ = walk(k, False)
            ids = back[::-1] + ahead
        ids = np.array(ids)
        faces.append((left[k], right[k], np.column_stack([ids % width, ids // width]).astype(float),
                      closed))
    return faces


# ------------------------------------------------------------------ smoothing ----------------

def _smooth(xy, closed, sigma):
    """A traced face smoothed along its length by a Gaussian of ``sigma`` corners (pixels);
    an open face keeps its ends (the deviation from its chord is extended oddly past them)."""
    from scipy.ndimage import gaussian_filter1d
    if sigma <= 0 or len(xy) < 3:
        return xy.copy()
    if closed:
        return gaussian_filter1d(xy, sigma, axis=0, mode="wrap")
    t = np.linspace(0.0, 1.0, len(xy))[:, None]
    chord = xy[0] + t * (xy[-1] - xy[0])
    r = xy - chord
    m = min(len(r) - 1, int(math.ceil(4 * sigma)))
    ext = np.vstack([-r[1:m + 1][::-1], r, -r[-m - 1:-1][::-1]])
    out = gaussian_filter1d(ext, sigma, axis=0, mode="nearest")[m:m + len(r)] + chord
    out[0], out[-1] = xy[0], xy[-1]
    return out


def _shoelace(p):
    """Signed area of the closed polygon p (counter-clockwise positive)."""
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _simplify(xy, closed, tolerance):
    """Douglas-Peucker to within ``tolerance`` (pixels; ``skimage.measure.approximate_polygon``,
    whose vertices are points of the face), then the area the chords cut off given back: the
    interior vertices move along their normals by the one distance that makes the area on the
    face's left what it was (a chord of a convex arc lies inside it, so plain Douglas-Peucker
    shrinks every round cell by about 2/3 x tolerance x perimeter; the chord of a pixel
    staircase lies to one side of it). The ends (junctions) stay; a face simplified to one
    chord keeps its middle point to move; a closed face keeps its first point."""
    from skimage.measure import approximate_polygon
    if closed:
        out = approximate_polygon(np.vstack([xy, xy[:1]]), tolerance)[:-1]
        if len(out) < 3:
            return xy
        lost = _shoelace(xy) - _shoelace(out)
        movable = np.ones(len(out), dtype=bool)
    else:
        out = approximate_polygon(xy, tolerance)
        if len(out) < 3:
            if len(xy) < 3:
                return out
            out = np.vstack([out[:1], xy[len(xy) // 2], out[-1:]])    # a straight face: its middle
        # the area between the face and its chords: the closed path face -> chords backwards
        lost = _shoelace(np.vstack([xy, out[::-1][1:-1]]))
        movable = np.zeros(len(out), dtype=bool)
        movable[1:-1] = True
    ring = out
    # unit normals to the left of each edge, averaged at the vertices (ends: their one edge)
    e = np.diff(np.vstack([ring, ring[:1]]) if closed else ring, axis=0)
    ln = np.hypot(e[:, 0], e[:, 1])
    nrm = np.column_stack([-e[:, 1], e[:, 0]]) / ln[:, None]
    if closed:
        prev, nxt = np.roll(nrm, 1, axis=0), nrm
        lprev, lnext = np.roll(ln, 1), ln
    else:
        prev = np.vstack([nrm[:1], nrm])
        nxt = np.vstack([nrm, nrm[-1:]])
        lprev = np.concatenate([[0.0], ln])
        lnext = np.concatenate([ln, [0.0]])
    n_v = prev + nxt
    n_v /= np.hypot(n_v[:, 0], n_v[:, 1])[:, None]
    # moving vertex k by d along its normal changes the area by about d (l_prev + l_next) / 2
    # on its right: the area lost (on the left) comes back by moving them right
    gain = float(np.sum(((lprev + lnext) / 2)[movable]))
    d = lost / gain if gain > 0 else 0.0
    out = out.copy()
    out[movable] -= d * n_v[movable]
    return out


# ------------------------------------------------------------------ polygons -----------------

def _crossing(poly):
    """The first pair of non-adjacent edges of a closed polygon that cross, or None."""
    p = np.asarray(poly, dtype=float)
    n = len(p)
    a, b = p, np.roll(p, -1, axis=0)
    for k in range(n):
        j = np.arange(k + 2, n if k > 0 else n - 1)
        if len(j) == 0:
            continue
        c, d = a[j], b[j]

        def orient(p0, p1, q):
            return (p1[..., 0] - p0[..., 0]) * (q[..., 1] - p0[..., 1]) - \
                   (p1[..., 1] - p0[..., 1]) * (q[..., 0] - p0[..., 0])
        o1 = orient(a[k], b[k], c)
        o2 = orient(a[k], b[k], d)
        o3 = orient(c, d, a[k][None, :])
        o4 = orient(c, d, b[k][None, :])
        hit = (o1 * o2 < 0) & (o3 * o4 < 0)
        if np.any(hit):
            return k, int(j[np.argmax(hit)])
    return None


def _offset(poly, labels, h):
    """The polygon with every edge line moved inwards by h, consecutive lines intersected;
    an edge that turns over drops out (its neighbours' lines meet). Returns (polygon, labels),
    empty if fewer than 3 edges are left."""
    n = len(poly)
    lines = []
    for k in range(n):
        (px, py), (qx, qy) = poly[k], poly[(k + 1) % n]
        ln = math.hypot(qx - px, qy - py)
        if ln > 0.0:
            nx, ny = (qy - py) / ln, -(qx - px) / ln
            lines.append((nx, ny, nx * px + ny * py - h, (px, py), labels[k]))
    while len(lines) >= 3:
        m = len(lines)
        pts = []
        for k in range(m):
            n1x, n1y, d1, _, _ = lines[k - 1]
            n2x, n2y, d2, (px, py), _ = lines[k]
            det = n1x * n2y - n1y * n2x
            if abs(det) < 1e-12:        # straight on: the corner moves along the normal
                pts.append((px - h * n2x, py - h * n2y))
            else:
                pts.append(((d1 * n2y - d2 * n1y) / det, (n1x * d2 - n2x * d1) / det))
        # edge k runs along t = (-n_y, n_x); one that points backwards has turned over
        runs = [(pts[(k + 1) % m][0] - pts[k][0]) * -lines[k][1] +
                (pts[(k + 1) % m][1] - pts[k][1]) * lines[k][0] for k in range(m)]
        worst = int(np.argmin(runs))
        if runs[worst] > 0.0:
            return pts, [ln[4] for ln in lines]
        lines.pop(worst)
    return [], []


SOFT_TURN = 30.0     # a vertex inside a face that turns less than this (degrees) is no corner


def _soft(wall, labels):
    """Per wall vertex: True inside a traced face (the same label on both sides) where the wall
    turns by less than SOFT_TURN: a bend of the polyline, not a corner (no particle of its
    own; the wall particles and pectin pairs run on at about s)."""
    n = len(wall)
    out = []
    for k in range(n):
        if labels[k - 1] != labels[k]:
            out.append(False)
            continue
        (ax, ay), (bx, by), (cx, cy) = wall[k - 1], wall[k], wall[(k + 1) % n]
        turn = abs(math.degrees(math.atan2((bx - ax) * (cy - by) - (by - ay) * (cx - bx),
                                           (bx - ax) * (cx - bx) + (by - ay) * (cy - by))))
        out.append(turn < SOFT_TURN)
    return out


# ------------------------------------------------------------------ the builder --------------

def check_micrograph(pixel_size, smooth=1.0, tolerance=0.25, expand=0, min_area=0.1,
                     n_wall=96, clearance=0.95, pectin_gap=8e-6, height=100e-6, rho0=1000.0,
                     wall_mass_fraction=0.1):
    """BuildError naming the first parameter out of range (before the image is read)."""
    _positive_finite("pixel_size", pixel_size)
    for name, value, hi in (("smooth", smooth, MAX_SMOOTH), ("tolerance", tolerance, MAX_TOLERANCE)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and 0 <= value <= hi):
            raise BuildError(name, f"{name} must be 0-{hi:g} pixels, got {value}")
    if not (isinstance(expand, int) and 0 <= expand <= MAX_EXPAND):
        raise BuildError("expand", f"expand must be a whole number of pixels 0-{MAX_EXPAND}, "
                                   f"got {expand}")
    if not (isinstance(min_area, (int, float)) and 0 <= min_area < 1):
        raise BuildError("min_area", f"min_area must be in [0, 1) (a fraction of the median "
                                     f"cell area), got {min_area}")
    if not (isinstance(n_wall, int) and n_wall >= MIN_WALL):
        raise BuildError("n_wall", f"n_wall must be a whole number >= {MIN_WALL}, got {n_wall}")
    for name, value in (("clearance", clearance), ("pectin_gap", pectin_gap), ("height", height),
                        ("rho0", rho0), ("wall_mass_fraction", wall_mass_fraction)):
        _positive_finite(name, value)


def build_micrograph(labels, pixel_size, smooth=1.0, tolerance=0.25, expand=0, min_area=0.1,
                     keep_border=False, n_wall=96, clearance=0.95, pectin_gap=8e-6,
                     height=100e-6, rho0=1000.0, wall_mass_fraction=0.1, sph_cells=None):
    """Build the tissue of a label image (SI units; see the module's description).

    Parameters
    ----------
    labels : str, path or 2-d integer array
        The label image (a file is read by :func:`read_labels`): one whole number per cell,
        0 for the spaces between cells and the background; row 0 is the image's top.
    pixel_size : float
        The side of a pixel (m).
    smooth, tolerance : float
        The Gaussian smoothing of each traced face and the Douglas-Peucker tolerance of its
        simplification, in pixels (0 keeps the pixel staircase).
    expand : int
        Pixels by which the labels grow into 0 first (closes 1-2 pixel lines between cells).
    min_area : float
        Cells smaller than this fraction of the median cell area are dropped (specks).
    keep_border : bool
        Keep the cells that touch the image's edge (cut by it); by default they are dropped.
    n_wall : int
        Mean wall particles per cell: the wall spacing is the mean wall perimeter / n_wall.
    clearance, pectin_gap, height, rho0, wall_mass_fraction, sph_cells :
        As for :func:`plantcell.tissue.build` (``sph_cells``: molecule IDs, 1 = the centre cell).

    The wall mass per particle is the hexagonal convention's with D0 the diameter of the mean
    wall area (every cell's wall the same mass per unit length). ``tissue.stats`` has the
    statistics of :func:`plantcell.irregular.statistics`, ``labels`` (each cell's image label,
    by molecule ID), ``dropped`` (label: why) and ``outlines_px`` (each outline in pixels, the
    image's frame: x = column, y = row from the top, the frame of ``skimage.measure``).
    """
    t_start = time.perf_counter()
    check_micrograph(pixel_size, smooth, tolerance, expand, min_area, n_wall, clearance,
                     pectin_gap, height, rho0, wall_mass_fraction)
    img = read_labels(labels) if not isinstance(labels, np.ndarray) else check_labels(labels)
    cls, kept, dropped = _prepare(img, expand, keep_border, min_area)
    ncell = len(kept)
    ny_pad = cls.shape[0]
    # faces, smoothed and simplified once (both cells share them)
    faces = []
    for left, right, xy, closed in _faces(cls):
        pts = _simplify(_smooth(xy, closed, smooth), closed, tolerance) if tolerance > 0 else \
            _smooth(xy, closed, smooth)
        faces.append((left, right, pts, closed))

    def other(c):
        return c - 1 if c > 0 else (SPACE if c == GAP else BOUNDARY)

    outlines, out_labels = [], []
    for c in range(1, ncell + 1):
        mine = []
        for left, right, pts, closed in faces:
            if left == c:
                mine.append((pts, other(right), closed))
            elif right == c:
                mine.append((pts[::-1], other(left), closed))
        lab_c = kept[c - 1]
        if any(cl for _, _, cl in mine):
            if len(mine) != 1:
                raise BuildError("micrograph", f"label {lab_c}: its boundary is not one loop "
                                               "(it surrounds another region)")
            pts, o, _ = mine[0]
            poly, lab = [tuple(q) for q in pts], [o] * len(pts)
        else:
            by_start = {}
            for pts, o, _ in mine:
                key = (pts[0][0], pts[0][1])
                if key in by_start:
                    x, y = key
                    raise BuildError("micrograph", f"label {lab_c} touches itself at pixel corner "
                                                   f"({x - 1:.0f}, {ny_pad - 1 - y:.0f}) (x, y "
                                                   "from the top left): one cell, two pieces "
                                                   "joined at a corner; relabel one")
                by_start[key] = (pts, o)
            poly, lab = [], []
            pts, o = mine[0][0], mine[0][1]
            for _ in range(len(mine)):
                poly.extend(tuple(q) for q in pts[:-1])
                lab.extend([o] * (len(pts) - 1))
                nxt = by_start.pop((pts[-1][0], pts[-1][1]), None)
                if nxt is None:
                    break
                pts, o = nxt
            if by_start:
                raise BuildError("micrograph", f"label {lab_c}: its boundary is not one loop "
                                               "(it surrounds another region)")
        hit = _crossing(poly)
        if hit is not None or _area(poly) <= 0:
            raise BuildError("tolerance", f"label {lab_c}: its simplified outline crosses "
                                          f"itself at tolerance {tolerance} pixels: lower "
                                          "--tolerance or --smooth")
        outlines.append(poly)
        out_labels.append(lab)
    # pixels -> metres, the origin at the tissue's centroid; cell order outwards from it
    areas = np.array([_area(p) for p in outlines])
    cen = np.array([_centroid(p) for p in outlines])
    origin = (areas[:, None] * cen).sum(axis=0) / areas.sum()
    d = np.hypot(*(cen - origin).T)
    order = [int(k) for k in np.lexsort((cen[:, 1], cen[:, 0], np.round(d, 6)))]
    new_id = {old: k for k, old in enumerate(order)}
    outlines_px = [[(x - 1.0, ny_pad - 1.0 - y) for x, y in outlines[i]] for i in order]
    outlines = [[((x - origin[0]) * pixel_size, (y - origin[1]) * pixel_size)
                 for x, y in outlines[i]] for i in order]
    out_labels = [[new_id[v] if v >= 0 else v for v in out_labels[i]] for i in order]
    labels_of = [kept[i] for i in order]
    # walls: T_p/2 inside the outlines, sharp corners cut at about a wall spacing
    h = 0.5 * pectin_gap
    s_est = float(np.mean([_perimeter(p) for p in outlines])) / n_wall
    walls = []
    for c, (p, lab) in enumerate(zip(outlines, out_labels), start=1):
        w = _blunt(*_offset(p, lab, h), s_est)
        if len(w[0]) < 3 or _area(w[0]) <= 0 or _crossing(w[0]) is not None:
            raise BuildError("pectin_gap", f"label {labels_of[c - 1]} (cell {c}): its wall, "
                                           f"T_p/2 = {h * 1e6:.3g} um inside its outline, "
                                           "vanishes or crosses itself: the cell is too thin "
                                           "for the pectin gap at this pixel size, or its "
                                           "outline turns in steps shorter than T_p/2 (raise "
                                           "--smooth or --tolerance)")
        walls.append(w)
    area0 = float(np.mean([_area(w) for w, _ in walls]))
    diameter = math.sqrt(4.0 * area0 / math.pi)
    region_area = float(np.count_nonzero(cls >= 0)) * pixel_size ** 2
    t, nwalls, n_pectin, shared = _assemble(outlines, out_labels, walls, n_wall, h, clearance,
                                            sph_cells, rho0, area0, height, wall_mass_fraction,
                                            diameter, region_area, soft_of=_soft)
    t.stats = statistics(t, nwalls)
    t.stats.update(seed=None, regularity=None, requested_elongation=None,
                   requested_orientation=None, requested_spaces=None, pectin_bonds=n_pectin,
                   shared_wall=shared, labels=labels_of, dropped=dropped,
                   outlines_px=[np.array(p) for p in outlines_px], pixel_size=pixel_size,
                   image_shape=img.shape, seconds=time.perf_counter() - t_start)
    return t


def summary(tissue):
    """The statistics as a few printed lines."""
    st = tissue.stats
    a = st["internal"]
    drop = st["dropped"]
    edge = sum(1 for why in drop.values() if why.startswith("cut"))
    lines = [f"  micrograph: {st['image_shape'][1]} x {st['image_shape'][0]} pixels of "
             f"{st['pixel_size'] * 1e6:.3g} um, {tissue.ncell} cells ({a['cells']} internal); "
             f"dropped {edge} cut by the edge, {len(drop) - edge} specks; built in "
             f"{st['seconds']:.2f} s",
             f"  area (internal): mean {a['area'] * 1e12:,.0f} um^2, CV {a['area_sd'] / a['area']:.3f}; "
             f"elongation {a['elongation']:.3f} sd {a['elongation_sd']:.3f}; orientation "
             f"{a['orientation']:.1f} deg (order {a['orientation_order']:.2f})",
             f"  roundness {a['roundness']:.3f}, compactness {a['compactness']:.3f}; spaces "
             f"{st.get('spaces', 0.0):.4f} of the tissue",
             f"  wall spacing s {tissue.spacing * 1e6:.3f} um, consecutive {st['wall_spacing'][0]:.2f}"
             f"-{st['wall_spacing'][1]:.2f} s; wall particles per cell {st['wall_particles'][0]}-"
             f"{st['wall_particles'][2]} (mean {st['wall_particles'][1]:.1f}); "
             f"{st['pectin_bonds']} pectin bonds"]
    return "\n".join(lines)
