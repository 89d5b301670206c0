#!/usr/bin/env python3
"""A second reference for the fluid box: LAMMPS' RHEO package next to ours and the stock pair.

The periodic 2-d box of sph_fluid.py (default 120 x 120 = 14,400 particles, spacing 5 um,
jittered by 0.2 um, thermal velocities, kernel support 2.4 spacings, dt 1 ns, 2,000 steps after
100) run on a LAMMPS 4Feb2025 build with the RHEO and BPM packages (tools/check-lammps-api.sh
builds one in build/api-trixie) by (a) pair plantcell/sph + fix plantcell/fluid + fix nve,
(b) the stock sph/taitwater/morris + fix sph, both the decks of sph_fluid.py as they are, and
(c) RHEO: atom_style rheo, fix rheo (quintic kernel of the same support, no shifting, no
thermal, no surface detection, density by the continuity equation), fix rheo/pressure tait/water
with a background pressure of our turgor (our EOS, eqn 14), fix rheo/viscosity constant, pair
rheo (no artificial viscosity, no density damping). In one script run: loop time per
particle-step at 1 and 2 MPI ranks (best of interleaved repeats) and instructions per
particle-step under callgrind (1 rank, sph_fluid.instructions: the warm-up cancels), with
where RHEO's go (self cost per function, grouped: RHEO_PARTS). Writes results/rheo_reference.csv
and prints a table. tools/check-lammps-api.sh runs it quick (--n 40 --steps 200 --repeats 1
--callgrind-steps 20, its CSV under build/).

    /usr/bin/python3 bench/rheo_reference.py [--build build/api-trixie] [--n 120]
        [--steps 2000] [--repeats 3] [--callgrind-steps 200] [--out CSV]
"""

import argparse
import csv
import os
import pathlib
import re
import subprocess
import tempfile

import sph_fluid  # the fluid box decks and the run / callgrind helpers, next to this script
import tissue_cost  # parse_callgrind, for where RHEO's instructions go

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent

# The stock deck's particles (2-d masses rho0 dx^2, density 1000, c = 374.17 m/s: our K =
# 20 MPa = c^2 rho0 / 7), RHEO's integration (fix rheo: velocity Verlet with the density
# half steps) instead of fix nve / fix sph.
RHEO = sph_fluid.COMMON + """
atom_style      rheo
create_box      1 box
create_atoms    1 box
displace_atoms  all random 0.2e-6 0.2e-6 0 4711 units box
mass            1 $(1000*v_dx^2)
set             group all rheo/rho 1000
set             group all rheo/status 0
variable        cut equal 2.4*${{dx}}
pair_style      rheo ${{cut}}
pair_coeff      * *
comm_modify     vel yes
neighbor        1.5e-6 bin
fix             rheo all rheo ${{cut}} quintic 0 density 1000 speed/sound 374.17
fix             pressure all rheo/pressure * tait/water * background 200e3
fix             viscosity all rheo/viscosity * constant 0.1
fix             2d all enforce2d
velocity        all create 1e13 4928 dist gaussian
timestep        1e-9
run             100
run             {steps}
"""

# where RHEO's instructions go: self cost of the functions, by the first pattern that matches
RHEO_PARTS = [
    ("compute rheo/grad (gradients of v, rho, viscosity; twice a step)", r"ComputeRHEOGrad::"),
    ("pair rheo", r"PairRHEO::"),
    ("kernel gradients (calc_dw, called by the two above)", r"ComputeRHEOKernel::calc_"),
    ("coordination numbers (compute rheo/kernel, full list)", r"ComputeRHEOKernel::"),
    ("fix rheo (integration)", r"FixRHEO::"),
    ("fix rheo/pressure, fix rheo/viscosity", r"FixRHEO(Pressure|Viscosity)::"),
    ("memset (per-atom arrays zeroed)", r"memset"),
    ("neighbour lists (half and full)", r"Neighbor::|NPair|NBin|NStencil"),
]
RHEO_PARTS = [(g, re.compile(p)) for g, p in RHEO_PARTS]

STYLES = (("plantcell/sph", sph_fluid.OURS), ("sph/taitwater/morris", sph_fluid.STOCK),
          ("rheo", RHEO))


def use_build(build):
    """Put the build's lmp and liblammps first (sph_fluid's helpers run 'lmp' from PATH) and
    check that it is the LAMMPS with RHEO."""
    lmpdir = build / "lammps"
    if not (lmpdir / "lmp").exists():
        raise SystemExit(f"no {lmpdir}/lmp: build it with tools/check-lammps-api.sh")
    for var in ("PATH", "LD_LIBRARY_PATH"):    # no empty entry (it would mean the working folder)
        os.environ[var] = ":".join(p for p in (str(lmpdir), os.environ.get(var, "")) if p)
    info = subprocess.run(["lmp", "-h"], capture_output=True, text=True, check=True).stdout
    version = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.+)", info)
    packages = info.split("Installed packages:", 1)[-1].split("List of individual", 1)[0].split()
    for pkg in ("RHEO", "SPH"):
        if pkg not in packages:
            raise SystemExit(f"{lmpdir}/lmp has no {pkg} package (configure with "
                             f"-DPLANTCELL_EXTRA_PACKAGES=\"RHEO;BPM\")")
    return version.group(1).strip() if version else "unknown"


