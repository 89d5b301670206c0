"""Print the result tables of examples/README.md from the committed per-state CSVs, so that the
README's numbers come from the files next to it: `python3 examples/tables.py`.

Tables: the full-resolution tissue19 series; each quick example at X/X0 = 0.3 at 1 and 2
ranks; tissue size; the old-vs-new comparison of the split of fix plantcell/drying; the
hexagonal, irregular and micrograph tissues against the Gala apple experiments.
"""

import csv
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def wall_time(log):
    """Total wall time of a LAMMPS log, in seconds (None if absent)."""
    m = re.findall(r"Total wall time: (\d+):(\d+):(\d+)", pathlib.Path(log).read_text())
    return None if not m else int(m[-1][0]) * 3600 + int(m[-1][1]) * 60 + int(m[-1][2])


def series(name, mode="full", ranks=2):
    d = HERE / name / f"results-{mode}-{ranks}ranks"
    r = rows(d / f"{name}.csv")
    law = {}
    pred = d / "predict.txt"
    if pred.exists():
        for x, _, w in re.findall(r"X/X0 ([\d.]+): ([\d.]+) / ([\d.]+)", pred.read_text()):
            law[float(x)] = float(w)
    print(f"\n{name} {mode} {ranks} ranks ({wall_time(d / 'log.lammps')} s)\n")
    print("| X/X0 | P_T (kPa) | mean P (kPa) | moisture reached | A/A0 | D/D0 | P/P0 | P/P0 wall law "
          "| R/R0 | EL/EL0 | C/C0 | area change, last 10 % |")
    print("|" + "---|" * 12)
    for s in r:
        x = float(s["X_nominal"])
        w = f"{law[x]:.3f}" if x in law else "-"
        print(f"| {x:g} | {float(s['P_T']) / 1e3:.0f} | {float(s['P_mean']) / 1e3:.1f} | "
              f"{float(s['moisture']):.3f} | {float(s['A']):.3f} | {float(s['D']):.3f} | "
              f"{float(s['P']):.3f} | {w} | {float(s['R']):.3f} | {float(s['EL']):.3f} | "
              f"{float(s['C']):.3f} | {float(s['area_change_last10pct']):.1e} |")


def last_state(name, mode, ranks, state="5"):
    """The row of a state (default the last of the five), or None (not reached)."""
    p = HERE / name / f"results-{mode}-{ranks}ranks" / f"{name}.csv"
    if not p.exists():
        return None
    found = [r for r in rows(p) if r["state"] == state]
    return found[0] if found else None


def one_vs_two():
    print("\nquick, X/X0 = 0.3, 1 rank / 2 ranks\n")
    print("| example | A/A0 | D/D0 | P/P0 | R/R0 | moisture reached | largest difference |")
    print("|---|---|---|---|---|---|---|")
    for name in ("tissue7", "tissue19", "tissue37", "voids18", "voids36", "hardening19",
                 "wrinkling19"):
        a, b = last_state(name, "quick", 1), last_state(name, "quick", 2)
        if not (a and b):
            print(f"| {name} | stopped before X/X0 = 0.3 at {'1' if not a else '2'} rank(s): "
                  "see its log.lammps | | | | | |")
            continue
        cols = ("A", "D", "P", "R", "moisture")
        diff = max(abs(float(a[k]) / float(b[k]) - 1.0) for k in cols)
        cells = " | ".join(f"{float(a[k]):.4g} / {float(b[k]):.4g}" for k in cols)
        print(f"| {name} | {cells} | {100 * diff:.2f} % |")


