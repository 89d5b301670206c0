/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   One cell-wall element between neighbouring wall particles of a cell:
   Karunasena et al., Soft Matter 2014, eqns (2)-(4) and (8).
------------------------------------------------------------------------- */

#include "bond_plantcell_wall.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "plantcell_atom_store.h"
#include "plantcell_bond_store.h"
#include "plantcell_registry.h"
#include "plantcell_stability.h"
#include "plantcell_utils.h"
#include "plantcell_wall_law.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

static const char STYLE[] = "Bond plantcell/wall";
// a wall element longer than this x its rest length is blowing up: at Table 1's wall the
// tension there is ~10x the fresh turgor load, and the bond is still inside the 1.5 x L0
// communication bound (no "bond atoms missing" yet)
static constexpr double BLOWUP_STRETCH = 1.4;

enum { L0 = 0, LT0 = 1 };    // columns of the per-bond store

/* ---------------------------------------------------------------------- */

BondPlantCellWall::BondPlantCellWall(LAMMPS *_lmp) :
    Bond(_lmp), damping(DAMP_BOND), g_mod(nullptr), z0(nullptr), t0(nullptr), gamma(nullptr),
    k_wc(nullptr), beta(nullptr), a_wc(nullptr), b_wc(nullptr), moisture(nullptr), r_max(nullptr),
    store(nullptr)
{
  writedata = 1;
  reinitflag = 1;
  store =
      new PlantCellBondStore(lmp, STYLE, PlantCellAtomStore::FIX_ID, "pcwall", {"L0", "Lt0"}, 2);
}

/* ---------------------------------------------------------------------- */

BondPlantCellWall::~BondPlantCellWall()
{
  delete store;
  if (allocated) {
    memory->destroy(setflag);
    for (double **arr : coefficient_arrays()) memory->destroy(*arr);
    memory->destroy(r_max);
  }
}

/* ----------------------------------------------------------------------
   U^e(L) = integral of F^e dL from L0 to L = L0 G Z0 T0 integral_1^lambda F^e(s) / (G Z0 T0) ds
   (the quadrature and its measured accuracy: plantcell_wall_law.h, stiff_energy_ratio)
------------------------------------------------------------------------- */

double BondPlantCellWall::stiff_energy(int type, double lambda, double l0) const
{
  const bool table =
      type < (int) energy_table_beta.size() && energy_table_beta[type] == beta[type];
  const double ratio = table ? energy_table[type](lambda)
                             : PlantCellWallLaw::stiff_energy_ratio(lambda, beta[type]);
  return l0 * g_mod[type] * z0[type] * t0[type] * ratio;
}

/* ----------------------------------------------------------------------
   eqn (8): contraction target width L'0 [1 - (a/b)(1 - X/X0)]
------------------------------------------------------------------------- */

inline double BondPlantCellWall::contraction_target(int type, double lt0, double x) const
{
  return lt0 * (1.0 - a_wc[type] / b_wc[type] * (1.0 - x));
}

/* ----------------------------------------------------------------------
   X/X0 of a bond: the cell's value in the registry (fix plantcell/drying), else the type's
   coefficient
------------------------------------------------------------------------- */

inline double BondPlantCellWall::moisture_of(int i1, int type) const
{
  return cells ? cells->schedule().moisture[atom->molecule[i1]] : moisture[type];
}

/* ----------------------------------------------------------------------
   per-bond rest width L0 and turgid width L'0 of bond (i1, i2), i1 local and owning the bond.
   L0 is the length when the bond first takes part in a run; L'0 the length at the first step
   with X/X0 < 1 (the end of the fresh, fully turgid state). lt0 = 0: not captured yet.
------------------------------------------------------------------------- */

inline void BondPlantCellWall::bond_state(int i1, int i2, double r, int type, double x, double &l0,
                                          double &lt0)
{
  tagint *tag = atom->tag;
  int owner;
  int slot = store->locate(i1, i2, atom->nlocal, tag, owner);
  if (slot < 0) slot = store->claim(i1, tag[i2]);
  if (slot < 0) {    // no free slot: the bond gets no force until the failure stops the run
    failure.report(store->full_message(i1));
    l0 = r;
    lt0 = 0.0;
    return;
  }
  double &rest = store->value(owner, slot, L0);
  double &turgid = store->value(owner, slot, LT0);
  const bool set_rest = (rest == 0.0);
  const bool set_turgid = (turgid == 0.0 && x < 1.0);
  if (set_rest) rest = r;
  if (set_turgid) turgid = r;
  // newton_bond off: the partner keeps a full copy (both widths); set it if it is local too
  const int partner = (owner == i1) ? i2 : i1;
  if ((set_rest || set_turgid) && !force->newton_bond && partner < atom->nlocal) {
    const int s2 = store->claim(partner, tag[owner]);
    if (s2 < 0) {
      failure.report(store->full_message(partner));
    } else {
      store->value(partner, s2, L0) = rest;
      store->value(partner, s2, LT0) = turgid;
    }
  }
  l0 = rest;
  lt0 = turgid;
}

