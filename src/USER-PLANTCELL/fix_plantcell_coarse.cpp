/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/coarse: the cell fluid of eqns (14), (15) and (19) without particles. At a
   steady state a cell's fluid is a uniform pressure on its wall and a mass balance through
   it; this fix keeps exactly that, per cell:
     rho_c = m_c / (A_c Z_c)                  A_c the wall polygon's area, Z_c eqn (18)
     P_c   = P_T + K [(rho_c/rho0)^7 - 1]     eqn (14), the same EOS as pair plantcell/sph
     F_i   = P_c Z_c dA_c/dx_i                each element's P Z L along its outward normal,
                                              half to each end: (P Z / 2) perp(x_i+1 - x_i-1)
     dm_c  = eqn (19) for the whole cell      fix plantcell/osmosis, the same step as SPH's
   The energy -integral P dV of the fluid is the fix's scalar (fix_modify energy yes puts it in
   pe for minimize). 'damp' stands in for the fluid's viscosity in the transient: a drag per
   unit wall length on each wall particle's velocity relative to its cell's mean wall velocity
   (weighted by wall length: no net force on a cell; no force at rest: steady states do not
   change). 'drag' is a drag per unit wall length on
   each wall particle's own velocity: it damps what 'damp' leaves alone, the cells' collective
   motion (a large tissue's slow shrinking and swaying), and is also zero at rest. 'inertia
   fluid': the fluid moves with its wall, so each of a cell's n_c wall particles carries m_c /
   n_c in its per-atom mass on top of its own (updated as m_c changes; no force, and no
   change to a steady state): the cell has the inertia of the SPH cell, wall and contents,
   and the wall's time-step bound sqrt(m/k) grows with it. Under
   minimize, with osmosis, a cell is at its osmotic equilibrium P_c = -Pi_c (the steady state
   of eqn 19) and its mass follows, m_c = rho(P_c) A_c Z_c; its energy is then -P_c V_c.
   'cavitation P_cav': the fluid holds no suction beyond P_cav. Where eqn (14) would give
     P_c < -P_cav the cell cavitates: its water stays at rho_cav, the density of eqn (14) at
     -P_cav, the rest of the volume is gas (the fraction 1 - m_c / (rho_cav V_c)), and P_c =
     -P_cav; the energy continues as -P_c dV, E = E_14(m_c, m_c / rho_cav) + P_cav (V_c -
     m_c / rho_cav); eqn (19) moves liquid water (rho_cav; its slope that of eqn 14 there).
   Karunasena et al., Soft Matter 2014, section 2; doc/errata.rst, E17;
   doc/fix_plantcell_coarse.rst.
------------------------------------------------------------------------- */

#include "fix_plantcell_coarse.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "fix_plantcell_osmosis.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "plantcell_registry.h"
#include "plantcell_sph_kernel.h"
#include "plantcell_utils.h"
#include "plantcell_wall_geometry.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char STYLE[] = "Fix plantcell/coarse";

/* ----------------------------------------------------------------------
   fix ID all plantcell/coarse [eos rho0 K] [damp gamma_L] [drag gamma_D] [cavitation P|none]
                               [inertia fluid|none]
------------------------------------------------------------------------- */

FixPlantCellCoarse::FixPlantCellCoarse(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), rho0_eos(0.0), k_eos(0.0), damp(0.0), drag(0.0), p_cav(HUGE_VAL),
    inertia_fluid(0), energy(0.0),
    fluid(nullptr), osmosis(nullptr)
{
  using namespace PlantCellUtils;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "eos") == 0) {
      if (iarg + 2 >= narg)
        error->all(FLERR, "{}: keyword 'eos' needs two values: rho0 K (eqn 14)", STYLE);
      rho0_eos = numeric(FLERR, error, STYLE, "eos rho0", arg[iarg + 1]);
      require_positive(FLERR, error, STYLE, "eos rho0", rho0_eos);
      k_eos = numeric(FLERR, error, STYLE, "eos K", arg[iarg + 2]);
      require_positive(FLERR, error, STYLE, "eos K", k_eos);
      iarg += 3;
    } else if (strcmp(arg[iarg], "damp") == 0 || strcmp(arg[iarg], "drag") == 0) {
      // a drag per unit wall length, >= 0: 'damp' gamma_L, 'drag' gamma_D
      const std::string key = arg[iarg];
      const std::string symbol = key == "damp" ? "gamma_L" : "gamma_D";
      if (iarg + 1 >= narg)
        error->all(FLERR, "{}: keyword '{}' needs a value: {} (force time / length^2)", STYLE,
                   key, symbol);
      double &value = key == "damp" ? damp : drag;
      value = numeric(FLERR, error, STYLE, key, arg[iarg + 1]);
      require_non_negative(FLERR, error, STYLE, key + " " + symbol, value);
      iarg += 2;
    } else if (strcmp(arg[iarg], "cavitation") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "{}: keyword 'cavitation' needs a value: P_cav (pressure > 0) or none",
                   STYLE);
      if (strcmp(arg[iarg + 1], "none") == 0)
        p_cav = HUGE_VAL;
      else {
        p_cav = numeric(FLERR, error, STYLE, "cavitation", arg[iarg + 1]);
        require_positive(FLERR, error, STYLE, "cavitation P_cav", p_cav);
      }
      iarg += 2;
    } else if (strcmp(arg[iarg], "inertia") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "{}: keyword 'inertia' needs a value: fluid or none", STYLE);
      if (strcmp(arg[iarg + 1], "fluid") == 0)
        inertia_fluid = 1;
      else if (strcmp(arg[iarg + 1], "none") == 0)
        inertia_fluid = 0;
      else
        error->all(FLERR, "{}: inertia must be fluid or none, got '{}'", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (see doc/fix_plantcell_coarse.rst)", STYLE,
                 arg[iarg]);
  }
  if (igroup != 0)
    error->all(FLERR, "{}: use group 'all', got '{}' (it acts on every cell without fluid "
                      "particles)",
               STYLE, arg[1]);
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid) error->all(FLERR, "{}: needs fix plantcell/fluid, defined first", STYLE);
  if (fluid->wall_type() < 1)
    error->all(FLERR, "{}: fix plantcell/fluid needs a 'wall' type (the coarse fluid pushes on "
                      "the wall)",
               STYLE);

  restart_global = 1;
  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  array_flag = 1;
  size_array_cols = NCOL;
  size_array_rows = fluid->cells().ncell();
  extarray = 0;
  global_freq = 1;
  dynamic_group_allow = 0;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellCoarse::setmask()
{
  return POST_FORCE | FINAL_INTEGRATE | END_OF_STEP | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellCoarse::init()
{
  fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid) error->all(FLERR, "{}: fix plantcell/fluid is gone", STYLE);
  if (PlantCellUtils::find_fix_style(modify, style) != this)
    error->all(FLERR, "{}: only one instance is allowed", STYLE);
  ring_stamp = -1;    // a new run: Verlet's setup restarts Neighbor::ncalls
  // a minimizer's init (before this one) took its first step from dt: a run's 'dt auto' that
  // min_setup's mass change moves comes too late for it
  min_first_dt = (update->whichflag == 2) ? update->dt : 0.0;
  for (int i = 0; i < modify->nfix; i++) {
    if (modify->fix[i] == fluid) break;
    if (modify->fix[i] == this)
      error->all(FLERR, "{}: define it after fix plantcell/fluid (which updates the cells' "
                        "geometry before this fix reads it)",
                 STYLE);
  }
  osmosis = dynamic_cast<FixPlantCellOsmosis *>(
      PlantCellUtils::find_fix_style(modify, "plantcell/osmosis"));
  if (inertia_fluid && !atom->rmass_flag)
    error->all(FLERR, "{}: 'inertia fluid' puts the cell's fluid mass into the wall particles' "
                      "per-atom masses, which this atom style lacks (pair_style plantcell/sph "
                      "creates them)",
               STYLE);
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "{}: needs an atom map (atom_modify map array or yes) to find each wall "
                      "particle's ring neighbours",
               STYLE);
  // rho0 and K: pair plantcell/sph's fluid coefficients or, without it, 'eos' (fix
  // plantcell/fluid read them; both given: they must agree)
  if (force->pair_match("plantcell/sph", 1, 0)) {
    if (rho0_eos > 0.0 && (fabs(rho0_eos - fluid->rho0()) > 1e-12 * rho0_eos ||
                           fabs(k_eos - fluid->k_eos()) > 1e-12 * k_eos))
      error->all(FLERR,
                 "{}: eos rho0 {} K {} differ from pair plantcell/sph's fluid rho0 {} K {}: "
                 "give one fluid (or leave 'eos' out)",
                 STYLE, rho0_eos, k_eos, fluid->rho0(), fluid->k_eos());
  } else if (!(rho0_eos > 0.0))
    error->all(FLERR, "{}: without pair_style plantcell/sph it needs 'eos rho0 K' (eqn 14)",
               STYLE);
  size_array_rows = fluid->cells().ncell();
  density.assign(size_array_rows + 1, 0.0);
}

