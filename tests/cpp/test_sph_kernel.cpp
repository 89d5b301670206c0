// The SPH formulas of plantcell_sph_kernel.h: quartic kernel (12) and EOS (14).

#include "plantcell_sph_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::PlantCellSPH;

namespace {
// integral of f(r) 2 pi r dr over [0, 2h] by composite Simpson with n intervals
template <class F> double radial_integral(F f, double h, int n = 20000)
{
  const double a = 0.0, b = 2.0 * h, dx = (b - a) / n;
  double sum = 0.0;
  for (int k = 0; k <= n; k++) {
    const double r = a + k * dx;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * f(r) * 2.0 * M_PI * r;
  }
  return sum * dx / 3.0;
}
}    // namespace

TEST(PlantCellSPHKernel, NormalizedInTwoDimensions)
{
  for (double h : {1.0, 6.18e-6, 3.3e3}) {
    const double integral = radial_integral([h](double r) { return kernel(r, h); }, h);
    EXPECT_NEAR(integral, 1.0, 1e-6) << "h = " << h;
  }
}

TEST(PlantCellSPHKernel, VanishesWithSlopeAtSupport)
{
  const double h = 2.5;
  EXPECT_NEAR(kernel(2.0 * h, h) * h * h, 0.0, 1e-12);
  EXPECT_NEAR(kernel_derivative(2.0 * h, h) * h * h * h, 0.0, 1e-12);
  EXPECT_NEAR(kernel(2.0 * h * (1 - 1e-9), h) * h * h, 0.0, 1e-6);
  EXPECT_EQ(kernel(2.0 * h + 1e-12, h), 0.0);
  EXPECT_EQ(kernel_derivative(3.0 * h, h), 0.0);
  // value at the centre: 15/(7 pi h^2) * 2/3
  EXPECT_NEAR(kernel(0.0, h), 10.0 / (7.0 * M_PI * h * h), 1e-15);
  EXPECT_EQ(kernel_derivative(0.0, h), 0.0);
}

TEST(PlantCellSPHKernel, DerivativeMatchesCentralDifference)
{
  const double h = 1.3;
  for (double r = 0.05; r < 2.0 * h; r += 0.1) {
    const double d = 1e-6;
    const double fd = (kernel(r + d, h) - kernel(r - d, h)) / (2 * d);
    EXPECT_NEAR(kernel_derivative(r, h), fd, 1e-8) << "r = " << r;
  }
}

// the pair loop's form: (1/r) dW/dr from S = r/h and 15/(7 pi h^4); the unchecked variant
// (the loop has tested r < 2h) is the checked one inside the support, bit for bit
TEST(PlantCellSPHKernel, DerivativeOverRInsideTheSupport)
{
  const double h = 1.7, norm4 = kernel_norm4(h);
  for (double r = 0.01; r < 2.0 * h; r += 0.07) {
    const double s = r / h;
    EXPECT_EQ(kernel_derivative_over_r_inside(s, norm4), kernel_derivative_over_r(s, norm4));
    EXPECT_NEAR(kernel_derivative_over_r(s, norm4) * r, kernel_derivative(r, h),
                1e-12 / (h * h * h))
        << "r = " << r;
  }
  EXPECT_EQ(kernel_derivative_over_r(2.0, norm4), 0.0);
  EXPECT_EQ(kernel_derivative_over_r(2.5, norm4), 0.0);
}

TEST(PlantCellSPHKernel, GradientIsAntisymmetric)
{
  // grad_i W_ij = dW/dr (x_i - x_j)/r = -grad_j W_ji
  const double h = 1.0, xi[2] = {0.3, -0.2}, xj[2] = {1.1, 0.4};
  const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], r = std::sqrt(dx * dx + dy * dy);
  const double gi[2] = {kernel_derivative(r, h) * dx / r, kernel_derivative(r, h) * dy / r};
  const double gj[2] = {kernel_derivative(r, h) * -dx / r, kernel_derivative(r, h) * -dy / r};
  EXPECT_DOUBLE_EQ(gi[0], -gj[0]);
  EXPECT_DOUBLE_EQ(gi[1], -gj[1]);
}

TEST(PlantCellSPHEOS, Eqn14AtChosenDensities)
{
  const double rho0 = 1000.0, k = 20e6, pt = 200e3;
  EXPECT_EQ(pressure(rho0, rho0, k, pt), pt);
  // to round-off (the style multiplies, std::pow differs in the last bits)
  EXPECT_NEAR(pressure(1010.0, rho0, k, pt), pt + k * (std::pow(1.01, 7) - 1.0), 1e-14 * k);
  EXPECT_NEAR(pressure(990.0, rho0, k, pt), pt + k * (std::pow(0.99, 7) - 1.0), 1e-14 * k);
  // README item 14: 0.04 % below rho0 the pressure at 60 kPa turns negative
  EXPECT_GT(pressure(rho0 * (1 - 0.0004), rho0, k, 60e3), 0.0);
  EXPECT_LT(pressure(rho0 * (1 - 0.0005), rho0, k, 60e3), 0.0);
  EXPECT_DOUBLE_EQ(pressure_slope(rho0, rho0, k), 7.0 * k / rho0);
}

// the coarse fluid (fix plantcell/coarse): density_at inverts eqn (14) at hand-picked
// pressures, and -dE/dV of pressure_energy is P at rho = m/V (central difference)
TEST(PlantCellSPHEOS, InverseAndEnergyOfEqn14)
{
  const double rho0 = 1000.0, k = 20e6, pt = 200e3;
  EXPECT_DOUBLE_EQ(density_at(pt, rho0, k, pt), rho0);
  // P = P_T + K (1.01^7 - 1) is rho = 1010
  EXPECT_NEAR(density_at(pt + k * (std::pow(1.01, 7) - 1.0), rho0, k, pt), 1010.0, 1e-10);
  const double m = 1.8e-9;
  for (double v : {1.7e-12, 1.8e-12, 1.9e-12}) {
    const double dv = 1e-6 * v;
    const double slope =
        (pressure_energy(m, v + dv, rho0, k, pt) - pressure_energy(m, v - dv, rho0, k, pt)) /
        (2.0 * dv);
    EXPECT_NEAR(-slope, pressure(m / v, rho0, k, pt), 1e-6 * k);
  }
}
