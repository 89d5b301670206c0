"""fix plantcell/coarse: the cell fluid without particles (one mass and pressure per cell).

A ring of Table 1 wall particles holding a coarse fluid reaches, at a steady state shown by a
criterion (A and m change by less than 1e-10 over 5,000 steps), the closed form of
``plantcell.scenes.coarse`` (the hand calculation of a regular n-gon: wall tension against
P Z R cos(pi/n) with eqns 2, 3, 14 and 18): with its fluid mass fixed, and with osmosis (eqn
19), which brings the pressure back to the turgor and takes up the water to do so. LAMMPS'
minimize (FIRE) reaches the same state in tens of iterations. Restart keeps the masses;
1 and 2 ranks agree; bad input is refused.
"""

import csv
import math
import re

import pytest

from plantcell import coefficients, params, predict, tissue
from plantcell import testing as pt
from plantcell.scenes import cell as cs
from plantcell.scenes import coarse as cc
from plantcell.scenes import wall as w


@pytest.mark.parametrize("n", [24, 48])
def test_fixed_mass_ring_reaches_the_closed_form(lmp, n):
    """No osmosis: the fluid keeps rho0 A0 Z0; the ring stretches until the pressure (much
    below P_T: the fluid is nearly incompressible) balances the wall."""
    pt.run_commands(lmp, cc.ring(n) + cc.dynamics())
    cc.run_to_steady(lmp)
    area, p, m = cc.closed_form(n)
    assert lmp.extract_variable("m") == pytest.approx(m, rel=1e-14)
    assert lmp.extract_variable("A") == pytest.approx(area, rel=1e-9)
    assert lmp.extract_variable("P") == pytest.approx(p, rel=1e-6)
    assert p < 0.05 * cc.P_T                    # the physics: the cell lost its turgor


@pytest.mark.parametrize("n", [24, 48])
def test_osmosis_restores_the_turgor(lmp, n):
    """Osmosis with Pi = -P_T: P returns to P_T, the cell takes up water to its wall's
    turgid size, the exchanged mass is what the fix's mass gained."""
    pt.run_commands(lmp, cc.ring(n, osmosis=True) + cc.dynamics())
    cc.run_to_steady(lmp)
    m0 = cc.RHO0 * cc.area0(n) * cc.w.Z0            # the ring's fluid at rho0 (P = P_T)
    area, p, m = cc.closed_form(n, pressure=cc.P_T)
    assert lmp.extract_variable("P") == pytest.approx(cc.P_T, rel=1e-9)
    assert lmp.extract_variable("A") == pytest.approx(area, rel=1e-9)
    assert lmp.extract_variable("m") == pytest.approx(m, rel=1e-9)
    assert lmp.extract_fix("osm", 0, 0) == pytest.approx(lmp.extract_variable("m") - m0, rel=1e-9)
    assert m > 1.05 * m0                        # it really took up water


def test_minimize_reaches_the_same_state(lmp):
    """The quasi-static state by LAMMPS minimize (FIRE, the fluid's energy in pe): the closed
    form, in fewer than 200 iterations (the dynamic run above takes 10,000+ steps)."""
    pt.run_commands(lmp, cc.ring(24) + "fix_modify coarse energy yes\nmin_style fire\n"
                    "minimize 0 1e-12 1000 10000\n")
    area, p, _ = cc.closed_form(24)
    assert lmp.extract_variable("A") == pytest.approx(area, rel=1e-9)
    assert lmp.extract_variable("P") == pytest.approx(p, rel=1e-5)
    assert lmp.extract_global("ntimestep") < 200


def test_damp_and_the_carried_fluid_conserve_momentum(lmp):
    """An irregular ring (its particles displaced at random before the wall takes its rest
    lengths: elements of unequal length) with random velocities of zero total momentum,
    'damp' and 'inertia fluid' while osmosis fills it (each share moving with m_c): the total
    momentum stays zero to round-off against the momenta of the particles (Newton's third law
    and a mass exchange inside the cell). With damp relative to the plain mean velocity, or
    heavier particles at the same velocity, it grew (micrograph27 drifted out of its box)."""
    deck = cc.ring(24, osmosis=True) + f"""
displace_atoms all random 2e-6 2e-6 0 4321 units box
unfix coarse
fix coarse all plantcell/coarse eos {cc.RHO0!r} {cc.K_EOS!r} damp 0.1 inertia fluid
variable px atom mass*vx
variable py atom mass*vy
variable p atom mass*sqrt(vx*vx+vy*vy)
compute p all reduce sum v_px v_py v_p
variable m1 equal mass[1]
thermo_style custom step c_p[1] c_p[2] c_p[3] v_m1
""" + cc.dynamics()
    pt.run_commands(lmp, deck + "run 0 post no\n"      # the masses, then their velocities
                    "velocity all create 1e6 8765 mom yes rot no dist gaussian\n")
    m_start = lmp.extract_variable("m1")
    pt.run_commands(lmp, "run 3000 post no\n")
    p = [lmp.extract_compute("p", 0, 1)[k] for k in range(3)]
    assert lmp.extract_variable("m1") > 1.001 * m_start     # the shares moved
    assert p[2] > 0.0
    assert abs(p[0]) < 1e-12 * p[2] and abs(p[1]) < 1e-12 * p[2]