def rheo_parts(full, base, norm):
    """Instructions per particle-step of each part of RHEO's step: self costs of the measured
    run minus the 0-step run, from the two callgrind files."""
    out = {}
    for sign, path in ((1, full), (-1, base)):
        _, self_cost, _, _ = tissue_cost.parse_callgrind(path)
        for name, cost in self_cost.items():
            part = next((g for g, pat in RHEO_PARTS if name and pat.search(name)),
                        "other (comm, fix enforce2d, force clear, output)")
            out[part] = out.get(part, 0) + sign * cost / norm
    return out


def table(rows):
    """ns and instructions per particle-step of each style and their ratios to ours and to the
    stock pair, as a markdown table."""
    val = {(r["style"], r["ranks"], r["repeats"] == "callgrind"): r for r in rows if "part" not in r}
    lines = ["| | " + " | ".join(s for s, _ in STYLES) + " | stock / ours | rheo / ours | rheo / stock |",
             "|---" * (len(STYLES) + 4) + "|"]
    keys = [(f"ns per particle-step, {p} rank{'s' if p > 1 else ''}", p, False) for p in (1, 2)]
    keys.append(("instructions per particle-step, 1 rank", 1, True))
    for label, p, cg in keys:
        col = "instructions_per_particle_step" if cg else "ns_per_particle_step"
        if (STYLES[0][0], p, cg) not in val:
            continue
        v = [val[(s, p, cg)][col] for s, _ in STYLES]
        lines.append(f"| {label} | " + " | ".join(f"{x:,.1f}" for x in v)
                     + f" | {v[1] / v[0]:.2f} | {v[2] / v[0]:.2f} | {v[2] / v[1]:.2f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", type=pathlib.Path, default=ROOT / "build" / "api-trixie",
                    help="PLANTCELL build of LAMMPS 4Feb2025 with RHEO (its lammps/lmp)")
    args = sph_fluid.box_arguments(ap, 200, HERE / "results" / "rheo_reference.csv").parse_args()
    version = use_build(args.build.resolve())
    print(f"LAMMPS {version} from {args.build}", flush=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for nprocs in (1, 2):
            res = sph_fluid.best_times(STYLES, args.n, args.steps, args.repeats, nprocs, tmp)
            ours = res[STYLES[0][0]]["ns_per_particle_step"]
            stock = res[STYLES[1][0]]["ns_per_particle_step"]
            for name, _ in STYLES:
                ns = res[name]["ns_per_particle_step"]
                rows.append(dict(style=name, ranks=nprocs, repeats=args.repeats, lammps=version,
                                 **res[name], ratio_to_ours=round(ns / ours, 3),
                                 ratio_to_stock=round(ns / stock, 3)))
                print(rows[-1], flush=True)
        if args.callgrind_steps:
            counts, parts = {}, {}
            norm = args.callgrind_steps * args.n * args.n
            for name, deck in STYLES:
                wd = {k: pathlib.Path(tmp) / f"cg_{name.replace('/', '_')}_{k}" for k in ("full", "base")}
                for d in wd.values():
                    d.mkdir()
                # both runs (warm-up and timed) are counted: subtract a 0-step run
                full = sph_fluid.instructions(deck.format(n=args.n, steps=args.callgrind_steps), wd["full"])
                base = sph_fluid.instructions(deck.format(n=args.n, steps=0), wd["base"])
                counts[name] = (full - base) / norm
                if name == "rheo":
                    parts = rheo_parts(wd["full"] / "callgrind.out", wd["base"] / "callgrind.out", norm)
            ours, stock = counts[STYLES[0][0]], counts[STYLES[1][0]]
            for name, c in counts.items():
                rows.append(dict(style=name, ranks=1, repeats="callgrind", lammps=version,
                                 steps=args.callgrind_steps, atoms=args.n * args.n,
                                 instructions_per_particle_step=round(c, 1),
                                 ratio_to_ours=round(c / ours, 3), ratio_to_stock=round(c / stock, 3)))
                print(rows[-1], flush=True)
            for part, c in sorted(parts.items(), key=lambda kv: -kv[1]):
                rows.append(dict(style="rheo", part=part, ranks=1, repeats="callgrind", lammps=version,
                                 steps=args.callgrind_steps, atoms=args.n * args.n,
                                 instructions_per_particle_step=round(c, 1)))
                print(f"  rheo: {c:9.1f} {part}", flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    keys = [k for r in rows for k in r]
    with args.out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(dict.fromkeys(keys)))
        w.writeheader()
        w.writerows(rows)
    print(table(rows))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
