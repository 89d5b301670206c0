/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Cell-cell contact of wall particles against the other cells' wall segments: eqn (23)'s
   repulsion (the law of pair plantcell/lj, PairPlantCellLJ::term_force) on the distance d from
   a wall particle p to the nearest point c = a + t (b - a) of a segment (a, b) of another
   cell's wall ring, d < r0. The force F on p is balanced by -(1 - t) F on a and -t F on b.
   A particle-particle contact of range T_p/2 lets a particle of one wall pass between two of
   the other when the wall spacing L0 exceeds about T_p (24 wall particles per cell); the
   segment contact does not, at any spacing. Karunasena et al., Soft Matter 2014, eqn (23);
   doc/errata.rst E16.
------------------------------------------------------------------------- */

#include "pair_plantcell_segment.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_plantcell_lj.h"
#include "plantcell_registry.h"
#include "plantcell_polygon.h"
#include "plantcell_stability.h"
#include "plantcell_utils.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char STYLE[] = "Pair plantcell/segment";

/* ---------------------------------------------------------------------- */

PairPlantCellSegment::PairPlantCellSegment(LAMMPS *_lmp) :
    Pair(_lmp), f0(nullptr), r0(nullptr), lseg(nullptr), cut(nullptr), fluid(nullptr),
    start_checked(-1)
{
  writedata = 1;
  single_enable = 0;    // a contact of three particles
  restartinfo = 1;
}

PairPlantCellSegment::~PairPlantCellSegment()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(f0);
    memory->destroy(r0);
    memory->destroy(lseg);
    memory->destroy(cut);
  }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSegment::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(f0, np1, np1, "pair:f0");
  memory->create(r0, np1, np1, "pair:r0");
  memory->create(lseg, np1, np1, "pair:lseg");
  memory->create(cut, np1, np1, "pair:cut");
  for (int i = 0; i < np1; i++)
    for (int j = 0; j < np1; j++) {
      setflag[i][j] = 0;
      f0[i][j] = r0[i][j] = lseg[i][j] = cut[i][j] = 0.0;
    }
}

void PairPlantCellSegment::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "{}: takes no arguments, got '{}'", STYLE, arg[0]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J f0 r0 L    (L: the longest wall segment to search, e.g. 1.5 L0)
   pair_coeff I J none
------------------------------------------------------------------------- */

void PairPlantCellSegment::coeff(int narg, char **arg)
{
  if (narg != 5 && !(narg == 3 && strcmp(arg[2], "none") == 0))
    error->all(FLERR, "{}: expected I J f0 r0 L or I J none, got {} values", STYLE, narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  using namespace PlantCellUtils;
  double f = 0.0, r = 0.0, l = 0.0;
  if (narg == 5) {
    f = numeric(FLERR, error, STYLE, "f0", arg[2]);
    r = numeric(FLERR, error, STYLE, "r0", arg[3]);
    l = numeric(FLERR, error, STYLE, "L", arg[4]);
    require_positive(FLERR, error, STYLE, "f0", f);
    require_positive(FLERR, error, STYLE, "r0", r);
    require_positive(FLERR, error, STYLE, "L (longest segment)", l);
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      f0[i][j] = f;
      r0[i][j] = r;
      lseg[i][j] = l;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "{}: type ranges '{}' '{}' select no pair", STYLE, arg[0], arg[1]);
}

/* ----------------------------------------------------------------------
   the wall rings: per cell the first and last atom ID of its particles of the types this
   style acts on; the IDs of a ring must be consecutive (the builder's numbering)
------------------------------------------------------------------------- */

void PairPlantCellSegment::init_style()
{
  if (!atom->molecule_flag)
    error->all(FLERR, "{}: needs molecule IDs (cell = molecule), e.g. atom_style angle", STYLE);
  if (!force->newton_pair)
    error->all(FLERR, "{}: needs 'newton on' (each particle-segment contact is counted once)",
               STYLE);
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "{}: needs an atom map ('atom_modify map array' before the box)", STYLE);
  std::vector<int> acts(atom->ntypes + 1, 0);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++)
      if (setflag[MIN(i, j)][MAX(i, j)] && f0[MIN(i, j)][MAX(i, j)] > 0.0) acts[i] = 1;
  tagint mmax = 0;
  for (int i = 0; i < atom->nlocal; i++) mmax = MAX(mmax, atom->molecule[i]);
  MPI_Allreduce(MPI_IN_PLACE, &mmax, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  const int n1 = (int) mmax + 1;
  first_tag.assign(n1, MAXTAGINT);
  last_tag.assign(n1, 0);
  std::vector<bigint> count(n1, 0);
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (acts[atom->type[i]] && atom->molecule[i] < 1) bad = 1;
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, world);
  if (bad) error->all(FLERR, "{}: every wall particle needs a molecule (cell) ID >= 1", STYLE);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!acts[atom->type[i]]) continue;
    const tagint c = atom->molecule[i];
    first_tag[c] = MIN(first_tag[c], atom->tag[i]);
    last_tag[c] = MAX(last_tag[c], atom->tag[i]);
    count[c]++;
  }
  MPI_Allreduce(MPI_IN_PLACE, first_tag.data(), n1, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, last_tag.data(), n1, MPI_LMP_TAGINT, MPI_MAX, world);
  MPI_Allreduce(MPI_IN_PLACE, count.data(), n1, MPI_LMP_BIGINT, MPI_SUM, world);
  for (int c = 1; c < n1; c++)
    if (count[c] > 0 && count[c] != last_tag[c] - first_tag[c] + 1)
      error->all(FLERR,
                 "{}: the wall particles of cell {} do not have consecutive IDs ({} particles, "
                 "IDs {} to {}): a ring must be numbered in order, as plantcell.tissue does",
                 STYLE, c, count[c], first_tag[c], last_tag[c]);
  // a tissue (fix plantcell/fluid) raises the failures found in compute() on all ranks
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  failure.use(fluid ? &fluid->cells() : nullptr);
  Pair::init_style();
}

