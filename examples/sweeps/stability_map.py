#!/usr/bin/env python3
"""Stability map of a dt sweep (stability-cell.toml): the outcome of every case over wall
resolution x dt / bound, one panel per water option; the theoretical bound (dt / B = 1, the
smallest of the fluid CFL and the wall's sqrt(m X / k) in the driest state) drawn as a line.

    python3 examples/sweeps/stability_map.py examples/sweeps/stability-cell.sqlite [--out map.png]

Cases with no fixed dt and a deck variable ``dt_safety`` = F (fix plantcell/fluid 'dt auto F')
are drawn
beside the fixed-dt ones at F. Writes ``<sweep>-map.csv`` (one row per case: water, nwall,
bound_factor, dt, dt_auto, outcome, the check that stopped it, the states it completed) and the PNG beside the results file, and prints
the largest stable factor per (water, N).
"""

import pathlib
import re
import sys

from plantcell.sweep import tables


def check_of(message):
    """A short label of what stopped a case: the check, and the cause its message names."""
    if not message:
        return ""
    check = next((name for key, name in (
        ("moves", "motion"), ("stretched", "stretch"), ("density off", "density"),
        ("non-finite", "NaN"), ("folded", "fold"), ("missing", "atoms lost"),
        ("leak", "leak")) if key in message), message.split(":")[0])
    cause = ("dt>B" if "exceeds the" in message else
             "dt>0.7B" if "are stable up to" in message else "")
    return f"{check}, {cause}" if cause else check


def rows(db):
    out = []
    for c in tables.cases(db, completed=False):
        var = c["variables"]
        states = len(c["states"])
        # 'dt auto F': the deck's dt_safety = F with no fixed dt (dt_auto in the first map)
        auto = float(var.get("dt_safety", var.get("dt_auto", 0)) or 0) if "dt" not in var else 0.0
        out.append({"water": var.get("water", "turgor"), "nwall": int(var["nwall"]),
                    "bound_factor": auto if auto > 0 else float(var["bound_factor"]),
                    "dt": float(var["dt"]) if "dt" in var else float("nan"),
                    "dt_auto": auto,
                    "outcome": c["outcome"], "check": check_of(c["message"]),
                    "states_done": states, "stop_step": c["stop_step"], "core_s": c["core_s"]})
    out.sort(key=lambda r: (r["water"], r["nwall"], r["bound_factor"]))
    return out


def plot(table, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    waters = sorted({r["water"] for r in table}, reverse=True)
    ns = sorted({r["nwall"] for r in table})
    fig, axes = plt.subplots(1, len(waters), figsize=(5.5 * len(waters), 4.2), squeeze=False)
    for ax, water in zip(axes[0], waters):
        for r in (r for r in table if r["water"] == water):
            x = ns.index(r["nwall"]) + (0.22 if r["dt_auto"] > 0 else 0.0)
            if r["outcome"] == "completed":
                ax.plot(x, r["bound_factor"], "D" if r["dt_auto"] > 0 else "o",
                        color="tab:blue" if r["dt_auto"] > 0 else "tab:green", ms=8)
            elif r["outcome"] == "stopped":
                ax.plot(x, r["bound_factor"], "x", color="tab:red", ms=10, mew=2)
                if r["dt_auto"] == 0:      # the auto cases' labels would overlap: see the CSV
                    ax.annotate(f"{r['check']} (s{r['states_done'] + 1})", (x, r["bound_factor"]),
                                xytext=(-8, 5), textcoords="offset points", fontsize=6, ha="right")
        ax.axhline(1.0, color="k", lw=0.8, ls="--")
        ax.text(len(ns) - 0.6, 1.02, "bound", fontsize=8)
        ax.set_xticks(range(len(ns)), [str(n) for n in ns])
        ax.set_xlim(-0.4, len(ns) - 0.2)
        ax.set_xlabel("wall particles per cell N")
        ax.set_ylabel("dt / smallest bound in the driest state (auto: F)")
        ax.set_title(f"one cell, water {water}: o stable, x stopped; right: dt auto F", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def main(argv=None):
    ap = tables.results_parser(__doc__)
    ap.add_argument("--out", type=pathlib.Path)
    args = tables.checked(ap, ap.parse_args(argv))
    table = rows(args.db)
    if not table:
        ap.error(f"db: {args.db} holds no case")
    stem = re.sub(r"\.sqlite$", "", args.db.name)
    tables.write_csv(args.db.with_name(stem + "-map.csv"), table)
    plot(table, args.out or args.db.with_name(stem + "-map.png"))
    for water in sorted({r["water"] for r in table}):
        for n in sorted({r["nwall"] for r in table}):
            for auto in (False, True):
                sel = [r for r in table if r["water"] == water and r["nwall"] == n
                       and (r["dt_auto"] > 0) == auto]
                ok = [r["bound_factor"] for r in sel if r["outcome"] == "completed"]
                bad = [r["bound_factor"] for r in sel if r["outcome"] == "stopped"]
                print(f"water {water}, N = {n}, {'dt auto F' if auto else 'fixed dt/B'}: "
                      f"largest stable {max(ok) if ok else None}, "
                      f"smallest unstable {min(bad) if bad else None}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
