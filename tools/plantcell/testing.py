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
state                 positions, forces and energy of an instance as a :class:`State`
central_difference    -dU/dx by central differences for every atom and direction
run_both_newton       the same scene with ``newton on`` and ``newton off``
restart_roundtrip     run, write_restart, continue vs. read_restart and continue
data_roundtrip        write_data, read_data into a fresh instance, compare forces/energy
si_and_micro          the same scene in ``units si`` and ``units micro``, both in SI
one_and_two_ranks     a deck under ``mpirun -np 1`` and ``-np 2``, decomposition checked
assert_same_state     two :class:`State` agree within a :class:`Tol`
run_deck_mpi          run a deck with ``mpirun -np N lmp`` and read back its final dump
assert_fails          a command sequence raises a LAMMPS error whose text contains a message
source_root           the PLANTCELL source tree (examples/, potentials/)

The standard checks every force style passes (central differences, third law, newton on/off,
restart, data file, si vs micro, 1 vs 2 ranks) are built from these in
tests/python/test_style_checks.py, one table row per style scene.
"""

import concurrent.futures
import os
import pathlib
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from typing import NamedTuple, Optional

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


class State(NamedTuple):
    """Positions and forces (sorted by atom ID, (N, 3)) and the total potential energy
    (None where a dump gives no energy)."""

    x: np.ndarray
    f: np.ndarray
    e: Optional[float]


def state(lmp):
    """The :class:`State` of an instance after ``run 0``."""
    f, e = forces_energy(lmp)
    return State(positions(lmp), f, e)


@dataclass(frozen=True)
class Tol:
    """How far two states may differ: positions by ``x`` times the largest |x|, forces by ``f``
    times the largest |f| (0: equal to the bit), energies by ``e`` relative; None: not compared
    (forces of a scene at rest are round-off, a dump holds no energy)."""

    x: float = 0.0
    f: Optional[float] = 0.0
    e: Optional[float] = 0.0


def assert_same_state(got, ref, tol):
    """``got`` agrees with ``ref`` (two :class:`State`) within ``tol`` (a :class:`Tol`)."""
    np.testing.assert_allclose(got.x, ref.x, rtol=0, atol=tol.x * np.abs(ref.x).max(),
                               err_msg="positions")
    if tol.f is not None:
        np.testing.assert_allclose(got.f, ref.f, rtol=0, atol=tol.f * np.abs(ref.f).max(),
                                   err_msg="forces")
    if tol.e is not None:
        np.testing.assert_allclose(got.e, ref.e, rtol=tol.e, atol=0, err_msg="energy")


# fix plantcell/fluid's global vector, in the order of doc/fix_plantcell_fluid.rst
FLUID_VECTOR = ("deviation", "leaks", "pressure", "mass")


def fluid_value(lmp, name, fix_id="fluid"):
    """One entry of fix plantcell/fluid's global vector by name: deviation (the largest
    |rho/rho0 - 1|), leaks (fluid particles outside their wall), pressure (mean fluid pressure,
    Pa), mass (fluid mass)."""
    return lmp.extract_fix(fix_id, 0, 1, FLUID_VECTOR.index(name))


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


def _setup(setup):
    """A set-up function of an instance, or LAMMPS input text made into one."""
    if isinstance(setup, str):
        return lambda lmp: run_commands(lmp, setup)
    return setup


def run_both_newton(setup, steps=0):
    """Run ``setup`` (a function of a LAMMPS instance, or input text) with newton on and off.

    Returns two :class:`State` (newton on, newton off), after ``steps`` steps.
    """
    setup = _setup(setup)
    out = []
    for newton in ("on", "off"):
        lmp = new_lammps()
        try:
            lmp.command(f"newton {newton}")
            setup(lmp)
            if steps:
                lmp.command(f"run {steps} post no")
            out.append(state(lmp))
        finally:
            lmp.close()
    return out


def restart_roundtrip(setup, tmp_path, steps=10, after_read=""):
    """Compare a continued run with one restarted from a restart file.

    Parameters
    ----------
    setup : callable or str
        Builds the scene in a fresh instance (including fixes and timestep), or its input text.
    tmp_path : pathlib.Path
        Folder for the restart file.
    steps : int
        Steps before the restart and again after it.
    after_read : str
        Commands re-issued after ``read_restart`` (fixes, timestep: restart files hold no fixes).

    Returns
    -------
    (reference, restarted) : two :class:`State`
    """
    setup = _setup(setup)
    restart = str(tmp_path / "roundtrip.restart")
    lmp = new_lammps()
    try:
        setup(lmp)
        lmp.command(f"run {steps} post no")
        lmp.command(f"write_restart {restart}")
        lmp.command(f"run {steps} post no")
        ref = state(lmp)
    finally:
        lmp.close()
    lmp = new_lammps()
    try:
        lmp.command(f"read_restart {restart}")
        run_commands(lmp, after_read)
        lmp.command(f"run {steps} post no")
        got = state(lmp)
    finally:
        lmp.close()
    return ref, got


def data_roundtrip(setup, tmp_path, before_read, after_read="", read_args="", write_args=""):
    """write_data from one instance, read_data into another; return both :class:`State`.

    ``setup`` is a function of an instance or input text; ``before_read`` holds the commands a
    data file needs first (units, atom_style, styles); ``read_args`` extra read_data keywords
    (e.g. ``fix ID NULL Section``), ``write_args`` extra write_data keywords (``pair ij``).
    The data file is ``tmp_path / "roundtrip.data"``.
    """
    setup = _setup(setup)
    data = str(tmp_path / "roundtrip.data")
    lmp = new_lammps()
    try:
        setup(lmp)
        ref = state(lmp)
        lmp.command(f"write_data {data} {write_args}")
    finally:
        lmp.close()
    lmp = new_lammps()
    try:
        run_commands(lmp, before_read)
        lmp.command(f"read_data {data} {read_args}")
        run_commands(lmp, after_read)
        got = state(lmp)
    finally:
        lmp.close()
    return ref, got


def si_and_micro(scene, steps=0):
    """The same scene in ``units si`` and ``units micro``; both states converted to SI.

    ``scene(u)`` returns the input text in units ``u`` (a :class:`plantcell.scenes.wall.Units`);
    each instance runs ``steps`` steps before the state is taken. Returns (si, micro).
    """
    from .scenes.wall import SI, MICRO
    out = []
    for u in (SI, MICRO):
        lmp = new_lammps()
        try:
            run_commands(lmp, scene(u))
            if steps:
                lmp.command(f"run {steps} post no")
            s = state(lmp)
            out.append(State(s.x * u.length, s.f * u.force, s.e * u.energy))
        finally:
            lmp.close()
    return tuple(out)


def one_and_two_ranks(deck_text, workdir, steps):
    """Run a deck for ``steps`` steps under ``mpirun -np 1`` and ``-np 2`` (the second really
    decomposed over two ranks); return both final states (positions, forces; no energy)."""
    deck = deck_text + f"""
