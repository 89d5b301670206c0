/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Bounds of the explicit (velocity Verlet) time step, each coded once (doc/errata.rst, E14):
     sound speed   c0 = sqrt(7 K / rho0)           (K of eqn 14 is not the bulk modulus)
     fluid CFL     dt <= 0.25 h / c0
     viscous       dt <= 0.125 h^2 / nu,  nu = mu / rho0
     wall spring   dt <= sqrt(m / k)               (chain of masses m joined by springs k;
                   k = 4 G Z0 T0 / L0 + k_wc for the wall element, the slope of eqns 2 and 8)
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_STABILITY_H
#define LMP_PLANTCELL_STABILITY_H

#include <cmath>

namespace LAMMPS_NS {
namespace PlantCellStability {

  inline double sound_speed(double k_eos, double rho0)
  {
    return std::sqrt(7.0 * k_eos / rho0);
  }
  inline double cfl(double h, double c0)
  {
    return 0.25 * h / c0;
  }
  inline double viscous(double h, double mu, double rho0)
  {
    return mu > 0.0 ? 0.125 * h * h * rho0 / mu : HUGE_VAL;
  }
  inline double spring(double m, double k)
  {
    return k > 0.0 ? std::sqrt(m / k) : HUGE_VAL;
  }

  // the bounds of a run, HUGE_VAL where a term is absent
  struct Bounds {
    double fluid = HUGE_VAL, viscous = HUGE_VAL, wall = HUGE_VAL;
    double smallest() const { return std::fmin(fluid, std::fmin(viscous, wall)); }
    const char *binding() const
    {
      const double s = smallest();
      return s == wall ? "wall (sqrt(m/k) at the current wall mass)"
                       : (s == fluid ? "fluid (CFL 0.25 h/c0)" : "viscous (0.125 h^2/nu)");
    }
  };

}    // namespace PlantCellStability
}    // namespace LAMMPS_NS

#endif