def test_restart_keeps_the_masses(lmp, tmp_path):
    """Half way to the turgid state: the restarted run has the mass it was written with."""
    pt.run_commands(lmp, cc.ring(24, osmosis=True) + cc.dynamics() + "run 3000 post no\n"
                    f"write_restart {tmp_path / 'c.restart'}\n")
    m_written = lmp.extract_variable("m")
    other = pt.new_lammps()
    try:
        pt.run_commands(other, f"read_restart {tmp_path / 'c.restart'}\n" + """
fix fluid all plantcell/fluid fluid 2 wall 1 turgor 200e3 height 100e-6
fix coarse all plantcell/coarse eos 1000.0 20e6
variable m equal f_coarse[1][1]
run 0 post no
""")
        assert other.extract_variable("m") == m_written
    finally:
        other.close()
    assert m_written > 1.01 * cc.closed_form(24)[2]     # partly filled, not the start value


def test_restart_keeps_the_wall_masses_of_a_ring(lmp, tmp_path):
    """A ring whose wall style came first (its per-atom masses a fix of their own, beside the
    package's per-atom state): read_restart restores the bond style but not the fixes, which
    the fluid fix then re-creates in the file's layout (read in another, every column shifts:
    the walls' reference lengths L0 gave another energy, the masses were lost): the masses
    are the deck's per-type mass, the wall's energy the one it was written with."""
    pt.run_commands(lmp, cc.ring(24) + cc.dynamics() + "run 200 post no\n"
                    "variable m1 equal mass[1]\nvariable e equal pe\n")
    pe_written = lmp.extract_variable("e")
    lmp.command(f"write_restart {tmp_path / 'w.restart'}")
    assert lmp.extract_variable("m1") == w.M_WALL / 24
    other = pt.new_lammps()
    try:
        pt.run_commands(other, f"read_restart {tmp_path / 'w.restart'}\n" + """
fix fluid all plantcell/fluid fluid 2 wall 1 turgor 200e3 height 100e-6
fix coarse all plantcell/coarse eos 1000.0 20e6
variable m1 equal mass[1]
variable m24 equal mass[24]
variable e equal pe
run 0 post no
""")
        assert other.extract_variable("m1") == w.M_WALL / 24
        assert other.extract_variable("m24") == w.M_WALL / 24
        assert other.extract_variable("e") == pytest.approx(pe_written, rel=1e-12)
    finally:
        other.close()
    assert pe_written > 0.0                              # the wall is stretched


def test_restart_keeps_the_fluid_in_the_wall_masses(lmp, tmp_path):
    """'inertia fluid' across a restart (a builder's tissue7 of coarse cells, as the deck reads
    it): the wall particles' masses in the restart file hold the fluid's shares; the restarted
    fix neither adds them again nor loses them."""
    t = tissue.build(rings=1, n_wall=24, sph_cells=())
    data = tmp_path / "t.data"
    tissue.write_data(t, data)
    coefficients.write_coefficients(t, str(data) + ".coeffs", "length", "segment")
    fixes = cs.TISSUE_FLUID + """
fix coarse all plantcell/coarse damp 0.1 inertia fluid
fix osmosis all plantcell/osmosis permeability ${pc_L_p}
fix nve all nve
fix 2d all enforce2d
variable m1 equal mass[1]
variable m60 equal mass[60]
"""
    pt.run_commands(lmp, cs.read_tissue_commands(data, contact="segment") + fixes +
                    f"timestep 2e-9\nrun 300 post no\nwrite_restart {tmp_path / 'r.restart'}\n")
    written = [lmp.extract_variable(v) for v in ("m1", "m60")]
    other = pt.new_lammps()
    try:
        pt.run_commands(other, f"read_restart {tmp_path / 'r.restart'}\n"
                        "variable pot getenv LAMMPS_POTENTIALS\ninclude ${pot}/apple.plantcell\n"
                        f"include {data}.coeffs\n" + fixes + "run 0 post no\n")
        assert [other.extract_variable(v) for v in ("m1", "m60")] == \
            pytest.approx(written, rel=1e-15)
    finally:
        other.close()
    lines = data.read_text().splitlines()
    own = float(lines[lines.index("Masses") + 2].split()[1])      # the wall type's mass
    lmp.command("variable mc equal f_coarse[1][1]")
    assert written[0] == pytest.approx(own + lmp.extract_variable("mc") / 24, rel=2e-3)


