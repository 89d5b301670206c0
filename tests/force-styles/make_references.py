#!/usr/bin/env python3
"""Test system and reference numbers for LAMMPS' force-style harness on the PLANTCELL styles.

    make_references.py write  [--harness DIR] [--only NAME ...]   data files, *-state*.in, YAMLs
    make_references.py check  [--harness DIR] [--only NAME ...]   recompute, compare with the YAMLs

(--only: these cases, e.g. pair-plantcell_segment; write then leaves the other YAML files, and
their date_generated, as they are.)

The reference numbers do not come from the PLANTCELL C++ code, except for plantcell/sph:

* plantcell/pectin: LAMMPS' stock bond_style harmonic with K = k_pectin/2, r0 = T_p on the same
  system, run by the harness' own generator (test_bond_style -g) in DIR (the build folder
  tests/force-styles); the numpy model below must agree with it.
* plantcell/wall, plantcell/bend, plantcell/lj, plantcell/segment: the formulas of doc/*.rst
  written out in numpy in reference_models.py (forces from the analytic gradient, checked
  against central differences of the energy; the wall energy by 48-point Gauss-Legendre
  quadrature of the force), and the 4 steps of
  fix nve that the harness runs integrated here with LAMMPS' velocity Verlet (the damping of
  plantcell/wall sees the half-step velocities, as in LAMMPS).
* plantcell/sph (with fix plantcell/fluid, units si, on data.cells2d): the harness generator
  (test_pair_style -g) in DIR on the current code writes the numbers (write needs --harness);
  write and check compare them with reference_models.SPH, the eqns of doc/pair_plantcell_sph.rst
  and doc/fix_plantcell_fluid.rst in numpy (rho* half steps, the viscosity correction of the
  previous evaluation, velocity Verlet). check needs no harness for it; it also compares
  sph-state.in (the step-0 fluid state the YAML includes) with SPH_STATE.

Units lj (plantcell/sph: si, which fix plantcell/fluid requires; O(1) numbers). Two 6-particle
wall rings (molecules 1 and 2, type 1) with two fluid particles each (type 2); ring bonds
(types 1, 2), ring angles (types 1, 2) and two angles of type 3 between fluid particles that
share their centre atom 14. data.cells3d has out-of-plane displacements and velocities;
data.cells2d is the same system in the plane (angle_style plantcell/bend and pair_style
plantcell/sph need 2d).
data.cells3d-segment (pair_style plantcell/segment) has the same particles and topology with the
two rings side by side, flat side to flat side and offset, so that wall particles meet the
other wall's segments in their middle and at their ends (t = 0 and 1, both segments of a
corner), all within r0 but no closer than the 0.9 r0 the style refuses at a run's first step.
"""

import argparse
import datetime
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

from reference_models import LJ, MASS, SPH, Bend, Pectin, Segment, Wall, check_gradient, run

HERE = os.path.dirname(os.path.abspath(__file__))
BOX3 = ((-3.0, 6.6), (-3.5, 3.5), (-3.0, 3.0))
BOX2 = ((-3.0, 6.6), (-3.5, 3.5), (-0.5, 0.5))


# ---------------------------------------------------------------------------------------------
# the system

def system(dim):
    rng = np.random.default_rng(20211929)
    pos, mol, typ = [], [], []
    for centre, sense, m in (((0.0, 0.0), +1, 1), ((2.7, 0.0), -1, 2)):
        for k in range(6):
            th = math.radians(60.0 * k) if sense > 0 else math.radians(180.0 - 60.0 * k)
            pos.append([centre[0] + math.cos(th), centre[1] + math.sin(th), 0.0])
            mol.append(m)
            typ.append(1)
    fluid = [(-0.3, 0.2, 1), (0.25, -0.25, 1), (2.45, 0.3, 2), (2.95, -0.2, 2)]
    for x, y, m in fluid:
        pos.append([x, y, 0.0])
        mol.append(m)
        typ.append(2)
    x = np.array(pos)
    n = len(x)
    x[:, :2] += rng.uniform(-0.08, 0.08, (n, 2))
    dz = rng.uniform(-0.12, 0.12, n)
    v = np.zeros((n, 3))
    v[:, :2] = rng.normal(0.0, 0.6, (n, 2))
    vz = rng.normal(0.0, 0.4, n)
    if dim == 3:
        x[:, 2] = dz
        v[:, 2] = vz
    x = np.round(x, 6)
    v = np.round(v, 6)
    bonds, angles = topology()
    return dict(x=x, v=v, mol=np.array(mol), type=np.array(typ), bonds=bonds, angles=angles,
                box=BOX3 if dim == 3 else BOX2, dim=dim)


