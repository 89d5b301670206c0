"""Throughput of plantcell.sweep: the same 8 CPU-bound cases with --workers 1 and --workers 2.

Each case is a 500-atom LJ liquid (stock styles: lj/cut, fix nve), --steps steps (about 4 s
on the project's 2-core machine), with its own velocity seed. The sweeps run in a temporary
folder, each into a results file of its own (so nothing is reused), in turns: workers 1, 2,
1, 2, ... for --repeats rounds, with a copy of lmp and liblammps taken at the start (a rebuild
of build/ meanwhile does not disturb them). With --bare each round also runs the same cases as
bare lmp processes, one and two at a time, without the runner: what the machine itself gives
(each in a session of its own as the runner starts them, so that both get the same share of
the CPUs next to other processes under the kernel's autogroup scheduling).

Prints the wall time of each sweep; how much of it the workers' slots held a case ("slots
busy": the sum of the cases' wall times over workers x the sweep's, the rest being the
runner's start-up and the gaps between cases); the CPU time other processes took meanwhile
(from /proc/stat: a measurement is clean only if that is near 0); and the ratios
t(1 worker) / t(2 workers). Writes results/sweep_throughput.csv.

    . build/env.sh && /usr/bin/python3 bench/sweep_throughput.py [--steps 18000] [--repeats 2] [--bare]
"""

import argparse
import csv
import os
import pathlib
import resource
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time

DECK = """\
variable seed index 1
variable steps index 18000
units lj
atom_style atomic
lattice fcc 0.8442
region box block 0 5 0 5 0 5
create_box 1 box
create_atoms 1 box
mass 1 1.0
velocity all create 1.5 ${seed} loop geom
pair_style lj/cut 2.5
pair_coeff 1 1 1.0 1.0 2.5
neighbor 0.3 bin
fix 1 all nve
thermo 1000
run ${steps}
"""


def busy_seconds():
    """CPU seconds all processes have used so far (user, nice, system, irq, softirq, steal)."""
    ticks = [int(t) for t in pathlib.Path("/proc/stat").read_text().split("\n")[0].split()[1:]]
    return (sum(ticks[:3]) + sum(ticks[5:8])) / os.sysconf("SC_CLK_TCK")


def own_seconds():
    """CPU seconds of this process's finished children and their descendants."""
    use = resource.getrusage(resource.RUSAGE_CHILDREN)
    return use.ru_utime + use.ru_stime


def snapshot_lmp(folder):
    """Copy lmp and the liblammps it loads into ``folder``; return (lmp, environment)."""
    lmp = pathlib.Path(shutil.which("lmp")).resolve()
    folder.mkdir()
    shutil.copy2(lmp, folder / "lmp")
    for line in subprocess.run(["ldd", str(lmp)], capture_output=True, text=True).stdout.splitlines():
        words = line.split()
        if words and words[0].startswith("liblammps") and len(words) > 2:
            shutil.copy2(pathlib.Path(words[2]).resolve(), folder / words[0])
    env = dict(os.environ, LD_LIBRARY_PATH=f"{folder}:{os.environ.get('LD_LIBRARY_PATH', '')}")
    return folder / "lmp", env


def sweep_time(folder, workers, steps, cases, lmp, env):
    """Run the sweep in ``folder`` with ``workers``; return (wall s, mean case s, other CPU s)."""
    folder.mkdir(parents=True)
    (folder / "in.lj").write_text(DECK)
    seeds = ", ".join(str(1000 + i) for i in range(cases))
    (folder / "sweep.toml").write_text(f'deck = "in.lj"\n[fixed]\nsteps = {steps}\n'
                                       f"[grid]\nseed = [{seeds}]\n")
    busy, own, start = busy_seconds(), own_seconds(), time.monotonic()
    subprocess.run([sys.executable, "-m", "plantcell.sweep", "run", str(folder / "sweep.toml"),
                    "--workers", str(workers), "--lmp", str(lmp)], check=True, env=env,
                   stderr=subprocess.DEVNULL)
    wall = time.monotonic() - start
    other = (busy_seconds() - busy) - (own_seconds() - own)
    con = sqlite3.connect(folder / "sweep.sqlite")
    done, mean = con.execute("SELECT count(*), avg(wall_s) FROM cases WHERE outcome = 'completed'").fetchone()
    failed = con.execute("SELECT message FROM cases WHERE outcome != 'completed'").fetchall()
    con.close()
    if done != cases:
        raise RuntimeError(f"{folder}: only {done} of {cases} cases completed: {failed[0][0]}")
    return wall, mean, max(other, 0.0)