@pytest.mark.mpi
def test_one_and_two_ranks_agree(tmp_path):
    """The ring split over two ranks (ring neighbours as ghosts): the same steady state."""
    deck = cc.ring(48, osmosis=True) + cc.dynamics() + "run 20000\n" + \
        "print \"A = $(v_A:%.15g) m = $(v_m:%.15g)\"\n"
    got = []
    for n in (1, 2):
        wd = tmp_path / f"np{n}"
        pt.run_deck_mpi(deck, wd, n, dump=None)
        line = [s for s in (wd / "log.lammps").read_text().splitlines() if s.startswith("A = ")][0]
        got.append([float(v) for v in line.split()[2::3]])
    pt.assert_decomposed(tmp_path / "np2")
    assert got[1] == pytest.approx(got[0], rel=1e-12)


def _translating_ring(lmp, keyword, v0=1e-3, steps=10000, dt=2e-9):
    """The steady ring (fixed mass) set moving rigidly at v0 along x, with only the coarse fix's
    own drag left; returns (vcm_x after ``steps`` / v0, perimeter, time)."""
    text = cc.ring(24).replace("fix coarse all plantcell/coarse",
                               f"fix coarse all plantcell/coarse {keyword}")
    pt.run_commands(lmp, text + cc.dynamics(dt))
    cc.run_to_steady(lmp)
    pt.run_commands(lmp, f"unfix damp\nvelocity all set {v0!r} 0.0 0.0\n"
                         "variable vx equal vcm(all,x)\n"
                         f"run {steps} post no\n")
    area = cc.closed_form(24)[0]
    lam = math.sqrt(area / cc.area0(24))              # the steady regular 24-gon
    perimeter = 2.0 * 24 * lam * cc.R0 * math.sin(math.pi / 24)
    return lmp.extract_variable("vx") / v0, perimeter, steps * dt


def test_drag_slows_a_rigid_translation_at_its_rate(lmp):
    """'drag gamma_D' on each wall particle's velocity, per unit wall length: the wall's
    momentum M V decays as dV/dt = -gamma_D P V / M (P the perimeter; the wall's own forces and
    the fluid's sum to zero on a closed ring), V = V0 exp(-gamma_D P t / M)."""
    gamma = 0.02
    ratio, perimeter, time = _translating_ring(lmp, f"drag {gamma!r}")
    expected = -gamma * perimeter * time / w.M_WALL      # about -1.1
    assert math.log(ratio) == pytest.approx(expected, rel=2e-4)   # Verlet: 5e-5


def test_inertia_fluid_moves_the_fluid_with_the_wall(lmp):
    """'inertia fluid': the cell's fluid moves with its wall, each wall particle carrying m_c / n
    of it, so the drag decelerates wall and fluid together: V = V0 exp(-gamma_D P t / (M_wall
    + m_c)), m_c = rho0 A0 Z0 (the ring's fluid at its first setup; 11 x the wall's mass).
    Without it the same drag stops the wall 12 x faster (the test above)."""
    gamma, steps, dt = 0.02, 10000, 2e-9
    text = cc.ring(24).replace("fix coarse all plantcell/coarse",
                               f"fix coarse all plantcell/coarse drag {gamma!r} inertia fluid")
    pt.run_commands(lmp, text + cc.dynamics(dt))
    cc.run_to_steady(lmp)
    pt.run_commands(lmp, "unfix damp\nvelocity all set 1e-3 0.0 0.0\n"
                         "variable vx equal vcm(all,x)\n"
                         f"run {steps} post no\n")
    m_c = cc.RHO0 * cc.area0(24) * w.Z0
    lam = math.sqrt(cc.closed_form(24)[0] / cc.area0(24))
    perimeter = 2.0 * 24 * lam * cc.R0 * math.sin(math.pi / 24)
    expected = -gamma * perimeter * steps * dt / (w.M_WALL + m_c)
    assert math.log(lmp.extract_variable("vx") / 1e-3) == pytest.approx(expected, rel=1e-3)
    # each wall particle's per-atom mass: its own and its share
    lmp.command("variable rm equal mass[1]")
    assert lmp.extract_variable("rm") == pytest.approx(w.M_WALL / 24 + m_c / 24, rel=1e-12)


