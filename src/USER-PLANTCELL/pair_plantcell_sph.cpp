/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Cell fluid: quartic-kernel SPH with a turgor equation of state and Morris-type viscosity,
   per-cell smoothing length and cell height. Karunasena et al., Soft Matter 2014,
   eqns (10)-(14), (16). Fluid particles of different cells never interact. The coefficients,
   their restart and data-file records and the cutoff here; the force evaluation (the pair
   loop) in plantcell_sph_loop.cpp.
------------------------------------------------------------------------- */

#include "pair_plantcell_sph.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "memory.h"
#include "modify.h"
#include "plantcell_registry.h"
#include "plantcell_sph_kernel.h"
#include "plantcell_stability.h"
#include "plantcell_utils.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char STYLE[] = "Pair plantcell/sph";

/* ---------------------------------------------------------------------- */

PairPlantCellSPH::PairPlantCellSPH(LAMMPS *_lmp) :
    Pair(_lmp), rho0(nullptr), k_mod(nullptr), mu(nullptr), h0(nullptr), hmax(nullptr),
    h_cut_ratio(1.0), cut_follow(1), visc_corrected(nullptr), cut(nullptr), fluid(nullptr),
    loop(_lmp)
{
  writedata = 1;
  single_enable = 1;
  restartinfo = 1;
  comm_reverse = 2;
  no_virial_fdotr_compute = 1;    // the viscous force is not central
}

/* ---------------------------------------------------------------------- */

PairPlantCellSPH::~PairPlantCellSPH()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(cut);
    memory->destroy(rho0);
    memory->destroy(k_mod);
    memory->destroy(mu);
    memory->destroy(h0);
    memory->destroy(hmax);
    memory->destroy(visc_corrected);
  }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int ftype = fluid->fluid_type();
  const PlantCellRegistry &cells = fluid->cells();
  const double *d_ratio = cells.geometry().d_ratio.data();    // D/D0, eqn (13)
  // the cutoff holds kernels up to h = h_cut_ratio h0: a cell that swelled further would lose
  // pairs. Past hmax: a set-up too tight, stop. Past the D/D0 a drying state's run started
  // with (+ CUT_MARGIN): a drying cell does not grow, the run is blowing up; reported like a
  // blow-up, so that fix plantcell/fluid's next check names the likely cause with it
  for (int c = 1; c <= cells.ncell(); c++) {
    if (!(d_ratio[c] > h_cut_ratio) || cells.geometry().nfluid[c] == 0) continue;
    if (h_cut_ratio >= hmax[ftype][ftype])
      PlantCellUtils::stop(FLERR, lmp,
                           fmt::format("{}: cell {} swelled to D/D0 = {:.4g} > hmax = {:.4g}: its "
                                       "kernel reaches past the cutoff; raise hmax in pair_coeff",
                                       STYLE, c, d_ratio[c], hmax[ftype][ftype]));
    cells.report_failure(fmt::format("{}: cell {} swelled to D/D0 = {:.4g} at step {}, past the "
                                     "cutoff's {:.4g} (the largest D/D0 a drying cell reaches "
                                     "in this run + {:.0f} %): the run is blowing up",
                                     STYLE, c, d_ratio[c], update->ntimestep, h_cut_ratio,
                                     100.0 * CUT_MARGIN),
                         true);
    break;
  }

  loop.compute(this, fluid,
               {rho0[ftype][ftype], k_mod[ftype][ftype], mu[ftype][ftype], h0[ftype][ftype],
                visc_corrected[ftype][ftype], cut[ftype][ftype]});
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(cut, np1, np1, "pair:cut");
  memory->create(rho0, np1, np1, "pair:rho0");
  memory->create(k_mod, np1, np1, "pair:K");
  memory->create(mu, np1, np1, "pair:mu");
  memory->create(h0, np1, np1, "pair:h0");
  memory->create(hmax, np1, np1, "pair:hmax");
  memory->create(visc_corrected, np1, np1, "pair:visc_corrected");
  for (int i = 0; i < np1; i++)
    for (int j = 0; j < np1; j++) {
      setflag[i][j] = 0;
      cut[i][j] = rho0[i][j] = k_mod[i][j] = mu[i][j] = h0[i][j] = 0.0;
      hmax[i][j] = 1.0;
      visc_corrected[i][j] = 1;
    }
}

