/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The state the last force evaluation saw, per atom, so that a run continued at the step it
   stopped (a second 'run', or a restart) evaluates that step's forces as the uninterrupted run
   did: velocity Verlet's v(n - 1/2) (viscous, density-rate and damping terms), rho* after its
   first half step, the mass before the osmotic exchange, the previous step's viscosity
   correction. Stored in the d2_pc_forcestate columns of fix PLANTCELL_ATOM (restart-safe).
   Owned by fix plantcell/fluid: save() before every force evaluation; at setup of a
   continued run swap_in() before the forces and swap_out() after them.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_FORCE_STATE_H
#define LMP_PLANTCELL_FORCE_STATE_H

#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {

class PlantCellForceState : protected Pointers {
 public:
  explicit PlantCellForceState(class LAMMPS *lmp) : Pointers(lmp) {}
  static constexpr int NCOL = 6;    // vx, vy, vz, rho*, mass, correction
  static const char *column_name() { return "pc_forcestate"; }

  void fetch(const char *style);    // find the per-atom columns (errors if missing)
  // store the state now (local atoms); rhostar, visc: the fluid's per-atom arrays
  void save(const double *rhostar, const double *visc);
  bool saved_at_this_step() const;
  // exchange the stored state with the atoms' (then forward-communicate), and back
  void swap_in(double *rhostar, double *visc);
  void swap_out(double *rhostar, double *visc);
  bool swapped() const { return in; }
  bigint step() const { return saved_step; }
  void set_step(bigint s) { saved_step = s; }

 private:
  int index = -1;
  bigint saved_step = -1;
  bool in = false;
  std::vector<double> visc_in;
  void exchange(double *rhostar);
};

}    // namespace LAMMPS_NS

#endif
