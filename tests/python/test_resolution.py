"""The builder's default wall laws per unit length (``--formulation length``): a dried cell's
perimeter is a property of the wall material, not of the number of wall particles.

One cell at 24 and at 48 wall particles, dried 1.0 -> 0.3 by examples/common/drying.in with
the same physical time per state. Expected: the closed form of ``plantcell.predict`` (hoop
balance of eqns 2, 3, 8 and 18 at the run's fresh stretch and pressure) with the contraction
per unit length k_wc,L of the parameter file, one value for every N. With Table 1's per-element
k_wc (the paper formulation) the closed form itself moves with N by more than the tolerance,
so the check fails if the builder's per-element values were not converted. The remaining
difference is the wall-fluid gap (about one spacing: the turgor acts on a radius smaller than
the wall's by it), a discretisation error of second order (doc/Howto_plantcell.rst,
"Resolution-consistent parameters").
"""

import csv

import pytest

from plantcell import params, predict, tissue
from plantcell import testing as pt
from plantcell.scenes import cell as cs

# N: (dt, steps per state, tolerance on P/P0 against the closed form)
CASES = {24: (8e-9, 30000, 1.5e-2), 48: (4e-9, 60000, 4e-3)}


def dried_cell(tmp_path, n_wall, formulation="length"):
    dt, steps, _ = CASES[n_wall]
    deck = (f"variable name index cell\nvariable rings index 0\nvariable nwall index {n_wall}\n"
            f"variable dt index {dt!r}\nvariable steps index {steps}\n"
            "variable states index \"1.0 0.3\"\nvariable nstates index 2\n"
            f"variable images index no\nvariable formulation index {formulation}\n"
            # states of fixed length, each settling a quarter (as measured in the Howto)
            "variable steady_tol index 0\nvariable settle index 0.25\n"
            + (cs.ROOT / "examples" / "common" / "drying.in").read_text())
    wd = tmp_path / f"n{n_wall}-{formulation}"
    pt.run_deck_mpi(deck, wd, 1, dump=None)
    rows = list(csv.DictReader(open(wd / "cell.csv")))
    fresh = [r for r in csv.DictReader(open(wd / "cell.csv.cells")) if r["state"] == "1"]
    lam_t = float(fresh[0]["P"]) / (6.0 * tissue.hexagon_side(150e-6))
    return rows, lam_t


def closed_form(rows, lam_t, n_wall, **kw):
    ref = predict.perimeter_ratio(1.0, lam_t, n_wall=n_wall, pressure=float(rows[0]["P_mean"]),
                                  **kw)
    return predict.perimeter_ratio(0.3, lam_t, n_wall=n_wall, pressure=float(rows[1]["P_mean"]),
                                   **kw) / ref


@pytest.mark.parametrize("n_wall", sorted(CASES))
def test_dried_perimeter_follows_the_per_length_law(tmp_path, n_wall):
    rows, lam_t = dried_cell(tmp_path, n_wall)
    assert int(rows[1]["leaks"]) == 0
    k_wc_l = params.read()[0]["pc_k_wc_L"]
    expect = closed_form(rows, lam_t, n_wall, k_wc_length=k_wc_l)
    per_element = closed_form(rows, lam_t, n_wall)      # Table 1's k_wc per element
    tol = CASES[n_wall][2]
    measured = float(rows[1]["P"])
    assert measured == pytest.approx(expect, rel=tol)
    assert measured != pytest.approx(per_element, rel=tol)    # the conversion matters at this N
