"""Running the cases of a sweep: one ``lmp`` (or ``mpirun ... lmp``) process per case.

Each case runs in ``cases/<case_id>/`` beside the results file, with the deck copied there
(includes resolved, see :func:`plantcell.sweep.spec.resolve_includes`), ``-log log.lammps``
and its screen output in ``screen.txt``. The runner is one process that starts the cases,
polls them and writes the results file; the cases die with it (``PR_SET_PDEATHSIG``), and the
cases it was running when killed are run again by the next ``run``.
"""

import csv
import ctypes
import datetime
import fcntl
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

from .spec import UsageError
from .store import STATE_KEYS, ResultsDB, number

LOOP = re.compile(r"Loop time of \S+ on (\d+) procs for (\d+) steps with (\d+) atoms")
ERROR = re.compile(r"^ERROR(?: on proc \d+)?: (.*?)(?: \(src/[^)]*\))?\s*$", re.M)
LAST_COMMAND = re.compile(r"Last command: (.*)")
STEP_IN_MESSAGE = re.compile(r"\bstep (\d+)", re.I)
MULTI_STEP = re.compile(r"-+ Step\s+(\d+)")


def parse_output(text):
    """What a LAMMPS screen output or log says about a run.

    Returns
    -------
    dict
        ``error``: the first ERROR message (with the last command), or None; ``step``: the
        step the message names, else the last thermo step, else None; ``particle_steps``: the
        sum of steps x atoms over the "Loop time of ... for N steps with M atoms" lines.
    """
    steps, columns = [], 0                  # columns of the thermo header above, 0: none
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            columns = len(words)
        elif line.startswith("Loop time"):
            columns = 0
        elif columns and len(words) == columns and words[0].isdigit():   # not cut short
            steps.append(int(words[0]))
        elif m := MULTI_STEP.match(line):                       # thermo_style multi
            steps.append(int(m.group(1)))
    m = ERROR.search(text)
    error = m.group(1) if m else None
    last = LAST_COMMAND.match(text, m.end() + 1) if m else None
    if last and last.group(1).strip() != "(unknown)":
        error += f" [last command: {last.group(1).strip()}]"
    named = STEP_IN_MESSAGE.search(error) if error else None
    step = int(named.group(1)) if named else (steps[-1] if steps else None)
    work = sum(int(n) * int(a) for _, n, a in LOOP.findall(text))
    return {"error": error, "step": step, "particle_steps": work}


def read_results(path):
    """Rows of a results CSV (header line first; lines starting with # skipped) as dicts."""
    with open(path, newline="") as fh:
        lines = [line for line in fh if not line.startswith("#")]
    return [{k: number(v) for k, v in row.items() if k is not None} for row in csv.DictReader(lines)]


_PRCTL = ctypes.CDLL(None).prctl                     # loaded before any fork


def _die_with(runner):
    """A ``preexec_fn``: SIGTERM the child when the runner (PID ``runner``) dies, even by SIGKILL.

    A runner killed between the fork and the ``prctl`` has already handed the child to init,
    which never dies: the child sees that its parent is no longer ``runner`` and exits.
    """
    def arm():
        _PRCTL(1, signal.SIGTERM)                       # 1 = PR_SET_PDEATHSIG
        if os.getppid() != runner:
            os._exit(1)
    return arm


def _session(sid):
    """PIDs of the processes of session ``sid`` (mpirun and its ranks)."""
    pids = []
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if int(fields[3]) == sid:                       # state ppid pgrp session ...
            pids.append(int(stat.parent.name))
    return pids


def _now():
    return datetime.datetime.now().isoformat(timespec="seconds")


