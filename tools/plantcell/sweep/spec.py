"""Sweep files: a deck, the variables to vary, the ranks per case (TOML, read with tomllib).

    deck = "../lj/in.lj"          # the LAMMPS input, relative to this file
    ranks = 1                     # or a list: one more grid axis
    results = "{name}.csv"        # optional: the deck's per-state CSV, in its working directory
    timeout = 600                 # optional: seconds per case
    mpirun = "mpirun --bind-to none"   # optional: how to start a case of ranks > 1

    [fixed]                       # passed to every case
    name = "lj"

    [grid]                        # every combination of these
    density = [0.7, 0.8]

    [[cases]]                     # and these cases (fixed variables added)
    density = 0.9
    ranks = 2
"""

import hashlib
import itertools
import json
import pathlib
import re
import shlex
import string
import tomllib
from dataclasses import dataclass

TOP_KEYS = {"deck", "ranks", "results", "timeout", "mpirun", "fixed", "grid", "cases"}
RESERVED = {"ranks", "deckdir"}
NAME = re.compile(r"[A-Za-z0-9_]+$")
INCLUDE = re.compile(r"^(\s*include\s+)([^\s$\"']+)(\s*(?:#.*)?)$")


class UsageError(Exception):
    """Bad input on the command line or in the sweep file; the message names both."""


def lammps_value(value):
    """The string that ``-var`` gets for a sweep-file value.

    Parameters
    ----------
    value : int, float or str
        Floats keep all their digits (``repr``); booleans, lists and tables are refused.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ValueError(f"{value!r} is not a number or a string")
    return repr(value) if isinstance(value, float) else str(value)


@dataclass
class Case:
    """One run of the deck.

    Attributes
    ----------
    values : dict
        Variable name -> value as in the sweep file (int, float or str).
    ranks : int
        MPI ranks.
    deck_sha256 : str
        Hash of the deck and the files it includes (see :func:`resolve_includes`).
    """

    values: dict
    ranks: int
    deck_sha256: str

    @property
    def variables(self):
        """The ``-var`` strings, name -> value."""
        return {k: lammps_value(v) for k, v in self.values.items()}

    @property
    def case_id(self):
        """12 hex digits of the hash of the deck, the variables and the ranks."""
        key = json.dumps([self.deck_sha256, sorted(self.variables.items()), self.ranks])
        return hashlib.sha256(key.encode()).hexdigest()[:12]


@dataclass
class Sweep:
    """A checked sweep file: its path, the deck (includes resolved), the cases, settings."""

    path: pathlib.Path
    deck: pathlib.Path
    deck_text: str
    cases: list
    results: str = None
    timeout: float = None
    mpirun: tuple = ("mpirun", "--bind-to", "none")


def _logical_lines(text):
    """The deck's commands as LAMMPS reads them (Input::file): a line whose last printable
    character is ``&`` is joined to the next one (the ``&`` dropped), and lines are joined, with
    their newlines, while the text holds an odd number of triple quotes."""
    buf = ""
    for line in text.splitlines():
        buf += line
        if buf.rstrip().endswith("&"):
            buf = buf.rstrip()[:-1]
            continue
        if buf.count('"""') % 2:
            buf += "\n"
            continue
        yield buf
        buf = ""
    if buf:
        yield buf


def commands(text):
    """A deck's LAMMPS commands: each command without its comment, quoted text verbatim and
    the blanks between words as one space; blank commands left out.

    A ``#`` outside single, double or triple quotes starts a comment, which ends with the
    command (its continuation lines included), as LAMMPS reads it; so what the commands do is
    unchanged by an edit of the comments or of the spacing, and so is a case's identity
    (:func:`resolve_includes`).
    """
    out = []
    for line in _logical_lines(text):
        kept, quote, k, blank = [], None, 0, False
        while k < len(line):
            if quote is None and line[k] == "#":
                break
            if quote is None and line[k] in " \t\n\v\f\r":
                blank = True
                k += 1
                continue
            if blank and kept:
                kept.append(" ")
            blank = False
            for q in ('"""', '"', "'"):
                if line.startswith(q, k) and quote in (None, q):
                    quote = None if quote == q else q
                    kept.append(q)
                    k += len(q)
                    break
            else:
                kept.append(line[k])
                k += 1
        if kept:
            out.append("".join(kept))
    return "\n".join(out) + "\n"


def resolve_includes(deck):
    """The deck's text with relative ``include`` paths made absolute, and its hash.

    LAMMPS looks for an included file relative to its working directory, which for a case is
    the case's directory; so every ``include PATH`` line whose PATH (no variables in it) names
    an existing file relative to the deck's folder gets the absolute path.

    Returns
    -------
    (text, sha256) : tuple of str
        The hash covers the commands (:func:`commands`: not the comments) of the deck and of
        the files so included.
    """
    text = deck.read_text()
    digest = hashlib.sha256(commands(text).encode())
    lines = []
    for line in text.splitlines():
        m = INCLUDE.match(line)
        if m and not pathlib.Path(m.group(2)).is_absolute() and (deck.parent / m.group(2)).is_file():
            target = (deck.parent / m.group(2)).resolve()
            line = f"{m.group(1)}{target}{m.group(3)}"
            digest.update(commands(target.read_text()).encode())
        lines.append(line)
    return "\n".join(lines) + "\n", digest.hexdigest()


