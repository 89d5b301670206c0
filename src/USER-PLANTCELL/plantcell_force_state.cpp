/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_force_state.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "plantcell_atom_store.h"
#include "update.h"

#include <utility>

using namespace LAMMPS_NS;

enum { VX, VY, VZ, RHOSTAR, MASS, VISC };

/* ---------------------------------------------------------------------- */

void PlantCellForceState::fetch(const char *style)
{
  int flag, cols;
  index = atom->find_custom(column_name(), flag, cols);
  if (index < 0 || flag != 1 || cols != NCOL)
    error->all(FLERR, "{}: per-atom value d2_{} is missing (fix {}: do not unfix it)", style,
               column_name(), PlantCellAtomStore::FIX_ID);
}

/* ---------------------------------------------------------------------- */

void PlantCellForceState::save(const double *rhostar, const double *visc)
{
  if (in) return;    // a setup evaluating the stored state: keep it
  double **v = atom->v, **fs = atom->darray[index];
  const double *rmass = atom->rmass;
  for (int i = 0; i < atom->nlocal; i++) {
    double *s = fs[i];
    s[VX] = v[i][0];
    s[VY] = v[i][1];
    s[VZ] = v[i][2];
    s[RHOSTAR] = rhostar[i];
    s[MASS] = rmass ? rmass[i] : 0.0;
    s[VISC] = visc[i];
  }
  saved_step = update->ntimestep;
}

bool PlantCellForceState::saved_at_this_step() const
{
  return saved_step == update->ntimestep;
}

/* ---------------------------------------------------------------------- */

void PlantCellForceState::exchange(double *rhostar)
{
  double **v = atom->v, **fs = atom->darray[index];
  double *rmass = atom->rmass;
  for (int i = 0; i < atom->nlocal; i++) {
    double *s = fs[i];
    std::swap(v[i][0], s[VX]);
    std::swap(v[i][1], s[VY]);
    std::swap(v[i][2], s[VZ]);
    std::swap(rhostar[i], s[RHOSTAR]);
    if (rmass) std::swap(rmass[i], s[MASS]);
  }
}

/* ----------------------------------------------------------------------
   the correction: in, the last step's; out, the one the setup forces computed again (the
   same) stays on the atoms, and the stored one keeps the last step's for a further setup
------------------------------------------------------------------------- */

void PlantCellForceState::swap_in(double *rhostar, double *visc)
{
  exchange(rhostar);
  double **fs = atom->darray[index];
  visc_in.resize(atom->nlocal);
  for (int i = 0; i < atom->nlocal; i++) {
    visc_in[i] = fs[i][VISC];
    std::swap(visc[i], fs[i][VISC]);
  }
  comm->forward_comm();    // ghost velocities
  in = true;
}

void PlantCellForceState::swap_out(double *rhostar, double * /*visc*/)
{
  exchange(rhostar);
  double **fs = atom->darray[index];
  for (int i = 0; i < atom->nlocal && i < (int) visc_in.size(); i++) fs[i][VISC] = visc_in[i];
  in = false;
}
