/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/drying: the per-cell registry (turgor P_T, osmotic potential Pi, permeability
   L_p, cell height Z, smoothing-length ratio D/D0, wall geometry, fluid mass), the time
   integration of the fluid's density and mass, and the health checks that stop a failing run.
   Karunasena et al., Soft Matter 2014, eqns (13), (15), (17)-(19), section 2.5.
------------------------------------------------------------------------- */

#include "fix_plantcell_drying.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "plantcell_compat.h"
#include "plantcell_sph_kernel.h"
#include "plantcell_utils.h"
#include "update.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

static const char STYLE[] = "Fix plantcell/drying";
enum {
  SUM_AREA,
  SUM_PERIM,
  SUM_CX,
  SUM_CY,
  SUM_IXX,
  SUM_IYY,
  SUM_IXY,
  SUM_NFLUID,
  SUM_MFLUID,
  SUM_FLUX,
  NSUM
};

/* ---------------------------------------------------------------------- */

FixPlantCellDrying::FixPlantCellDrying(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), ncell(0), wall_type(0), fluid_type(0), rhostar(nullptr),
    drhostar(nullptr), visc_corr(nullptr), trace_m(nullptr), rho_pressure(nullptr), rho0(0.0),
    k_mod(0.0), bending_on(1), contraction_on(1), contraction_scale(1.0), z0(0.0), beta(0.5),
    area_total(1), check_every(100), density_tol(0.05), dtf(0.0), leaks_last(0), max_deviation(0.0),
    sph(nullptr), stats_step(-1), density_rms(0.0), steps_per_state(0), settle_fraction(0.25),
    hardening(0.0), scale_wall_mass(1), water_mass(0), state(-1), state_start(0),
    internal_group(-1), csv(nullptr), csv_cells(nullptr), intrusions_last(0)
{
  using namespace PlantCellUtils;
  double turgor = NAN, osmotic = NAN, perm = NAN;
  bool have_osmotic = false;
  int iarg = 3;
  auto value = [&](const char *key) -> const char * {
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword '{}' needs a value", STYLE, key);
    return arg[iarg + 1];
  };
  // a keyword with two named values: 1 for the first, 0 for the second
  auto either = [&](const char *key, const char *yes, const char *no) -> int {
    const char *v = value(key);
    if (strcmp(v, yes) == 0) return 1;
    if (strcmp(v, no) != 0)
      error->all(FLERR, "{}: {} must be {} or {}, got '{}'", STYLE, key, yes, no, v);
    return 0;
  };
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "wall") == 0 || strcmp(key, "fluid") == 0) {
      const char *v = value(key);
      const double t = numeric(FLERR, error, STYLE, key, v);
      if (t != floor(t) || t < 1 || t > atom->ntypes)
        error->all(FLERR, "{}: {} type must be an atom type 1-{}, got '{}'", STYLE, key,
                   atom->ntypes, v);
      (strcmp(key, "wall") == 0 ? wall_type : fluid_type) = (int) t;
    } else if (strcmp(key, "turgor") == 0) {
      turgor = numeric(FLERR, error, STYLE, "turgor", value(key));
      require_non_negative(FLERR, error, STYLE, "turgor P_T", turgor);
    } else if (strcmp(key, "osmotic") == 0) {
      osmotic = numeric(FLERR, error, STYLE, "osmotic", value(key));
      if (osmotic > 0.0)
        error->all(FLERR, "{}: osmotic potential Pi must be <= 0, got {}", STYLE, osmotic);
      have_osmotic = true;
    } else if (strcmp(key, "permeability") == 0) {
      perm = numeric(FLERR, error, STYLE, "permeability", value(key));
      require_non_negative(FLERR, error, STYLE, "permeability L_p", perm);
    } else if (strcmp(key, "states") == 0) {
      // a list of moisture states X/X0, each in (0, 1]
      states.clear();
      int k = iarg + 1;
      while (k < narg && (isdigit(arg[k][0]) || arg[k][0] == '.' || arg[k][0] == '-')) {
        const double x = numeric(FLERR, error, STYLE, "states", arg[k]);
        if (!(x > 0.0 && x <= 1.0))
          error->all(FLERR, "{}: moisture state X/X0 must be in (0, 1], got {}", STYLE, x);
        states.push_back(x);
        k++;
      }
      if (states.empty())
        error->all(FLERR, "{}: keyword 'states' needs a list of X/X0 values, got '{}'", STYLE,
                   k < narg ? arg[k] : "nothing");
      iarg = k;
      continue;
    } else if (strcmp(key, "steps") == 0) {
      const double n = numeric(FLERR, error, STYLE, "steps", value(key));
      if (n != floor(n) || n < 1)
        error->all(FLERR, "{}: steps (per state) must be an integer >= 1, got {}", STYLE, n);
      steps_per_state = (bigint) n;
    } else if (strcmp(key, "settle") == 0) {
      settle_fraction = numeric(FLERR, error, STYLE, "settle", value(key));
      if (!(settle_fraction >= 0.0 && settle_fraction < 1.0))
        error->all(FLERR, "{}: settle (fraction of a state) must be in [0, 1), got {}", STYLE,
                   settle_fraction);
    } else if (strcmp(key, "hardening") == 0) {
      hardening = numeric(FLERR, error, STYLE, "hardening", value(key));
      if (!(hardening >= 0.0 && hardening <= 1.0))
        error->all(FLERR, "{}: hardening must be in [0, 1], got {}", STYLE, hardening);
    } else if (strcmp(key, "wall_mass") == 0) {
      scale_wall_mass = either(key, "scale", "fixed");
    } else if (strcmp(key, "water") == 0) {
      water_mass = 1 - either(key, "turgor", "mass");
    } else if (strcmp(key, "internal") == 0) {
      const char *v = value(key);
      internal_group = group->find(v);
      if (internal_group < 0)
        error->all(FLERR, "{}: internal: group '{}' does not exist", STYLE, v);
    } else if (strcmp(key, "output") == 0) {
      csv_path = value(key);
    } else if (strcmp(key, "height") == 0) {
      z0 = numeric(FLERR, error, STYLE, "height", value(key));
      require_positive(FLERR, error, STYLE, "height Z0", z0);
    } else if (strcmp(key, "beta") == 0) {
      beta = numeric(FLERR, error, STYLE, "beta", value(key));
      if (beta < 0.0 || beta > 1.0)
        error->all(FLERR, "{}: beta must be in [0, 1], got {}", STYLE, beta);
    } else if (strcmp(key, "area") == 0) {
      area_total = either(key, "total", "lateral");
    } else if (strcmp(key, "check") == 0) {
      const double c = numeric(FLERR, error, STYLE, "check", value(key));
      if (c != floor(c) || c < 0)
        error->all(FLERR, "{}: check must be an integer >= 0 (steps), got {}", STYLE, c);
      check_every = (int) c;
    } else if (strcmp(key, "density_tolerance") == 0) {
      density_tol = numeric(FLERR, error, STYLE, "density_tolerance", value(key));
      if (!(density_tol > 0.0 && density_tol < 1.0))
        error->all(FLERR, "{}: density_tolerance must be in (0, 1), got {}", STYLE, density_tol);
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (see doc/fix_plantcell_drying.rst)", STYLE, key);
    iarg += 2;
  }
  if (fluid_type == 0)
    error->all(FLERR, "{}: keyword 'fluid' (fluid atom type) is required", STYLE);
  if (wall_type == fluid_type)
    error->all(FLERR, "{}: wall and fluid must be different atom types, got {} for both", STYLE,
               wall_type);
  if (std::isnan(turgor)) error->all(FLERR, "{}: keyword 'turgor' (P_T) is required", STYLE);
  if (std::isnan(perm))
    error->all(FLERR, "{}: keyword 'permeability' (L_p, 0 for no osmotic flux) is required", STYLE);
  if (z0 <= 0.0) error->all(FLERR, "{}: keyword 'height' (Z0) is required", STYLE);
  if (!have_osmotic) osmotic = -turgor;    // eqn (19) with Pi = -P_T (Table 1)
  if (!states.empty() && steps_per_state == 0)
    error->all(FLERR, "{}: keyword 'states' needs 'steps' (steps per state)", STYLE);
  if (states.empty() && (steps_per_state > 0 || hardening > 0.0 || water_mass))
    error->all(FLERR, "{}: 'steps', 'hardening' and 'water mass' need a 'states' list", STYLE);
  if (water_mass && !(perm > 0.0))
    error->all(FLERR, "{}: 'water mass' drains the cells through eqn (19): needs permeability > 0",
               STYLE);
  if (states.empty() && !csv_path.empty())
    error->all(FLERR, "{}: 'output' writes one row per state and needs a 'states' list", STYLE);
  if (!states.empty() && wall_type == 0)
    error->all(FLERR, "{}: a moisture schedule ('states') needs 'wall' (the wall atom type)",
               STYLE);
  if (!atom->molecule_flag)
    error->all(FLERR, "{}: needs molecule IDs (cell = molecule): use atom_style angle or full",
               STYLE);
  if (domain->dimension != 2)
    error->all(FLERR, "{}: the cell model is 2-d: use 'dimension 2'", STYLE);

  p_turgor0 = turgor;
  p_osmotic0 = osmotic;
  l_p0 = perm;
  resize_cells(count_cells());

  restart_global = 1;
  restart_peratom = 1;
  comm_forward = 3;
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 5;
  extvector = 0;
  peratom_flag = 1;    // per atom: rho, P (fluid; 0 for other atoms), for dumps
  size_peratom_cols = 2;
  peratom_freq = 1;
  array_flag = 1;
  size_array_rows = ncell;    // updated by resize_cells()
  size_array_cols = 10;
  extarray = 0;
  global_freq = 1;

  fill_masses(false);
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) {
    rhostar[i] = drhostar[i] = trace_m[i] = 0.0;
    visc_corr[i] = 1.0;
  }
}

