"""The command-line layer shared by the PLANTCELL tools (tissue, plot, wrinkle, voids).

Bad user input never ends in a traceback: every tool reports it in one line on stderr,

    plantcell.<tool>: <argument>: <what is wrong>, got <value>

and exits with status 2 (argparse's status for a usage error). The pieces:

* :class:`Parser`, an ``argparse.ArgumentParser`` whose errors take that one-line form and
  which reads ``-1e-6`` or ``-inf`` after an option as its value (argparse alone takes only
  ``-1`` and ``-.5``), so the value is refused by its bounds, not mistaken for an option;
* argparse types with bounds: :func:`integer`, :func:`real` (finite unless asked),
  :func:`probability`, :func:`input_file` (an existing readable file),
  :func:`output_file` and :func:`image_file` (a file the tool can create: the directory
  exists and takes a new file, checked before any work);
* :func:`read_csv`, the checked reader of the CSV files of fix plantcell/drying: an empty,
  truncated or garbled file, or one without the columns asked for, raises ``ValueError``
  naming the file and the line.

The library functions of the tools raise ``ValueError`` (or ``OSError``) with a clear message;
only the ``main`` functions turn them into exit status 2, with :meth:`Parser.fail`.
"""

import argparse
import csv
import math
import os
import pathlib
import re
import sys

EXIT_USAGE = 2

# a value, not an option: -1, -1.5, -.5, -1e-6, -1.5E+3, -inf, -infinity, -nan
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$",
                              re.IGNORECASE)

# suffixes matplotlib's savefig writes without extra packages
IMAGE_SUFFIXES = (".png", ".pdf", ".svg", ".svgz", ".eps", ".ps", ".jpg", ".jpeg", ".tif",
                  ".tiff", ".webp", ".pgf", ".raw", ".rgba")


def _show(value):
    """A value as the error line quotes it: as typed, quoted when empty or spaced."""
    if isinstance(value, (list, tuple)):
        return " ".join(_show(v) for v in value)
    text = str(value)
    return repr(text) if text == "" or text != text.strip() or " " in text else text


def fail(tool, argument, what, value=None):
    """Print ``plantcell.<tool>: <argument>: <what>[, got <value>]`` on stderr, exit 2."""
    line = f"{tool}: {argument}: {what}" if argument else f"{tool}: {what}"
    if value is not None:
        line += f", got {_show(value)}"
    sys.stderr.write(line.replace("\n", " ") + "\n")
    sys.exit(EXIT_USAGE)


class Parser(argparse.ArgumentParser):
    """``argparse.ArgumentParser`` for ``python3 -m plantcell.<tool>``: one-line errors with
    exit status 2 and negative numbers (``-1e-6``) read as option values."""

    def __init__(self, tool, **kwargs):
        self.tool = f"plantcell.{tool}"
        kwargs.setdefault("prog", f"python3 -m plantcell.{tool}")
        super().__init__(**kwargs)
        # argparse's own pattern knows only -1 and -.5 (private attribute, present in every
        # Python 3; the tests check -1e-6 after an option)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def fail(self, argument, what, value=None):
        """Report bad input to ``argument`` in one line and exit with status 2."""
        fail(self.tool, argument, what, value)

    def error(self, message):
        """argparse's errors, recast as ``plantcell.<tool>: <argument>: <what>``."""
        m = re.match(r"argument (\S+): (.*)$", message, re.DOTALL)
        if m:
            name, what = m.group(1), m.group(2)
            if "/" in name:                      # "-o/--out": the long form
                name = name.split("/")[-1]
            t = re.match(r"invalid (\w+) value: (.*)$", what, re.DOTALL)
            if t:                                # a plain type=int or type=float
                kind = {"int": "a whole number", "float": "a number"}.get(t.group(1), t.group(1))
                value = t.group(2)
                value = value[1:-1] if len(value) >= 2 and value[0] == value[-1] == "'" else value
                self.fail(name, f"must be {kind}", value)
            t = re.match(r"expected (one|\d+) arguments?$", what)
            if t:
                n = "a value" if t.group(1) == "one" else f"{t.group(1)} values"
                self.fail(name, f"expects {n}, got {'none' if t.group(1) == 'one' else 'fewer'} "
                                "(a word starting with '-' is a value only if it is a number)")
            self.fail(name, what)
        m = re.match(r"the following arguments are required: (.*)$", message)
        if m:
            self.fail(m.group(1), "required, missing (see --help)")
        m = re.match(r"ambiguous option: (\S+) could match (.*)$", message)
        if m:
            self.fail(m.group(1), f"ambiguous, could be {m.group(2)}")
        m = re.match(r"unrecognized arguments: (.*)$", message)
        if m:
            words = m.group(1).split()
            self.fail(words[0] if words else "", "not an argument of this tool (see --help)",
                      m.group(1))
        self.fail("", message)