def topology():
    """ring bonds (types 1, 2), ring angles (types 1, 2) and the two type 3 angles"""
    bonds = []
    for base, btype in ((0, 1), (6, 2)):
        for k in range(6):
            i, j = base + k + 1, base + (k + 1) % 6 + 1
            bonds.append((btype, min(i, j), max(i, j)))
    angles = []
    for base, atype in ((0, 1), (6, 2)):
        for k in range(6):
            angles.append((atype, base + (k - 1) % 6 + 1, base + k + 1, base + (k + 1) % 6 + 1))
    # two angles with the same centre atom 14 (each atom still in at most 3 angles, the
    # documented limit): each must keep a reference of its own
    angles.append((3, 13, 14, 15))
    angles.append((3, 15, 14, 16))
    return bonds, angles


SEGMENT_GAP, SEGMENT_DY = 0.5, 0.15


def segment_system():
    """data.cells3d-segment: the system of system(3) (16 particles, same molecules, types and
    topology) for pair_style plantcell/segment. Ring 1 (counter-clockwise from 30 deg) turns its
    closing segment 6-1 to +x; ring 2 (clockwise from 210 deg), SEGMENT_GAP further and
    SEGMENT_DY higher, its segment 7-8 to -x. Small perturbations (0.01 in the plane, 0.03 out
    of it), velocities as in system() plus 0.8 towards the other cell."""
    rng = np.random.default_rng(20211929)
    h = math.cos(math.radians(30.0))
    cx, dy = 2.0 * h + SEGMENT_GAP, SEGMENT_DY
    pos, mol, typ = [], [], []
    for k in range(6):
        th = math.radians(30.0 + 60.0 * k)
        pos.append([math.cos(th), math.sin(th), 0.0])
        mol.append(1)
        typ.append(1)
    for k in range(6):
        th = math.radians(210.0 - 60.0 * k)
        pos.append([cx + math.cos(th), dy + math.sin(th), 0.0])
        mol.append(2)
        typ.append(1)
    for x, y, m in ((-0.3, 0.2, 1), (0.25, -0.25, 1), (cx - 0.25, dy + 0.3, 2),
                    (cx + 0.3, dy - 0.2, 2)):
        pos.append([x, y, 0.0])
        mol.append(m)
        typ.append(2)
    x = np.array(pos)
    n = len(x)
    x[:, :2] += rng.uniform(-0.01, 0.01, (n, 2))
    x[:, 2] = rng.uniform(-0.03, 0.03, n)
    v = np.zeros((n, 3))
    v[:, :2] = rng.normal(0.0, 0.6, (n, 2))
    v[:, 2] = rng.normal(0.0, 0.4, n)
    v[:, 0] += np.where(np.array(mol) == 1, 0.8, -0.8)
    bonds, angles = topology()
    return dict(x=np.round(x, 6), v=np.round(v, 6), mol=np.array(mol), type=np.array(typ),
                bonds=bonds, angles=angles, box=BOX3, dim=3,
                layout="rings side by side for plantcell/segment")


def write_data(path, s):
    n = len(s["x"])
    layout = f", {s['layout']}" if "layout" in s else ""
    lines = [f"PLANTCELL force-style harness system ({s['dim']}d{layout}), by make_references.py",
             "",
             f"{n} atoms", "2 atom types", f"{len(s['bonds'])} bonds", "2 bond types",
             f"{len(s['angles'])} angles", "3 angle types", ""]
    for (lo, hi), ax in zip(s["box"], "xyz"):
        lines.append(f"{lo} {hi} {ax}lo {ax}hi")
    lines += ["", "Masses", ""] + [f"{t} {MASS[t]}" for t in (1, 2)]
    lines += ["", "Atoms # angle", ""]
    for i in range(n):
        xi = s["x"][i]
        lines.append(f"{i + 1} {s['mol'][i]} {s['type'][i]} {xi[0]!r} {xi[1]!r} {xi[2]!r}")
    lines += ["", "Velocities", ""]
    for i in range(n):
        vi = s["v"][i]
        lines.append(f"{i + 1} {vi[0]!r} {vi[1]!r} {vi[2]!r}")
    lines += ["", "Bonds", ""] + [f"{k + 1} {t} {i} {j}" for k, (t, i, j) in enumerate(s["bonds"])]
    lines += ["", "Angles", ""] + [f"{k + 1} {t} {i} {j} {l}"
                                   for k, (t, i, j, l) in enumerate(s["angles"])]
    with open(path, "w") as fp:
        fp.write("\n".join(lines) + "\n")


