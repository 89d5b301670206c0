/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The automatic time step of fix plantcell/fluid ('dt auto F'): dt = F x the smallest of the
   bounds of plantcell_stability.h at the current wall mass and smoothing length. It is set
   at the run's first step, every INTERVAL steps, and when fix plantcell/drying changes the
   wall mass (the start of a state): always at steps fixed by the run's history, so that a run
   continued from a restart takes the same steps. A change below TOLERANCE is not made (h
   drifts slowly; every change re-initializes the integrators).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_TIME_STEP_H
#define LMP_PLANTCELL_TIME_STEP_H

#include "plantcell_stability.h"
#include "pointers.h"

namespace LAMMPS_NS {

class PlantCellTimeStep : protected Pointers {
 public:
  static constexpr bigint INTERVAL = 100;
  static constexpr double TOLERANCE = 0.01;

  PlantCellTimeStep(class LAMMPS *, const char *style, double safety);
  double safety() const { return factor; }
  // dt = safety x b.smallest() if it differs from the current dt by more than TOLERANCE
  // (relative); 'why' goes into the log line. Returns true if dt changed.
  bool adjust(const PlantCellStability::Bounds &b, const char *why);
  // set dt now, as 'timestep' or fix dt/reset do (a continued run: the restart file's step)
  void set(double dt);

 private:
  const char *style;
  double factor;
};

}    // namespace LAMMPS_NS

#endif