/* ---------------------------------------------------------------------- */

FixPlantCellDrying::~FixPlantCellDrying()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(rhostar);
  memory->destroy(drhostar);
  memory->destroy(visc_corr);
  memory->destroy(trace_m);
  memory->destroy(rho_pressure);
  if (csv) fclose(csv);
  if (csv_cells) fclose(csv_cells);
}

/* ----------------------------------------------------------------------
   number of cells = largest molecule ID; every atom of the group needs one >= 1
------------------------------------------------------------------------- */

int FixPlantCellDrying::count_cells()
{
  tagint mmax = 0, mmax_all = 0;
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (atom->molecule[i] < 1) bad = 1;
    mmax = MAX(mmax, atom->molecule[i]);
  }
  int bad_all = 0;
  MPI_Allreduce(&bad, &bad_all, 1, MPI_INT, MPI_MAX, world);
  if (bad_all) error->all(FLERR, "{}: every atom needs a molecule (cell) ID >= 1", STYLE);
  MPI_Allreduce(&mmax, &mmax_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (mmax_all < 1) error->all(FLERR, "{}: no atom has a molecule (cell) ID >= 1", STYLE);
  if (mmax_all > 10000000)
    error->all(FLERR, "{}: molecule IDs up to {} are too many cells", STYLE, mmax_all);
  return (int) mmax_all;
}

/* ----------------------------------------------------------------------
   grow the registry to n cells; new cells get the fix's turgor, osmotic and L_p values
------------------------------------------------------------------------- */

