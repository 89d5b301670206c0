"""fix plantcell/osmosis: water exchange of every cell through its wall, eqn (19): a single
cell (the tools' builder, the single-cell example deck) takes up water until its mean pressure
is the turgor, with the mass bookkeeping exact and the diameter the wall law's; bad input.
"""

import re

import pytest

from plantcell import testing as pt
from plantcell.scenes import cell as cs
from plantcell.scenes import sph as ss


def test_single_cell_inflates_to_turgor(lmp, tmp_path):
    """Reduced resolution (48 wall + 147 fluid particles, dt 4 ns, 40,000 steps): steady mean
    pressure within 2 % of P_T, density deviation below 0.1 %, no leaks, mass bookkeeping
    exact, diameter within 0.5 % of the hoop balance of the wall law."""
    data, _ = cs.make_cell(tmp_path, n_wall=48)
    cs.run_cell(lmp, data, steps=40000, dt=4e-9)
    p_mean = pt.fluid_value(lmp, "pressure")
    assert p_mean == pytest.approx(200e3, rel=0.02)
    assert pt.fluid_value(lmp, "deviation") < 1e-3
    assert pt.fluid_value(lmp, "leaks") == 0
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


OSMOSIS_BAD = [
    ("", "keyword 'permeability' (L_p) is required"),
    ("permeability -1", "permeability L_p must be >= 0, got -1"),
    ("permeability 0 osmotic 1e5", "osmotic potential Pi must be <= 0, got 100000"),
    ("permeability 0 area sides", "area must be total or lateral, got 'sides'"),
    ("permeability 0 colour red", "unknown keyword 'colour'"),
    ("permeability", "keyword 'permeability' needs a value"),
    ("permeability 0 floor low", "floor must be a finite number, got 'low'"),
]


@pytest.mark.parametrize("extra,message", OSMOSIS_BAD, ids=[m[:40] for _, m in OSMOSIS_BAD])
def test_bad_osmosis_input(extra, message):
    setup = ss.lone_particle() + "fix fl all plantcell/fluid fluid 1 height 1e-4\n"
    out = pt.assert_fails(f"fix o all plantcell/osmosis {extra}", message, setup=setup)
    assert "Fix plantcell/osmosis:" in out


def test_osmosis_needs_the_fluid_fix():
    pt.assert_fails("fix o all plantcell/osmosis permeability 0",
                    "needs fix plantcell/fluid, defined first", setup=ss.lone_particle())


def test_negative_floor_refused_with_fluid_particles():
    # suction (floor < 0) is for coarse cells: SPH fluid holds no suction (it leaves its wall)
    out = pt.assert_fails("fix o all plantcell/osmosis permeability 0 floor -1e3\nrun 0",
                          "floor -1000 < 0 needs cells without fluid particles",
                          setup=ss.fluid_box_commands(nx=4, ny=4))
    assert "Fix plantcell/osmosis:" in out