/* ----------------------------------------------------------------------
   the energy tables, at the first energy evaluation after beta is set or changed (fix adapt
   may change beta every step, and a run takes the energy only at its thermo steps); a beta
   whose table fails its check keeps the quadrature (NaN in energy_table_beta) until it changes
------------------------------------------------------------------------- */

void BondPlantCellWall::energy_tables()
{
  const size_t n = atom->nbondtypes + 1;
  energy_table.resize(n);
  energy_table_beta.resize(n, std::nan(""));
  energy_table_tried.resize(n, std::nan(""));
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (!setflag[i] || energy_table_tried[i] == beta[i]) continue;
    energy_table_tried[i] = beta[i];
    const double worst = energy_table[i].build(beta[i]);
    energy_table_beta[i] = (worst < 1e-13) ? beta[i] : std::nan("");
  }
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  store->fetch();
  if (eflag) energy_tables();

  double **x = atom->x;
  double **v = atom->v;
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
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double r = sqrt(rsq);
    if (r <= 0.0 || atom->molecule[i1] != atom->molecule[i2]) {
      const std::string why =
          (r <= 0.0) ? fmt::format("{}: wall particles {} and {} coincide (bond length 0) at step "
                                   "{}",
                                   STYLE, atom->tag[i1], atom->tag[i2], update->ntimestep)
                     : fmt::format("{}: bond {}-{} joins cells {} and {}: a wall bond stays "
                                   "inside one cell (cells are joined by plantcell/pectin)",
                                   STYLE, atom->tag[i1], atom->tag[i2], atom->molecule[i1],
                                   atom->molecule[i2]);
      failure.report(why);
      continue;
    }

    double l0, lt0;
    const double x_moist = moisture_of(i1, type);
    bond_state(i1, i2, r, type, x_moist, l0, lt0);
    const double lambda = r / l0;
    if (lambda > BLOWUP_STRETCH && cells) {
      failure.report(fmt::format("{}: wall element {}-{} of cell {} stretched {:.3g} x its "
                                        "rest length at step {} (no physical state comes near "
                                        "{} x): the wall is blowing up",
                                        STYLE, atom->tag[i1], atom->tag[i2], atom->molecule[i1],
                                        lambda, update->ntimestep, BLOWUP_STRETCH),
                            true);
    }

    // eqns (2)-(3): neo-Hookean stiff force; eqn (8): contraction (once L'0 is known)
    double tension = stiff_force(type, lambda);
    double target = 0.0;
    const bool contract = lt0 > 0.0 && (!cells || cells->schedule().contraction_on);
    const double kwc = k_wc[type] * (cells ? cells->schedule().contraction_scale : 1.0);
    if (contract) {
      target = contraction_target(type, lt0, x_moist);
      tension += kwc * (r - target);
    }
    const double rinv = 1.0 / r;
    double fbond = -tension * rinv;

    // eqn (4): dashpot on the relative velocity (along the bond, or in full)
    const double dvx = v[i1][0] - v[i2][0];
    const double dvy = v[i1][1] - v[i2][1];
    const double dvz = v[i1][2] - v[i2][2];
    double fdx = 0.0, fdy = 0.0, fdz = 0.0;
    if (damping == DAMP_BOND) {
      fbond -= gamma[type] * (dvx * delx + dvy * dely + dvz * delz) * rinv * rinv;
    } else {
      fdx = -gamma[type] * dvx;
      fdy = -gamma[type] * dvy;
      fdz = -gamma[type] * dvz;
    }

    double ebond = 0.0;
    if (eflag) {
      ebond = stiff_energy(type, lambda, l0);
      if (contract) ebond += 0.5 * kwc * (r - target) * (r - target);
    }

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond + fdx;
      f[i1][1] += dely * fbond + fdy;
      f[i1][2] += delz * fbond + fdz;
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond + fdx;
      f[i2][1] -= dely * fbond + fdy;
      f[i2][2] -= delz * fbond + fdz;
    }

    if (evflag) {
      ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
      if (vflag_global && damping == DAMP_FULL) {
        // non-central part of the full dashpot: global virial only (documented)
        double scale = 1.0;
        if (!newton_bond) scale = 0.5 * ((i1 < nlocal) + (i2 < nlocal));
        virial[0] += scale * delx * fdx;
        virial[1] += scale * dely * fdy;
        virial[2] += scale * delz * fdz;
        virial[3] += scale * delx * fdy;
        virial[4] += scale * delx * fdz;
        virial[5] += scale * dely * fdz;
      }
    }
  }
  failure.raise(FLERR, lmp);    // without fix plantcell/fluid: on all ranks
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::init_style()
{
  auto fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  cells = fluid ? &fluid->cells() : nullptr;
  failure.use(cells);
  store->ensure_fix();    // e.g. after read_restart, which restores the style but no fix
  store->fetch();

  bool damped = false;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && gamma[i] > 0.0) damped = true;
  if (damped && !comm->ghost_velocity)
    error->all(FLERR, "{}: damping needs 'comm_modify vel yes' (ghost velocities)", STYLE);

  // an upper bound of the bond length for the communication cutoff check: 1.5 x longest L0
  double lmax = 0.0, lmax_all = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int s = 0; s < store->slots(); s++) lmax = MAX(lmax, store->value(i, s, L0));
  MPI_Allreduce(&lmax, &lmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  for (int i = 1; i <= atom->nbondtypes; i++) r_max[i] = 1.5 * lmax_all;

  if (comm->me == 0)
    for (int i = 1; i <= atom->nbondtypes; i++)
      if (setflag[i])
        utils::logmesg(lmp,
                       "{}: bond type {}: G = {:.6g}, Z0 = {:.6g}, T0 = {:.6g}, gamma = {:.6g}, "
                       "k_wc = {:.6g}, beta = {:.6g}, a = {:.6g}, b = {:.6g}, X/X0 = {:.6g}, "
                       "damping {}\n",
                       STYLE, i, g_mod[i], z0[i], t0[i], gamma[i], k_wc[i], beta[i], a_wc[i],
                       b_wc[i], moisture[i], damping == DAMP_BOND ? "along bond" : "full");
}

