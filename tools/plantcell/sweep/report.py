"""Tables and pictures from a sweep's results file.

``x``, ``y`` and ``by`` each name an input variable (``dt``, or ``v_dt`` as in the file), a
column of table ``cases`` (``wall_s``, ``core_s``, ``particle_steps``, ``stop_step``, ...) or a
column of the results CSVs (table ``states``).
"""

import csv
import pathlib
import sys

from .spec import UsageError
from .store import CASE_COLUMNS, STATE_KEYS, ResultsDB


def _order(value):
    """Sort key for values of mixed type: numbers, then strings, then None."""
    if value is None:
        return (2, "")
    return (1, value) if isinstance(value, str) else (0, value)


def _column(db, option, name):
    """(column, table) that ``name`` refers to; a UsageError naming ``option`` if none."""
    cases, states = db.columns("cases"), db.columns("states")
    for column, table, have in ((f"v_{name}", "cases", cases), (name, "cases", cases),
                                (name, "states", states)):
        if column in have and column not in STATE_KEYS:
            return column, table
    hidden = ("case_id", "deck", "deck_sha256", "variables", "directory")
    known = ([c[2:] for c in cases if c.startswith("v_")] + [c for c in CASE_COLUMNS if c not in hidden]
             + [c for c in states if c not in STATE_KEYS])
    raise UsageError(f"{option} {name}: not a variable or column of {db.path} "
                     f"(it has: {', '.join(known)})")


def _matches(case, column, value):
    """Whether a case's input variable equals ``value`` (numbers compared as numbers)."""
    have = case.get(column)
    try:
        return have is not None and float(have) == float(value)
    except (TypeError, ValueError):
        return str(have) == value


def report(db_path, x, y, state=None, by=None, include_stopped=False, where=()):
    """The points of y against x in a results file, in curves.

    With a column of the results CSVs every state of every case is a point, unless ``state``
    picks one row of each case. A curve holds the points of one value of ``by``; if x is a
    per-state column and no state is picked, each case is a curve of its own (e.g. A/A0
    against the moisture reached, a curve per case, coloured by ``by``).

    Parameters
    ----------
    db_path : str or pathlib.Path
    x, y : str
        What goes on the axes.
    state : int, optional
        The row of each case's results to use: 1 the first, -1 the last.
    by : str, optional
        A curve (and a colour) per value of this variable or column.
    include_stopped : bool
        Use stopped cases too (their results rows up to the stop), not only completed ones.
    where : sequence of str
        ``VAR=VALUE`` filters: only the cases whose input variable VAR has that value.

    Returns
    -------
    list of (str, object, list of dict)
        ``(label, value of by, points)``; a point has keys ``by``, ``case_id``, ``x``, ``y``
        and ``y_sd`` (column ``<y>_sd`` of the results CSV if there is one, else None), and
        the points of a curve are sorted by x.
    """
    if not pathlib.Path(db_path).is_file():
        raise UsageError(f"DB {db_path}: no such results file")
    db = ResultsDB(db_path, readonly=True)
    try:
        xc, yc = _column(db, "--x", x), _column(db, "--y", y)
        bc = _column(db, "--by", by) if by else None
        sd = f"{yc[0]}_sd" if yc[1] == "states" and f"{yc[0]}_sd" in db.columns("states") else None
        outcomes = ("completed", "stopped" if include_stopped else "completed")
        cases = {r["case_id"]: dict(r) for r in db.con.execute(
            "SELECT * FROM cases WHERE outcome IN (?, ?)", outcomes)}
        for condition in where:
            name, sep, value = condition.partition("=")
            if not sep or not name:
                raise UsageError(f"--where {condition}: expected VAR=VALUE")
            column, table = _column(db, "--where", name)
            if table != "cases":
                raise UsageError(f"--where {name}: a results column, not an input variable")
            cases = {cid: c for cid, c in cases.items() if _matches(c, column, value)}
        states = db.states(cases)
    finally:
        db.close()
    per_state = "states" in (xc[1], yc[1], bc[1] if bc else None)
    points = []
    for cid, case in cases.items():
        rows = states.get(cid, []) if per_state else [{}]
        if per_state and state is not None:
            rows = rows[state - 1:state] if state > 0 else rows[len(rows) + state:][:1]
        for row in rows:
            def value(spec):
                return (case if spec[1] == "cases" else row).get(spec[0])
            point = {"by": value(bc) if bc else None, "case_id": cid, "x": value(xc),
                     "y": value(yc), "y_sd": row.get(sd) if sd else None}
            if point["x"] is not None and point["y"] is not None:
                points.append(point)
    own = xc[1] == "states" and state is None
    varying = [k for k in dict.fromkeys(k for c in cases.values() for k in c)
               if k.startswith("v_") and k != (bc or ("",))[0]
               and len({str(c.get(k)) for c in cases.values()}) > 1]
    curves = {}
    for p in points:
        curves.setdefault((p["by"], p["case_id"] if own else None), []).append(p)
    out = []
    for (bval, cid), pts in sorted(curves.items(), key=lambda kv: (
            _order(kv[0][0]), [_order(cases[kv[0][1]][k]) for k in varying] if kv[0][1] else [])):
        label = f"{by}={bval}" if by else ""
        if cid is not None:
            named = [f"{k[2:]}={cases[cid][k]}" for k in varying if cases[cid][k] is not None]
            label = ", ".join([label] * bool(label) + named) or cid
        out.append((label, bval, sorted(pts, key=lambda p: _order(p["x"]))))
    return out


def draw(curves, x, y, out, title=None):
    """Draw the curves of :func:`report` into the PNG ``out``, with error bars from y_sd."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    colours = {k: f"C{i % 10}" for i, k in enumerate(dict.fromkeys(str(c[1]) for c in curves))}
    seen = {}                       # curves so far of each colour: a marker and line style each
    for label, key, pts in curves:
        n = seen[str(key)] = seen.get(str(key), -1) + 1
        sd = [p["y_sd"] for p in pts]
        ax.errorbar([p["x"] for p in pts], [p["y"] for p in pts],
                    yerr=None if None in sd else sd, marker="osD^v<>"[n % 7], ms=4, capsize=3,
                    ls=("-", "--", ":", "-.")[n % 4] if len(colours) > 1 else "-",
                    label=label or None, color=colours[str(key)] if len(colours) > 1 else None)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(title or f"{y} against {x}")
    if any(c[0] for c in curves):
        ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def print_table(curves, x, y, by=None, fmt="csv", stream=sys.stdout):
    """Print the points of :func:`report` as CSV or as a markdown table."""
    points = [p for _, _, pts in curves for p in pts]
    keys = (["by"] * bool(by) + ["case_id", "x", "y"]
            + ["y_sd"] * any(p["y_sd"] is not None for p in points))
    names = {"by": by, "case_id": "case_id", "x": x, "y": y, "y_sd": f"{y}_sd"}

    def text(v):
        return "" if v is None else f"{v:.6g}" if isinstance(v, float) else str(v)

    table = [[names[k] for k in keys]] + [[text(p[k]) for k in keys] for p in points]
    if fmt == "markdown":
        for i, row in enumerate(table):
            stream.write("| " + " | ".join(row) + " |\n" + ("|---" * len(row) + "|\n") * (i == 0))
    else:
        csv.writer(stream, lineterminator="\n").writerows(table)
