/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/drying,FixPlantCellDrying);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_DRYING_H
#define LMP_FIX_PLANTCELL_DRYING_H

#include "fix.h"
#include "plantcell_schedule.h"
#include "plantcell_state_table.h"
#include "plantcell_steady_window.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The moisture schedule of section 2.5: states of X/X0, each with a settling phase and a
// contraction ramp, case hardening, wall mass, the water option; writes the registry's
// schedule block and one table row per state.
class FixPlantCellDrying : public Fix, protected PlantCellSchedule {
 public:
  FixPlantCellDrying(class LAMMPS *, int, char **);
  ~FixPlantCellDrying() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void min_pre_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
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
  class FixPlantCellFluid *fluid;
  class FixPlantCellFluid *find_fluid(const char *missing);
  int internal_group;
  int state;                       // current state, -1 before the schedule, states.size() when done
  bigint state_start;              // step at which it started
  bigint prev_start;               // step at which the state before it started
  bigint last_step;                // last step whose end_of_step() ran
  double area_at_90;               // mean internal area at 90 % of the state
  int halted;                      // this fix forced the run to stop (undone in post_run)
  bigint last_end;                 // step at which the last state ended
  bigint halt_step;                // step at which this fix last stopped a run
  PlantCellSteadyWindow window;    // 'steady': the criterion's windows
  std::vector<double> radial;      // per cell: radial position in the tissue, 0 centre .. 1 edge
  PlantCellStateTable table;       // written by rank 0
  int output_opened;               // open_output() ran (on every rank: it is collective)
  std::string minimized;           // how the last minimize (a quasi-static state) ended

  void apply(bigint step);
  void apply_settled();
  void set_cells(int i, bool drain, bigint k);
  void start_minimize();
  void first_setup();
  void start_state(int);
  void advance();
  void end_state(bool steady);
  double cell_moisture(int i, int c) const;
  void open_output(bool resume);
};

}    // namespace LAMMPS_NS

#endif
#endif
