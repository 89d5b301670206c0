"""fix plantcell/fluid 'dt auto F': dt = F x the smallest time-step bound, by hand.

One cell of 48 wall particles (builder defaults, formulation 'length'). The bounds
(plantcell_stability.h, doc/errata.rst E14) computed here from Table 1 and the builder's
geometry, not from the code:
  fluid CFL  0.25 h0 / c0,  h0 = 1.2 L0,  c0 = sqrt(7 K / rho0)
  wall       sqrt(m X / k), m = 0.1 rho0 (pi D0^2 / 4) Z0 / N,  k = (4 G Z0 T0 + k_wc,L) / L0
             (a single cell: no cell-cell contact; a tissue adds it, the last test)
At the first step the fluid binds (8.27 ns against the wall's 12.3 ns); once fix
plantcell/drying has scaled the wall mass to X/X0 = 0.3 the wall binds (6.76 ns).
"""

import math
import re

import pytest

from plantcell import params, tissue
from plantcell import testing as pt
from plantcell.scenes import cell as cs

N = 48
P = params.read()[0]
L0 = 6 * tissue.hexagon_side(150e-6) / N
C0 = math.sqrt(7 * P["pc_K"] / P["pc_rho0"])
FLUID = 0.25 * 1.2 * L0 / C0
M_WALL = 0.1 * P["pc_rho0"] * math.pi * 150e-6 ** 2 / 4 * P["pc_Z0"] / N
K_WALL = (4 * P["pc_G"] * P["pc_Z0"] * P["pc_T0"] + P["pc_k_wc_L"]) / L0


def wall_bound(x):
    return math.sqrt(M_WALL * x / K_WALL)


def cell_run(tmp_path, fluid_options, states="1.0", steps=100, run=0):
    data, _ = cs.make_cell(tmp_path, n_wall=N, rings=0)
    lmp = pt.new_lammps()
    pt.run_commands(lmp, cs.read_tissue_commands(data)
                    + cs.schedule_fixes(tmp_path / "t.csv", states=states, steps=steps, dt=2e-9,
                                        fluid_options=fluid_options)
                    + f"run {run} post no\n")
    return lmp


def test_first_step_takes_the_fluid_bound(tmp_path):
    assert FLUID < wall_bound(1.0)
    lmp = cell_run(tmp_path, "dt auto 0.7")
    try:
        assert lmp.extract_global("dt") == pytest.approx(0.7 * FLUID, rel=1e-6)
    finally:
        lmp.close()


def test_dry_wall_takes_the_wall_bound(tmp_path):
    assert wall_bound(0.3) < FLUID
    # state 2 (X/X0 = 0.3) starts at the end of step 100: its wall mass is 0.3 x the fresh one
    lmp = cell_run(tmp_path, "dt auto 0.7", states="1.0 0.3", steps=100, run=150)
    try:
        assert lmp.extract_global("dt") == pytest.approx(0.7 * wall_bound(0.3), rel=1e-6)
    finally:
        lmp.close()


def test_fixed_dt_is_left_alone(tmp_path):
    lmp = cell_run(tmp_path, "dt fixed", run=200)
    try:
        assert lmp.extract_global("dt") == 2e-9
    finally:
        lmp.close()


def coarse_tissue7(tmp_path, dt, nprocs=1, **variables):
    """tissue7 of coarse cells at 24 wall particles per cell with the contact against wall
    segments, dried 1.0 -> 0.8 by the shared deck (examples/common/drying.in) at 'dt'
    (0: dt auto 0.7), the wall's mass alone (coarse_inertia none: the bound of the wall's own
    mass, which the fluid's inertia would raise 3.3x), other deck variables as given. Returns
    (completed, log text)."""
    deck = pt.shared_deck(**{"name": "tissue7", "rings": 1, "nwall": 24, "fluid": "coarse",
                             "contact": "segment", "coarse_inertia": "none", "dt": dt,
                             "images": "no", "states": "1.0 0.8", "nstates": 2, **variables})
    try:
        pt.run_deck_mpi(deck, tmp_path, nprocs, dump=None)
        completed = True
    except RuntimeError:
        completed = False
    return completed, (tmp_path / "log.lammps").read_text()