# ---------------------------------------------------------------------------------------------
# the cases

PECTIN = {1: (30.0, 0.95), 2: (50.0, 1.1)}
WALL = {1: dict(G=2.0, Z0=1.5, T0=0.5, gamma=0.3, k_wc=0.8, beta=0.5, a=0.2, b=0.9, moisture=0.6),
        2: dict(G=1.0, Z0=1.0, T0=1.2, gamma=0.15, k_wc=1.5, beta=0.2, a=0.3, b=0.8, moisture=1.0)}
L0_FACTOR = [0.95, 1.04, 0.9, 1.08, 0.97, 1.02]
BEND = {1: (0.5, 10.0), 2: (0.8, "straight"), 3: (0.3, 170.0)}
BEND_CAPTURE = {1: (0.5, "capture"), 2: (0.8, "capture"), 3: (0.3, "capture")}
# pair plantcell/segment: f0, r0, L; wall-wall only (a ring is a cell's particles of the types
# the style acts on, so the fluid type must be 'none'). r0: the closest contact at 0.906 r0
SEGMENT = {(1, 1): (2.0, 0.538, 1.5), (1, 2): None, (2, 2): None}
# pair plantcell/sph on data.cells2d (units si: fix plantcell/fluid takes si or micro only; the
# numbers are O(1)): fluid type 2, no wall type (Z = Z0, D/D0 = 1). h0 = 1.2: the two fluid
# pairs of each cell at S = 0.65 and 0.55, and atoms 14 (cell 1) and 15 (cell 2) at S = 1.93,
# inside the kernel's support but in different cells (no force)
SPH_COEFF = dict(rho0=0.8, K=2.0, mu=0.1, h0=1.2)
SPH_FIX = dict(z0=1.5, turgor=0.5)
# per fluid atom: mass, rho* (= Z rho: rho/rho0 = 1.03, 0.98, 1.01, 0.97) and the viscosity
# correction of the step-0 forces; short decimals, exact through a data file (6 digits)
SPH_STATE = {13: (0.45, 1.236, 1.3), 14: (0.55, 1.176, 0.8), 15: (0.5, 1.212, 1.1),
             16: (0.6, 1.164, 0.6)}
LJ_TERMS = {(1, 1): [("repulsive", 1.0, 1.1, None, "same"), ("repulsive", 2.0, 0.9, None, "other")],
            (1, 2): [("repulsive", 0.5, 0.8, None, "same"), ("attractive", 1.0, 0.8, 1.3, "same"),
                     ("repulsive", 0.05, 2.5, None, "other")],
            (2, 2): [("repulsive", 0.3, 0.7, None, "any")]}


def wall_state(s):
    """per-bond L0 (short decimals, exact through any data file) and L'0: type 2 preset,
    type 1 left to capture (X/X0 = 0.6 < 1)"""
    st = {}
    for k, (t, i, j) in enumerate(s["bonds"]):
        r = np.linalg.norm(s["x"][i - 1] - s["x"][j - 1])
        L0 = round(r * L0_FACTOR[k % 6], 4)
        Lt0 = round(r * 0.93, 4) if t == 2 else 0.0
        st[(i, j)] = (L0, Lt0)
    return st


def write_wall_state(path, s, st, both=True):
    """set commands for the documented per-bond arrays: a copy on both atoms of each bond (as a
    newton_bond off run keeps it), or on the first atom of the Bonds line only (newton_bond on)"""
    per_atom = {}
    for (i, j), (L0, Lt0) in st.items():
        per_atom.setdefault(i, []).append((j, L0, Lt0))
        if both:
            per_atom.setdefault(j, []).append((i, L0, Lt0))
    where = "both atoms of each bond" if both else "the first atom of each bond only"
    lines = ["# per-bond state of bond_style plantcell/wall for data.cells3d (make_references.py):",
             f"# L0 and L'0 (0 = capture at the first step with X/X0 < 1) on {where}"]
    for a in sorted(per_atom):
        words = [f"set atom {a}"]
        for slot, (p, L0, Lt0) in enumerate(per_atom[a], start=1):
            words.append(f"i2_pcwall_key[{slot}] {p} d2_pcwall_L0[{slot}] {L0!r} "
                         f"d2_pcwall_Lt0[{slot}] {Lt0!r}")
        lines.append(" ".join(words))
    with open(path, "w") as fp:
        fp.write("\n".join(lines) + "\n")


