/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Pectin layer (middle lamella) spring between two initially adjacent wall particles of
   neighbouring cells: Karunasena et al., Soft Matter 2014, eqn (22).
------------------------------------------------------------------------- */

#include "bond_plantcell_pectin.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "plantcell_utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char STYLE[] = "Bond plantcell/pectin";

/* ---------------------------------------------------------------------- */

BondPlantCellPectin::BondPlantCellPectin(LAMMPS *_lmp) : Bond(_lmp), k_pectin(nullptr), t_p(nullptr)
{
  writedata = 1;
  reinitflag = 1;
}

/* ---------------------------------------------------------------------- */

BondPlantCellPectin::~BondPlantCellPectin()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k_pectin);
    memory->destroy(t_p);
  }
}

/* ---------------------------------------------------------------------- */

void BondPlantCellPectin::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **f = atom->f;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    const int type = bondlist[n][2];

    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);

    // eqn (22): F = -k_pectin * (r - T_p) along the bond; U = 1/2 k_pectin (r - T_p)^2
    const double dr = r - t_p[type];
    const double fbond = (r > 0.0) ? -k_pectin[type] * dr / r : 0.0;
    const double ebond = eflag ? 0.5 * k_pectin[type] * dr * dr : 0.0;

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }

    if (evflag) ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
  }
}

/* ---------------------------------------------------------------------- */

void BondPlantCellPectin::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(k_pectin, np1, "bond:k_pectin");
  memory->create(t_p, np1, "bond:T_p");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_style plantcell/pectin takes no arguments
------------------------------------------------------------------------- */

void BondPlantCellPectin::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "{}: takes no arguments, got '{}'", STYLE, arg[0]);
}

/* ----------------------------------------------------------------------
   bond_coeff N k_pectin T_p
------------------------------------------------------------------------- */

void BondPlantCellPectin::coeff(int narg, char **arg)
{
  if (narg != 3)
    error->all(FLERR, "{}: expected 3 arguments (bond type, k_pectin, T_p), got {}", STYLE, narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const double k_one = PlantCellUtils::numeric(FLERR, error, STYLE, "k_pectin", arg[1]);
  const double tp_one = PlantCellUtils::numeric(FLERR, error, STYLE, "T_p", arg[2]);
  PlantCellUtils::require_non_negative(FLERR, error, STYLE, "k_pectin", k_one);
  PlantCellUtils::require_positive(FLERR, error, STYLE, "T_p", tp_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    k_pectin[i] = k_one;
    t_p[i] = tp_one;
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "{}: bond type range '{}' selects no type", STYLE, arg[0]);
}

/* ---------------------------------------------------------------------- */

void BondPlantCellPectin::init_style()
{
  if (comm->me != 0) return;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i])
      utils::logmesg(lmp, "{}: bond type {}: k_pectin = {:.6g}, T_p = {:.6g}\n", STYLE, i,
                     k_pectin[i], t_p[i]);
}

/* ---------------------------------------------------------------------- */

double BondPlantCellPectin::equilibrium_distance(int i)
{
  return t_p[i];
}

/* ---------------------------------------------------------------------- */

void BondPlantCellPectin::write_restart(FILE *fp)
{
  fwrite(&k_pectin[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&t_p[1], sizeof(double), atom->nbondtypes, fp);
}

/* ---------------------------------------------------------------------- */

void BondPlantCellPectin::read_restart(FILE *fp)
{
  allocate();
  if (comm->me == 0) {
    utils::sfread(FLERR, &k_pectin[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &t_p[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&k_pectin[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&t_p[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

/* ---------------------------------------------------------------------- */

void BondPlantCellPectin::write_data(FILE *fp)
{
  // shortest exact representation: write_data + read_data reproduces the run bit for bit
  for (int i = 1; i <= atom->nbondtypes; i++) fmt::print(fp, "{} {} {}\n", i, k_pectin[i], t_p[i]);
}

/* ---------------------------------------------------------------------- */

double BondPlantCellPectin::single(int type, double rsq, int /*i*/, int /*j*/, double &fforce)
{
  const double r = sqrt(rsq);
  const double dr = r - t_p[type];
  fforce = (r > 0.0) ? -k_pectin[type] * dr / r : 0.0;    // eqn (22)
  return 0.5 * k_pectin[type] * dr * dr;
}

/* ---------------------------------------------------------------------- */

void *BondPlantCellPectin::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k_pectin") == 0) return (void *) k_pectin;
  if (strcmp(str, "T_p") == 0) return (void *) t_p;
  return nullptr;
}
