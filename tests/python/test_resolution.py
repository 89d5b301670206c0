"""The builder's default wall laws per unit length (``--formulation length``): a dried cell's
perimeter is a property of the wall material, not of the number of wall particles.

One cell at 24 and at 48 wall particles, dried 1.0 -> 0.3 by examples/common/drying.in with
the same physical time per state. Expected: the closed form of ``plantcell.predict`` from the
parameters alone (hoop balance of eqns 2, 3, 8 and 18: the fresh stretch at P_T0, the dried
state at its turgor 0.3 P_T0) with the contraction per unit length k_wc,L of the parameter
file, one value for every N, within the issue's 0.5 % in P/P0 and A/A0 = (P/P0)^2.
With Table 1's per-element k_wc (the paper formulation) the closed form itself moves with N
by more than the tolerance (2 % at 24, 1.2 % at 48), so the check fails if the builder's
per-element values were not converted. What remains is a discretisation error of second order
(doc/Howto_plantcell.rst, "Resolution-consistent parameters").
"""

import csv

import pytest

from plantcell import params, predict
from plantcell import testing as pt

# N: (dt, steps per state)
CASES = {24: (8e-9, 30000), 48: (4e-9, 60000)}
TOL = 5e-3      # on P/P0 against the closed form: the 0.5 %


def dried_cell(tmp_path, n_wall, formulation="length"):
    dt, steps = CASES[n_wall]
    # states of fixed length, each settling a quarter (as measured in the Howto)
    deck = pt.shared_deck(name="cell", rings=0, nwall=n_wall, dt=dt, steps=steps,
                          states="1.0 0.3", nstates=2, images="no", formulation=formulation,
                          steady_tol=0, settle=0.25)
    wd = tmp_path / f"n{n_wall}-{formulation}"
    pt.run_deck_mpi(deck, wd, 1, dump=None)
    return list(csv.DictReader(open(wd / "cell.csv")))


def closed_form(n_wall, **kw):
    """P/P0 at X/X0 = 0.3 from the parameters alone: the fresh stretch from the fresh hoop
    balance at P_T0 (at X/X0 = 1 the result does not depend on the stretch passed)."""
    lam_t = predict.perimeter_ratio(1.0, 1.0, n_wall=n_wall, **kw)
    return predict.perimeter_ratio(0.3, lam_t, n_wall=n_wall, **kw)


@pytest.mark.parametrize("n_wall", sorted(CASES))
def test_dried_perimeter_follows_the_per_length_law(tmp_path, n_wall):
    rows = dried_cell(tmp_path, n_wall)
    assert int(rows[1]["leaks"]) == 0
    k_wc_l = params.read()[0]["pc_k_wc_L"]
    expect = closed_form(n_wall, k_wc_length=k_wc_l)
    per_element = closed_form(n_wall)      # Table 1's k_wc per element
    measured = float(rows[1]["P"])
    assert measured == pytest.approx(expect, rel=TOL)
    assert measured != pytest.approx(per_element, rel=TOL)    # the conversion matters at this N
    # a round cell: A/A0 = (P/P0)^2 (the fluid lattice and the wall-fluid range hold it round
    # and let the turgor act at nearly the wall's radius)
    assert float(rows[1]["A"]) == pytest.approx(expect ** 2, rel=TOL)
