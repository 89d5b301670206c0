"""pair_style plantcell/sph: the cell fluid's SPH forces, eqns (10)-(16).

Kernel (12) and EOS (14) are checked exactly in tests/cpp/test_sph_kernel.cpp; here the style
runs: Poiseuille flow (Morris, Fox & Zhu 1997) against the analytic series, fluid of different
cells kept apart, bad input. Fix plantcell/fluid (the integrator and registry the pair needs)
has its own file; the standard checks (third law, newton on/off, restart, data file, si vs
micro, 1 vs 2 ranks) run on the fluid box of plantcell.scenes.sph in test_style_checks.py.
"""

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import sph as ss


def test_poiseuille_matches_series_below_one_percent():
    """Start-up Poiseuille flow, Re = 0.0125: the velocity profile of pair plantcell/sph
    (renormalized viscosity, the default) against the analytic series at four times."""
    lmp = pt.new_lammps()
    try:
        res = ss.poiseuille_run(lmp, "plantcell", times=(0.0225, 0.1125, 0.225, 1.5))
    finally:
        lmp.close()
    errors = [e for _, _, _, e in res]
    assert errors[-1] < 0.01                 # steady state (t = 1.5 s, 1.5 L^2/nu)
    assert max(errors) < 0.01                # and the transient


def test_poiseuille_plain_morris_and_stock_for_comparison():
    """Eqn (11) as printed (viscosity morris) and the stock sph/taitwater/morris on the same
    particles: both carry the discrete-Laplacian error of a 20-neighbour kernel (h = 1.2 dx),
    which the renormalized default removes."""
    out = {}
    for name, style, kw in (("corrected", "plantcell", {}),
                            ("morris", "plantcell", {"viscosity": "morris"}),
                            ("stock", "stock", {})):
        lmp = pt.new_lammps()
        try:
            out[name] = ss.poiseuille_run(lmp, style, times=(1.5,), **kw)[-1][3]
        finally:
            lmp.close()
    assert out["corrected"] < 0.01
    assert 0.05 < out["morris"] < 0.15       # ~9 %: tr(M) = -1.84 instead of -2 on the lattice
    assert out["stock"] > 3 * out["corrected"]


def test_fluid_of_different_cells_never_interacts():
    """Two fluid particles 0.5 h apart: pushed apart in one cell, untouched across cells."""
    forces = {}
    for mol2 in (1, 2):
        inst = pt.new_lammps()
        try:
            ss.fluid_box(inst, nx=2, ny=1, spacing=20e-6)
            x = inst.numpy.extract_atom("x")
            x[:2, 0] = [0.0, 3e-6]
            x[:2, 1] = 5e-6
            inst.command(f"set atom 2 mol {mol2}")
            f, _ = pt.forces_energy(inst)
            forces[mol2] = f
        finally:
            inst.close()
    assert abs(forces[1][0, 0]) > 0
    # across cells only round-off from each particle's own periodic images remains
    assert np.abs(forces[2]).max() < 1e-12 * abs(forces[1][0, 0])


