/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_drying_progress.h"

#include "plantcell_registry.h"
#include "plantcell_schedule.h"
#include "plantcell_steady_window.h"
#include "pointers.h"    // MIN

using namespace LAMMPS_NS;
using Registry = PlantCellRegistry;

// the restart record: these header entries, then per cell its radial position and fresh
// values (Registry::NQ), then the steady window's state
enum {
  REC_NCELL,
  REC_STATE,
  REC_STATE_START,
  REC_PREV_START,
  REC_LAST_STEP,
  REC_AREA_90,
  REC_HAVE_FRESH,
  REC_HEADER
};

/* ---------------------------------------------------------------------- */

double PlantCellDryingProgress::cell_moisture(const PlantCellSchedule &s, int i, int c) const
{
  return s.moisture(i, radial[c]);
}

/* ----------------------------------------------------------------------
   i: the state in effect at step n, started at the end of step 'start'; kprev: its steps
   done before step n
------------------------------------------------------------------------- */

void PlantCellDryingProgress::apply(const PlantCellSchedule &s, Registry &cells, bigint n) const
{
  const int last = (int) s.states.size() - 1;
  if (state < 0 || (state == 0 && n <= state_start)) {
    // before the first state's first step (the first run's setup): the defaults, but already
    // in its settling phase, so that angle plantcell/bend captures the settled shape, not the
    // built one
    Registry::Schedule &sch = cells.schedule_rw();
    if (s.settle_steps(0) > 0) {
      sch.bending_on = sch.contraction_on = 0;
      sch.contraction_scale = 0.0;
    }
    return;
  }
  int i = MIN(state, last);
  bigint start = state_start;
  if (state <= last && state > 0 && n <= state_start) {
    i = state - 1;
    start = prev_start;
  }
  const bigint kprev = MIN(n - 1 - start, s.steps_per_state);
  Registry::Schedule &sch = cells.schedule_rw();
  const bigint settle = s.settle_steps(i);
  if (settle > 0) {
    sch.bending_on = sch.contraction_on = (kprev >= settle) ? 1 : 0;
    sch.contraction_scale = (kprev >= settle) ? MIN(1.0, (double) (kprev - settle) / settle) : 0.0;
  } else {
    sch.bending_on = sch.contraction_on = 1;
    sch.contraction_scale = 1.0;
  }
  set_cells(s, cells, i, s.water_mass && i >= 1 && !sch.fresh.empty(),
            MIN(n - start, s.steps_per_state));
}

void PlantCellDryingProgress::apply_settled(const PlantCellSchedule &s, Registry &cells) const
{
  if (state < 0) return;
  Registry::Schedule &sch = cells.schedule_rw();
  sch.bending_on = sch.contraction_on = 1;
  sch.contraction_scale = 1.0;
  // the state's end: its transition done ('water mass' is refused)
  set_cells(s, cells, MIN(state, (int) s.states.size() - 1), false, s.steps_per_state);
}

/* ----------------------------------------------------------------------
   per cell after k steps of state i: X_c (with 'transition', on its way from the last
   state's), P_T = X_c P_T0 and, when the cells drain ('water mass'), the target mass (0
   otherwise)
------------------------------------------------------------------------- */

void PlantCellDryingProgress::set_cells(const PlantCellSchedule &s, Registry &cells, int i,
                                        bool drain, bigint k) const
{
  Registry::Schedule &sch = cells.schedule_rw();
  for (int c = 1; c <= cells.ncell(); c++) {
    const double xc = s.moisture_at(i, radial[c], k);
    sch.moisture[c] = xc;
    sch.turgor[c] = xc * cells.turgor0();
    sch.target_mass[c] = drain ? s.target_mass_ratio(i, radial[c], k) * cells.fresh_fluid_mass(c)
                               : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

std::vector<double> PlantCellDryingProgress::pack_record(const Registry &cells,
                                                         const PlantCellSteadyWindow &window) const
{
  const auto &fresh = cells.schedule().fresh;
  const int ncell = cells.ncell();
  std::vector<double> buf(REC_HEADER);
  buf[REC_NCELL] = ncell;
  buf[REC_STATE] = state;
  buf[REC_STATE_START] = (double) state_start;
  buf[REC_PREV_START] = (double) prev_start;
  buf[REC_LAST_STEP] = (double) last_step;
  buf[REC_AREA_90] = area_at_90;
  buf[REC_HAVE_FRESH] = fresh.empty() ? 0.0 : 1.0;
  for (int c = 1; c <= ncell; c++) {
    buf.push_back(c < (int) radial.size() ? radial[c] : 0.0);
    for (int k = 0; k < Registry::NQ; k++)
      buf.push_back(fresh.empty() ? 0.0 : fresh[Registry::NQ * c + k]);
  }
  window.pack(buf, ncell);    // 'steady': the window's state
  return buf;
}

int PlantCellDryingProgress::record_ncell(const double *list)
{
  return (int) list[REC_NCELL];
}

void PlantCellDryingProgress::unpack_record(const double *list, Registry &cells,
                                            PlantCellSteadyWindow &window)
{
  const int ncell = cells.ncell();
  state = (int) list[REC_STATE];
  state_start = (bigint) list[REC_STATE_START];
  prev_start = (bigint) list[REC_PREV_START];
  last_step = (bigint) list[REC_LAST_STEP];
  area_at_90 = list[REC_AREA_90];
  const bool have_fresh = list[REC_HAVE_FRESH] > 0.0;
  auto &fresh = cells.schedule_rw().fresh;
  if (have_fresh) fresh.assign(Registry::NQ * (ncell + 1), 0.0);
  radial.assign(ncell + 1, 0.0);
  int m = REC_HEADER;
  for (int c = 1; c <= ncell; c++) {
    radial[c] = list[m++];
    for (int k = 0; k < Registry::NQ; k++) {
      const double v = list[m++];
      if (have_fresh) fresh[Registry::NQ * c + k] = v;
    }
  }
  window.unpack(list, m, ncell);
}
