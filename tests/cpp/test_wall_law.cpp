// The height law of plantcell_wall_law.h (eqns 3, 18) against hand values.

#include "plantcell_wall_law.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS;

TEST(PlantCellWallLaw, AlphaByHand)
{
  // eqn (3): alpha(1) = 1 for any beta; beta = 1: alpha = 1; beta = 0.5, lambda = 2:
  // sqrt((0.5 + sqrt(0.25 + 2/64)) / 2) = sqrt((0.5 + sqrt(0.28125)) / 2)
  for (double beta : {0.0, 0.3, 0.5, 1.0})
    EXPECT_DOUBLE_EQ(PlantCellWallLaw::alpha(1.0, beta), 1.0);
  EXPECT_DOUBLE_EQ(PlantCellWallLaw::alpha(1.7, 1.0), 1.0);
  EXPECT_NEAR(PlantCellWallLaw::alpha(2.0, 0.5), std::sqrt((0.5 + std::sqrt(0.28125)) / 2.0),
              1e-15);
  // beta = 0: alpha = lambda^(-3/2) (volume-preserving cylinder, Z lambda^2 ... const)
  EXPECT_NEAR(PlantCellWallLaw::alpha(1.3, 0.0), std::pow(1.3, -1.5), 1e-15);
  // eqn (18)
  EXPECT_NEAR(PlantCellWallLaw::cell_height(1.3, 0.0, 1e-4), std::pow(1.3, -0.5) * 1e-4, 1e-19);
}

TEST(PlantCellWallLaw, StiffEnergyAgainstClosedForms)
{
  // U^e / (L0 G Z0 T0) = integral_1^lambda (s - 1 / (alpha^2 s^5)) ds. beta = 0: alpha^2 =
  // s^-3, the integrand s - s^-2, U = (lambda - 1)^2 (lambda + 2) / (2 lambda); beta = 1:
  // alpha = 1, s - s^-5, U = (lambda^2 - 1)^2 (2 lambda^2 + 1) / (4 lambda^4) (by hand, written
  // without cancellation). Both quadratures of stiff_energy_ratio (0.5-2 in s, outside in ln s)
  for (double lambda : {0.25, 0.45, 0.6, 0.9, 0.999, 1.0 - 1e-6, 1.0 + 1e-6, 1.001, 1.19, 1.21,
                        1.7, 2.0, 2.6, 4.5}) {
    const double l2 = lambda * lambda, l2m1 = (lambda - 1.0) * (lambda + 1.0);
    const double u0 = (lambda - 1.0) * (lambda - 1.0) * (lambda + 2.0) / (2.0 * lambda);
    const double u1 = l2m1 * l2m1 * (2.0 * l2 + 1.0) / (4.0 * l2 * l2);
    // the s rule: 3e-15 measured; the ln s rule: 4e-14 away from lambda = 1
    const double tol = (lambda >= 0.5 && lambda <= 2.0) ? 1e-14 : 1e-13;
    EXPECT_NEAR(PlantCellWallLaw::stiff_energy_ratio(lambda, 0.0) / u0, 1.0, tol) << lambda;
    EXPECT_NEAR(PlantCellWallLaw::stiff_energy_ratio(lambda, 1.0) / u1, 1.0, tol) << lambda;
  }
  // beta = 0.5 (Table 1), against a 40-digit quadrature of the same integrand (mpmath.quad)
  const double ref[][2] = {{0.6, 0.4788715078460489752},   {0.999, 2.001556945808857401e-6},
                           {1.01, 1.984581984714119680e-4}, {1.25, 0.1050717174798275075},
                           {1.7, 0.6498376794798198214},   {2.6, 2.537690774888015153}};
  for (const auto &r : ref)
    EXPECT_NEAR(PlantCellWallLaw::stiff_energy_ratio(r[0], 0.5) / r[1], 1.0, 1e-14) << r[0];
  // its derivative is the force (eqn 2): central differences at beta 0.5
  for (double lambda : {0.7, 1.1, 1.5}) {
    const double h = 1e-5;
    const double de = (PlantCellWallLaw::stiff_energy_ratio(lambda + h, 0.5) -
                       PlantCellWallLaw::stiff_energy_ratio(lambda - h, 0.5)) / (2.0 * h);
    EXPECT_NEAR(de / PlantCellWallLaw::stiff_force_ratio(lambda, 0.5), 1.0, 1e-9) << lambda;
  }
}

