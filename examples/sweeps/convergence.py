#!/usr/bin/env python3
"""Convergence tables of a resolution sweep (resolution-cell.toml, resolution-tissue7.toml).

    python3 examples/sweeps/convergence.py cell   examples/sweeps/resolution-cell.sqlite
    python3 examples/sweeps/convergence.py tissue examples/sweeps/resolution-tissue7.sqlite

``cell``: each completed case's P/P0 and A/A0 per state against the closed form of
``plantcell.predict`` from the parameters alone (hoop balance of eqns 2, 3, 8 and 18: the fresh
stretch at P_T0, each state at its turgor; A/A0 = (P/P0)^2 for the round cell), and the run's
fresh stretch beside the closed form's. ``tissue``: per formulation and state (a case stopped
by a check gives the states it finished), the internal-cell means at each wall resolution N,
the Richardson extrapolation from the three finest N (observed order p = log2 of the ratio of
successive differences; with two, p = 2 is assumed; the finest value where the three do not
form a sequence or p < 0.5), each N's error against it, and the case's core-seconds. Prints markdown and writes
``<sweep>-convergence.csv`` beside the results file; ``--chart PNG`` draws cost (core-seconds)
against the largest error in A/A0, Pareto front marked, and writes ``<sweep>-chart.csv``.
"""

import argparse
import csv
import json
import math
import pathlib
import re
import sqlite3
import sys

from plantcell import params, predict, tissue

QUANTITIES = ("A", "P", "R", "EL", "C")


def cases(db, stopped=False):
    """(variables, directory, core_s, rows, completed) of every completed case, rows = the states
    table; with stopped, also of the cases stopped by a check (the states they finished)."""
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    out = []
    outcomes = ("completed", "stopped") if stopped else ("completed",)
    for case in con.execute("SELECT * FROM cases WHERE outcome IN (%s)"
                            % ", ".join("?" * len(outcomes)), outcomes):
        rows = [dict(r) for r in con.execute(
            "SELECT * FROM states WHERE case_id = ? ORDER BY state_row", (case["case_id"],))]
        out.append((json.loads(case["variables"]), pathlib.Path(case["directory"]),
                    case["core_s"], rows, case["outcome"] == "completed"))
    return out


def cell_table(db):
    """Per completed case and state: the run's P/P0 and A/A0 against the closed form from the
    parameters alone (``plantcell.predict``: the fresh stretch from the fresh hoop balance at
    P_T0, each state at its turgor X P_T0; A/A0 = (P/P0)^2 for the round cell), and the run's
    fresh stretch against the closed form's."""
    k_wc_l = params.read()[0]["pc_k_wc_L"]
    p0 = 6.0 * tissue.hexagon_side(150e-6)
    table = []
    for var, directory, core_s, rows, _ in cases(db):
        name = var.get("name", "cell")
        if not directory.is_absolute():
            directory = pathlib.Path(db).parent / directory
        cells = [r for r in csv.DictReader(open(directory / f"{name}.csv.cells"))
                 if r["state"] == "1"]
        n = int(var["nwall"])
        kl = k_wc_l if var.get("formulation", "length") == "length" else None
        lam_closed = predict.perimeter_ratio(1.0, 1.0, n_wall=n, k_wc_length=kl)
        for r in rows:
            pc = predict.perimeter_ratio(float(r["X_nominal"]), lam_closed, n_wall=n,
                                         k_wc_length=kl)
            table.append({"formulation": var.get("formulation", "length"), "nwall": n,
                          "X_nominal": float(r["X_nominal"]), "P": float(r["P"]), "P_closed": pc,
                          "P_err_pct": 100 * (float(r["P"]) / pc - 1), "A": float(r["A"]),
                          "A_closed": pc * pc, "A_err_pct": 100 * (float(r["A"]) / pc ** 2 - 1),
                          "lam_t": float(cells[0]["P"]) / p0, "lam_t_closed": lam_closed,
                          "core_s": core_s})
    table.sort(key=lambda t: (t["formulation"], t["nwall"], -t["X_nominal"]))
    return table


def richardson(values):
    """values {N: f}; returns (reference, order) from the three finest N (two: order 2)."""
    ns = sorted(values)[-3:]
    if len(ns) == 1:
        return values[ns[0]], float("nan")
    if len(ns) == 2:
        p = 2.0
    else:
        d1, d2 = values[ns[0]] - values[ns[1]], values[ns[1]] - values[ns[2]]
        p = math.log2(abs(d1 / d2)) if d1 and d2 and d1 * d2 > 0 else float("nan")
        # not in the asymptotic range: the finest value. Below order 0.5 the differences do
        # not shrink (values converged to the states' own noise: tissue7's P/P0 at 0.8,
        # 0.9616 / 0.9617 / 0.9617) and 1 / (2^p - 1) would blow them up into a reference
        # far from every run
        if not math.isfinite(p) or p < 0.5:
            return values[ns[-1]], p
    return values[ns[-1]] + (values[ns[-1]] - values[ns[-2]]) / (2 ** p - 1), p


