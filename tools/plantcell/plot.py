"""Fig-13-style panels of a drying run: A/A0, D/D0, P/P0, R/R0, EL/EL0, C/C0 against X/X0.

Input: the per-state CSV that ``fix plantcell/drying ... output FILE`` writes (one or more
runs); output: a PNG and a combined CSV.

    python3 -m plantcell.plot tissue19.csv [tissue37.csv ...] --out fig13.png
    python3 -m plantcell.plot tissue1027.csv --out fig13.png --map map.png   # 1,000 cells

A CSV that is empty, truncated, garbled or without the fix's columns is reported in one line
(file and line) with exit status 2, as is an output that cannot be written.
"""

import csv
import pathlib
import sys

import numpy as np

from . import cli

QUANTITIES = [("A", "A/A$_0$ (area)"), ("D", "D/D$_0$ (equivalent diameter)"),
              ("P", "P/P$_0$ (perimeter)"), ("R", "R/R$_0$ (roundness)"),
              ("EL", "EL/EL$_0$ (elongation)"), ("C", "C/C$_0$ (compactness)")]

# Gala apple parenchyma, end of drying (Karunasena et al., Drying Technology 32 (2014) 455):
# area -60 %, diameter -40 %, perimeter -30 %, roundness and elongation +5 %, compactness 0
EXPERIMENT_END = {"A": 0.40, "D": 0.60, "P": 0.70, "R": 1.05, "EL": 1.05, "C": 1.00}
# the same paper's fresh cells (A in m^2, D and P in m; its section 3)
EXPERIMENT_FRESH = {"A": 20000e-12, "D": 160e-6, "P": 600e-6, "R": 0.76, "EL": 1.45, "C": 0.84}


# the columns of the per-state CSV the panels use, and of the .cells file
RUN_COLUMNS = ("state", "X_nominal") + tuple(c for q, _ in QUANTITIES for c in (q, q + "_sd"))
CELLS_COLUMNS = ("state", "X_nominal", "cell", "internal", "radial", "A", "P", "X")
MAP_COLUMNS = ("state", "X_nominal", "cell", "cx", "cy", "A")


def _save(fig, out_png, title=None):
    """Title, layout, write the PNG, free the figure."""
    import matplotlib.pyplot as plt
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def read_run(path):
    """Rows of one run's CSV as a dict of numpy arrays (column name -> values).

    Raises ``ValueError`` naming the file (and line) for an empty, truncated or garbled file,
    a non-numeric value, or a header without the columns of :data:`RUN_COLUMNS`."""
    rows = cli.read_csv(path, RUN_COLUMNS, numeric="all",
                        what="per-state CSV of fix plantcell/drying")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_cells(path, columns=CELLS_COLUMNS):
    """Rows of a fix plantcell/drying .cells file (dicts of text), checked like
    :func:`read_run`."""
    return cli.read_csv(path, columns, what="fix plantcell/drying .cells file")


def k_wc_length(path):
    """The contraction per unit wall length of a run whose builder wrote the wall laws per
    unit length (``<name>.data.coeffs`` beside ``<name>.csv`` says ``pc_formulation string
    length``), else None (Table 1's k_wc per element, formulation 'paper' or an older file)."""
    from . import params
    coeffs = pathlib.Path(path).with_suffix(".data.coeffs")
    if coeffs.is_file() and "pc_formulation string length" in coeffs.read_text():
        return params.read()[0]["pc_k_wc_L"]
    return None


def add_prediction(path, d, n_wall, d0=150e-6):
    """Add 'P_predicted' (the wall law's P/P0, see plantcell.predict) to a run's data, from the
    fresh internal-cell perimeters in the run's .cells file and each state's mean pressure."""
    from . import predict, tissue
    cells_path = pathlib.Path(str(path) + ".cells")
    if not cells_path.exists():
        return None
    for column in ("X_nominal", "P_mean"):
        if column not in d:
            raise ValueError(f"{path}: no column {column!r} (the predicted perimeter needs it)")
    rows = [r for r in read_cells(cells_path, ("state", "internal", "P"))
            if r["state"] == "1" and r["internal"] == "1"]
    if not rows:
        raise ValueError(f"{cells_path}: no internal cell in state 1 (the fresh state)")
    p0 = 6.0 * tissue.hexagon_side(d0)               # the builder's hexagon perimeter
    lam_t = float(np.mean([float(r["P"]) for r in rows])) / p0
    kw = {"k_wc_length": k_wc_length(path)}
    # at the pressure each state measured (its turgor with 'water turgor', about 0 for drained
    # cells with 'water mass')
    fresh = predict.perimeter_ratio(1.0, lam_t, n_wall=n_wall, d0=d0, pressure=d["P_mean"][0], **kw)
    d["P_predicted"] = np.array([predict.perimeter_ratio(x, lam_t, n_wall=n_wall, d0=d0, pressure=p,
                                                         **kw)
                                 / fresh for x, p in zip(d["X_nominal"], d["P_mean"])])
    return lam_t


