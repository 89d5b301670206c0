"""Bad input that the styles used to accept without a word, each refused with a message that
names the style, the argument and the bad value (issue: nothing silent)."""

import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.wall import SI

# two atom types: 1 wall, 2 fluid; one wall atom in cell 1
BOX = scenes.box_commands(SI, 50e-6, ntypes=2) + \
    "create_atoms 1 single 0 0 0 units box\nset atom 1 mol 1\nmass * 1e-12\n"
FLUID = "fix fluid all plantcell/fluid wall 1 fluid 2 height 1e-4\n"


def test_units_other_than_si_and_micro_refused():
    setup = BOX.replace("units si", "units real")
    text = pt.assert_fails(FLUID, "units real are not supported", setup=setup)
    assert "Fix plantcell/fluid:" in text


@pytest.mark.parametrize("command,style", [
    ("fix fl sub plantcell/fluid wall 1 fluid 2 height 1e-4", "Fix plantcell/fluid"),
    (FLUID + "fix o sub plantcell/osmosis permeability 0", "Fix plantcell/osmosis"),
    (FLUID + "fix d sub plantcell/drying states 1.0 steps 5", "Fix plantcell/drying"),
    (FLUID + "compute c sub plantcell/cell", "Compute plantcell/cell"),
], ids=["fluid", "osmosis", "drying", "compute-cell"])
def test_subgroups_refused(command, style):
    text = pt.assert_fails(command, "use group 'all', got 'sub'", setup=BOX + "group sub id 1\n")
    assert text.startswith(f"ERROR: {style}:"), text


def test_increasing_moisture_refused():
    text = pt.assert_fails(FLUID + "fix d all plantcell/drying states 1.0 0.6 0.8 steps 5",
                           "states must not increase, got 0.8 after 0.6", setup=BOX)
    assert "Fix plantcell/drying:" in text


def test_fluid_type_without_atoms_refused():
    """Fluid atoms of type 2 but the fix names type 3: the real fluid would be left out."""
    setup = (scenes.box_commands(SI, 50e-6, ntypes=3) + "create_atoms 1 single 0 0 0 units box\n"
             "create_atoms 2 single 1e-5 0 0 units box\nset atom * mol 1\nmass * 1e-12\n")
    text = pt.assert_fails("fix fluid all plantcell/fluid wall 1 fluid 3 height 1e-4\nrun 0",
                           "no atom has the fluid type 3, but 1 atoms are neither", setup=setup)
    assert "Fix plantcell/fluid:" in text


def test_fluid_in_a_cell_without_wall_refused():
    setup = BOX + ("create_atoms 2 single 1e-5 0 0 units box\nset atom 2 mol 2\n"
                   "pair_style plantcell/sph\npair_coeff * * none\n"
                   "pair_coeff 2 2 1000 20e6 0.1 6e-6\ncomm_modify vel yes\n")
    pt.assert_fails(FLUID + "run 0", "cell 2 has 1 fluid particles but no wall particles",
                    setup=setup)


def test_pectin_takes_no_style_arguments():
    pt.assert_fails("bond_style plantcell/pectin 20",
                    "Bond plantcell/pectin: takes no arguments, got '20'",
                    setup=scenes.header_commands(SI))


def rotating_pair_force(damping):
    """Two bonded wall atoms at their rest width spinning rigidly (bond_style hybrid): the
    tangential force on atom 1, which only the full dashpot of eqn (4) gives."""
    lmp = pt.new_lammps()
    try:
        pt.run_commands(lmp, scenes.box_commands(SI, 50e-6, ntypes=1, bond_types=2) + f"""
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 5e-6 0 0 units box
set atom * mol 1
mass 1 1e-12
bond_style hybrid plantcell/wall plantcell/pectin
bond_coeff 1 plantcell/wall 18e6 1e-4 6e-6 1e-6 0 damping {damping}
bond_coeff 2 plantcell/pectin 1.0 8e-6
create_bonds single/bond 1 1 2
comm_modify vel yes
set atom 1 vy -1.0
set atom 2 vy 1.0
""")
        f, _ = pt.forces_energy(lmp)
        return f[0, 1]
    finally:
        lmp.close()


def test_wall_damping_reachable_under_hybrid():
    """'damping full' as a bond_coeff keyword (bond_style hybrid passes only numbers to a
    sub-style's settings) reaches the style: -gamma dv on a rigid rotation, 0 along the bond."""
    assert rotating_pair_force("full") == pytest.approx(1e-6 * 2.0, rel=1e-12)
    assert abs(rotating_pair_force("bond")) < 1e-20
    setup = scenes.box_commands(SI, 50e-6, ntypes=1, bond_types=2) + \
        "bond_style hybrid plantcell/wall plantcell/pectin\n"
    pt.assert_fails("bond_coeff 1 plantcell/wall 18e6 1e-4 6e-6 1e-6 0 damping wet",
                    "damping must be bond or full, got 'wet'", setup=setup)


def test_fluid_atom_outside_every_cell_refused():
    # a fluid particle with molecule ID 0 belongs to no cell: no wall would ever hold it
    setup = BOX + ("create_atoms 2 single 1e-5 0 0 units box\nset atom 1 mol 1\n"
                   "pair_style plantcell/sph\npair_coeff * * none\n"
                   "pair_coeff 2 2 1000 20e6 0.1 6e-6\ncomm_modify vel yes\n")
    text = pt.assert_fails(FLUID + "run 0", "every atom needs a molecule (cell) ID >= 1, atom 2 "
                           "(type 2) has 0", setup=setup)
    assert "Fix plantcell/fluid:" in text
