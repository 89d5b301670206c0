/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Where fix plantcell/drying's moisture schedule is (the state, the steps at which it and the
   one before started, per cell its radial position r_c) and what follows from that alone:
   the schedule's values for the forces of step n in the registry (section 2.5: settling and
   the contraction ramp, X_c, P_T = X_c P_T0 and, with 'water mass', the target fluid mass),
   and the restart record that keeps it. Every value the forces of step n use is a function
   of n and of these steps, so a run continued from the record, or split into several 'run'
   commands, takes the same steps as one uninterrupted run. X_c and the ramps themselves:
   plantcell_schedule.h.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_DRYING_PROGRESS_H
#define LMP_PLANTCELL_DRYING_PROGRESS_H

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

class PlantCellRegistry;
class PlantCellSchedule;
class PlantCellSteadyWindow;

class PlantCellDryingProgress {
 public:
  int state = -1;                // current state, -1 before the schedule, states.size() when done
  bigint state_start = 0;        // step at which it started
  bigint prev_start = 0;         // step at which the state before it started
  bigint last_step = -1;         // last step whose end_of_step() ran
  double area_at_90 = 0.0;       // mean internal area at 90 % of the state
  std::vector<double> radial;    // per cell: radial position in the tissue, 0 centre .. 1 edge

  // X/X0 of cell c in state i (PlantCellSchedule::moisture at the cell's radial position)
  double cell_moisture(const PlantCellSchedule &s, int i, int c) const;
  // the schedule's values for the forces of step n: those of the state in effect (a state
  // started at the end of step S acts from step S + 1 on) after the steps of it already done
  void apply(const PlantCellSchedule &s, PlantCellRegistry &cells, bigint n) const;
  // a quasi-static state (minimize): the values at the end of the state, settled and with the
  // contraction fully in
  void apply_settled(const PlantCellSchedule &s, PlantCellRegistry &cells) const;

  // the restart record: the values above, per cell its radial position and fresh values
  // (Registry::NQ, the registry's fresh reference), then the steady window's state
  std::vector<double> pack_record(const PlantCellRegistry &cells,
                                  const PlantCellSteadyWindow &window) const;
  static int record_ncell(const double *list);    // the number of cells of a record
  // back from a record of cells.ncell() cells (the caller has checked the number)
  void unpack_record(const double *list, PlantCellRegistry &cells, PlantCellSteadyWindow &window);

 private:
  void set_cells(const PlantCellSchedule &s, PlantCellRegistry &cells, int i, bool drain,
                 bigint k) const;
};

}    // namespace LAMMPS_NS

#endif
