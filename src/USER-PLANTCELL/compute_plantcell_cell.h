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

  static constexpr int NCOL = 10;
  static constexpr int NVEC = 14;

 private:
  class FixPlantCellDrying *cells;
  int nrows;
  void grow();
};

}    // namespace LAMMPS_NS

#endif
#endif
