/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_time_step.h"

#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "integrate.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "plantcell_compat.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

PlantCellTimeStep::PlantCellTimeStep(LAMMPS *_lmp, const char *_style, double _safety) :
    Pointers(_lmp), style(_style), factor(_safety)
{
}

/* ---------------------------------------------------------------------- */

bool PlantCellTimeStep::adjust(const PlantCellStability::Bounds &b, const char *why)
{
  const double smallest = b.smallest();
  if (!std::isfinite(smallest) || smallest <= 0.0) return false;
  const double target = factor * smallest;
  if (std::fabs(target / update->dt - 1.0) <= TOLERANCE) return false;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "{}: dt auto: step {}: dt {:.4g} -> {:.4g} = {} x the {} bound {:.4g} ({})\n",
                   style, update->ntimestep, update->dt, target, factor, b.binding(), smallest,
                   why);
  set(target);
  return true;
}

/* ----------------------------------------------------------------------
   what 'timestep' between runs, or fix dt/reset within one, does: the elapsed time is
   accumulated with the old dt first, then every style that keeps a copy of dt refreshes it
------------------------------------------------------------------------- */

void PlantCellTimeStep::set(double dt)
{
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (int i = 0; i < modify->nfix; i++) modify->fix[i]->reset_dt();
  PlantCellCompat::output_reset_dt(output);
}
