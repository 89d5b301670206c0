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

  // the mass change dm of every local fluid atom over dt (0 where none); false if no cell
  // exchanges at all
  bool exchange(double dt, double *dm);
  double permeability() const { return l_p0; }

  enum { COL_AC, COL_PI, COL_EXCHANGED, NCOL };

 protected:
  double l_p0, osmotic0;
  int area_total;
  class FixPlantCellFluid *fluid;
  std::vector<double> l_p, p_osmotic, area_c;
  std::vector<double> flux_local;    // exchanged on this rank since the last reduction
  std::vector<double> flux_total;    // reduced: per cell, since the start
  void resize(int ncell);
  void reduce_flux();
};

}    // namespace LAMMPS_NS

#endif
#endif
