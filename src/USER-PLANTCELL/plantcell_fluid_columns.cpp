/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_fluid_columns.h"

#include "atom.h"
#include "error.h"
#include "plantcell_atom_store.h"

using namespace LAMMPS_NS;

static const char *const ATOM_COLUMNS[] = {"pc_rhostar", "pc_drhostar", "pc_visc"};

/* ---------------------------------------------------------------------- */

void PlantCellFluidColumns::fetch(const char *style)
{
  int *idx[3] = {&irho, &idrho, &ivisc};
  for (int k = 0; k < 3; k++) {
    int flag, cols;
    *idx[k] = atom->find_custom(ATOM_COLUMNS[k], flag, cols);
    if (*idx[k] < 0 || flag != 1 || cols != 0)
      error->all(FLERR, "{}: per-atom value d_{} is missing (fix {}: do not unfix it)", style,
                 ATOM_COLUMNS[k], PlantCellAtomStore::FIX_ID);
  }
}

double *PlantCellFluidColumns::rhostar() const
{
  return atom->dvector[irho];
}
double *PlantCellFluidColumns::drhostar() const
{
  return atom->dvector[idrho];
}
double *PlantCellFluidColumns::visc_corr() const
{
  return atom->dvector[ivisc];
}

/* ---------------------------------------------------------------------- */

void PlantCellFluidColumns::half_step(int ftype, double dtf) const
{
  double *rs = rhostar(), *drs = drhostar();
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    if (type[i] == ftype) rs[i] += dtf * drs[i];
}

void PlantCellFluidColumns::fill_unset(int ftype, double rhostar0) const
{
  double *rs = rhostar(), *vc = visc_corr();
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != ftype) continue;
    if (rs[i] <= 0.0) rs[i] = rhostar0;
    if (vc[i] <= 0.0) vc[i] = 1.0;
  }
}

/* ---------------------------------------------------------------------- */

int PlantCellFluidColumns::pack_forward(int n, const int *list, double *buf) const
{
  const double *rs = rhostar(), *vc = visc_corr();
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = rs[list[k]];
    buf[m++] = atom->rmass[list[k]];
    buf[m++] = vc[list[k]];
  }
  return m;
}

void PlantCellFluidColumns::unpack_forward(int n, int first, const double *buf) const
{
  double *rs = rhostar(), *vc = visc_corr();
  int m = 0;
  for (int i = first; i < first + n; i++) {
    rs[i] = buf[m++];
    atom->rmass[i] = buf[m++];
    vc[i] = buf[m++];
  }
}
