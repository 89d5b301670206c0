"""Read a PLANTCELL parameter file (``potentials/*.plantcell``): LAMMPS ``variable NAME equal
VALUE`` lines with a ``# DATE: ... UNITS: ...`` first line."""

import os
import pathlib
import re

_LINE = re.compile(r"^\s*variable\s+(\S+)\s+equal\s+(\S+)")


def potentials_dir():
    """The folder named by ``LAMMPS_POTENTIALS``, else the repository's ``potentials/``."""
    env = os.environ.get("LAMMPS_POTENTIALS")
    if env:
        return pathlib.Path(env)
    return pathlib.Path(__file__).resolve().parents[2] / "potentials"


def read(name="apple"):
    """Return ``(values, units)``: a dict of the file's variables (floats) and its unit system.

    Parameters
    ----------
    name : str or path
        A file path, or the stem of a file in :func:`potentials_dir` (``"apple"``).

    Raises ``FileNotFoundError`` naming the places looked in, ``ValueError`` naming the file
    and line for a file without the first line, a value that is not a number or no variable.
    """
    path = pathlib.Path(name)
    if not path.is_file():
        path = potentials_dir() / f"{name}.plantcell"
        if not path.is_file():
            raise FileNotFoundError(f"no parameter file {str(name)!r}: neither {name} nor {path} "
                                    "is a file")
    try:
        text = path.read_text().splitlines()
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file") from None
    m = re.search(r"UNITS:\s*(\S+)", text[0]) if text else None
    if not text or not text[0].startswith("# DATE:") or not m:
        raise ValueError(f"{path}: first line must be '# DATE: ... UNITS: ...'")
    values = {}
    for num, line in enumerate(text[1:], start=2):
        hit = _LINE.match(line)
        if hit:
            try:
                values[hit.group(1)] = float(hit.group(2))
            except ValueError:
                raise ValueError(f"{path}, line {num}: variable {hit.group(1)} is "
                                 f"{hit.group(2)!r}, not a number") from None
    if not values:
        raise ValueError(f"{path}: no 'variable NAME equal VALUE' line")
    return values, m.group(1)
