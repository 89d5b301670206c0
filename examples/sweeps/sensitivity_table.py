#!/usr/bin/env python3
"""The table of a sensitivity sweep (sensitivity7/, sensitivity19/): every completed case's
per-state internal-cell means, one factor at a time.

    python3 examples/sweeps/sensitivity_table.py examples/sweeps/sensitivity19/sensitivity-tissue19.sqlite

Writes ``<sweep>.csv`` beside the results file (a row per case and state: the three factors,
X/X0, the moisture reached, A/A0, P/P0, R/R0 with their standard deviations, EL/EL0, C/C0,
the steps and whether the state was steady, the case's core-seconds) and prints, as markdown,
the values at the last state for each factor varied with the others at 1.
"""

import sys

from plantcell.sweep import tables

FACTORS = ("G_scale", "k_pectin_scale", "k_wc_scale")
COLUMNS = ("X_nominal", "moisture", "A", "A_sd", "P", "P_sd", "R", "R_sd", "EL", "C", "steps",
           "steady")


def rows(db):
    out = []
    for case in tables.cases(db):
        factors = {f: float(case[f"v_{f}"]) for f in FACTORS}
        for s in case["states"]:
            out.append({**factors, **{c: s[c] for c in COLUMNS}, "core_s": round(case["core_s"], 1)})
    return out


def main(argv=None):
    ap = tables.results_parser(__doc__)
    args = tables.checked(ap, ap.parse_args(argv))
    table = rows(args.db)
    if not table:
        ap.error(f"db: {args.db} holds no completed case")
    out = tables.write_csv(args.db.with_suffix(".csv"),
                           sorted(table, key=lambda r: tuple(r[f] for f in FACTORS)
                                  + (-r["X_nominal"],)))
    last = min(r["X_nominal"] for r in table)
    print(f"| factor | value | A/A0 | P/P0 | R/R0 | moisture reached | core-s |  (X/X0 = {last:g})")
    print("|---|---|---|---|---|---|---|")
    for f in FACTORS:
        others = [g for g in FACTORS if g != f]
        sel = sorted((r for r in table if r["X_nominal"] == last and all(r[g] == 1 for g in others)),
                     key=lambda r: r[f])
        for r in sel:
            print(f"| {f} | {r[f]:g} | {r['A']:.3f} | {r['P']:.3f} | {r['R']:.3f} | "
                  f"{r['moisture']:.3f} | {r['core_s']} |")
    print(f"wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