TEST(PlantCellWallLaw, StiffForceAgainstClosedForms)
{
  // eqn (2) per G Z0 T0, F = lambda - 1 / (alpha^2 lambda^5). beta = 0: alpha^2 = lambda^-3,
  // F = lambda - lambda^-2 = (lambda^3 - 1) / lambda^2; beta = 1: alpha = 1, F = lambda -
  // lambda^-5 = (lambda^6 - 1) / lambda^5 (by hand, with lambda^n - 1 = (lambda - 1) x the
  // geometric sum, so that neither has a cancellation near lambda = 1); beta = 0.5 (Table 1)
  // from eqn (3) as printed, away from lambda = 1. From a crushed to a blown-up element.
  for (double lambda : {0.1, 0.25, 0.5, 0.9, 0.999, 1.0 + 1e-9, 1.04, 1.3, 2.0, 4.5, 20.0}) {
    const double d = lambda - 1.0, l2 = lambda * lambda, l5 = l2 * l2 * lambda;
    const double f0 = d * (1.0 + lambda + l2) / l2;
    const double f1 = d * (1.0 + lambda + l2 + l2 * lambda + l2 * l2 + l5) / l5;
    EXPECT_NEAR(PlantCellWallLaw::stiff_force_ratio(lambda, 0.0) / f0, 1.0, 1e-14) << lambda;
    EXPECT_NEAR(PlantCellWallLaw::stiff_force_ratio(lambda, 1.0) / f1, 1.0, 1e-14) << lambda;
    if (std::fabs(d) > 0.01) {
      const double a2 = 0.5 * (0.5 + std::sqrt(0.25 + 2.0 / (l5 * lambda)));
      EXPECT_NEAR(PlantCellWallLaw::stiff_force_ratio(lambda, 0.5) / (lambda - 1.0 / (a2 * l5)),
                  1.0, 1e-13) << lambda;
    }
  }
  EXPECT_EQ(PlantCellWallLaw::stiff_force_ratio(1.0, 0.5), 0.0);
}

TEST(PlantCellWallLaw, StiffEnergyTableAgainstClosedForms)
{
  // the table of eqn (2)'s energy (plantcell_wall_law.h, StiffEnergyTable) against the same
  // closed forms as the quadrature (beta 0 and 1) and the same 40-digit values (beta 0.5),
  // inside its range (0.5 <= lambda <= 2: panel edges, the ends, lambda = 1 +- 1e-6) and
  // outside (the quadrature's ln s rule)
  PlantCellWallLaw::StiffEnergyTable t0, t1, th;
  EXPECT_LT(t0.build(0.0), 1e-14);
  EXPECT_LT(t1.build(1.0), 1e-14);
  EXPECT_LT(th.build(0.5), 1e-14);
  // beta 1.2 (outside eqn 3's range, as fix adapt could set it): the quadrature is NaN below
  // lambda 0.907, so the table's check is NaN and the bond keeps the quadrature
  PlantCellWallLaw::StiffEnergyTable bad;
  EXPECT_TRUE(std::isnan(bad.build(1.2)));
  for (double lambda : {0.25, 0.45, 0.5, 0.5 + 1.0 / 64.0, 0.6, 0.9, 0.999, 1.0 - 1e-6, 1.0 + 1e-6,
                        1.001, 1.0 + 1.0 / 64.0, 1.19, 1.21, 1.7, 1.99, 2.0, 2.6, 4.5}) {
    const double l2 = lambda * lambda, l2m1 = (lambda - 1.0) * (lambda + 1.0);
    const double u0 = (lambda - 1.0) * (lambda - 1.0) * (lambda + 2.0) / (2.0 * lambda);
    const double u1 = l2m1 * l2m1 * (2.0 * l2 + 1.0) / (4.0 * l2 * l2);
    const double tol = (lambda >= 0.5 && lambda <= 2.0) ? 2e-14 : 1e-13;
    EXPECT_NEAR(t0(lambda) / u0, 1.0, tol) << lambda;
    EXPECT_NEAR(t1(lambda) / u1, 1.0, tol) << lambda;
  }
  EXPECT_EQ(th(1.0), 0.0);
  const double ref[][2] = {{0.6, 0.4788715078460489752},   {0.999, 2.001556945808857401e-6},
                           {1.01, 1.984581984714119680e-4}, {1.25, 0.1050717174798275075},
                           {1.7, 0.6498376794798198214},   {2.6, 2.537690774888015153}};
  for (const auto &r : ref) EXPECT_NEAR(th(r[0]) / r[1], 1.0, 2e-14) << r[0];
  // on both sides of every panel edge the quadrature's value (so continuous there), and its
  // derivative the force (eqn 2)
  for (int p = 1; p < PlantCellWallLaw::StiffEnergyTable::NPANEL; p++) {
    const double edge = 0.5 + p / 64.0;
    if (std::fabs(edge - 1.0) < 1e-12) continue;
    for (double lambda : {std::nextafter(edge, 0.0), edge})
      EXPECT_NEAR(th(lambda) / PlantCellWallLaw::stiff_energy_ratio(lambda, 0.5), 1.0, 2e-14)
          << lambda;
  }
  for (double lambda : {0.7, 1.1, 1.5}) {
    const double h = 1e-5;
    const double de = (th(lambda + h) - th(lambda - h)) / (2.0 * h);
    EXPECT_NEAR(de / PlantCellWallLaw::stiff_force_ratio(lambda, 0.5), 1.0, 1e-9) << lambda;
  }
}
