"""pair_style plantcell/sph with fix plantcell/fluid and fix plantcell/osmosis: the cell
fluid, eqns (10)-(19).

Kernel (12) and EOS (14) are checked exactly in tests/cpp/test_sph_kernel.cpp; here the
styles run: fluid at rest, Poiseuille flow (Morris, Fox & Zhu 1997), cell separation, mass
bookkeeping, a single cell inflating to turgor, conservation and round trips, bad input and a
run made unstable on purpose.
"""

import math
import re

import numpy as np
import pytest

from plantcell import testing as pt
from plantcell.scenes import cell as cs
from plantcell.scenes import sph as ss


def max_speed(lmp):
    n = lmp.extract_global("nlocal")
    return float(np.max(np.linalg.norm(lmp.numpy.extract_atom("v")[:n, :2], axis=1)))


def test_fluid_at_rest_with_turgor_stays_at_rest(lmp):
    """400 particles on a periodic lattice, P_T = 200 kPa: 10,000 steps later still at rest
    (max speed < 1e-9 m/s; the sound speed is 374 m/s) and the mean pressure is P_T."""
    ss.fluid_box(lmp)
    lmp.command("run 10000 post no")
    assert max_speed(lmp) < 1e-9
    assert lmp.extract_fix("fluid", 0, 1, 2) == pytest.approx(200e3, rel=1e-12)
    assert lmp.extract_fix("fluid", 0, 1, 0) < 1e-12       # density deviation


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


def test_fluid_of_different_cells_never_interacts(lmp):
    """Two fluid particles 0.5 h apart: pushed apart in one cell, untouched across cells."""
    forces = {}
    for mol2 in (1, 2):
        inst = pt.new_lammps()
        try:
            ss.fluid_box(inst, nx=2, ny=1, spacing=20e-6, extra="")
            ids = np.array(inst.numpy.extract_atom("id"))[:2]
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


def test_newton_on_off_identical():
    def setup(l):
        ss.fluid_box(l, nx=8, ny=8, jitter=0.1)
    (f1, _, x1), (f2, _, x2) = pt.run_both_newton(setup, steps=200)
    np.testing.assert_allclose(x1, x2, rtol=0, atol=1e-18)
    np.testing.assert_allclose(f1, f2, rtol=1e-9, atol=1e-9 * np.abs(f1).max())


def test_momentum_conserved(lmp):
    ss.fluid_box(lmp, nx=8, ny=8, jitter=0.1)
    f, _ = pt.forces_energy(lmp)
    assert np.abs(f.sum(axis=0)).max() < 1e-10 * np.abs(f).max()


def test_restart_roundtrip_keeps_density(tmp_path):
    setup = lambda l: ss.fluid_box(l, nx=8, ny=8, jitter=0.1)   # noqa: E731
    after = ("comm_modify vel yes\nneighbor 1.5e-6 bin\n"
             "fix fluid all plantcell/fluid fluid 1 turgor 200e3 height 1e-4\n"
             "fix nve all nve\nfix 2d all enforce2d\n")
    ref, got = pt.restart_roundtrip(setup, tmp_path, steps=100, after_read=after)
    np.testing.assert_allclose(got[0], ref[0], rtol=0, atol=1e-20)
    np.testing.assert_allclose(got[1], ref[1], rtol=1e-12, atol=1e-12 * np.abs(ref[1]).max())