# ------------------------------------------------------------------ argparse types -----------

def _named(name, what):
    return f"{name} {what}" if name else what


def integer(lo=None, hi=None, multiple_of=None, name=None):
    """An argparse type: a whole number in [lo, hi] (either may be None), optionally a multiple
    of ``multiple_of``; ``name`` starts the message ("rings must be >= 0, got -1")."""

    def parse(text):
        text = text.strip()
        if not re.fullmatch(r"[-+]?\d+", text):
            hint = ""
            try:
                f = float(text)
                if math.isfinite(f) and f == int(f):
                    hint = f" (write {int(f)} in digits, not {text})"
            except (ValueError, OverflowError):
                pass
            raise argparse.ArgumentTypeError(
                _named(name, f"must be a whole number{hint}") + f", got {_show(text)}")
        value = int(text)
        if multiple_of and (value % multiple_of or (lo is not None and value < lo)):
            pos = "positive " if lo is not None and lo > 0 else ""
            what = f"must be a {pos}multiple of {multiple_of}"
            if hi is not None:
                what += f" up to {hi}"
        elif lo is not None and value < lo:
            what = f"must be >= {lo}"
        elif hi is not None and value > hi:
            what = f"must be at most {hi}"
        else:
            return value
        raise argparse.ArgumentTypeError(_named(name, what) + f", got {_show(text)}")

    parse.__name__ = name or "integer"
    return parse


def real(lo=None, hi=None, lo_open=False, hi_open=False, finite=True, name=None):
    """An argparse type: a float in the interval lo..hi (closed unless ``lo_open`` or
    ``hi_open``; either bound may be None), finite unless ``finite`` is False."""

    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(_named(name, "must be a number") + f", got {_show(text)}")
        if finite and not math.isfinite(value):
            what = "must be a finite number"
        elif math.isnan(value):
            what = "must be a number"
        elif lo is not None and (value <= lo if lo_open else value < lo):
            what = f"must be {'>' if lo_open else '>='} {lo:g}"
        elif hi is not None and (value >= hi if hi_open else value > hi):
            what = f"must be {'<' if hi_open else '<='} {hi:g}"
        else:
            return value
        if lo is not None and hi is not None and what.startswith("must be ") and "finite" not in what:
            what = (f"must be in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}")
        raise argparse.ArgumentTypeError(_named(name, what) + f", got {_show(text)}")

    parse.__name__ = name or "real"
    return parse


def positive(name=None):
    """A finite float > 0."""
    return real(0.0, None, lo_open=True, name=name)


def probability(name=None):
    """A float in [0, 1]."""
    return real(0.0, 1.0, name=name)


def input_file(text):
    """An argparse type: an existing, readable, regular file (returned as given)."""
    path = pathlib.Path(text)
    if text == "":
        raise argparse.ArgumentTypeError("must name a file, got ''")
    if not path.exists():
        raise argparse.ArgumentTypeError(f"no such file, got {_show(text)}")
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"is a directory, not a file, got {_show(text)}")
    try:
        with open(path, "rb"):
            pass
    except OSError as err:
        raise argparse.ArgumentTypeError(f"cannot be read ({err.strerror}), got {_show(text)}")
    return text


