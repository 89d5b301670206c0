"""compute plantcell/rho/atom: per fluid atom its density rho = rho*/Z (eqn 15) and pressure P
of eqn (14); 0 for atoms that are not fluid or not in the compute's group.

A periodic fluid box at rest, filled at rho0: every fluid atom has rho = rho0 and P = P_T."""

import numpy as np

from plantcell import testing as pt
from plantcell.scenes import sph as ss

RHO0, P_T = 1000.0, 200e3


def per_atom(lmp, compute_id):
    """The compute's two columns (rho, P) and the atoms' IDs and types, sorted by ID."""
    n = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    order = np.argsort(ids)
    values = np.array(lmp.numpy.extract_compute(compute_id, 1, 2)[:n])[order]
    return ids[order], np.array(lmp.numpy.extract_atom("type")[:n])[order], values


def test_fluid_at_rest_has_rho0_and_turgor(lmp):
    """IDs 1-6 made non-fluid (type 2); the compute over IDs 1-40 of the 64: exactly rho0 and
    P_T on the fluid atoms of its group, 0 on the others."""
    ss.fluid_box(lmp, nx=8, ny=8, turgor=P_T, rho0=RHO0, ntypes=2)
    lmp.commands_string("""
set atom 1*6 type 2
group some id 1:40
compute rhoP some plantcell/rho/atom
""")
    lmp.command("run 0 post no")
    ids, types, values = per_atom(lmp, "rhoP")
    fluid = (types == 1) & (ids <= 40)
    assert fluid.sum() == 34
    assert np.all(values[fluid, 0] == RHO0)
    assert np.all(values[fluid, 1] == P_T)
    assert np.all(values[~fluid] == 0.0)


def test_needs_the_fluid_fix_and_no_arguments():
    setup = ss.lone_particle()
    pt.assert_fails("compute r all plantcell/rho/atom\nrun 0", "needs fix plantcell/fluid",
                    setup=setup + "mass 1 1e-12\n")
    pt.assert_fails("compute r all plantcell/rho/atom extra", "takes no arguments", setup=setup)