/* ----------------------------------------------------------------------
   cutoff r0 + 2 L: a segment end b is at most L from the particle a the list pairs with p
   (|p - a| < r0 + L), so it is a ghost wherever p is local
------------------------------------------------------------------------- */

double PairPlantCellSegment::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, "{}: coefficients for types {} {} are not set (use 'none')", STYLE, i, j);
  f0[j][i] = f0[i][j];
  r0[j][i] = r0[i][j];
  lseg[j][i] = lseg[i][j];
  cut[i][j] = cut[j][i] = (f0[i][j] > 0.0) ? r0[i][j] + 2.0 * lseg[i][j] : 0.0;
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

int PairPlantCellSegment::next_on_ring(int a)
{
  const tagint c = atom->molecule[a], tag = atom->tag[a];
  const tagint next = (tag == last_tag[c]) ? first_tag[c] : tag + 1;
  const int m = atom->map(next);
  if (m < 0) {
    fail(fmt::format("{}: wall particle {} (after {} on cell {}'s ring) is not on this rank at "
                     "step {}: a wall segment is far longer than L, the run is blowing up",
                     STYLE, next, tag, c, update->ntimestep));
    return -1;
  }
  return domain->closest_image(a, m);
}

/* ----------------------------------------------------------------------
   a failure found inside compute(): in a tissue raised on all ranks by fix plantcell/fluid's
   next check, with the likely cause (a blow-up); walls alone: this rank stops
------------------------------------------------------------------------- */

void PairPlantCellSegment::fail(const std::string &why)
{
  failure.report(why, true);
}

/* ----------------------------------------------------------------------
   particle p against the segment (a, next(a)) of another cell
------------------------------------------------------------------------- */

