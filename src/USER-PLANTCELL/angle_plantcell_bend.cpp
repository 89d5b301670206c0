/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Bending stiffness of the cell wall: Karunasena et al., Soft Matter 2014, eqn (7), derived
   from U = -2 k_b ln cos(dphi/2), dphi = phi - phi0 the change of the wall's external angle.
------------------------------------------------------------------------- */

#include "angle_plantcell_bend.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "plantcell_atom_store.h"
#include "plantcell_bond_store.h"
#include "plantcell_registry.h"
#include "plantcell_stability.h"
#include "plantcell_utils.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

static const char STYLE[] = "Angle plantcell/bend";

static constexpr double FOLD_LIMIT = 0.999;    // |dphi| / pi beyond which the wall has folded
static const double FOLD_TAN = tan(0.5 * FOLD_LIMIT * MY_PI);    // |tan(dphi/2)| there
// per-angle store: key = centre atom; values: reference, tags of end atoms 1 and 3 (exact as
// doubles below 2^53), so that angles sharing a centre atom keep references of their own
enum { PHI0 = 0, TAG1 = 1, TAG3 = 2 };

/* ---------------------------------------------------------------------- */

AnglePlantCellBend::AnglePlantCellBend(LAMMPS *_lmp) :
    Angle(_lmp), k_b(nullptr), ref_mode(nullptr), phi_ref(nullptr), cells(nullptr), store(nullptr)
{
  writedata = 1;
  store = new PlantCellBondStore(lmp, STYLE, PlantCellAtomStore::FIX_ID, "pcbend",
                                 {"phi0", "tag1", "tag3"}, 3);
}

/* ---------------------------------------------------------------------- */

AnglePlantCellBend::~AnglePlantCellBend()
{
  delete store;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k_b);
    memory->destroy(ref_mode);
    memory->destroy(phi_ref);
  }
}

/* ----------------------------------------------------------------------
   external angle phi = angle from element 1->2 to element 2->3, signed (> 0: left turn)
------------------------------------------------------------------------- */

double AnglePlantCellBend::turning_angle(const double *x1, const double *x2, const double *x3)
{
  return turning_angle(x2[0] - x1[0], x2[1] - x1[1], x3[0] - x2[0], x3[1] - x2[1]);
}

/* ----------------------------------------------------------------------
   reference external angle phi0 of angle (i1, i2, i3); false while not yet captured.
   Captured = the angle at the first step it is computed with k_b > 0, so a settling phase
   run with k_b = 0 leaves the reference to the settled shape.
------------------------------------------------------------------------- */

bool AnglePlantCellBend::reference(int i1, int i2, int i3, int type, double phi, double &phi0)
{
  if (ref_mode[type] == REF_FIXED) {
    phi0 = phi_ref[type];
    return true;
  }
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  // newton_bond on: the angle lives on its centre atom; off: on every atom of the angle
  const int owners[3] = {i2, i1, i3};
  const int nowner = force->newton_bond ? 1 : 3;
  for (int k = 0; k < nowner; k++) {
    const int i = owners[k];
    if (i >= nlocal) continue;
    const int s = find_angle(i, tag[i1], tag[i2], tag[i3]);
    if (s >= 0) {
      phi0 = store->value(i, s, PHI0);
      return true;
    }
  }
  if (k_b[type] <= 0.0) return false;
  for (int k = 0; k < nowner; k++) {
    const int i = owners[k];
    if (i >= nlocal) continue;
    const int s = store->claim_new(i, tag[i2]);
    if (s < 0) {    // no free slot: no force from this angle until the failure stops the run
      failure.report(store->full_message(i));
      return false;
    }
    store->value(i, s, PHI0) = phi;
    store->value(i, s, TAG1) = (double) tag[i1];
    store->value(i, s, TAG3) = (double) tag[i3];
  }
  phi0 = phi;
  return true;
}

