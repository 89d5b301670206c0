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
#include "plantcell_steady_window.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The moisture schedule of section 2.5: states of X/X0, each with a settling phase and a
// contraction ramp, case hardening, wall mass, the water option; writes the registry's
// schedule block and one table row per state.
class FixPlantCellDrying : public Fix {
 public:
  FixPlantCellDrying(class LAMMPS *, int, char **);
  ~FixPlantCellDrying() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  class FixPlantCellFluid *fluid;
  std::vector<double> states;    // X/X0 of each state
  bigint steps_per_state;        // N: the steps of a state, the cap of one with 'steady'
  double settle_fraction, hardening;
  int settle_first_only;    // 'settle F first': only the first state settles
  int scale_wall_mass;
  int water_mass;    // 1: drain cells to X/X0 of their mass; 0: to their turgor (paper)
  int internal_group;
  int state;             // current state, -1 before the schedule, states.size() when done
  bigint state_start;    // step at which it started
  bigint prev_start;     // step at which the state before it started
  bigint last_step;      // last step whose end_of_step() ran
  double area_at_90;     // mean internal area at 90 % of the state
  // 'steady TOL WINDOW': a state ends once no internal cell's area and mean pressure changed
  // by more than TOL (relative) over WINDOW steps; N is then the cap
  double steady_tol;    // 0: off
  bigint steady_window;
  enum { HALT_STATE = 2 };
  int halt_flag;                  // 1: stop the run when the schedule is complete, 2: also at
                                  // the end of every state
  int halted;                     // this fix forced the run to stop (undone in post_run)
  bigint last_end;                // step at which the last state ended
  bigint halt_step;               // step at which this fix last stopped a run
  PlantCellSteadyWindow window;    // 'steady': the criterion's windows
  std::vector<double> radial;    // per cell: radial position in the tissue, 0 centre .. 1 edge
  std::string csv_path;
  FILE *csv, *csv_cells;

  void apply(bigint step);
  void start_state(int);
  void advance();
  void end_state(bool steady);
  double cell_moisture(int i, int c) const;
  double target_mass_ratio(int i, int c, bigint k) const;
  bigint settle_steps(int i) const;
  double mass_ramp(int i) const;
  bigint ramp_end(int i) const;
  void open_output(bool resume);
};

}    // namespace LAMMPS_NS

#endif
#endif