def tissue_table(db):
    """Per formulation, state and quantity: each N's value, the Richardson reference and order,
    its error; a case stopped by a check gives the states it finished (completed False: its
    core-seconds are not a whole series, and the chart leaves it out)."""
    by = {}
    for var, _, core_s, rows, completed in cases(db, stopped=True):
        key = var.get("formulation", "length")
        for r in rows:
            by.setdefault((key, int(r["state"]), float(r["X_nominal"])), {})[int(var["nwall"])] = (
                r, core_s, completed)
    table = []
    for (form, state, x), runs in sorted(by.items()):
        for q in QUANTITIES:
            values = {n: float(r[q]) for n, (r, _, _) in runs.items()}
            ref, p = richardson(values)
            for n, (r, core_s, completed) in sorted(runs.items()):
                table.append({"formulation": form, "state": state, "X_nominal": x, "quantity": q,
                              "nwall": n, "value": values[n], "reference": ref, "order": p,
                              "err_pct": 100 * (values[n] / ref - 1), "core_s": core_s,
                              "completed": completed})
    return table


def cost_error(table, kind):
    """Per case (formulation, N): core-seconds and the largest |error| over the states (%) in
    A/A0, P/P0 and, for tissues, R/R0."""
    cases_ = {}
    for t in table:
        if not t.get("completed", True):
            continue
        key = (t["formulation"], t["nwall"])
        c = cases_.setdefault(key, {"formulation": key[0], "nwall": key[1], "core_s": t["core_s"],
                                    "A": 0.0, "P": 0.0, "R": 0.0})
        if kind == "cell":
            c["A"] = max(c["A"], abs(t["A_err_pct"]))
            c["P"] = max(c["P"], abs(t["P_err_pct"]))
        elif t["quantity"] in ("A", "P", "R"):
            c[t["quantity"]] = max(c[t["quantity"]], abs(t["err_pct"]))
    out = sorted(cases_.values(), key=lambda c: c["core_s"])
    best = float("inf")
    for c in out:                       # Pareto front: no cheaper case has a smaller error
        c["pareto"] = c["A"] < best
        best = min(best, c["A"])
    return out


def chart(points, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for form, marker in (("length", "o"), ("paper", "s")):
        pts = [c for c in points if c["formulation"] == form]
        if not pts:
            continue
        ax.plot([c["core_s"] for c in pts], [max(c["A"], 1e-3) for c in pts], marker, ms=8,
                mfc="none", label=f"formulation {form}")
        for c in pts:
            ax.annotate(f"N={c['nwall']}", (c["core_s"], max(c["A"], 1e-3)), xytext=(6, 4),
                        textcoords="offset points", fontsize=8)
    front = [c for c in points if c["pareto"]]
    ax.plot([c["core_s"] for c in front], [max(c["A"], 1e-3) for c in front], "k-", lw=0.8,
            label="Pareto front")
    for level, text in ((5.0, "a look: 5 %"), (1.0, "numbers: 1 %")):
        ax.axhline(level, color="grey", lw=0.6, ls=":")
        ax.text(min(c["core_s"] for c in points), level * 1.08,
                text, fontsize=7, color="grey")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cost: core-seconds for the whole drying series")
    ax.set_ylabel("largest |error| in A/A0 over the states (%)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def markdown(table, columns):
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for t in table:
        lines.append("| " + " | ".join(f"{t[c]:.4g}" if isinstance(t[c], float) else str(t[c])
                                       for c in columns) + " |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kind", choices=("cell", "tissue"))
    ap.add_argument("db", type=pathlib.Path)
    ap.add_argument("--chart", type=pathlib.Path,
                    help="also draw the cost-error chart (PNG); its CSV goes beside the results "
                         "file, <sweep>-chart.csv")
    args = ap.parse_args(argv)
    if not args.db.is_file():
        ap.error(f"no results file {args.db}")
    if args.kind == "cell":
        table = cell_table(args.db)
        cols = ["formulation", "nwall", "X_nominal", "P", "P_closed", "P_err_pct", "A",
                "A_closed", "A_err_pct", "lam_t", "lam_t_closed"]
    else:
        table = tissue_table(args.db)
        cols = ["formulation", "state", "X_nominal", "quantity", "nwall", "value", "reference",
                "order", "err_pct", "core_s"]
    out = args.db.with_name(re.sub(r"\.sqlite$", "", args.db.name) + "-convergence.csv")
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]) if table else cols)
        w.writeheader()
        w.writerows(table)
    print(markdown(table, cols))
    points = cost_error(table, args.kind)
    print()
    print(markdown(points, ["formulation", "nwall", "core_s", "A", "P", "R", "pareto"]))
    if args.chart:
        reference = ("the closed form" if args.kind == "cell"
                     else "the Richardson reference of its formulation")
        chart(points, args.chart, f"{args.db.stem}: error against {reference}")
        with open(args.db.with_name(re.sub(r"\.sqlite$", "", args.db.name) + "-chart.csv"), "w",
                  newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(points[0]))
            w.writeheader()
            w.writerows(points)
    print(f"\nwritten: {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