def test_single_cell_inflates_to_turgor(lmp, tmp_path):
    """Reduced resolution (48 wall + 128 fluid particles, dt 4 ns, 40,000 steps): steady mean
    pressure within 2 % of P_T, density deviation below 0.1 %, no leaks, mass bookkeeping
    exact, diameter within 0.5 % of the hoop balance of the wall law."""
    data, _ = cs.make_cell(tmp_path, n_wall=48)
    cs.run_cell(lmp, data, steps=40000, dt=4e-9)
    p_mean = lmp.extract_fix("fluid", 0, 1, 2)
    assert p_mean == pytest.approx(200e3, rel=0.02)
    assert lmp.extract_fix("fluid", 0, 1, 0) < 1e-3
    assert lmp.extract_fix("fluid", 0, 1, 1) == 0
    # mass: the fluid particles' masses now = initial fluid mass + everything exchanged
    n = lmp.extract_global("nlocal")
    typ = lmp.numpy.extract_atom("type")[:n]
    m_now = lmp.numpy.extract_atom("rmass")[:n][typ == 2].sum()
    m_flux = cs.registry(lmp, "exchanged")
    n_fluid = cs.registry(lmp, "nfluid")
    m0 = n_fluid * 1000.0 * (6 * cs.tissue.hexagon_side(150e-6) / 48) ** 2 * 100e-6
    assert m_now == pytest.approx(m0 + m_flux, rel=1e-12)
    assert m_flux > 0.3 * m0                     # the cell really took up water
    d_pred, _ = cs.hoop_prediction(48, p_mean)
    assert cs.registry(lmp, "diameter") == pytest.approx(d_pred, rel=5e-3)


@pytest.mark.mpi
def test_single_cell_one_vs_two_ranks(tmp_path):
    """The reduced cell at 1 and 2 ranks: same steady diameter and pressure (the summation
    order differs, so trajectories diverge slowly; the steady state does not)."""
    data, _ = cs.make_cell(tmp_path, n_wall=48)
    deck = cs.DECK.read_text()
    res = {}
    for n in (1, 2):
        text = (f"variable data index {data}\nvariable steps index 40000\nvariable dt index 4e-9\n"
                + deck + "\nprint \"RESULT $(f_fluid[1][3]) $(f_fluid[3])\"\n"
                "write_dump all custom final.dump id x y z fx fy fz modify sort id\n")
        pt.run_deck_mpi(text, tmp_path / f"np{n}", n)
        log = (tmp_path / f"np{n}" / "log.lammps").read_text()
        d, p = map(float, re.findall(r"^RESULT (\S+) (\S+)", log, re.M)[-1])
        res[n] = (d, p)
    pt.assert_decomposed(tmp_path / "np2")
    assert res[2][0] == pytest.approx(res[1][0], rel=1e-3)
    assert res[2][1] == pytest.approx(res[1][1], rel=5e-3)


def test_unstable_time_step_stops_before_nan(lmp):
    """dt five times the CFL limit: stopped by the density check, which names the cause, at a
    step where every value is still finite."""
    ss.fluid_box(lmp, nx=12, ny=12, jitter=0.2, dt=5 * 0.25 * 6e-6 / 374.0)
    with pytest.raises(Exception) as err:
        lmp.command("run 2000 post no")
    text = str(err.value)
    assert "density off by" in text and "dt > CFL or leak" in text
    assert "non-finite" not in text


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
    ("pair_style plantcell/sph quartic", "takes no arguments, got 'quartic'"),
]


@pytest.mark.parametrize("command,message", BAD, ids=[c[:48] for c, _ in BAD])
def test_bad_pair_input(command, message):
    setup = """
units si
dimension 2
atom_style angle
boundary p p p
pair_style plantcell/sph
region box block 0 1e-4 0 1e-4 -1e-6 1e-6 units box
create_box 1 box
"""
    assert "Pair plantcell/sph:" in pt.assert_fails(command, message, setup=setup)


FIX_BAD = [
    ("fix d all plantcell/fluid height 1e-4", "keyword 'fluid' (fluid atom type) is required"),
    ("fix d all plantcell/fluid fluid 1", "keyword 'height' (Z0) is required"),
    ("fix d all plantcell/fluid fluid 3 height 1e-4", "fluid type must be an atom type 1-1, got '3'"),
    ("fix d all plantcell/fluid fluid 1 wall 1 height 1e-4", "wall and fluid must be different atom types"),
    ("fix d all plantcell/fluid fluid 1 turgor -5 height 1e-4", "turgor P_T must be >= 0, got -5"),
    ("fix d all plantcell/fluid fluid 1 height -1e-4", "height Z0 must be > 0, got -0.0001"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 beta 2", "beta must be in [0, 1], got 2"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 check -1", "check must be an integer in [0, 2e9]"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 check 1e12", "check must be an integer in [0, 2e9]"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 colour red", "unknown keyword 'colour'"),
    ("fix d all plantcell/fluid fluid 1 height 1e-4 density_tolerance 2", "density_tolerance must be in (0, 1)"),
    ("fix d all plantcell/fluid fluid 1 height", "keyword 'height' needs a value"),
]