def test_damp_leaves_a_rigid_translation_alone(lmp):
    """'damp' acts on the velocity relative to the cell's mean: a rigid translation keeps its
    momentum (no other force acts on it)."""
    ratio, _, _ = _translating_ring(lmp, "damp 0.1")
    assert ratio == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("keywords, message", [
    ("eos 1000.0 20e6 bogus 1", "Fix plantcell/coarse: unknown keyword 'bogus'"),
    ("eos -1 20e6", "Fix plantcell/coarse: eos rho0"),
    ("eos 1000.0 0", "Fix plantcell/coarse: eos K"),
    ("eos 1000.0", "Fix plantcell/coarse: keyword 'eos' needs two values"),
    ("eos 1000.0 20e6 drag -0.1", "Fix plantcell/coarse: drag gamma_D"),
    ("eos 1000.0 20e6 drag", "Fix plantcell/coarse: keyword 'drag' needs a value"),
    ("eos 1000.0 20e6 damp -1", "Fix plantcell/coarse: damp gamma_L"),
    ("eos 1000.0 20e6 cavitation -2000", "Fix plantcell/coarse: cavitation P_cav must be > 0, got -2000"),
    ("eos 1000.0 20e6 cavitation 0", "Fix plantcell/coarse: cavitation P_cav must be > 0, got 0"),
    ("eos 1000.0 20e6 cavitation lots", "Fix plantcell/coarse: cavitation must be a finite number, got 'lots'"),
    ("eos 1000.0 20e6 cavitation", "Fix plantcell/coarse: keyword 'cavitation' needs a value"),
    ("eos 1000.0 20e6 inertia lots", "Fix plantcell/coarse: inertia must be fluid or none, got 'lots'"),
    ("eos 1000.0 20e6 inertia", "Fix plantcell/coarse: keyword 'inertia' needs a value"),
])
def test_bad_keywords_are_refused(keywords, message):
    text = cc.ring(24, eos_keyword=False)
    pt.assert_fails(text.replace("plantcell/coarse\n", f"plantcell/coarse {keywords}\n"), message)


def test_needs_eos_without_pair_sph():
    pt.assert_fails(cc.ring(24, eos_keyword=False) + "run 0\n",
                    "Fix plantcell/coarse: without pair_style plantcell/sph it needs 'eos")


def test_needs_fix_fluid_first():
    text = cc.ring(24).replace("fix fluid all plantcell/fluid", "#")
    pt.assert_fails(text, "Fix plantcell/coarse: needs fix plantcell/fluid, defined first")


def test_group_must_be_all():
    text = cc.ring(24) + "group one id 1\nfix c2 one plantcell/coarse eos 1000.0 20e6\n"
    pt.assert_fails(text, "Fix plantcell/coarse: use group 'all', got 'one'")


@pytest.mark.parametrize("setting, message", [
    ("min_style cg\nfix_modify coarse energy yes\n", "needs min_style fire or quickmin, got 'cg'"),
    ("min_style fire\n", "needs the fluid's energy in pe: 'fix_modify coarse energy yes"),
    # FIRE's first step is the time step at its init: here 76 x the ring's wall bound, 1.32e-8 s
    ("timestep 1e-6\nmin_style fire\nfix_modify coarse energy yes\n",
     "starts from the time step 1e-06 s, above the wall's"),
])
def test_minimize_settings_are_checked(setting, message):
    pt.assert_fails(cc.ring(24) + setting + "minimize 0 1e-10 100 1000\n",
                    "Fix plantcell/coarse: minimize " + message)


