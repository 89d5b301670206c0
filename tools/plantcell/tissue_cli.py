"""The command line of the tissue builder, ``python3 -m plantcell.tissue``: checks its
arguments (bounds, a writable --out) before any work, prints the size and memory of a large
tissue first, and writes the data file and its include (:mod:`plantcell.coefficients`).
Hexagonal tissues (--rings, --slab; :mod:`plantcell.tissue`), irregular ones (--voronoi N
and its options --seed, --regularity or --area-cv, --elongation, --orientation, --spaces;
:mod:`plantcell.irregular`) or the cells of a segmented micrograph (--micrograph LABELS
--pixel-size M and --smooth, --tolerance, --expand, --min-area, --keep-border;
:mod:`plantcell.micrograph`).
"""

import argparse
import re
import sys

from . import cli
from . import irregular
from . import micrograph
from .coefficients import CONTACTS, FORMULATIONS, write_coefficients
from .tissue import (ESTIMATE_ABOVE, FLUID_CLEARANCE, LATTICES, MAX_N_WALL, MAX_PARTICLES,
                     MAX_RINGS, BuildError, build, estimate, fluid_defaults, write_data)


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
           "slab": "--slab", "cells": "--voronoi", "seed": "--seed", "regularity": "--regularity",
           "area_cv": "--area-cv", "elongation": "--elongation", "orientation": "--orientation",
           "spaces": "--spaces", "micrograph": "--micrograph", "pixel_size": "--pixel-size",
           "smooth": "--smooth", "tolerance": "--tolerance", "expand": "--expand",
           "min_area": "--min-area", "keep_border": "--keep-border",
           "lattice": "--fluid-lattice"}

# the options of an irregular tissue (--voronoi) and their defaults
_IRREGULAR = {"seed": 1, "regularity": 4.0, "area_cv": None, "elongation": 1.0,
              "orientation": 0.0, "spaces": 0.0}


# the options of a micrograph tissue (--micrograph) and their defaults
_MICROGRAPH = {"pixel_size": None, "smooth": 1.0, "tolerance": 0.25, "expand": 0,
               "min_area": 0.1, "keep_border": False}

_VOID_INDEX = cli.integer(name="void index")


def _size_first(ap, args, size, option, value, too_many):
    """Before building: the size and memory estimate printed when asked (--estimate) or when
    the tissue is large; exit 2 naming ``option`` above the particle limit (``too_many``) or
    the memory available, unless --force. True when only the estimate was asked for."""
    if args.estimate or size.particles > ESTIMATE_ABOVE:
        print(f"{args.out}: about {size.describe()}", flush=True)
    if args.estimate:
        return True
    free = _available_memory()
    if not args.force:
        if size.particles > MAX_PARTICLES:
            ap.fail(option, too_many, value)
        if free is not None and size.builder_bytes > free:
            ap.fail(option, f"building {size.particles:,} particles needs about "
                    f"{size.builder_bytes / 1024 ** 2:,.0f} MiB, more than the "
                    f"{free / 1024 ** 2:,.0f} MiB available (--force builds it anyway)", value)
    return False


def _void(text):
    """argparse type of --voids: a cell index, or 'none' (no void: dropped)."""
    return None if text.strip() == "none" else _VOID_INDEX(text)


def _micrograph_file(text):
    """argparse type of --micrograph: a readable file, or 'none' (no micrograph: the deck's
    default)."""
    return None if text.strip() == "none" else cli.input_file(text)


