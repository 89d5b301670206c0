/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   All per-atom state of the package in one fix property/atom, PLANTCELL_ATOM, created by the
   first style that needs it (pair_style, bond_style and angle_style commands come before
   read_data, so a data file's section can fill it: read_data ... fix PLANTCELL_ATOM NULL
   PLANTCELL_ATOM). One fix, one data-file section: LAMMPS 29Sep2021 cannot read two fix
   sections in a row. LAMMPS migrates the values with the atoms and keeps them in restart files.
     rmass                                   per-atom mass (if the atom style has none and a
                                             fluid style asks first; else fix PLANTCELL_MASS;
                                             after read_restart: as the file has it)
     d_pc_rhostar d_pc_drhostar d_pc_visc    fluid: rho*, its rate, viscosity correction
     d2_pc_forcestate 6                      fluid: the state of the last force evaluation
     i2_pcwall_key 2, d2_pcwall_L0/Lt0 2     bond plantcell/wall: L0 and L'0 per bond
     i2_pcbend_key 3, d2_pcbend_phi0 3       angle plantcell/bend: reference angle per angle,
     d2_pcbend_tag1 3, d2_pcbend_tag3 3      and the tags of its end atoms
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_ATOM_STORE_H
#define LMP_PLANTCELL_ATOM_STORE_H

namespace LAMMPS_NS {
class LAMMPS;

namespace PlantCellAtomStore {

  constexpr const char *FIX_ID = "PLANTCELL_ATOM";
  // create the fix if missing; with_mass: also per-atom masses if the atom style has none
  void ensure(LAMMPS *lmp, bool with_mass);
  // per-atom masses still 0 (atoms read or created after the masses were made) take the
  // per-type mass; with required, a missing one stops the run (collective)
  void fill_masses(LAMMPS *lmp, const char *style, bool required);

}    // namespace PlantCellAtomStore
}    // namespace LAMMPS_NS

#endif