@pytest.mark.parametrize("inertia, reset, refused", [
    ("fluid", "", True),                     # dt auto's step for walls 12 x heavier
    ("fluid", "timestep 2e-9\n", False),     # below the wall's own bound, 1.32e-8 s
    ("none", "", False),                     # dt auto's step for the wall's own mass
])
def test_a_minimize_after_a_run_starts_within_the_walls_bound(lmp, inertia, reset, refused):
    """A run with 'inertia fluid' and 'dt auto' ends with a step for walls that carry their
    cell's fluid (12 x the wall's mass: sqrt(12) x 0.7 x the wall's own bound); FIRE takes its
    first step from it at its init, before the minimize's setup takes the fluid off the walls.
    That minimize is refused before its first step; after 'timestep 2e-9', or after a run
    with the wall's mass alone, it runs."""
    text = cc.ring(24).replace("fix coarse all plantcell/coarse",
                               f"fix coarse all plantcell/coarse inertia {inertia}")
    text = text.replace(f"height {w.Z0!r}", f"height {w.Z0!r} dt auto 0.7")
    assert "dt auto 0.7" in text and f"inertia {inertia}" in text
    pt.run_commands(lmp, text + cc.dynamics() + "run 200\n")
    assert (lmp.extract_global("dt") > 2.5e-8) == (inertia == "fluid")
    minimize = (reset + "unfix damp\nfix_modify coarse energy yes\nmin_style fire\n"
                "minimize 0 1e-10 100 1000\n")
    if refused:
        with pytest.raises(Exception) as failed:
            pt.run_commands(lmp, minimize)
        assert "Fix plantcell/coarse: minimize starts from the time step" in str(failed.value)
    else:
        pt.run_commands(lmp, minimize)     # no blow-up: the ring at its closed form
        assert lmp.extract_variable("A") == pytest.approx(cc.closed_form(24)[0], rel=1e-3)


def test_the_shared_deck_takes_several_sph_cells(tmp_path):
    """-var sph_cells "1 5" (two words, which LAMMPS' if cannot compare) reaches the builder:
    40 steps of tissue7's first state, the per-cell table's model column sph for cells 1 and
    5 and coarse for the five others."""
    deck = pt.shared_deck(name="t", rings=1, nwall=24, fluid="coarse", sph_cells="1 5",
                          images="no", states="1.0", nstates=1, steps=40, steady_tol=0)
    pt.run_deck_mpi(deck, tmp_path, 1, dump=None)
    rows = list(csv.DictReader(open(tmp_path / "t.csv.cells")))
    assert {int(r["cell"]): r["model"] for r in rows} == \
        {c: "sph" if c in (1, 5) else "coarse" for c in range(1, 8)}


@pytest.mark.parametrize("method, first", [("dynamic", "dynamic"), ("quasistatic", "dynamic"),
                                           ("quasistatic", "minimize")])
def test_coarse_cell_dries_to_the_closed_form(tmp_path, method, first):
    """One coarse cell of 24 wall particles dried 1.0 -> 0.3 by the shared deck
    (examples/common/drying.in, -var fluid coarse), by running each state to its steady state
    or by minimizing it (-var method quasistatic; its fresh state run, as the dynamic method
    does, then a minimize from that run's end, or minimized too): P/P0 at every state within
    1e-4 of the closed form of ``plantcell.predict`` (hoop balance of eqns 2, 3, 8 and 18 at the
    run's fresh stretch, k_wc,L of the parameter file). The SPH cell at 24 holds a fresh stretch
    1.3 % below the closed form's (the wall-fluid gap); the coarse cell has no gap."""
    deck = pt.shared_deck(name="cell", rings=0, nwall=24, fluid="coarse", method=method,
                          fresh=first, images="no", min_ftol="1e-7")
    pt.run_deck_mpi(deck, tmp_path, 1, dump=None)
    rows = list(csv.DictReader(open(tmp_path / "cell.csv")))
    fresh = [r for r in csv.DictReader(open(tmp_path / "cell.csv.cells")) if r["state"] == "1"]
    lam_t = float(fresh[0]["P"]) / (6.0 * tissue.hexagon_side(150e-6))
    k_wc_l = params.read("apple")[0]["pc_k_wc_L"]
    assert [r["steady"] for r in rows] == ["1"] * 5
    for r in rows[1:]:
        x = float(r["X_nominal"])
        pred = predict.perimeter_ratio(x, lam_t, n_wall=24, k_wc_length=k_wc_l)
        assert float(r["P"]) == pytest.approx(pred, rel=1e-4), f"X/X0 = {x}"
        assert float(r["P_mean"]) == pytest.approx(x * cc.P_T, rel=1e-6)   # osmotic equilibrium
    if method == "quasistatic":     # iterations; the dynamics: 10,000+ a state
        assert sum(int(r["steps"]) for r in rows[1 if first == "dynamic" else 0:]) < 2000
    log = (tmp_path / "log.lammps").read_text()
    ran = re.findall(r"end of state (\d) \(X/X0 = [\d.]+\) after \d+ steps, (minimized|steady)",
                     log)
    how = "minimized" if method == "quasistatic" else "steady"
    assert ran == [("1", "minimized" if first == "minimize" else "steady")] + \
        [(str(k), how) for k in range(2, 6)]