void FixPlantCellDrying::resize_cells(int n)
{
  if (n <= ncell) return;
  const int n1 = n + 1;
  p_turgor.resize(n1, p_turgor0);
  p_osmotic.resize(n1, p_osmotic0);
  l_p.resize(n1, l_p0);
  z_cell.resize(n1, z0);
  d_ratio.resize(n1, 1.0);
  for (auto *v : {&area, &perimeter, &perimeter0, &diameter0, &area_c, &mfluid, &mflux_total,
                  &flux_local, &p_mean, &p_sq, &rho_mean})
    v->resize(n1, 0.0);
  for (auto *v : {&cx, &cy, &major, &minor, &ref_x, &ref_y, &radial}) v->resize(n1, 0.0);
  moisture.resize(n1, 1.0);
  nfluid.resize(n1, 0);
  ncell = n;
  size_array_rows = ncell;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellDrying::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::init()
{
  resize_cells(count_cells());    // cells may have been added since the fix was defined
  // internal cells: any atom in the 'internal' group (all cells without the keyword)
  is_internal.assign(ncell + 1, internal_group < 0 ? 1 : 0);
  if (internal_group >= 0) {
    const int bit = group->bitmask[internal_group];
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & bit) is_internal[atom->molecule[i]] = 1;
    MPI_Allreduce(MPI_IN_PLACE, is_internal.data(), ncell + 1, MPI_INT, MPI_MAX, world);
  }
  int count = 0;
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, style) == 0) count++;
  if (count > 1) error->all(FLERR, "{}: only one instance is allowed, found {}", STYLE, count);
  if (!atom->rmass_flag && schedule() && scale_wall_mass)
    error->all(FLERR,
               "{}: scaling the wall mass needs per-atom masses: define pair_style "
               "plantcell/sph first, or 'wall_mass fixed'",
               STYLE);

  sph = force->pair_match("plantcell/sph", 1, 0);
  bigint nf = 0, nf_all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->type[i] == fluid_type) nf++;
  MPI_Allreduce(&nf, &nf_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nf_all > 0 && !atom->rmass_flag)
    error->all(FLERR,
               "{}: fluid needs per-atom masses (rmass); pair_style plantcell/sph "
               "creates them",
               STYLE);
  if (nf_all > 0 && !sph)
    error->all(FLERR, "{}: fluid atoms of type {} need pair_style plantcell/sph", STYLE,
               fluid_type);
  if (sph) {
    int dim = 0;
    auto rho0_arr = static_cast<double **>(sph->extract("rho0", dim));
    auto k_arr = static_cast<double **>(sph->extract("K", dim));
    if (!rho0_arr || !k_arr || dim != 2)
      error->all(FLERR, "{}: cannot read rho0 and K from pair plantcell/sph", STYLE);
    rho0 = rho0_arr[fluid_type][fluid_type];
    k_mod = k_arr[fluid_type][fluid_type];
    if (!(rho0 > 0.0))
      error->all(FLERR, "{}: pair plantcell/sph has no coefficients for fluid type {} {}", STYLE,
                 fluid_type, fluid_type);
  }
  dtf = 0.5 * update->dt;

  // wall particles of a cell must be numbered consecutively: tag range per cell
  const int n1 = ncell + 1;
  tag_min.assign(n1, MAXTAGINT);
  tag_max.assign(n1, 0);
  std::vector<bigint> nwall(n1, 0), nwall_all(n1, 0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != wall_type) continue;
    const tagint c = atom->molecule[i];
    if (c < 1 || c > ncell)
      error->one(FLERR, "{}: wall atom {} has molecule ID {} outside 1-{}", STYLE, atom->tag[i], c,
                 ncell);
    tag_min[c] = MIN(tag_min[c], atom->tag[i]);
    tag_max[c] = MAX(tag_max[c], atom->tag[i]);
    nwall[c]++;
  }
  MPI_Allreduce(MPI_IN_PLACE, tag_min.data(), n1, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, tag_max.data(), n1, MPI_LMP_TAGINT, MPI_MAX, world);
  MPI_Allreduce(nwall.data(), nwall_all.data(), n1, MPI_LMP_BIGINT, MPI_SUM, world);
  for (int c = 1; c <= ncell; c++)
    if (nwall_all[c] > 0 && (bigint) (tag_max[c] - tag_min[c] + 1) != nwall_all[c])
      error->all(FLERR, "{}: cell {}: its {} wall particles need consecutive atom IDs, found {}-{}",
                 STYLE, c, nwall_all[c], tag_min[c], tag_max[c]);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::setup(int /*vflag*/)
{
  if (schedule() && state < 0) {
    // radial position of each cell in the tissue (0 centre .. 1 outermost), for hardening
    double sx = 0.0, sy = 0.0, n = 0.0, rmax = 0.0;
    for (int c = 1; c <= ncell; c++)
      if (area[c] > 0.0) {
        sx += cx[c];
        sy += cy[c];
        n += 1.0;
      }
    if (n > 0.0) {
      sx /= n;
      sy /= n;
    }
    for (int c = 1; c <= ncell; c++) {
      radial[c] = (area[c] > 0.0) ? sqrt((cx[c] - sx) * (cx[c] - sx) + (cy[c] - sy) * (cy[c] - sy))
                                  : 0.0;
      rmax = MAX(rmax, radial[c]);
    }
    for (int c = 1; c <= ncell; c++) radial[c] = (rmax > 0.0) ? radial[c] / rmax : 0.0;
    if (csv_path.size() && comm->me == 0) {
      csv = fopen(csv_path.c_str(), "w");
      if (!csv) error->one(FLERR, "{}: cannot open output file '{}'", STYLE, csv_path);
      fmt::print(csv, "state,X_nominal,time,P_T,P_mean,moisture,A,A_sd,D,D_sd,P,P_sd,R,R_sd,"
                      "EL,EL_sd,C,C_sd,area_change_last10pct,leaks,intrusions,density_deviation,"
                      "density_rms\n");
      fflush(csv);
      const std::string cells_path = csv_path + ".cells";
      csv_cells = fopen(cells_path.c_str(), "w");
      if (!csv_cells) error->one(FLERR, "{}: cannot open output file '{}'", STYLE, cells_path);
      fmt::print(csv_cells, "state,X_nominal,cell,internal,radial,cx,cy,A,D,P,R,EL,C,fluid_mass,"
                            "X,P_mean\n");
    }
    start_state(0);
  }
  end_of_step();
}

/* ----------------------------------------------------------------------
   state i of the schedule: per cell X/X0 (drier outside with hardening > 0), turgor
   P_T = X/X0 P_T0, osmotic potential -P_T (section 2.5), wall mass scaled with X/X0;
   bending and contraction off for the settling phase
------------------------------------------------------------------------- */

void FixPlantCellDrying::start_state(int i)
{
  state = i;
  state_start = update->ntimestep;
  const double x = states[i];
  for (int c = 1; c <= ncell; c++) {
    const double xc = cell_moisture(i, c);
    moisture[c] = xc;
    p_turgor[c] = xc * p_turgor0;
    p_osmotic[c] = (p_turgor0 > 0.0) ? p_osmotic0 / p_turgor0 * p_turgor[c] : p_osmotic0;
  }
  if (scale_wall_mass && atom->rmass_flag && atom->mass && atom->mass_setflag[wall_type]) {
    for (int k = 0; k < atom->nlocal; k++)
      if (atom->type[k] == wall_type)
        atom->rmass[k] = atom->mass[wall_type] * moisture[atom->molecule[k]];
  }
  const bool settle = settle_fraction > 0.0;
  bending_on = contraction_on = settle ? 0 : 1;
  contraction_scale = settle ? 0.0 : 1.0;
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: state {} of {}: X/X0 = {:.4g}, P_T = {:.6g}, {} steps{}\n", STYLE,
                   i + 1, states.size(), x, x * p_turgor0, steps_per_state,
                   settle ? fmt::format(" (first {} settling: bending and contraction off)",
                                        (bigint) llround(settle_fraction * steps_per_state))
                          : "");
}

/* ----------------------------------------------------------------------
   X/X0 of cell c in state i: X_i (1 - H r_c (1 - X_i)), drier outside with hardening H > 0
------------------------------------------------------------------------- */