def size():
    print("\ntissue size, quick, 2 ranks, X/X0 = 0.3\n")
    print("| tissue | moisture reached | A/A0 | D/D0 | P/P0 | R/R0 | EL/EL0 | C/C0 | wall time |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in ("tissue7", "tissue19", "tissue37"):
        s = last_state(name, "quick", 2)
        if not s:
            continue
        t = wall_time(HERE / name / "results-quick-2ranks" / "log.lammps")
        vals = " | ".join(f"{float(s[k]):.3f}" for k in ("moisture", "A", "D", "P", "R", "EL", "C"))
        print(f"| {name} | {vals} | {t} s |")


# the tissues compared with the experiments: (example, results folder, what it is); each
# folder holds <example>.csv and .csv.cells
AGAINST_EXPERIMENT = [
    ("tissue19", "results-quick-2ranks", "hexagons, turgor, to 0.3"),
    ("drained19", "results-quick-1ranks", "hexagons, drained, to 0.1"),
    ("irregular61", "results-quick-2ranks", "Voronoi, turgor, to 0.3"),
    ("micrograph27", "results-quick-2ranks", "micrograph, turgor, to 0.3"),
    ("apple61", "results-hexagons-quick-1ranks",
     "hexagons, drained, plate bending, cavitation 3 kPa, a 0.368, to 0.1"),
    ("apple61", "results-quick-2ranks",
     "Voronoi, drained, plate bending, cavitation 3 kPa, a 0.368, to 0.1"),
    ("micrograph27", "results-cavitation-quick-1ranks",
     "micrograph, drained, plate bending, cavitation 3 kPa, a 0.368, to 0.1"),
]


def experiment():
    """Fresh shapes (state 1, internal cells' means from the .cells file) against the fresh
    apple cells, and the last state's normalised values against the end of drying."""
    sys.path.insert(0, str(HERE.parent / "tools"))
    from plantcell.plot import EXPERIMENT_END, EXPERIMENT_FRESH
    q = ("A", "D", "P", "R", "EL", "C")
    print("\nagainst the Gala apple experiments: fresh internal cells (state 1)\n")
    print("| tissue | A (um^2) | D (um) | P (um) | R | EL | C |")
    print("|---|---|---|---|---|---|---|")
    f = EXPERIMENT_FRESH
    print(f"| Gala apple, fresh | {f['A'] * 1e12:,.0f} | {f['D'] * 1e6:.0f} | {f['P'] * 1e6:.0f} | "
          f"{f['R']:.2f} | {f['EL']:.2f} | {f['C']:.2f} |")
    for name, folder, what in AGAINST_EXPERIMENT:
        p = HERE / name / folder / f"{name}.csv.cells"
        if not p.exists():
            continue
        c = [r for r in rows(p) if r["state"] == "1" and r["internal"] == "1"]
        m = {k: sum(float(r[k]) for r in c) / len(c) for k in q}
        print(f"| {name} ({what}) | {m['A'] * 1e12:,.0f} | {m['D'] * 1e6:.0f} | "
              f"{m['P'] * 1e6:.0f} | {m['R']:.3f} | {m['EL']:.3f} | {m['C']:.3f} |")
    print("\nthe last state, normalised by the fresh state (internal cells)\n")
    # R = 4 pi A / P^2 (the paper's footnote), so a cell's R/R0 is (A/A0) / (P/P0)^2 exactly;
    # the last column puts that beside every row, the experiments' too (their own A and P
    # imply 0.82 where they report 1.05)
    print("| tissue | X/X0 | moisture reached | A/A0 | D/D0 | P/P0 | R/R0 | EL/EL0 | C/C0 "
          "| (A/A0) / (P/P0)^2 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    e = EXPERIMENT_END
    print("| Gala apple, end of drying | | | " + " | ".join(f"{e[k]:.2f}" for k in q) +
          f" | {e['A'] / e['P'] ** 2:.2f} |")
    for name, folder, what in AGAINST_EXPERIMENT:
        p = HERE / name / folder / f"{name}.csv"
        if not p.exists():
            continue
        s = rows(p)[-1]
        print(f"| {name} ({what}) | {float(s['X_nominal']):g} | {float(s['moisture']):.3f} | " +
              " | ".join(f"{float(s[k]):.3f}" for k in q) +
              f" | {float(s['A']) / float(s['P']) ** 2:.3f} |")


def main():
    series("tissue19")
    series("wrinkling19")
    one_vs_two()
    size()
    experiment()
    return 0


if __name__ == "__main__":
    sys.exit(main())
