/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/fluid: the cell fluid's integrator. Per step: half steps of the 2-d density
   rho* (eqns 15-16, velocity Verlet) and forward communication of rho*, masses and the
   viscosity correction (plantcell_fluid_columns.h), the per-cell reduction
   (plantcell_wall_geometry.h) into the registry (plantcell_registry.h), the health checks
   (plantcell_health.h), and the mass exchange of fix plantcell/osmosis; when an output asks,
   the fluid's statistics (plantcell_fluid_statistics.h). Karunasena et al., Soft Matter 2014,
   section 2.
------------------------------------------------------------------------- */

#include "fix_plantcell_fluid.h"

#include "angle_plantcell_bend.h"
#include "atom.h"
#include "bond_plantcell_wall.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_plantcell_coarse.h"
#include "fix_plantcell_osmosis.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "pair_plantcell_lj.h"
#include "pair_plantcell_segment.h"
#include "pair_plantcell_sph.h"
#include "plantcell_atom_store.h"
#include "plantcell_compat.h"
#include "plantcell_force_state.h"
#include "plantcell_health.h"
#include "plantcell_polygon.h"
#include "plantcell_registry.h"
#include "plantcell_sph_kernel.h"
#include "plantcell_time_step.h"
#include "plantcell_utils.h"
#include "plantcell_wall_geometry.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char STYLE[] = "Fix plantcell/fluid";

/* ----------------------------------------------------------------------
   fix ID group plantcell/fluid fluid Tf height Z0 [wall Tw] [turgor P_T] [beta B]
                                [check N] [density_tolerance d] [dt fixed|auto F]
------------------------------------------------------------------------- */

FixPlantCellFluid::FixPlantCellFluid(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), rho_ref(0.0), k_mod(0.0), dtf(0.0), leaks_last(0), nfluid_all(0),
    max_deviation(0.0), columns(_lmp), stats(_lmp), registry(nullptr), geometry(nullptr),
    checks(nullptr), osmosis(nullptr), time_step(nullptr), elapsed(0.0), restored_dt(0.0)
{
  parse(error, STYLE, atom->ntypes, narg, arg, 3);
  if (!atom->molecule_flag)
    error->all(FLERR, "{}: needs molecule IDs (cell = molecule): use atom_style angle or full",
               STYLE);
  if (domain->dimension != 2)
    error->all(FLERR, "{}: the cell model is 2-d: use 'dimension 2'", STYLE);
  if (igroup != 0)
    error->all(FLERR, "{}: use group 'all', got '{}' (it acts on every atom of its types)", STYLE,
               arg[1]);
  // the parameter files and the tests exist for these (the styles hold no unit constants)
  const std::string units = update->unit_style;
  if (units != "si" && units != "micro")
    error->all(FLERR,
               "{}: units {} are not supported: PLANTCELL's parameter files and tests "
               "are for 'units si' and 'units micro'",
               STYLE, units);

  registry = new PlantCellRegistry(z0, turgor);
  force_state = new PlantCellForceState(lmp);
  geometry = new PlantCellWallGeometry(lmp, STYLE, wtype, ftype);
  checks = new PlantCellHealth(
      lmp, STYLE, geometry, density_tol, [this]() { return bounds(); },
      [this](double r0) {
        auto wall = dynamic_cast<BondPlantCellWall *>(force->bond_match("plantcell/wall"));
        return wall ? wall->max_turgor(r0) : HUGE_VAL;
      });
  if (dt_safety > 0.0) time_step = new PlantCellTimeStep(lmp, STYLE, dt_safety);
  ncell_grow();

  restart_global = 1;
  comm_forward = PlantCellFluidColumns::NCOMM;
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = NVEC;
  extvector = 0;
  array_flag = 1;
  size_array_cols = NCOL;
  extarray = 0;
  global_freq = 1;

  PlantCellAtomStore::fill_masses(lmp, STYLE, false);
}

/* ----------------------------------------------------------------------
   after the constructor (a fix may create other fixes only here)
------------------------------------------------------------------------- */

void FixPlantCellFluid::post_constructor()
{
  ensure_atom_state(lmp);
}

/* ---------------------------------------------------------------------- */

FixPlantCellFluid::~FixPlantCellFluid()
{
  delete checks;
  delete force_state;
  delete time_step;
  delete geometry;
  delete registry;
}

/* ----------------------------------------------------------------------
   the per-atom fluid state lives in a fix property/atom (LAMMPS migrates it, keeps it in
   restart and data files); created here or by pair plantcell/sph (before read_data), and
   again after read_restart, which restores the values but not the fix
------------------------------------------------------------------------- */