def write_sph_state(path):
    """set commands for the fluid's per-atom state at step 0 (sph-state.in): masses and rho*
    where the data file has none (data.cells2d), the viscosity correction also after the
    harness' read_data (the data file holds the one measured at the end of step 0)"""
    lines = ["# per-atom state of pair plantcell/sph + fix plantcell/fluid at step 0 for",
             "# data.cells2d (make_references.py). sph_set (pair-plantcell_sph.yaml):",
             "# none = read from data.cells2d, which has no PLANTCELL_ATOM section: masses",
             "# and rho* here; PLANTCELL_ATOM = read from the harness' data file, which has",
             "# them (exact, short decimals) and the correction measured at the end of step 0,",
             "# not the one the step-0 forces used: that is set again."]
    sets = [f'"set atom {a} mass {m!r} d_pc_rhostar {r!r}"' for a, (m, r, _) in SPH_STATE.items()]
    lines.append('if "${sph_set} == none" then &')
    lines += [f"  {s} &" for s in sets[:-1]] + [f"  {sets[-1]}"]
    lines += [f"set atom {a} d_pc_visc {c!r}" for a, (_, _, c) in SPH_STATE.items()]
    with open(path, "w") as fp:
        fp.write("\n".join(lines) + "\n")


def fmt_coeff_wall(t):
    c = WALL[t]
    return (f"{t} {c['G']} {c['Z0']} {c['T0']} {c['gamma']} {c['k_wc']} beta {c['beta']} "
            f"a {c['a']} b {c['b']} moisture {c['moisture']}")


def fmt_bend(t, coeff):
    kb, ref = coeff[t]
    return f"{t} {kb}" + ("" if ref == "capture" else f" reference {ref}")


def fmt_lj(key):
    words = [f"{key[0]} {key[1]}"]
    for b, f0, r0, rc, cells in LJ_TERMS[key]:
        words.append(f"{b} {f0} {r0}" + (f" {rc}" if b == "attractive" else "") + f" cells {cells}")
    return " ".join(words)


def fmt_segment(key):
    c = SEGMENT[key]
    return f"{key[0]} {key[1]} " + ("none" if c is None else " ".join(map(str, c)))


