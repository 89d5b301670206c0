"""Whole-wall checks with no fluid: the pressurized ring (hoop balance) and two rings in contact.

Ring: N = 96 wall particles on a circle of R0 = 75 um (Table 1 wall). A uniform internal
pressure P on a regular N-gon of circumradius R loads every particle radially with
P Z0 R sin(2 pi/N), i.e. f = P Z0 sin(2 pi/N) (x - x_cm): applied by fix addforce. The element
tension of the regular polygon in equilibrium is then T = P Z0 R cos(pi/N) (the hoop balance
F_wall(lambda) = P R Z of the continuum, with the polygon factor cos(pi/N) = 0.99946), and
lambda = R / R0. With contraction, T = F^e(lambda) + k_wc (lambda L0 - c L'0).

The ring is plantcell.scenes.wall.loaded_ring; its si vs micro check is a row of
test_style_checks.py.
"""

import math

import pytest

from plantcell import testing as pt
from plantcell.scenes import wall as scenes
from plantcell.scenes.contact import F0_C, LOAD_TURGOR, N, R0, T_P, press_rings
from plantcell.scenes.wall import SI, Z0, K_WC

def predicted_stretch(pressure, contraction=None):
    """lambda = R/R0 of the ring in equilibrium; contraction = (c, lambda_turgid) or None."""
    l0 = 2 * R0 * math.sin(math.pi / N)

    def residual(lam):
        t = scenes.wall_force(lam)
        if contraction:
            c, lam_t = contraction
            t += K_WC * l0 * (lam - c * lam_t)
        return t - pressure * Z0 * R0 * lam * math.cos(math.pi / N)
    return scenes.bisect(residual, 0.5, 1.5)


def ring(lmp, u, pressure):
    pt.run_commands(lmp, scenes.loaded_ring(u, pressure, n=N, radius=R0))


def mean_radius(lmp, u):
    lmp.command("run 0 post no")
    return lmp.extract_compute("rr", 0, 0) * u.length


def test_ring_at_turgor_matches_hoop_balance(lmp):
    ring(lmp, SI, 200e3)
    lmp.command("run 30000 post no")
    lam = mean_radius(lmp, SI) / R0
    expect = predicted_stretch(200e3)
    assert expect > 1.02                      # a visible stretch, not a trivial check
    assert lam == pytest.approx(expect, rel=5e-3)
    assert lam == pytest.approx(expect, rel=2e-4)    # what it actually reaches


def test_ring_dried_with_contraction_matches_hoop_balance(lmp):
    """Inflate at 200 kPa (X/X0 = 1), then X/X0 = 0.3 and 60 kPa: L'0 is the 200 kPa width."""
    ring(lmp, SI, 200e3)
    lmp.command("run 30000 post no")
    lam_t = mean_radius(lmp, SI) / R0
    lmp.command(f"bond_coeff 1 {scenes.wall_coeff(SI, moisture=0.3)}")
    lmp.command("variable P equal 60e3")
    lmp.command("run 30000 post no")
    lam = mean_radius(lmp, SI) / R0
    c = 1 - 0.2 / 0.9 * (1 - 0.3)
    expect = predicted_stretch(60e3, contraction=(c, lam_t))
    expect_no_contraction = predicted_stretch(60e3)
    assert expect < expect_no_contraction - 0.05    # contraction matters here
    assert lam == pytest.approx(expect, rel=5e-3)
    assert lam == pytest.approx(expect, rel=2e-4)


def test_two_rings_pressed_together_never_interpenetrate(lmp):
    """The calibrated cell-cell repulsion (r0 = T_p/2, f0_c = 1e-8 N m) keeps two rings apart
    while each contacting wall particle carries more than 10x the turgor load P L0 Z0."""
    worst, load, gap = press_rings(lmp, F0_C)
    assert worst == 0
    assert load >= 10 * LOAD_TURGOR
    assert gap > 0.3 * T_P / 2


def test_paper_cell_cell_strength_lets_rings_pass(lmp):
    """Calibration evidence: with Table 1's f0_c = 1e-10 N m the same press pushes wall
    particles of one ring into the other (README item 5: the paper's LJ strengths are too weak
    in SI units)."""
    try:
        worst, _, _ = press_rings(lmp, 1e-10, blocks=4)
    except Exception as err:     # the rings may also tear apart: bond atoms lost
        assert "missing" in str(err)
        return
    assert worst > 0
