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

  // eqn (2)'s F^e / (G Z0 T0) at s = 1 + d, written without the cancellation of
  // s - 1 / (alpha^2 s^5) near s = 1: with q = s^6 and X = beta^2 q^2 + 4 (1 - beta) q,
  // alpha^2 q = (beta q + sqrt(X)) / 2 and alpha^2 q - 1 = 2 (q - 1) / (sqrt(X) + 2 - beta q), so
  // F^e / (G Z0 T0) = (alpha^2 q - 1) / (alpha^2 s^5) = 4 s (q - 1) / ((sqrt(X) + 2 - beta q)
  // (sqrt(X) + beta q)), q - 1 from d exactly; both factors are positive for 0 <= beta <= 1.
  // One square root and one division (lambda - 1 / (alpha^2 lambda^5) as written takes two
  // divisions and alpha_squared's): the bond's force at every step and the energy's quadrature
  inline double stiff_force_ratio_at_excess(double d, double beta)
  {
    const double s = 1.0 + d;
    const double s3 = s * s * s, q = s3 * s3;
    const double qm1 = d * (6.0 + d * (15.0 + d * (20.0 + d * (15.0 + d * (6.0 + d)))));
    const double x = std::sqrt(beta * beta * q * q + 4.0 * (1.0 - beta) * q);
    return 4.0 * s * qm1 / ((x + 2.0 - beta * q) * (x + beta * q));
  }

  // eqn (2) per G Z0 T0: F^e / (G Z0 T0) = lambda - 1 / (alpha^2 lambda^5), by the form above
  // up to lambda = 2 (lambda - 1 is exact for 0.5 <= lambda <= 2, Sterbenz); beyond, where
  // sqrt(X) - beta q cancels (a relative error of q x 1e-16: 2e-10 at lambda = 20) and the
  // printed form does not (its second term is below lambda^-2), as printed
  inline double stiff_force_ratio(double lambda, double beta)
  {
    if (lambda <= 2.0) return stiff_force_ratio_at_excess(lambda - 1.0, beta);
    const double l5 = lambda * lambda * lambda * lambda * lambda;
    return lambda - 1.0 / (alpha_squared(lambda, beta) * l5);
  }

  // the energy of eqn (2) per L0 G Z0 T0, U^e = integral_1^lambda F^e ds. For 0.5 <= lambda <= 2
  // (every state of a wall): 8-point Gauss-Legendre in s on panels of at most 0.2 (one panel
  // for 0.8 < lambda < 1.2), of the force itself (no exp, log or difference of two terms).
  // Against a 30-digit quadrature (mpmath), beta 0, 0.5, 0.99, 1: relative error below 3e-15
  // for 0.5 <= lambda <= 2, lambda = 1 +- 1e-6 included; panels of 0.3 would give 7e-13 at
  // beta = 1 (tests/cpp/test_wall_law.cpp: the closed forms at beta 0 and 1, mpmath at 0.5).
  // Outside, (lambda^2 - 1)/2 - I(lambda), I = int_1^lambda ds / (alpha(s)^2 s^5) by the same
  // rule in ln s, panels of at most 0.3 (relative error below 4e-14 for 0.2 < lambda < 5). The
  // energy is needed at every minimizer iteration: the s panels take a ninth of the time
  inline double stiff_energy_ratio(double lambda, double beta)
  {
    static const double xg[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
    static const double wg[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                 0.1012285362903763};
    if (lambda >= 0.5 && lambda <= 2.0) {
      const double excess = lambda - 1.0;
      const int npanel = 1 + (int) (std::fabs(excess) / 0.2);
      double energy = 0.0;
      for (int p = 0; p < npanel; p++) {
        const double d0 = excess * p / npanel, d1 = excess * (p + 1) / npanel;
        const double mid = 0.5 * (d0 + d1), half = 0.5 * (d1 - d0);
        for (int g = 0; g < 4; g++)
          energy += wg[g] * half *
              (stiff_force_ratio_at_excess(mid + half * xg[g], beta) +
               stiff_force_ratio_at_excess(mid - half * xg[g], beta));
      }
      return energy;
    }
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

  // stiff_energy_ratio(lambda, beta) for one beta, as a table for 0.5 <= lambda <= 2 (the
  // quadrature outside): U = d^2 g(d), d = lambda - 1, g by Chebyshev interpolation of degree 9
  // on 96 panels of width 1/64 from the quadrature's values at the nodes (d^2 keeps the
  // relative accuracy at lambda = 1 +- 1e-6). A minimizer takes the energy at every iteration,
  // and the quadrature's 8 force evaluations a bond were half of a FIRE iteration (223-236 us
  // for tissue19 at 96); a lookup and 10 Clenshaw terms instead: 162-174 us (bench/README.md,
  // "Sixth pass"). build() checks the table against the quadrature at four points a panel:
  // within 3e-15 for beta 0-1 (tests/cpp/test_wall_law.cpp); a NaN there fails the build
  class StiffEnergyTable {
   public:
    static constexpr int NPANEL = 96, NCOEF = 10;
    static constexpr double DLO = -0.5, WIDTH = 1.0 / 64.0;

    // the worst relative difference from the quadrature at the check points (NaN if any)
    double build(double beta_in)
    {
      beta = beta_in;
      const double pi = 3.14159265358979323846;
      // the Chebyshev nodes and the cosine transform's matrix, the same for every panel
      double node[NCOEF], dct[NCOEF][NCOEF], values[NCOEF];
      for (int k = 0; k < NCOEF; k++) {
        node[k] = std::cos(pi * (k + 0.5) / NCOEF);
        for (int j = 0; j < NCOEF; j++) dct[j][k] = std::cos(pi * j * (k + 0.5) / NCOEF);
      }
      for (int p = 0; p < NPANEL; p++) {
        const double a = DLO + p * WIDTH;
        for (int k = 0; k < NCOEF; k++) {
          const double lambda = 1.0 + a + 0.5 * WIDTH * (node[k] + 1.0);
          const double d = lambda - 1.0;    // the excess the quadrature takes (exact)
          values[k] = stiff_energy_ratio(lambda, beta) / (d * d);
        }
        for (int j = 0; j < NCOEF; j++) {
          double c = 0.0;
          for (int k = 0; k < NCOEF; k++) c += values[k] * dct[j][k];
          coef[p][j] = (j == 0 ? 1.0 : 2.0) * c / NCOEF;
        }
      }
      static const double at[4] = {0.0, 0.31, 0.77, 1.0};
      double worst = 0.0;
      for (int p = 0; p < NPANEL; p++)
        for (double f : at) {
          const double lambda = 1.0 + DLO + (p + f) * WIDTH;
          const double exact = stiff_energy_ratio(lambda, beta);
          if (exact == 0.0) continue;
          const double e = std::fabs((*this)(lambda) / exact - 1.0);
          if (std::isnan(e) || e > worst) worst = e;    // a NaN stays: the build fails
        }
      return worst;
    }

    double operator()(double lambda) const
    {
      const double d = lambda - 1.0;
      const double x = (d - DLO) / WIDTH;
      if (!(x >= 0.0 && x <= NPANEL)) return stiff_energy_ratio(lambda, beta);
      const int p = x < NPANEL ? (int) x : NPANEL - 1;
      const double t = 2.0 * (x - p) - 1.0, t2 = 2.0 * t;
      double b1 = 0.0, b2 = 0.0;    // Clenshaw
      for (int j = NCOEF - 1; j >= 1; j--) {
        const double b0 = coef[p][j] + t2 * b1 - b2;
        b2 = b1;
        b1 = b0;
      }
      return d * d * (coef[p][0] + t * b1 - b2);
    }

   private:
    double beta = 0.0;
    double coef[NPANEL][NCOEF] = {};
  };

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
