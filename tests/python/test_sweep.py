"""plantcell.sweep: a grid of cases runs in parallel into one SQLite file, reruns reuse the
finished cases, failing cases are recorded with their cause, a killed runner resumes, reports
and bad input.

The decks are a few dozen LJ atoms with stock LAMMPS styles only, writing one CSV row per
"state" (after each of two runs) with ``print ... append``.
"""

import pathlib
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from plantcell import sweep
from plantcell import testing as pt

DECK = """\
# two "states" of a small LJ crystal; one CSV row each
variable name index lj
variable n index 2
variable temp index 1.5
variable steps index 200
variable style index lj/cut
variable halt_below index 0
variable zero index 0
units lj
atom_style atomic
lattice fcc 0.8442
region box block 0 ${n} 0 ${n} 0 ${n}
create_box 1 box
create_atoms 1 box
mass 1 1.0
velocity all create ${temp} 87287 loop geom
pair_style ${style} 2.5
pair_coeff 1 1 1.0 1.0 2.5
fix 1 all nve
variable t equal temp
fix h all halt 50 v_t < ${halt_below} error hard
variable q equal 1/(${zero}-1)
print "q = ${q}" screen no
thermo 50
variable st equal step
variable e equal pe
variable esd equal abs(pe)*0.01
print "state,step,pe,pe_sd" file ${name}.csv screen no
run ${steps}
print "1,${st},${e},${esd}" append ${name}.csv screen no
run ${steps}
print "2,${st},${e},${esd}" append ${name}.csv screen no
"""

GRID = """\
deck = "deck/in.lj"
results = "{name}.csv"
[fixed]
name = "tiny"
[grid]
n = [2, 3]
temp = [1.0, 1.5]
"""


def write_sweep(folder, text, deck=DECK):
    """A sweep file ``sweep.toml`` in ``folder`` with the deck in ``folder/deck/in.lj``."""
    (folder / "deck").mkdir(parents=True, exist_ok=True)
    (folder / "deck" / "in.lj").write_text(deck)
    (folder / "sweep.toml").write_text(text)
    return folder / "sweep.toml"


def run(path, workers=2, **kw):
    return sweep.run_sweep(sweep.load_sweep(path), path.with_suffix(".sqlite"), workers=workers,
                           lmp=pt.lmp_executable(), **kw)


def rows(db, query, *args):
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    try:
        return [dict(r) for r in con.execute(query, args)]
    finally:
        con.close()


def processes_in(folder):
    """The processes whose command line names ``folder`` (a case's lmp), each as
    "pid state ppid: command line" so that a failure says what was left."""
    found = []
    for cmdline in pathlib.Path("/proc").glob("[0-9]*/cmdline"):
        try:
            text = cmdline.read_text()
            if str(folder) in text:
                fields = (cmdline.parent / "stat").read_text().rsplit(")", 1)[1].split()
                found.append(f"{cmdline.parent.name} {fields[0]} {fields[1]}: "
                             + text.replace("\0", " ")[:300])
        except (OSError, IndexError):
            pass
    return found


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    """A 2x2 grid (n x temp) run once with 2 workers: (sweep file, DB, counts)."""
    path = write_sweep(tmp_path_factory.mktemp("grid"), GRID)
    counts = run(path)
    return path, path.with_suffix(".sqlite"), counts