BAD = [
    ("pair_coeff 1 1 1000 20e6 0.1", "expected I J rho0 K mu h0"),
    ("pair_coeff 1 1 -1000 20e6 0.1 6e-6", "rho0 must be > 0, got -1000"),
    ("pair_coeff 1 1 1000 0 0.1 6e-6", "K must be > 0, got 0"),
    ("pair_coeff 1 1 1000 20e6 -0.1 6e-6", "mu must be >= 0, got -0.1"),
    ("pair_coeff 1 1 1000 20e6 0.1 0", "h0 must be > 0, got 0"),
    ("pair_coeff 1 1 1000 20e6 0.1 6e-6 hmax 0.5", "hmax must be >= 1, got 0.5"),
    ("pair_coeff 1 1 1000 20e6 0.1 6e-6 kernel cubic", "unknown keyword 'kernel'"),
    ("pair_coeff 1 1 1000 20e6 0.1 6e-6 viscosity artificial", "viscosity must be corrected or morris"),
    ("pair_coeff 1 1 1000 20e6 0.1 h", "h0 must be a finite number, got 'h'"),
    ("pair_style plantcell/sph quartic", "unknown keyword 'quartic' (expected: cutoff)"),
    ("pair_style plantcell/sph cutoff", "keyword cutoff needs follow or fixed"),
    ("pair_style plantcell/sph cutoff shrink", "cutoff must be follow or fixed, got 'shrink'"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[c[:48] for c, _ in BAD])
def test_bad_pair_input(command, message):
    setup = ss.lone_particle() + "pair_style plantcell/sph\n"
    assert "Pair plantcell/sph:" in pt.assert_fails(command, message, setup=setup)


def test_needs_the_fluid_fix_and_ghost_velocities():
    setup = ss.lone_particle() + """
mass 1 1e-12
pair_style plantcell/sph
pair_coeff 1 1 1000 20e6 0.1 6e-6
"""
    pt.assert_fails("comm_modify vel yes\nrun 0",
                    "needs fix plantcell/fluid (the fluid's integrator and registry)", setup=setup)
    pt.assert_fails("fix d all plantcell/fluid fluid 1 turgor 2e5 height 1e-4\nrun 0",
                    "needs 'comm_modify vel yes'", setup=setup)


# --- the cutoff follows the largest current h (eqn 13: h = D/D0 h0) --------------------------

def _cutoff_lines(log):
    import re
    return [(float(a), float(b)) for a, b in
            re.findall(r"cutoff 2 h0 x ([0-9.e+-]+) = ([0-9.e+-]+)", log.read_text())]


@pytest.mark.parametrize("settle", ["first", "all"])
def test_cutoff_follows_the_dried_cell_and_misses_no_pair(tmp_path, settle):
    """A cell dried in three runs (states 1.0, 0.4, 0.4, one run each): the first two runs
    start fresh (X/X0 = 1: the cell may still inflate) with the cutoff 2 h0 hmax, the third in
    a drying state with 2 h0 x (D/D0 + 5 %), below it: the D/D0 now when only the first state
    settles, the fresh state's final D/D0 when every state settles (contraction off at a
    state's start lets the cell grow back). 'cutoff fixed' gives hmax again. The forces with
    the followed cutoff equal those with a neighbour list four times as deep (skin 20 um): no
    pair inside a kernel is missed."""
    from plantcell.scenes import cell as cs
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=0)
    log = tmp_path / "log.lammps"
    lmp = pt.new_lammps(["-log", str(log)])
    try:
        pt.run_commands(lmp, cs.read_tissue_commands(data) + f"""
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix drying all plantcell/drying states 1.0 0.4 0.4 steps 4000 settle 0.25 {settle} halt state
fix nve all nve
fix 2d all enforce2d
timestep 4e-9
run 20000 post no
""")
        fresh = lmp.numpy.extract_fix("fluid", 0, 2, 0, 4)      # cell 1's D/D0, end of state 1
        lmp.command("run 20000 post no")
        d_ratio = lmp.numpy.extract_fix("fluid", 0, 2, 0, 4)    # at the start of the third run
        f_follow, _ = pt.forces_energy(lmp)
        lmp.command("neighbor 20e-6 bin")
        f_deep, _ = pt.forces_energy(lmp)
        # 'cutoff fixed': 2 h0 hmax in the same state
        pt.run_commands(lmp, "pair_style hybrid/overlay plantcell/sph cutoff fixed plantcell/lj\n"
                        f"include {data}.coeffs\nrun 0 post no\n")
    finally:
        lmp.close()
    lines = _cutoff_lines(log)
    h0 = lines[0][1] / (2.0 * lines[0][0])
    assert [r for r, _ in lines[:2]] == pytest.approx([1.2, 1.2])   # hmax while fresh
    assert fresh > 1.03 and d_ratio < 0.97                          # inflated, then dried
    reach = d_ratio if settle == "first" else fresh
    assert lines[2][0] == pytest.approx(1.05 * reach, rel=1e-3)     # follows it
    assert lines[2][1] == pytest.approx(2.0 * h0 * 1.05 * reach, rel=1e-3)
    assert lines[-1][0] == pytest.approx(1.2)                       # 'cutoff fixed'
    # the same pairs, summed in another order: round-off (3e-12 of the largest force measured)
    np.testing.assert_allclose(f_follow, f_deep, rtol=0, atol=1e-10 * np.abs(f_deep).max())


