"""SPH scenes shared by the fluid tests and the benchmarks: a periodic fluid box (in si or
micro units; also a row of the standard style checks), a lone particle for bad-input tests and
the Morris, Fox & Zhu (1997) Poiseuille flow, with pair plantcell/sph or the stock
sph/taitwater/morris on the same particles."""

import math

import numpy as np

from .. import testing as pt
from .wall import SI


def fluid_settings(u=SI, spacing=5e-6, turgor=200e3, z0=100e-6):
    """The fluid box's settings and fixes (none is kept in restart files, nor in data files):
    ghost velocities, a 0.3 spacing skin, fix plantcell/fluid (ID fluid) and the integrators."""
    return f"""
comm_modify vel yes
neighbor {u.to(0.3 * spacing, 'length')!r} bin
fix fluid all plantcell/fluid fluid 1 turgor {u.to(turgor, 'pressure')!r} height {u.to(z0, 'length')!r}
fix nve all nve
fix 2d all enforce2d
"""


def fluid_box_commands(u=SI, nx=20, ny=20, spacing=5e-6, turgor=200e3, rho0=1000.0, k_mod=20e6,
                       mu=0.1, h_ratio=1.2, z0=100e-6, dt=2e-9, jitter=0.0, seed=1, ntypes=1,
                       extra=""):
    """A periodic 2-d box of nx x ny fluid particles (type 1, cell 1) on a square lattice, at
    rest; parameters in SI, the text in units ``u``. ``jitter`` > 0 displaces every particle at
    random by up to jitter x spacing in x and y (numpy, fixed seed; the atoms are then created
    one by one, so that their IDs do not depend on the decomposition). ``ntypes`` > 1: further
    atom types, not fluid (no SPH forces), for ``set ... type`` to turn particles into."""
    d = u.to(spacing, "length")
    others = f"pair_coeff * 2*{ntypes} none\n" if ntypes > 1 else ""
    if jitter:
        rng = np.random.default_rng(seed)
        grid = np.array([(i, j) for j in range(ny) for i in range(nx)], dtype=float) * d
        points = grid + jitter * d * rng.uniform(-1, 1, (nx * ny, 2))
        atoms = "".join(f"create_atoms 1 single {x!r} {y!r} 0.0 units box remap yes\n"
                        for x, y in points)
    else:
        atoms = "create_atoms 1 box\n"
    return f"""
units {u.name}
dimension 2
atom_style angle
boundary p p p
atom_modify map array
pair_style plantcell/sph
lattice sq {d!r}
region box block 0 {nx} 0 {ny} -0.5 0.5
create_box {ntypes} box
{atoms}set type 1 mol 1
mass * {u.to(rho0 * spacing ** 2 * z0, 'mass')!r}
pair_coeff 1 1 {u.to(rho0, 'density')!r} {u.to(k_mod, 'pressure')!r} {u.to(mu, 'viscosity')!r} {u.to(h_ratio * spacing, 'length')!r}
{others}{extra}
""" + fluid_settings(u, spacing, turgor, z0) + f"timestep {u.to(dt, 'time')!r}\n"


def lone_particle(dimension=2, atom_style="angle"):
    """One particle (type 1, cell 1 where the atom style has molecules) in a periodic 100 um
    box, no styles and no mass: the set-up of the fluid styles' bad-input tests."""
    molecule = "" if atom_style == "atomic" else "set atom 1 mol 1\n"
    return f"""
units si
dimension {dimension}
atom_style {atom_style}
boundary p p p
region box block 0 1e-4 0 1e-4 -1e-6 1e-6 units box
create_box 1 box
create_atoms 1 single 5e-5 5e-5 0 units box
{molecule}"""


def fluid_box(lmp, **kw):
    """Set up :func:`fluid_box_commands` (same keywords) in an instance."""
    pt.run_commands(lmp, fluid_box_commands(**kw))


# Morris, Fox & Zhu 1997, section 4.1: nu = 1e-6 m^2/s, L = 1e-3 m, F = 1e-4 m/s^2,
# v0 = F L^2 / (8 nu) = 1.25e-5 m/s, Re = v0 L / nu = 0.0125
MORRIS = dict(nu=1e-6, L=1e-3, F=1e-4, rho0=1000.0)


def poiseuille_analytic(y, t, nu=1e-6, L=1e-3, F=1e-4, nterms=200):
    """Start-up Poiseuille flow between plates at y = 0 and y = L (Morris et al. 1997, eqn 22)."""
    v = F / (2 * nu) * y * (L - y)
    for n in range(nterms):
        k = 2 * n + 1
        v -= (4 * F * L ** 2 / (nu * math.pi ** 3 * k ** 3) * np.sin(math.pi * y * k / L)
              * math.exp(-k ** 2 * math.pi ** 2 * nu * t / L ** 2))
    return v


