/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   The SPH formulas of the cell fluid, each written once:
   quartic kernel (12) and the Tait-like equation of state (14), Karunasena et al. 2014.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_SPH_KERNEL_H
#define LMP_PLANTCELL_SPH_KERNEL_H

#include <cmath>

namespace LAMMPS_NS {
namespace PlantCellSPH {

  // (1/r) dW/dr of eqn (12) from S = r/h, without a division by r: the pair loop's form
  // (1/r) dW/dr = 15/(7 pi h^4) (-9/4 + 19/8 S - 5/8 S^2), for S < 2 only (the caller has
  // tested r^2 < 4 h^2: no second test per pair)
  inline double kernel_derivative_over_r_inside(double s, double norm4)
  {
    return norm4 * (-9.0 / 4.0 + s * (19.0 / 8.0 - 5.0 / 8.0 * s));
  }
  // the same for any S >= 0 (0 outside the support)
  inline double kernel_derivative_over_r(double s, double norm4)
  {
    return (s >= 2.0) ? 0.0 : kernel_derivative_over_r_inside(s, norm4);
  }
  inline double kernel_norm4(double h)
  {
    return 15.0 / (7.0 * M_PI * h * h * h * h);
  }

  // eqn (12): W = 15/(7 pi h^2) (2/3 - 9/8 S^2 + 19/24 S^3 - 5/32 S^4), S = r/h <= 2 (2-d)
  inline double kernel(double r, double h)
  {
    const double s = r / h;
    if (s >= 2.0) return 0.0;
    const double norm = 15.0 / (7.0 * M_PI * h * h);
    return norm *
           (2.0 / 3.0 - 9.0 / 8.0 * s * s + 19.0 / 24.0 * s * s * s - 5.0 / 32.0 * s * s * s * s);
  }

  // dW/dr of eqn (12); the gradient is grad_i W_ij = dW/dr (x_i - x_j) / r
  inline double kernel_derivative(double r, double h)
  {
    const double s = r / h;
    if (s >= 2.0) return 0.0;
    const double norm = 15.0 / (7.0 * M_PI * h * h * h);
    return norm * (-9.0 / 4.0 * s + 19.0 / 8.0 * s * s - 5.0 / 8.0 * s * s * s);
  }

  // eqn (14): P = P_T + K [(rho/rho0)^7 - 1]
  inline double pressure(double rho, double rho0, double k_mod, double p_turgor)
  {
    const double q = rho / rho0, q2 = q * q, q3 = q2 * q;
    return p_turgor + k_mod * (q3 * q3 * q - 1.0);
  }

  // eqn (14) solved for rho: the density at pressure p (p > P_T - K)
  inline double density_at(double p, double rho0, double k_mod, double p_turgor)
  {
    return rho0 * std::pow(1.0 + (p - p_turgor) / k_mod, 1.0 / 7.0);
  }

  // the energy whose -dE/dV is P of eqn (14) for a mass m of fluid in a volume V (rho = m/V):
  // E = -(P_T - K) V + K (m/rho0)^7 / (6 V^6)   (fix plantcell/coarse, for minimize)
  inline double pressure_energy(double m, double volume, double rho0, double k_mod,
                                double p_turgor)
  {
    const double q = m / (rho0 * volume), q2 = q * q, q3 = q2 * q;
    return -(p_turgor - k_mod) * volume + k_mod * volume * q3 * q3 * q / 6.0;
  }

  // dP/drho of eqn (14)
  inline double pressure_slope(double rho, double rho0, double k_mod)
  {
    const double q = rho / rho0, q2 = q * q;
    return 7.0 * k_mod / rho0 * q2 * q2 * q2;
  }

}    // namespace PlantCellSPH
}    // namespace LAMMPS_NS

#endif