class Job:
    """A running case: starts its process in a fresh ``directory``.

    Parameters
    ----------
    sweep : Sweep
    case : Case
    directory : pathlib.Path
        Emptied first.
    lmp : str
        The LAMMPS executable.
    lock : file
        The runner's lock (:func:`_lock`), inherited by the case's process.
    """

    def __init__(self, sweep, case, directory, lmp, lock):
        self.case, self.directory, self.timed_out = case, directory, False
        shutil.rmtree(directory, ignore_errors=True)
        directory.mkdir(parents=True)
        deck = directory / sweep.deck.name
        deck.write_text(sweep.deck_text)
        cmd = [lmp, "-in", str(deck), "-log", "log.lammps", "-nocite",
               "-var", "deckdir", str(sweep.deck.parent)]
        for name, value in case.variables.items():
            cmd += ["-var", name, value]
        if shutil.which("stdbuf"):          # line-buffered: an aborting run keeps its ERROR line
            cmd = ["stdbuf", "-oL"] + cmd
        if case.ranks > 1:
            cmd = list(sweep.mpirun) + ["-np", str(case.ranks)] + cmd
        env = dict(os.environ)
        env.setdefault("OMP_NUM_THREADS", "1")
        self.start = time.monotonic()
        with open(directory / "screen.txt", "w") as out:
            self.proc = subprocess.Popen(cmd, cwd=directory, env=env, stdin=subprocess.DEVNULL,
                                         stdout=out, stderr=subprocess.STDOUT,
                                         start_new_session=True, pass_fds=(lock.fileno(),),
                                         preexec_fn=_die_with(os.getpid()))

    def kill(self):
        """Stop the case: SIGTERM (mpirun passes it to its ranks), then SIGKILL what is left."""
        try:
            os.kill(self.proc.pid, signal.SIGTERM)
            self.proc.wait(5)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            pass
        for pid in _session(self.proc.pid):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self.proc.wait()

    def outcome(self, results, timeout):
        """DB fields and results rows of the finished case.

        Parameters
        ----------
        results : str or None
            The sweep's results file pattern.
        timeout : float or None
            The timeout in force (for the message).
        """
        wall = time.monotonic() - self.start
        screen = (self.directory / "screen.txt").read_text(errors="replace")
        info = parse_output(screen)
        log = self.directory / "log.lammps"
        if not info["particle_steps"] and not info["error"] and log.is_file():
            info = parse_output(log.read_text(errors="replace"))
        rc = self.proc.returncode
        fields = {"outcome": "stopped", "cause": None, "message": None, "stop_step": info["step"],
                  "exit_status": rc, "wall_s": wall, "core_s": wall * self.case.ranks,
                  "particle_steps": info["particle_steps"] or None, "finished": _now()}
        path = self.directory / results.format(**self.case.variables) if results else None
        rows, problem = [], None
        if path is not None and not path.is_file():
            problem = f"the deck wrote no results file {path.name}"
        elif path is not None:
            try:
                rows = read_results(path)
            except (OSError, UnicodeDecodeError, csv.Error) as err:
                problem = f"cannot read the results file {path.name}: {err}"
            if rows and set(STATE_KEYS) & set(rows[0]):
                problem = f"{path.name} has a column {' or '.join(STATE_KEYS)}, a name the results file needs"
            rows = [] if problem else rows
        if self.timed_out:
            fields.update(cause="timeout", message=f"timeout after {timeout:g} s")
        elif info["error"]:
            fields.update(cause="error", message=info["error"])
        elif rc != 0:
            said = [ln.strip() for ln in screen.splitlines() if ln.strip() and not ln.startswith("---")]
            how = f"killed by signal {-rc}" if rc < 0 else f"exit status {rc}"
            fields.update(cause="exit", message=how + (f": {said[-1]}" if said else ""))
        elif problem:
            fields.update(cause="results", message=problem)
        else:
            fields.update(outcome="completed", stop_step=None)
        return fields, rows