def cases():
    s3, s2, sseg = system(3), system(2), segment_system()
    st = wall_state(s3)
    # common harness keys: pre_commands select what in.cells does (see README.md)
    out = {}
    out["bond-plantcell_pectin"] = dict(
        kind="bond", style="plantcell/pectin", system=s3, model=Pectin(s3, PECTIN),
        coeff=[f"{t} {k} {tp}" for t, (k, tp) in PECTIN.items()],
        prerequisites=["atom angle", "bond plantcell/pectin"],
        pre=["variable tested index bond"], post=[],
        equilibrium=[PECTIN[t][1] for t in (1, 2)],
        extract=["k_pectin 1", "T_p 1"], skip=[],
        stock=dict(style="harmonic", prerequisite="bond harmonic",
                   coeff=[f"{t} {0.5 * k!r} {tp}" for t, (k, tp) in PECTIN.items()]),
        source="stock bond_style harmonic (K = k/2) run by the harness generator")
    wall_common = dict(
        kind="bond", system=s3, coeff=[fmt_coeff_wall(t) for t in (1, 2)],
        prerequisites=["atom angle", "bond plantcell/wall"],
        post=["comm_modify vel yes",
              # not in single() (4 atoms of its own) nor after read_restart (state restored
              # from the restart file; the fix reappears at the next run)
              'if "$(count(all)) > 4 && ($(is_defined(fix,PLANTCELL_ATOM)) || '
              '$(is_defined(fix,PLANTCELL_WALL)))" then "include ${input_dir}/wall-state.in"'],
        # the harness' single() system captures L0 = sqrt(1.5); equilibrium = 1.5 max L0
        equilibrium=[1.5 * math.sqrt(1.5)] * 2,
        extract=[f"{n} 1" for n in
                 ("G", "Z0", "T0", "gamma", "k_wc", "beta", "a", "b", "moisture")],
        # damping makes the force velocity dependent: no energy derivative (4Feb2025 numdiff)
        skip=["numdiff"], source="numpy: eqns (2)-(4), (8), velocity Verlet")
    out["bond-plantcell_wall"] = dict(
        wall_common, style="plantcell/wall", model=Wall(s3, WALL, st),
        pre=["variable tested index bond", "variable bond_style index plantcell/wall"])
    # the state on one atom per bond only (a newton-on run, or its data file): the newton off
    # stages must find it on either atom
    owner = dict(wall_common)
    owner["post"] = [p.replace("wall-state.in", "wall-state-owner.in") for p in wall_common["post"]]
    out["bond-plantcell_wall_owner"] = dict(
        owner, style="plantcell/wall", model=Wall(s3, WALL, st),
        pre=["variable tested index bond", "variable bond_style index plantcell/wall"])
    out["bond-plantcell_wall_full"] = dict(
        wall_common, style="plantcell/wall damping full", model=Wall(s3, WALL, st, "full"),
        pre=["variable tested index bond",
             "variable bond_style index 'plantcell/wall damping full'"])
    bend_common = dict(
        kind="angle", system=s2, prerequisites=["atom angle", "angle plantcell/bend"],
        post=[], extract=["k_b 1"], skip=[],
        skip_newer=(["single"], "later LAMMPS: create_atoms single in 2-d needs z = 0, "
                                "the harness' single() puts atoms at z = 0.4"))
    out["angle-plantcell_bend"] = dict(
        bend_common, style="plantcell/bend", model=Bend(s2, BEND),
        coeff=[fmt_bend(t, BEND) for t in (1, 2, 3)],
        pre=["variable tested index angle", "variable cells index 2d", "dimension 2",
             "variable angle_style index plantcell/bend"],
        equilibrium=[math.pi - (0.0 if BEND[t][1] == "straight" else math.radians(BEND[t][1]))
                     for t in (1, 2, 3)],
        source="numpy: eqn (7), gradient checked by central differences, velocity Verlet")
    out["angle-plantcell_bend_capture"] = dict(
        bend_common, style="plantcell/bend", model=Bend(s2, BEND_CAPTURE),
        coeff=[fmt_bend(t, BEND_CAPTURE) for t in (1, 2, 3)],
        # data stage: drop the written references (29Sep2021 writes them with 6 digits, 4Feb2025
        # not at all), so the style captures them again at the same positions
        pre=["variable tested index angle", "variable cells index 2d", "dimension 2",
             "variable angle_style index plantcell/bend",
             "variable data_unfix index yes"],
        equilibrium=[math.pi] * 3,
        source="numpy: as plantcell_bend, each angle's reference = its own shape at step 0")
    out["pair-plantcell_lj"] = dict(
        kind="pair", style="plantcell/lj", system=s3, model=LJ(s3, LJ_TERMS),
        coeff=[fmt_lj(k) for k in ((1, 1), (1, 2), (2, 2))],
        prerequisites=["atom angle", "pair plantcell/lj"],
        pre=["variable tested index pair"], post=[], extract=[], skip=[],
        source="numpy: eqns (5)-(6), (23), special_bonds 0.5/0.75/1.0, velocity Verlet")
    out["pair-plantcell_segment"] = dict(
        kind="pair", style="plantcell/segment", system=sseg, model=Segment(sseg, SEGMENT),
        coeff=[fmt_segment(k) for k in ((1, 1), (1, 2), (2, 2))],
        prerequisites=["atom angle", "pair plantcell/segment"],
        # the style requires newton on (doc): the harness skips its newton-off comparisons when
        # the input forces newton_pair on, as here in every stage
        pre=["variable tested index pair", "variable cells index 3d-segment",
             "variable newton_pair delete", "variable newton_pair index on"],
        post=[], extract=[], skip=[],
        notes=["the style requires 'newton on': pre_commands force newton_pair on, so the",
               "harness skips the newton-off half of 'plain'; no single() (the harness skips",
               "that stage)"],
        source="numpy: doc/pair_plantcell_segment.rst (eqn 23 on the distance to the nearest "
               "point of each segment), velocity Verlet")
    sph_model = SPH(s2, SPH_COEFF, 2, SPH_FIX["z0"], SPH_FIX["turgor"], SPH_STATE)
    out["pair-plantcell_sph"] = dict(
        kind="pair", style="plantcell/sph", system=s2, model=sph_model,
        coeff=["1 1 none", "1 2 none",
               "2 2 " + " ".join(repr(SPH_COEFF[k]) for k in ("rho0", "K", "mu", "h0"))],
        prerequisites=["atom angle", "pair plantcell/sph", "fix plantcell/fluid"],
        pre=["variable tested index pair", "variable cells index 2d", "dimension 2",
             "variable units index si"],
        # what the pair needs, in every stage (the harness re-runs post_commands after
        # read_restart and read_data): ghost velocities, a skin for the fix's motion check (the
        # si default is 1 mm) and fix plantcell/fluid. sph_set: PLANTCELL_ATOM not yet defined =
        # after read_restart (which restores the state exactly; the fix swaps in the saved
        # state of the step-0 force evaluation), else the data_fix of in.cells: none (init
        # stages) or PLANTCELL_ATOM (the data-file stage)
        post=["comm_modify vel yes", "neighbor 0.3 bin",
              'if "$(is_defined(fix,PLANTCELL_ATOM))" then "variable sph_set string ${data_fix}" '
              'else "variable sph_set string restart"',
              f"fix fluid all plantcell/fluid fluid 2 height {SPH_FIX['z0']!r} "
              f"turgor {SPH_FIX['turgor']!r}",
              'if "${sph_set} != restart" then "include ${input_dir}/sph-state.in"'],
        extract=["rho0 2", "K 2", "mu 2", "h0 2"], skip=[], energy=False,
        skip_newer=(["single"], "later LAMMPS: create_atoms single in 2-d needs z = 0, "
                                "the harness' single() puts atoms at z = 0.4"),
        generated=True,     # references: the harness generator on this case (write mode)
        notes=["init/run numbers: the harness' generator (test_pair_style -g) on the current",
               "code, checked by make_references.py against reference_models.SPH (numpy, the",
               "eqns of the docs, rho* and the viscosity correction over the 4 steps).",
               "post_commands: fix plantcell/fluid in every stage; sph-state.in sets the",
               "step-0 fluid state (all of it on data.cells2d, the correction after the",
               "harness' read_data); nothing after read_restart (restored exactly).",
               "single: the harness' atoms are types 1, 2 in molecules 1, 2, which the style",
               "never couples: it compares zero forces (passes, checks no SPH force)"],
        source="harness generator, checked against numpy: doc/pair_plantcell_sph.rst eqns "
               "(10)-(12), (14), (16), doc/fix_plantcell_fluid.rst")
    return out, s3, s2, st, sseg


