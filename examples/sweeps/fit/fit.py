#!/usr/bin/env python3
"""The contraction factor a (eqn 8) that gives the experiments' perimeter trend, from the sweep
of contraction.toml.

    python3 examples/sweeps/fit/fit.py examples/sweeps/fit/contraction.sqlite

The experiments lose about 30 % of the cells' perimeter by the end of drying, at a moisture of
about 0.1 (issue #12; the paper's text: about 20 %), and eqn (8) makes the wall's target
perimeter linear in the moisture. So the trend fitted is P/P0 = 1 - s (1 - X/X0) with the
experiments' slope s = 0.30 / 0.9. For every case, stopped or not, its states up to where it
stopped give the model's slope (least squares through (1, 1), against the moisture each state
reached) and the rms residual of that line; for each k_wc_scale, the a at which the model's
slope is the experiments' (a line through the two bracketing a). The sweep file's last two
cases run those a: their slopes less the experiments' are the fit's residual. For every
case that reached the last state (X/X0 = 0.1), its six normalised values against the
experiments' end of drying. Writes ``<sweep>-table.csv`` beside the results file and prints
markdown tables.
"""

import sys

import numpy as np

from plantcell.plot import EXPERIMENT_END
from plantcell.sweep import tables

A0 = 0.2                         # the parameter file's a (pc_a_wc)
SLOPE_EXPERIMENT = 0.30 / 0.9    # 30 % of the perimeter lost at a moisture of 0.1
QUANTITIES = ("A", "D", "P", "R", "EL", "C")


def _cavitation_key(value):
    """'none' (no limit) after every number, numbers in order."""
    try:
        return float(value)
    except ValueError:
        return float("inf")


def main(argv=None):
    db = tables.results_argument(__doc__, argv)
    rows = []
    for c in tables.cases(db, completed=False):
        v = c["variables"]
        if not c["states"]:
            continue
        x = np.array([1.0 - float(s["moisture"]) for s in c["states"]])
        y = np.array([1.0 - float(s["P"]) for s in c["states"]])
        slope = float(x @ y / (x @ x)) if x @ x > 0 else float("nan")
        last = c["states"][-1]
        rows.append({"k_wc_scale": float(v.get("k_wc_scale", 1)),
                     "cavitation": str(v.get("cavitation", "none")),
                     "a": round(A0 * float(v.get("a_scale", 1)), 6),
                     "outcome": c["outcome"], "states": len(c["states"]),
                     "last_X": float(last["X_nominal"]),
                     "last_moisture": round(float(last["moisture"]), 4),
                     **{f"last_{q}": round(float(last[q]), 4) for q in QUANTITIES},
                     "slope": round(slope, 4),
                     "rms": round(float(np.sqrt(np.mean((y - slope * x) ** 2))), 4),
                     "message": (c["message"] or "").split(" [last command")[0]})
    if not rows:
        sys.exit(f"fit.py: {db} holds no case with a finished state")
    def group(r):    # the cases a fit of a runs over: the same k_wc and cavitation limit
        return (r["k_wc_scale"], _cavitation_key(r["cavitation"]), r["cavitation"])

    rows.sort(key=lambda r: (group(r), r["a"]))
    out = tables.write_csv(db.with_name(db.stem + "-table.csv"), rows)
    print("| k_wc x | cavitation (Pa) | a | outcome | last state (X/X0, moisture) | P/P0, A/A0 "
          "there | slope s | rms |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['k_wc_scale']:g} | {r['cavitation']} | {r['a']:.3g} | {r['outcome']} | "
              f"{r['last_X']:g}, {r['last_moisture']:.3f} | {r['last_P']:.3f}, "
              f"{r['last_A']:.3f} | {r['slope']:.3f} | {r['rms']:.4f} |")
    print(f"\nexperiments: s = {SLOPE_EXPERIMENT:.3f}")
    for key in sorted({group(r) for r in rows}):
        pts = sorted((r["a"], r["slope"]) for r in rows if group(r) == key)
        kwc, _, cav = key
        if len(pts) < 2:
            continue
        fit = None
        for (a1, s1), (a2, s2) in zip(pts, pts[1:]):
            if (s1 - SLOPE_EXPERIMENT) * (s2 - SLOPE_EXPERIMENT) <= 0 and s1 != s2:
                fit = a1 + (SLOPE_EXPERIMENT - s1) * (a2 - a1) / (s2 - s1)
        if fit is None:
            print(f"k_wc x {kwc:g}, cavitation {cav}: s = {SLOPE_EXPERIMENT:.3f} not bracketed by a = "
                  f"{pts[0][0]:g}-{pts[-1][0]:g} (s {pts[0][1]:.3f}-{pts[-1][1]:.3f})")
        else:
            print(f"k_wc x {kwc:g}, cavitation {cav}: a = {fit:.3f} (a_scale {fit / A0:.3f}) gives the "
                  f"experiments' slope")
    ends = [r for r in rows if r["outcome"] == "completed" and r["last_X"] <= 0.1 + 1e-9]
    if ends:
        print("\nend of drying (X/X0 = 0.1) against the experiments (model - experiment):\n")
        print("| k_wc x | cavitation (Pa) | a | moisture | "
              + " | ".join(f"{q}/{q}0" for q in QUANTITIES) + " |")
        print("|---|---|---|---|" + "---|" * len(QUANTITIES))
        print("| experiments | | | | " + " | ".join(f"{EXPERIMENT_END[q]:.2f}"
                                                  for q in QUANTITIES) + " |")
        for r in ends:
            print(f"| {r['k_wc_scale']:g} | {r['cavitation']} | {r['a']:.3g} | "
                  f"{r['last_moisture']:.3f} | " +
                  " | ".join(f"{r['last_' + q]:.3f} ({r['last_' + q] - EXPERIMENT_END[q]:+.2f})"
                             for q in QUANTITIES) + " |")
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
