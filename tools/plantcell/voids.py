"""Void area of a tissue with a missing cell, per moisture state.

The void left by a removed cell is bounded by its six neighbours. Its area is estimated as the
area of the hexagon through the neighbours' centroids minus the part of each neighbour inside
it (a third of a neighbour's area: each contributes a 120 degree sector). This counts the
void together with the pectin gaps that line it.

    python3 -m plantcell.voids voids18.csv.cells --centre 0 0
"""

import argparse
import csv
import math
import sys

import numpy as np


def void_area(rows, centre=(0.0, 0.0), neighbours=6):
    """Estimated void area for one state's per-cell rows (dicts with cx, cy, A)."""
    cells = sorted(rows, key=lambda r: math.hypot(float(r["cx"]) - centre[0],
                                                  float(r["cy"]) - centre[1]))[:neighbours]
    pts = np.array([[float(r["cx"]), float(r["cy"])] for r in cells])
    ang = np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0])
    pts = pts[np.argsort(ang)]
    hexagon = 0.5 * abs(np.sum(pts[:, 0] * np.roll(pts[:, 1], -1) - np.roll(pts[:, 0], -1) * pts[:, 1]))
    return hexagon - sum(float(r["A"]) for r in cells) / 3.0


def by_state(path, centre=(0.0, 0.0)):
    """[(X/X0, void area)] for every state of a .cells file."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    out = []
    for s in sorted({int(r["state"]) for r in rows}):
        sel = [r for r in rows if int(r["state"]) == s]
        out.append((float(sel[0]["X_nominal"]), void_area(sel, centre)))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m plantcell.voids", description=__doc__.splitlines()[0])
    ap.add_argument("cells_csv", help="the .cells file of fix plantcell/drying output")
    ap.add_argument("--centre", type=float, nargs=2, default=(0.0, 0.0), help="void centre (m)")
    args = ap.parse_args(argv)
    res = by_state(args.cells_csv, tuple(args.centre))
    a0 = res[0][1]
    print("X/X0, void area (um^2), void area / fresh")
    for x, a in res:
        print(f"{x:g}, {a * 1e12:.1f}, {a / a0:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
