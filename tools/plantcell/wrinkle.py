"""Wall wrinkling of every cell, per dump frame: solidity and inward folds of the wall polygon.

A taut cell is convex: its wall polygon fills its convex hull (solidity A / A_hull = 1) and
turns the same way at every wall particle. A wrinkled wall folds inwards: the solidity drops
below 1 and the polygon has concave stretches. A fold is a run of consecutive wall particles
at which the wall turns clockwise (inwards, for the builder's counter-clockwise walls) by more
than --fold-deg degrees in all; a straight or bulging wall has none, whatever its noise.

    python3 -m plantcell.wrinkle tissue19.dump --cells tissue19.csv.cells

Reads LAMMPS text dumps with columns id mol type x y (as examples/common/drying.in writes).
A missing, empty, truncated or garbled dump or .cells file, or one without those columns, is
reported in one line (file, line and frame) with exit status 2.
"""

import csv
import sys

import numpy as np

from . import cli
from .dump import frames

DUMP_COLUMNS = ("id", "mol", "type", "x", "y")


def polygon_area(p):
    """Signed shoelace area of the closed polygon p (n x 2), > 0 counter-clockwise."""
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def convex_hull(p):
    """Counter-clockwise convex hull of the points p (monotone chain), as an array."""
    pts = sorted(map(tuple, p))

    def half(points):
        out = []
        for q in points:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (q[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (q[0] - out[-2][0])) <= 0.0:
                out.pop()
            out.append(q)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]))


def turning_angles(p):
    """Signed turning angle at every vertex of the closed polygon p (> 0: counter-clockwise)."""
    a = p - np.roll(p, 1, axis=0)
    b = np.roll(p, -1, axis=0) - p
    return np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], np.sum(a * b, axis=1))


def folds(p, fold_deg=10.0):
    """Number of inward folds: maximal runs of clockwise turning whose sum exceeds fold_deg."""
    t = turning_angles(p)
    if np.all(t < 0.0):
        return 0 if -np.sum(t) < np.radians(fold_deg) else 1
    start = int(np.argmax(t >= 0.0))    # begin the scan where the wall turns outwards
    t = np.roll(t, -start)
    count, run = 0, 0.0
    for v in list(t) + [0.0]:
        if v < 0.0:
            run += v
        else:
            count += run < -np.radians(fold_deg)
            run = 0.0
    return count


def wall_measures(p, fold_deg=10.0):
    """(solidity, folds) of one wall polygon ordered counter-clockwise."""
    if len(p) < 3:
        raise ValueError(f"a wall polygon needs at least 3 particles, got {len(p)}")
    hull = polygon_area(convex_hull(p))
    if not hull > 0:
        raise ValueError(f"a wall polygon of {len(p)} particles encloses no area")
    return polygon_area(p) / hull, folds(p, fold_deg)


def walls(cols, wall_type=1):
    """Yield (cell, wall polygon n x 2 in atom-ID order, fluid points) for one dump frame."""
    wall = cols["type"] == wall_type
    xy = np.column_stack([cols["x"], cols["y"]])
    for c in np.unique(cols["mol"]):
        mine = cols["mol"] == c
        sel = wall & mine
        order = np.argsort(cols["id"][sel])
        yield int(c), xy[sel][order], xy[~wall & mine]


def frame_measures(cols, wall_type=1, fold_deg=10.0):
    """{cell: (solidity, folds)} for one dump frame: each cell's wall particles in ID order."""
    return {c: wall_measures(p, fold_deg) for c, p, _ in walls(cols, wall_type)}


