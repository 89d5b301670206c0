"""fix plantcell/fluid 'dt auto F': dt = F x the smallest time-step bound, by hand.

One cell of 48 wall particles (builder defaults, formulation 'length'). The bounds
(plantcell_stability.h, doc/errata.rst E14) computed here from Table 1 and the builder's
geometry, not from the code:
  fluid CFL  0.25 h0 / c0,  h0 = 1.2 L0,  c0 = sqrt(7 K / rho0)
  wall       sqrt(m X / k), m = 0.1 rho0 (pi D0^2 / 4) Z0 / N,  k = (4 G Z0 T0 + k_wc,L) / L0
At the first step the fluid binds (8.27 ns against the wall's 12.3 ns); once fix
plantcell/drying has scaled the wall mass to X/X0 = 0.3 the wall binds (6.76 ns).
"""

import math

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