def plot(runs, out_png, title=None, x="moisture"):
    """Draw the six panels for ``runs`` ({label: data}) into ``out_png``, against the moisture
    each state reached (``x="moisture"``, the fluid mass relative to the fresh state: the
    paper's axis, each point labelled with its nominal X/X0) or the nominal X/X0."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(12, 7), sharex=True)
    for ax, (q, label) in zip(axes.ravel(), QUANTITIES):
        for name, d in runs.items():
            xs = d[x] if x in d else d["X_nominal"]
            ax.errorbar(xs, d[q], yerr=d[q + "_sd"], marker="o", capsize=3, label=name)
            if q == "P" and "P_predicted" in d:
                ax.plot(xs, d["P_predicted"], "k:", marker="x",
                        label=f"{name}: wall law (plantcell.predict)")
            if x != "X_nominal" and q == "A":
                for xv, yv, nominal in zip(xs, d[q], d["X_nominal"]):
                    ax.annotate(f"{nominal:g}", (xv, yv), xytext=(4, -10),
                                textcoords="offset points", fontsize=7, color="grey")
        ax.axhline(EXPERIMENT_END[q], color="k", ls="--", lw=1, label="Gala apple, end of drying")
        if q == "R":
            # R = 4 pi A / P^2: the R/R0 the experiments' own A/A0 and P/P0 imply (0.82)
            e = EXPERIMENT_END
            ax.axhline(e["A"] / e["P"] ** 2, color="grey", ls=":", lw=1,
                       label="(A/A$_0$)/(P/P$_0$)$^2$ of the experiments' end values")
            ax.legend(fontsize=7, loc="lower left")
        ax.set_title(label, fontsize=10)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("X/X$_0$ (nominal moisture)" if x == "X_nominal" else
                      "moisture reached (grey: nominal X/X$_0$)")
    axes[0, 0].legend(fontsize=8)
    _save(fig, out_png, title)
    return out_png


def ring_curves(cells_csv):
    """Per-ring means of A/A0, P/P0 and X/X0 by state from a .cells file: {ring: {q: array}}.
    Rings are grouped by the cells' radial position (0 centre ... 1 outermost)."""
    rows = read_cells(cells_csv)
    fresh = {r["cell"]: r for r in rows if r["state"] == "1"}
    missing = sorted({r["cell"] for r in rows} - set(fresh), key=float)
    if missing:
        raise ValueError(f"{cells_csv}: cell {missing[0]} has no row for state 1 (the fresh state)")
    rings = sorted({round(float(r["radial"]), 2) for r in rows})
    states = sorted({int(r["state"]) for r in rows})
    out = {}
    for ring in rings:
        d = {"X_nominal": [], "A": [], "P": [], "X_cell": []}
        for s in states:
            sel = [r for r in rows if int(r["state"]) == s and round(float(r["radial"]), 2) == ring]
            d["X_nominal"].append(float(sel[0]["X_nominal"]))
            d["A"].append(np.mean([float(r["A"]) / float(fresh[r["cell"]]["A"]) for r in sel]))
            d["P"].append(np.mean([float(r["P"]) / float(fresh[r["cell"]]["P"]) for r in sel]))
            d["X_cell"].append(np.mean([float(r["X"]) for r in sel]))
        out[ring] = {k: np.array(v) for k, v in d.items()}
    return out


