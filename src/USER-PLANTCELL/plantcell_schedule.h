/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The moisture schedule of section 2.5 as fix plantcell/drying's keywords give it: the states
   X_i, the steps of a state (N, the cap with 'steady'), the settling and contraction ramp,
   case hardening X_c = X_i (1 - H r_c (1 - X_i)), the wall-mass and water options, the
   steady-state criterion's TOL and WINDOW and when the run halts. Parsing with the bounds of
   every value, and the schedule's pure functions of a state and a step; no LAMMPS state.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_SCHEDULE_H
#define LMP_PLANTCELL_SCHEDULE_H

#include "lmptype.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class Error;

class PlantCellSchedule {
 public:
  enum { HALT_STATE = 2 };

  std::vector<double> states;    // X/X0 of each state
  bigint steps_per_state = 0;    // N: the steps of a state, the cap of one with 'steady'
  double settle_fraction = 0.25, hardening = 0.0;
  int settle_first_only = 0;    // 'settle F first': only the first state settles
  // 'transition T': from the second state on, X_c goes linearly from the last state's value
  // to this one's over T steps (0: at once, the paper's)
  bigint transition = 0;
  int scale_wall_mass = 1;
  int water_mass = 0;    // 1: drain cells to X/X0 of their mass; 0: to their turgor (paper)
  // 'steady TOL WINDOW': a state ends once no internal cell's area and mean pressure changed
  // by more than TOL (relative) over WINDOW steps; N is then the cap
  double steady_tol = 0.0;    // 0: off
  bigint steady_window = 0;
  int halt_flag = -1;           // 1: stop the run when the schedule is complete, HALT_STATE:
                                // also at the end of every state
  std::string internal_name;    // 'internal group-ID' (empty: every cell)
  std::string csv_path;         // 'output file'

  // the keywords from arg[iarg] on; every bad value is refused through error->all
  void parse(Error *error, const char *style, int narg, char **arg, int iarg);

  bigint settle_steps(int i) const;
  double mass_ramp(int i) const;
  bigint ramp_end(int i) const;
  double moisture(int i, double radial) const;    // X_c of a cell at radial position r_c
  double moisture_at(int i, double radial, bigint k) const;    // ... after k steps of state i
  double target_mass_ratio(int i, double radial, bigint k) const;
};

}    // namespace LAMMPS_NS

#endif