def drained_cell(tmp_path, after="", **extra):
    """One coarse cell of 48 wall particles drained 1.0 -> 0.8 by the shared deck ('water
    mass', 'floor none'), deck variables `extra` and commands `after` it, 1 rank; the
    per-state rows."""
    deck = pt.shared_deck(after, name="cell", rings=0, nwall=48, fluid="coarse", water="mass",
                          floor="none", states="1.0 0.8", nstates=2, images="no", **extra)
    pt.run_deck_mpi(deck, tmp_path, 1, dump=None)
    return list(csv.DictReader(open(tmp_path / "cell.csv")))


def test_drained_coarse_cell_without_floor_loses_its_water(tmp_path):
    """'water mass' with fix plantcell/osmosis 'floor none' (the deck's -var floor none): the
    coarse cell drains to its target m* = X m0 and its wall buckles, holding no pressure. The
    steady state of the drained law (P + Pi = 0, Pi = -(P_T - K (m/m* - 1))) at P = 0 is
    m/m0 = X (1 + X P_T0 / K): 0.8064 at X/X0 = 0.8 (P_T0 200 kPa, K 20 MPa). With the default
    floor 0 the cell keeps P >= 0, its wall stays taut, and it stops at 0.86."""
    rows = drained_cell(tmp_path)
    k_eos = params.read("apple")[0]["pc_K"]
    assert [r["steady"] for r in rows] == ["1", "1"]
    x = 0.8
    assert float(rows[1]["moisture"]) == pytest.approx(x * (1 + x * cc.P_T / k_eos), rel=1e-4)
    assert abs(float(rows[1]["P_mean"])) < 1e-3 * cc.P_T        # buckled: no pressure held
    assert float(rows[1]["R"]) < 0.95                            # and no longer round


def test_cavitated_cell_keeps_its_shape_and_loses_its_water(tmp_path):
    """fix plantcell/coarse 'cavitation P_cav' (-var cavitation 2000), drained as above, with
    the wall's own bending (-var bending plate, whose ring buckles only near 7 kPa of
    suction): the cell's water holds no more than 2 kPa of suction, takes in gas instead of
    shrinking, and so loses its water (m/m0 = X (1 + (X P_T0 + P_cav) / K), the drained law's
    steady state at P = -P_cav: 0.80648 at X/X0 = 0.8) while its wall stays round, at the
    perimeter of the hoop balance (eqns 2, 3, 8, 18; plantcell.predict) under -P_cav; the
    volume it does not fill with water is gas (the fix's fourth column)."""
    p_cav, x = 2000.0, 0.8
    rows = drained_cell(tmp_path, bending="plate", cavitation=p_cav,
                        after="variable gas equal f_coarse[1][4]\nprint \"gas fraction ${gas}\"\n")
    fresh = [r for r in csv.DictReader(open(tmp_path / "cell.csv.cells")) if r["state"] == "1"]
    lam_t = float(fresh[0]["P"]) / (6.0 * tissue.hexagon_side(150e-6))
    par = params.read("apple")[0]
    assert [r["steady"] for r in rows] == ["1", "1"]
    assert float(rows[1]["P_mean"]) == pytest.approx(-p_cav, rel=1e-9)
    assert float(rows[1]["moisture"]) == pytest.approx(
        x * (1 + (x * cc.P_T + p_cav) / par["pc_K"]), rel=1e-9)
    pred = predict.perimeter_ratio(x, lam_t, n_wall=48, k_wc_length=par["pc_k_wc_L"],
                                   pressure=-p_cav)
    assert float(rows[1]["P"]) == pytest.approx(pred, rel=1e-4)
    assert float(rows[1]["R"]) == pytest.approx(1.0, abs=1e-6)          # round: not buckled
    assert float(rows[1]["A"]) == pytest.approx(float(rows[1]["P"]) ** 2, rel=1e-5)
    log = (tmp_path / "log.lammps").read_text()
    gas = float(log.split("gas fraction ")[-1].split()[0])
    # the gas is the volume the water leaves: 1 - m / (rho_cav A Z), about 1 - X / (A/A0)
    assert gas == pytest.approx(1 - x / float(rows[1]["A"]), abs=0.02) and gas > 0.1


