/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   What fix plantcell/fluid reports of its fluid beyond the registry: per cell the mean
   pressure of eqn (14) over its fluid particles (a coarse cell's own pressure), the rms
   deviation of rho/rho0 from 1 over all fluid particles, and for the fix's vector the mean
   fluid pressure and the fluid mass. Computed only when an output asks (thermo, fix
   ave/time, Python, the drying table: all on every rank), at most once per step.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_FLUID_STATISTICS_H
#define LMP_PLANTCELL_FLUID_STATISTICS_H

#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {

class PlantCellRegistry;

class PlantCellFluidStatistics : protected Pointers {
 public:
  explicit PlantCellFluidStatistics(class LAMMPS *lmp) : Pointers(lmp) {}

  void resize(int ncell) { p_mean.resize(ncell + 1, 0.0); }
  // the per-cell means and the rms at this step (collective; nothing if done at this step)
  // from the fluid atoms' rho* (fluid type ftype, eqn 14 with rho0, K)
  void compute(const PlantCellRegistry &cells, const double *rhostar, int ftype, double rho0,
               double k);
  double mean_pressure(int c) const { return p_mean[c]; }
  double density_rms() const { return rms_density; }
  // of the last compute(): the mean pressure of the fluid particles, and the fluid mass
  double fluid_pressure(const PlantCellRegistry &cells) const;
  double fluid_mass(const PlantCellRegistry &cells) const;

 private:
  std::vector<double> p_mean;
  double rms_density = 0.0;
  bigint stats_step = -1;
};

}    // namespace LAMMPS_NS

#endif