class Progress:
    """A status line on ``stream``: rewritten in place on a terminal, else a line per change."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.stream, self.tty = total, stream, stream.isatty()
        self.last, self.shown = None, 0.0

    def show(self, completed, stopped, running, queued, eta, final=False):
        """Write the line (on a terminal at most twice a second; else when a count changed)."""
        counts, now = (completed, stopped, running, queued), time.monotonic()
        if not final and (now - self.shown < 0.5 if self.tty else counts == self.last):
            return
        eta_text = "?" if eta is None else str(datetime.timedelta(seconds=round(eta)))
        line = (f"sweep: {completed + stopped}/{self.total} done ({stopped} stopped), "
                f"{running} running, {queued} queued, ETA {eta_text}")
        self.stream.write(f"\r{line}\x1b[K" + "\n" * final if self.tty else line + "\n")
        self.stream.flush()
        self.last, self.shown = counts, now


def _lock(lock, db_path, stream, wait=60.0):
    """Lock the case directories (file ``cases/.lock``), waiting up to ``wait`` seconds.

    The cases' processes inherit the lock, so the last cases of a killed runner (an mpirun
    needs a second or two to stop its ranks) hold it until they are gone.
    """
    give_up, told = time.monotonic() + wait, False
    while True:
        try:
            return fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if time.monotonic() > give_up:
                raise UsageError(f"--db {db_path}: another sweep runner is using {lock.name}") from None
            if not told:
                print(f"sweep: waiting for {lock.name} (held by another runner, or by the last "
                      "cases of a killed one)", file=stream)
                told = True
            time.sleep(0.5)


def run_sweep(sweep, db_path, workers=1, timeout=None, retry=False, lmp="lmp", stream=sys.stderr):
    """Run the cases of ``sweep`` that the results file does not hold yet.

    Parameters
    ----------
    sweep : Sweep
    db_path : str or pathlib.Path
        The SQLite file (created if missing); the cases run in ``cases/<case_id>/`` beside it.
    workers : int
        Cases at once; a case of R ranks takes R cores.
    timeout : float, optional
        Seconds after which a case is stopped (default: the sweep file's, else none).
    retry : bool
        Also run again the cases recorded as stopped (completed ones are always reused).
    lmp : str
        The LAMMPS executable.
    stream : file
        Where the progress line goes.

    Returns
    -------
    dict
        ``run``, ``reused``, and of the cases run now ``completed`` and ``stopped``.
    """
    timeout = timeout or sweep.timeout
    db = ResultsDB(db_path)
    db_path = pathlib.Path(db_path).resolve()
    cases_dir = db_path.parent / "cases"
    try:
        cases_dir.mkdir(parents=True, exist_ok=True)
        lock = open(cases_dir / ".lock", "w")
    except OSError as err:
        db.close()
        raise UsageError(f"--db {db_path}: cannot make {cases_dir}: {err.strerror}") from None
    running = []
    try:
        _lock(lock, db_path, stream)
        done = ("completed",) if retry else ("completed", "stopped")
        old = {c.case_id: r for c in sweep.cases if (r := db.get(c.case_id)) and r["outcome"] in done}
        queue = [c for c in sweep.cases if c.case_id not in old]
        counts = {"run": len(queue), "reused": len(old), "completed": 0, "stopped": 0}
        before = {o: sum(r["outcome"] == o for r in old.values()) for o in ("completed", "stopped")}
        walls = [r["wall_s"] for r in old.values() if r["wall_s"] is not None]
        new_walls, progress = [], Progress(len(sweep.cases), stream)
        while queue or running:
            for job in list(running):
                if job.proc.poll() is None and timeout and time.monotonic() - job.start > timeout:
                    job.timed_out = True
                    job.kill()
                if job.proc.poll() is not None:
                    fields, rows = job.outcome(sweep.results, timeout)
                    db.set_states(job.case.case_id, rows)
                    db.update(job.case.case_id, **fields)
                    counts[fields["outcome"]] += 1
                    new_walls.append(fields["wall_s"])
                    running.remove(job)
            while queue and len(running) < workers:
                case = queue.pop(0)
                row = db.get(case.case_id)
                db.update(case.case_id, deck=str(sweep.deck), deck_sha256=case.deck_sha256,
                          ranks=case.ranks, variables=json.dumps(case.variables),
                          directory=str(cases_dir / case.case_id), outcome="running", cause=None,
                          message=None, stop_step=None, exit_status=None, wall_s=None,
                          core_s=None, particle_steps=None, started=_now(), finished=None,
                          attempts=(row["attempts"] or 0) + 1 if row else 1,
                          **{f"v_{k}": v for k, v in case.values.items()})
                try:
                    running.append(Job(sweep, case, cases_dir / case.case_id, lmp, lock))
                except OSError as err:          # e.g. mpirun or stdbuf gone
                    db.update(case.case_id, outcome="stopped", cause="exit", finished=_now(),
                              message=f"cannot start the case: {err}")
                    counts["stopped"] += 1
            sample = new_walls or walls
            eta = None
            if sample:
                mean = sum(sample) / len(sample)
                left = len(queue) * mean + sum(max(mean - (time.monotonic() - j.start), 0.0)
                                               for j in running)
                eta = left / workers
            progress.show(before["completed"] + counts["completed"],
                          before["stopped"] + counts["stopped"], len(running), len(queue), eta,
                          final=not (queue or running))
            time.sleep(0.05 if running else 0)
    finally:
        for job in running:         # interrupted: these stay 'running' and run again next time
            job.kill()
        db.close()
        lock.close()
    return counts
