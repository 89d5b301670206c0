/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   LJ-type contacts of the cell wall: wall-fluid repulsion and attraction, wall-wall and
   cell-cell repulsion. Karunasena et al., Soft Matter 2014, eqns (5)-(6), (20)-(21), (23).
------------------------------------------------------------------------- */

#include "pair_plantcell_lj.h"

#include "fix_plantcell_fluid.h"
#include "plantcell_registry.h"
#include "plantcell_stability.h"
#include "update.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "plantcell_utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char STYLE[] = "Pair plantcell/lj";
static const char *const BRANCH_NAME[] = {"repulsive", "attractive"};
static const char *const CELLS_NAME[] = {"any", "same", "other"};

/* ---------------------------------------------------------------------- */

PairPlantCellLJ::PairPlantCellLJ(LAMMPS *_lmp) :
    Pair(_lmp), nterm(nullptr), term(nullptr), cut(nullptr), start_checked(-1),
    closest_start(HUGE_VAL)
{
  writedata = 1;
  single_enable = 1;
  restartinfo = 1;
}

/* ---------------------------------------------------------------------- */

PairPlantCellLJ::~PairPlantCellLJ()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(cut);
    memory->destroy(nterm);
    memory->destroy(term);
  }
}

/* ----------------------------------------------------------------------
   eqn (6): scalar f with F_vec = f * (x_i - x_j); energy shifted to 0 at the branch end
     repulsive,  r < r0:       U = f0 [((r0/r)^8 - 1)/8 - ((r0/r)^4 - 1)/4]
     attractive, r0 < r < rc:  U = f0 [((r0/r)^8 - (r0/rc)^8)/8 - ((r0/r)^4 - (r0/rc)^4)/4]
                 r <= r0:      U = U(r0), no force
------------------------------------------------------------------------- */

double PairPlantCellLJ::term_force(const Term &t, double r, double &energy)
{
  energy = 0.0;
  if (t.branch == REPULSIVE) {
    if (r >= t.r0) return 0.0;
  } else {
    if (r >= t.rc) return 0.0;
    const double sc = t.r0 / t.rc, sc4 = sc * sc * sc * sc, sc8 = sc4 * sc4;
    if (r <= t.r0) {
      energy = t.f0 * ((1.0 - sc8) / 8.0 - (1.0 - sc4) / 4.0);
      return 0.0;
    }
    const double s = t.r0 / r, s4 = s * s * s * s, s8 = s4 * s4;
    energy = t.f0 * ((s8 - sc8) / 8.0 - (s4 - sc4) / 4.0);
    return t.f0 * (s8 - s4) / (r * r);
  }
  const double s = t.r0 / r, s4 = s * s * s * s, s8 = s4 * s4;
  energy = t.f0 * ((s8 - 1.0) / 8.0 - (s4 - 1.0) / 4.0);
  return t.f0 * (s8 - s4) / (r * r);
}

/* ---------------------------------------------------------------------- */