void FixPlantCellFluid::ensure_atom_state(LAMMPS *lmp)
{
  PlantCellAtomStore::ensure(lmp, true);
}

/* ----------------------------------------------------------------------
   number of cells = largest molecule ID; every atom of the group needs one >= 1
------------------------------------------------------------------------- */

int FixPlantCellFluid::ncell_grow()
{
  tagint mmax = 0, mmax_all = 0;
  std::string bad;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (atom->molecule[i] < 1 && bad.empty())
      bad = fmt::format("{}: every atom needs a molecule (cell) ID >= 1, atom {} (type {}) has "
                        "{}",
                        STYLE, atom->tag[i], atom->type[i], atom->molecule[i]);
    mmax = MAX(mmax, atom->molecule[i]);
  }
  PlantCellUtils::error_if_any(FLERR, lmp, bad);
  MPI_Allreduce(&mmax, &mmax_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (mmax_all < 1) error->all(FLERR, "{}: no atom has a molecule (cell) ID >= 1", STYLE);
  if (mmax_all > 10000000)
    error->all(FLERR, "{}: molecule IDs up to {} are too many cells", STYLE, mmax_all);
  registry->resize((int) mmax_all);
  stats.resize((int) mmax_all);
  size_array_rows = (int) mmax_all;
  return (int) mmax_all;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellFluid::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE | END_OF_STEP | MIN_PRE_FORCE | POST_RUN;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFluid::init()
{
  registry->clear_failure();    // a failure raised in an earlier run (caught from Python) is done
  const int ncell = ncell_grow();    // cells may have been added since the fix was defined
  int count = 0;
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, style) == 0) count++;
  if (count > 1) error->all(FLERR, "{}: only one instance is allowed, found {}", STYLE, count);
  ensure_atom_state(lmp);
  columns.fetch(STYLE);
  force_state->fetch(STYLE);
  osmosis = dynamic_cast<FixPlantCellOsmosis *>(
      PlantCellUtils::find_fix_style(modify, "plantcell/osmosis"));

  Pair *sph = force->pair_match("plantcell/sph", 1, 0);
  bigint nf = 0, nf_all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->type[i] == ftype) nf++;
  MPI_Allreduce(&nf, &nf_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  nfluid_all = nf_all;
  if (nf_all > 0 && !atom->rmass_flag)
    error->all(FLERR,
               "{}: fluid needs per-atom masses (rmass); pair_style plantcell/sph creates "
               "them",
               STYLE);
  if (nf_all > 0 && !sph)
    error->all(FLERR, "{}: fluid atoms of type {} need pair_style plantcell/sph", STYLE, ftype);
  checks->check_topology(nf_all, ncell);
  if (sph) {
    int dim = 0;
    auto rho0_arr = static_cast<double **>(sph->extract("rho0", dim));
    auto k_arr = static_cast<double **>(sph->extract("K", dim));
    if (!rho0_arr || !k_arr || dim != 2)
      error->all(FLERR, "{}: cannot read rho0 and K from pair plantcell/sph", STYLE);
    rho_ref = rho0_arr[ftype][ftype];
    k_mod = k_arr[ftype][ftype];
    if (!(rho_ref > 0.0))
      error->all(FLERR, "{}: pair plantcell/sph has no coefficients for fluid type {} {}", STYLE,
                 ftype, ftype);
  } else if (auto coarse = dynamic_cast<FixPlantCellCoarse *>(
                 PlantCellUtils::find_fix_style(modify, "plantcell/coarse"))) {
    double rho0, k;
    if (coarse->eos(rho0, k)) rho_ref = rho0, k_mod = k;    // cells without fluid particles
  }
  dtf = 0.5 * update->dt;
  geometry->init(ncell, checks->height_law_beta(registry->z0(), beta));
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFluid::reset_dt()
{
  dtf = 0.5 * update->dt;
}

/* ---------------------------------------------------------------------- */

PlantCellStability::Bounds FixPlantCellFluid::bounds()
{
  PlantCellStability::Bounds b;
  auto sph = dynamic_cast<PairPlantCellSPH *>(force->pair_match("plantcell/sph", 0, 0));
  if (sph && nfluid_all > 0) sph->stable_dt(b.fluid, b.viscous);    // no bound without fluid
  // the cell-cell contacts, which hold turgid cells against each other, stiffen both wall
  // modes (a single cell has none; the folds' contact within a cell acts only on a fold)
  double k_contact = 0.0;
  if (registry->ncell() > 1) {
    auto lj = dynamic_cast<PairPlantCellLJ *>(force->pair_match("plantcell/lj", 0, 0));
    if (lj) k_contact = lj->contact_stiffness(wtype, wtype);
    auto seg = dynamic_cast<PairPlantCellSegment *>(force->pair_match("plantcell/segment", 0, 0));
    if (seg) k_contact = std::fmax(k_contact, seg->contact_stiffness(wtype, wtype));
  }
  k_contact = PlantCellStability::contact_share(k_contact);
  auto wall = dynamic_cast<BondPlantCellWall *>(force->bond_match("plantcell/wall"));
  if (wall) b.wall = wall->stable_dt(k_contact);
  auto bend = dynamic_cast<AnglePlantCellBend *>(force->angle_match("plantcell/bend"));
  if (bend) b.wall = std::fmin(b.wall, bend->stable_dt(k_contact));    // across the wall
  return b;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFluid::setup(int /*vflag*/)
{
  // 'dt auto' continued from a restart file: its dt, whatever 'timestep' the input re-issued
  if (time_step && restored_dt > 0.0 && restored_dt != update->dt) time_step->set(restored_dt);
  restored_dt = 0.0;
  const PlantCellStability::Bounds b = bounds();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "{}: time step {:.4g}; its bounds now: fluid CFL {:.4g}, viscous {:.4g}, "
                   "wall {:.4g} (the {} binds)\n",
                   STYLE, update->dt, b.fluid, b.viscous, b.wall, b.binding());
  if (force_state->swapped()) force_state->swap_out(rhostar(), visc_corr());    // end of step
  end_of_step();
}

/* ----------------------------------------------------------------------
   first call: fill unset masses from per-type masses, rho* = Z0 rho0 and no viscosity
   correction (1) where the per-atom state is still unset (0)
------------------------------------------------------------------------- */

void FixPlantCellFluid::setup_pre_force(int vflag)
{
  if (update->whichflag == 2) {    // minimize: masses and the geometry (no step, no state saved)
    PlantCellAtomStore::fill_masses(lmp, STYLE, true);
    min_pre_force(vflag);
    return;
  }
  // A run that continues one at the step it stopped (a second 'run', or a restart) evaluates
  // the forces of that step with the state the uninterrupted run used for them (velocity
  // Verlet's v(n - 1/2), rho* after its first half step, the mass before the exchange, the
  // last correction), so that it takes the same steps; setup() swaps the end-of-step state back
  if (force_state->saved_at_this_step()) force_state->swap_in(rhostar(), visc_corr());
  PlantCellAtomStore::fill_masses(lmp, STYLE, true);
  columns.fill_unset(ftype, registry->z0() * rho_ref);
  pre_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFluid::initial_integrate(int /*vflag*/)
{
  columns.half_step(ftype, dtf);    // eqn (16), velocity Verlet
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFluid::pre_force(int /*vflag*/)
{
  force_state->save(rhostar(), visc_corr());
  PlantCellCompat::forward_comm(comm, this);
  const auto dev = geometry->update(*registry, rhostar(), rho_ref);
  max_deviation = dev.value;
  checks->check_step(dev, *registry);
}

/* ----------------------------------------------------------------------
   minimize: the cells' geometry at every evaluation (fix plantcell/coarse reads it)
------------------------------------------------------------------------- */

void FixPlantCellFluid::min_pre_force(int /*vflag*/)
{
  checks->check_step(geometry->update(*registry, rhostar(), rho_ref), *registry);
}

/* ----------------------------------------------------------------------
   a failure a style found in the run's last force evaluation (the next step would have
   raised it): raised on all ranks before the run is recorded
------------------------------------------------------------------------- */

void FixPlantCellFluid::post_run()
{
  PlantCellUtils::error_if_any(FLERR, lmp, registry->failure());
}

/* ----------------------------------------------------------------------
   second half step of rho*, then the osmotic mass exchange of eqn (19): the mass changes
   and rho* with it (the third term of eqn 15; fix plantcell/osmosis applies it)
------------------------------------------------------------------------- */

void FixPlantCellFluid::final_integrate()
{
  elapsed += update->dt;
  columns.half_step(ftype, dtf);
  if (osmosis) osmosis->exchange(update->dt);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFluid::end_of_step()
{
  checks->check_motion(*registry);
  if (time_step && update->ntimestep % PlantCellTimeStep::INTERVAL == 0)
    time_step->adjust(bounds(),
                      update->ntimestep == update->firststep ? "first step" : "every 100 steps");
  if (check_every > 0 && update->ntimestep % check_every == 0) {
    leaks_last = checks->count_leaks(registry->ncell());
    if (leaks_last > 0)
      PlantCellUtils::stop(FLERR, lmp,
                           fmt::format("{}: leak: {} fluid particle(s) outside their cell wall "
                                       "at step {} ({}): {}",
                                       STYLE, leaks_last, update->ntimestep, checks->leak_where(),
                                       checks->likely_cause(*registry)));
  }
}

/* ----------------------------------------------------------------------
   fix plantcell/drying or plantcell/coarse changed the wall masses of the owned atoms: with
   'dt auto', the step follows at once. The bound takes each element's lighter end, ghosts
   included, so the ghosts get the new masses first (else, at 2 ranks, an element across the
   ranks' border kept the old mass: the fluid's share reached dt only at the next change)
------------------------------------------------------------------------- */

void FixPlantCellFluid::wall_mass_changed()
{
  if (!time_step) return;
  PlantCellCompat::forward_comm(comm, this);    // the masses (and rho*, as in pre_force)
  time_step->adjust(bounds(), "the wall mass changed");
}

/* ---------------------------------------------------------------------- */

double FixPlantCellFluid::pressure_of(int i) const
{
  const tagint c = atom->molecule[i];
  const double rho = rhostar()[i] / registry->geometry().z[c];
  return PlantCellSPH::pressure(rho, rho_ref, k_mod, registry->schedule().turgor[c]);
}

/* ----------------------------------------------------------------------
   per-cell mean pressure and the rms density deviation (plantcell_fluid_statistics.h)
------------------------------------------------------------------------- */

void FixPlantCellFluid::fluid_statistics()
{
  stats.compute(*registry, rhostar(), ftype, rho_ref, k_mod);
}

/* ---------------------------------------------------------------------- */

double FixPlantCellFluid::compute_scalar()
{
  return max_deviation;
}

/* ----------------------------------------------------------------------
   1 largest |rho/rho0 - 1|, 2 leaks at the last check, 3 mean fluid pressure,
   4 total fluid mass
------------------------------------------------------------------------- */

double FixPlantCellFluid::compute_vector(int n)
{
  if (n == VEC_DEVIATION) return max_deviation;
  if (n == VEC_LEAKS) return leaks_last;
  fluid_statistics();
  if (n == VEC_PRESSURE) return stats.fluid_pressure(*registry);
  return stats.fluid_mass(*registry);    // VEC_MASS
}

/* ---------------------------------------------------------------------- */

double FixPlantCellFluid::compute_array(int i, int j)
{
  const int c = i + 1;
  const auto &g = registry->geometry();
  switch (j) {
    case COL_AREA:
      return g.area[c];
    case COL_PERIMETER:
      return g.perimeter[c];
    case COL_DIAMETER:
      return PlantCellPolygon::diameter(g.area[c]);
    case COL_Z:
      return g.z[c];
    case COL_DRATIO:
      return g.d_ratio[c];
    case COL_NFLUID:
      return g.nfluid[c];
    case COL_MFLUID:
      return g.mfluid[c];
    default:
      fluid_statistics();
      return stats.mean_pressure(c);
  }
}

/* ----------------------------------------------------------------------
   global restart: per cell the fresh perimeter and diameter and the reference point of the
   polygon sums, the step of the last force evaluation (the per-atom state is in fix
   property/atom PLANTCELL_ATOM)
------------------------------------------------------------------------- */

void FixPlantCellFluid::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const auto &g = registry->geometry();
  std::vector<double> buf = {(double) registry->ncell(), (double) force_state->step(), elapsed,
                             update->dt};
  for (int c = 1; c <= registry->ncell(); c++)
    buf.insert(buf.end(), {g.perimeter0[c], g.diameter0[c], g.ref_x[c], g.ref_y[c]});
  PlantCellUtils::write_restart_record(fp, buf);
}

void FixPlantCellFluid::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const int n = (int) list[0];
  if (n != registry->ncell())
    error->all(FLERR, "{}: restart file has {} cells, this system {}", STYLE, n, registry->ncell());
  force_state->set_step((bigint) list[1]);
  elapsed = list[2];
  restored_dt = list[3];
  auto &g = registry->geometry_rw();
  for (int c = 1, m = 4; c <= n; c++) {
    g.perimeter0[c] = list[m++];
    g.diameter0[c] = list[m++];
    g.ref_x[c] = list[m++];
    g.ref_y[c] = list[m++];
  }
}

/* ---------------------------------------------------------------------- */

int FixPlantCellFluid::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  return columns.pack_forward(n, list, buf);
}

void FixPlantCellFluid::unpack_forward_comm(int n, int first, double *buf)
{
  columns.unpack_forward(n, first, buf);
}

/* ---------------------------------------------------------------------- */

double FixPlantCellFluid::memory_usage()
{
  return 20.0 * (registry->ncell() + 1) * sizeof(double);
}