# ---------------------------------------------------------------------------------------------
# YAML in the layout of the harness' generator

EPSILON = {"bond-plantcell_pectin": 5e-14, "pair-plantcell_lj": 5e-13,
           "pair-plantcell_segment": 5e-13, "pair-plantcell_sph": 5e-13}
DEFAULT_EPSILON = 2e-13


def block(lines):
    return "! |\n" + "".join(f"  {l}\n" for l in lines) if lines else '! ""\n'


def fblock(F):
    return "! |2\n" + "".join(f"  {i + 1:3d} {f[0]:23.16e} {f[1]:23.16e} {f[2]:23.16e}\n"
                              for i, f in enumerate(F))


def sblock(W):
    return "! |2-\n  " + " ".join(f"{w:23.16e}" for w in W) + "\n"


def yaml_text(name, c, init, final, version):
    kind = c["kind"]
    eps = EPSILON.get(name, DEFAULT_EPSILON)
    y = ["---\n", f"# reference numbers: {c['source']} (make_references.py)\n"]
    y += [f"# {line}\n" for line in c.get("notes", [])]
    if c.get("skip_newer"):
        tests, why = c["skip_newer"]
        y.append(f"# skip_tests_after_20210929: {' '.join(tests)} ({why})\n")
    y += [f"lammps_version: {version}\n",
          f"date_generated: {datetime.date.today().isoformat()}\n",
          f"epsilon: {eps:g}\n",
          f"skip_tests: {' '.join(c['skip'])}\n",
          "prerequisites: " + block(c["prerequisites"]),
          "pre_commands: " + block(c["pre"]),
          "post_commands: " + block(c["post"]),
          "input_file: in.cells\n",
          f"{kind}_style: {c['style']}\n",
          f"{kind}_coeff: " + block(c["coeff"])]
    if kind != "pair":
        y.append("equilibrium: " + " ".join([str(len(c["equilibrium"]))] +
                                            [f"{e!r}" for e in c["equilibrium"]]) + "\n")
    y.append("extract: " + block(c["extract"]))
    y.append(f"natoms: {len(c['system']['x'])}\n")
    ekey = ("init_vdwl", "run_vdwl") if kind == "pair" else ("init_energy", "run_energy")
    y.append(f"{ekey[0]}: {init[0]!r}\n")
    if kind == "pair":
        y.append("init_coul: 0\n")
    y.append("init_stress: " + sblock(init[2]))
    y.append("init_forces: " + fblock(init[1]))
    y.append(f"{ekey[1]}: {final[0]!r}\n")
    if kind == "pair":
        y.append("run_coul: 0\n")
    y.append("run_stress: " + sblock(final[2]))
    y.append("run_forces: " + fblock(final[1]))
    y.append("...\n")
    return "".join(y)