void PairPlantCellSegment::contact(int p, int a, int ti, int tj, bool first, double &closest,
                                   int eflag)
{
  double **x = atom->x;
  const double rc = r0[ti][tj], reach = rc + lseg[ti][tj];
  const double dpx = x[p][0] - x[a][0], dpy = x[p][1] - x[a][1], dpz = x[p][2] - x[a][2];
  if (dpx * dpx + dpy * dpy + dpz * dpz >= reach * reach) return;
  const int b = next_on_ring(a);
  if (b < 0) return;
  const double abx = x[b][0] - x[a][0], aby = x[b][1] - x[a][1], abz = x[b][2] - x[a][2];
  const double l2 = abx * abx + aby * aby + abz * abz;
  if (l2 > lseg[ti][tj] * lseg[ti][tj]) {    // the reach test above assumed |ab| <= L
    fail(fmt::format("{}: wall segment {}-{} of cell {} is {:.3g} long at step {}, more than L = "
                     "{:.3g}: the run is blowing up",
                     STYLE, atom->tag[a], atom->tag[b], atom->molecule[a], sqrt(l2),
                     update->ntimestep, lseg[ti][tj]));
    return;
  }
  const double t = PlantCellPolygon::nearest_on_segment(dpx, dpy, dpz, abx, aby, abz, l2);
  const double delx = dpx - t * abx, dely = dpy - t * aby, delz = dpz - t * abz;
  const double dsq = delx * delx + dely * dely + delz * delz;
  if (dsq >= rc * rc || dsq <= 0.0) return;
  const double d = sqrt(dsq);
  if (first) closest = MIN(closest, d / rc);
  const PairPlantCellLJ::Term law = {PairPlantCellLJ::REPULSIVE, PairPlantCellLJ::CELLS_OTHER,
                                     f0[ti][tj], rc, rc};
  double energy;
  const double fpair = PairPlantCellLJ::term_force(law, d, energy);
  double **f = atom->f;
  const double fx = delx * fpair, fy = dely * fpair, fz = delz * fpair;
  f[p][0] += fx;
  f[p][1] += fy;
  f[p][2] += fz;
  f[a][0] -= (1.0 - t) * fx;
  f[a][1] -= (1.0 - t) * fy;
  f[a][2] -= (1.0 - t) * fz;
  f[b][0] -= t * fx;
  f[b][1] -= t * fy;
  f[b][2] -= t * fz;
  // the virial of the three forces is (p - c) (x) F: a pair tally on del; the energy is
  // split between p and a
  if (evflag) ev_tally(p, a, atom->nlocal, 1, eflag ? energy : 0.0, 0.0, fpair, delx, dely, delz);
}

/* ---------------------------------------------------------------------- */

double PairPlantCellSegment::contact_stiffness(int i, int j) const
{
  if (!allocated || i < 1 || j < 1 || i > atom->ntypes || j > atom->ntypes) return 0.0;
  return PlantCellStability::contact_stiffness(f0[i][j], r0[i][j]);
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSegment::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  int *type = atom->type;
  tagint *molecule = atom->molecule;
  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // the first forces of a fresh tissue: are cells already inside each other's contact range?
  const bool first = (start_checked < 0 && update->ntimestep == 0);
  if (start_checked < 0) start_checked = update->ntimestep;
  double closest = HUGE_VAL;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[i] == molecule[j]) continue;
      const int ti = type[i], tj = type[j];
      if (!(f0[ti][tj] > 0.0)) continue;
      contact(i, j, ti, tj, first, closest, eflag);    // i against j's segment
      contact(j, i, tj, ti, first, closest, eflag);    // and j against i's
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
  failure.raise(FLERR, lmp);    // without fix plantcell/fluid: on all ranks

  if (first) {    // every rank computes the first step's forces
    MPI_Allreduce(MPI_IN_PLACE, &closest, 1, MPI_DOUBLE, MPI_MIN, world);
    if (closest < 0.9) {
      const std::string why =
          fmt::format("{}: the cells start in contact: at the first step a wall particle is "
                      "{:.3g} x r0 from another cell's wall segment (overlapping cells, or a "
                      "pectin gap below r0)",
                      STYLE, closest);
      if (fluid)
        fluid->cells().report_failure(why);    // raised on all ranks at the fluid's check
      else
        error->all(FLERR, why);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSegment::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      const double v[3] = {f0[i][j], r0[i][j], lseg[i][j]};
      fwrite(v, sizeof(double), 3, fp);
    }
}

void PairPlantCellSegment::read_restart(FILE *fp)
{
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double v[3];
      if (comm->me == 0) utils::sfread(FLERR, v, sizeof(double), 3, fp, nullptr, error);
      MPI_Bcast(v, 3, MPI_DOUBLE, 0, world);
      f0[i][j] = v[0];
      r0[i][j] = v[1];
      lseg[i][j] = v[2];
    }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSegment::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    if (f0[i][i] > 0.0)
      fmt::print(fp, "{} {} {} {}\n", i, f0[i][i], r0[i][i], lseg[i][i]);
    else
      fmt::print(fp, "{} none\n", i);
  }
}

void PairPlantCellSegment::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (f0[i][j] > 0.0)
        fmt::print(fp, "{} {} {} {} {}\n", i, j, f0[i][j], r0[i][j], lseg[i][j]);
      else
        fmt::print(fp, "{} {} none\n", i, j);
    }
}
