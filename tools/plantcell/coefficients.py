"""The LAMMPS include that goes with a tissue's data file (``<out>.coeffs``): the
geometry-dependent values and every coefficient line, in one of two formulations of the wall and
contact laws. Written by ``python3 -m plantcell.tissue``; the physical values come from the
parameter file (``potentials/apple.plantcell``).
"""

import pathlib

from .tissue import WALL_FLUID_RANGE, BuildError

L0_REFERENCE = 5.1545442693340670e-06   # m, wall spacing of the default cell (D0 150 um, 96 particles)
FORMULATIONS = ("length", "paper")
CONTACTS = ("particle", "segment")


def pectin_bonds_per_side(tissue):
    """Pectin bonds along one shared hexagon side: one per wall particle of the side, both
    corners included (``side / L0 + 1``)."""
    return int(round(tissue.side / tissue.spacing)) + 1


def _cells_start_in_contact(tissue, lmax):
    """Whether the particle contact's range, at least 0.65 x the longest wall element, reaches
    the pectin partners T_p apart (a tissue of more than one cell would start in contact)."""
    return tissue.ncell > 1 and 0.65 * lmax >= tissue.pectin_gap


def _longest_wall_element(tissue):
    """The longest wall bond (type 1) of a tissue, in metres."""
    p = tissue.positions
    return max(float(((p[a - 1] - p[b - 1]) ** 2).sum()) ** 0.5
               for t, a, b in tissue.bonds if t == 1)


