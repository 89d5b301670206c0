"""Parameter sweeps of a LAMMPS deck: run the cases in parallel, resume, report.

    python3 -m plantcell.sweep run SWEEP.toml [--workers N] [--db PATH] [--timeout S]
    python3 -m plantcell.sweep status SWEEP.toml [--db PATH]
    python3 -m plantcell.sweep report DB --x VAR --y COLUMN [--state N] [--by VAR] [--out fig.png]

A sweep file (TOML) names a deck, the variables to vary (a grid and/or a list of cases), the
fixed variables and the ranks per case. Every case is one ``lmp`` process (under ``mpirun`` for
more than one rank) in a directory of its own; outcomes, costs and the rows of the deck's
per-state CSV go into one SQLite file. Finished cases are reused on a rerun, and a killed
sweep resumes. See doc/Howto_sweep.rst.

Modules: ``spec`` (sweep files), ``store`` (the SQLite file), ``runner`` (running cases),
``report`` (tables and pictures), ``cli`` (the command line).
"""

from .cli import main
from .report import report
from .runner import parse_output, run_sweep
from .spec import Case, Sweep, UsageError, load_sweep
from .store import ResultsDB

__all__ = ["Case", "ResultsDB", "Sweep", "UsageError", "load_sweep", "main", "parse_output",
           "report", "run_sweep"]