def _slab(text):
    """argparse type of --slab: COLSxROWS, two whole numbers >= 1 (e.g. 40x25)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
        raise argparse.ArgumentTypeError(f"slab must be COLSxROWS, two whole numbers >= 1 (e.g. "
                                         f"40x25), got {text!r}")
    return int(m.group(1)), int(m.group(2))


def main(argv=None):
    ap = cli.Parser("tissue", description="Build a PLANTCELL tissue (SI units): hexagonal "
                    "cells in rings (--rings) or a slab (--slab), irregular cells from a "
                    "Voronoi tessellation (--voronoi) or the cells of a segmented micrograph "
                    "(--micrograph).",
                    epilog="Bad input gives one line on stderr and exit status 2. Above "
                           f"{ESTIMATE_ABOVE:,} particles the size and memory are printed "
                           f"before building; more than {MAX_PARTICLES:,} particles (or more "
                           "memory than is available) need --force.")
    ap.add_argument("--rings", type=cli.integer(0, MAX_RINGS, name="rings"), default=0,
                    help="rings around the centre cell: 0,1,2,3 -> 1,7,19,37 cells "
                         f"(0-{MAX_RINGS})")
    ap.add_argument("--diameter", type=cli.positive("diameter"), default=150e-6,
                    help="D0 in m (default 150e-6)")
    # checked after parsing: a multiple of 6 for hexagons, any for --voronoi
    ap.add_argument("--n-wall", default="96",
                    help=f"wall particles per cell (multiple of 6, 6-{MAX_N_WALL}; with "
                         f"--voronoi the mean per cell, 6-{MAX_N_WALL}: the wall spacing is the "
                         "mean wall perimeter over it)")
    ap.add_argument("--clearance", type=cli.positive("clearance"), default=None,
                    help="smallest fluid-wall particle distance in spacings (default "
                         f"{FLUID_CLEARANCE} for hexagonal cells in the 'length' formulation; "
                         "0.95 with --formulation paper and for irregular and micrograph "
                         "cells; > 0, and at most about 2 fit)")
    ap.add_argument("--fluid-lattice", choices=LATTICES, default=None,
                    help="hexagonal cells' fluid lattice: 'hex' (the default), triangular, "
                         "which holds a fresh cell round; 'square' (the default with "
                         "--formulation paper, PLANTCELL 0.1's grid); irregular and micrograph "
                         "cells use a square grid")
    ap.add_argument("--pectin-gap", type=cli.positive("pectin_gap"), default=8e-6,
                    help="T_p in m (> 0)")
    ap.add_argument("--voids", type=_void, nargs="*", default=[],
                    help="cells to leave out (0 = centre); 'none': no void (the deck's default)")
    ap.add_argument("--formulation", choices=FORMULATIONS, default="length",
                    help="wall and contact laws: 'length' (default), per unit wall length, "
                         "the same model at every resolution; 'paper', Table 1's "
                         "per-element values (the paper's numbers at 96 wall particles)")
    ap.add_argument("--contact", choices=CONTACTS, default=None,
                    help="cell-cell contact: 'particle' (the default for hexagons of 42 "
                         "or more wall particles), between wall particles; 'segment' (the "
                         "default for --voronoi, --micrograph and coarser hexagons), a wall "
                         "particle against the other cell's wall segments (range T_p/2 at any "
                         "resolution; needed where 0.65 L0 reaches T_p and for irregular "
                         "walls, whose elements vary in length; the deck adds pair "
                         "plantcell/segment)")
    ap.add_argument("--slab", type=_slab, default=None, metavar="COLSxROWS",
                    help="a rectangular slab of COLS x ROWS cells instead of rings (e.g. 40x25; "
                         "--voids index its cells row by row from the lower left; internal "
                         "cells: those off its border)")
    g = ap.add_argument_group("irregular tissue (--voronoi)")
    g.add_argument("--voronoi", type=cli.integer(1, irregular.MAX_CELLS, name="voronoi"),
                   default=None, metavar="N",
                   help="N irregular cells from a Voronoi tessellation of a disc instead of "
                        "rings (mean cell area pi D0^2/4 inside the walls; cell 1 the centre "
                        "one, IDs outwards; internal cells: those off the disc's border; "
                        f"1-{irregular.MAX_CELLS:,})")
    g.add_argument("--seed", type=cli.integer(0, 2 ** 63 - 1, name="seed"), default=None,
                   help="seed of the random seeds: the same seed, the same tissue (default 1)")
    g.add_argument("--regularity", type=cli.real(0.0, irregular.MAX_REGULARITY, name="regularity"),
                   default=None, metavar="K",
                   help="Lloyd iterations: 0 a Poisson-Voronoi tissue (wide spread of sizes), "
                        "4 (default) moderately, 20 nearly regular; a fraction is a partial step")
    g.add_argument("--area-cv", type=cli.real(0.0, 1.0, lo_open=True, hi_open=True, name="area_cv"),
                   default=None, metavar="CV",
                   help="instead of --regularity: the coefficient of variation of the internal "
                        "cells' areas to reach (the regularity is searched)")
    g.add_argument("--elongation", type=cli.real(1.0, irregular.MAX_ELONGATION, name="elongation"),
                   default=None, metavar="E",
                   help="stretch of the tessellation: regular cells get a major/minor axis ratio "
                        f"E along --orientation (1-{irregular.MAX_ELONGATION:g}, default 1)")
    g.add_argument("--orientation", type=cli.real(name="orientation"), default=None, metavar="DEG",
                   help="direction of the elongation, degrees from x (default 0)")
    g.add_argument("--spaces", type=cli.real(0.0, irregular.MAX_SPACES, hi_open=True, name="spaces"),
                   default=None, metavar="F",
                   help="area fraction of the disc in intercellular spaces: the junctions of "
                        "three or more cells cut off (0 default, below "
                        f"{irregular.MAX_SPACES:g})")
    g = ap.add_argument_group("micrograph tissue (--micrograph)")
    g.add_argument("--micrograph", type=_micrograph_file, default=None, metavar="LABELS",
                   help="a label image (PNG or TIFF, one whole number per cell, 0 for spaces "
                        "and background) whose cells to build; cell 1 the one nearest the "
                        "tissue's centroid, IDs outwards; internal cells: those off the "
                        "outside; 'none': no micrograph")
    g.add_argument("--pixel-size", type=cli.positive("pixel_size"), default=None, metavar="M",
                   help="side of a pixel in m (required with --micrograph)")
    g.add_argument("--smooth", type=cli.real(0.0, micrograph.MAX_SMOOTH, name="smooth"),
                   default=None, metavar="PX",
                   help="Gaussian smoothing of each traced wall face, pixels (default 1; 0 "
                        "keeps the pixel staircase)")
    g.add_argument("--tolerance", type=cli.real(0.0, micrograph.MAX_TOLERANCE, name="tolerance"),
                   default=None, metavar="PX",
                   help="Douglas-Peucker tolerance of the outlines, pixels (default 0.25)")
    g.add_argument("--expand", type=cli.integer(0, micrograph.MAX_EXPAND, name="expand"),
                   default=None, metavar="PX",
                   help="grow the labels into 0 by this many pixels first: closes the thin "
                        "unlabelled lines some segmentations leave between cells (default 0)")
    g.add_argument("--min-area", type=cli.real(0.0, 1.0, hi_open=True, name="min_area"),
                   default=None, metavar="F",
                   help="drop cells smaller than F x the median cell area (default 0.1)")
    g.add_argument("--keep-border", action="store_const", const=True, default=None,
                   help="keep the cells cut by the image's edge (dropped by default)")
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
    n_wall_type = (cli.integer(6, MAX_N_WALL, name="n_wall") if args.voronoi is not None else
                   cli.integer(6, MAX_N_WALL, multiple_of=6, name="n_wall"))
    try:
        args.n_wall = n_wall_type(args.n_wall)
    except argparse.ArgumentTypeError as err:
        ap.fail("--n-wall", str(err))
    hexagonal = args.micrograph is None and args.voronoi is None
    if not hexagonal and args.fluid_lattice is not None:
        ap.fail("--fluid-lattice", "--fluid-lattice is an option of hexagonal cells (irregular "
                "and micrograph cells use a square grid)", args.fluid_lattice)
    lattice, clearance = fluid_defaults(args.formulation if hexagonal else "paper")
    if args.clearance is None:
        args.clearance = clearance
    if args.fluid_lattice is None:
        args.fluid_lattice = lattice
    if args.micrograph is not None:
        return _micrograph(ap, args)
    for name in _MICROGRAPH:
        if getattr(args, name) is not None:
            option = _OPTION[name]
            ap.fail(option, f"{option} is an option of a micrograph tissue: needs --micrograph "
                    "LABELS", getattr(args, name))
    if args.voronoi is not None:
        return _irregular(ap, args)
    for name in _IRREGULAR:
        if getattr(args, name) is not None:
            option = _OPTION[name]
            ap.fail(option, f"{option} is an option of an irregular tissue: needs --voronoi N",
                    getattr(args, name))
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
        size = estimate(*params, sph_cells=sph_cells, slab=args.slab, lattice=args.fluid_lattice)
    except BuildError as err:     # each message quotes the value at fault
        ap.fail(_OPTION[err.parameter], str(err))
    if _size_first(ap, args, size, "--rings", args.rings,
                   f"{args.rings} ring(s) of {args.n_wall}-particle cells make "
                   f"{size.particles:,} particles, more than the limit of {MAX_PARTICLES:,} "
                   f"(about {size.builder_bytes / 1024 ** 3:,.1f} GiB to build, "
                   f"{size.lammps_bytes / 1024 ** 3:,.1f} GiB in LAMMPS; --force builds it "
                   "anyway)"):
        return 0
    try:
        t = build(*params, sph_cells=sph_cells, slab=args.slab, lattice=args.fluid_lattice)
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


def _outputs_and_fluid(ap, args):
    """The include's path (checked writable) and the SPH cells (None: all) of an irregular or
    micrograph tissue; exit 2 on --sph-cells without --fluid coarse."""
    coeffs = args.out + ".coeffs"
    why = cli.check_writable(coeffs)
    if why:
        ap.fail("--out", f"the include {coeffs}: {why}", args.out)
    if args.sph_cells and args.fluid != "coarse":
        ap.fail("--sph-cells", "--sph-cells needs --fluid coarse (with --fluid sph every cell "
                "has fluid particles)", args.sph_cells[0])
    return coeffs, (None if args.fluid == "sph" else args.sph_cells)


def _build_and_write(ap, args, build, coeffs, kind, option, packages, too_big):
    """``build()`` the tissue, write its include and data file and print its counts; exit 2
    naming the option at fault (``option`` for a missing Debian package in ``packages`` or
    memory, with ``too_big``). Returns the tissue."""
    try:
        t = build()
        write_coefficients(t, coeffs, args.formulation, args.contact)    # checks the contact
        write_data(t, args.out, title=f"PLANTCELL {kind} tissue")
    except BuildError as err:
        ap.fail(_OPTION.get(err.parameter, option), str(err))
    except ImportError as err:     # tools/install-deps.sh installs them
        ap.fail(option, f"{kind} tissues need {packages} ({err}): apt-get install {packages}",
                getattr(args, option.lstrip("-").replace("-", "_")))
    except MemoryError:
        ap.fail(option, f"out of memory building {too_big}",
                getattr(args, option.lstrip("-").replace("-", "_")))
    except OSError as err:
        ap.fail("--out", f"cannot write {err.filename or args.out} ({err.strerror or err})", args.out)
    print(f"{args.out}: {t.ncell} cells, {len(t.positions)} atoms "
          f"({t.count(1)} wall, {t.count(2)} fluid), {len(t.bonds)} bonds, {len(t.angles)} angles")
    return t


def _irregular(ap, args):
    """The rest of main() for --voronoi: checks, estimate, build, write, summary."""
    if args.rings or args.slab is not None:
        ap.fail("--voronoi", "an irregular tissue has no rings or slab: give --voronoi alone",
                f"--voronoi {args.voronoi} " + (f"--rings {args.rings}" if args.rings else
                                                 "--slab {}x{}".format(*args.slab)))
    if args.regularity is not None and args.area_cv is not None:
        ap.fail("--area-cv", "give --regularity or --area-cv, not both", args.area_cv)
    opts = {name: (_IRREGULAR[name] if getattr(args, name) is None else getattr(args, name))
            for name in _IRREGULAR}
    coeffs, sph_cells = _outputs_and_fluid(ap, args)
    params = dict(opts, diameter=args.diameter, n_wall=args.n_wall, clearance=args.clearance,
                  pectin_gap=args.pectin_gap, voids=args.voids)
    try:
        irregular.check_irregular(args.voronoi, **params)
        ncell = args.voronoi - len(set(args.voids))
        bad = sorted(c for c in set(args.sph_cells) if not 1 <= c <= ncell)
        if bad:
            ap.fail("--sph-cells", f"SPH cell {bad[0]} outside 1-{ncell} (molecule IDs, 1 = "
                                   "the centre cell)", bad[0])
        size = irregular.estimate_irregular(args.voronoi, args.n_wall, args.diameter,
                                            args.clearance, sph_cells, args.voids)
    except BuildError as err:
        ap.fail(_OPTION[err.parameter], str(err))
    if _size_first(ap, args, size, "--voronoi", args.voronoi,
                   f"{args.voronoi:,} cells of about {args.n_wall} wall particles make about "
                   f"{size.particles:,} particles, more than the limit of {MAX_PARTICLES:,} "
                   "(--force builds it anyway)"):
        return 0
    t = _build_and_write(ap, args, lambda: irregular.build_irregular(args.voronoi,
                                                                   sph_cells=sph_cells, **params),
                         coeffs, "irregular", "--voronoi", "python3-scipy",
                         f"about {size.particles:,} particles")
    print(irregular.summary(t))
    return 0


def _micrograph(ap, args):
    """The rest of main() for --micrograph: checks, build, write, summary."""
    if args.rings or args.slab is not None or args.voronoi is not None or args.voids:
        option = ("--voronoi" if args.voronoi is not None else "--voids" if args.voids else
                  "--rings" if args.rings else "--slab")
        ap.fail(option, f"a micrograph tissue takes its cells from the image: no {option}")
    for name in _IRREGULAR:
        if getattr(args, name) is not None:
            ap.fail(_OPTION[name], f"{_OPTION[name]} is an option of a Voronoi tissue "
                    "(--voronoi), not of --micrograph", getattr(args, name))
    if args.pixel_size is None:
        ap.fail("--pixel-size", "a micrograph tissue needs the pixel size in m (e.g. "
                "--pixel-size 1e-6)")
    opts = {name: (_MICROGRAPH[name] if getattr(args, name) is None else getattr(args, name))
            for name in _MICROGRAPH}
    coeffs, sph_cells = _outputs_and_fluid(ap, args)
    params = dict(opts, n_wall=args.n_wall, clearance=args.clearance,
                  pectin_gap=args.pectin_gap)
    t = _build_and_write(ap, args, lambda: micrograph.build_micrograph(args.micrograph,
                                                                     sph_cells=sph_cells, **params),
                         coeffs, "micrograph", "--micrograph", "python3-scipy python3-skimage",
                         "the tissue")
    print(micrograph.summary(t))
    return 0


if __name__ == "__main__":
    sys.exit(main())
