#!/usr/bin/env python3
"""Cell-cell contact calibration: two turgid 96-particle rings pressed together.

For each cell-cell LJ strength f0_c and press (total body force per ring in units of the turgor
force across a cell, P D Z0), report whether any wall particle ended inside the other ring,
the mean load per contacting wall particle in units of the turgor load P L0 Z0, and the
smallest cell-cell gap in units of r0 = T_p/2. Writes results/contact_calibration.csv.

    . build/env.sh && /usr/bin/python3 bench/contact_calibration.py
"""

import argparse
import csv
import pathlib
import time

from plantcell import testing as pt
from plantcell.scenes import contact

HERE = pathlib.Path(__file__).resolve().parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--f0", type=float, nargs="+", default=[1e-10, 1e-9, 5e-9, 1e-8, 2e-8])
    ap.add_argument("--press", type=float, nargs="+", default=[5, 10, 15, 20])
    ap.add_argument("--out", type=pathlib.Path, default=HERE / "results" / "contact_calibration.csv")
    args = ap.parse_args()
    rows = []
    for f0 in args.f0:
        for press in args.press:
            lmp = pt.new_lammps()
            t0 = time.perf_counter()
            try:
                inside, load, gap = contact.press_rings(lmp, f0, press=press)
                status = "held" if inside == 0 else "penetrated"
            except Exception as err:   # torn walls: bond atoms lost
                inside, load, gap, status = -1, float("nan"), float("nan"), "torn: " + str(err)[:40]
            finally:
                lmp.close()
            rows.append(dict(f0_c=f0, press=press, status=status, particles_inside=inside,
                             load_per_contact_over_turgor=round(load / contact.LOAD_TURGOR, 2),
                             min_gap_over_r0=round(gap / (contact.T_P / 2), 3),
                             seconds=round(time.perf_counter() - t0, 2)))
            print(rows[-1], flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with args.out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
