"""Cell and tissue scenes for the fluid/wall/tissue tests and the benchmarks: the tissue
builder's data, the single-cell example deck and the shared drying recipe
(examples/common/drying.in)."""

import math
import pathlib

from .. import testing as pt
from .. import coefficients, tissue
from . import wall as scenes

ROOT = pt.source_root()
DECK = ROOT / "examples" / "single-cell" / "in.single-cell"


def make_cell(tmp_path, n_wall=48, rings=0, formulation="length", contact="particle"):
    """Build a data file (+ .coeffs, the builder's ``formulation`` and ``contact``) for a
    tissue; returns its path and the tissue."""
    lattice, clearance = tissue.fluid_defaults(formulation)
    t = tissue.build(rings=rings, n_wall=n_wall, lattice=lattice, clearance=clearance)
    data = pathlib.Path(tmp_path) / f"cell{n_wall}.data"
    tissue.write_data(t, data)
    coefficients.write_coefficients(t, str(data) + ".coeffs", formulation, contact)
    return data, t


def read_tissue_commands(data, contact="particle"):
    """Commands that read a builder's data file with the PLANTCELL styles, in SI units
    (``contact``: the builder's, which decides whether pair plantcell/segment is listed)."""
    segment = " plantcell/segment" if contact == "segment" else ""
    return scenes.header_commands(scenes.SI) + f"""
variable pot getenv LAMMPS_POTENTIALS
include ${{pot}}/apple.plantcell
pair_style hybrid/overlay plantcell/sph plantcell/lj{segment}
bond_style hybrid plantcell/wall plantcell/pectin
angle_style plantcell/bend
read_data {data} extra/special/per/atom 16
include {data}.coeffs
"""


# the fluid fix and neighbour settings of a tissue (as the drying deck's)
TISSUE_FLUID = """
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid fluid 2 wall 1 turgor ${pc_P_T} height ${pc_Z0} dt auto 0.7
"""


def dry_coarse_tissue(lmp, data, csv_path, contact="segment", steps=200):
    """Read a builder's tissue of coarse cells, dry it with the drying deck's fixes through
    X/X0 1.0 -> 0.8 (``steps`` steps of 2 ns, two states) and return the per-state table's rows
    (dicts of strings)."""
    pt.run_commands(lmp, read_tissue_commands(data, contact=contact) + TISSUE_FLUID + f"""
fix coarse all plantcell/coarse damp 0.1
fix osmosis all plantcell/osmosis permeability ${{pc_L_p}}
fix drying all plantcell/drying states 1.0 0.8 steps {steps // 2} internal pc_internal output {csv_path}
fix nve all nve
fix 2d all enforce2d
timestep 2e-9
run {steps}
""")
    rows = pathlib.Path(csv_path).read_text().splitlines()
    head = rows[0].split(",")
    return [dict(zip(head, r.split(","))) for r in rows[1:]]


def drying_deck(water="turgor", steps=6000, dt=4e-9, nwall=48, contact="particle"):
    """The 7-cell tissue (``nwall`` wall particles per cell, cell-cell ``contact``) dried
    1.0 -> 0.6 by examples/common/drying.in, no pictures; writes t7.csv, t7.csv.cells and
    t7.dump."""
    return pt.shared_deck(name="t7", rings=1, nwall=nwall, dt=dt, steps=steps, states="1.0 0.6",
                          nstates=2, images="no", water=water, contact=contact)


def run_cell(lmp, data, steps, dt, extra_vars=None):
    """Run the single-cell example deck in an instance (variables passed as index values)."""
    vars_ = dict(data=str(data), steps=str(steps), dt=repr(dt))
    vars_.update(extra_vars or {})
    for k, v in vars_.items():
        lmp.command(f"variable {k} index {v}")
    lmp.file(str(DECK))


# per-cell values of the decks' fixes: name -> (fix ID, column of its per-cell array), as in
# doc/fix_plantcell_fluid.rst and doc/fix_plantcell_osmosis.rst
CELL_VALUES = {
    "area": ("fluid", 0), "perimeter": ("fluid", 1), "diameter": ("fluid", 2), "Z": ("fluid", 3),
    "D/D0": ("fluid", 4), "nfluid": ("fluid", 5), "mfluid": ("fluid", 6), "P_mean": ("fluid", 7),
    "A_c": ("osmosis", 0), "Pi": ("osmosis", 1), "exchanged": ("osmosis", 2),
}


def registry(lmp, name, cell=1):
    """A per-cell value by name (see CELL_VALUES) of a 1-based cell."""
    fix_id, column = CELL_VALUES[name]
    return lmp.extract_fix(fix_id, 0, 2, cell - 1, column)


def hoop_prediction(n_wall, p, z0=100e-6, g=18e6, t0=6e-6, d0=150e-6, beta=0.5):
    """Equivalent diameter sqrt(4A/pi) of a regular n-gon wall whose tension balances the
    pressure p: F^e(lambda) = p Z(lambda) R cos(pi/N), with Z = alpha lambda Z0 (eqn 18),
    R = lambda L0 / (2 sin(pi/N)) and L0 the builder's hexagon spacing; returns (D, lambda)."""
    side = tissue.hexagon_side(d0)
    l0 = 6 * side / n_wall

    def radius(lam):
        return lam * l0 / (2 * math.sin(math.pi / n_wall))

    def residual(lam):
        fe = scenes.wall_force(lam, beta, g, z0, t0)
        return fe - p * scenes.alpha(lam, beta) * lam * z0 * radius(lam) * math.cos(math.pi / n_wall)
    lam = scenes.bisect(residual, 1.0, 1.5)
    area = 0.5 * n_wall * radius(lam) ** 2 * math.sin(2 * math.pi / n_wall)
    return math.sqrt(4 * area / math.pi), lam


def schedule_fixes(csv_path, states="1.0 0.8 0.6", steps=1000, dt=3e-9, fluid_options=""):
    """The 7-cell tissue's fixes and settings for a short drying schedule (what a deck re-issues
    after read_restart). The lists are rebuilt as soon as a particle moved half the skin, so
    no list misses a pair: with stale lists (LAMMPS' default delay of 10 steps) two runs that
    rebuild at different steps differ by the missed pairs, not by round-off."""
    return f"""
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4 {fluid_options}
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix drying all plantcell/drying states {states} steps {steps} internal pc_internal output {csv_path}
fix nve all nve
fix 2d all enforce2d
timestep {dt!r}
"""