/* ----------------------------------------------------------------------
   pair_style plantcell/sph: per-atom masses (rmass) are needed; create them if the atom style
   has none (fix property/atom, allowed before read_data)
------------------------------------------------------------------------- */

void PairPlantCellSPH::settings(int narg, char **arg)
{
  // pair_style plantcell/sph [cutoff follow|fixed]; a re-issued pair_style starts from the default
  cut_follow = 1;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "cutoff") != 0)
      error->all(FLERR, "{}: unknown keyword '{}' (expected: cutoff)", STYLE, arg[iarg]);
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword cutoff needs follow or fixed", STYLE);
    if (strcmp(arg[iarg + 1], "follow") == 0)
      cut_follow = 1;
    else if (strcmp(arg[iarg + 1], "fixed") == 0)
      cut_follow = 0;
    else
      error->all(FLERR, "{}: cutoff must be follow or fixed, got '{}'", STYLE, arg[iarg + 1]);
  }
  ensure_masses();
}

/* ----------------------------------------------------------------------
   per-atom masses: from the atom style, or a fix property/atom created here (also after
   read_restart, which restores the style but not the fix; re-creating it restores the values)
------------------------------------------------------------------------- */

void PairPlantCellSPH::ensure_masses()
{
  FixPlantCellFluid::ensure_atom_state(lmp);    // masses, rho*, its rate, the correction
}

/* ----------------------------------------------------------------------
   pair_coeff I I rho0 K mu h0 [hmax F] [viscosity corrected|morris]   (I = the fluid type)
   pair_coeff I J none
------------------------------------------------------------------------- */

void PairPlantCellSPH::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "{}: expected I J rho0 K mu h0 [hmax F] or I J none, got {} values", STYLE,
               narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  using namespace PlantCellUtils;
  bool none = (strcmp(arg[2], "none") == 0);
  double rho_ref = 0.0, k = 0.0, m = 0.0, h = 0.0, hm = 1.2;
  int corrected = 1;
  if (none) {
    if (narg != 3) error->all(FLERR, "{}: 'none' takes no further values", STYLE);
  } else {
    if (narg < 6)
      error->all(FLERR, "{}: expected I J rho0 K mu h0 [keywords], got {} values", STYLE, narg);
    rho_ref = numeric(FLERR, error, STYLE, "rho0", arg[2]);
    k = numeric(FLERR, error, STYLE, "K", arg[3]);
    m = numeric(FLERR, error, STYLE, "mu", arg[4]);
    h = numeric(FLERR, error, STYLE, "h0", arg[5]);
    require_positive(FLERR, error, STYLE, "rho0", rho_ref);
    require_positive(FLERR, error, STYLE, "K", k);
    require_non_negative(FLERR, error, STYLE, "mu", m);
    require_positive(FLERR, error, STYLE, "h0", h);
    for (int iarg = 6; iarg < narg; iarg += 2) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword '{}' needs a value", STYLE, arg[iarg]);
      if (strcmp(arg[iarg], "hmax") == 0) {
        hm = numeric(FLERR, error, STYLE, "hmax", arg[iarg + 1]);
        if (hm < 1.0) error->all(FLERR, "{}: hmax must be >= 1, got {}", STYLE, hm);
      } else if (strcmp(arg[iarg], "viscosity") == 0) {
        if (strcmp(arg[iarg + 1], "corrected") == 0)
          corrected = 1;
        else if (strcmp(arg[iarg + 1], "morris") == 0)
          corrected = 0;
        else
          error->all(FLERR, "{}: viscosity must be corrected or morris, got '{}'", STYLE,
                     arg[iarg + 1]);
      } else
        error->all(FLERR, "{}: unknown keyword '{}' (expected: hmax, viscosity)", STYLE, arg[iarg]);
    }
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      if (!none && i != j)
        error->all(FLERR, "{}: SPH coefficients need I = J (the fluid type), got {} {}", STYLE, i,
                   j);
      rho0[i][j] = rho_ref;
      k_mod[i][j] = k;
      mu[i][j] = m;
      h0[i][j] = h;
      hmax[i][j] = hm;
      visc_corrected[i][j] = corrected;
      cut[i][j] = none ? 0.0 : 2.0 * h * hm;    // kernel support 2h, h up to hmax h0
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "{}: type ranges select no pair", STYLE);
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "{}: needs 'dimension 2' (the cell height Z is a parameter)", STYLE);
  if (!atom->molecule_flag)
    error->all(FLERR, "{}: needs molecule IDs (cell = molecule) to keep cells apart", STYLE);
  ensure_masses();
  loop.reset();    // a new run: the next force evaluation decides again
  if (!comm->ghost_velocity)
    error->all(FLERR, "{}: needs 'comm_modify vel yes' (ghost velocities)", STYLE);
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid)
    error->all(FLERR, "{}: needs fix plantcell/fluid (the fluid's integrator and registry)", STYLE);
  const int ft = fluid->fluid_type();
  if (!setflag[ft][ft] || h0[ft][ft] <= 0.0)
    error->all(FLERR, "{}: no coefficients for the fluid type {} of fix plantcell/fluid", STYLE,
               ft);
  Pair::init_style();
}

