#!/usr/bin/env python3
"""Cost per cell of tissues against their size, from the sweep of size.toml (coarse and SPH).

    python3 examples/sweeps/coarse/size.py examples/sweeps/coarse/size.sqlite

For every completed case: level (fluid), cells, drag, the steps of each state and in all,
core-seconds, core-microseconds per cell-step and core-milliseconds per cell for the five states; the
internal-cell means at the last state (A/A0, P/P0, R/R0) and, for a case with the drag, the
largest relative difference of the means over the states from the same tissue without it (A,
P, R; and EL, C). Writes
``<sweep>-table.csv`` beside the results file and prints a markdown table.
"""

import sys

from plantcell import tissue
from plantcell.sweep import tables


def main(argv=None):
    db = tables.results_argument(__doc__, argv)
    found = {}
    for c in tables.cases(db):
        v = c["variables"]
        found[(v.get("fluid", "sph"), int(v["rings"]), float(v.get("coarse_drag", 0)))] = c
    if not found:
        sys.exit(f"size.py: {db} holds no completed case")
    rows = []
    for (fluid, rings, drag), c in sorted(found.items()):
        steps = [int(s["steps"]) for s in c["states"]]
        n = tissue.cell_count(rings)
        row = {"level": fluid, "rings": rings, "cells": n, "coarse_drag": drag,
               "steps_per_state": " ".join(str(s) for s in steps), "steps": sum(steps),
               "every_state_steady": all(int(s["steady"]) for s in c["states"]),
               "core_s": round(c["core_s"], 2),
               "core_us_per_cell_step": round(1e6 * c["core_s"] / (n * sum(steps)), 2),
               "core_ms_per_cell": round(1e3 * c["core_s"] / n, 1)}
        last = c["states"][-1]
        for q in ("A", "P", "R"):
            row[f"{q}_last"] = round(float(last[q]), 5)
        ref = found.get((fluid, rings, 0.0))
        for group, qs in (("APR", ("A", "P", "R")), ("ELC", ("EL", "C"))):
            row[f"max_rel_diff_no_drag_{group}"] = max(
                abs(float(s[q]) / float(r[q]) - 1.0)
                for s, r in zip(c["states"], ref["states"]) for q in qs) \
                if drag > 0 and ref else ""
        rows.append(row)
    out = tables.write_csv(db.with_name(db.stem + "-table.csv"), rows)
    print("| level | cells | drag | steps per state | steps | core-s | core-us / cell-step "
          "| core-ms / cell | A/A0, P/P0, R/R0 at 0.3 | vs no drag: A, P, R; EL, C |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        diff = (f"{100 * r['max_rel_diff_no_drag_APR']:.3f} %; "
                f"{100 * r['max_rel_diff_no_drag_ELC']:.2f} %"
                if r["max_rel_diff_no_drag_APR"] != "" else "")
        print(f"| {r['level']} | {r['cells']} | {r['coarse_drag']:g} | {r['steps_per_state']} | {r['steps']} | "
              f"{r['core_s']:.1f} | {r['core_us_per_cell_step']:.2f} | "
              f"{r['core_ms_per_cell']:.0f} | {r['A_last']:.4f}, {r['P_last']:.4f}, "
              f"{r['R_last']:.4f} | {diff} |")
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