double FixPlantCellDrying::cell_moisture(int i, int c) const
{
  const double x = states[i];
  return x * (1.0 - hardening * radial[c] * (1.0 - x));
}

/* ----------------------------------------------------------------------
   water mass: the fluid mass cell c should have at step k of state i >= 1, relative to the
   first state's final mass: ramped linearly from the last state's X to this one's over the
   settling and contraction ramp (2 x settle, or half the state without settling), then held
------------------------------------------------------------------------- */

double FixPlantCellDrying::target_mass_ratio(int i, int c, bigint k) const
{
  const double ramp = (settle_fraction > 0.0) ? 2.0 * settle_fraction * steps_per_state
                                              : 0.5 * steps_per_state;
  const double s = MIN(1.0, (double) k / MAX(1.0, ramp));
  const double x_prev = cell_moisture(i - 1, c), x_now = cell_moisture(i, c);
  return (x_prev + s * (x_now - x_prev)) / cell_moisture(0, c);
}

/* ----------------------------------------------------------------------
   per-cell shape quantities: A, D = sqrt(4A/pi), P, R = 4 pi A / P^2,
   EL = major/minor axis, C = D / major axis, fluid mass
------------------------------------------------------------------------- */

void FixPlantCellDrying::cell_quantities(int c, double *q) const
{
  const double a = MAX(area[c], 0.0);
  q[0] = a;
  q[1] = sqrt(4.0 * a / MY_PI);
  q[2] = perimeter[c];
  q[3] = (perimeter[c] > 0.0) ? 4.0 * MY_PI * a / (perimeter[c] * perimeter[c]) : 0.0;
  q[4] = (minor[c] > 0.0) ? major[c] / minor[c] : 0.0;
  q[5] = (major[c] > 0.0) ? q[1] / major[c] : 0.0;
  q[6] = mfluid[c];
}

/* ----------------------------------------------------------------------
   mean and standard deviation over the internal cells (all cells without 'internal') of
   each quantity divided by its reference value (ref: per cell x NQ, empty: none)
------------------------------------------------------------------------- */

void FixPlantCellDrying::internal_means(const std::vector<double> &ref, double *mean,
                                        double *sd) const
{
  double sum[NQ] = {0}, sq[NQ] = {0};
  int n = 0;
  double q[NQ];
  for (int c = 1; c <= ncell; c++) {
    if (!is_internal[c] || perimeter[c] <= 0.0) continue;
    cell_quantities(c, q);
    for (int k = 0; k < NQ; k++) {
      const double r = ref.empty() ? 1.0 : ref[NQ * c + k];
      const double v = (r != 0.0) ? q[k] / r : 0.0;
      sum[k] += v;
      sq[k] += v * v;
    }
    n++;
  }
  for (int k = 0; k < NQ; k++) {
    mean[k] = n ? sum[k] / n : 0.0;
    sd[k] = (n > 1) ? sqrt(MAX(0.0, (sq[k] - n * mean[k] * mean[k]) / (n - 1))) : 0.0;
  }
}

/* ----------------------------------------------------------------------
   end of a state: record (the first state is the fresh reference), check, report
------------------------------------------------------------------------- */

void FixPlantCellDrying::end_state()
{
  fluid_statistics();
  leaks_last = count_leaks();
  intrusions_last = count_intrusions();
  const int n1 = ncell + 1;
  if (state == 0) {
    fresh.assign(NQ * n1, 0.0);
    for (int c = 1; c <= ncell; c++) cell_quantities(c, &fresh[NQ * c]);
  }
  double mean[NQ], sd[NQ], absolute[NQ], dummy[NQ];
  internal_means(fresh, mean, sd);
  internal_means(std::vector<double>(), absolute, dummy);
  const double change = (area_at_90 > 0.0) ? (absolute[0] - area_at_90) / area_at_90 : 0.0;
  double psum = 0.0, np = 0.0;
  for (int c = 1; c <= ncell; c++)
    if (is_internal[c] && nfluid[c] > 0) {
      psum += p_mean[c];
      np += 1.0;
    }
  const double pm = np > 0 ? psum / np : 0.0;
  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "{}: end of state {} (X/X0 = {:.4g}): A/A0 = {:.4f} +- {:.4f}, D/D0 = {:.4f}, "
                   "P/P0 = {:.4f}, R/R0 = {:.4f}, EL/EL0 = {:.4f}, C/C0 = {:.4f}, moisture "
                   "(fluid mass) {:.4f}, mean P = {:.6g}, area change over the last 10 % {:.2e}, "
                   "leaks {}, intrusions {}\n",
                   STYLE, state + 1, states[state], mean[0], sd[0], mean[1], mean[2], mean[3],
                   mean[4], mean[5], mean[6], pm, change, leaks_last, intrusions_last);
    if (csv) {
      fmt::print(csv, "{},{},{},{},{},{}", state + 1, states[state], update->ntimestep * update->dt,
                 states[state] * p_turgor0, pm, mean[6]);
      for (int k = 0; k < 6; k++) fmt::print(csv, ",{},{}", mean[k], sd[k]);
      fmt::print(csv, ",{},{},{},{},{}\n", change, leaks_last, intrusions_last, max_deviation,
                 density_rms);
      fflush(csv);
    }
    if (csv_cells) {
      double q[NQ];
      for (int c = 1; c <= ncell; c++) {
        cell_quantities(c, q);
        fmt::print(csv_cells, "{},{},{},{},{},{},{}", state + 1, states[state], c, is_internal[c],
                   radial[c], cx[c], cy[c]);
        for (int k = 0; k < NQ; k++) fmt::print(csv_cells, ",{}", q[k]);
        fmt::print(csv_cells, ",{},{}\n", moisture[c], p_mean[c]);
      }
      fflush(csv_cells);
    }
  }
  if (leaks_last > 0 || intrusions_last > 0)
    error->all(FLERR, "{}: state {}: {} fluid leak(s), {} wall particle(s) inside other cells",
               STYLE, state + 1, leaks_last, intrusions_last);
}

/* ----------------------------------------------------------------------
   first call: fill unset masses from per-type masses and rho* = Z0 rho0 for fluid
------------------------------------------------------------------------- */

void FixPlantCellDrying::setup_pre_force(int vflag)
{
  fill_masses(true);
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (type[i] == fluid_type && rhostar[i] <= 0.0) rhostar[i] = z0 * rho0;
  pre_force(vflag);
}

/* ----------------------------------------------------------------------
   per-atom masses still 0 (atoms read or created after pair_style plantcell/sph made them)
   take the per-type mass; done when the fix is defined (so that e.g. 'velocity create'
   after it sees real masses) and again at setup, where a missing mass is an error
------------------------------------------------------------------------- */

