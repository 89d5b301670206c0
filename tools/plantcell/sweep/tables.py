"""For scripts that turn a sweep's results file into a table (examples/sweeps/*.py): the
results file argument, its cases with their variables and state rows, and the CSV writer.

    from plantcell.sweep import tables
    db = tables.results_argument(__doc__)          # argv[1], checked; --help from the doc
    for case in tables.cases(db):                   # completed cases
        case["variables"], case["states"], case["core_s"], case["directory"]
    tables.write_csv(db.with_name("out.csv"), rows)
"""

import argparse
import csv
import json
import pathlib
import sqlite3


def results_parser(doc):
    """An argument parser with the results file as its first argument (add more to it)."""
    ap = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    ap.add_argument("db", type=pathlib.Path, help="the sweep's results file (SQLite)")
    return ap


def checked(ap, args):
    """The parsed arguments, with a one-line error (exit 2) if the results file is missing or
    is not a sweep's results file."""
    if not args.db.is_file():
        ap.error(f"db: no such file: {args.db}")
    try:
        con = sqlite3.connect(f"{args.db.resolve().as_uri()}?mode=ro", uri=True)
        try:
            con.execute("SELECT case_id, outcome, variables FROM cases LIMIT 1").fetchall()
            con.execute("SELECT case_id, state_row FROM states LIMIT 1").fetchall()
        finally:
            con.close()
    except sqlite3.Error as err:
        ap.error(f"db: {args.db} is not a sweep's results file ({err})")
    return args


def results_argument(doc, argv=None):
    """The results file named on the command line (the only argument)."""
    ap = results_parser(doc)
    return checked(ap, ap.parse_args(argv)).db


def cases(db, completed=True):
    """The cases of a results file as dicts (every column of the cases table; 'variables'
    parsed; 'states': its state rows in order), only those that completed unless told."""
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    try:
        where = " WHERE outcome = 'completed'" if completed else ""
        out = []
        for row in con.execute("SELECT * FROM cases" + where):
            case = dict(row)
            case["variables"] = json.loads(case["variables"])
            case["states"] = [dict(s) for s in con.execute(
                "SELECT * FROM states WHERE case_id = ? ORDER BY state_row", (case["case_id"],))]
            out.append(case)
        return out
    finally:
        con.close()


def write_csv(path, rows):
    """Rows (dicts with the same keys) as a CSV file with a header."""
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return path