def write_coefficients(tissue, path, formulation="length", contact=None):
    """Write the LAMMPS include that matches the data file.

    It holds the geometry-dependent values and every coefficient line; the physical values
    come from the parameter file's ``pc_*`` variables, which the deck includes first.

    formulation ``"length"`` (default): every wall and contact law is a property of the
    material or of the wall per unit length, so that refining the wall changes the error,
    not the model. The per-element coefficients are the parameter file's per-length values
    divided by this tissue's wall spacing L0 (damping gamma, eqn 4; bending k_b, eqn 7;
    contraction k_wc, eqn 8); the pectin layer's stiffness per unit length of shared wall is
    spread over the bonds of each side (eqn 22; an irregular tissue, whose ``pectin_share`` is
    set, gives every bond the same share of the shared wall). The wall-fluid contact is the
    repulsion alone (eqn 5) over the least range that holds the fluid in with a margin,
    WALL_FLUID_RANGE = 0.85 L0 for hexagons (one spacing for irregular walls, whose elements
    are up to 1.5 spacings long): it holds the fluid in; the attraction F^a (eqn 6), which
    pulls the dried wall into a zig-zag of wavelength 2 L0, is left out. The cell-cell contact
    is the paper's (eqn 23): range T_p/2, at least 0.65 L0 so that no wall particle fits
    between two of the other wall. (With fewer than 42 wall particles per cell, L0 > T_p/1.3
    puts the pectin partners inside that range: such tissues stop at once, "the cells start in
    contact", and the default contact there is 'segment'; single cells run at any
    resolution.)

    formulation ``"paper"``: Table 1's per-element values at every resolution, with the
    wall-fluid attraction (the model of
    PLANTCELL 0.1, which reproduces the paper's numbers at its 96 wall particles per cell).

    contact ``"particle"`` (default): the cell-cell repulsion acts between wall particles of
    different cells (pair plantcell/lj, range r0_c above). ``"segment"``: it acts between a wall
    particle and the nearest point of each wall segment of another cell (pair
    plantcell/segment) with the paper's range T_p/2 at every resolution, so that no particle
    passes between two of the other wall however coarse the wall; the deck must list
    ``plantcell/segment`` in its ``pair_style hybrid/overlay`` (examples/common/drying.in does,
    with ``-var contact segment``).

    In both, the LJ strengths of the parameter file are calibrated at the default wall
    spacing L0_ref; the turgor load per wall element and the LJ range both grow with the
    spacing L0, so the wall-fluid and wall-wall strengths scale with (L0/L0_ref)^2 and the
    cell-cell strength (range fixed) with L0/L0_ref.
    """
    share = getattr(tissue, "pectin_share", None)
    if contact is None:
        # the default: segments for irregular walls and for hexagonal walls so coarse that the
        # particle contact's range, at least 0.65 L0, reaches the pectin partners T_p apart
        # (below 42 wall particles per cell at the default D0 and T_p); particles otherwise
        coarse = _cells_start_in_contact(tissue, tissue.spacing)
        contact = "particle" if share is None and not coarse else "segment"
    if contact not in CONTACTS:
        raise BuildError("contact", f"contact must be one of {', '.join(CONTACTS)}, got {contact!r}")
    if formulation not in FORMULATIONS:
        raise BuildError("formulation", f"formulation must be one of {', '.join(FORMULATIONS)}, "
                                        f"got {formulation!r}")
    s = tissue.spacing
    # the longest wall element: L0 for hexagons; an irregular tissue's wall spacing varies
    # (0.5-1.5 s), and the contact ranges and the segment search must cover its longest one
    lmax = s if share is None else _longest_wall_element(tissue)
    if share is not None and contact == "particle" and _cells_start_in_contact(tissue, lmax):
        raise BuildError("contact", f"an irregular tissue's wall elements are up to {lmax:.3g} m "
                         f"long: the particle contact's range 0.65 x that reaches the pectin "
                         f"partners {tissue.pectin_gap:.3g} m apart (the cells would start in "
                         f"contact); use contact 'segment' (its default), got 'particle'")
    if share is None:
        nps = pectin_bonds_per_side(tissue)
        pectin = f"""# eqn (22): k_pectin per unit length of shared wall x side length, over the side's {nps} bonds
variable pc_k_pectin_e equal v_pc_k_pectin_L*{tissue.side!r}/{nps}
"""
    else:
        # irregular cells: the faces' shared wall over all their pectin bonds
        pectin = f"""# eqn (22): k_pectin per unit length of shared wall x the shared wall per pectin bond (m)
variable pc_k_pectin_e equal v_pc_k_pectin_L*{share!r}
"""
    if formulation == "length":
        laws = f"""# formulation 'length': wall laws per unit wall length, per element = per length / L0
variable pc_gamma_e    equal v_pc_gamma_L/v_pc_spacing    # N s/m, eqn (4) dashpot per element
variable pc_k_b_e      equal v_pc_k_b_L/v_pc_spacing      # N m,   eqn (7) moment per joint
variable pc_k_wc_e     equal v_pc_k_wc_L/v_pc_spacing     # N/m,   eqn (8) per element
{pectin}# cell-cell r0 = T_p/2 (eqn 23), but never below 0.65 L0: a wall particle must not fit through
# the gap between two particles of the other wall (coarse walls, L0 > T_p/1.3)
variable pc_r0_c       equal {max(0.5 * tissue.pectin_gap, 0.65 * lmax)!r}
"""
        # the wall-fluid range: WALL_FLUID_RANGE x L0 for hexagons (plantcell.tissue: the least
        # that holds the fluid in, with a margin); irregular walls, whose elements are up to 1.5
        # spacings long, keep one spacing
        r0_wf = f"{WALL_FLUID_RANGE!r}*v_pc_spacing" if share is None else "v_pc_spacing"
        laws += f"variable pc_r0_wf       equal {r0_wf}    # m, wall-fluid range (eqn 5)\n"
        wall_fluid = "repulsive ${pc_f0_rf_L} ${pc_r0_wf} cells same"
    else:
        laws = f"""# formulation 'paper': Table 1's per-element values at every resolution
variable pc_gamma_e    equal v_pc_gamma
variable pc_k_b_e      equal v_pc_k_b
variable pc_k_wc_e     equal v_pc_k_wc
variable pc_k_pectin_e equal v_pc_k_pectin
# cell-cell r0 = T_p/2 (eqn 23), but never below 0.65 L0: a wall particle must not fit through
# the gap between two particles of the other wall (coarse walls, L0 > T_p/1.3)
variable pc_r0_c       equal {max(0.5 * tissue.pectin_gap, 0.65 * lmax)!r}
variable pc_f0_a_L     equal v_pc_f0_a*v_pc_scale^2
variable pc_rc_a       equal v_pc_spacing*v_pc_rc_a_ratio
"""
        wall_fluid = ("repulsive ${pc_f0_rf_L} ${pc_spacing} cells same "
                      "attractive ${pc_f0_a_L} ${pc_spacing} ${pc_rc_a} cells same")
    if contact == "segment":
        # range T_p/2 at every spacing; segments searched up to 1.5 L0 (the wall bond's bound)
        cell_cell = ("pair_coeff 1 1 plantcell/lj repulsive ${pc_f0_rw_L} ${pc_r0_w} cells same\n"
                     f"pair_coeff 1 1 plantcell/segment ${{pc_f0_c_L}} {0.5 * tissue.pectin_gap!r} "
                     f"{1.5 * lmax!r}")
    else:
        cell_cell = ("pair_coeff 1 1 plantcell/lj repulsive ${pc_f0_rw_L} ${pc_r0_w} cells same "
                     "repulsive ${pc_f0_c_L} ${pc_r0_c} cells other")
    text = f"""# PLANTCELL coefficients for {tissue.ncell} cell(s), written by plantcell.tissue
# needs: the parameter file's pc_* variables (include it first); styles:
#   pair_style hybrid/overlay plantcell/sph plantcell/lj{" plantcell/segment" if contact == "segment" else ""}
#   bond_style hybrid plantcell/wall plantcell/pectin
#   angle_style plantcell/bend
variable pc_formulation string {formulation}
variable pc_contact string {contact}
variable pc_spacing equal {s!r}    # m, wall spacing L0 = fluid grid spacing
variable pc_h0      equal v_pc_h0_ratio*v_pc_spacing          # m, initial smoothing length, eqn (13)
variable pc_ncell   equal {tissue.ncell}
variable pc_scale   equal v_pc_spacing/{L0_REFERENCE!r}
variable pc_f0_rf_L equal v_pc_f0_rf*v_pc_scale^2
variable pc_f0_rw_L equal v_pc_f0_rw*v_pc_scale^2
variable pc_f0_c_L  equal v_pc_f0_c*v_pc_scale
{laws}# wall-wall within a cell (folds): 0.8 L0, so that wall neighbours (L0 apart, bonded) are not
# pushed unless compressed by 20 %; no special-bond exclusion is needed then, and the pectin
# partners feel the cell-cell repulsion below r0_c as the paper describes (section 2.4)
variable pc_r0_w    equal 0.8*v_pc_spacing

pair_coeff 2 2 plantcell/sph ${{pc_rho0}} ${{pc_K}} ${{pc_mu}} ${{pc_h0}}
{cell_cell}
pair_coeff 1 2 plantcell/lj {wall_fluid}
bond_coeff 1 plantcell/wall ${{pc_G}} ${{pc_Z0}} ${{pc_T0}} ${{pc_gamma_e}} ${{pc_k_wc_e}} &
  beta ${{pc_beta}} a ${{pc_a_wc}} b ${{pc_b_wc}}
bond_coeff 2 plantcell/pectin ${{pc_k_pectin_e}} ${{pc_T_p}}
angle_coeff 1 ${{pc_k_b_e}}
special_bonds lj 1.0 1.0 1.0
group pc_internal molecule {" ".join(str(c) for c in tissue.internal_cells())}
"""
    path = pathlib.Path(path)
    path.write_text(text)
    return path