double PairPlantCellLJ::contact_stiffness(int i, int j) const
{
  double k = 0.0;
  if (!allocated || i < 1 || j < 1 || i > atom->ntypes || j > atom->ntypes) return k;
  for (int n = 0; n < nterm[i][j]; n++) {
    const Term &t = term[i][j][n];
    if (t.branch == REPULSIVE && t.cells != CELLS_SAME)
      k = MAX(k, PlantCellStability::contact_stiffness(t.f0, t.r0));
  }
  return k;
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **f = atom->f;
  int *type = atom->type;
  tagint *molecule = atom->molecule;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // the first forces of the first run: are cells already inside each other's repulsion?
  const bool first = (start_checked < 0 && update->ntimestep == 0);    // a fresh tissue
  if (start_checked < 0) start_checked = update->ntimestep;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xtmp = x[i][0], ytmp = x[i][1], ztmp = x[i][2];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      const int jtype = type[j];
      const int nt = nterm[itype][jtype];
      if (nt == 0) continue;

      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      if (rsq >= cutsq[itype][jtype]) continue;
      const double r = sqrt(rsq);
      const int rel = (molecule && molecule[i] == molecule[j]) ? CELLS_SAME : CELLS_OTHER;

      double fpair = 0.0, evdwl = 0.0;
      for (int k = 0; k < nt; k++) {
        const Term &t = term[itype][jtype][k];
        if (t.cells != CELLS_ANY && t.cells != rel) continue;
        if (first && rel == CELLS_OTHER && t.branch == REPULSIVE && r < t.r0)
          check_start(i, j, t, r);
        double e;
        fpair += term_force(t, r, e);
        evdwl += e;
      }
      fpair *= factor_lj;

      f[i][0] += delx * fpair;
      f[i][1] += dely * fpair;
      f[i][2] += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (evflag)
        ev_tally(i, j, nlocal, newton_pair, factor_lj * evdwl, 0.0, fpair, delx, dely, delz);
    }
  }

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(cut, np1, np1, "pair:cut");
  memory->create(nterm, np1, np1, "pair:nterm");
  memory->create(term, np1, np1, MAXTERM, "pair:term");
  for (int i = 0; i < np1; i++)
    for (int j = 0; j < np1; j++) {
      setflag[i][j] = 0;
      nterm[i][j] = 0;
      cut[i][j] = 0.0;
    }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "{}: takes no arguments, got '{}'", STYLE, arg[0]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J none
   pair_coeff I J term [term ...]   (at most MAXTERM)
     term = repulsive f0 r0 [cells same|other|any]
          | attractive f0 r0 rc [cells same|other|any]
------------------------------------------------------------------------- */

