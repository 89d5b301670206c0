"""The results file of a sweep: SQLite, tables ``cases`` and ``states``.

``cases`` has one row per case: the columns of :data:`CASE_COLUMNS` and a column ``v_<name>``
per input variable. ``states`` has one row per row of a case's results CSV: ``case_id``,
``state_row`` (1, 2, ... in the CSV's order) and the CSV's columns under their own names.
"""

import contextlib
import pathlib
import sqlite3

from .spec import UsageError

CASE_COLUMNS = {"case_id": "TEXT PRIMARY KEY", "deck": "TEXT", "deck_sha256": "TEXT",
                "ranks": "INTEGER", "variables": "TEXT", "directory": "TEXT", "outcome": "TEXT",
                "cause": "TEXT", "message": "TEXT", "stop_step": "INTEGER",
                "exit_status": "INTEGER", "wall_s": "REAL", "core_s": "REAL",
                "particle_steps": "INTEGER", "attempts": "INTEGER", "started": "TEXT",
                "finished": "TEXT"}
STATE_KEYS = ("case_id", "state_row")


def quote(name):
    """An SQL identifier for any column name (CSV headers such as ``A/A0``)."""
    return '"' + name.replace('"', '""') + '"'


def number(text):
    """A CSV field as int, float or (if neither) str; an empty or missing field as None."""
    if text is None or text == "":
        return None
    for kind in (int, float):
        with contextlib.suppress(ValueError):
            return kind(text)
    return text


class ResultsDB:
    """Open (and for writing create) a sweep's SQLite file.

    Every change is committed at once, so a killed runner loses only the cases it was running.

    Parameters
    ----------
    path : str or pathlib.Path
    readonly : bool
        Open an existing file for reading only.

    Raises
    ------
    UsageError
        If the file cannot be opened, created or written (names ``--db`` and the path).
    """

    def __init__(self, path, readonly=False):
        self.path = pathlib.Path(path)
        try:
            if readonly:
                self.con = sqlite3.connect(self.path.resolve().as_uri() + "?mode=ro", uri=True,
                                           timeout=30)
            else:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self.con = sqlite3.connect(self.path, timeout=30)
                columns = ", ".join(f"{k} {v}" for k, v in CASE_COLUMNS.items())
                self.con.execute(f"CREATE TABLE IF NOT EXISTS cases ({columns})")
                self.con.execute("CREATE TABLE IF NOT EXISTS states (case_id TEXT, state_row INTEGER,"
                                 " PRIMARY KEY (case_id, state_row))")
                self.con.commit()
            self.con.row_factory = sqlite3.Row
            self.columns("cases")
        except (OSError, sqlite3.Error) as err:
            if isinstance(err, (FileExistsError, NotADirectoryError)):
                why = f"{err.filename} is not a folder"
            else:
                why = f"{err.strerror}: {err.filename}" if isinstance(err, OSError) else str(err)
            raise UsageError(f"--db {path}: cannot {'read' if readonly else 'write'} it ({why})") from None

    def close(self):
        """Close the connection."""
        self.con.close()

    def columns(self, table):
        """Column names of ``table`` in order."""
        return [r[1] for r in self.con.execute(f"PRAGMA table_info({table})")]

    def _add_columns(self, table, names):
        have = set(self.columns(table))
        for name in names:
            if name not in have:
                self.con.execute(f"ALTER TABLE {table} ADD COLUMN {quote(name)}")

    def get(self, case_id):
        """The row of one case (an ``sqlite3.Row``), or None."""
        return self.con.execute("SELECT * FROM cases WHERE case_id = ?", (case_id,)).fetchone()

    def update(self, case_id, **fields):
        """Insert or update one case's row; new column names (``v_<name>``) are added."""
        self._add_columns("cases", fields)
        self.con.execute("INSERT OR IGNORE INTO cases (case_id) VALUES (?)", (case_id,))
        sets = ", ".join(f"{quote(k)} = ?" for k in fields)
        self.con.execute(f"UPDATE cases SET {sets} WHERE case_id = ?", (*fields.values(), case_id))
        self.con.commit()

    def set_states(self, case_id, rows):
        """Replace the rows of a case's results CSV (a list of dicts column -> value)."""
        self.con.execute("DELETE FROM states WHERE case_id = ?", (case_id,))
        for i, row in enumerate(rows, 1):
            self._add_columns("states", row)
            names = "".join(f", {quote(k)}" for k in row)
            marks = ", ".join("?" * (len(row) + 2))
            self.con.execute(f"INSERT INTO states (case_id, state_row{names}) VALUES ({marks})",
                             (case_id, i, *row.values()))
        self.con.commit()

    def states(self, case_ids):
        """Rows of ``states`` of the given cases as dicts, case_id -> list in state order."""
        out = {}
        for r in self.con.execute("SELECT * FROM states ORDER BY case_id, state_row"):
            if r["case_id"] in case_ids:
                out.setdefault(r["case_id"], []).append(dict(r))
        return out