def poiseuille_setup(lmp, style="plantcell", nlayers=40, ncols=8, h_ratio=1.2, c0_over_v0=100.0,
                     dt_fraction=0.45, viscosity="corrected"):
    """Fluid between two plates of fixed particles, periodic in x.

    The plates are the innermost layers of fixed (zero-velocity) particles, at y = 0 and
    y = L; nlayers - 1 fluid layers lie between them, d = L / nlayers apart, and as many
    fixed layers lie behind each plate as the kernel support needs.

    Returns a dict with dt, the fluid layer heights and the time of one output block.
    style: "plantcell" (pair plantcell/sph + fix plantcell/fluid) or "stock"
    (atom_style sph, pair sph/taitwater/morris, fix sph and sph/stationary).
    """
    nu, L, F, rho0 = MORRIS["nu"], MORRIS["L"], MORRIS["F"], MORRIS["rho0"]
    d = L / nlayers
    h = h_ratio * d
    v0 = F * L ** 2 / (8 * nu)
    c0 = c0_over_v0 * v0
    dt = dt_fraction * 0.125 * h * h / nu          # viscous limit; CFL is far larger
    z0 = d
    nwall = int(math.ceil(2 * h / d)) + 1
    ymin, ymax = -(nwall - 0.5) * d, L + (nwall - 0.5) * d
    if style == "plantcell":
        head = """
units si
dimension 2
atom_style angle
boundary p f p
atom_modify map array
pair_style plantcell/sph
"""
    else:
        head = """
units si
dimension 2
atom_style sph
boundary p f p
atom_modify map array
"""
    pt.run_commands(lmp, head + f"""
region box block 0 {ncols * d!r} {ymin!r} {ymax!r} {-d / 2!r} {d / 2!r} units box
create_box 1 box
lattice sq {d!r} origin 0.5 0.0 0.0
create_atoms 1 box
region plates block INF INF {0.5 * d!r} {L - 0.5 * d!r} INF INF units box side out
group plates region plates
group fluid subtract all plates
""")
    mass = rho0 * d * d * z0
    if style == "plantcell":
        k_mod = c0 * c0 * rho0 / 7.0
        pt.run_commands(lmp, f"""
set type 1 mol 1
mass 1 {mass!r}
pair_coeff 1 1 {rho0!r} {k_mod!r} {rho0 * nu!r} {h!r} viscosity {viscosity}
comm_modify vel yes
neighbor {0.3 * d!r} bin
fix fluid all plantcell/fluid fluid 1 turgor {0.05 * rho0 * c0 * c0!r} height {z0!r}
fix nve fluid nve
fix push fluid addforce {mass * F!r} 0.0 0.0
fix 2d all enforce2d
timestep {dt!r}
""")
    else:
        # the stock style: Lucy kernel of support "h"; give it our support 2h
        pt.run_commands(lmp, f"""
mass 1 {rho0 * d * d!r}
set group all sph/rho {rho0!r}
pair_style sph/taitwater/morris
pair_coeff 1 1 {rho0!r} {c0!r} {rho0 * nu!r} {2 * h!r}
comm_modify vel yes
neighbor {0.3 * d!r} bin
fix integrate fluid sph
fix walls plates sph/stationary
fix push fluid addforce {rho0 * d * d * F!r} 0.0 0.0
fix 2d all enforce2d
timestep {dt!r}
""")
    layers = (np.arange(1, nlayers)) * d
    return dict(dt=dt, layers=layers, d=d, L=L)


def velocity_profile(lmp, layers, d):
    """Mean x velocity of the fluid particles in each layer (single rank)."""
    n = lmp.extract_global("nlocal")
    x = lmp.numpy.extract_atom("x")[:n]
    v = lmp.numpy.extract_atom("v")[:n]
    prof = np.zeros(len(layers))
    for k, y in enumerate(layers):
        sel = np.abs(x[:, 1] - y) < 0.25 * d
        prof[k] = v[sel, 0].mean()
    return prof


def poiseuille_run(lmp, style="plantcell", times=(0.0225, 0.1125, 0.225, 1.0), **kw):
    """Run the flow and return [(t, profile, analytic, L2 error)] at the given times (s)."""
    s = poiseuille_setup(lmp, style, **kw)
    out, step = [], 0
    for t in times:
        n = int(round(t / s["dt"])) - step
        lmp.command(f"run {n} post no")
        step += n
        tt = step * s["dt"]
        prof = velocity_profile(lmp, s["layers"], s["d"])
        ana = poiseuille_analytic(s["layers"], tt)
        err = float(np.sqrt(np.sum((prof - ana) ** 2) / np.sum(ana ** 2)))
        out.append((tt, prof, ana, err))
    return out