void PairPlantCellLJ::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR,
               "{}: expected I J 'none' or terms (repulsive ..., attractive ...), got {} values",
               STYLE, narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  using namespace PlantCellUtils;
  Term parsed[MAXTERM];
  int nparsed = 0;
  int iarg = 2;
  if (strcmp(arg[2], "none") == 0) {
    if (narg > 3) error->all(FLERR, "{}: 'none' takes no further values, got '{}'", STYLE, arg[3]);
    iarg = narg;
  }
  while (iarg < narg) {
    Term t;
    if (strcmp(arg[iarg], "repulsive") == 0)
      t.branch = REPULSIVE;
    else if (strcmp(arg[iarg], "attractive") == 0)
      t.branch = ATTRACTIVE;
    else
      error->all(FLERR, "{}: unknown term '{}' (expected: repulsive, attractive or none)", STYLE,
                 arg[iarg]);
    const int nval = (t.branch == REPULSIVE) ? 2 : 3;
    if (iarg + nval >= narg)
      error->all(FLERR, "{}: term '{}' needs {}", STYLE, arg[iarg],
                 t.branch == REPULSIVE ? "f0 r0" : "f0 r0 rc");
    t.f0 = numeric(FLERR, error, STYLE, "f0", arg[iarg + 1]);
    t.r0 = numeric(FLERR, error, STYLE, "r0", arg[iarg + 2]);
    t.rc = (t.branch == ATTRACTIVE) ? numeric(FLERR, error, STYLE, "rc", arg[iarg + 3]) : t.r0;
    require_positive(FLERR, error, STYLE, "f0", t.f0);
    require_positive(FLERR, error, STYLE, "r0", t.r0);
    if (t.branch == ATTRACTIVE && !(t.rc > t.r0))
      error->all(FLERR, "{}: attractive term needs rc > r0, got r0 = {}, rc = {}", STYLE, t.r0,
                 t.rc);
    iarg += nval + 1;
    t.cells = CELLS_ANY;
    if (iarg < narg && strcmp(arg[iarg], "cells") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword cells needs same, other or any", STYLE);
      if (strcmp(arg[iarg + 1], "same") == 0)
        t.cells = CELLS_SAME;
      else if (strcmp(arg[iarg + 1], "other") == 0)
        t.cells = CELLS_OTHER;
      else if (strcmp(arg[iarg + 1], "any") == 0)
        t.cells = CELLS_ANY;
      else
        error->all(FLERR, "{}: cells must be same, other or any, got '{}'", STYLE, arg[iarg + 1]);
      iarg += 2;
    }
    if (nparsed == MAXTERM)    // (int): a value, not a reference to the class constant
      error->all(FLERR, "{}: at most {} terms per type pair", STYLE, (int) MAXTERM);
    for (int k = 0; k < nparsed; k++)
      if (parsed[k].branch == t.branch &&
          (parsed[k].cells == t.cells || parsed[k].cells == CELLS_ANY || t.cells == CELLS_ANY))
        error->all(FLERR, "{}: two {} terms act on the same pairs (cells {} and {})", STYLE,
                   BRANCH_NAME[t.branch], CELLS_NAME[parsed[k].cells], CELLS_NAME[t.cells]);
    parsed[nparsed++] = t;
  }

  double cut_one = 0.0;
  for (int k = 0; k < nparsed; k++)
    cut_one = MAX(cut_one, parsed[k].branch == REPULSIVE ? parsed[k].r0 : parsed[k].rc);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      nterm[i][j] = nparsed;
      for (int k = 0; k < nparsed; k++) term[i][j][k] = parsed[k];
      cut[i][j] = cut_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "{}: type ranges '{}' '{}' select no pair", STYLE, arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::init_style()
{
  bool by_cell = false;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j])
        for (int k = 0; k < nterm[i][j]; k++)
          if (term[i][j][k].cells != CELLS_ANY) by_cell = true;
  if (by_cell && !atom->molecule_flag)
    error->all(FLERR, "{}: 'cells same/other' needs molecule IDs (e.g. atom_style angle)", STYLE);
  Pair::init_style();

  if (comm->me == 0)
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (setflag[i][j])
          for (int k = 0; k < nterm[i][j]; k++) {
            const Term &t = term[i][j][k];
            utils::logmesg(lmp, "{}: types {} {}: {} f0 = {:.6g} r0 = {:.6g}{} cells {}\n", STYLE,
                           i, j, BRANCH_NAME[t.branch], t.f0, t.r0,
                           t.branch == ATTRACTIVE ? fmt::format(" rc = {:.6g}", t.rc) : "",
                           CELLS_NAME[t.cells]);
          }
}

/* ---------------------------------------------------------------------- */

double PairPlantCellLJ::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "{}: types {} {} not set (no mixing; 'none' for no interaction)", STYLE, i,
               j);
  nterm[j][i] = nterm[i][j];
  for (int k = 0; k < nterm[i][j]; k++) term[j][i][k] = term[i][j][k];
  cut[j][i] = cut[i][j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      fwrite(&nterm[i][j], sizeof(int), 1, fp);
      for (int k = 0; k < nterm[i][j]; k++) {
        const Term &t = term[i][j][k];
        const int ints[2] = {t.branch, t.cells};
        const double dbls[3] = {t.f0, t.r0, t.rc};
        fwrite(ints, sizeof(int), 2, fp);
        fwrite(dbls, sizeof(double), 3, fp);
      }
    }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      if (me == 0) utils::sfread(FLERR, &nterm[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&nterm[i][j], 1, MPI_INT, 0, world);
      double cut_one = 0.0;
      for (int k = 0; k < nterm[i][j]; k++) {
        int ints[2];
        double dbls[3];
        if (me == 0) {
          utils::sfread(FLERR, ints, sizeof(int), 2, fp, nullptr, error);
          utils::sfread(FLERR, dbls, sizeof(double), 3, fp, nullptr, error);
        }
        MPI_Bcast(ints, 2, MPI_INT, 0, world);
        MPI_Bcast(dbls, 3, MPI_DOUBLE, 0, world);
        Term &t = term[i][j][k];
        t.branch = ints[0];
        t.cells = ints[1];
        t.f0 = dbls[0];
        t.r0 = dbls[1];
        t.rc = dbls[2];
        cut_one = MAX(cut_one, t.branch == REPULSIVE ? t.r0 : t.rc);
      }
      cut[i][j] = cut_one;
    }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::write_terms(FILE *fp, int i, int j, bool both_types)
{
  std::string line = both_types ? fmt::format("{} {}", i, j) : fmt::format("{}", i);
  if (nterm[i][j] == 0) line += " none";
  for (int k = 0; k < nterm[i][j]; k++) {
    const Term &t = term[i][j][k];
    line += fmt::format(" {} {} {}", BRANCH_NAME[t.branch], t.f0, t.r0);
    if (t.branch == ATTRACTIVE) line += fmt::format(" {}", t.rc);
    line += fmt::format(" cells {}", CELLS_NAME[t.cells]);
  }
  fmt::print(fp, "{}\n", line);
}

