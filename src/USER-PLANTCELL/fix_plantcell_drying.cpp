/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/drying: the moisture schedule of section 2.5. Each state i sets per cell
   X_c = X_i (1 - H r_c (1 - X_i)) (case hardening H, radial position r_c), P_T = X_c P_T0 and
   the wall masses; its first 'settle' fraction runs with bending and contraction off, then the
   contraction is ramped in ('transition T': X_c moves from the last state's value over the
   first T steps of a state, not at once). With 'water mass' each cell from the second state
   on has a target fluid mass that fix plantcell/osmosis drains it to. A state runs N steps, or
   with 'steady' until no internal cell's area and mean pressure change by more than TOL over
   a window (N is then the cap). At the end of each state: one log line, one row of the
   per-state table, and the leak and intrusion counts; with 'halt' the run stops when the last
   state ends ('halt state': at the end of every state).

   Every value the forces of step n use is a function of n and of the steps at which the
   states started (PlantCellDryingProgress::apply(), called before the forces); those steps
   and the window references are in the restart file, so a run continued from a restart, or
   split into several 'run' commands, takes the same steps as one uninterrupted run.

   Quasi-static states: each 'minimize' is one state, with the schedule of its end (settling
   done, contraction fully in); its end (converged or not) is recorded as the dynamic state's,
   and the next minimize is the next state. Needs fix plantcell/coarse (every cell coarse)
   and 'water turgor'.
------------------------------------------------------------------------- */

#include "fix_plantcell_drying.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_plantcell_fluid.h"
#include "fix_plantcell_osmosis.h"
#include "group.h"
#include "min.h"
#include "modify.h"
#include "plantcell_health.h"
#include "plantcell_registry.h"
#include "plantcell_steady_window.h"
#include "plantcell_utils.h"
#include "timer.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
using Registry = PlantCellRegistry;

static const char STYLE[] = "Fix plantcell/drying";

/* ----------------------------------------------------------------------
   fix ID group plantcell/drying states X1 X2 ... steps N [settle F [first|all]]
        [transition T] [steady TOL WINDOW] [halt yes|no|state] [hardening H]
        [wall_mass scale|fixed] [water turgor|mass] [internal group-ID] [output file]
------------------------------------------------------------------------- */

FixPlantCellDrying::FixPlantCellDrying(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), fluid(nullptr), internal_group(-1), halted(0), last_end(-1),
    halt_step(-1), output_opened(0)
{
  parse(error, STYLE, narg, arg, 3);
  if (!internal_name.empty()) {
    internal_group = group->find(internal_name);
    if (internal_group < 0)
      error->all(FLERR, "{}: internal: group '{}' does not exist", STYLE, internal_name);
  }
  if (igroup != 0)
    error->all(FLERR,
               "{}: use group 'all', got '{}' (it dries every cell; choose the averaged "
               "ones with 'internal')",
               STYLE, arg[1]);
  window.tol = steady_tol;
  window.window = steady_window;
  fluid = find_fluid("needs fix plantcell/fluid (the registry), defined first");
  // read by pair plantcell/sph's init_one, which LAMMPS calls before the fixes' init()
  fluid->cells_rw().schedule_rw().later_states_settle =
      (states.size() > 1 && settle_steps(1) > 0) ? 1 : 0;

  restart_global = 1;
  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  global_freq = 1;
}

/* ---------------------------------------------------------------------- */

FixPlantCellDrying::~FixPlantCellDrying() = default;

/* ----------------------------------------------------------------------
   the partner fix plantcell/fluid (the registry), with a wall type; else an error saying
   'missing' (in the constructor: not defined yet; in init(): unfixed since)
------------------------------------------------------------------------- */

