#!/usr/bin/env python3
"""Single fresh cell (96 wall + 588 fluid particles): inflation to turgor and the wall-fluid
coupling. Runs examples/single-cell at 1 and 2 ranks; reports the steady state (mean pressure,
density deviation, leaks, diameter against the hoop balance), the steps to steady state and
the wall time, then, from the final state, the pressure of the fluid next to the wall against
the bulk and how close the fluid comes to the wall line. Writes results/single_cell.csv and
the runs' logs results/single_cell-<n>ranks.log (the example's own logs,
examples/single-cell/results-full-<n>ranks/, come from examples/run_examples.sh).

    . build/env.sh && /usr/bin/python3 bench/single_cell.py
"""

import csv
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import time

import numpy as np

from plantcell import coefficients, dump, tissue
from plantcell.scenes import cell as cs

HERE = pathlib.Path(__file__).resolve().parent

STEPS, DT = 120000, 2e-9


def segment_distance(p, a, b):
    """Distance of points p (N, 2) from the segment a-b."""
    ab = b - a
    t = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def coupling(data, nprocs, wd):
    """Run the deck under mpirun; return the thermo table and the final per-atom state."""
    deck = cs.DECK.read_text() + """
compute rhoP all plantcell/rho/atom
dump fin all custom 1 final.dump id mol type x y c_rhoP[2]
dump_modify fin sort id format float %.10g
run 0
"""
    (wd / "in.cell").write_text(f"variable data index {data}\nvariable steps index {STEPS}\n"
                                f"variable dt index {DT!r}\n" + deck)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    t0 = time.perf_counter()
    subprocess.run(["mpirun", "-np", str(nprocs), "stdbuf", "-oL", "lmp", "-in", "in.cell",
                    "-log", "log.lammps", "-nocite", "-screen", "none"], cwd=wd, env=env, check=True)
    wall = time.perf_counter() - t0
    log = (wd / "log.lammps").read_text()
    rows = [l.split() for l in log.splitlines()
            if re.match(r"^\s+\d+\s+[\d.e+-]+\s+[\d.e+-]+", l) and len(l.split()) == 8]
    return rows, dump.last_frame(wd / "final.dump"), wall


def main():
    out_rows = []
    with tempfile.TemporaryDirectory() as tmp:
        t = tissue.build(rings=0)
        data = pathlib.Path(tmp) / "cell96.data"
        tissue.write_data(t, data)
        coefficients.write_coefficients(t, str(data) + ".coeffs")
        for nprocs in (1, 2):
            wd = pathlib.Path(tmp) / f"np{nprocs}"
            wd.mkdir()
            rows, a, wall = coupling(data, nprocs, wd)
            thermo = np.array([[float(v) for v in r[:8]] for r in rows])
            step, p_kpa, dev, leaks, d_um = thermo[:, 0], thermo[:, 2], thermo[:, 3], thermo[:, 4], thermo[:, 6]
            # steady: within 2 % of P_T and D changing < 0.05 % over 5,000 steps from here on
            steady = None
            for k in range(1, len(step)):
                if all(abs(p_kpa[j] - 200) < 4 and abs(d_um[j] - d_um[j - 1]) < 5e-4 * d_um[j]
                       for j in range(k, len(step))):
                    steady = int(step[k])
                    break
            typ, x = a[:, 2].astype(int), a[:, 3:5]
            wall_xy, fl, pf = x[typ == 1], x[typ == 2], a[typ == 2, 5]
            segs_a, segs_b = wall_xy, np.roll(wall_xy, -1, axis=0)
            dist = np.min(np.stack([segment_distance(fl, segs_a[k], segs_b[k])
                                    for k in range(len(segs_a))]), axis=0)
            l0 = t.spacing
            near, bulk = dist < 1.5 * l0, dist > 3.0 * l0
            p_mean = float(np.mean(pf))
            d_pred, _ = cs.hoop_prediction(96, p_mean)
            row = dict(ranks=nprocs, steps=STEPS, dt=DT, wall_time_s=round(wall, 1),
                       steps_to_steady=steady, p_mean_kPa=round(p_kpa[-1], 3),
                       max_density_deviation_pct=float(dev[-1]), leaks=int(leaks[-1]),
                       diameter_um=float(d_um[-1]), hoop_prediction_um=round(d_pred * 1e6, 3),
                       diameter_vs_hoop_pct=round(100 * (d_um[-1] * 1e-6 / d_pred - 1), 3),
                       p_near_wall_kPa=round(float(np.mean(pf[near])) / 1e3, 2),
                       p_bulk_kPa=round(float(np.mean(pf[bulk])) / 1e3, 2),
                       closest_fluid_to_wall_over_L0=round(float(dist.min() / l0), 3),
                       mean_gap_first_layer_over_L0=round(float(np.mean(dist[near])) / l0, 3))
            out_rows.append(row)
            print(row, flush=True)
            (HERE / "results").mkdir(exist_ok=True)
            shutil.copy(wd / "log.lammps", HERE / "results" / f"single_cell-{nprocs}ranks.log")
    res = HERE / "results" / "single_cell.csv"
    with res.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(out_rows[0]))
        w.writeheader()
        w.writerows(out_rows)
    print(f"wrote {res}")


if __name__ == "__main__":
    main()