/* ---------------------------------------------------------------------- */

double BondPlantCellWall::equilibrium_distance(int i)
{
  return r_max[i];
}

/* ----------------------------------------------------------------------
   conservative part only (stiff + contraction); damping needs velocities
------------------------------------------------------------------------- */

double BondPlantCellWall::single(int type, double rsq, int i, int j, double &fforce)
{
  store->fetch();
  const double r = sqrt(rsq);
  double l0 = r, lt0 = 0.0;
  // the state sits on the atom that owns the bond; only local atoms carry it
  int owner;
  const int slot = store->locate(i, j, atom->nlocal, atom->tag, owner);
  if (slot >= 0) {
    if (store->value(owner, slot, L0) > 0.0) l0 = store->value(owner, slot, L0);
    lt0 = store->value(owner, slot, LT0);
  }
  const double lambda = r / l0;
  double tension = stiff_force(type, lambda);
  double energy = stiff_energy(type, lambda, l0);
  if (lt0 > 0.0 && (!cells || cells->schedule().contraction_on)) {
    const double dl = r - contraction_target(type, lt0, moisture_of(owner, type));
    const double kwc = k_wc[type] * (cells ? cells->schedule().contraction_scale : 1.0);
    tension += kwc * dl;
    energy += 0.5 * kwc * dl * dl;
  }
  fforce = (r > 0.0) ? -tension / r : 0.0;
  return energy;
}

/* ---------------------------------------------------------------------- */

double BondPlantCellWall::stable_dt(double k_contact)
{
  double dt = HUGE_VAL;
  if (allocated) {
    store->fetch();
    int **bondlist = neighbor->bondlist;
    const int nbondlist = force->bond ? neighbor->nbondlist : 0;
    for (int n = 0; n < nbondlist; n++) {
      const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
      if (type < 1 || type > atom->nbondtypes || !setflag[type]) continue;
      const int s = store->find(i1, atom->tag[i2]);
      double l0 = (s >= 0) ? store->value(i1, s, L0) : 0.0;
      if (l0 <= 0.0) {
        const double dx = atom->x[i1][0] - atom->x[i2][0], dy = atom->x[i1][1] - atom->x[i2][1];
        l0 = sqrt(dx * dx + dy * dy);
      }
      if (l0 <= 0.0) continue;
      const double m1 = atom->rmass ? atom->rmass[i1] : atom->mass[atom->type[i1]];
      const double m2 = atom->rmass ? atom->rmass[i2] : atom->mass[atom->type[i2]];
      const double k = 4.0 * g_mod[type] * z0[type] * t0[type] / l0 + k_wc[type];
      dt = MIN(dt, PlantCellStability::spring(MIN(m1, m2), k + k_contact));
    }
  }
  double all = HUGE_VAL;
  MPI_Allreduce(&dt, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

/* ---------------------------------------------------------------------- */

double BondPlantCellWall::max_turgor(double r0) const
{
  double pmax = HUGE_VAL;
  for (int t = 1; t <= atom->nbondtypes; t++)
    if (setflag[t] && r0 > 0.0)
      pmax = MIN(pmax, PlantCellWallLaw::max_hoop_pressure(g_mod[t], t0[t], beta[t], r0));
  return pmax;
}