def stock_reference(name, c, harness, version):
    """run the stock style through the harness generator; returns init and run tuples"""
    stock = c["stock"]
    spec = dict(c, style=stock["style"], coeff=stock["coeff"],
                prerequisites=["atom angle", stock["prerequisite"]])
    return generated_reference(name, spec, harness, version)


def generated_reference(name, spec, harness, version):
    """the harness generator (test_<kind>_style -g) on the case spec; init and run tuples"""
    import yaml
    c = spec
    with tempfile.TemporaryDirectory() as tmp:
        dummy = (0.0, np.zeros_like(c["system"]["x"]), np.zeros(6))
        src = os.path.join(tmp, "stock.yaml")
        with open(src, "w") as fp:
            fp.write(yaml_text(name, spec, dummy, dummy, version))
        out = os.path.join(tmp, "generated.yaml")
        exe = os.path.join(harness, f"test_{c['kind']}_style")
        subprocess.run([exe, src, "-g", out], cwd=tmp, check=True, stdout=subprocess.DEVNULL)
        with open(out) as fp:
            g = yaml.safe_load(fp)

    def forces(text):
        rows = [list(map(float, l.split()[1:])) for l in text.strip().splitlines()]
        return np.array(rows)

    def stress(text):
        return np.array(list(map(float, text.split())))

    ek = "vdwl" if c["kind"] == "pair" else "energy"
    init = (float(g[f"init_{ek}"]), forces(g["init_forces"]), stress(g["init_stress"]))
    final = (float(g[f"run_{ek}"]), forces(g["run_forces"]), stress(g["run_stress"]))
    return init, final


def compare(a, b):
    """largest relative deviation (harness rule: relative to the smaller magnitude)"""
    a, b = np.atleast_1d(np.asarray(a, float)), np.atleast_1d(np.asarray(b, float))
    div = np.minimum(np.abs(a), np.abs(b))
    diff = np.abs(a - b)
    err = np.where(div == 0.0, diff, diff / np.where(div == 0.0, 1.0, div))
    return float(err.max())


