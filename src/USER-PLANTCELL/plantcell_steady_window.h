/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The steady-state criterion of fix plantcell/drying ('steady TOL WINDOW'): each internal
   cell's wall-polygon area and mean pressure averaged over a window of steps (sampled every
   SAMPLE_EVERY steps: the mean pressure carries the fluid's acoustic noise), against the
   previous window's averages. Steady when no area changed by TOL or more and no pressure by
   PRESSURE_TOL_FACTOR x TOL (relative; the pressure against max(|P|, PRESSURE_FLOOR x P_T0)).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_STEADY_WINDOW_H
#define LMP_PLANTCELL_STEADY_WINDOW_H

#include "lmptype.h"

#include <mpi.h>
#include <vector>

namespace LAMMPS_NS {

class FixPlantCellFluid;

class PlantCellSteadyWindow {
 public:
  static constexpr double PRESSURE_FLOOR = 1e-3;
  // near the turgid stretch (lambda - 1 ~ 0.04) a wall moves its area by about
  // 2 x 0.04 = 1/12 of a relative pressure change, and a cell's mean pressure carries a slow
  // sloshing of ~1e-4 of the turgor that window averages do not remove
  static constexpr double PRESSURE_TOL_FACTOR = 10.0;
  static constexpr int SAMPLE_EVERY = 10;

  double tol = 0.0;          // TOL; 0: off
  bigint window = 0;         // WINDOW, steps
  double da = -1.0, dp = -1.0;    // largest changes of the last comparison, -1 none yet

  bigint sample_every() const;
  void start_state();                        // a new state: no comparison yet
  void reset(int ncell);                     // start a window, with no reference
  void sample(FixPlantCellFluid *fluid);     // collective
  bool check(FixPlantCellFluid *fluid, MPI_Comm world);    // end of a window: steady?
  void pack(std::vector<double> &buf, int ncell) const;    // restart
  int unpack(const double *list, int m, int ncell);        // returns the next index

 private:
  int have_ref = 0;    // 1: area/pressure hold the last window's means
  std::vector<double> area, pressure, sum_area, sum_pressure;
  bigint samples = 0;
};

}    // namespace LAMMPS_NS

#endif
