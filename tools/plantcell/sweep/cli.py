"""The command line of ``python3 -m plantcell.sweep``: ``run``, ``status``, ``report``.

Bad input (a missing or wrong sweep file, an unknown option value, a results file that cannot
be written) gives one line ``python3 -m plantcell.sweep: error: ...`` and exit status 2.
"""

import argparse
import pathlib
import shutil
import sys

from .report import draw, print_table, report
from .runner import run_sweep
from .spec import UsageError, load_sweep
from .store import ResultsDB

PROG = "python3 -m plantcell.sweep"


class _Parser(argparse.ArgumentParser):
    """argparse that reports an error in one line (no usage block), exit status 2."""

    def error(self, message):
        self.exit(2, f"{PROG}: error: {message}\n")


def _positive_int(text):
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, not {text!r}")
    return int(text)


def _seconds(text):
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be a positive number of seconds, not {text!r}")
    return value


def _state(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value == 0:
        raise argparse.ArgumentTypeError(f"must count from 1 (or from the end: -1 is the last), not {text!r}")
    return value


def parser():
    """The argument parser (for ``--help``)."""
    ap = _Parser(prog=PROG, description="Parameter sweeps of a LAMMPS deck: run the cases in "
                 "parallel, resume, report (doc/Howto_sweep.rst).")
    sub = ap.add_subparsers(dest="command", required=True, metavar="{run,status,report}",
                            parser_class=_Parser)
    run = sub.add_parser("run", help="run the cases not yet in the results file",
                         description="Run the cases of a sweep that the results file does not "
                         "hold yet; completed (and stopped) cases are reused.")
    run.add_argument("sweepfile", metavar="SWEEPFILE", help="the sweep file (TOML)")
    run.add_argument("--workers", type=_positive_int, default=1, metavar="N",
                     help="cases at once (default 1; a case of R ranks takes R cores)")
    run.add_argument("--db", metavar="PATH",
                     help="results file (default: SWEEPFILE with suffix .sqlite); the cases run "
                     "in cases/<case_id>/ beside it")
    run.add_argument("--timeout", type=_seconds, metavar="S",
                     help="stop a case after S seconds (default: the sweep file's, else none)")
    run.add_argument("--retry", action="store_true", help="run the stopped cases again too")
    run.add_argument("--lmp", default="lmp", help="LAMMPS executable (default: lmp on PATH)")
    st = sub.add_parser("status", help="the cases of a sweep and their outcomes",
                        description="Print a markdown table of the sweep's cases and outcomes.")
    st.add_argument("sweepfile", metavar="SWEEPFILE", help="the sweep file (TOML)")
    st.add_argument("--db", metavar="PATH", help="results file (default: SWEEPFILE with suffix .sqlite)")
    rp = sub.add_parser("report", help="a table (stdout) and a picture from a results file",
                        description="Print y against x as a table and draw it, a curve per "
                        "value of --by (and per case if x is a column of the results CSVs).")
    rp.add_argument("db", metavar="DB", help="the results file (SQLite)")
    rp.add_argument("--x", required=True, metavar="VAR",
                    help="input variable, case column (wall_s, core_s, ...) or results column")
    rp.add_argument("--y", required=True, metavar="COLUMN",
                    help="the same for y; error bars from a column <COLUMN>_sd if there is one")
    rp.add_argument("--state", type=_state, metavar="N",
                    help="only row N of each case's results (1 the first, -1 the last)")
    rp.add_argument("--by", metavar="VAR", help="a curve per value of VAR")
    rp.add_argument("--out", metavar="PNG", help="draw the curves into this PNG")
    rp.add_argument("--table", choices=("csv", "markdown"), default="csv",
                    help="format of the table on stdout (default csv)")
    rp.add_argument("--include-stopped", action="store_true",
                    help="use stopped cases too (their rows up to the stop)")
    rp.add_argument("--where", nargs="+", default=[], metavar="VAR=VALUE",
                    help="only the cases whose input variable VAR has VALUE")
    return ap


def status(sweep, db_path, stream=sys.stdout):
    """Print a markdown table of the sweep's cases and outcomes; returns 0."""
    db = ResultsDB(db_path, readonly=True) if pathlib.Path(db_path).is_file() else None
    names = dict.fromkeys(k for c in sweep.cases for k in c.values)
    varying = [k for k in names if len({str(c.values.get(k)) for c in sweep.cases}) > 1]
    tally = {}
    stream.write("| case | " + "".join(f"{k} | " for k in varying)
                 + "ranks | outcome | wall_s | message |\n" + "|---" * (len(varying) + 5) + "|\n")
    for case in sweep.cases:
        row = db.get(case.case_id) if db else None
        outcome = row["outcome"] if row else "not run"
        tally[outcome] = tally.get(outcome, 0) + 1
        wall = f"{row['wall_s']:.2f}" if row and row["wall_s"] is not None else ""
        message = ((row["message"] if row else None) or "").replace("|", "\\|")
        stream.write(f"| {case.case_id} | " + "".join(f"{case.values.get(k, '')} | " for k in varying)
                     + f"{case.ranks} | {outcome} | {wall} | {message} |\n")
    if db:
        db.close()
    print(f"{len(sweep.cases)} cases: " + ", ".join(f"{n} {k}" for k, n in sorted(tally.items())),
          file=sys.stderr)
    return 0


def main(argv=None):
    """Run the command line; returns the exit status (2 for bad input)."""
    args = parser().parse_args(argv)
    try:
        if args.command == "report":
            curves = report(args.db, args.x, args.y, args.state, args.by, args.include_stopped,
                            args.where)
            if not curves:
                raise UsageError(f"DB {args.db}: no completed case has both {args.x} and {args.y}")
            print_table(curves, args.x, args.y, args.by, args.table)
            if args.out:
                try:
                    draw(curves, args.x, args.y, args.out)
                except OSError as err:
                    raise UsageError(f"--out {args.out}: cannot write it: {err.strerror}") from None
            return 0
        sweep = load_sweep(args.sweepfile)
        db = pathlib.Path(args.db) if args.db else sweep.path.with_suffix(".sqlite")
        if args.command == "status":
            return status(sweep, db)
        lmp = shutil.which(args.lmp)
        if lmp is None:
            raise UsageError(f"--lmp {args.lmp}: no such executable (source build/env.sh)")
        if any(c.ranks > 1 for c in sweep.cases) and shutil.which(sweep.mpirun[0]) is None:
            raise UsageError(f"SWEEPFILE {sweep.path}: mpirun {sweep.mpirun[0]!r} not found")
        counts = run_sweep(sweep, db, args.workers, args.timeout, args.retry, lmp)
        print(f"sweep: {counts['run']} cases run ({counts['completed']} completed, "
              f"{counts['stopped']} stopped), {counts['reused']} reused; results in {db}",
              file=sys.stderr)
        return 0
    except UsageError as err:
        print(f"{PROG}: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"\n{PROG}: interrupted; the cases that were running will run again next time",
              file=sys.stderr)
        return 130