/* ---------------------------------------------------------------------- */

double PairPlantCellSPH::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, "{}: coefficients for types {} {} are not set (use 'none')", STYLE, i, j);
  rho0[j][i] = rho0[i][j];
  k_mod[j][i] = k_mod[i][j];
  mu[j][i] = mu[i][j];
  h0[j][i] = h0[i][j];
  hmax[j][i] = hmax[i][j];
  visc_corrected[j][i] = visc_corrected[i][j];
  if (i == j && fluid && i == fluid->fluid_type() && h0[i][i] > 0.0) {
    // eqn (13): h = (D/D0) h0 per cell; in drying states the cutoff 2 h follows the largest
    // D/D0 a cell can reach in this run (PlantCellRegistry::largest_reach), + CUT_MARGIN, at
    // most hmax; while fresh (a cell inflates to turgor, D/D0 up to ~1.07): hmax
    double dmax = 0.0;
    const bool drying = fluid->cells().largest_reach(dmax);
    h_cut_ratio = (cut_follow && drying && dmax > 0.0) ? MIN(hmax[i][i], dmax * (1.0 + CUT_MARGIN))
                                                       : hmax[i][i];
    cut[i][i] = 2.0 * h0[i][i] * h_cut_ratio;
    if (comm->me == 0)
      utils::logmesg(
          lmp,
          "{}: fluid type {}: rho0 = {:.6g}, K = {:.6g}, mu = {:.6g}, h0 = {:.6g}, "
          "cutoff 2 h0 x {:.4g} = {:.6g} ({}), c0 = sqrt(7K/rho0) = {:.6g}, CFL dt <= "
          "0.25 h0/c0 = {:.4g}\n",
          STYLE, i, rho0[i][i], k_mod[i][i], mu[i][i], h0[i][i], h_cut_ratio, cut[i][i],
          dmax > 0.0 && h_cut_ratio < hmax[i][i]
              ? fmt::format(
                    "drying: the largest D/D0 a cell reaches in this run, {:.4g}, + {:.0f} %", dmax,
                    100.0 * CUT_MARGIN)
              : std::string("hmax"),
          sqrt(7.0 * k_mod[i][i] / rho0[i][i]),
          0.25 * h0[i][i] / sqrt(7.0 * k_mod[i][i] / rho0[i][i]));
  }
  cut[j][i] = cut[i][j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::write_restart(FILE *fp)
{
  write_restart_settings(fp);    // pair hybrid calls only the *_settings() hooks of its styles
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double v[7] = {rho0[i][j],
                             k_mod[i][j],
                             mu[i][j],
                             h0[i][j],
                             hmax[i][j],
                             cut[i][j],
                             (double) visc_corrected[i][j]};
        fwrite(v, sizeof(double), 7, fp);
      }
    }
}

void PairPlantCellSPH::read_restart(FILE *fp)
{
  allocate();
  read_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      double v[7];
      if (comm->me == 0) utils::sfread(FLERR, v, sizeof(double), 7, fp, nullptr, error);
      MPI_Bcast(v, 7, MPI_DOUBLE, 0, world);
      rho0[i][j] = v[0];
      k_mod[i][j] = v[1];
      mu[i][j] = v[2];
      h0[i][j] = v[3];
      hmax[i][j] = v[4];
      cut[i][j] = v[5];
      visc_corrected[i][j] = (int) v[6];
    }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::write_restart_settings(FILE *fp)
{
  fwrite(&cut_follow, sizeof(int), 1, fp);
}

