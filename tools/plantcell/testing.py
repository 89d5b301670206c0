"""Helpers shared by every PLANTCELL style test and by the benchmarks (``plantcell.testing``).

Each helper runs LAMMPS for real (in-process through the ``lammps`` module, or as ``lmp`` under
``mpirun``) and returns numbers to compare; none of them only checks that something ran.
``import lammps`` happens on first use, so this module imports without LAMMPS; the helpers
need ``build/env.sh`` sourced (``lammps`` importable, ``lmp`` on ``PATH``).

    from plantcell import testing as pt

Helpers
-------
new_lammps            a quiet LAMMPS instance (close it, or use the ``lmp`` fixture)
forces_energy         forces sorted by atom ID and the total potential energy
central_difference    -dU/dx by central differences for every atom and direction
run_both_newton       the same scene with ``newton on`` and ``newton off``
restart_roundtrip     run, write_restart, continue vs. read_restart and continue
data_roundtrip        write_data, read_data into a fresh instance, compare forces/energy
run_deck_mpi          run a deck with ``mpirun -np N lmp`` and read back its final dump
assert_fails          a command sequence raises a LAMMPS error whose text contains a message
source_root           the PLANTCELL source tree (examples/, potentials/)
"""

import os
import pathlib
import re
import shutil
import subprocess

import numpy as np

from .dump import last_frame

QUIET = ["-log", "none", "-screen", "none", "-echo", "none", "-nocite"]


def source_root():
    """The PLANTCELL source tree (``examples/``, ``potentials/``): the tree this package lies in
    (``tools/plantcell``, also after ``pip install -e tools``), else ``$PLANTCELL_ROOT``
    (``build/env.sh`` sets it; for a copy of the package installed elsewhere)."""
    here = pathlib.Path(__file__).resolve().parents[2]
    if (here / "examples" / "common" / "drying.in").is_file() or "PLANTCELL_ROOT" not in os.environ:
        return here
    return pathlib.Path(os.environ["PLANTCELL_ROOT"])


def new_lammps(extra_args=None):
    """Return a quiet in-process LAMMPS instance.

    Parameters
    ----------
    extra_args : list of str, optional
        Further command-line arguments, e.g. ``["-var", "x", "1"]``.
    """
    try:
        import lammps
    except ImportError as err:
        raise ImportError(f"{err}: the LAMMPS Python module is not importable; "
                          "source build/env.sh") from err
    return lammps.lammps(cmdargs=QUIET + list(extra_args or []))


def run_commands(lmp, text):
    """Run a block of LAMMPS input (one command per line)."""
    lmp.commands_string(text)


def _by_tag(lmp, name):
    tag = np.array(lmp.numpy.extract_atom("id"), dtype=np.int64).copy()
    nlocal = lmp.extract_global("nlocal")
    arr = np.array(lmp.numpy.extract_atom(name)[:nlocal], dtype=float).copy()
    order = np.argsort(tag[:nlocal])
    return tag[:nlocal][order], arr[order]


def forces_energy(lmp):
    """Evaluate forces with ``run 0`` and return ``(forces[N,3], pe)``.

    Forces are sorted by atom ID; pe is the total (not normalized) potential energy in the
    scene's energy unit, from the thermo_pe compute that every run evaluates at step 0.
    """
    lmp.command("run 0 post no")
    _, f = _by_tag(lmp, "f")
    return f, float(lmp.extract_compute("thermo_pe", 0, 0))


def local_sum(lmp, compute_id, column):
    """Sum of one column of a local compute (with two or more values) over all entries.

    Reads the values through the library (not ``compute reduce``, whose syntax for local
    inputs differs between LAMMPS versions). Single rank only.
    """
    return float(np.sum(lmp.numpy.extract_compute(compute_id, 2, 2)[:, column]))


def positions(lmp):
    """Positions sorted by atom ID, shape (N, 3)."""
    return _by_tag(lmp, "x")[1]


def central_difference(lmp, delta, dims=(0, 1, 2)):
    """Return ``-dU/dx`` for every atom by central differences of the total energy.

    Parameters
    ----------
    lmp : lammps.lammps
        A set-up scene (single rank); positions are restored afterwards.
    delta : float
        Displacement in the scene's distance unit.
    dims : tuple of int
        Directions to check (a 2-d scene uses (0, 1)).
    """
    forces_energy(lmp)
    nlocal = lmp.extract_global("nlocal")
    tags = np.sort(np.array(lmp.numpy.extract_atom("id"), dtype=np.int64)[:nlocal])
    fd = np.zeros((nlocal, 3))

    def set_coord(tag, d, value):
        # set x_d of atom `tag` (None: shift by +delta), return the old value; look the atom up again: a run may sort atoms or wrap them into the box
        ids = np.array(lmp.numpy.extract_atom("id"), dtype=np.int64)[:nlocal]
        i = int(np.nonzero(ids == tag)[0][0])
        x = lmp.numpy.extract_atom("x")
        old = x[i, d]
        x[i, d] = old + delta if value is None else value
        return old

    for row, tag in enumerate(tags):
        for d in dims:
            x0 = set_coord(tag, d, None)
            _, ep = forces_energy(lmp)
            set_coord(tag, d, x0 - delta)
            _, em = forces_energy(lmp)
            set_coord(tag, d, x0)
            fd[row, d] = -(ep - em) / (2.0 * delta)
    forces_energy(lmp)
    return fd