void FixPlantCellDrying::fill_masses(bool required)
{
  if (!atom->rmass_flag) return;
  double *rmass = atom->rmass;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (rmass[i] > 0.0) continue;
    if (atom->mass && atom->mass_setflag[type[i]] && atom->mass[type[i]] > 0.0)
      rmass[i] = atom->mass[type[i]];
    else if (required)
      error->one(FLERR, "{}: atom {} has no mass: set it per type ('mass') or per atom", STYLE,
                 atom->tag[i]);
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::initial_integrate(int /*vflag*/)
{
  // eqn (16) half step; velocity Verlet: rho*(t+dt) = rho*(t) + dt/2 [D(t) + D(t+dt)]
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (type[i] == fluid_type) rhostar[i] += dtf * drhostar[i];
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::pre_force(int /*vflag*/)
{
  PlantCellCompat::forward_comm(comm, this);
  cell_geometry();
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::rho_of(int i) const
{
  return rhostar[i] / z_cell[atom->molecule[i]];
}

/* ----------------------------------------------------------------------
   entry n of the bond list as a directed wall edge p -> q of the counter-clockwise polygon
   of cell c (unwrapped coordinates, anchored at the local atom of the entry); false if it
   is no wall bond or (newton_bond off) the other rank counts it. Counter-clockwise is
   increasing atom ID, closing from the last to the first.
------------------------------------------------------------------------- */

bool FixPlantCellDrying::wall_edge(int n, tagint &c, double *pq) const
{
  int **bondlist = neighbor->bondlist;
  const int i0 = bondlist[n][0], i1 = bondlist[n][1];    // i0 is local
  int *type = atom->type;
  tagint *tag = atom->tag;
  tagint *molecule = atom->molecule;
  if (type[i0] != wall_type || type[i1] != wall_type) return false;
  c = molecule[i0];
  if (molecule[i1] != c) return false;    // a pectin bond between cells
  const int lo = (tag[i0] < tag[i1]) ? i0 : i1, hi = (lo == i0) ? i1 : i0;
  // newton_bond on: each bond is listed once; off: on both ranks, count it where lo is local
  if (!force->newton_bond && lo >= atom->nlocal) return false;
  const tagint ta = tag[lo], tb = tag[hi];
  bool forward = true;
  if (tb == ta + 1)
    forward = true;
  else if (ta == tag_min[c] && tb == tag_max[c])
    forward = false;
  else
    error->one(FLERR, "{}: wall bond {}-{} of cell {} does not join consecutive wall particles",
               STYLE, ta, tb, c);
  double u0[3];
  domain->unmap(atom->x[i0], atom->image[i0], u0);
  double **x = atom->x;
  const double u1x = u0[0] + x[i1][0] - x[i0][0], u1y = u0[1] + x[i1][1] - x[i0][1];
  const bool i0_is_p = (forward == (i0 == lo));
  pq[0] = i0_is_p ? u0[0] : u1x;
  pq[1] = i0_is_p ? u0[1] : u1y;
  pq[2] = i0_is_p ? u1x : u0[0];
  pq[3] = i0_is_p ? u1y : u0[1];
  return true;
}

/* ----------------------------------------------------------------------
   one reduction per step: wall polygon area and perimeter (shoelace over the wall bonds,
   oriented by consecutive atom IDs), fluid counts, mass, pressure, density; mass flux of the
   last step. Then Z (eqn 18), D/D0 (eqn 13) and A_c (eqn 19) per cell.
------------------------------------------------------------------------- */

void FixPlantCellDrying::cell_geometry()
{
  const int n1 = ncell + 1;
  std::vector<double> sums(NSUM * n1, 0.0);
  double **x = atom->x;
  tagint *tag = atom->tag;
  tagint *molecule = atom->molecule;
  int *type = atom->type;
  const int nlocal = atom->nlocal;

  // Neighbor keeps no bond list (and an undefined count) without a bond style
  const int nbondlist = force->bond ? neighbor->nbondlist : 0;
  double pq[4];
  tagint c;
  for (int n = 0; n < nbondlist; n++) {
    if (!wall_edge(n, c, pq)) continue;
    const double dx = pq[2] - pq[0], dy = pq[3] - pq[1];
    sums[SUM_PERIM * n1 + c] += sqrt(dx * dx + dy * dy);
    // directed edge p -> q of the counter-clockwise polygon, relative to the cell's
    // reference point (last step's centroid): shoelace area, centroid, second moments
    const double px = pq[0] - ref_x[c], py = pq[1] - ref_y[c];
    const double qx = pq[2] - ref_x[c], qy = pq[3] - ref_y[c];
    const double cr = px * qy - qx * py;
    sums[SUM_AREA * n1 + c] += 0.5 * cr;
    sums[SUM_CX * n1 + c] += (px + qx) * cr / 6.0;
    sums[SUM_CY * n1 + c] += (py + qy) * cr / 6.0;
    sums[SUM_IXX * n1 + c] += (py * py + py * qy + qy * qy) * cr / 12.0;
    sums[SUM_IYY * n1 + c] += (px * px + px * qx + qx * qx) * cr / 12.0;
    sums[SUM_IXY * n1 + c] += (px * qy + 2.0 * px * py + 2.0 * qx * qy + qx * py) * cr / 24.0;
  }

  double dev_local = 0.0;
  int dev_tag = 0;
  std::vector<double> inv_zrho0(n1);
  for (int c = 1; c <= ncell; c++) inv_zrho0[c] = 1.0 / (z_cell[c] * rho0);
  for (int i = 0; i < nlocal; i++) {
    if (type[i] != fluid_type) continue;
    const tagint c = molecule[i];
    sums[SUM_NFLUID * n1 + c] += 1.0;
    sums[SUM_MFLUID * n1 + c] += atom->rmass[i];
    double dev = fabs(rhostar[i] * inv_zrho0[c] - 1.0);    // |rho/rho0 - 1|
    if (!std::isfinite(dev) || !std::isfinite(x[i][0]) || !std::isfinite(atom->v[i][0]))
      dev = 1e300;
    if (dev > dev_local) {
      dev_local = dev;
      dev_tag = (int) tag[i];
    }
  }
  // mass exchanged in the last final_integrate, reduced here with everything else
  for (int c = 1; c <= ncell; c++) sums[SUM_FLUX * n1 + c] = flux_local[c];
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), NSUM * n1, MPI_DOUBLE, MPI_SUM, world);

  struct {
    double value;
    int tag;
  } in = {dev_local, dev_tag}, out;
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  max_deviation = out.value;

  for (int c = 1; c <= ncell; c++) {
    area[c] = sums[SUM_AREA * n1 + c];
    perimeter[c] = sums[SUM_PERIM * n1 + c];
    if (area[c] > 0.0) {
      // centroid and the ellipse of equal second moments (semi-axes 2 sqrt(lambda/A))
      const double mx = sums[SUM_CX * n1 + c] / area[c], my = sums[SUM_CY * n1 + c] / area[c];
      const double ixx = sums[SUM_IXX * n1 + c] / area[c] - my * my;    // <y^2>
      const double iyy = sums[SUM_IYY * n1 + c] / area[c] - mx * mx;    // <x^2>
      const double ixy = sums[SUM_IXY * n1 + c] / area[c] - mx * my;
      const double tr = 0.5 * (ixx + iyy);
      const double disc = sqrt(MAX(0.0, 0.25 * (iyy - ixx) * (iyy - ixx) + ixy * ixy));
      major[c] = 4.0 * sqrt(MAX(0.0, tr + disc));    // full axis lengths
      minor[c] = 4.0 * sqrt(MAX(0.0, tr - disc));
      cx[c] = ref_x[c] + mx;
      cy[c] = ref_y[c] + my;
      ref_x[c] = cx[c];
      ref_y[c] = cy[c];
    }
    nfluid[c] = (int) sums[SUM_NFLUID * n1 + c];
    mfluid[c] = sums[SUM_MFLUID * n1 + c];
    mflux_total[c] += sums[SUM_FLUX * n1 + c];
    flux_local[c] = 0.0;
    if (perimeter[c] > 0.0) {
      if (area[c] <= 0.0)
        error->all(FLERR, "{}: cell {} wall area {} <= 0: wall IDs must run counter-clockwise",
                   STYLE, c, area[c]);
      if (perimeter0[c] <= 0.0) {    // the fresh geometry, first step
        perimeter0[c] = perimeter[c];
        diameter0[c] = sqrt(4.0 * area[c] / MY_PI);
      }
      // eqn (18) with the cell's mean wall stretch lambda = P/P0 (README erratum 10)
      const double lambda = perimeter[c] / perimeter0[c];
      const double l6 = pow(lambda, 6.0);
      const double alpha = sqrt(0.5 * (beta + sqrt(beta * beta - 4.0 * (beta - 1.0) / l6)));
      z_cell[c] = alpha * lambda * z0;
      d_ratio[c] = sqrt(4.0 * area[c] / MY_PI) / diameter0[c];    // eqn (13): D/D0
      area_c[c] = perimeter[c] * z_cell[c] + (area_total ? 2.0 * area[c] : 0.0);
    } else {
      z_cell[c] = z0;
      d_ratio[c] = 1.0;
      area_c[c] = 0.0;
    }
  }

  if (max_deviation > density_tol) {
    if (max_deviation >= 1e300)
      error->all(FLERR, "{}: non-finite value at atom {} step {}: unstable, reduce the time step",
                 STYLE, out.tag, update->ntimestep);
    error->all(FLERR,
               "{}: density off by {:.3g} % at atom {} step {} (limit {:.3g} %): dt > CFL or leak",
               STYLE, 100.0 * max_deviation, out.tag, update->ntimestep, 100.0 * density_tol);
  }
}

/* ----------------------------------------------------------------------
   osmotic mass flux, eqn (19): dm_i/dt = -A_c L_p rho_i (P_i + Pi) / n_i, integrated
   implicitly (linearized backward Euler in m_i): the explicit step is unstable for Table 1
   values (relaxation time ~1e-10 s << dt). rho* follows the mass (third term of eqn 15).
------------------------------------------------------------------------- */

void FixPlantCellDrying::exchange_mass()
{
  const double dt = update->dt;
  double *rmass = atom->rmass;
  int *type = atom->type;
  tagint *molecule = atom->molecule;
  if (water_mass && state >= 1 && !fresh.empty()) {
    // water mass: the surroundings' water potential is set per cell so that eqn (19) drains
    // the cell to its prescribed fluid mass m*: the osmotic potential of a cell holding too
    // much water is lowered by K (m/m* - 1), K the EOS constant (one step then closes about
    // 1/7 of the gap, whatever the units), never below a pressure of 0. After the schedule
    // the last state's mass is kept.
    const int last = (int) states.size() - 1;
    const int i_state = MIN(state, last);
    const bigint k = (state > last) ? steps_per_state : update->ntimestep - state_start;
    for (int c = 1; c <= ncell; c++) {
      const double target = target_mass_ratio(i_state, c, k) * fresh_fluid_mass(c);
      if (target <= 0.0 || mfluid[c] <= 0.0) continue;
      p_osmotic[c] = -MAX(0.0, p_turgor[c] - k_mod * (mfluid[c] / target - 1.0));
    }
  }
  for (int i = 0; i < atom->nlocal; i++) {
    if (type[i] != fluid_type) continue;
    const tagint c = molecule[i];
    if (l_p[c] <= 0.0 || area_c[c] <= 0.0 || nfluid[c] == 0) continue;
    const double rho = rho_of(i);
    const double p = PlantCellSPH::pressure(rho, rho0, k_mod, p_turgor[c]);
    const double kflux = area_c[c] * l_p[c] * rho / nfluid[c];
    const double dpdm = PlantCellSPH::pressure_slope(rho, rho0, k_mod) * rho / rmass[i];
    const double dm = -dt * kflux * (p + p_osmotic[c]) / (1.0 + dt * kflux * dpdm);
    const double mnew = rmass[i] + dm;
    rhostar[i] *= mnew / rmass[i];
    rmass[i] = mnew;
    flux_local[c] += dm;    // reduced at the next cell_geometry()
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::final_integrate()
{
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (type[i] == fluid_type) rhostar[i] += dtf * drhostar[i];
  exchange_mass();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::end_of_step()
{
  // per-atom output: density and pressure of eqn (14)
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] == fluid_type) {
      const double rho = rho_of(i);
      rho_pressure[i][0] = rho;
      rho_pressure[i][1] = PlantCellSPH::pressure(rho, rho0, k_mod, p_turgor[atom->molecule[i]]);
    } else
      rho_pressure[i][0] = rho_pressure[i][1] = 0.0;
  }
  if (schedule() && state >= 0) {
    const bigint k = update->ntimestep - state_start;
    const bigint settle = llround(settle_fraction * steps_per_state);
    if (k == settle && settle > 0) {
      bending_on = contraction_on = 1;
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "{}: state {}: settling done, bending on, contraction ramped in "
                       "over {} steps\n",
                       STYLE, state + 1, settle);
    }
    // switching the contraction on at once shocks the fluid: ramp it over one settling length
    if (settle > 0 && k >= settle) contraction_scale = MIN(1.0, (double) (k - settle) / settle);
    if (k == llround(0.9 * steps_per_state)) {
      double absolute[NQ], dummy[NQ];
      internal_means(std::vector<double>(), absolute, dummy);
      area_at_90 = absolute[0];
    }
    if (k == steps_per_state) {
      end_state();
      if (state + 1 < (int) states.size())
        start_state(state + 1);
      else {
        state = (int) states.size();    // done: keep the last state's values
        if (comm->me == 0) utils::logmesg(lmp, "{}: moisture schedule complete\n", STYLE);
      }
    }
  }
  if (check_every > 0 && update->ntimestep % check_every == 0) {
    leaks_last = count_leaks();
    if (leaks_last > 0)
      error->all(FLERR, "{}: leak: {} fluid particle(s) outside their cell wall at step {}", STYLE,
                 leaks_last, update->ntimestep);
  }
}

