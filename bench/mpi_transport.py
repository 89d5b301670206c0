"""Open MPI's shared-memory transport on this machine: its defaults against copy-in/copy-out
with a 32 KB eager limit (what build/env.sh sets), by a ping-pong between two ranks
(mpi_pingpong.c, built here with mpicc) and by the loop times of tissue19 at full resolution
and the fluid box of tissue_cost.py at 1 and 2 ranks, best of --repeats interleaved repeats,
all in one script run (bench/README.md, "Third pass").

    . build/env.sh && /usr/bin/python3 bench/mpi_transport.py      # ~5 min, quiet machine
"""

import argparse
import csv
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import tissue_cost  # noqa: E402  (its decks and its timed runs)

KEYS = ("OMPI_MCA_btl_vader_single_copy_mechanism", "OMPI_MCA_btl_vader_eager_limit")
SETTINGS = {
    "Open MPI defaults": {},
    "copy-in/out, 32 KB eager": dict(zip(KEYS, ("none", "32768"))),
}


def environment(setting):
    """tissue_cost's run environment without the two settings, then the setting's values"""
    env = {k: v for k, v in tissue_cost.lmp_env().items() if k not in KEYS}
    env.update(SETTINGS[setting])
    return env


def pingpong(exe, setting):
    out = subprocess.run(["mpirun", "-np", "2", str(exe)], env=environment(setting),
                         capture_output=True, text=True, check=True).stdout
    return [tuple(float(v) for v in line.split(",")) for line in out.split()]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--steps", type=int, default=1500, help="timed steps")
    ap.add_argument("--out", type=pathlib.Path, default=HERE / "results" / "mpi_transport.csv")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        exe = tmp / "pingpong"
        subprocess.run(["mpicc", "-O2", str(HERE / "mpi_pingpong.c"), "-o", str(exe)], check=True)
        for setting in SETTINGS:
            for n, one_way, reduce in pingpong(exe, setting):
                rows.append(dict(setting=setting, case=f"ping-pong, {int(n)} doubles", ranks=2,
                                 value=one_way, unit="us one way",
                                 allreduce_us=reduce))
                print(rows[-1], flush=True)
        decks = {"tissue19": lambda: tissue_cost.tissue_deck(-(-args.steps // 3), args.steps),
                 "fluid box": lambda: tissue_cost.box_deck(100, args.steps)}
        best = {}
        for rep in range(args.repeats):
            for nprocs in (1, 2):
                for setting in SETTINGS:
                    for name, deck in decks.items():
                        ns, _ = tissue_cost.timed(deck(), nprocs, tmp / f"{name[:6]}_{nprocs}_{rep}",
                                                  env=environment(setting))
                        key = (setting, name, nprocs)
                        best[key] = min(ns, best.get(key, float("inf")))
        for (setting, name, nprocs), ns in best.items():
            rows.append(dict(setting=setting, case=name, ranks=nprocs, value=round(ns, 1),
                             unit=f"ns per particle-step, best of {args.repeats}"))
            print(rows[-1], flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with args.out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(dict.fromkeys(k for r in rows for k in r)))
        w.writeheader()
        w.writerows(rows)
    print("\n| ns per particle-step | " + " | ".join(
        f"{name}, {r} rank{'s' if r > 1 else ''}" for name in decks for r in (1, 2)) + " |")
    print("|---|" + "---|" * 4)
    for setting in SETTINGS:
        print(f"| {setting} | " + " | ".join(f"{best[(setting, name, r)]:.1f}"
                                             for name in decks for r in (1, 2)) + " |")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