def bare_time(folder, workers, steps, cases, lmp, env):
    """The same cases as bare lmp processes, ``workers`` at a time; return (wall s, other CPU s)."""
    folder.mkdir(parents=True)
    (folder / "in.lj").write_text(DECK)
    busy, own, start = busy_seconds(), own_seconds(), time.monotonic()
    seeds, running = [1000 + i for i in range(cases)], []
    while seeds or running:
        while seeds and len(running) < workers:
            running.append(subprocess.Popen([str(lmp), "-in", "in.lj", "-log", "none", "-screen", "none",
                                             "-var", "seed", str(seeds.pop(0)), "-var", "steps", str(steps)],
                                            cwd=folder, env=env, start_new_session=True))
        for proc in [p for p in running if p.poll() is not None]:
            if proc.returncode != 0:
                raise RuntimeError(f"lmp failed in {folder}")
            running.remove(proc)
        time.sleep(0.05)
    wall = time.monotonic() - start
    return wall, max((busy_seconds() - busy) - (own_seconds() - own), 0.0)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=18000, help="steps per case (default 18000)")
    ap.add_argument("--cases", type=int, default=8, help="cases per sweep (default 8)")
    ap.add_argument("--repeats", type=int, default=2, help="rounds of 1 and 2 workers (default 2)")
    ap.add_argument("--bare", action="store_true", help="also time bare lmp processes")
    ap.add_argument("--out", default=pathlib.Path(__file__).parent / "results" / "sweep_throughput.csv")
    args = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory(prefix="sweep-throughput-") as tmp:
        lmp, env = snapshot_lmp(pathlib.Path(tmp) / "bin")
        for rep in range(args.repeats):
            for how, workers in (("sweep", 1), ("sweep", 2)) + (("bare", 1), ("bare", 2)) * args.bare:
                folder = pathlib.Path(tmp) / f"r{rep}-{how}{workers}"
                if how == "sweep":
                    wall, mean, other = sweep_time(folder, workers, args.steps, args.cases, lmp, env)
                else:
                    (wall, other), mean = bare_time(folder, workers, args.steps, args.cases, lmp, env), None
                busy = None if mean is None else mean * args.cases / (wall * workers)
                rows.append({"repeat": rep + 1, "how": how, "workers": workers, "cases": args.cases,
                             "steps": args.steps, "wall_s": round(wall, 2),
                             "mean_case_wall_s": None if mean is None else round(mean, 2),
                             "slots_busy": None if busy is None else round(busy, 4),
                             "other_cpu_s": round(other, 1)})
                print(f"repeat {rep + 1}, {how} {workers} at a time: {args.cases} cases in {wall:.1f} s"
                      + ("" if mean is None else f" (mean case {mean:.2f} s, slots busy {100 * busy:.1f} %)")
                      + f"; other processes {other:.1f} CPU s", flush=True)

    def total(how, workers):
        return sum(r["wall_s"] for r in rows if r["how"] == how and r["workers"] == workers)

    other = sum(r["other_cpu_s"] for r in rows)
    bare = f", bare lmp {total('bare', 1) / total('bare', 2):.2f}x" if args.bare else ""
    print(f"throughput 2 workers / 1 worker: plantcell.sweep {total('sweep', 1) / total('sweep', 2):.2f}x"
          f"{bare} ({args.cases} cases of {args.steps} steps, 500 atoms, {args.repeats} rounds, "
          f"{os.cpu_count()} cores; other processes {other:.1f} CPU s in {sum(r['wall_s'] for r in rows):.0f} s)")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
