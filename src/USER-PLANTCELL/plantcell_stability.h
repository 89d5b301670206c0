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
     wall bending  dt <= sqrt(m / k), k = 2 k_b / L^2   (eqn 7: U ~ k_b dphi^2 / 4 a joint; the
                   zig-zag mode across the wall, dphi = 4 delta / L, has omega^2 = 8 k_b /
                   (m L^2)); the wall's bound is the smaller of the two
     cell contact  eqn 23's repulsion F = f0 [(r0/r)^8 - (r0/r)^4] / r (between the walls of
                   two cells) has the slope k_c = f0 s^2 (9 s^8 - 5 s^4) / r0^2 at r = r0 / s;
                   taken at the design penetration s = 1.1 (r0 / r, as the wall-fluid
                   calibration's) and added to both wall terms as k_c / 2 (one contact a
                   particle: Gershgorin's row bound omega^2 <= (4 k + 2 k_c) / m gives
                   dt <= sqrt(m / (k + k_c / 2)))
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
  inline double bending_stiffness(double k_b, double l)
  {
    return 2.0 * k_b / (l * l);
  }
  constexpr double CONTACT_PENETRATION = 1.1;    // s = r0 / r of the contact's design slope
  inline double contact_stiffness(double f0, double r0)
  {
    const double s = CONTACT_PENETRATION, s4 = s * s * s * s;
    return f0 > 0.0 && r0 > 0.0 ? f0 * s * s * (9.0 * s4 * s4 - 5.0 * s4) / (r0 * r0) : 0.0;
  }
  // what a contact of slope k_c adds to a wall particle's k: one contact a particle
  inline double contact_share(double k_c)
  {
    return 0.5 * k_c;
  }

  // the bounds of a run, HUGE_VAL where a term is absent
  struct Bounds {
    double fluid = HUGE_VAL, viscous = HUGE_VAL, wall = HUGE_VAL;
    double smallest() const { return std::fmin(fluid, std::fmin(viscous, wall)); }
    const char *binding() const
    {
      const double s = smallest();
      return s == wall ? "wall (sqrt(m/k) at the current wall mass, contacts included)"
                       : (s == fluid ? "fluid (CFL 0.25 h/c0)" : "viscous (0.125 h^2/nu)");
    }
  };

}    // namespace PlantCellStability
}    // namespace LAMMPS_NS

#endif