/* ----------------------------------------------------------------------
   every cell with a wall and no fluid particles becomes coarse, holding the fluid that fills
   its wall polygon at rho0 (P = P_T): m_c = rho0 A_c Z_c
------------------------------------------------------------------------- */

void FixPlantCellCoarse::claim_cells()
{
  PlantCellRegistry &cells = fluid->cells_rw();
  const auto &g = cells.geometry();
  auto &mass = cells.coarse_rw().mass;
  for (int c = 1; c <= cells.ncell(); c++)
    if (mass[c] == 0.0 && g.nfluid[c] == 0 && g.area[c] > 0.0 && g.perimeter[c] > 0.0)
      mass[c] = fluid->rho0() * g.area[c] * g.z[c];
  // list_ring() again: which cells are coarse may have changed, and claim_cells() runs in every
  // setup (run, minimize, setup_minimal), whose neighbor build resets Neighbor::ncalls to 0
  ring_stamp = -1;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellCoarse::setup(int vflag)
{
  claim_cells();
  list_ring();
  carry_fluid_mass();
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   'inertia fluid': each wall particle of a coarse cell carries m_c / n_c in its per-atom mass
   (the share in the registry, which fix plantcell/drying adds back when it sets the wall
   masses); moved when the share changed by more than 0.1 %, and then 'dt auto' follows.
   'inertia none', and minimize (whose masses only scale FIRE's steps: with the fluid's, FIRE
   takes 6x the iterations), take a share that is there out again. The same on every rank
   (the shares are per cell). A particle whose mass moves keeps its momentum
------------------------------------------------------------------------- */

void FixPlantCellCoarse::carry_fluid_mass()
{
  PlantCellRegistry &cells = fluid->cells_rw();
  const PlantCellWallGeometry &walls = fluid->wall_geometry();
  auto &co = cells.coarse_rw();
  change.assign(cells.ncell() + 1, 0.0);
  bool changed = false;
  for (int c = 1; c <= cells.ncell(); c++) {
    // the cell's wall particles: its wall IDs are consecutive (checked by the wall geometry)
    const tagint n = walls.last_wall(c) - walls.first_wall(c) + 1;
    const bool carry = inertia_fluid && update->whichflag == 1 && cells.is_coarse(c) && n > 0;
    const double share = carry ? co.mass[c] / (double) n : 0.0;
    const bool moved = fabs(share - co.inertia[c]) > 1e-3 * co.inertia[c];
    if (moved || (share == 0.0) != (co.inertia[c] == 0.0)) {
      change[c] = share - co.inertia[c];
      co.inertia[c] = share;
      changed = true;
    }
  }
  if (!changed) return;
  // each particle keeps its momentum (m v), so the tissue's is conserved: a heavier particle
  // at the same velocity would add sum dm_i v_i, which drifted micrograph27 out of its box
  double *rmass = atom->rmass;
  double **v = atom->v;
  const int wtype = fluid->wall_type();
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->type[i] == wtype && atom->molecule[i] >= 1 && atom->molecule[i] <= cells.ncell()) {
      const double before = rmass[i];
      rmass[i] += change[atom->molecule[i]];
      if (rmass[i] > 0.0)
        for (int d = 0; d < 3; d++) v[i][d] *= before / rmass[i];
    }
  fluid->wall_mass_changed();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellCoarse::end_of_step()
{
  carry_fluid_mass();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellCoarse::min_setup(int vflag)
{
  if (!thermo_energy)
    error->all(FLERR, "{}: minimize needs the fluid's energy in pe: 'fix_modify {} energy yes'",
               STYLE, id);
  const std::string min_style = update->minimize_style;
  if (min_style != "fire" && min_style != "quickmin")
    error->all(FLERR,
               "{}: minimize needs min_style fire or quickmin, got '{}' (the height Z of eqn "
               "18 follows the wall's stretch, so the fluid's energy is not exactly a potential "
               "of its forces, which a line search needs)",
               STYLE, min_style);
  if (fluid->fluid_atoms() > 0)
    error->all(FLERR,
               "{}: minimize needs every cell coarse: {} fluid particles (SPH cells) are "
               "present (their states need the dynamics: run)",
               STYLE, fluid->fluid_atoms());
  claim_cells();
  carry_fluid_mass();
  // FIRE and quickmin step from the time step as it was at their init (carry_fluid_mass' 'dt
  // auto' comes after it): after a run with the fluid's inertia (heavier walls, a longer 'dt
  // auto') that step oversteps the walls' own bound and blew the walls up in three iterations
  const double wall_dt = fluid->bounds().wall;
  if (min_first_dt > wall_dt)
    error->all(FLERR,
               "{}: minimize starts from the time step {:.4g} s, above the wall's "
               "time-step bound {:.4g} s at the wall's own mass (min_style fire and quickmin "
               "take their step at their init, before 'dt auto' follows the walls' mass, which "
               "a run with 'inertia fluid' made heavier): set 'timestep' to at most {:.4g} s "
               "before minimize",
               STYLE, min_first_dt, wall_dt, wall_dt);
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   per coarse cell: rho, P of eqn (14) into the registry, and the fluid's energy
------------------------------------------------------------------------- */

void FixPlantCellCoarse::cell_pressures()
{
  PlantCellRegistry &cells = fluid->cells_rw();
  const auto &g = cells.geometry();
  auto &co = cells.coarse_rw();
  const double rho0 = fluid->rho0(), k_mod = fluid->k_eos();
  density.resize(cells.ncell() + 1, 0.0);
  gas.assign(cells.ncell() + 1, 0.0);
  energy = 0.0;
  // minimize with osmosis: each cell at the steady state of eqn (19), P_c = -Pi_c
  const bool open = update->whichflag == 2 && osmosis && osmosis->permeability() > 0.0;
  if (open) osmosis->update_cells();
  for (int c = 1; c <= cells.ncell(); c++) {
    if (!cells.is_coarse(c)) continue;
    const double volume = g.area[c] * g.z[c];
    if (!(volume > 0.0) || !std::isfinite(volume))
      PlantCellUtils::stop(FLERR, lmp,
                           fmt::format("{}: cell {}'s wall encloses an area of {:.4g} at step "
                                       "{}: it folded or turned inside out (the pressure of a "
                                       "coarse cell needs a positive area); the time step or "
                                       "a load is too large",
                                       STYLE, c, g.area[c], update->ntimestep));
    const double p_t = cells.schedule().turgor[c];
    if (open) {
      co.pressure[c] = -osmosis->osmotic(c);
      density[c] = PlantCellSPH::density_at(co.pressure[c], rho0, k_mod, p_t);
      co.mass[c] = density[c] * volume;
      energy -= co.pressure[c] * volume;
      continue;
    }
    density[c] = co.mass[c] / volume;
    co.pressure[c] = PlantCellSPH::pressure(density[c], rho0, k_mod, p_t);
    if (co.pressure[c] < -p_cav) {    // cavitated (eqn 14 reaches -P_cav only if P_cav < K - P_T)
      density[c] = PlantCellSPH::density_at(-p_cav, rho0, k_mod, p_t);
      const double v_liquid = co.mass[c] / density[c];
      gas[c] = 1.0 - v_liquid / volume;
      co.pressure[c] = -p_cav;
      energy += PlantCellSPH::pressure_energy(co.mass[c], v_liquid, rho0, k_mod, p_t) +
          p_cav * (volume - v_liquid);
      continue;
    }
    energy += PlantCellSPH::pressure_energy(co.mass[c], volume, rho0, k_mod, p_t);
  }
}

/* ----------------------------------------------------------------------
   a wall particle's share of its cell's wall length: half its two elements
------------------------------------------------------------------------- */

double FixPlantCellCoarse::wall_share(double **x, const RingAtom &e)
{
  const double *xi = x[e.i], *xp = x[e.prev], *xn = x[e.next];
  return 0.5 * (sqrt((xi[0] - xp[0]) * (xi[0] - xp[0]) + (xi[1] - xp[1]) * (xi[1] - xp[1])) +
                sqrt((xn[0] - xi[0]) * (xn[0] - xi[0]) + (xn[1] - xi[1]) * (xn[1] - xi[1])));
}

/* ----------------------------------------------------------------------
   'damp': per coarse cell the mean velocity of its wall particles weighted by their shares of
   wall length (vsum: 3 per cell), the weights of the drag itself, so that its forces on a
   cell sum to zero (a plain mean does only where every element has the same length: on an
   irregular wall it pushed the whole tissue, micrograph27 drifted out of its box)
------------------------------------------------------------------------- */

void FixPlantCellCoarse::cell_velocities()
{
  const int n1 = fluid->cells().ncell() + 1;
  double **v = atom->v;
  vsum.assign(3 * n1, 0.0);
  for (size_t k = 0; k < ring.size(); k++) {
    const RingAtom &e = ring[k];
    const double l = share[k];    // 0 for a particle whose ring neighbour is missing
    vsum[3 * e.c] += l * v[e.i][0];
    vsum[3 * e.c + 1] += l * v[e.i][1];
    vsum[3 * e.c + 2] += l;
  }
  MPI_Allreduce(MPI_IN_PLACE, vsum.data(), 3 * n1, MPI_DOUBLE, MPI_SUM, world);
  for (int c = 1; c < n1; c++)
    if (vsum[3 * c + 2] > 0.0) {
      vsum[3 * c] /= vsum[3 * c + 2];
      vsum[3 * c + 1] /= vsum[3 * c + 2];
    }
}

/* ----------------------------------------------------------------------
   the owned wall atoms of coarse cells, in the order of the atoms, with their ring neighbours
   (counter-clockwise ring: next = ID + 1, prev = ID - 1, closing last <-> first) as local
   indices of their closest images. Listed once per neighbor build, since local indices change
   only there (exchange, sort, borders); a list whose atom IDs no longer match (atoms
   renumbered without a build) is listed again
------------------------------------------------------------------------- */

void FixPlantCellCoarse::list_ring()
{
  const tagint *tag = atom->tag;
  if (ring_stamp == neighbor->ncalls && ring_nlocal == atom->nlocal) {
    bool same = true;
    for (const RingAtom &e : ring)
      same = same && tag[e.i] == e.tag_i && (e.prev < 0 || tag[e.prev] == e.tag_prev) &&
          (e.next < 0 || tag[e.next] == e.tag_next);
    if (same) return;
  }
  const PlantCellRegistry &cells = fluid->cells();
  const PlantCellWallGeometry &walls = fluid->wall_geometry();
  const tagint *molecule = atom->molecule;
  const int *type = atom->type;
  const int wtype = fluid->wall_type();
  ring.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    if (type[i] != wtype) continue;
    const tagint c = molecule[i];
    if (c < 1 || c > cells.ncell() || !cells.is_coarse(c)) continue;
    const tagint first = walls.first_wall(c), last = walls.last_wall(c);
    RingAtom e;
    e.i = i;
    e.c = (int) c;
    e.tag_i = tag[i];
    e.tag_prev = (tag[i] == first) ? last : tag[i] - 1;
    e.tag_next = (tag[i] == last) ? first : tag[i] + 1;
    const int jp = atom->map(e.tag_prev), jn = atom->map(e.tag_next);
    e.prev = (jp < 0) ? -1 : domain->closest_image(i, jp);
    e.next = (jn < 0) ? -1 : domain->closest_image(i, jn);
    ring.push_back(e);
  }
  ring_stamp = neighbor->ncalls;
  ring_nlocal = atom->nlocal;
}

/* ----------------------------------------------------------------------
   F_i = (P Z / 2) (y_next - y_prev, x_prev - x_next) on every owned wall atom of a coarse cell
------------------------------------------------------------------------- */

void FixPlantCellCoarse::post_force(int /*vflag*/)
{
  cell_pressures();
  list_ring();
  const bool transient = update->whichflag == 1;    // no drag in minimize
  const bool damping = damp > 0.0 && transient;
  const bool dragging = drag > 0.0 && transient;
  double **x = atom->x, **f = atom->f, **v = atom->v;
  if (damping || dragging) {    // each particle's share of wall length, once a step
    share.assign(ring.size(), 0.0);
    for (size_t k = 0; k < ring.size(); k++)
      if (ring[k].prev >= 0 && ring[k].next >= 0) share[k] = wall_share(x, ring[k]);
  }
  if (damping) cell_velocities();
  const PlantCellRegistry &cells = fluid->cells();
  const auto &g = cells.geometry();
  const auto &co = cells.coarse();
  for (size_t k = 0; k < ring.size(); k++) {
    const RingAtom &e = ring[k];
    const int i = e.i, jp = e.prev, jn = e.next, c = e.c;
    if (jp < 0 || jn < 0) {
      cells.report_failure(fmt::format("{}: wall atom {}'s ring neighbour {} of cell {} is not "
                                       "on this rank or its ghosts",
                                       STYLE, e.tag_i, jp < 0 ? e.tag_prev : e.tag_next, c),
                           true);
      continue;
    }
    const double half = 0.5 * co.pressure[c] * g.z[c];
    f[i][0] += half * (x[jn][1] - x[jp][1]);
    f[i][1] += half * (x[jp][0] - x[jn][0]);
    if (damping || dragging) {
      const double l = share[k];
      if (damping) {    // relative to the cell's mean wall velocity
        const double gam = damp * l;
        f[i][0] -= gam * (v[i][0] - vsum[3 * c]);
        f[i][1] -= gam * (v[i][1] - vsum[3 * c + 1]);
      }
      if (dragging) {    // on the particle's own velocity
        const double gam = drag * l;
        f[i][0] -= gam * v[i][0];
        f[i][1] -= gam * v[i][1];
      }
    }
  }
}

void FixPlantCellCoarse::min_post_force(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   eqn (19) for each coarse cell (the same on every rank), after this step's forces
------------------------------------------------------------------------- */

void FixPlantCellCoarse::final_integrate()
{
  if (!osmosis) return;
  osmosis->update_cells();
  PlantCellRegistry &cells = fluid->cells_rw();
  auto &co = cells.coarse_rw();
  for (int c = 1; c <= cells.ncell(); c++) {
    if (!cells.is_coarse(c)) continue;
    const double dm =
        osmosis->cell_mass_change(update->dt, c, co.mass[c], density[c], co.pressure[c]);
    if (!(co.mass[c] + dm > 0.0))
      PlantCellUtils::stop(FLERR, lmp,
                           fmt::format("{}: cell {} would lose all its fluid (mass {:.4g}, "
                                       "change {:.4g}) at step {}: the time step is too large "
                                       "for the osmotic exchange",
                                       STYLE, c, co.mass[c], dm, update->ntimestep));
    co.mass[c] += dm;
  }
}

/* ---------------------------------------------------------------------- */

double FixPlantCellCoarse::compute_scalar()
{
  return energy;
}

/* ----------------------------------------------------------------------
   per cell: m_c, P_c, rho_c (the liquid's), gas fraction (0 for cells that are not coarse)
------------------------------------------------------------------------- */

double FixPlantCellCoarse::compute_array(int i, int j)
{
  const int c = i + 1;
  const PlantCellRegistry &cells = fluid->cells();
  if (c > cells.ncell() || !cells.is_coarse(c)) return 0.0;
  if (j == COL_MASS) return cells.coarse().mass[c];
  if (j == COL_PRESSURE) return cells.coarse().pressure[c];
  if (j == COL_GAS) return c < (int) gas.size() ? gas[c] : 0.0;
  return c < (int) density.size() ? density[c] : 0.0;
}

/* ----------------------------------------------------------------------
   global restart: the cells' fluid masses and the shares of them in the wall particles'
   per-atom masses ('inertia fluid'; the per-atom masses, shares included, are in the restart
   file's per-atom data). -n cells marks a record with the shares (n: the masses only)
------------------------------------------------------------------------- */

void FixPlantCellCoarse::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const auto &co = fluid->cells().coarse();
  std::vector<double> buf = {-(double) fluid->cells().ncell()};
  buf.insert(buf.end(), co.mass.begin() + 1, co.mass.end());
  buf.insert(buf.end(), co.inertia.begin() + 1, co.inertia.end());
  PlantCellUtils::write_restart_record(fp, buf);
}

void FixPlantCellCoarse::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const bool shares = list[0] < 0.0;
  const int n = (int) fabs(list[0]);
  PlantCellRegistry &cells = fluid->cells_rw();
  if (n != cells.ncell())
    error->all(FLERR, "{}: restart file has {} cells, this system {}", STYLE, n, cells.ncell());
  for (int c = 1; c <= n; c++) cells.coarse_rw().mass[c] = list[c];
  for (int c = 1; c <= n; c++) cells.coarse_rw().inertia[c] = shares ? list[n + c] : 0.0;
}