void PairPlantCellSPH::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &cut_follow, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&cut_follow, 1, MPI_INT, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    if (cut[i][i] > 0.0)
      fmt::print(fp, "{} {} {} {} {} hmax {} viscosity {}\n", i, rho0[i][i], k_mod[i][i], mu[i][i],
                 h0[i][i], hmax[i][i], visc_corrected[i][i] ? "corrected" : "morris");
    else
      fmt::print(fp, "{} none\n", i);
  }
}

void PairPlantCellSPH::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (cut[i][j] > 0.0)
        fmt::print(fp, "{} {} {} {} {} {} hmax {} viscosity {}\n", i, j, rho0[i][j], k_mod[i][j],
                   mu[i][j], h0[i][j], hmax[i][j], visc_corrected[i][j] ? "corrected" : "morris");
      else
        fmt::print(fp, "{} {} none\n", i, j);
    }
}

/* ----------------------------------------------------------------------
   the central (pressure) part of eqn (10) for a pair at rest; no potential energy
------------------------------------------------------------------------- */

double PairPlantCellSPH::single(int i, int j, int itype, int jtype, double rsq,
                                double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  fforce = 0.0;
  if (!fluid || itype != fluid->fluid_type() || jtype != itype) return 0.0;
  tagint *molecule = atom->molecule;
  if (molecule[i] != molecule[j]) return 0.0;
  const tagint c = molecule[i];
  const PlantCellRegistry &cells = fluid->cells();
  const double z = cells.geometry().z[c];
  const double h = h0[itype][itype] * cells.geometry().d_ratio[c];
  const double r = sqrt(rsq);
  if (r >= 2.0 * h) return 0.0;
  const double rho_i = fluid->rhostar()[i] / z, rho_j = fluid->rhostar()[j] / z;
  const double rho_ref = rho0[itype][itype], kk = k_mod[itype][itype];
  const double p_t = cells.schedule().turgor[c];
  const double pf = PlantCellSPH::pressure(rho_i, rho_ref, kk, p_t) / (rho_i * rho_i) +
                    PlantCellSPH::pressure(rho_j, rho_ref, kk, p_t) / (rho_j * rho_j);
  fforce = -atom->rmass[i] * atom->rmass[j] * pf / z * PlantCellSPH::kernel_derivative(r, h) / r;
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void *PairPlantCellSPH::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "rho0") == 0) return (void *) rho0;
  if (strcmp(str, "K") == 0) return (void *) k_mod;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  if (strcmp(str, "h0") == 0) return (void *) h0;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

int PairPlantCellSPH::pack_reverse_comm(int n, int first, double *buf)
{
  return loop.pack_reverse(n, first, buf);
}

void PairPlantCellSPH::unpack_reverse_comm(int n, int *list, double *buf)
{
  loop.unpack_reverse(n, list, buf);
}

/* ---------------------------------------------------------------------- */

double PairPlantCellSPH::memory_usage()
{
  return Pair::memory_usage() + loop.memory_usage();
}

/* ----------------------------------------------------------------------
   time-step bounds of the fluid at its smallest current smoothing length h = h0 D/D0
------------------------------------------------------------------------- */

void PairPlantCellSPH::stable_dt(double &dt_fluid, double &dt_viscous) const
{
  dt_fluid = dt_viscous = HUGE_VAL;
  if (!fluid) return;
  const int ft = fluid->fluid_type();
  const auto &g = fluid->cells().geometry();
  double ratio = HUGE_VAL;
  for (int c = 1; c <= fluid->cells().ncell(); c++)
    if (g.nfluid[c] > 0) ratio = MIN(ratio, g.d_ratio[c]);
  if (ratio == HUGE_VAL) return;
  const double h = h0[ft][ft] * ratio;
  dt_fluid =
      PlantCellStability::cfl(h, PlantCellStability::sound_speed(k_mod[ft][ft], rho0[ft][ft]));
  dt_viscous = PlantCellStability::viscous(h, mu[ft][ft], rho0[ft][ft]);
}