def run_both_newton(setup, steps=0):
    """Run ``setup`` (a function of a LAMMPS instance) with newton on and off.

    Returns two ``(forces, pe, positions)`` tuples, after ``steps`` steps.
    """
    out = []
    for newton in ("on", "off"):
        lmp = new_lammps()
        try:
            lmp.command(f"newton {newton}")
            setup(lmp)
            if steps:
                lmp.command(f"run {steps} post no")
            f, e = forces_energy(lmp)
            out.append((f, e, positions(lmp)))
        finally:
            lmp.close()
    return out


def restart_roundtrip(setup, tmp_path, steps=10, after_read=""):
    """Compare a continued run with one restarted from a restart file.

    Parameters
    ----------
    setup : callable
        Builds the scene in a fresh instance (including fixes and timestep).
    tmp_path : pathlib.Path
        Folder for the restart file.
    steps : int
        Steps before the restart and again after it.
    after_read : str
        Commands re-issued after ``read_restart`` (fixes, timestep: restart files hold no fixes).

    Returns
    -------
    (reference, restarted) : tuple of (positions, forces, pe)
    """
    restart = str(tmp_path / "roundtrip.restart")
    lmp = new_lammps()
    try:
        setup(lmp)
        lmp.command(f"run {steps} post no")
        lmp.command(f"write_restart {restart}")
        lmp.command(f"run {steps} post no")
        f, e = forces_energy(lmp)
        ref = (positions(lmp), f, e)
    finally:
        lmp.close()
    lmp = new_lammps()
    try:
        lmp.command(f"read_restart {restart}")
        run_commands(lmp, after_read)
        lmp.command(f"run {steps} post no")
        f, e = forces_energy(lmp)
        got = (positions(lmp), f, e)
    finally:
        lmp.close()
    return ref, got


def data_roundtrip(setup, tmp_path, before_read, after_read="", read_args=""):
    """write_data from one instance, read_data into another; return both (forces, pe, x).

    ``before_read`` holds the commands a data file needs first (units, atom_style, styles);
    ``read_args`` extra read_data keywords (e.g. ``fix ID NULL Section``).
    """
    data = str(tmp_path / "roundtrip.data")
    lmp = new_lammps()
    try:
        setup(lmp)
        f, e = forces_energy(lmp)
        ref = (f, e, positions(lmp))
        lmp.command(f"write_data {data}")
    finally:
        lmp.close()
    lmp = new_lammps()
    try:
        run_commands(lmp, before_read)
        lmp.command(f"read_data {data} {read_args}")
        run_commands(lmp, after_read)
        f, e = forces_energy(lmp)
        got = (f, e, positions(lmp))
    finally:
        lmp.close()
    return ref, got


def lammps_version():
    """Version of the LAMMPS library in use as yyyymmdd (e.g. 20210929)."""
    lmp = new_lammps()
    try:
        return int(lmp.version())
    finally:
        lmp.close()


def lmp_executable():
    """Path of the PLANTCELL ``lmp`` (from PATH, as build/env.sh sets it)."""
    exe = shutil.which("lmp")
    if exe is None:
        raise RuntimeError("lmp is not on PATH: source build/env.sh")
    return exe


def run_deck_mpi(deck_text, workdir, nprocs, dump="final.dump"):
    """Run a deck with ``mpirun -np nprocs lmp`` in ``workdir`` and read its dump.

    The deck must write ``dump`` with columns ``id x y z fx fy fz`` (sorted, full precision).
    Returns ``(ids, data[N, 6])``; raises with LAMMPS' output if the run fails.
    """
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.deck").write_text(deck_text)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    # stdbuf: line-buffered output, so an error message is not lost when MPI aborts
    cmd = ["mpirun", "-np", str(nprocs), "stdbuf", "-oL", lmp_executable(), "-in", "in.deck",
           "-log", "log.lammps", "-nocite"]
    proc = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return read_dump(workdir / dump) if dump else None


def assert_decomposed(workdir, nprocs=2):
    """The run in ``workdir`` really used a ``nprocs``-rank domain decomposition."""
    log = (pathlib.Path(workdir) / "log.lammps").read_text()
    grids = {2: r"(2 by 1 by 1|1 by 2 by 1|1 by 1 by 2) MPI processor grid"}
    assert re.search(grids[nprocs], log), "the run was not decomposed over two ranks"


def assert_same_run(one, two, rtol_force=1e-9):
    """Final positions (columns 0-2) equal to round-off, forces (3-5) to ``rtol_force``."""
    np.testing.assert_allclose(two[:, :3], one[:, :3], rtol=0, atol=1e-12 * max(1e-300, np.abs(one[:, :3]).max()))
    np.testing.assert_allclose(two[:, 3:], one[:, 3:], rtol=rtol_force,
                               atol=1e-10 * np.abs(one[:, 3:]).max())


def read_dump(path):
    """Read the last frame of a text dump with columns ``id x y z fx fy fz``."""
    rows = last_frame(path)
    return rows[:, 0].astype(int), rows[:, 1:]


def assert_fails(commands, message, setup=""):
    """Assert that ``commands`` raise a LAMMPS error containing ``message``.

    The error must arrive as a Python exception with the process alive: the same instance
    then still runs a command. Returns the error text.
    """
    lmp = new_lammps()
    try:
        run_commands(lmp, setup)
        try:
            run_commands(lmp, commands)
        except Exception as err:  # LAMMPS raises a plain Exception with its message
            text = str(err)
        else:
            raise AssertionError(f"no LAMMPS error for:\n{commands}")
        assert message in text, f"expected {message!r} in LAMMPS error {text!r}"
        lmp.command("print 'still alive'")
        return text
    finally:
        lmp.close()
