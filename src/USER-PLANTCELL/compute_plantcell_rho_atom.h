/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(plantcell/rho/atom,ComputePlantCellRhoAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_PLANTCELL_RHO_ATOM_H
#define LMP_COMPUTE_PLANTCELL_RHO_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// Per-atom density rho = rho* / Z and pressure P of eqn (14) of the cell fluid (0 for other
// atoms), computed only on the steps an output asks for them.
class ComputePlantCellRhoAtom : public Compute {
 public:
  ComputePlantCellRhoAtom(class LAMMPS *, int, char **);
  ~ComputePlantCellRhoAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  class FixPlantCellFluid *fluid;
  int nmax;
  double **values;
};

}    // namespace LAMMPS_NS

#endif
#endif
