"""The command line of the tissue builder, ``python3 -m plantcell.tissue``: checks its
arguments (bounds, a writable --out) before any work, prints the size and memory of a large
tissue first, and writes the data file and its include (:mod:`plantcell.coefficients`).
"""

import argparse
import re
import sys

from . import cli
from .coefficients import CONTACTS, FORMULATIONS, write_coefficients
from .tissue import (ESTIMATE_ABOVE, MAX_N_WALL, MAX_PARTICLES, MAX_RINGS, BuildError, build,
                     estimate, write_data)


def _available_memory():
    """Bytes of memory available (Linux /proc/meminfo), or None."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


_OPTION = {"rings": "--rings", "diameter": "--diameter", "n_wall": "--n-wall",
           "clearance": "--clearance", "pectin_gap": "--pectin-gap", "voids": "--voids",
           "formulation": "--formulation", "contact": "--contact", "sph_cells": "--sph-cells",
           "slab": "--slab"}


_VOID_INDEX = cli.integer(name="void index")


def _void(text):
    """argparse type of --voids: a cell index, or 'none' (no void: dropped)."""
    return None if text.strip() == "none" else _VOID_INDEX(text)


def _slab(text):
    """argparse type of --slab: COLSxROWS, two whole numbers >= 1 (e.g. 40x25)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
        raise argparse.ArgumentTypeError(f"slab must be COLSxROWS, two whole numbers >= 1 (e.g. "
                                         f"40x25), got {text!r}")
    return int(m.group(1)), int(m.group(2))


def main(argv=None):
    ap = cli.Parser("tissue", description="Build a hexagonal PLANTCELL tissue (SI units).",
                    epilog="Bad input gives one line on stderr and exit status 2. Above "
                           f"{ESTIMATE_ABOVE:,} particles the size and memory are printed "
                           f"before building; more than {MAX_PARTICLES:,} particles (or more "
                           "memory than is available) need --force.")
    ap.add_argument("--rings", type=cli.integer(0, MAX_RINGS, name="rings"), default=0,
                    help="rings around the centre cell: 0,1,2,3 -> 1,7,19,37 cells "
                         f"(0-{MAX_RINGS})")
    ap.add_argument("--diameter", type=cli.positive("diameter"), default=150e-6,
                    help="D0 in m (default 150e-6)")
    ap.add_argument("--n-wall", type=cli.integer(6, MAX_N_WALL, multiple_of=6, name="n_wall"),
                    default=96, help=f"wall particles per cell (multiple of 6, 6-{MAX_N_WALL})")
    ap.add_argument("--clearance", type=cli.positive("clearance"), default=0.95,
                    help="smallest fluid-wall particle distance in spacings (default 0.95; "
                         "> 0, and at most about 1.5 fit)")
    ap.add_argument("--pectin-gap", type=cli.positive("pectin_gap"), default=8e-6,
                    help="T_p in m (> 0)")
    ap.add_argument("--voids", type=_void, nargs="*", default=[],
                    help="cells to leave out (0 = centre); 'none': no void (the deck's default)")
    ap.add_argument("--formulation", choices=FORMULATIONS, default="length",
                    help="wall and contact laws: 'length' (default), per unit wall length, "
                         "the same model at every resolution; 'paper', Table 1's "
                         "per-element values (the paper's numbers at 96 wall particles)")
    ap.add_argument("--contact", choices=CONTACTS, default="particle",
                    help="cell-cell contact: 'particle' (default), between wall particles; "
                         "'segment', a wall particle against the other cell's wall segments "
                         "(range T_p/2 at any resolution; needed below 42 wall particles per "
                         "cell in tissues; the deck adds pair plantcell/segment)")
    ap.add_argument("--slab", type=_slab, default=None, metavar="COLSxROWS",
                    help="a rectangular slab of COLS x ROWS cells instead of rings (e.g. 40x25; "
                         "--voids index its cells row by row from the lower left; internal "
                         "cells: those off its border)")
    ap.add_argument("--fluid", choices=("sph", "coarse"), default="sph",
                    help="the cells' fluid: 'sph' (default), particles in every cell; "
                         "'coarse', none (fix plantcell/coarse: one fluid mass per cell) but "
                         "in the --sph-cells")
    ap.add_argument("--sph-cells", type=cli.integer(name="SPH cell"), nargs="*", default=[],
                    help="with --fluid coarse: the cells (molecule IDs, 1 = centre) that keep "
                         "SPH fluid particles (a mixed tissue)")
    ap.add_argument("--out", required=True, type=cli.output_file,
                    help="data file to write; the include goes to <out>.coeffs")
    ap.add_argument("--estimate", action="store_true",
                    help="print the size and memory of the tissue and stop")
    ap.add_argument("--force", action="store_true",
                    help=f"build even above {MAX_PARTICLES:,} particles or the available memory")
    args = ap.parse_args(argv)
    args.voids = [v for v in args.voids if v is not None]
    coeffs = args.out + ".coeffs"
    why = cli.check_writable(coeffs)
    if why:
        ap.fail("--out", f"the include {coeffs}: {why}", args.out)
    params = (args.rings, args.diameter, args.n_wall, args.clearance, args.pectin_gap, args.voids)
    if args.sph_cells and args.fluid != "coarse":
        ap.fail("--sph-cells", "--sph-cells needs --fluid coarse (with --fluid sph every cell "
                "has fluid particles)", args.sph_cells[0])
    sph_cells = None if args.fluid == "sph" else args.sph_cells
    try:
        size = estimate(*params, sph_cells=sph_cells, slab=args.slab)
    except BuildError as err:     # each message quotes the value at fault
        ap.fail(_OPTION[err.parameter], str(err))
    if args.estimate or size.particles > ESTIMATE_ABOVE:
        print(f"{args.out}: about {size.describe()}", flush=True)
    if args.estimate:
        return 0
    free = _available_memory()
    if not args.force:
        if size.particles > MAX_PARTICLES:
            ap.fail("--rings", f"{args.rings} ring(s) of {args.n_wall}-particle cells make "
                    f"{size.particles:,} particles, more than the limit of {MAX_PARTICLES:,} "
                    f"(about {size.builder_bytes / 1024 ** 3:,.1f} GiB to build, "
                    f"{size.lammps_bytes / 1024 ** 3:,.1f} GiB in LAMMPS; --force builds it "
                    "anyway)", args.rings)
        if free is not None and size.builder_bytes > free:
            ap.fail("--rings", f"building {size.particles:,} particles needs about "
                    f"{size.builder_bytes / 1024 ** 2:,.0f} MiB, more than the "
                    f"{free / 1024 ** 2:,.0f} MiB available (--force builds it anyway)", args.rings)
    try:
        t = build(*params, sph_cells=sph_cells, slab=args.slab)
        write_data(t, args.out)
        write_coefficients(t, coeffs, args.formulation, args.contact)
    except BuildError as err:
        ap.fail(_OPTION[err.parameter], str(err))
    except MemoryError:
        ap.fail("--rings", f"out of memory building {size.particles:,} particles (about "
                f"{size.builder_bytes / 1024 ** 2:,.0f} MiB)", args.rings)
    except OSError as err:
        ap.fail("--out", f"cannot write {err.filename or args.out} ({err.strerror or err})", args.out)
    print(f"{args.out}: {t.ncell} cells, {len(t.positions)} atoms "
          f"({t.count(1)} wall, {t.count(2)} fluid), {len(t.bonds)} bonds, {len(t.angles)} angles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
