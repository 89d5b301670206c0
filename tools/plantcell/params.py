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
    """
    path = pathlib.Path(name)
    if not path.exists():
        path = potentials_dir() / f"{name}.plantcell"
    text = path.read_text().splitlines()
    m = re.search(r"UNITS:\s*(\S+)", text[0]) if text else None
    if not text or not text[0].startswith("# DATE:") or not m:
        raise ValueError(f"{path}: first line must be '# DATE: ... UNITS: ...'")
    values = {}
    for line in text[1:]:
        hit = _LINE.match(line)
        if hit:
            values[hit.group(1)] = float(hit.group(2))
    return values, m.group(1)