def tissue7_wall(fluid_share=False):
    """By hand, for coarse_tissue7's walls (24 particles a cell, segment contact): the particle
    mass m (the wall's, plus 1/n of the cell's fluid m_c = rho0 A Z0 of the built hexagon with
    fluid_share), the element's stiffness k and the contact's slope k_c = f0 s^2 (9 s^8 - 5
    s^4) / r0^2 at s = 1.1 (f0 = f0_c L0 / L0_ref, r0 = T_p / 2)."""
    n, side = 24, tissue.hexagon_side(150e-6)
    l0 = 6 * side / n
    m = 0.1 * P["pc_rho0"] * math.pi * 150e-6 ** 2 / 4 * P["pc_Z0"] / n
    if fluid_share:
        m += P["pc_rho0"] * 1.5 * math.sqrt(3) * side ** 2 * P["pc_Z0"] / n
    k = (4 * P["pc_G"] * P["pc_Z0"] * P["pc_T0"] + P["pc_k_wc_L"]) / l0
    l0_ref = 6 * side / 96      # the parameter file's per-element values
    f0, r0, s = P["pc_f0_c"] * l0 / l0_ref, 0.5 * P["pc_T_p"], 1.1
    k_c = f0 * s ** 2 * (9 * s ** 8 - 5 * s ** 4) / r0 ** 2
    return m, k, k_c


def test_cell_contacts_enter_the_wall_bound(tmp_path):
    """Between cells the wall's bound takes the contact's slope too: the 24-particle coarse
    tissue7 (segment contact, f0 = f0_c L0 / L0_ref, r0 = T_p / 2) gets
    sqrt(m / (k + k_c / 2)), k_c = f0 s^2 (9 s^8 - 5 s^4) / r0^2 at s = 1.1, by hand; 'dt auto
    0.7' of it dries the tissue, while 0.7 x the bound without the contact (the rule before
    it) blows up in the first state's inflation, and the stop names the wall bound."""
    m, k, k_c = tissue7_wall()
    bound = math.sqrt(m / (k + k_c / 2))
    completed, log = coarse_tissue7(tmp_path / "auto", 0)
    assert completed
    first = re.search(r"its bounds now: .* wall ([0-9.e+-]+) ", log).group(1)
    assert float(first) == pytest.approx(bound, rel=2e-3)     # the log's 4 digits
    without = 0.7 * math.sqrt(m / k)
    assert without > 1.3 * 0.7 * bound
    completed, log = coarse_tissue7(tmp_path / "without", without)
    assert not completed
    assert "exceeds the" in log and "bound of the wall" in log


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_fluids_inertia_enters_the_first_step(tmp_path, nprocs):
    """coarse_inertia fluid: each wall particle carries 1/n of its cell's fluid, m_c = rho0 A
    Z0 (the built hexagon's area, Z = Z0 fresh), so the wall bound at the first step is
    sqrt((m + m_c / n) / (k + k_c / 2)) (the bound above, by hand) at 1 rank and at 2, where
    the elements across the ranks' border once kept the wall's mass alone in their ghost end
    until the next change of the fluid's share (step 17)."""
    m, k, k_c = tissue7_wall(fluid_share=True)
    bound = math.sqrt(m / (k + k_c / 2))
    completed, log = coarse_tissue7(tmp_path, 0, nprocs, coarse_inertia="fluid", states="1.0",
                                    nstates=1, steps=40, steady_tol=0)
    assert completed
    at_setup = re.findall(r"dt auto: step 0: dt \S+ -> ([0-9.e+-]+) = 0.7 x the wall .* bound "
                          r"([0-9.e+-]+) ", log)
    assert float(at_setup[-1][1]) == pytest.approx(bound, rel=2e-3)     # the log's 4 digits
    assert float(at_setup[-1][0]) == pytest.approx(0.7 * bound, rel=2e-3)
