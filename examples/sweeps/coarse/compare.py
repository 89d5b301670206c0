#!/usr/bin/env python3
"""Coarse and mixed cells against full SPH, from one sweep of the fluid levels (levels.toml at
48 wall particles per cell, levels96.toml at 96).

    python3 examples/sweeps/coarse/compare.py examples/sweeps/coarse/levels.sqlite

For every completed case that is not full SPH, and every state, against the full-SPH case of
the same tissue (rings) at the same resolution (else at 48, the resolution within 1 %): the
largest relative difference of the
internal-cell means of A/A0, P/P0, R/R0, EL/EL0 and C/C0, and of the per-cell values (the
case's ``.csv.cells``: every cell's A, P, R and EL, C relative to its own fresh state), the
steps and the core-seconds, with the ratio of SPH's core-seconds to the level's. Writes
``<sweep>-compare.csv`` beside the results file and prints a markdown table (one row per case).
"""

import csv
import pathlib
import sys

from plantcell import tissue
from plantcell.sweep import tables

MEANS = ("A", "P", "R", "EL", "C")
# the per-cell differences in two groups: size and outline, and the moment-ellipse shape (EL,
# C: not converged per cell at 48 even in SPH, which moves them by 3 % from 48 to 96)
CELL_GROUPS = {"APR": ("A", "P", "R"), "ELC": ("EL", "C")}


def level(variables):
    fluid = variables.get("fluid", "sph")
    cells = variables.get("sph_cells", "none")
    if fluid == "sph":
        return "sph"
    name = "coarse" if cells in ("none", "") else f"mixed (SPH cells {cells})"
    extra = [f"N = {variables['nwall']}"] if variables.get("nwall") != "48" else []
    extra += [f"{variables['contact']} contact"] if variables.get("contact") == "segment" else []
    if float(variables.get("coarse_drag", 0)) > 0:
        extra += [f"drag {variables['coarse_drag']}"]
    if variables.get("coarse_inertia") == "none" and cells in ("none", ""):
        extra += ["the wall's mass alone"]    # the deck's auto: the fluid's inertia
    for key, label in (("settle", "settle"), ("steady_window", "window"), ("transition", "ramp"),
                       ("coarse_damp", "damp")):    # the schedule's settings a case sets
        if variables.get(key):
            extra += [f"{label} {variables[key]}"]
    if variables.get("method") == "quasistatic":
        extra += [f"quasi-static, ftol {float(variables.get('min_ftol', 1e-8)):.0e}"]
        if variables.get("fresh") == "minimize":
            extra += ["fresh state minimized"]    # the deck's default: run (fresh dynamic)
    return name + (f", {', '.join(extra)}" if extra else "")


def per_cell(directory, name):
    """{(state, cell): {quantity: value / the cell's fresh value}} of a case's .csv.cells."""
    path = pathlib.Path(directory) / f"{name}.csv.cells"
    rows = list(csv.DictReader(open(path)))
    fresh = {r["cell"]: r for r in rows if r["state"] == "1"}
    return {(int(r["state"]), int(r["cell"])): {q: float(r[q]) / float(fresh[r["cell"]][q])
                                                for q in MEANS}
            for r in rows}


def cases(db):
    out = []
    for c in tables.cases(db):
        v = c["variables"]
        out.append({"key": v.get("rings", "0"), "vars": v, "level": level(v),
                    "core_s": c["core_s"], "states": c["states"],
                    "cells": per_cell(c["directory"], v.get("name", "tissue"))})
    return out


def compare(level_case, sph):
    rows = []
    for s, ref in zip(level_case["states"], sph["states"]):
        row = {"state": s["state"], "X_nominal": s["X_nominal"], "steps": s["steps"],
               "steady": s["steady"], "steps_sph": ref["steps"]}
        for q in MEANS:
            row[q] = s[q]
            row[f"{q}_sph"] = ref[q]
            row[f"d{q}_pct"] = 100.0 * abs(s[q] / ref[q] - 1.0)
        for group, qs in CELL_GROUPS.items():
            worst = 0.0
            for (state, cell), vals in level_case["cells"].items():
                if state == s["state"]:
                    other = sph["cells"][(state, cell)]
                    worst = max(worst, max(abs(vals[q] / other[q] - 1.0) for q in qs))
            row[f"cell_{group}_max_pct"] = 100.0 * worst
        # a mixed tissue's own SPH cells against the same cells of the all-SPH run
        mine = [int(c) for c in level_case["vars"].get("sph_cells", "none").split()
                if c.isdigit()]
        row["sph_cells_max_pct"] = 100.0 * max(
            (abs(level_case["cells"][(s["state"], c)][q] / sph["cells"][(s["state"], c)][q] - 1.0)
             for c in mine for q in MEANS), default=0.0)
        rows.append(row)
    return rows


def main(argv=None):
    ap = tables.results_parser(__doc__)
    args = tables.checked(ap, ap.parse_args(argv))
    all_cases = cases(args.db)
    # the reference: full SPH of the same tissue at the same resolution, else at 48 (the
    # coarse cases at 24 of levels.toml)
    sph = {(c["key"], c["vars"].get("nwall")): c for c in all_cases if c["level"] == "sph"}
    table, summary = [], []
    for c in sorted(all_cases, key=lambda c: (int(c["key"]), c["level"])):
        ref = sph.get((c["key"], c["vars"].get("nwall"))) or sph.get((c["key"], "48"))
        if c["level"] == "sph" or ref is None:
            continue
        if len(c["states"]) != len(ref["states"]):
            ap.error(f"db: {c['level']} (rings {c['key']}) has {len(c['states'])} states, its "
                     f"SPH reference {len(ref['states'])}: compare runs of the same schedule")
        rows = compare(c, ref)
        ncell = tissue.cell_count(int(c["vars"]["rings"]))
        for r in rows:
            table.append({"cells": ncell, "level": c["level"], **r,
                          "core_s": round(c["core_s"], 1), "core_s_sph": round(ref["core_s"], 1)})
        if any(r["sph_cells_max_pct"] > 0.0 for r in rows):
            print(f"tissue{ncell}, {c['level']}: its SPH cells within "
                  f"{max(r['sph_cells_max_pct'] for r in rows):.2f} % of the all-SPH run's "
                  "(A, P, R, EL, C, every state)", file=sys.stderr)
        summary.append((ncell, c["level"], max(max(r[f"d{q}_pct"] for q in MEANS) for r in rows),
                        max(r["cell_APR_max_pct"] for r in rows),
                        max(r["cell_ELC_max_pct"] for r in rows),
                        all(r["steady"] for r in rows), c["core_s"], ref["core_s"],
                        rows[-1]["EL"], rows[-1]["EL_sph"]))
    if not table:
        ap.error(f"db: {args.db} holds no level with a full-SPH case to compare with")
    out = tables.write_csv(args.db.with_name(args.db.stem + "-compare.csv"), table)
    print("| tissue | level | internal-cell means (A, P, R, EL, C), all states | per cell: A, P, R "
          "| per cell: EL, C | every state steady | EL/EL0 dried (SPH) | core-s (SPH) "
          "| SPH / level |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ncell, lev, dmean, dcell, dshape, steady, cost, cost_sph, el, el_sph in summary:
        print(f"| tissue{ncell} | {lev} | {dmean:.2f} % | {dcell:.2f} % | {dshape:.2f} % | "
              f"{'yes' if steady else 'no'} | {el:.4f} ({el_sph:.4f}) | "
              f"{cost:.1f} ({cost_sph:.1f}) | "
              f"{cost_sph / cost:.1f}x |")
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
