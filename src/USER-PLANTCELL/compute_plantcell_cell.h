/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(plantcell/cell,ComputePlantCellCell);
// clang-format on
#else

#ifndef LMP_COMPUTE_PLANTCELL_CELL_H
#define LMP_COMPUTE_PLANTCELL_CELL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputePlantCellCell : public Compute {
 public:
  ComputePlantCellCell(class LAMMPS *, int, char **);
  ~ComputePlantCellCell() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;

  // array columns 0-5 A, D, P, R, EL, C (PlantCellRegistry::Quantity order), then these
  enum { COL_X_NOMINAL = 6, COL_MOISTURE, COL_INTERNAL, COL_FLUID_MASS, NCOL };
  // vector: 0-5 means of A/A0 ... C/C0, 6-11 their standard deviations, then these
  enum { VEC_MOISTURE = 12, VEC_NINTERNAL, NVEC };

 private:
  const class PlantCellRegistry *cells;
  int nrows;
  void grow();
  void find_registry();
};

}    // namespace LAMMPS_NS

#endif
#endif
