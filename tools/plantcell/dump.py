"""LAMMPS text dumps (``dump custom``, ``write_dump``): frames as named columns."""

import numpy as np


def frames(path):
    """Yield (timestep, {column: array}) for each frame of a LAMMPS custom text dump."""
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(next(lines))
            next(lines)
            n = int(next(lines))
            for _ in range(4):    # ITEM: BOX BOUNDS and its three lines
                next(lines)
            cols = next(lines).split()[2:]
            data = np.array([next(lines).split() for _ in range(n)], dtype=float).reshape(n, len(cols))
            yield step, {c: data[:, k] for k, c in enumerate(cols)}


def last_frame(path):
    """The last frame as an array, rows sorted by the first column (the atom ID), columns in
    the dump's order."""
    cols = None
    for _, cols in frames(path):
        pass
    a = np.column_stack(list(cols.values()))
    return a[np.argsort(a[:, 0], kind="stable")]