def test_cell_growing_past_the_cutoff_stops(tmp_path):
    """A dried cell (X/X0 0.4) given a new schedule that starts fresh (rewetting by hand): the
    run starts in a drying state, so its cutoff holds D/D0 + 5 %, which the re-inflating cell
    outgrows; the run stops naming the cell before a kernel loses a pair."""
    from plantcell.scenes import cell as cs
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=0)
    setup = cs.read_tissue_commands(data) + """
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix drying all plantcell/drying states 1.0 0.4 steps 4000 settle 0.25 first
fix nve all nve
fix 2d all enforce2d
timestep 4e-9
run 8000 post no
unfix drying
fix drying all plantcell/drying states 1.0 steps 40000
"""
    text = pt.assert_fails("run 40000 post no", "swelled to D/D0 =", setup=setup)
    assert "Pair plantcell/sph: cell 1" in text and "past the cutoff's" in text


def test_trimmed_neighbours_miss_no_pair(tmp_path):
    """The pair loop's trimmed copy of the neighbour list (plantcell_trimmed_list.h: a fresh
    cell, cutoff 2 h0 hmax, a fifth of the list outside every kernel) against LAMMPS' whole
    list at the same positions ('neigh_modify once yes' gives no rebuild guarantee, so the loop
    reads the whole list). After 3,000 steps, in the middle of a list's life (atoms moved up to
    half the skin since it was built): the same forces (the run 0 sorts the atoms: round-off).
    At a rebuild: the same forces to round-off (measured: 5e-14 of the largest; the fluid's
    symmetric lattice leaves force components that cancel to 1e-19, where the order of a sum
    shows; the square grid's gave the same bits)."""
    from plantcell.scenes import cell as cs
    data, _ = cs.make_cell(tmp_path, n_wall=48, rings=0)
    lmp = pt.new_lammps(["-log", str(tmp_path / "log.lammps")])

    def forces_now():
        tag = lmp.numpy.extract_atom("id")
        return lmp.numpy.extract_atom("f")[np.argsort(tag)].copy()

    try:
        pt.run_commands(lmp, cs.read_tissue_commands(data) + """
comm_modify vel yes
neighbor 1e-6 bin
neigh_modify delay 0 every 1 check yes
fix fluid all plantcell/fluid wall 1 fluid 2 turgor 200e3 height 1e-4
fix osmosis all plantcell/osmosis permeability 2.5e-6
fix drying all plantcell/drying states 1.0 steps 4000 settle 0.25
fix nve all nve
fix 2d all enforce2d
timestep 4e-9
run 3000 post no
""")
        f_run = forces_now()
        lmp.command("neigh_modify once yes")
        f_whole, _ = pt.forces_energy(lmp)
        lmp.command("neigh_modify once no")
        f_trim, _ = pt.forces_energy(lmp)
    finally:
        lmp.close()
    assert np.abs(f_whole).max() > 0.0
    np.testing.assert_allclose(f_run, f_whole, rtol=0, atol=1e-10 * np.abs(f_whole).max())
    # a missed pair inside a kernel would move a force by > 1e-6 of the largest
    np.testing.assert_allclose(f_trim, f_whole, rtol=0, atol=1e-12 * np.abs(f_whole).max())