def test_grid_completes_with_inputs_costs_and_states(grid):
    path, db, counts = grid
    assert counts == {"run": 4, "reused": 0, "completed": 4, "stopped": 0}
    cases = rows(db, "SELECT * FROM cases ORDER BY v_n, v_temp")
    assert [(c["v_n"], c["v_temp"], c["v_name"]) for c in cases] == [
        (2, 1.0, "tiny"), (2, 1.5, "tiny"), (3, 1.0, "tiny"), (3, 1.5, "tiny")]
    for c in cases:
        assert c["outcome"] == "completed" and c["message"] is None and c["attempts"] == 1
        atoms = 4 * c["v_n"] ** 3
        assert c["particle_steps"] == 2 * 200 * atoms          # two runs of 200 steps
        assert c["ranks"] == 1 and c["core_s"] == pytest.approx(c["wall_s"]) and c["wall_s"] > 0
        case_dir = pathlib.Path(c["directory"])
        assert case_dir == path.parent / "cases" / c["case_id"]
        assert "Loop time of" in (case_dir / "log.lammps").read_text()
        states = rows(db, "SELECT * FROM states WHERE case_id = ? ORDER BY state_row", c["case_id"])
        assert [(s["state_row"], s["state"], s["step"]) for s in states] == [(1, 1, 200), (2, 2, 400)]
        assert all(s["pe"] < 0 and s["pe_sd"] == pytest.approx(0.01 * abs(s["pe"])) for s in states)
    # a hotter start of the same crystal ends with a higher potential energy
    final = {(c["v_n"], c["v_temp"]): rows(db, "SELECT pe FROM states WHERE case_id = ? AND "
                                           "state_row = 2", c["case_id"])[0]["pe"] for c in cases}
    assert final[(3, 1.5)] > final[(3, 1.0)]


