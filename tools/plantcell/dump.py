"""LAMMPS text dumps (``dump custom``, ``write_dump``): frames as named columns.

The reader checks what it reads: a file without a frame, a frame cut short (in its header or
its atom rows) and a garbled line raise ``ValueError`` naming the file, the line and the frame,
e.g. ``t.dump: frame at timestep 400 (line 1201) ends after 12 of 96 atoms``.
"""

import numpy as np

# one-value items LAMMPS may write before a frame's TIMESTEP (dump_modify units/time yes)
_PREAMBLE = ("ITEM: UNITS", "ITEM: TIME")


def _quote(line, width=40):
    line = line.rstrip("\n")
    return ascii(line if len(line) <= width else line[:width] + "...")


def frames(path, columns=()):
    """Yield (timestep, {column: array}) for each frame of a LAMMPS custom text dump.

    ``columns``: names every frame must have (else ``ValueError``). Raises ``ValueError`` if
    the file holds no frame or is truncated or garbled (see the module docstring).
    """
    found = 0
    with open(path, errors="replace") as fh:
        num = 0

        def read(step, what):
            nonlocal num
            line = fh.readline()
            if not line:
                where = f"frame at timestep {step}" if step is not None else "frame"
                raise ValueError(f"{path}: {where} (line {start}) ends in its header, before {what} "
                                 f"(the file ends at line {num})")
            num += 1
            return line

        def expect(step, item, shown=None):
            """The next header line, which must start with `item`; returns it."""
            line = read(step, f"'{item}'")
            if not line.startswith(item):
                raise ValueError(f"{path}, line {num}: frame at timestep {step}: expected "
                                 f"'{shown or item}', got {_quote(line)}")
            return line

        while True:
            line = fh.readline()
            if not line:
                break
            num += 1
            text = line.strip()
            if not text:
                continue
            if text in _PREAMBLE:
                fh.readline()
                num += 1
                continue
            if any(ch == "\ufffd" or (ch < " " and ch != "\t") for ch in text):
                raise ValueError(f"{path}, line {num}: not text (a binary or garbled file, not a "
                                 "LAMMPS text dump)")
            if text != "ITEM: TIMESTEP":
                raise ValueError(f"{path}, line {num}: expected 'ITEM: TIMESTEP', got {_quote(line)}"
                                 + ("" if found else " (not a LAMMPS text dump?)"))
            start = num
            value = read(None, "the timestep")
            try:
                step = int(value)
            except ValueError:
                raise ValueError(f"{path}, line {num}: the timestep must be a whole number, got "
                                 f"{_quote(value)}") from None
            expect(step, "ITEM: NUMBER OF ATOMS")
            value = read(step, "the number of atoms")
            try:
                n = int(value)
                if n < 0:
                    raise ValueError
            except ValueError:
                raise ValueError(f"{path}, line {num}: frame at timestep {step}: the number of atoms "
                                 f"must be a whole number >= 0, got {_quote(value)}") from None
            expect(step, "ITEM: BOX BOUNDS")
            for _ in range(3):
                read(step, "the end of the box bounds")
            item = expect(step, "ITEM: ATOMS", "ITEM: ATOMS ...")
            cols = item.split()[2:]
            if not cols:
                raise ValueError(f"{path}, line {num}: frame at timestep {step}: 'ITEM: ATOMS' "
                                 f"names no columns")
            missing = [c for c in columns if c not in cols]
            if missing:
                raise ValueError(f"{path}, line {num}: frame at timestep {step} has no column "
                                 f"{', '.join(map(repr, missing))} (its columns: {' '.join(cols)})")
            first = num + 1
            rows = []
            for k in range(n):
                row = fh.readline()
                if not row or row.startswith("ITEM:"):
                    where = (f"the file ends at line {num}" if not row
                             else f"line {num + 1} starts a new item")
                    raise ValueError(f"{path}: frame at timestep {step} (line {start}) ends after "
                                     f"{k} of {n} atoms ({where})")
                num += 1
                rows.append(row.split())
            try:
                data = np.array(rows, dtype=float).reshape(n, len(cols))
            except ValueError:
                for k, row in enumerate(rows):
                    if len(row) != len(cols):
                        raise ValueError(
                            f"{path}, line {first + k}: frame at timestep {step}: an atom row of "
                            f"{len(row)} values, 'ITEM: ATOMS' names {len(cols)} columns") from None
                    for v in row:
                        try:
                            float(v)
                        except ValueError:
                            raise ValueError(
                                f"{path}, line {first + k}: frame at timestep {step}: {ascii(v)} is not "
                                f"a number") from None
                raise
            found += 1
            yield step, {c: data[:, k] for k, c in enumerate(cols)}
    if not found:
        raise ValueError(f"{path}: no frame (an empty file, or not a LAMMPS text dump: no "
                         f"'ITEM: TIMESTEP' line)")


def last_frame(path):
    """The last frame as an array, rows sorted by the first column (the atom ID), columns in
    the dump's order. Raises ``ValueError`` for a file without a frame or a truncated one."""
    cols = None
    for _, cols in frames(path):
        pass
    a = np.column_stack(list(cols.values()))
    return a[np.argsort(a[:, 0], kind="stable")]