def _case(where, values, sha):
    ranks = values.pop("ranks")
    if isinstance(ranks, bool) or not isinstance(ranks, int) or ranks < 1:
        raise UsageError(f"{where}: ranks must be a positive integer, not {ranks!r}")
    for name, value in values.items():
        if not NAME.match(name) or name in RESERVED:
            raise UsageError(f"{where}: {name!r} cannot be a variable of a sweep (letters, digits, "
                             f"underscores; not {' or '.join(sorted(RESERVED))})")
        try:
            lammps_value(value)
        except ValueError as err:
            raise UsageError(f"{where}: variable {name!r}: {err}") from None
    return Case(values, ranks, sha)


def _check_settings(where, spec, cases):
    timeout = spec.get("timeout")
    if timeout is not None and (isinstance(timeout, bool) or not isinstance(timeout, (int, float))
                                or timeout <= 0):
        raise UsageError(f"{where}: timeout must be a positive number of seconds, not {timeout!r}")
    results = spec.get("results")
    if results is not None:
        try:
            fields = {f for _, f, _, _ in string.Formatter().parse(results) if f is not None}
        except (ValueError, AttributeError, TypeError):
            raise UsageError(f"{where}: results must be a file name such as \"{{name}}.csv\", "
                             f"not {results!r}") from None
        missing = sorted(f for f in fields if any(f not in c.values for c in cases))
        if missing:
            raise UsageError(f"{where}: results {results!r} names {missing[0]!r}, which is not a "
                             "variable of every case")
    mpirun = spec.get("mpirun", Sweep.mpirun)
    mpirun = shlex.split(mpirun) if isinstance(mpirun, str) else mpirun
    if not mpirun or not all(isinstance(w, str) for w in mpirun):
        raise UsageError(f"{where}: mpirun must be a command (a string or a list of strings), "
                         f"not {spec.get('mpirun')!r}")
    return results, timeout, tuple(mpirun)


def load_sweep(path):
    """Read and check a sweep file.

    Parameters
    ----------
    path : str or pathlib.Path
        The TOML sweep file.

    Returns
    -------
    Sweep
        Its cases are the grid's combinations, then the ``[[cases]]`` entries, each with the
        ``[fixed]`` variables (an entry's own values win), duplicates dropped.

    Raises
    ------
    UsageError
        Naming the file and the bad key or value.
    """
    path = pathlib.Path(path)
    where = f"SWEEPFILE {path}"
    try:
        spec = tomllib.loads(path.read_text())
    except OSError as err:
        raise UsageError(f"{where}: cannot read it: {err.strerror}") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as err:
        raise UsageError(f"{where}: not valid TOML: {err}") from None
    unknown = sorted(set(spec) - TOP_KEYS)
    if unknown:
        raise UsageError(f"{where}: unknown key {unknown[0]!r} (known: {', '.join(sorted(TOP_KEYS))})")
    if not isinstance(spec.get("deck"), str):
        raise UsageError(f"{where}: 'deck' must name the LAMMPS input, relative to the sweep file")
    deck = (path.parent / spec["deck"]).resolve()
    if not deck.is_file():
        raise UsageError(f"{where}: deck {spec['deck']!r} does not exist (looked for {deck})")
    fixed, grid, listed = spec.get("fixed", {}), spec.get("grid", {}), spec.get("cases", [])
    if not isinstance(fixed, dict) or not isinstance(grid, dict) or not isinstance(listed, list):
        raise UsageError(f"{where}: [fixed] and [grid] must be tables and [[cases]] a list of tables")
    if "ranks" in fixed or "ranks" in grid:
        raise UsageError(f"{where}: give 'ranks' at the top level (a number or a list), "
                         "not in [fixed] or [grid]")
    ranks = spec.get("ranks", 1)
    axes = dict(grid, **({"ranks": ranks} if isinstance(ranks, list) else {}))
    if not axes and not listed:
        raise UsageError(f"{where}: nothing to run: no [grid] and no [[cases]]")
    for name, values in axes.items():
        if not isinstance(values, list) or not values:
            raise UsageError(f"{where}: grid variable {name!r} needs a non-empty list, not {values!r}")
    text, sha = resolve_includes(deck)
    cases = [_case(where, {**fixed, "ranks": ranks, **dict(zip(axes, combo))}, sha)
             for combo in (itertools.product(*axes.values()) if axes else ())]
    for entry in listed:
        if not isinstance(entry, dict) or not entry:
            raise UsageError(f"{where}: every [[cases]] entry must be a non-empty table, not {entry!r}")
        cases.append(_case(where, {**fixed, "ranks": ranks[0] if isinstance(ranks, list) else ranks,
                                   **entry}, sha))
    cases = list({c.case_id: c for c in cases}.values())
    return Sweep(path, deck, text, cases, *_check_settings(where, spec, cases))