def plot_rings(cells_csv, out_png, title=None):
    """Per-ring curves (A/A0, P/P0, the cells' X/X0) against the nominal X/X0."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    curves = ring_curves(cells_csv)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), sharex=True)
    for ring, d in curves.items():
        lab = f"radial position {ring:g}"
        axes[0].plot(d["X_nominal"], d["A"], "o-", label=lab)
        axes[1].plot(d["X_nominal"], d["P"], "o-", label=lab)
        axes[2].plot(d["X_nominal"], d["X_cell"], "o-", label=lab)
    for ax, t in zip(axes, ("A/A$_0$", "P/P$_0$", "cell X/X$_0$")):
        ax.set_title(t)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
        ax.set_xlabel("nominal X/X$_0$")
    axes[0].legend(fontsize=8)
    _save(fig, out_png, title)
    return curves


def cell_polygons(xy, areas, reach=1.25, sides=24):
    """A polygon per cell for the map: the Voronoi region of its centroid among all the
    centroids (scipy; a hexagonal tissue's internal cells get their hexagons, an irregular
    one's cells about their shapes), cut to the disc of ``reach`` x the radius of the cell's
    area about its centroid (the tissue's border and its voids)."""
    from scipy.spatial import Voronoi
    from .irregular import _clip
    n = len(xy)
    r = reach * np.sqrt(areas / np.pi)
    if n < 3:
        regions = [None] * n
    else:
        span = np.ptp(xy, axis=0).max() + 4 * r.max()
        centre = xy.mean(axis=0)
        ang = 2 * np.pi * np.arange(16) / 16
        ghosts = centre + 2 * span * np.column_stack([np.cos(ang), np.sin(ang)])
        vor = Voronoi(np.vstack([xy, ghosts]))
        regions = [vor.vertices[vor.regions[vor.point_region[i]]] for i in range(n)]
    ang = 2 * np.pi * np.arange(sides) / sides
    out = []
    for i in range(n):
        disc = [tuple(xy[i] + r[i] * np.array([np.cos(a), np.sin(a)])) for a in ang]
        poly = disc
        if regions[i] is not None and len(regions[i]) >= 3:
            reg = regions[i]
            c = reg.mean(axis=0)
            reg = reg[np.argsort(np.arctan2(reg[:, 1] - c[1], reg[:, 0] - c[0]))]
            for k in range(len(reg)):            # the disc cut by every edge line of the region
                p, q = reg[k], reg[(k + 1) % len(reg)]
                nx, ny = q[1] - p[1], -(q[0] - p[0])
                if nx == 0 and ny == 0:
                    continue
                poly, _ = _clip(poly, [0] * len(poly), nx, ny, nx * p[0] + ny * p[1], 0)
                if len(poly) < 3:
                    break
        out.append(np.array(poly) if len(poly) >= 3 else np.array(disc))
    return out


def plot_map(cells_csv, out_png, title=None):
    """A picture that stays readable at any number of cells: every cell drawn as the
    Voronoi region of its centroid (:func:`cell_polygons`), coloured by its A/A0 (its own
    fresh area) at the last state, and the histogram of A/A0 over the cells at each state.
    Returns {state: array of A/A0}."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = read_cells(cells_csv, MAP_COLUMNS)
    fresh = {r["cell"]: float(r["A"]) for r in rows if r["state"] == "1"}
    missing = sorted({r["cell"] for r in rows} - set(fresh), key=float)
    if missing:
        raise ValueError(f"{cells_csv}: cell {missing[0]} has no row for state 1 (the fresh state)")
    states = sorted({int(r["state"]) for r in rows})
    ratio = {s: np.array([float(r["A"]) / fresh[r["cell"]] for r in rows if int(r["state"]) == s])
             for s in states}
    last = [r for r in rows if int(r["state"]) == states[-1]]
    fig, (ax, hx) = plt.subplots(1, 2, figsize=(12, 5.2), gridspec_kw={"width_ratios": [1.2, 1]})
    from matplotlib.collections import PolyCollection
    xy = np.array([(float(r["cx"]), float(r["cy"])) for r in last]) * 1e3
    areas = np.array([float(r["A"]) for r in last]) * 1e6
    pc = PolyCollection(cell_polygons(xy, areas), array=ratio[states[-1]], cmap="viridis",
                        edgecolors="white", linewidths=0.2 if len(xy) > 200 else 0.6)
    ax.add_collection(pc)
    ax.autoscale_view()
    fig.colorbar(pc, ax=ax, label=f"A/A$_0$ at X/X$_0$ = {float(last[0]['X_nominal']):g}")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"{len(last)} cells")
    lo = min(v.min() for v in ratio.values())
    bins = np.linspace(min(lo, 0.999), 1.001 if lo < 1 else lo + 0.01, 41)
    for s in states[1:]:
        x = float(next(r["X_nominal"] for r in rows if int(r["state"]) == s))
        hx.hist(ratio[s], bins=bins, histtype="step", label=f"X/X$_0$ = {x:g}")
    hx.set_xlabel("A/A$_0$ of a cell")
    hx.set_ylabel("cells")
    hx.legend(fontsize=8)
    _save(fig, out_png, title)
    return ratio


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
    from .tissue import MAX_N_WALL
    ap = cli.Parser("plot", description=__doc__.splitlines()[0],
                    epilog="Bad input gives one line on stderr and exit status 2.")
    ap.add_argument("csv", nargs="+", type=cli.input_file,
                    help="per-state CSV files of fix plantcell/drying")
    ap.add_argument("--out", default="fig13.png", type=cli.image_file,
                    help="PNG to write (a .csv beside it)")
    ap.add_argument("--title", default=None)
    ap.add_argument("--rings", metavar="PNG", default=None, type=cli.image_file,
                    help="also draw per-ring curves of the first run's .cells file into PNG")
    ap.add_argument("--map", metavar="PNG", default=None, type=cli.image_file,
                    help="also draw the first run's cells (coloured by A/A0 at the last state) "
                         "and the histogram of A/A0 per state into PNG: readable at 1,000 cells")
    ap.add_argument("--n-wall", type=cli.integer(6, MAX_N_WALL, multiple_of=6, name="n_wall"),
                    default=96, help="wall particles per cell of the runs (for the predicted perimeter)")
    ap.add_argument("--x", choices=("moisture", "nominal"), default="moisture",
                    help="x axis: the moisture each state reached (default, the paper's axis) "
                         "or the nominal X/X0")
    args = ap.parse_args(argv)
    out_csv = pathlib.Path(args.out).with_suffix(".csv")
    inputs = [pathlib.Path(p).resolve() for p in args.csv]
    if out_csv.resolve() in inputs:
        ap.fail("--out", f"the combined CSV beside it, {out_csv}, would overwrite an input", args.out)
    why = cli.check_writable(str(out_csv))
    if why:
        ap.fail("--out", f"the combined CSV beside it, {out_csv}: {why}", args.out)
    if args.rings and not pathlib.Path(args.csv[0] + ".cells").is_file():
        ap.fail("--rings", f"needs the first run's .cells file, {args.csv[0]}.cells, which does "
                "not exist", args.rings)
    if args.map and not pathlib.Path(args.csv[0] + ".cells").is_file():
        ap.fail("--map", f"needs the first run's .cells file, {args.csv[0]}.cells, which does "
                "not exist", args.map)
    runs = {}
    for path in args.csv:
        name = pathlib.Path(path).stem
        if name in runs:
            ap.fail("csv", f"two runs named {name} (the runs are labelled by file name)", path)
        try:
            runs[name] = d = read_run(path)
            add_prediction(path, d, args.n_wall)
        except (OSError, ValueError) as err:
            ap.fail("csv", str(err))
    try:
        curves = plot_rings(args.csv[0] + ".cells", args.rings, args.title) if args.rings else {}
    except (OSError, ValueError) as err:
        ap.fail("--rings", str(err))
    try:
        ratios = plot_map(args.csv[0] + ".cells", args.map, args.title) if args.map else {}
    except (OSError, ValueError) as err:
        ap.fail("--map", str(err))
    for state, r in ratios.items():
        print(f"state {state}: A/A0 over {len(r)} cells: mean {r.mean():.4f}, min {r.min():.4f}, "
              f"max {r.max():.4f}")
    try:
        plot(runs, args.out, args.title, "moisture" if args.x == "moisture" else "X_nominal")
    except OSError as err:
        ap.fail("--out", f"cannot write it ({err.strerror or err})", args.out)
    for ring, d in curves.items():
        print(f"ring at radial position {ring:g}: A/A0 " + ", ".join(f"{a:.3f}" for a in d["A"])
              + "; cell X/X0 " + ", ".join(f"{x:.3f}" for x in d["X_cell"]))
    for name, d in runs.items():
        if "P_predicted" in d:
            print(f"{name}: P/P0 simulated vs wall law: " + ", ".join(
                f"X/X0 {x:g}: {p:.4f} / {q:.4f}" for x, p, q in zip(d["X_nominal"], d["P"], d["P_predicted"])))
    try:
        write_combined(runs, str(out_csv))
    except OSError as err:
        ap.fail("--out", f"cannot write {out_csv} ({err.strerror or err})", args.out)
    print(f"wrote {args.out} and {out_csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