def draw_walls(cols, out_png, keep=None, wall_type=1, title=None, moisture=None):
    """Picture of one frame's wall polygons (the cells in keep, or all): each wall as a closed
    line through its particles, the fluid as dots, coloured by the cell's X/X0 when moisture
    ({cell: X/X0}) is given; the folds show at this scale."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 7), dpi=130)
    norm = None
    if moisture:    # a uniform tissue gets a range of +-0.05 around its one value
        lo, hi = min(moisture.values()), max(moisture.values())
        pad = 0.05 if hi - lo < 1e-6 else 0.0
        norm = plt.Normalize(lo - pad, hi + pad)
    for c, p, fluid in walls(cols, wall_type):
        if keep is not None and c not in keep:
            continue
        colour = plt.cm.viridis(norm(moisture[c])) if moisture else "lightskyblue"
        ax.plot(fluid[:, 0] * 1e6, fluid[:, 1] * 1e6, ".", ms=1.5, color=colour)
        ring = np.vstack([p, p[:1]]) * 1e6
        ax.plot(ring[:, 0], ring[:, 1], "-", lw=1.0, color="sienna")
    if moisture:
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax, shrink=0.8,
                     label="cell X/X0 (fluid colour)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (um)")
    ax.set_ylabel("y (um)")
    if title:
        ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out_png)
    plt.close(fig)


def _cells_rows(cells_csv, columns):
    rows = cli.read_csv(cells_csv, columns, what="fix plantcell/drying .cells file")
    for r in rows:
        for c in columns:
            if c != "X" and not float(r[c]).is_integer():
                raise ValueError(f"{cells_csv}: column {c!r} holds {r[c]!r}, not a whole number")
    return rows


def last_state_moisture(cells_csv):
    """{cell: X/X0} of the last state in a fix plantcell/drying .cells file."""
    rows = _cells_rows(cells_csv, ("state", "cell", "X"))
    last = max(int(float(r["state"])) for r in rows)
    return {int(float(r["cell"])): float(r["X"]) for r in rows if int(float(r["state"])) == last}


def internal_cells(cells_csv):
    """The cells a fix plantcell/drying .cells file marks internal."""
    return {int(float(r["cell"])) for r in _cells_rows(cells_csv, ("cell", "internal"))
            if int(float(r["internal"]))}


def check_frame(cols, step, wall_type=1, path="dump"):
    """Raise ``ValueError`` unless every cell of the frame has a wall polygon (3 or more
    particles of ``wall_type``)."""
    wall = cols["type"] == wall_type
    if not np.any(wall):
        types = " ".join(f"{t:g}" for t in np.unique(cols["type"]))
        raise ValueError(f"{path}: frame at timestep {step}: no atom of the wall type "
                         f"{wall_type} (the types are {types or 'none: no atoms'})")
    cells, counts = np.unique(cols["mol"][wall], return_counts=True)
    if np.any(counts < 3):
        k = int(np.argmax(counts < 3))
        raise ValueError(f"{path}: frame at timestep {step}: cell {cells[k]:g} has "
                         f"{counts[k]} wall particle(s), a wall needs 3")


def main(argv=None):
    ap = cli.Parser("wrinkle", description=__doc__.splitlines()[0],
                    epilog="Bad input gives one line on stderr and exit status 2.")
    ap.add_argument("dump", type=cli.input_file, help="LAMMPS text dump with columns id mol type x y")
    ap.add_argument("--cells", type=cli.input_file,
                    help="the run's .cells file: average over its internal cells only")
    ap.add_argument("--wall-type", type=cli.integer(1, 10 ** 6), default=1,
                    help="atom type of the wall (default 1)")
    ap.add_argument("--fold-deg", type=cli.real(0.0, 360.0), default=10.0,
                    help="inward turning a fold needs, in degrees (default 10; 0-360)")
    ap.add_argument("--csv", type=cli.output_file, help="also write one row per frame and cell here")
    ap.add_argument("--png", type=cli.image_file,
                    help="also draw the last frame's walls (the cells averaged) here")
    ap.add_argument("--moisture-png", type=cli.image_file,
                    help="also draw every cell of the last frame, fluid coloured by the cell's "
                         "X/X0 in the last state (needs --cells)")
    args = ap.parse_args(argv)
    if args.moisture_png and not args.cells:
        ap.fail("--moisture-png", "needs --cells (the run's .cells file)", args.moisture_png)
    keep = moisture = None
    if args.cells:
        try:
            keep = internal_cells(args.cells)
            if args.moisture_png:
                moisture = last_state_moisture(args.cells)
        except (OSError, ValueError) as err:
            ap.fail("--cells", str(err))
        if not keep:
            ap.fail("--cells", "marks no cell internal (nothing to average)", args.cells)
    rows = []
    try:
        for step, cols in frames(args.dump, DUMP_COLUMNS):
            check_frame(cols, step, args.wall_type, args.dump)
            m = {c: v for c, v in frame_measures(cols, args.wall_type, args.fold_deg).items()
                 if keep is None or c in keep}
            if not m:
                raise ValueError(f"{args.dump}: frame at timestep {step}: none of the internal "
                                 f"cells of {args.cells} is in it")
            sol = np.array([v[0] for v in m.values()])
            nf = np.array([v[1] for v in m.values()])
            if not rows:
                print("step, cells, mean solidity, min solidity, folds, cells with folds")
            print(f"{step}, {len(m)}, {sol.mean():.4f}, {sol.min():.4f}, {int(nf.sum())}, {int(np.sum(nf > 0))}")
            rows += [(step, c, v[0], v[1]) for c, v in sorted(m.items())]
            last = (step, cols)
    except (OSError, ValueError) as err:
        ap.fail("dump", str(err))
    if moisture is not None:
        missing = sorted({c for c, _, _ in walls(last[1], args.wall_type)} - set(moisture))
        if missing:
            ap.fail("--cells", f"{args.cells} gives no X/X0 for cell {missing[0]} of the last frame "
                    "(not the run of this dump?)")
    pictures = []
    if args.moisture_png:
        pictures.append(("--moisture-png", args.moisture_png, None, f"cells at step {last[0]}", moisture))
    if args.png:
        pictures.append(("--png", args.png, keep, f"walls at step {last[0]}: solidity "
                         f"{sol.mean():.3f}, {int(nf.sum())} folds", None))
    for option, png, cells, title, colours in pictures:
        try:
            draw_walls(last[1], png, cells, args.wall_type, title, colours)
        except OSError as err:
            ap.fail(option, f"cannot write it ({err.strerror or err})", png)
    if args.csv:
        try:
            with open(args.csv, "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow(["step", "cell", "solidity", "folds"])
                w.writerows(rows)
        except OSError as err:
            ap.fail("--csv", f"cannot write it ({err.strerror or err})", args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
