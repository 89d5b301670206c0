/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/coarse,FixPlantCellCoarse);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_COARSE_H
#define LMP_FIX_PLANTCELL_COARSE_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// The cell fluid without particles: every cell with a wall and no fluid particles holds one
// fluid mass m_c at the uniform pressure of eqn (14), rho = m_c / (A_c Z_c); the pressure
// pushes each wall element out by P Z L (the gradient of the polygon's area), eqn (19)
// exchanges the mass through the wall. Reads and writes the registry of fix plantcell/fluid.
class FixPlantCellCoarse : public Fix {
 public:
  FixPlantCellCoarse(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  enum { COL_MASS, COL_PRESSURE, COL_DENSITY, COL_GAS, NCOL };
  // the 'eos' keyword's rho0 and K; false if not given (fix plantcell/fluid reads them when
  // there is no pair plantcell/sph)
  bool eos(double &rho0, double &k) const
  {
    rho0 = rho0_eos;
    k = k_eos;
    return rho0_eos > 0.0;
  }

 protected:
  double rho0_eos, k_eos;    // the 'eos' keyword's rho0 and K (0: from pair plantcell/sph)
  double damp;               // 'damp': drag per unit wall length on the wall's deformation
  double drag;               // 'drag': drag per unit wall length on the wall's velocity
  double p_cav;              // 'cavitation': the largest suction the cell fluid holds (HUGE_VAL: none)
  int inertia_fluid;         // 'inertia fluid': the wall particles carry the cell's fluid mass
  double min_first_dt = 0.0;    // a minimize's first step, as fire or quickmin took it at init
  double energy;             // the fluid's energy, sum over the coarse cells
  class FixPlantCellFluid *fluid;
  class FixPlantCellOsmosis *osmosis;
  std::vector<double> density, gas, vsum;    // per cell: liquid density, gas fraction
  std::vector<double> share;    // per ring atom: its share of wall length (damp, drag)
  std::vector<double> change;                 // per cell: carry_fluid_mass()'s change of share
  // an owned wall atom of a coarse cell and its ring neighbours (list_ring())
  struct RingAtom {
    int i, prev, next, c;    // local indices (prev, next: -1 if missing), cell
    tagint tag_i, tag_prev, tag_next;
  };
  std::vector<RingAtom> ring;
  bigint ring_stamp = -1;    // Neighbor::ncalls when listed
  int ring_nlocal = -1;
  void list_ring();
  void claim_cells();
  void cell_pressures();
  void cell_velocities();
  static double wall_share(double **x, const RingAtom &e);
  void carry_fluid_mass();
};

}    // namespace LAMMPS_NS

#endif
#endif
