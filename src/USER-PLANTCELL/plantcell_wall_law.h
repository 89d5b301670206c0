/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The cylindrical cell's height law, the one place it is coded:
   eqn (3)  alpha(lambda) = sqrt([beta + sqrt(beta^2 - 4 (beta - 1) / lambda^6)] / 2)
   eqn (18) Z = alpha(lambda) lambda Z0
   Karunasena et al., Soft Matter 2014. Used by bond plantcell/wall (per element stretch) and by
   fix plantcell/fluid (per cell, lambda = perimeter / fresh perimeter: doc/errata.rst, E10).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_WALL_LAW_H
#define LMP_PLANTCELL_WALL_LAW_H

#include <cmath>

namespace LAMMPS_NS {
namespace PlantCellWallLaw {

  // eqn (3): alpha(lambda)^2 for the constant beta in [0, 1]; alpha(1) = 1
  inline double alpha_squared(double lambda, double beta)
  {
    const double l6 = lambda * lambda * lambda * lambda * lambda * lambda;
    return 0.5 * (beta + std::sqrt(beta * beta - 4.0 * (beta - 1.0) / l6));
  }
  inline double alpha(double lambda, double beta) { return std::sqrt(alpha_squared(lambda, beta)); }

  // eqn (18): cell height Z at the mean wall stretch lambda
  inline double cell_height(double lambda, double beta, double z0)
  {
    return alpha(lambda, beta) * lambda * z0;
  }

  // eqn (2) per G Z0 T0: F^e / (G Z0 T0) = lambda - 1 / (alpha^2 lambda^5)
  inline double stiff_force_ratio(double lambda, double beta)
  {
    const double l5 = lambda * lambda * lambda * lambda * lambda;
    return lambda - 1.0 / (alpha_squared(lambda, beta) * l5);
  }

  // the energy of eqn (2) per L0 G Z0 T0: (lambda^2 - 1)/2 - I(lambda), I = int_1^lambda
  // ds / (alpha(s)^2 s^5) by composite 8-point Gauss-Legendre in ln s, panels of at most 0.3
  // (one panel for 0.74 < lambda < 1.35). Against a 30-digit quadrature (mpmath), beta 0, 0.5,
  // 1: relative error below 4e-14 for 0.2 < lambda < 5 and |lambda - 1| >= 0.01, where only the
  // cancellation in the difference remains (3e-11 at |lambda - 1| = 1e-3); panels of 0.05 give
  // the same values to 3e-15. One panel of 8 points instead of up to 7: the energy is needed at
  // every minimizer iteration
  inline double stiff_energy_ratio(double lambda, double beta)
  {
    static const double xg[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
    static const double wg[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                 0.1012285362903763};
    const double span = std::log(lambda);
    const int npanel = 1 + (int) (std::fabs(span) / 0.3);
    double integral = 0.0;
    for (int p = 0; p < npanel; p++) {
      // panel in ln s: s = exp(u), ds = s du, so the integrand is 1 / (alpha^2 s^4) du; the
      // nodes mid +- half xg as exp(mid) exp(+-half xg)
      const double u0 = span * p / npanel, u1 = span * (p + 1) / npanel;
      const double mid = 0.5 * (u0 + u1), half = 0.5 * (u1 - u0);
      const double smid = std::exp(mid);
      for (int g = 0; g < 4; g++) {
        const double e = std::exp(half * xg[g]);
        const double sp = smid * e, sm = smid / e;
        const double sp4 = sp * sp * sp * sp, sm4 = sm * sm * sm * sm;
        integral += wg[g] * half *
            (1.0 / (alpha_squared(sp, beta) * sp4) + 1.0 / (alpha_squared(sm, beta) * sm4));
      }
    }
    return 0.5 * (lambda * lambda - 1.0) - integral;
  }

  // the largest pressure a free cylindrical cell of fresh radius r0 holds: the hoop balance
  // F^e(lambda) = P Z R with Z = alpha lambda Z0 (eqn 18), R = lambda r0 has a root only for
  // P <= G T0 max_lambda [stiff_force_ratio / (alpha lambda^2)] / r0 (lambda sampled in (1, 5])
  inline double max_hoop_pressure(double g_mod, double t0, double beta, double r0)
  {
    double fmax = 0.0;
    for (int k = 1; k <= 400; k++) {
      const double lambda = 1.0 + 0.01 * k;
      const double f = stiff_force_ratio(lambda, beta) / (alpha(lambda, beta) * lambda * lambda);
      fmax = f > fmax ? f : fmax;
    }
    return g_mod * t0 * fmax / r0;
  }

}    // namespace PlantCellWallLaw
}    // namespace LAMMPS_NS

#endif
