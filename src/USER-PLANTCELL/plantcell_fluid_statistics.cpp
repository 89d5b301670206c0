/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_fluid_statistics.h"

#include "atom.h"
#include "plantcell_registry.h"
#include "plantcell_sph_kernel.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void PlantCellFluidStatistics::compute(const PlantCellRegistry &cells, const double *rhostar,
                                       int ftype, double rho0, double k)
{
  if (stats_step == update->ntimestep) return;
  stats_step = update->ntimestep;
  const int ncell = cells.ncell(), n1 = ncell + 1;
  const auto &g = cells.geometry();
  std::vector<double> sums(n1 + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != ftype) continue;
    const tagint c = atom->molecule[i];
    const double rho = rhostar[i] / g.z[c];
    sums[c] += PlantCellSPH::pressure(rho, rho0, k, cells.schedule().turgor[c]);
    sums[n1] += (rho / rho0 - 1.0) * (rho / rho0 - 1.0);
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), n1 + 1, MPI_DOUBLE, MPI_SUM, world);
  double nf_all = 0.0;
  for (int c = 1; c <= ncell; c++) nf_all += g.nfluid[c];
  rms_density = nf_all > 0 ? sqrt(sums[n1] / nf_all) : 0.0;
  for (int c = 1; c <= ncell; c++)
    p_mean[c] = cells.is_coarse(c) ? cells.coarse().pressure[c] : sums[c] / MAX(1, g.nfluid[c]);
}

/* ---------------------------------------------------------------------- */

double PlantCellFluidStatistics::fluid_pressure(const PlantCellRegistry &cells) const
{
  const auto &g = cells.geometry();
  double psum = 0.0, nf = 0.0;
  for (int c = 1; c <= cells.ncell(); c++) {
    psum += p_mean[c] * g.nfluid[c];
    nf += g.nfluid[c];
  }
  return nf > 0 ? psum / nf : 0.0;
}

double PlantCellFluidStatistics::fluid_mass(const PlantCellRegistry &cells) const
{
  const auto &g = cells.geometry();
  double msum = 0.0;
  for (int c = 1; c <= cells.ncell(); c++) msum += g.mfluid[c];
  return msum;
}