/* ----------------------------------------------------------------------
   "Pair Coeffs" holds I I only, one type per line ("I terms": read_data repeats the type);
   the cross terms need 'write_data ... pair ij' ("PairIJ Coeffs", "I J terms")
------------------------------------------------------------------------- */

void PairPlantCellLJ::write_data(FILE *fp)
{
  bool cross = false;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i + 1; j <= atom->ntypes; j++)
      if (nterm[i][j] > 0) cross = true;
  if (cross) error->warning(FLERR, "{}: use 'write_data ... pair ij' to keep the I J terms", STYLE);
  for (int i = 1; i <= atom->ntypes; i++) write_terms(fp, i, i, false);
}

/* ---------------------------------------------------------------------- */

void PairPlantCellLJ::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) write_terms(fp, i, j, true);
}

/* ---------------------------------------------------------------------- */

double PairPlantCellLJ::single(int i, int j, int itype, int jtype, double rsq,
                               double /*factor_coul*/, double factor_lj, double &fforce)
{
  const double r = sqrt(rsq);
  tagint *molecule = atom->molecule;
  const int rel = (molecule && molecule[i] == molecule[j]) ? CELLS_SAME : CELLS_OTHER;
  double fsum = 0.0, esum = 0.0;
  for (int k = 0; k < nterm[itype][jtype]; k++) {
    const Term &t = term[itype][jtype][k];
    if (t.cells != CELLS_ANY && t.cells != rel) continue;
    double e;
    fsum += term_force(t, r, e);
    esum += e;
  }
  fforce = factor_lj * fsum;
  return factor_lj * esum;
}

/* ----------------------------------------------------------------------
   at the first force evaluation: a cell-cell repulsion already active (r < 0.9 r0) means the
   tissue starts with its cells in contact, usually a wall resolution too coarse for the pectin
   gap; with fix plantcell/fluid (a tissue) a failure raised on all ranks, else a warning
------------------------------------------------------------------------- */

void PairPlantCellLJ::check_start(int i, int j, const Term &t, double r)
{
  if (r >= 0.9 * t.r0 || r / t.r0 >= closest_start) return;
  const bool first_found = (closest_start == HUGE_VAL);
  closest_start = r / t.r0;
  const std::string why = fmt::format(
      "{}: at the first step, wall particles {} (cell {}) and {} (cell {}) are {:.4g} apart, "
      "inside the cell-cell repulsion range r0 = {:.4g}: the cells start in contact (a wall "
      "resolution too coarse for the pectin gap, or overlapping cells); use more wall particles "
      "per cell or a larger gap",
      STYLE, atom->tag[i], atom->molecule ? atom->molecule[i] : 0, atom->tag[j],
      atom->molecule ? atom->molecule[j] : 0, r, t.r0);
  auto fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (fluid)    // a tissue: stop, on all ranks, at the fluid's next check
    fluid->cells().report_failure(why);
  else if (first_found)    // walls alone (no tissue): say it once, go on
    error->warning(FLERR, why);
}