/* ----------------------------------------------------------------------
   every rank gets all wall edges (cell, x1, y1, x2, y2), unwrapped, each bond once
------------------------------------------------------------------------- */

void FixPlantCellDrying::gather_wall_edges(std::vector<double> &all)
{
  std::vector<double> edges;
  const int nbondlist = force->bond ? neighbor->nbondlist : 0;
  double pq[4];
  tagint c;
  for (int n = 0; n < nbondlist; n++)
    if (wall_edge(n, c, pq)) edges.insert(edges.end(), {(double) c, pq[0], pq[1], pq[2], pq[3]});
  int nmine = (int) edges.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  all.assign(displs[nprocs - 1] + counts[nprocs - 1], 0.0);
  MPI_Allgatherv(edges.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
}

/* ----------------------------------------------------------------------
   even-odd rule: is point p inside the polygon made of the given edges of `all`
------------------------------------------------------------------------- */

bool FixPlantCellDrying::inside_polygon(const double *p, const std::vector<double> &all,
                                        const std::vector<int> &edges)
{
  bool in = false;
  for (int e : edges) {
    const double x1 = all[e + 1], y1 = all[e + 2], x2 = all[e + 3], y2 = all[e + 4];
    if ((y1 > p[1]) != (y2 > p[1]) && p[0] < x1 + (p[1] - y1) * (x2 - x1) / (y2 - y1)) in = !in;
  }
  return in;
}

/* ----------------------------------------------------------------------
   fluid particles outside their own cell's wall polygon (even-odd rule); every rank gets
   all wall edges once (n_cells x N_w x 5 doubles)
------------------------------------------------------------------------- */

int FixPlantCellDrying::count_leaks()
{
  double **x = atom->x;
  imageint *image = atom->image;
  tagint *molecule = atom->molecule;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  std::vector<double> all;
  gather_wall_edges(all);
  // edges by cell
  std::vector<std::vector<int>> by_cell(ncell + 1);
  for (size_t e = 0; e < all.size(); e += 5) by_cell[(int) all[e]].push_back((int) e);

  int outside = 0;
  for (int i = 0; i < nlocal; i++) {
    if (type[i] != fluid_type) continue;
    const auto &list = by_cell[molecule[i]];
    if (list.empty()) continue;
    double p[3];
    domain->unmap(x[i], image[i], p);
    if (!inside_polygon(p, all, list)) outside++;
  }
  int total = 0;
  MPI_Allreduce(&outside, &total, 1, MPI_INT, MPI_SUM, world);
  return total;
}

/* ----------------------------------------------------------------------
   per-cell mean pressure, mean square pressure and mean density of the fluid: only when an
   output asks (thermo, fix ave/time, Python all call this on every rank), once per step
------------------------------------------------------------------------- */

void FixPlantCellDrying::fluid_statistics()
{
  if (stats_step == update->ntimestep) return;
  stats_step = update->ntimestep;
  const int n1 = ncell + 1;
  std::vector<double> sums(3 * n1 + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != fluid_type) continue;
    const tagint c = atom->molecule[i];
    const double rho = rho_of(i);
    const double p = PlantCellSPH::pressure(rho, rho0, k_mod, p_turgor[c]);
    sums[c] += p;
    sums[n1 + c] += p * p;
    sums[2 * n1 + c] += rho;
    sums[3 * n1] += (rho / rho0 - 1.0) * (rho / rho0 - 1.0);
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), 3 * n1 + 1, MPI_DOUBLE, MPI_SUM, world);
  double nf_all = 0.0;
  for (int c = 1; c <= ncell; c++) nf_all += nfluid[c];
  density_rms = nf_all > 0 ? sqrt(sums[3 * n1] / nf_all) : 0.0;
  for (int c = 1; c <= ncell; c++) {
    const double nf = MAX(1, nfluid[c]);
    p_mean[c] = sums[c] / nf;
    p_sq[c] = sums[n1 + c] / nf;
    rho_mean[c] = sums[2 * n1 + c] / nf;
  }
}

