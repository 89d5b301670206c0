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
#include "plantcell_drying_progress.h"
#include "plantcell_schedule.h"
#include "plantcell_state_table.h"
#include "plantcell_steady_window.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The moisture schedule of section 2.5: states of X/X0, each with a settling phase and a
// contraction ramp, case hardening, wall mass, the water option; writes the registry's
// schedule block (plantcell_drying_progress.h) and one table row per state.
class FixPlantCellDrying :
    public Fix,
    protected PlantCellSchedule,
    protected PlantCellDryingProgress {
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
  class FixPlantCellFluid *fluid;
  class FixPlantCellFluid *find_fluid(const char *missing);
  int internal_group;
  int halted;                      // this fix forced the run to stop (undone in post_run)
  bigint last_end;                 // step at which the last state ended
  bigint halt_step;                // step at which this fix last stopped a run
  PlantCellSteadyWindow window;    // 'steady': the criterion's windows
  PlantCellStateTable table;       // written by rank 0
  int output_opened;               // open_output() ran (on every rank: it is collective)
  std::string minimized;           // how the last minimize (a quasi-static state) ended

  void start_minimize();
  void first_setup();
  void start_state(int);
  void advance();
  void end_state(bool steady);
  void open_output(bool resume);
};

}    // namespace LAMMPS_NS

#endif
#endif
