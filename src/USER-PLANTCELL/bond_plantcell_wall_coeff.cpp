/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   bond plantcell/wall, its inputs: the style setting (damping), bond_coeff with its checks,
   restart and data-file records of the coefficients, and extract() for fix adapt. The
   element's force law is in bond_plantcell_wall.cpp.
------------------------------------------------------------------------- */

#include "bond_plantcell_wall.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "plantcell_bond_store.h"
#include "plantcell_utils.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

static const char STYLE[] = "Bond plantcell/wall";

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  for (double **arr : coefficient_arrays()) memory->create(*arr, np1, "bond:plantcell/wall");
  memory->create(r_max, np1, "bond:r_max");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) {
    setflag[i] = 0;
    r_max[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   the dashpot of eqn (4): along the bond (objective) or on the full relative velocity
------------------------------------------------------------------------- */

int BondPlantCellWall::parse_damping(const char *value)
{
  if (strcmp(value, "bond") == 0) return DAMP_BOND;
  if (strcmp(value, "full") != 0)
    error->all(FLERR, "{}: damping must be bond or full, got '{}'", STYLE, value);
  return DAMP_FULL;
}

/* ----------------------------------------------------------------------
   bond_style plantcell/wall [damping bond|full]
------------------------------------------------------------------------- */

void BondPlantCellWall::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword damping needs bond or full", STYLE);
      damping = parse_damping(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (expected: damping)", STYLE, arg[iarg]);
  }
  // the per-bond state must exist before read_data, so that data files can fill it
  store->ensure_fix();
}

/* ----------------------------------------------------------------------
   bond_coeff N G Z0 T0 gamma k_wc [beta B] [a A] [b B] [moisture X] [damping bond|full]
   (damping is the style's setting; it is a coefficient keyword too because bond_style hybrid
   passes only numbers to its sub-styles' settings)
------------------------------------------------------------------------- */

void BondPlantCellWall::coeff(int narg, char **arg)
{
  if (narg < 6)
    error->all(FLERR, "{}: expected bond type, G, Z0, T0, gamma, k_wc [keywords], got {} values",
               STYLE, narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  using namespace PlantCellUtils;
  const double g_one = numeric(FLERR, error, STYLE, "G", arg[1]);
  const double z0_one = numeric(FLERR, error, STYLE, "Z0", arg[2]);
  const double t0_one = numeric(FLERR, error, STYLE, "T0", arg[3]);
  const double gamma_one = numeric(FLERR, error, STYLE, "gamma", arg[4]);
  const double kwc_one = numeric(FLERR, error, STYLE, "k_wc", arg[5]);
  require_positive(FLERR, error, STYLE, "G", g_one);
  require_positive(FLERR, error, STYLE, "Z0", z0_one);
  require_positive(FLERR, error, STYLE, "T0", t0_one);
  require_non_negative(FLERR, error, STYLE, "gamma", gamma_one);
  require_non_negative(FLERR, error, STYLE, "k_wc", kwc_one);

  double beta_one = 0.5, a_one = 0.2, b_one = 0.9, x_one = 1.0;
  for (int iarg = 6; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword '{}' needs a value", STYLE, arg[iarg]);
    const char *key = arg[iarg];
    if (strcmp(key, "beta") == 0)
      beta_one = numeric(FLERR, error, STYLE, "beta", arg[iarg + 1]);
    else if (strcmp(key, "a") == 0)
      a_one = numeric(FLERR, error, STYLE, "a", arg[iarg + 1]);
    else if (strcmp(key, "b") == 0)
      b_one = numeric(FLERR, error, STYLE, "b", arg[iarg + 1]);
    else if (strcmp(key, "moisture") == 0)
      x_one = numeric(FLERR, error, STYLE, "moisture", arg[iarg + 1]);
    else if (strcmp(key, "damping") == 0) {
      damping = parse_damping(arg[iarg + 1]);
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (expected: beta, a, b, moisture, damping)", STYLE,
                 key);
  }
  if (beta_one < 0.0 || beta_one > 1.0)
    error->all(FLERR, "{}: beta must be in [0, 1], got {}", STYLE, beta_one);
  require_non_negative(FLERR, error, STYLE, "a", a_one);
  require_positive(FLERR, error, STYLE, "b", b_one);
  if (a_one > b_one)
    error->all(FLERR, "{}: a must not exceed b, got a = {}, b = {}", STYLE, a_one, b_one);
  if (!(x_one > 0.0 && x_one <= 1.0))
    error->all(FLERR, "{}: moisture X/X0 must be in (0, 1], got {}", STYLE, x_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    g_mod[i] = g_one;
    z0[i] = z0_one;
    t0[i] = t0_one;
    gamma[i] = gamma_one;
    k_wc[i] = kwc_one;
    beta[i] = beta_one;
    a_wc[i] = a_one;
    b_wc[i] = b_one;
    moisture[i] = x_one;
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "{}: bond type range '{}' selects no type", STYLE, arg[0]);
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::write_restart(FILE *fp)
{
  write_restart_settings(fp);    // LAMMPS' read_restart does not call the *_settings() hooks
  const int n = atom->nbondtypes;
  for (double **arr : coefficient_arrays()) fwrite(&(*arr)[1], sizeof(double), n, fp);
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->nbondtypes;
  for (double **arr : coefficient_arrays()) {
    if (comm->me == 0) utils::sfread(FLERR, &(*arr)[1], sizeof(double), n, fp, nullptr, error);
    MPI_Bcast(&(*arr)[1], n, MPI_DOUBLE, 0, world);
  }
  for (int i = 1; i <= n; i++) setflag[i] = 1;
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::write_restart_settings(FILE *fp)
{
  fwrite(&damping, sizeof(int), 1, fp);
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &damping, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&damping, 1, MPI_INT, 0, world);
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++)
    fmt::print(fp, "{} {} {} {} {} {} beta {} a {} b {} moisture {} damping {}\n", i, g_mod[i],
               z0[i], t0[i], gamma[i], k_wc[i], beta[i], a_wc[i], b_wc[i], moisture[i],
               damping == DAMP_FULL ? "full" : "bond");
}

/* ---------------------------------------------------------------------- */

void *BondPlantCellWall::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "G") == 0) return (void *) g_mod;
  if (strcmp(str, "Z0") == 0) return (void *) z0;
  if (strcmp(str, "T0") == 0) return (void *) t0;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  if (strcmp(str, "k_wc") == 0) return (void *) k_wc;
  if (strcmp(str, "beta") == 0) return (void *) beta;
  if (strcmp(str, "a") == 0) return (void *) a_wc;
  if (strcmp(str, "b") == 0) return (void *) b_wc;
  if (strcmp(str, "moisture") == 0) return (void *) moisture;
  return nullptr;
}