FLUID_BOX = """
units si
dimension 2
atom_style angle
boundary p p p
region box block 0 1e-4 0 1e-4 -1e-6 1e-6 units box
create_box 1 box
create_atoms 1 single 5e-5 5e-5 0 units box
set atom 1 mol 1
"""


@pytest.mark.parametrize("command,message", FIX_BAD, ids=[m[:40] for _, m in FIX_BAD])
def test_bad_fluid_fix_input(command, message):
    assert "Fix plantcell/fluid:" in pt.assert_fails(command, message, setup=FLUID_BOX)


OSMOSIS_BAD = [
    ("", "keyword 'permeability' (L_p) is required"),
    ("permeability -1", "permeability L_p must be >= 0, got -1"),
    ("permeability 0 osmotic 1e5", "osmotic potential Pi must be <= 0, got 100000"),
    ("permeability 0 area sides", "area must be total or lateral, got 'sides'"),
    ("permeability 0 colour red", "unknown keyword 'colour'"),
    ("permeability", "keyword 'permeability' needs a value"),
]


@pytest.mark.parametrize("extra,message", OSMOSIS_BAD, ids=[m[:40] for _, m in OSMOSIS_BAD])
def test_bad_osmosis_input(extra, message):
    setup = FLUID_BOX + "fix fl all plantcell/fluid fluid 1 height 1e-4\n"
    out = pt.assert_fails(f"fix o all plantcell/osmosis {extra}", message, setup=setup)
    assert "Fix plantcell/osmosis:" in out


def test_osmosis_needs_the_fluid_fix():
    pt.assert_fails("fix o all plantcell/osmosis permeability 0",
                    "needs fix plantcell/fluid, defined first", setup=FLUID_BOX)


def test_fluid_box_needs_only_the_fluid_fix_and_the_pair(lmp):
    """A plain periodic fluid box: pair plantcell/sph + fix plantcell/fluid, no osmosis, no
    schedule; at rest with P_T = 0 the mean pressure stays 0 and the density rho0."""
    ss.fluid_box(lmp, turgor=0.0)
    lmp.command("run 100 post no")
    assert lmp.extract_fix("fluid", 0, 1, 0) < 1e-12
    assert abs(lmp.extract_fix("fluid", 0, 1, 2)) < 1e-6


def test_missing_partner_3d_box_and_molecules():
    base = """
units si
atom_style angle
boundary p p p
pair_style plantcell/sph
region box block 0 1e-4 0 1e-4 -1e-6 1e-6 units box
create_box 1 box
create_atoms 1 single 5e-5 5e-5 0 units box
set atom 1 mol 1
mass 1 1e-12
pair_coeff 1 1 1000 20e6 0.1 6e-6
comm_modify vel yes
"""
    two_d = base.replace("units si\n", "units si\ndimension 2\n")
    pt.assert_fails("run 0", "needs fix plantcell/fluid (the fluid's integrator and registry)",
                    setup=two_d)
    pt.assert_fails("fix d all plantcell/fluid fluid 1 turgor 2e5 height 1e-4",
                    "the cell model is 2-d: use 'dimension 2'", setup=base)
    atomic = two_d.replace("atom_style angle", "atom_style atomic").replace("set atom 1 mol 1\n", "")
    pt.assert_fails("fix d all plantcell/fluid fluid 1 turgor 2e5 height 1e-4",
                    "needs molecule IDs", setup=atomic)
    no_vel = two_d.replace("comm_modify vel yes", "")
    pt.assert_fails("fix d all plantcell/fluid fluid 1 turgor 2e5 height 1e-4\nrun 0",
                    "needs 'comm_modify vel yes'", setup=no_vel)
