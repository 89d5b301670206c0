// The polygon formulas of plantcell_polygon.h against closed forms: rectangles, regular
// N-gons, an ellipse-like polygon.

#include "plantcell_polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
namespace Poly = PlantCellPolygon;

namespace {
// the sums of a closed counter-clockwise polygon, relative to (rx, ry)
std::vector<double> polygon_sums(const std::vector<double> &x, const std::vector<double> &y,
                                 double rx = 0.0, double ry = 0.0)
{
  std::vector<double> s(Poly::NSUM, 0.0);
  const size_t n = x.size();
  for (size_t k = 0; k < n; k++) {
    const size_t m = (k + 1) % n;
    const double len = std::hypot(x[m] - x[k], y[m] - y[k]);
    Poly::add_edge(x[k] - rx, y[k] - ry, x[m] - rx, y[m] - ry, len, s.data(), 1);
  }
  return s;
}

void regular_ngon(int n, double radius, double cx, double cy, std::vector<double> &x,
                  std::vector<double> &y)
{
  x.resize(n);
  y.resize(n);
  for (int k = 0; k < n; k++) {
    x[k] = cx + radius * std::cos(2.0 * M_PI * k / n);
    y[k] = cy + radius * std::sin(2.0 * M_PI * k / n);
  }
}
}    // namespace

TEST(PlantCellPolygon, RectangleAreaPerimeterCentroidAxes)
{
  // 4 x 1 rectangle from (2, 3): second moments about the centroid a^2/12, b^2/12, so the
  // ellipse of equal moments has full axes 4 sqrt(a^2/12) and 4 sqrt(b^2/12)
  const double a = 4.0, b = 1.0;
  std::vector<double> x = {2.0, 2.0 + a, 2.0 + a, 2.0}, y = {3.0, 3.0, 3.0 + b, 3.0 + b};
  auto s = polygon_sums(x, y, 1.0, 1.0);    // any reference point gives the same shape
  EXPECT_NEAR(s[Poly::AREA], a * b, 1e-14);
  EXPECT_NEAR(s[Poly::PERIMETER], 2.0 * (a + b), 1e-14);
  double mx, my, major, minor;
  Poly::ellipse(s.data(), 1, mx, my, major, minor);
  EXPECT_NEAR(mx + 1.0, 2.0 + a / 2, 1e-13);
  EXPECT_NEAR(my + 1.0, 3.0 + b / 2, 1e-13);
  EXPECT_NEAR(major, 4.0 * std::sqrt(a * a / 12.0), 1e-13);
  EXPECT_NEAR(minor, 4.0 * std::sqrt(b * b / 12.0), 1e-13);
  EXPECT_NEAR(Poly::elongation(major, minor), a / b, 1e-13);
}

TEST(PlantCellPolygon, RegularPolygonsTendToTheCircle)
{
  // regular N-gon of circumradius r: A = N r^2 sin(2 pi / N) / 2, P = 2 N r sin(pi / N);
  // roundness 4 pi A / P^2 = pi / (N tan(pi / N)) -> 1
  for (int n : {3, 6, 24, 96, 960}) {
    std::vector<double> x, y;
    regular_ngon(n, 2.5e-5, 1e-4, -3e-5, x, y);
    auto s = polygon_sums(x, y, 1e-4, -3e-5);
    const double r = 2.5e-5;
    const double area = 0.5 * n * r * r * std::sin(2.0 * M_PI / n);
    const double perim = 2.0 * n * r * std::sin(M_PI / n);
    EXPECT_NEAR(s[Poly::AREA] / area, 1.0, 1e-13) << n;
    EXPECT_NEAR(s[Poly::PERIMETER] / perim, 1.0, 1e-13) << n;
    EXPECT_NEAR(Poly::roundness(area, perim), M_PI / (n * std::tan(M_PI / n)), 1e-13) << n;
    double mx, my, major, minor;
    Poly::ellipse(s.data(), 1, mx, my, major, minor);
    if (n > 3) {
      EXPECT_NEAR(Poly::elongation(major, minor), 1.0, 1e-9) << n;    // isotropic moments
      // compactness D / major axis -> 1 for the circle (the moment ellipse of a disc of
      // radius R has full axis 2R)
      EXPECT_NEAR(Poly::compactness(area, major), 1.0, n >= 96 ? 1e-3 : 0.05) << n;
    }
  }
}

TEST(PlantCellPolygon, DescriptorsUndefinedAreZero)
{
  EXPECT_EQ(Poly::roundness(1.0, 0.0), 0.0);
  EXPECT_EQ(Poly::elongation(1.0, 0.0), 0.0);
  EXPECT_EQ(Poly::compactness(1.0, 0.0), 0.0);
  EXPECT_EQ(Poly::diameter(-1.0), 0.0);
  EXPECT_NEAR(Poly::diameter(M_PI), 2.0, 1e-15);
}
