"""Scenes shared by the tests (tests/python) and the benchmarks (bench/): LAMMPS input text
and the set-up around it, run through :mod:`plantcell.testing`.

wall      units (SI / micro), the Table 1 wall and its law, rings of wall particles, boxes,
          the pressurized ring (pure text)
styles    one small moving scene per force style, for the standard checks (pure text)
contact   two turgid rings pressed together (cell-cell contact)
cell      a cell or tissue from the builder, the single-cell deck, the shared drying deck
sph       a periodic fluid box (si / micro), a lone particle, the Morris et al. (1997)
          Poiseuille flow

    from plantcell.scenes import wall as scenes
    from plantcell.scenes import cell as cs
"""