def test_rerun_reuses_every_finished_case(grid):
    path, db, _ = grid
    logs = {p: p.stat().st_mtime_ns for p in (path.parent / "cases").glob("*/log.lammps")}
    assert len(logs) == 4
    assert run(path) == {"run": 0, "reused": 4, "completed": 0, "stopped": 0}
    assert {p: p.stat().st_mtime_ns for p in logs} == logs
    assert [c["attempts"] for c in rows(db, "SELECT attempts FROM cases")] == [1] * 4
    out = subprocess.run([sys.executable, "-m", "plantcell.sweep", "status", str(path)],
                         capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.count("| completed |") == 4


def test_failing_cases_are_recorded_and_the_sweep_goes_on(tmp_path):
    path = write_sweep(tmp_path, """\
deck = "deck/in.lj"
results = "lj.csv"
[grid]
style = ["lj/cut", "nosuch/style"]
[[cases]]
halt_below = 100
[[cases]]
zero = 1
[[cases]]
name = "elsewhere"
""")
    db = path.with_suffix(".sqlite")
    assert run(path) == {"run": 5, "reused": 0, "completed": 1, "stopped": 4}
    got = {(c["v_style"], c["v_halt_below"], c["v_zero"], c["v_name"]): c
           for c in rows(db, "SELECT * FROM cases")}
    assert got[("lj/cut", None, None, None)]["outcome"] == "completed"
    bad = got[("nosuch/style", None, None, None)]
    assert (bad["outcome"], bad["cause"]) == ("stopped", "error")
    assert bad["message"].startswith("Unrecognized pair style 'nosuch/style'")
    halted = got[(None, 100, None, None)]
    assert (halted["outcome"], halted["cause"], halted["stop_step"]) == ("stopped", "error", 50)
    assert "Fix halt condition" in halted["message"]
    # the halted case wrote no state: it has no rows
    assert rows(db, "SELECT count(*) AS n FROM states WHERE case_id = ?", halted["case_id"])[0]["n"] == 0
    divided = got[(None, None, 1, None)]          # an error on one rank: MPI_Abort
    assert divided["cause"] == "error" and "Divide by 0" in divided["message"]
    assert divided["exit_status"] != 0
    elsewhere = got[(None, None, None, "elsewhere")]
    assert (elsewhere["cause"], elsewhere["message"]) == ("results", "the deck wrote no results file lj.csv")
    assert elsewhere["exit_status"] == 0 and elsewhere["particle_steps"] == 2 * 200 * 32
    # a rerun keeps the stopped cases unless asked to retry them
    assert run(path)["run"] == 0
    assert run(path, retry=True) == {"run": 4, "reused": 1, "completed": 0, "stopped": 4}


def test_a_case_past_its_timeout_is_stopped(tmp_path):
    path = write_sweep(tmp_path, """\
deck = "deck/in.lj"
results = "lj.csv"
timeout = 1.5
[grid]
steps = [100000000]
""")
    assert run(path)["stopped"] == 1
    slow = rows(path.with_suffix(".sqlite"), "SELECT * FROM cases")[0]
    assert (slow["cause"], slow["message"]) == ("timeout", "timeout after 1.5 s")
    assert slow["stop_step"] > 0 and 1.5 <= slow["wall_s"] < 10
    assert not processes_in(tmp_path / "cases")


def test_killed_sweep_reruns_no_finished_case(tmp_path):
    path = write_sweep(tmp_path, """\
deck = "deck/in.lj"
results = "lj.csv"
[fixed]
n = 3
steps = 5000
[grid]
temp = [1.0, 1.2, 1.4]
""")
    db = path.with_suffix(".sqlite")
    runner = subprocess.Popen([sys.executable, "-m", "plantcell.sweep", "run", str(path)],
                              stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        try:
            if len({r["outcome"] for r in rows(db, "SELECT outcome FROM cases")}) == 2:
                break                   # one case completed and the next one running
        except sqlite3.OperationalError:
            pass                        # the runner has not made its tables yet
        time.sleep(0.05)
    runner.send_signal(signal.SIGKILL)
    runner.wait()
    before = {c["case_id"]: c for c in rows(db, "SELECT * FROM cases")}
    assert sorted(c["outcome"] for c in before.values()) == ["completed", "running"]
    # the killed runner's case dies with it
    deadline = time.monotonic() + 10
    while processes_in(tmp_path / "cases") and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not processes_in(tmp_path / "cases")
    finished = next(c for c in before.values() if c["outcome"] == "completed")
    log = pathlib.Path(finished["directory"]) / "log.lammps"
    mtime = log.stat().st_mtime_ns
    assert run(path) == {"run": 2, "reused": 1, "completed": 2, "stopped": 0}
    after = {c["case_id"]: c for c in rows(db, "SELECT * FROM cases")}
    assert all(c["outcome"] == "completed" for c in after.values()) and len(after) == 3
    assert after[finished["case_id"]]["attempts"] == 1 and log.stat().st_mtime_ns == mtime
    killed = next(k for k, c in before.items() if c["outcome"] == "running")
    assert after[killed]["attempts"] == 2


def test_report_writes_a_picture_and_a_table(grid, tmp_path):
    _, db, _ = grid
    png = tmp_path / "pe.png"
    out = subprocess.run([sys.executable, "-m", "plantcell.sweep", "report", str(db), "--x", "step",
                          "--y", "pe", "--by", "temp", "--out", str(png)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000
    lines = out.stdout.splitlines()
    assert lines[0] == "temp,case_id,step,pe,pe_sd" and len(lines) == 1 + 4 * 2
    curves = sweep.report(db, "step", "pe", by="temp")
    assert len(curves) == 4 and all(len(pts) == 2 for _, _, pts in curves)      # a curve per case
    assert {c[1] for c in curves} == {1.0, 1.5}
    assert all(p["y_sd"] == pytest.approx(0.01 * abs(p["y"])) for _, _, pts in curves for p in pts)
    # one point per case: the last state's pe against the start temperature, a curve per n
    out = subprocess.run([sys.executable, "-m", "plantcell.sweep", "report", str(db), "--x", "temp",
                          "--y", "pe", "--state", "-1", "--by", "n", "--table", "markdown"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    table = out.stdout.splitlines()
    assert table[0] == "| n | case_id | temp | pe | pe_sd |" and len(table) == 2 + 4
    assert [row.split(" | ")[2] for row in table[2:]] == ["1", "1.5", "1", "1.5"]
    curves = sweep.report(db, "temp", "wall_s", by="n")
    assert [(c[1], len(c[2])) for c in curves] == [(2, 2), (3, 2)]
    # --where keeps the cases with that input value: one curve of 2 points
    curves = sweep.report(db, "temp", "wall_s", by="n", where=["n=3"])
    assert [(c[1], len(c[2])) for c in curves] == [(3, 2)]
    assert cli("report", db, "--x", "temp", "--y", "pe", "--where", "n") == (
        2, "python3 -m plantcell.sweep: error: --where n: expected VAR=VALUE\n")


def cli(*args):
    out = subprocess.run([sys.executable, "-m", "plantcell.sweep", *map(str, args)],
                         capture_output=True, text=True)
    return out.returncode, out.stderr


@pytest.mark.parametrize("text, expect", [
    ("deck = 'deck/in.lj'\ngrdi = {n = [2]}\n", "unknown key 'grdi'"),
    ("deck = 'deck/in.lj'\n[grid]\nn = []\n", "grid variable 'n' needs a non-empty list"),
    ("deck = 'deck/in.lj'\n", "nothing to run"),
    ("deck = 'deck/missing.in'\n[grid]\nn = [2]\n", "deck 'deck/missing.in' does not exist"),
    ("deck = 'deck/in.lj'\nresults = '{nme}.csv'\n[grid]\nn = [2]\n", "names 'nme'"),
    ("deck = 'deck/in.lj'\n[grid]\nn = [true]\n", "variable 'n': True is not a number"),
    ("deck = 'deck/in.lj'\nranks = 0\n[grid]\nn = [2]\n", "ranks must be a positive integer"),
])
def test_bad_sweep_files_exit_2_naming_the_value(tmp_path, text, expect):
    path = write_sweep(tmp_path, text)
    status, err = cli("run", path)
    assert status == 2 and "Traceback" not in err
    assert err.count("\n") == 1 and f"SWEEPFILE {path}: " in err and expect in err, err


def test_bad_arguments_exit_2_naming_the_value(tmp_path, grid):
    path = write_sweep(tmp_path, "deck = 'deck/in.lj'\n[grid]\nn = [2]\n")
    (tmp_path / "plain").write_text("a file, not a folder\n")
    inside_a_file = tmp_path / "plain" / "x.sqlite"
    cases = [(("run", tmp_path / "none.toml"), f"SWEEPFILE {tmp_path / 'none.toml'}: cannot read"),
             (("run", path, "--workers", "0"), "--workers: must be a positive integer, not '0'"),
             (("run", path, "--db", inside_a_file), f"--db {inside_a_file}: cannot write"),
             (("run", path, "--db", "/proc/x.sqlite"), "--db /proc/x.sqlite: cannot write"),
             (("run", path, "--lmp", "no-such-lmp"), "--lmp no-such-lmp"),
             (("report", tmp_path / "none.sqlite", "--x", "n", "--y", "pe"), "no such results file"),
             (("report", grid[1], "--x", "nn", "--y", "pe"), "--x nn: not a variable or column"),
             (("report", grid[1], "--x", "n", "--y", "pe", "--state", "0"), "--state: must count from 1")]
    for args, expect in cases:
        status, err = cli(*args)
        assert status == 2 and "Traceback" not in err and err.count("\n") == 1, (args, err)
        assert expect in err, (args, err)
    assert not (tmp_path / "cases").exists()


def test_help():
    out = subprocess.run([sys.executable, "-m", "plantcell.sweep", "run", "--help"],
                         capture_output=True, text=True)
    assert out.returncode == 0 and "--workers N" in out.stdout and "--timeout S" in out.stdout


def test_a_decks_commands_leave_out_comments_not_quoted_text():
    text = ('print "a # b"   # a note\n\n  # a comment line\nvariable  s  string \'x#y\'#z\n'
            'print """\n  keep # this\n"""  # but not this\nrun 10#0\n')
    assert sweep.spec.commands(text) == ('print "a # b"\nvariable s string \'x#y\'\nprint """\n'
                                         '  keep # this\n"""\nrun 10\n')
    # as LAMMPS reads them: a comment ends with its command, continuation lines included
    assert sweep.spec.commands("print a # note &\nrun 10\n") == "print a\n"
    assert sweep.spec.commands('print "x &\n# y"\n') == 'print "x # y"\n'
    # blanks inside quotes are the command's own
    assert sweep.spec.commands('print "a  b"\n') != sweep.spec.commands('print "a b"\n')


def test_includes_relative_to_the_deck_and_case_identity(tmp_path):
    common = tmp_path / "decks" / "common" / "setup.in"
    common.parent.mkdir(parents=True)
    lines = DECK.splitlines(keepends=True)
    common.write_text("".join(lines[:16]))                  # variables to create_atoms
    deck = tmp_path / "decks" / "lj" / "in.lj"
    deck.parent.mkdir()
    deck.write_text("include ../common/setup.in   # relative to this deck's folder\n" + "".join(lines[16:]))
    path = tmp_path / "sweeps" / "s.toml"
    path.parent.mkdir()
    path.write_text("deck = '../decks/lj/in.lj'\nresults = 'lj.csv'\n[grid]\nn = [2]\n")
    first = sweep.load_sweep(path).cases[0].case_id
    assert run(path)["completed"] == 1
    # comments and spacing are not part of a case's identity: the finished case is reused
    deck.write_text(deck.read_text().replace("# relative to this deck's folder", "#  its folder")
                    + "\n# a note on the deck\n")
    common.write_text("# setup\n" + common.read_text().replace("variable", "variable  ", 1))
    assert sweep.load_sweep(path).cases[0].case_id == first
    assert run(path) == {"run": 0, "reused": 1, "completed": 0, "stopped": 0}
    common.write_text(common.read_text().replace("87287", "12345"))
    assert sweep.load_sweep(path).cases[0].case_id != first          # an include is part of the deck
    assert run(path) == {"run": 1, "reused": 0, "completed": 1, "stopped": 0}


def test_parse_output():
    text = ("Step Temp E_pair\n       0          1.5   -6.77\n      50    0.8   -5.5\n"
            "Loop time of 0.01 on 2 procs for 50 steps with 108 atoms\n"
            "Step Temp E_pair\n      50    0.8   -5.5\n     100    0.7   -5.4\n     15\n"
            "ERROR: Lost atoms: original 108 current 107 (src/thermo.cpp:481)\n"
            "Last command: run 100\n")
    assert sweep.parse_output(text) == {"error": "Lost atoms: original 108 current 107 "
                                                 "[last command: run 100]",
                                        "step": 100, "particle_steps": 50 * 108}
    assert sweep.parse_output("ERROR on proc 1: Fix halt condition met on step 30 with value "
                              "2 (src/fix_halt.cpp:238)\n")["step"] == 30


@pytest.mark.mpi
def test_two_rank_cases_run_under_mpirun(tmp_path):
    path = write_sweep(tmp_path, """\
deck = "deck/in.lj"
results = "lj.csv"
ranks = [1, 2]
[grid]
n = [3]
""")
    assert run(path, workers=1)["completed"] == 2
    db = path.with_suffix(".sqlite")
    by_ranks = {c["ranks"]: c for c in rows(db, "SELECT * FROM cases")}
    two = by_ranks[2]
    assert two["core_s"] == pytest.approx(2 * two["wall_s"])
    log = (pathlib.Path(two["directory"]) / "log.lammps").read_text()
    assert "on 2 procs for 200 steps with 108 atoms" in log
    pe = {r: [s["pe"] for s in rows(db, "SELECT pe FROM states WHERE case_id = ? ORDER BY state_row",
                                        c["case_id"])] for r, c in by_ranks.items()}
    assert pe[2] == pytest.approx(pe[1], rel=1e-6)


def test_tables_read_the_cases_of_a_results_file(grid, tmp_path):
    # plantcell.sweep.tables (the examples/sweeps scripts' reader): every completed case with
    # its parsed variables and ordered state rows, the same as the results file's own rows
    from plantcell.sweep import tables
    _, db, _ = grid
    got = sorted(tables.cases(db), key=lambda c: (c["variables"]["n"], c["variables"]["temp"]))
    want = rows(db, "SELECT * FROM cases ORDER BY v_n, v_temp")
    assert [c["case_id"] for c in got] == [c["case_id"] for c in want]
    for c in got:
        assert c["variables"]["name"] == "tiny" and c["outcome"] == "completed"
        assert [(s["state_row"], s["state"], s["step"]) for s in c["states"]] == [
            (1, 1, 200), (2, 2, 400)]
    out = tables.write_csv(tmp_path / "t.csv", [{"a": 1, "b": 2.5}, {"a": 3, "b": 4.5}])
    assert out.read_text().splitlines() == ["a,b", "1,2.5", "3,4.5"]
    with pytest.raises(SystemExit) as stop:
        tables.results_argument("Title line.", [str(tmp_path / "missing.sqlite")])
    assert stop.value.code == 2