def test_cavitated_energy_goes_on_as_minus_p_dv(lmp):
    """Past the cavitation limit the fluid's energy (the fix's scalar, what minimize uses) goes
    on as -P dV: the ring's fluid (rho0 A0 Z0, no osmosis) stretched by 10 and 12 %, so that
    eqn (14) would ask for far more suction than 10 kPa, holds P = -P_cav, its energy changes
    by P_cav times the volume change (a constant pressure's work, by hand), and the gas
    fraction is 1 - m / (rho_cav V), rho_cav = rho0 (1 - (P_cav + P_T) / K)^(1/7)."""
    n, p_cav = 24, 1e4
    pt.run_commands(lmp, cc.ring(n).replace("plantcell/coarse eos",
                                            f"plantcell/coarse cavitation {p_cav!r} eos")
                    + "variable gas equal f_coarse[1][4]\nrun 0 post no\n")
    m = lmp.extract_variable("m")
    rho_cav = cc.RHO0 * (1 - (p_cav + cc.P_T) / cc.K_EOS) ** (1 / 7)
    energy, volume = [], []
    for scale in (1.10, 1.12):
        for k, (x, y) in enumerate(w.ring_points(n, scale * cc.R0)):
            lmp.command(f"set atom {k + 1} x {x!r} y {y!r}")
        lmp.command("run 0 post no")
        v = lmp.extract_variable("A") * lmp.extract_variable("Z")
        assert lmp.extract_variable("P") == -p_cav
        assert lmp.extract_variable("gas") == pytest.approx(1 - m / (rho_cav * v), rel=1e-12)
        energy.append(lmp.extract_fix("coarse", 0, 0))
        volume.append(v)
    assert energy[1] - energy[0] == pytest.approx(p_cav * (volume[1] - volume[0]), rel=1e-9)
    assert cc.eos(m / volume[0]) < -100 * p_cav       # eqn (14) alone: far below the limit


DRYING = "fix drying all plantcell/drying states 1.0 0.8 steps 100 wall_mass fixed{extra}\n"
MINIMIZE = "fix_modify coarse energy yes\nmin_style fire\nminimize 0 1e-10 100 1000\n"


@pytest.mark.parametrize("case, message", [
    ("no coarse", "minimize (quasi-static states) needs fix plantcell/coarse"),
    ("water mass", "minimize (quasi-static states) needs 'water turgor'"),
    ("complete", "minimize: the schedule is complete (all 2 states done)"),
])
def test_quasi_static_states_are_checked(case, message):
    text = cc.ring(24, osmosis=True) + DRYING.format(
        extra=" water mass" if case == "water mass" else "")
    if case == "no coarse":
        text = text.replace("fix coarse all plantcell/coarse", "#").replace(
            "thermo_style custom step pe f_coarse v_A v_m v_P", "") + "min_style fire\n" \
            "minimize 0 1e-10 100 1000\n"
    else:
        text += MINIMIZE * (3 if case == "complete" else 1)
    pt.assert_fails(text, "Fix plantcell/drying: " + message)


@pytest.mark.parametrize("how", ["minimize", "run 0"])
def test_failure_in_a_minimize_or_the_last_evaluation_is_raised(tmp_path, how):
    """A failure a style finds inside compute() (here a wall bond across two cells) is raised
    at the next step's check; a minimize has no steps and a run's last evaluation no next step:
    both raise it too (fix plantcell/fluid's min_pre_force and post_run)."""
    t = tissue.build(rings=1, n_wall=48, sph_cells=[])
    data = tmp_path / "t7.data"
    tissue.write_data(t, data)
    from plantcell import coefficients
    coefficients.write_coefficients(t, str(data) + ".coeffs")
    a, b = next((x, y) for kind, x, y in t.bonds if kind == 2)
    run = ("fix_modify coarse energy yes\nmin_style fire\nminimize 0 1e-10 50 50\n"
           if how == "minimize" else "run 0\n")
    pt.assert_fails(
        cs.read_tissue_commands(data).replace("extra/special", "extra/bond/per/atom 2 extra/special")
        + "comm_modify vel yes\nneighbor 1e-6 bin\n"
        + "fix fluid all plantcell/fluid fluid 2 wall 1 turgor ${pc_P_T} height ${pc_Z0}\n"
        + "fix coarse all plantcell/coarse damp 0.1\nfix nve all nve\nfix 2d all enforce2d\n"
        + "timestep 2e-9\n" + f"create_bonds single/bond 1 {a} {b} special no\n" + run,
        "Bond plantcell/wall: bond")