def check_writable(text):
    """Why ``text`` cannot be written as a new or replaced file, or None if it can.

    Tries it: a probe file is created (and removed) in the directory, an existing file is
    opened for appending (and left as it was)."""
    if text == "":
        return "must name a file"
    path = pathlib.Path(text)
    parent = path.parent
    if path.is_dir():
        return "is a directory, not a file"
    if not parent.exists():
        return f"directory {parent} does not exist"
    if not parent.is_dir():
        return f"{parent} is not a directory"
    try:
        if path.exists():
            os.close(os.open(path, os.O_WRONLY | os.O_APPEND))
        else:
            probe = parent / f".{path.name}.plantcell-probe-{os.getpid()}"
            os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
            os.unlink(probe)
    except OSError as err:
        where = "it" if path.exists() else f"a file in {parent}"
        return f"cannot write {where} ({err.strerror})"
    return None


def output_file(text):
    """An argparse type: a file the tool can write (checked before any work)."""
    why = check_writable(text)
    if why:
        raise argparse.ArgumentTypeError(f"{why}, got {_show(text)}")
    return text


def image_file(text):
    """An argparse type: a writable picture file whose suffix matplotlib writes (.png ...)."""
    if pathlib.Path(text).suffix.lower() not in IMAGE_SUFFIXES:
        raise argparse.ArgumentTypeError(
            f"must end in an image suffix ({', '.join(IMAGE_SUFFIXES[:4])}, ...), got {_show(text)}")
    return output_file(text)


# ------------------------------------------------------------------ checked CSV reading ------

def read_csv(path, columns=(), numeric=None, what="CSV file"):
    """Rows of a CSV file with a header line, as a list of {column: text} dicts.

    Raises ``ValueError`` naming the file (and line) if the file is empty, its header lacks one
    of ``columns``, a row has more or fewer fields than the header (a truncated or garbled
    file), a value of a ``numeric`` column (default ``columns``; ``"all"`` for every column)
    is not a number, or no row follows the header. Blank lines are skipped.
    """
    with open(path, newline="") as fh:
        try:
            reader = csv.reader(fh)
            header = next(reader, None)
            if header is None:
                raise ValueError(f"{path}: empty file, not a {what}")
            header = [h.strip() for h in header]
            missing = [c for c in columns if c not in header]
            if missing:
                shown = ", ".join(header[:8]) + (", ..." if len(header) > 8 else "")
                raise ValueError(f"{path}: not a {what}: its header line ({shown}) lacks the "
                                 f"column{'s' if len(missing) > 1 else ''} "
                                 f"{', '.join(map(repr, missing))}")
            check = header if numeric == "all" else list(columns if numeric is None else numeric)
            index = [(c, header.index(c)) for c in check]
            rows = []
            for fields in reader:
                if not fields or all(not f.strip() for f in fields):
                    continue
                if len(fields) != len(header):
                    raise ValueError(f"{path}, line {reader.line_num}: {len(fields)} fields, the "
                                     f"header has {len(header)} (a truncated or garbled file?)")
                for c, k in index:
                    try:
                        float(fields[k])
                    except ValueError:
                        raise ValueError(f"{path}, line {reader.line_num}: column {c!r} is "
                                         f"{fields[k]!r}, not a number") from None
                rows.append(dict(zip(header, fields)))
        except csv.Error as err:
            raise ValueError(f"{path}, line {reader.line_num}: garbled CSV ({err})") from None
        except UnicodeDecodeError:
            raise ValueError(f"{path}: not a text file (garbled or binary), not a {what}") from None
    if not rows:
        raise ValueError(f"{path}: no data rows after the header line")
    return rows