def lammps_version():
    tree = os.environ.get("PLANTCELL_LAMMPS_TREE", "")
    vh = os.path.join(tree, "src", "version.h")
    if tree and os.path.exists(vh):
        for line in open(vh):
            if "LAMMPS_VERSION " in line:
                return line.split('"')[1]
    return "29 Sep 2021"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("mode", choices=["write", "check"])
    ap.add_argument("--harness", help="folder with test_bond_style (build/tests/force-styles)")
    ap.add_argument("--only", nargs="+", metavar="NAME", help="these cases only")
    args = ap.parse_args()
    if args.harness:
        args.harness = os.path.abspath(args.harness)    # the harness runs in a scratch folder

    all_cases, s3, s2, st, sseg = cases()
    if args.only:
        unknown = set(args.only) - set(all_cases)
        if unknown:
            sys.exit(f"unknown case(s) {sorted(unknown)}; known: {sorted(all_cases)}")
        all_cases = {k: v for k, v in all_cases.items() if k in args.only}
    version = lammps_version()
    if args.mode == "write":
        write_data(os.path.join(HERE, "data.cells3d"), s3)
        write_data(os.path.join(HERE, "data.cells2d"), s2)
        write_data(os.path.join(HERE, "data.cells3d-segment"), sseg)
        write_wall_state(os.path.join(HERE, "wall-state.in"), s3, st)
        write_wall_state(os.path.join(HERE, "wall-state-owner.in"), s3, st, both=False)
        write_sph_state(os.path.join(HERE, "sph-state.in"))

    bad = 0
    if args.mode == "check" and "pair-plantcell_sph" in all_cases:
        # the fluid state that pair-plantcell_sph.yaml includes: as SPH_STATE writes it
        with tempfile.TemporaryDirectory() as tmp:
            write_sph_state(os.path.join(tmp, "sph-state.in"))
            same = open(os.path.join(tmp, "sph-state.in")).read() == \
                open(os.path.join(HERE, "sph-state.in")).read()
        bad += not same
        print(f"sph-state.in vs SPH_STATE: {'ok' if same else 'MISMATCH'}")
    for name, c in all_cases.items():
        import copy
        if c.get("energy", True):
            gerr = check_gradient(c["model"], c["system"]["x"])
            assert gerr < 1e-6, f"{name}: forces are not the gradient of the energy ({gerr:g})"
            print(f"{name}: analytic forces vs central differences of the energy: {gerr:.1e}")
        if hasattr(c["model"], "closest"):
            # pair plantcell/segment refuses a contact closer than 0.9 r0 at a run's first step
            # (the harness starts every stage from these positions)
            close = c["model"].closest(c["system"]["x"])
            ncon = len(c["model"].contacts(c["system"]["x"]))
            print(f"{name}: {ncon} contacts at step 0, the closest at {close:.4f} r0")
            assert 0.9 < close < 1.0, close
        if hasattr(c["model"], "run"):      # a model with its own integrator (pair sph)
            init, final = copy.deepcopy(c["model"]).run(c["system"])
            mom = max(np.abs(init[1].sum(axis=0)).max(), np.abs(final[1].sum(axis=0)).max())
            print(f"{name}: no energy; numpy forces sum to {mom:.1e} (third law)")
            assert mom < 1e-12 * np.abs(init[1]).max()
        else:
            init, final = run(copy.deepcopy(c["model"]), c["system"])
        if "generated" in c and args.mode == "write":
            # the references come from the harness generator on the current code; the numpy
            # model must agree with them (check mode compares the YAML with the model alone)
            if not args.harness:
                sys.exit(f"{name}: needs --harness (its references come from the harness)")
            g_init, g_final = generated_reference(name, c, args.harness, version)
            dev = max(compare(init[0], g_init[0]), compare(init[1], g_init[1]),
                      compare(init[2], g_init[2]), compare(final[0], g_final[0]),
                      compare(final[1], g_final[1]), compare(final[2], g_final[2]))
            print(f"{name}: numpy model vs harness generator: max rel. deviation {dev:.2e}")
            assert dev <= EPSILON.get(name, DEFAULT_EPSILON), dev
            init, final = g_init, g_final
        if "stock" in c:
            if not args.harness:
                sys.exit(f"{name}: needs --harness (the stock reference runs the harness)")
            s_init, s_final = stock_reference(name, c, args.harness, version)
            dev = max(compare(init[0], s_init[0]), compare(init[1], s_init[1]),
                      compare(final[1], s_final[1]), compare(final[0], s_final[0]))
            print(f"{name}: numpy model vs stock style: max rel. deviation {dev:.2e}")
            assert dev < 1e-10
            init, final = s_init, s_final
        path = os.path.join(HERE, name + ".yaml")
        if args.mode == "write":
            with open(path, "w") as fp:
                fp.write(yaml_text(name, c, init, final, version))
            print(f"wrote {path}: init energy {init[0]:.10g}, run energy {final[0]:.10g}, "
                  f"max |F| {np.abs(init[1]).max():.3g}")
        else:
            import yaml
            with open(path) as fp:
                y = yaml.safe_load(fp)
            ek = "vdwl" if c["kind"] == "pair" else "energy"
            rows = lambda t: np.array([list(map(float, l.split()[1:]))
                                       for l in t.strip().splitlines()])
            dev = max(compare(y[f"init_{ek}"], init[0]), compare(y[f"run_{ek}"], final[0]),
                      compare(rows(y["init_forces"]), init[1]),
                      compare(rows(y["run_forces"]), final[1]),
                      compare(np.array(y["init_stress"].split(), float), init[2]),
                      compare(np.array(y["run_stress"].split(), float), final[2]))
            ok = dev <= float(y["epsilon"])
            bad += not ok
            print(f"{name}: YAML vs recomputed reference: {dev:.2e} (epsilon {y['epsilon']}) "
                  f"{'ok' if ok else 'MISMATCH'}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