FixPlantCellFluid *FixPlantCellDrying::find_fluid(const char *missing)
{
  auto f =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!f) error->all(FLERR, "{}: {}", STYLE, missing);
  if (f->wall_type() == 0)
    error->all(FLERR,
               "{}: a moisture schedule needs the wall atom type: fix plantcell/fluid "
               "... wall Tw",
               STYLE);
  return f;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellDrying::setmask()
{
  return PRE_FORCE | END_OF_STEP | POST_RUN | MIN_PRE_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::init()
{
  fluid = find_fluid("fix plantcell/fluid is gone");
  if (PlantCellUtils::find_fix_style(modify, style) != this)
    error->all(FLERR, "{}: only one instance is allowed", STYLE);
  const int wtype = fluid->wall_type();
  if (scale_wall_mass && (!atom->rmass_flag || !atom->mass || !atom->mass_setflag[wtype]))
    error->all(FLERR,
               "{}: 'wall_mass scale' scales the wall type {}'s per-type mass into the "
               "per-atom masses: set 'mass {} ...' (and per-atom masses, e.g. pair_style "
               "plantcell/sph), or use 'wall_mass fixed'",
               STYLE, wtype, wtype);
  if (water_mass) {
    auto osm = dynamic_cast<FixPlantCellOsmosis *>(
        PlantCellUtils::find_fix_style(modify, "plantcell/osmosis"));
    if (!osm || !(osm->permeability() > 0.0))
      error->all(FLERR,
                 "{}: 'water mass' drains the cells through eqn (19): needs fix "
                 "plantcell/osmosis with permeability > 0",
                 STYLE);
  }
  // internal cells: any atom in the 'internal' group (all cells without the keyword)
  Registry &cells = fluid->cells_rw();
  const int n1 = cells.ncell() + 1;
  auto &internal = cells.schedule_rw().internal;
  internal.assign(n1, internal_group < 0 ? 1 : 0);
  if (internal_group >= 0) {
    const int bit = group->bitmask[internal_group];
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & bit) internal[atom->molecule[i]] = 1;
    MPI_Allreduce(MPI_IN_PLACE, internal.data(), n1, MPI_INT, MPI_MAX, world);
  }
  radial.resize(n1, 0.0);
  cells.schedule_rw().later_states_settle =
      (states.size() > 1 && settle_steps(1) > 0) ? 1 : 0;    // read by pair plantcell/sph
}

/* ----------------------------------------------------------------------
   the setup of a minimize (a quasi-static state), before its first forces
------------------------------------------------------------------------- */

void FixPlantCellDrying::start_minimize()
{
  if (water_mass)
    error->all(FLERR, "{}: minimize (quasi-static states) needs 'water turgor', not 'water "
                      "mass' (a cell's steady state is then P = -Pi)",
               STYLE);
  if (!PlantCellUtils::find_fix_style(modify, "plantcell/coarse"))
    error->all(FLERR, "{}: minimize (quasi-static states) needs fix plantcell/coarse: the "
                      "cells' fluid as one mass each",
               STYLE);
  if (state >= (int) states.size())
    error->all(FLERR, "{}: minimize: the schedule is complete (all {} states done)", STYLE,
               states.size());
  if (state < 0)
    first_setup();
  else if (!output_opened)
    open_output(true);
  minimized.clear();
  apply_settled(*this, fluid->cells_rw());
}

/* ----------------------------------------------------------------------
   the schedule's values before the forces (plantcell_drying_progress.h)
------------------------------------------------------------------------- */

void FixPlantCellDrying::min_pre_force(int /*vflag*/)
{
  apply_settled(*this, fluid->cells_rw());
}

void FixPlantCellDrying::setup_pre_force(int /*vflag*/)
{
  if (update->whichflag == 2)
    start_minimize();
  else
    apply(*this, fluid->cells_rw(), update->ntimestep);
}

