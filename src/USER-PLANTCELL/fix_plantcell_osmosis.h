/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/osmosis,FixPlantCellOsmosis);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_OSMOSIS_H
#define LMP_FIX_PLANTCELL_OSMOSIS_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// Water through the cell wall, eqn (19). Called by fix plantcell/fluid after its second half
// step; keeps the per-cell L_p, Pi, A_c and the mass exchanged.
class FixPlantCellOsmosis : public Fix {
 public:
  FixPlantCellOsmosis(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  double compute_scalar() override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the mass change dm of every local fluid atom over dt, applied in the same pass: m += dm
  // and rho* with it (eqn 15)
  void exchange(double dt);
  // this step's A_c and Pi of every cell (exchange() calls it; fix plantcell/coarse first)
  void update_cells();
  // the mass change over dt of the coarse cell c (fluid mass m at density rho, pressure p):
  // eqn (19) for the whole cell, the same step as for a particle (n_i = 1, m_i = m)
  double cell_mass_change(double dt, int c, double m, double rho, double p);
  double permeability() const { return l_p0; }
  double osmotic(int c) const { return p_osmotic[c]; }    // Pi_c of the last update_cells()

  enum { COL_AC, COL_PI, COL_EXCHANGED, NCOL };

 protected:
  double l_p0, osmotic0;
  double p_floor;    // 'floor': the lowest drained pressure target (-HUGE_VAL: none)
  int area_total;
  class FixPlantCellFluid *fluid;
  std::vector<double> l_p, p_osmotic, area_c;
  // exchange(): per cell A_c L_p (-1: the cell exchanges nothing)
  std::vector<double> conductance;
  std::vector<double> flux_local;    // exchanged on this rank since the last reduction
  std::vector<double> flux_total;    // reduced: per cell, since the start
  void resize(int ncell);
  void reduce_flux();
};

}    // namespace LAMMPS_NS

#endif
#endif