def echoed(log, pattern):
    """The last command of a LAMMPS log that matches ``pattern`` as LAMMPS ran it (variables
    substituted: the echo of the expanded line); a match object, or None."""
    found = list(re.finditer(pattern, log, re.MULTILINE))
    return found[-1] if found else None


@pytest.mark.parametrize("shape, expected", [
    ({"rings": 1}, "fluid"),                              # hexagons: the fluid's inertia
    ({"rings": 1, "sph_cells": "1"}, "none"),             # a mixed tissue: the SPH cells' step
    ({"voronoi": 7}, "none"),                             # irregular walls: the wall's own mass
    ({"voronoi": 7, "coarse_inertia": "fluid"}, "fluid"),  # asked for
])
def test_the_shared_deck_chooses_the_coarse_inertia(tmp_path, shape, expected):
    """coarse_inertia auto (examples/common/drying.in's comment): fluid for hexagonal coarse
    tissues, none with sph_cells (the SPH cells' step) and for irregular walls (irregular61:
    2.6x the steps with it, the means within 2.2e-4); an explicit value is kept. 40 steps of
    the first state; the fix as LAMMPS ran it (its echoed command in the log)."""
    deck = pt.shared_deck(name="t", nwall=24, fluid="coarse", images="no", states="1.0",
                          nstates=1, steps=40, steady_tol=0, **shape)
    pt.run_deck_mpi(deck, tmp_path, 1, dump=None)
    fix = echoed((tmp_path / "log.lammps").read_text(),
                 r"^fix\s+coarse all plantcell/coarse .* inertia (\w+)\s*$")
    assert fix and fix.group(1) == expected


def test_the_short_schedule_is_its_four_settings(tmp_path):
    """-var schedule short runs as coarse_damp 1, steady_window 1000, transition 1000 and
    settle "0.025 first" given one by one (the coarse tissue7 at 24, five states: the same
    per-state table to the last digit); a setting given with it is kept and the others still
    apply, and its ramp, like auto's, is at most half a state (40 steps: 20)."""
    common = dict(name="t", rings=1, nwall=24, fluid="coarse", images="no")
    pt.run_deck_mpi(pt.shared_deck(schedule="short", **common), tmp_path / "preset", 1, dump=None)
    pt.run_deck_mpi(pt.shared_deck(coarse_damp=1, steady_window=1000, transition=1000,
                                   settle="0.025 first", **common), tmp_path / "each", 1, dump=None)
    assert (tmp_path / "preset" / "t.csv").read_text() == (tmp_path / "each" / "t.csv").read_text()
    pt.run_deck_mpi(pt.shared_deck(schedule="short", coarse_damp=0.5, states="1.0", nstates=1,
                                   steps=40, steady_tol=0, **common),
                    tmp_path / "kept", 1, dump=None)
    log = (tmp_path / "kept" / "log.lammps").read_text()
    assert echoed(log, r"^fix\s+coarse all plantcell/coarse damp 0\.5 ")
    assert echoed(log, r"^fix\s+drying all plantcell/drying .* settle 0\.025 first transition 20 ")


@pytest.mark.parametrize("variables, message", [
    ({"fluid": "coarse", "schedule": "fast"}, "schedule must be standard or short, got fast"),
    ({"schedule": "short"}, "schedule short is for coarse cells (fluid coarse), got fluid sph"),
    ({"fluid": "coarse", "schedule": "short", "sph_cells": "1"},
     "schedule short is for coarse cells only, got sph_cells 1"),
    ({"fluid": "coarse", "method": "quasistatic", "fresh": "run"},
     "fresh must be dynamic or minimize, got run"),
    ({"fluid": "coarse", "method": "static"}, "method must be dynamic or quasistatic, got static"),
    ({"method": "quasistatic"},
     "method quasistatic is for coarse cells (fluid coarse), got fluid sph"),
    ({"fluid": "coarse", "method": "quasistatic", "sph_cells": "1"},
     "method quasistatic is for coarse cells only, got sph_cells 1"),
    ({"fluid": "coarse", "method": "quasistatic", "water": "mass"},
     "method quasistatic needs water turgor, got water mass"),
])
def test_the_shared_deck_refuses_a_bad_schedule(tmp_path, variables, message):
    deck = pt.shared_deck(name="t", rings=1, nwall=24, images="no", **variables)
    with pytest.raises(RuntimeError) as failed:
        pt.run_deck_mpi(deck, tmp_path, 1, dump=None)
    assert "drying.in: " + message in str(failed.value)