/* ----------------------------------------------------------------------
   cell-cell interpenetrations: wall particles inside another cell's wall polygon
------------------------------------------------------------------------- */

int FixPlantCellDrying::count_intrusions()
{
  double **x = atom->x;
  imageint *image = atom->image;
  tagint *molecule = atom->molecule;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  std::vector<double> all;
  gather_wall_edges(all);
  // bounding box per cell
  std::vector<double> box(4 * (ncell + 1), 0.0);
  std::vector<int> has(ncell + 1, 0);
  std::vector<std::vector<int>> by_cell(ncell + 1);
  for (size_t e = 0; e < all.size(); e += 5) {
    const int c = (int) all[e];
    by_cell[c].push_back((int) e);
    double *b = &box[4 * c];
    for (int k = 0; k < 2; k++) {
      const double ex = all[e + 1 + 2 * k], ey = all[e + 2 + 2 * k];
      if (!has[c]) {
        b[0] = b[1] = ex;
        b[2] = b[3] = ey;
        has[c] = 1;
      }
      b[0] = MIN(b[0], ex);
      b[1] = MAX(b[1], ex);
      b[2] = MIN(b[2], ey);
      b[3] = MAX(b[3], ey);
    }
  }
  int inside = 0;
  for (int i = 0; i < nlocal; i++) {
    if (type[i] != wall_type) continue;
    double p[3];
    domain->unmap(x[i], image[i], p);
    for (int c = 1; c <= ncell; c++) {
      if (c == molecule[i] || !has[c]) continue;
      const double *b = &box[4 * c];
      if (p[0] < b[0] || p[0] > b[1] || p[1] < b[2] || p[1] > b[3]) continue;
      if (inside_polygon(p, all, by_cell[c])) inside++;
    }
  }
  int total = 0;
  MPI_Allreduce(&inside, &total, 1, MPI_INT, MPI_SUM, world);
  return total;
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::compute_scalar()
{
  return max_deviation;
}

/* ----------------------------------------------------------------------
   0: max |rho/rho0 - 1|, 1: leaks at the last check, 2: mean fluid pressure,
   3: total fluid mass, 4: total mass exchanged through the walls
------------------------------------------------------------------------- */

double FixPlantCellDrying::compute_vector(int n)
{
  if (n == 0) return max_deviation;
  if (n == 1) return leaks_last;
  fluid_statistics();
  double psum = 0.0, msum = 0.0, flux = 0.0, nf = 0.0;
  for (int c = 1; c <= ncell; c++) {
    psum += p_mean[c] * nfluid[c];
    nf += nfluid[c];
    msum += mfluid[c];
    flux += mflux_total[c];
  }
  if (n == 2) return nf > 0 ? psum / nf : 0.0;
  if (n == 3) return msum;
  return flux;
}

/* ----------------------------------------------------------------------
   per cell (row = cell - 1): area, perimeter, diameter sqrt(4A/pi), Z, D/D0, A_c,
   fluid particles, fluid mass, mean pressure, mass exchanged
------------------------------------------------------------------------- */

double FixPlantCellDrying::compute_array(int i, int j)
{
  const int c = i + 1;
  if (j == 8) fluid_statistics();
  switch (j) {
    case 0:
      return area[c];
    case 1:
      return perimeter[c];
    case 2:
      return sqrt(4.0 * MAX(area[c], 0.0) / MY_PI);
    case 3:
      return z_cell[c];
    case 4:
      return d_ratio[c];
    case 5:
      return area_c[c];
    case 6:
      return nfluid[c];
    case 7:
      return mfluid[c];
    case 8:
      return p_mean[c];
    default:
      return mflux_total[c];
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::grow_arrays(int nmax)
{
  memory->grow(rho_pressure, nmax, 2, "plantcell/drying:rho_pressure");
  array_atom = rho_pressure;
  memory->grow(rhostar, nmax, "plantcell/drying:rhostar");
  memory->grow(drhostar, nmax, "plantcell/drying:drhostar");
  memory->grow(visc_corr, nmax, "plantcell/drying:visc_corr");
  memory->grow(trace_m, nmax, "plantcell/drying:trace_m");
}

void FixPlantCellDrying::copy_arrays(int i, int j, int /*delflag*/)
{
  rhostar[j] = rhostar[i];
  drhostar[j] = drhostar[i];
  visc_corr[j] = visc_corr[i];
}

int FixPlantCellDrying::pack_exchange(int i, double *buf)
{
  buf[0] = rhostar[i];
  buf[1] = drhostar[i];
  buf[2] = visc_corr[i];
  return 3;
}

int FixPlantCellDrying::unpack_exchange(int nlocal, double *buf)
{
  rhostar[nlocal] = buf[0];
  drhostar[nlocal] = buf[1];
  visc_corr[nlocal] = buf[2];
  return 3;
}

int FixPlantCellDrying::pack_restart(int i, double *buf)
{
  buf[0] = 4;    // LAMMPS convention: first value = count including itself
  buf[1] = rhostar[i];
  buf[2] = drhostar[i];
  buf[3] = visc_corr[i];
  return 4;
}

void FixPlantCellDrying::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  rhostar[nlocal] = extra[nlocal][m + 1];
  drhostar[nlocal] = extra[nlocal][m + 2];
  visc_corr[nlocal] = extra[nlocal][m + 3];
}

int FixPlantCellDrying::size_restart(int /*nlocal*/)
{
  return 4;
}

int FixPlantCellDrying::maxsize_restart()
{
  return 4;
}

/* ----------------------------------------------------------------------
   global restart: per cell P0, D0, mass exchanged (the registry's history)
------------------------------------------------------------------------- */

void FixPlantCellDrying::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  std::vector<double> buf;
  buf.push_back(ncell);
  for (int c = 1; c <= ncell; c++) {
    buf.push_back(perimeter0[c]);
    buf.push_back(diameter0[c]);
    buf.push_back(mflux_total[c]);
  }
  // the schedule: state, its start, per cell radial position and the fresh reference
  buf.push_back(state);
  buf.push_back((double) state_start);
  buf.push_back(fresh.empty() ? 0.0 : 1.0);
  for (int c = 1; c <= ncell; c++) {
    buf.push_back(radial[c]);
    for (int k = 0; k < NQ; k++) buf.push_back(fresh.empty() ? 0.0 : fresh[NQ * c + k]);
  }
  int size = (int) (buf.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(buf.data(), sizeof(double), buf.size(), fp);
}

void FixPlantCellDrying::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const int n = (int) list[0];
  if (n != ncell)
    error->all(FLERR, "{}: restart file has {} cells, this system {}", STYLE, n, ncell);
  for (int c = 1; c <= ncell; c++) {
    perimeter0[c] = list[3 * c - 2];
    diameter0[c] = list[3 * c - 1];
    mflux_total[c] = list[3 * c];
  }
  int m = 3 * ncell + 1;
  const int saved_state = (int) list[m++];
  const bigint saved_start = (bigint) list[m++];
  const bool have_fresh = list[m++] > 0.0;
  if (have_fresh) fresh.assign(NQ * (ncell + 1), 0.0);
  for (int c = 1; c <= ncell; c++) {
    radial[c] = list[m++];
    for (int k = 0; k < NQ; k++) {
      const double v = list[m++];
      if (have_fresh) fresh[NQ * c + k] = v;
    }
  }
  if (schedule() && saved_state >= 0 && saved_state < (int) states.size()) {
    start_state(saved_state);
    state_start = saved_start;
  }
}

/* ---------------------------------------------------------------------- */

int FixPlantCellDrying::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                          int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = rhostar[list[k]];
    buf[m++] = atom->rmass[list[k]];
    buf[m++] = visc_corr[list[k]];
  }
  return m;
}

void FixPlantCellDrying::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    rhostar[i] = buf[m++];
    atom->rmass[i] = buf[m++];
    visc_corr[i] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::memory_usage()
{
  return 4.0 * atom->nmax * sizeof(double) + 20.0 * (ncell + 1) * sizeof(double);
}