/* ----------------------------------------------------------------------
   slot of angle (t1, t2, t3) on local atom i, or -1
------------------------------------------------------------------------- */

int AnglePlantCellBend::find_angle(int i, tagint t1, tagint t2, tagint t3)
{
  for (int s = 0; s < store->slots(); s++)
    if (store->key(i, s) == t2 && store->value(i, s, TAG1) == (double) t1 &&
        store->value(i, s, TAG3) == (double) t3)
      return s;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (cells && !cells->schedule().bending_on) return;    // settling phase: no force, no capture
  store->fetch();

  double **x = atom->x;
  double **f = atom->f;
  const tagint *tag = atom->tag;
  int **anglelist = neighbor->anglelist;
  const int nanglelist = neighbor->nanglelist;
  references.start(neighbor, nanglelist);
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double f1[3], f3[3];

  for (int n = 0; n < nanglelist; n++) {
    const int i1 = anglelist[n][0];
    const int i2 = anglelist[n][1];
    const int i3 = anglelist[n][2];
    const int type = anglelist[n][3];

    const double ax = x[i2][0] - x[i1][0], ay = x[i2][1] - x[i1][1];
    const double bx = x[i3][0] - x[i2][0], by = x[i3][1] - x[i2][1];
    const tagint ids[3] = {tag[i1], tag[i2], tag[i3]};
    const HalfAngle *ref = references.find(n, ids);
    if (!ref) {    // once per neighbor build: the reference phi0, looked up or captured
      double phi0;
      if (!reference(i1, i2, i3, type, turning_angle(ax, ay, bx, by), phi0)) continue;
      ref = references.store(n, ids, HalfAngle(phi0));
    }
    if (k_b[type] == 0.0) continue;

    const double asq = ax * ax + ay * ay, bsq = bx * bx + by * by;
    double num, den;    // tan(dphi/2) = num / den
    half_angle_change(ax, ay, bx, by, *ref, num, den);
    if (folded(num, den)) {
      const std::string change = (num == 0.0 && den == 0.0)
          ? std::string("a zero-length or reversed element")
          : fmt::format("angle change {:.4g} deg", wrapped_change(num, den) * 180.0 / MY_PI);
      failure.report(fmt::format("{}: wall folded at atom {} (cell {}) step {} ({})", STYLE,
                                 atom->tag[i2], atom->molecule[i2], update->ntimestep, change));
      continue;    // no force from a nearly singular angle meanwhile
    }

    // eqn (7): dU/dphi = k_b tan(dphi/2); |F| on an end particle = k_b tan(dphi/2) / L
    // (one division: ca = dU/dphi / |a|^2, cb = dU/dphi / |b|^2)
    const double w = k_b[type] * num / (den * asq * bsq);
    const double ca = w * bsq, cb = w * asq;
    f1[0] = ca * ay;
    f1[1] = -ca * ax;
    f1[2] = 0.0;
    f3[0] = cb * by;
    f3[1] = -cb * bx;
    f3[2] = 0.0;

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += f1[0];
      f[i1][1] += f1[1];
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= f1[0] + f3[0];
      f[i2][1] -= f1[1] + f3[1];
    }
    if (newton_bond || i3 < nlocal) {
      f[i3][0] += f3[0];
      f[i3][1] += f3[1];
    }

    if (evflag) {
      const double eangle = eflag ? energy(k_b[type], num / den) : 0.0;
      ev_tally(i1, i2, i3, nlocal, newton_bond, eangle, f1, f3, x[i1][0] - x[i2][0],
               x[i1][1] - x[i2][1], 0.0, x[i3][0] - x[i2][0], x[i3][1] - x[i2][1], 0.0);
    }
  }
  failure.raise(FLERR, lmp);    // without fix plantcell/fluid: on all ranks
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::allocate()
{
  allocated = 1;
  const int np1 = atom->nangletypes + 1;
  memory->create(k_b, np1, "angle:k_b");
  memory->create(ref_mode, np1, "angle:ref_mode");
  memory->create(phi_ref, np1, "angle:phi_ref");
  memory->create(setflag, np1, "angle:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "{}: takes no arguments, got '{}'", STYLE, arg[0]);
  store->ensure_fix();
}

/* ----------------------------------------------------------------------
   angle_coeff N k_b [reference capture|straight|<external angle in degrees>]
------------------------------------------------------------------------- */

void AnglePlantCellBend::coeff(int narg, char **arg)
{
  if (narg != 2 && narg != 4)
    error->all(FLERR, "{}: expected angle type, k_b [reference R], got {} values", STYLE, narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nangletypes, ilo, ihi, error);
  const double kb_one = PlantCellUtils::numeric(FLERR, error, STYLE, "k_b", arg[1]);
  PlantCellUtils::require_non_negative(FLERR, error, STYLE, "k_b", kb_one);

  int mode = REF_CAPTURE;
  double ref = 0.0;
  if (narg == 4) {
    if (strcmp(arg[2], "reference") != 0)
      error->all(FLERR, "{}: unknown keyword '{}' (expected: reference)", STYLE, arg[2]);
    if (strcmp(arg[3], "capture") == 0)
      mode = REF_CAPTURE;
    else if (strcmp(arg[3], "straight") == 0)
      mode = REF_FIXED;
    else {
      mode = REF_FIXED;
      const double deg = PlantCellUtils::numeric(FLERR, error, STYLE, "reference", arg[3]);
      if (fabs(deg) >= 180.0)
        error->all(FLERR, "{}: reference external angle must be in (-180, 180) degrees, got {}",
                   STYLE, deg);
      ref = deg * MY_PI / 180.0;
    }
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    k_b[i] = kb_one;
    ref_mode[i] = mode;
    phi_ref[i] = ref;
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "{}: angle type range '{}' selects no type", STYLE, arg[0]);
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::init_style()
{
  references.clear();    // a new run (Verlet's setup restarts Neighbor::ncalls), new coefficients
  if (domain->dimension != 2)
    error->all(FLERR, "{}: needs 'dimension 2' (the wall angle is signed in the x-y plane)", STYLE);
  store->ensure_fix();
  store->fetch();
  auto fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  cells = fluid ? &fluid->cells() : nullptr;
  failure.use(cells);
  if (comm->me == 0)
    for (int i = 1; i <= atom->nangletypes; i++)
      if (setflag[i]) {
        std::string ref = (ref_mode[i] == REF_CAPTURE)
                              ? "captured per angle at its first step with k_b > 0"
                              : fmt::format("{:.6g} deg", phi_ref[i] * 180.0 / MY_PI);
        utils::logmesg(lmp, "{}: angle type {}: k_b = {:.6g}, reference {}\n", STYLE, i, k_b[i],
                       ref);
      }
}

/* ----------------------------------------------------------------------
   interior angle of the fixed reference (LAMMPS convention, degrees -> radians)
------------------------------------------------------------------------- */

double AnglePlantCellBend::equilibrium_angle(int i)
{
  return MY_PI - phi_ref[i];
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::write_restart(FILE *fp)
{
  const int n = atom->nangletypes;
  fwrite(&k_b[1], sizeof(double), n, fp);
  fwrite(&ref_mode[1], sizeof(int), n, fp);
  fwrite(&phi_ref[1], sizeof(double), n, fp);
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nangletypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &k_b[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &ref_mode[1], sizeof(int), n, fp, nullptr, error);
    utils::sfread(FLERR, &phi_ref[1], sizeof(double), n, fp, nullptr, error);
  }
  MPI_Bcast(&k_b[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&ref_mode[1], n, MPI_INT, 0, world);
  MPI_Bcast(&phi_ref[1], n, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= n; i++) setflag[i] = 1;
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nangletypes; i++) {
    if (ref_mode[i] == REF_CAPTURE)
      fmt::print(fp, "{} {} reference capture\n", i, k_b[i]);
    else
      fmt::print(fp, "{} {} reference {}\n", i, k_b[i], phi_ref[i] * 180.0 / MY_PI);
  }
}

/* ---------------------------------------------------------------------- */

double AnglePlantCellBend::single(int type, int i1, int i2, int i3)
{
  if (k_b[type] == 0.0) return 0.0;
  store->fetch();
  double **x = atom->x;
  const double phi = turning_angle(x[i1], x[i2], x[i3]);
  double phi0 = phi;
  if (ref_mode[type] == REF_FIXED)
    phi0 = phi_ref[type];
  else {
    const int owners[3] = {i2, i1, i3};
    for (int i : owners)
      if (i < atom->nlocal) {
        const int s = find_angle(i, atom->tag[i1], atom->tag[i2], atom->tag[i3]);
        if (s >= 0) {
          phi0 = store->value(i, s, PHI0);
          break;
        }
      }
  }
  double num, den;
  half_angle_change(x[i2][0] - x[i1][0], x[i2][1] - x[i1][1], x[i3][0] - x[i2][0],
                    x[i3][1] - x[i2][1], HalfAngle(phi0), num, den);
  // a folded angle gets no force in compute(); its energy from the angle itself (inf at pi)
  if (folded(num, den)) return -2.0 * k_b[type] * log(cos(0.5 * wrapped_change(num, den)));
  return energy(k_b[type], num / den);
}

/* ---------------------------------------------------------------------- */

double AnglePlantCellBend::stable_dt(double k_contact)
{
  double dt = HUGE_VAL;
  double **x = atom->x;
  int **anglelist = neighbor->anglelist;
  const int nanglelist = (allocated && force->angle) ? neighbor->nanglelist : 0;
  for (int n = 0; n < nanglelist; n++) {
    const int type = anglelist[n][3];
    if (type < 1 || type > atom->nangletypes || !(k_b[type] > 0.0)) continue;
    const int i[3] = {anglelist[n][0], anglelist[n][1], anglelist[n][2]};
    double lsq = HUGE_VAL, m = HUGE_VAL;
    for (int k = 0; k < 3; k++) {
      m = MIN(m, atom->rmass ? atom->rmass[i[k]] : atom->mass[atom->type[i[k]]]);
      if (k == 0) continue;
      const double dx = x[i[k]][0] - x[i[k - 1]][0], dy = x[i[k]][1] - x[i[k - 1]][1];
      lsq = MIN(lsq, dx * dx + dy * dy);
    }
    if (lsq > 0.0)
      dt = MIN(dt, PlantCellStability::spring(
                       m, PlantCellStability::bending_stiffness(k_b[type], sqrt(lsq)) +
                              k_contact));
  }
  double all = HUGE_VAL;
  MPI_Allreduce(&dt, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

/* ----------------------------------------------------------------------
   folded: |dphi| > FOLD_LIMIT pi, i.e. |tan(dphi/2)| > tan(FOLD_LIMIT pi/2); 0 / 0 (a
   zero-length or reversed element) and NaN count as folded
------------------------------------------------------------------------- */

bool AnglePlantCellBend::folded(double num, double den)
{
  return !(fabs(num) <= FOLD_TAN * fabs(den)) || den == 0.0;
}

// dphi in (-pi, pi] from tan(dphi/2) = num / den (0 for 0 / 0)
double AnglePlantCellBend::wrapped_change(double num, double den)
{
  double dphi = 2.0 * atan2(num, den);
  if (dphi > MY_PI) dphi -= 2.0 * MY_PI;
  if (dphi <= -MY_PI) dphi += 2.0 * MY_PI;
  return dphi;
}

/* ---------------------------------------------------------------------- */

void *AnglePlantCellBend::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k_b") == 0) return (void *) k_b;
  return nullptr;
}