void FixPlantCellDrying::pre_force(int /*vflag*/)
{
  apply(*this, fluid->cells_rw(), update->ntimestep);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::setup(int /*vflag*/)
{
  if (state < 0)
    first_setup();
  else if (!output_opened)
    open_output(true);    // continued from a restart (the same on every rank)
  end_of_step();
}

/* ----------------------------------------------------------------------
   the first setup: each cell's radial position, the table, state 1
------------------------------------------------------------------------- */

void FixPlantCellDrying::first_setup()
{
  radial = fluid->cells().radial_positions();
  open_output(false);
  start_state(0);
}

/* ----------------------------------------------------------------------
   the per-state table (written by rank 0); resumed from a restart: the states completed at it
   kept. A path that cannot be written stops the run on all ranks
------------------------------------------------------------------------- */

void FixPlantCellDrying::open_output(bool resume)
{
  std::string why;
  if (comm->me == 0) {
    const int done = (state < 0) ? 0 : MIN(state, (int) states.size());
    why = table.open(csv_path, done, resume);
    if (!why.empty()) why = fmt::format("{}: output: {}", STYLE, why);
  }
  PlantCellUtils::error_if_any(FLERR, lmp, why);    // on all ranks, in the log
  output_opened = 1;
}

/* ----------------------------------------------------------------------
   state i starts at the end of this step: wall masses scaled with X/X0, log line
------------------------------------------------------------------------- */

void FixPlantCellDrying::start_state(int i)
{
  prev_start = state_start;
  state = i;
  state_start = update->ntimestep;
  const int wtype = fluid->wall_type();
  if (scale_wall_mass && atom->rmass_flag && atom->mass && atom->mass_setflag[wtype]) {
    for (int k = 0; k < atom->nlocal; k++)
      if (atom->type[k] == wtype)
        atom->rmass[k] = atom->mass[wtype] * cell_moisture(*this, i, atom->molecule[k]) +
            fluid->cells().coarse().inertia[atom->molecule[k]];    // a coarse cell's fluid
    fluid->wall_mass_changed();    // 'dt auto': the step follows the lighter wall at once
  }
  area_at_90 = 0.0;    // set at step round(0.9 N) of this state, if it gets there
  window.start_state();
  const bigint settle = settle_steps(i);
  if (comm->me == 0)
    utils::logmesg(
        lmp, "{}: state {} of {}: X/X0 = {:.4g}, P_T = {:.6g}, {}{} steps{}{}{}\n", STYLE,
        i + 1, states.size(), states[i], states[i] * fluid->cells().turgor0(),
        steady_tol > 0.0 ? "at most " : "", steps_per_state,
        settle > 0 ? fmt::format(" (first {} settling: bending and contraction off)", settle) : "",
        (i > 0 && transition > 0)
            ? fmt::format(" (X/X0 from {:.4g} over the first {} steps)", states[i - 1], transition)
            : "",
        steady_tol > 0.0
            ? fmt::format(", steady when no internal cell's window-averaged area "
                          "changes by more than {:.3g} and mean pressure by more "
                          "than {:.3g} over {} steps, checked from step {} of the "
                          "state",
                          steady_tol, PlantCellSteadyWindow::PRESSURE_TOL_FACTOR * steady_tol,
                          steady_window, ramp_end(i))
            : "");
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::end_of_step()
{
  const bigint n = update->ntimestep;
  if (n != last_step) {    // else done already (a second 'run' starts at this step)
    last_step = n;
    if (state >= 0 && state < (int) states.size()) advance();
  }
  // as fix halt does: the run loop stops before its next step (all ranks: the state is global).
  // 'halt state': also at the end of every state, once (not again at the next run's setup)
  const bool complete = state >= (int) states.size();
  const bool ended_now = (halt_flag == HALT_STATE && last_end == n && n != halt_step);
  if (halt_flag && !halted && (complete || ended_now)) {
    halted = 1;
    halt_step = n;
    if (comm->me == 0)
      utils::logmesg(lmp, "{}: run stopped at step {}: {}\n", STYLE, n,
                     complete ? (halt_flag == HALT_STATE ? "the schedule is complete (halt state)"
                                                         : "the schedule is complete (halt yes)")
                              : "a state ended (halt state)");
    timer->force_timeout();
  }
}

/* ----------------------------------------------------------------------
   the schedule at the end of step n: settling done, area at 90 %, the steady-state window,
   the end of the state (at the criterion or at N steps) and the start of the next
------------------------------------------------------------------------- */

void FixPlantCellDrying::advance()
{
  const bigint k = update->ntimestep - state_start;
  const bigint settle = settle_steps(state);
  if (k == settle && settle > 0 && comm->me == 0)
    utils::logmesg(lmp,
                   "{}: state {}: settling done, bending on, contraction ramped in over {} "
                   "steps\n",
                   STYLE, state + 1, settle);
  if (k == llround(0.9 * steps_per_state)) {
    double absolute[Registry::NQ], dummy[Registry::NQ];
    fluid->cells().internal_means(std::vector<double>(), absolute, dummy);
    area_at_90 = absolute[Registry::Q_AREA];
  }
  bool steady = false;
  const int ncell = fluid->cells().ncell();
  if (steady_tol > 0.0 && k == ramp_end(state)) window.reset(ncell);
  if (steady_tol > 0.0 && k > ramp_end(state)) {
    const bigint since = k - ramp_end(state);
    if (since % window.sample_every() == 0) window.sample(fluid);
    if (since % steady_window == 0) steady = window.check(fluid, world);
  }
  if (!steady && k < steps_per_state) return;
  end_state(steady);
  if (state + 1 < (int) states.size()) {
    start_state(state + 1);
    if (steady_tol > 0.0 && ramp_end(state) == 0) window.reset(ncell);    // its first window
  } else {
    state = (int) states.size();    // done: the last state's values stay
    if (comm->me == 0) utils::logmesg(lmp, "{}: moisture schedule complete\n", STYLE);
  }
}

/* ----------------------------------------------------------------------
   a run this fix stopped: later runs may run again (as fix halt's 'error continue')
------------------------------------------------------------------------- */

void FixPlantCellDrying::post_run()
{
  if (halted) timer->reset_timeout();
  halted = 0;
  // a minimize was one quasi-static state: record it, the next minimize is the next state
  if (update->whichflag != 2 || state < 0 || state >= (int) states.size()) return;
  const int stop = update->minimize->stop_condition;
  const bool converged = stop == Min::ETOL || stop == Min::FTOL || stop == Min::ZEROFORCE;
  minimized = fmt::format(", minimized ({}: {})", converged ? "converged" : "NOT converged",
                          update->minimize->stopstr ? update->minimize->stopstr : "");
  end_state(converged);
  minimized.clear();
  if (state + 1 < (int) states.size())
    start_state(state + 1);
  else {
    state = (int) states.size();
    if (comm->me == 0) utils::logmesg(lmp, "{}: moisture schedule complete\n", STYLE);
  }
}

/* ----------------------------------------------------------------------
   end of a state (by the steady-state criterion or at N steps): record (the first state is the
   fresh reference), check, report
------------------------------------------------------------------------- */

void FixPlantCellDrying::end_state(bool steady)
{
  last_end = update->ntimestep;
  using R = Registry;
  Registry &cells = fluid->cells_rw();
  const int ncell = cells.ncell();
  fluid->fluid_statistics();
  const int leaks = fluid->health().count_leaks(ncell);
  const int intrusions = fluid->health().count_intrusions(ncell);
  auto &fresh = cells.schedule_rw().fresh;
  if (state == 0) {
    fresh.assign(R::NQ * (ncell + 1), 0.0);
    for (int c = 1; c <= ncell; c++) cells.cell_quantities(c, &fresh[R::NQ * c]);
  }
  double mean[R::NQ], sd[R::NQ], absolute[R::NQ], dummy[R::NQ];
  cells.internal_means(fresh, mean, sd);
  cells.internal_means(std::vector<double>(), absolute, dummy);
  // a state that ended before 90 % of N (by the criterion) has no last-10 % change
  const double change = (area_at_90 > 0.0) ? (absolute[R::Q_AREA] - area_at_90) / area_at_90
                                           : std::numeric_limits<double>::quiet_NaN();
  const bigint taken = update->ntimestep - state_start;
  std::string how = minimized;
  if (steady_tol > 0.0 && minimized.empty()) {
    const std::string last =
        (window.da < 0.0) ? std::string("no window compared")
                          : fmt::format("largest change over the last {} steps: |dA|/A = {:.2e}, "
                                        "|dP|/P = {:.2e}",
                                        steady_window, window.da, window.dp);
    const double tol_p = PlantCellSteadyWindow::PRESSURE_TOL_FACTOR * steady_tol;
    how = steady ? fmt::format(", steady (criterion: {} < {:.3g}, {:.3g})", last, steady_tol, tol_p)
                 : fmt::format(", cap reached (criterion not met: {}, tolerances {:.3g}, {:.3g})",
                               last, steady_tol, tol_p);
  }
  const auto &g = cells.geometry();
  const auto &internal = cells.schedule().internal;
  double psum = 0.0, np = 0.0;
  for (int c = 1; c <= ncell; c++)
    if (internal[c] && (g.nfluid[c] > 0 || cells.is_coarse(c))) {
      psum += fluid->mean_pressure(c);
      np += 1.0;
    }
  const double pm = np > 0 ? psum / np : 0.0;
  const double x = states[state];
  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "{}: end of state {} (X/X0 = {:.4g}) after {} steps{}: A/A0 = {:.4f} +- {:.4f}, "
                   "D/D0 = {:.4f}, P/P0 = {:.4f}, R/R0 = {:.4f}, EL/EL0 = {:.4f}, C/C0 = {:.4f}, "
                   "moisture (fluid mass) {:.4f}, mean P = {:.6g}, area change over the last 10 % "
                   "{}, leaks {}, intrusions {}\n",
                   STYLE, state + 1, x, taken, how, mean[R::Q_AREA], sd[R::Q_AREA],
                   mean[R::Q_DIAMETER], mean[R::Q_PERIMETER], mean[R::Q_ROUNDNESS],
                   mean[R::Q_ELONGATION], mean[R::Q_COMPACTNESS], mean[R::Q_FLUID_MASS], pm,
                   std::isnan(change) ? std::string("n/a (ended before 90 % of the steps)")
                                      : fmt::format("{:.2e}", change),
                   leaks, intrusions);
    const PlantCellStateTable::State row{
        state + 1,  x,     fluid->elapsed_time(),       x * cells.turgor0(),   pm,
        mean,       sd,    change,                      leaks,                 intrusions,
        fluid->density_deviation(), fluid->density_rms(), taken, steady, window.da, window.dp};
    table.write_state(row, cells, radial, [this](int c) { return fluid->mean_pressure(c); });
  }
  if (leaks > 0 || intrusions > 0) {
    PlantCellHealth &health = fluid->health();
    const std::string cause = health.likely_cause(cells);    // collective
    std::string where;
    for (const std::string &w : {health.leak_where(), health.intrusion_where()})
      if (!w.empty()) where += (where.empty() ? "" : "; ") + w;
    PlantCellUtils::stop(FLERR, lmp,
                         fmt::format("{}: state {}: {} fluid leak(s), {} wall particle(s) inside "
                                     "other cells ({}): {}",
                                     STYLE, state + 1, leaks, intrusions, where, cause));
  }
}

/* ----------------------------------------------------------------------
   1 current state (1-based; 0 before, N+1 after the schedule), 2 its nominal X/X0
------------------------------------------------------------------------- */

double FixPlantCellDrying::compute_vector(int n)
{
  if (n == 0) return state + 1;
  return (state >= 0) ? states[MIN(state, (int) states.size() - 1)] : 1.0;
}

/* ----------------------------------------------------------------------
   global restart: where the schedule is, per cell the radial position and the fresh reference,
   and the last window check of the steady-state criterion (plantcell_drying_progress.h)
------------------------------------------------------------------------- */

void FixPlantCellDrying::write_restart(FILE *fp)
{
  if (comm->me == 0) PlantCellUtils::write_restart_record(fp, pack_record(fluid->cells(), window));
}

void FixPlantCellDrying::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  Registry &cells = fluid->cells_rw();
  const int ncell = record_ncell(list);
  if (ncell != cells.ncell())
    error->all(FLERR, "{}: restart file has {} cells, this system {}", STYLE, ncell, cells.ncell());
  unpack_record(list, cells, window);
  if (state > (int) states.size())
    error->all(FLERR, "{}: restart file is at state {}, this schedule has {} states", STYLE,
               state + 1, states.size());
}
