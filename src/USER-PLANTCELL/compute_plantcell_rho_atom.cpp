/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   compute plantcell/rho/atom: per fluid atom, column 1 the density rho = rho* / Z (eqn 15),
   column 2 the pressure P of eqn (14); 0 for atoms that are not fluid.
------------------------------------------------------------------------- */

#include "compute_plantcell_rho_atom.h"

#include "atom.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "memory.h"
#include "modify.h"
#include "plantcell_registry.h"
#include "plantcell_utils.h"
#include "update.h"

using namespace LAMMPS_NS;

static const char STYLE[] = "Compute plantcell/rho/atom";

/* ---------------------------------------------------------------------- */

ComputePlantCellRhoAtom::ComputePlantCellRhoAtom(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg), fluid(nullptr), nmax(0), values(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "{}: takes no arguments after the style, got '{}'", STYLE, arg[3]);
  peratom_flag = 1;
  size_peratom_cols = 2;
}

ComputePlantCellRhoAtom::~ComputePlantCellRhoAtom()
{
  memory->destroy(values);
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellRhoAtom::init()
{
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid) error->all(FLERR, "{}: needs fix plantcell/fluid", STYLE);
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellRhoAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(values);
    memory->create(values, nmax, 2, "plantcell/rho/atom:values");
    array_atom = values;
  }
  const double *rhostar = fluid->rhostar();
  const auto &z = fluid->cells().geometry().z;
  const int ftype = fluid->fluid_type();
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] == ftype && (atom->mask[i] & groupbit)) {
      values[i][0] = rhostar[i] / z[atom->molecule[i]];
      values[i][1] = fluid->pressure_of(i);
    } else
      values[i][0] = values[i][1] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputePlantCellRhoAtom::memory_usage()
{
  return 2.0 * nmax * sizeof(double);
}
