"""Fig-13-style panels of a drying run: A/A0, D/D0, P/P0, R/R0, EL/EL0, C/C0 against X/X0.

Input: the per-state CSV that ``fix plantcell/drying ... output FILE`` writes (one or more
runs); output: a PNG and a combined CSV.

    python3 -m plantcell.plot tissue19.csv [tissue37.csv ...] --out fig13.png
"""

import argparse
import csv
import pathlib
import sys

import numpy as np

QUANTITIES = [("A", "A/A$_0$ (area)"), ("D", "D/D$_0$ (equivalent diameter)"),
              ("P", "P/P$_0$ (perimeter)"), ("R", "R/R$_0$ (roundness)"),
              ("EL", "EL/EL$_0$ (elongation)"), ("C", "C/C$_0$ (compactness)")]

# Gala apple parenchyma, end of drying (Karunasena et al., Drying Technology 32 (2014) 455):
# area -60 %, diameter -40 %, perimeter -30 %, roundness and elongation +5 %, compactness 0
EXPERIMENT_END = {"A": 0.40, "D": 0.60, "P": 0.70, "R": 1.05, "EL": 1.05, "C": 1.00}


def read_run(path):
    """Rows of one run's CSV as a dict of numpy arrays (column name -> values)."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        raise ValueError(f"{path}: no states recorded")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def plot(runs, out_png, title=None):
    """Draw the six panels for ``runs`` ({label: data}) into ``out_png``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(12, 7), sharex=True)
    for ax, (q, label) in zip(axes.ravel(), QUANTITIES):
        for name, d in runs.items():
            ax.errorbar(d["X_nominal"], d[q], yerr=d[q + "_sd"], marker="o", capsize=3, label=name)
        ax.axhline(EXPERIMENT_END[q], color="k", ls="--", lw=1, label="Gala apple, end of drying")
        ax.set_title(label, fontsize=10)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("X/X$_0$ (nominal moisture)")
    axes[0, 0].legend(fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return out_png


def write_combined(runs, out_csv):
    """One CSV with a 'run' column in front of every run's rows."""
    keys = None
    with open(out_csv, "w", newline="") as fh:
        w = None
        for name, d in runs.items():
            if w is None:
                keys = list(d.keys())
                w = csv.writer(fh)
                w.writerow(["run"] + keys)
            for i in range(len(d["state"])):
                w.writerow([name] + [d[k][i] for k in keys])
    return out_csv


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m plantcell.plot", description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+", help="per-state CSV files of fix plantcell/drying")
    ap.add_argument("--out", default="fig13.png", help="PNG to write (a .csv beside it)")
    ap.add_argument("--title", default=None)
    args = ap.parse_args(argv)
    runs = {}
    for path in args.csv:
        try:
            runs[pathlib.Path(path).stem] = read_run(path)
        except (OSError, ValueError, KeyError) as err:
            ap.error(f"cannot read {path}: {err}")
    plot(runs, args.out, args.title)
    write_combined(runs, str(pathlib.Path(args.out).with_suffix(".csv")))
    print(f"wrote {args.out} and {pathlib.Path(args.out).with_suffix('.csv')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
