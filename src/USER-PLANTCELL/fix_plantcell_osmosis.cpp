/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/osmosis: the osmotic mass flux of eqn (19),
     dm_i/dt = -A_c L_p rho_i (P_i + Pi) / n_i,
   integrated with a linearized backward Euler step in m_i (the explicit step is unstable for
   Table 1's values: relaxation time ~1e-10 s << dt). With a target fluid mass m* per cell
   (fix plantcell/drying ... water mass) the surroundings' potential drains the cell towards it.
   Karunasena et al., Soft Matter 2014, eqn (19); doc/errata.rst, E11.
------------------------------------------------------------------------- */

#include "fix_plantcell_osmosis.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "modify.h"
#include "plantcell_registry.h"
#include "plantcell_sph_kernel.h"
#include "plantcell_utils.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char STYLE[] = "Fix plantcell/osmosis";

/* ----------------------------------------------------------------------
   fix ID group plantcell/osmosis permeability L_p [osmotic Pi] [area total|lateral]
        [floor P|none]
------------------------------------------------------------------------- */

FixPlantCellOsmosis::FixPlantCellOsmosis(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), l_p0(NAN), osmotic0(NAN), p_floor(0.0), area_total(1), fluid(nullptr)
{
  using namespace PlantCellUtils;
  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword '{}' needs a value", STYLE, key);
    const char *v = arg[iarg + 1];
    if (strcmp(key, "permeability") == 0) {
      l_p0 = numeric(FLERR, error, STYLE, "permeability", v);
      require_non_negative(FLERR, error, STYLE, "permeability L_p", l_p0);
    } else if (strcmp(key, "osmotic") == 0) {
      osmotic0 = numeric(FLERR, error, STYLE, "osmotic", v);
      if (osmotic0 > 0.0)
        error->all(FLERR, "{}: osmotic potential Pi must be <= 0, got {}", STYLE, osmotic0);
    } else if (strcmp(key, "floor") == 0) {
      // 'water mass': the lowest pressure the drained target may ask for (none: no floor)
      p_floor = (strcmp(v, "none") == 0) ? -HUGE_VAL : numeric(FLERR, error, STYLE, "floor", v);
    } else if (strcmp(key, "area") == 0) {
      if (strcmp(v, "total") == 0)
        area_total = 1;
      else if (strcmp(v, "lateral") == 0)
        area_total = 0;
      else
        error->all(FLERR, "{}: area must be total or lateral, got '{}'", STYLE, v);
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (see doc/fix_plantcell_osmosis.rst)", STYLE, key);
    iarg += 2;
  }
  if (std::isnan(l_p0)) error->all(FLERR, "{}: keyword 'permeability' (L_p) is required", STYLE);
  if (igroup != 0)
    error->all(FLERR, "{}: use group 'all', got '{}' (it acts on every cell)", STYLE, arg[1]);
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid) error->all(FLERR, "{}: needs fix plantcell/fluid, defined first", STYLE);
  // default Pi = -P_T (Table 1): the cell returns to its turgor
  if (std::isnan(osmotic0)) osmotic0 = -fluid->cells().turgor0();
  resize(fluid->cells().ncell());

  restart_global = 1;
  scalar_flag = 1;
  extscalar = 0;
  array_flag = 1;
  size_array_cols = NCOL;
  extarray = 0;
  global_freq = 1;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellOsmosis::resize(int ncell)
{
  const int n1 = ncell + 1;
  l_p.resize(n1, l_p0);
  p_osmotic.resize(n1, osmotic0);
  area_c.resize(n1, 0.0);
  conductance.resize(n1, -1.0);
  flux_local.resize(n1, 0.0);
  flux_total.resize(n1, 0.0);
  size_array_rows = ncell;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellOsmosis::setmask()
{
  return 0;    // called by fix plantcell/fluid
}

/* ---------------------------------------------------------------------- */

void FixPlantCellOsmosis::init()
{
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid) error->all(FLERR, "{}: fix plantcell/fluid is gone", STYLE);
  if (PlantCellUtils::find_fix_style(modify, style) != this)
    error->all(FLERR, "{}: only one instance is allowed", STYLE);
  if (p_floor < 0.0 && fluid->fluid_atoms() > 0)
    error->all(FLERR,
               "{}: floor {} < 0 needs cells without fluid particles (fix plantcell/coarse): "
               "SPH fluid holds no suction, it leaves its wall instead (doc/"
               "fix_plantcell_osmosis.rst); {} fluid particles present",
               STYLE, std::isinf(p_floor) ? std::string("none") : fmt::format("{}", p_floor),
               fluid->fluid_atoms());
  resize(fluid->cells().ncell());
}

/* ----------------------------------------------------------------------
   one backward Euler step of eqn (19) for a mass m of fluid at density rho and pressure p:
   dm = -dt k (p + Pi) / (1 + dt k dP/dm), k = A_c L_p rho / n, dP/dm = P'(rho) rho / m
------------------------------------------------------------------------- */

static double osmotic_step(double dt, double kflux, double p_plus_pi, double dpdm)
{
  return -dt * kflux * p_plus_pi / (1.0 + dt * kflux * dpdm);
}

/* ----------------------------------------------------------------------
   per cell: A_c (the cylinder's whole surface or its side) and Pi
------------------------------------------------------------------------- */

void FixPlantCellOsmosis::update_cells()
{
  const PlantCellRegistry &cells = fluid->cells();
  const auto &g = cells.geometry();
  const auto &s = cells.schedule();
  const int ncell = cells.ncell();
  resize(ncell);
  const double p_t0 = cells.turgor0(), k_mod = fluid->k_eos();
  for (int c = 1; c <= ncell; c++) {
    area_c[c] = (g.perimeter[c] > 0.0)
                    ? g.perimeter[c] * g.z[c] + (area_total ? 2.0 * g.area[c] : 0.0)
                    : 0.0;
    // Pi follows the turgor (section 2.5): Pi = Pi0 P_T / P_T0
    p_osmotic[c] = (p_t0 > 0.0 && s.turgor[c] != p_t0) ? osmotic0 / p_t0 * s.turgor[c] : osmotic0;
    // water mass: the surroundings' water potential drains the cell to its target m*: Pi is
    // lowered by K (m/m* - 1), K the EOS constant (one step closes about 1/7 of the gap in
    // any units), never below a pressure of 'floor' (0 by default: no suction)
    const double target = s.target_mass[c];
    if (target > 0.0 && g.mfluid[c] > 0.0)
      p_osmotic[c] = -MAX(p_floor, s.turgor[c] - k_mod * (g.mfluid[c] / target - 1.0));
  }
}

/* ----------------------------------------------------------------------
   dm of each fluid atom: eqn (19) per particle, dm_i/dt = -A_c L_p rho_i (P_i + Pi) / n_i,
   applied at once: the mass changes and rho* with it (the third term of eqn 15). One pass:
   dm_i depends on atom i's own rho* and mass and on the cell's values only
------------------------------------------------------------------------- */

void FixPlantCellOsmosis::exchange(double dt)
{
  update_cells();
  const PlantCellRegistry &cells = fluid->cells();
  const auto &g = cells.geometry();
  const auto &s = cells.schedule();
  // per cell once: A_c L_p where the cell exchanges water (-1 where not)
  bool any = false;
  for (int c = 1; c <= cells.ncell(); c++) {
    const bool on = l_p[c] > 0.0 && area_c[c] > 0.0 && g.nfluid[c] > 0;
    conductance[c] = on ? area_c[c] * l_p[c] : -1.0;
    any = any || on;
  }
  if (!any) return;

  const double k_mod = fluid->k_eos(), rho0 = fluid->rho0();
  double *rhostar = fluid->rhostar();
  double *rmass = atom->rmass;
  const int *type = atom->type;
  const tagint *molecule = atom->molecule;
  const int ftype = fluid->fluid_type();
  for (int i = 0; i < atom->nlocal; i++) {
    if (type[i] != ftype) continue;
    const tagint c = molecule[i];
    if (conductance[c] < 0.0) continue;
    const double rho = rhostar[i] / g.z[c];
    const double p = PlantCellSPH::pressure(rho, rho0, k_mod, s.turgor[c]);
    const double kflux = conductance[c] * rho / g.nfluid[c];
    const double dpdm = PlantCellSPH::pressure_slope(rho, rho0, k_mod) * rho / rmass[i];
    const double dm = osmotic_step(dt, kflux, p + p_osmotic[c], dpdm);
    flux_local[c] += dm;
    if (dm == 0.0) continue;
    const double mnew = rmass[i] + dm;
    rhostar[i] *= mnew / rmass[i];
    rmass[i] = mnew;
  }
}

/* ----------------------------------------------------------------------
   a coarse cell (fix plantcell/coarse; its state is the same on every rank: counted on rank 0)
------------------------------------------------------------------------- */

double FixPlantCellOsmosis::cell_mass_change(double dt, int c, double m, double rho, double p)
{
  if (l_p[c] <= 0.0 || area_c[c] <= 0.0 || m <= 0.0) return 0.0;
  const double kflux = area_c[c] * l_p[c] * rho;
  const double dpdm = PlantCellSPH::pressure_slope(rho, fluid->rho0(), fluid->k_eos()) * rho / m;
  const double dm = osmotic_step(dt, kflux, p + p_osmotic[c], dpdm);
  if (comm->me == 0) flux_local[c] += dm;
  return dm;
}

/* ----------------------------------------------------------------------
   the mass exchanged so far, summed over the ranks (collective: every rank calls it)
------------------------------------------------------------------------- */

void FixPlantCellOsmosis::reduce_flux()
{
  const int n1 = (int) flux_local.size();
  std::vector<double> sum(n1, 0.0);
  MPI_Allreduce(flux_local.data(), sum.data(), n1, MPI_DOUBLE, MPI_SUM, world);
  for (int c = 0; c < n1; c++) {
    flux_total[c] += sum[c];
    flux_local[c] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   scalar: total mass exchanged through the walls (> 0: water taken up)
------------------------------------------------------------------------- */

double FixPlantCellOsmosis::compute_scalar()
{
  reduce_flux();
  double sum = 0.0;
  for (double f : flux_total) sum += f;
  return sum;
}

/* ----------------------------------------------------------------------
   per cell: A_c, Pi, mass exchanged
------------------------------------------------------------------------- */

double FixPlantCellOsmosis::compute_array(int i, int j)
{
  const int c = i + 1;
  if (j == COL_AC) return area_c[c];
  if (j == COL_PI) return p_osmotic[c];
  reduce_flux();
  return flux_total[c];
}

/* ---------------------------------------------------------------------- */

void FixPlantCellOsmosis::write_restart(FILE *fp)
{
  reduce_flux();    // every rank writes restart info: collective is safe
  if (comm->me != 0) return;
  std::vector<double> buf = {(double) (flux_total.size() - 1)};
  buf.insert(buf.end(), flux_total.begin() + 1, flux_total.end());
  PlantCellUtils::write_restart_record(fp, buf);
}

void FixPlantCellOsmosis::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const int n = (int) list[0];
  if (n != (int) flux_total.size() - 1)
    error->all(FLERR, "{}: restart file has {} cells, this system {}", STYLE, n,
               (int) flux_total.size() - 1);
  for (int c = 1; c <= n; c++) flux_total[c] = list[c];
}
