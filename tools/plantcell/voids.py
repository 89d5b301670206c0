"""Void area of a tissue with a missing cell, per moisture state.

The void left by a removed cell is bounded by its six neighbours. Its area is estimated as the
area of the hexagon through the neighbours' centroids minus the part of each neighbour inside
it (a third of a neighbour's area: each contributes a 120 degree sector). This counts the
void together with the pectin gaps that line it.

    python3 -m plantcell.voids voids18.csv.cells --centre 0 0

A missing, empty, truncated or garbled .cells file, or one without the columns used (state,
X_nominal, cx, cy, A), is reported in one line (file and line) with exit status 2.
"""

import math
import sys

import numpy as np

from . import cli

CELLS_COLUMNS = ("state", "X_nominal", "cx", "cy", "A")


def void_area(rows, centre=(0.0, 0.0), neighbours=6):
    """Estimated void area for one state's per-cell rows (dicts with cx, cy, A)."""
    if len(rows) < neighbours:
        raise ValueError(f"{len(rows)} cell(s), the void needs {neighbours} neighbours")
    cells = sorted(rows, key=lambda r: math.hypot(float(r["cx"]) - centre[0],
                                                  float(r["cy"]) - centre[1]))[:neighbours]
    pts = np.array([[float(r["cx"]), float(r["cy"])] for r in cells])
    ang = np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0])
    pts = pts[np.argsort(ang)]
    hexagon = 0.5 * abs(np.sum(pts[:, 0] * np.roll(pts[:, 1], -1) - np.roll(pts[:, 0], -1) * pts[:, 1]))
    return hexagon - sum(float(r["A"]) for r in cells) / 3.0


def by_state(path, centre=(0.0, 0.0)):
    """[(X/X0, void area)] for every state of a .cells file. Raises ``ValueError`` naming the
    file for an empty, truncated or garbled file or a state with fewer than six cells."""
    rows = cli.read_csv(path, CELLS_COLUMNS, what="fix plantcell/drying .cells file")
    out = []
    for s in sorted({float(r["state"]) for r in rows}):
        sel = [r for r in rows if float(r["state"]) == s]
        try:
            out.append((float(sel[0]["X_nominal"]), void_area(sel, centre)))
        except ValueError as err:
            raise ValueError(f"{path}: state {s:g}: {err}") from None
    return out


def main(argv=None):
    ap = cli.Parser("voids", description=__doc__.splitlines()[0],
                    epilog="Bad input gives one line on stderr and exit status 2.")
    ap.add_argument("cells_csv", type=cli.input_file,
                    help="the .cells file of fix plantcell/drying output")
    ap.add_argument("--centre", type=cli.real(), nargs=2, metavar=("X", "Y"),
                    default=(0.0, 0.0), help="void centre (m)")
    args = ap.parse_args(argv)
    try:
        res = by_state(args.cells_csv, tuple(args.centre))
    except (OSError, ValueError) as err:
        ap.fail("cells_csv", str(err))
    a0 = res[0][1]
    if not a0 > 0:
        ap.fail("--centre", f"no void there: the fresh void area around it is {a0 * 1e12:.1f} um^2",
                [f"{c:g}" for c in args.centre])
    print("X/X0, void area (um^2), void area / fresh")
    for x, a in res:
        print(f"{x:g}, {a * 1e12:.1f}, {a / a0:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