run {steps}
write_dump all custom final.dump id x y z fx fy fz modify sort id format float %.17g
"""
    out = []
    for n in (1, 2):
        _, data = run_deck_mpi(deck, pathlib.Path(workdir) / f"np{n}", n)
        out.append(State(data[:, :3], data[:, 3:], None))
    assert_decomposed(pathlib.Path(workdir) / "np2")
    return tuple(out)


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


def shared_deck(after="", **variables):
    """The shared drying deck (``examples/common/drying.in``) as a deck's text: the keyword
    arguments first, each as ``variable NAME index VALUE`` (floats with all their digits, a
    value with blanks in double quotes), then the deck, then the commands ``after``."""
    def word(value):
        text = repr(float(value)) if isinstance(value, float) else str(value)
        return f'"{text}"' if any(c.isspace() for c in text) else text
    head = "".join(f"variable {name} index {word(value)}\n" for name, value in variables.items())
    return head + (source_root() / "examples" / "common" / "drying.in").read_text() + after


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


# ------------------------------------------------------------------ the Python tools' CLIs ----

def run_tool(tool, args, cwd, timeout=120):
    """``python3 -m plantcell.<tool> args`` in ``cwd``, output captured."""
    return subprocess.run([sys.executable, "-m", f"plantcell.{tool}", *args], capture_output=True,
                          text=True, cwd=cwd, env=dict(os.environ), timeout=timeout)


def run_tools(calls, cwd):
    """[(tool, args)] run two or more at a time (each a subprocess); the results in order."""
    with concurrent.futures.ThreadPoolExecutor(max(2, os.cpu_count() or 2)) as pool:
        return list(pool.map(lambda c: run_tool(c[0], c[1], cwd), calls))


def assert_one_line_failure(proc, tool, argument, value, never=None):
    """A refused command line: exit status 2, no traceback, one line on stderr that starts
    with ``plantcell.<tool>: <argument>: `` and names ``value``; ``never`` (a file it was to
    write) not written."""
    err = proc.stderr
    assert proc.returncode == 2, (proc.returncode, err)
    assert "Traceback" not in err
    assert err.count("\n") == 1 and err.endswith("\n"), err
    assert err.startswith(f"plantcell.{tool}: {argument}: "), err
    assert value in err, err
    if never is not None:
        assert not pathlib.Path(never).exists()       # refused before any work
