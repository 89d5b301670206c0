// The registry's shape quantities and internal means (plantcell_registry.h) on rectangles
// whose descriptors are known by hand.

#include "plantcell_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

TEST(PlantCellRegistry, QuantitiesAndInternalMeans)
{
  PlantCellRegistry cells(1e-4, 2e5);
  cells.resize(3);
  EXPECT_EQ(cells.ncell(), 3);
  EXPECT_DOUBLE_EQ(cells.geometry().z[2], 1e-4);        // default Z0
  EXPECT_DOUBLE_EQ(cells.schedule().turgor[3], 2e5);    // default P_T0
  EXPECT_DOUBLE_EQ(cells.schedule().moisture[1], 1.0);
  auto &g = cells.geometry_rw();
  // cell 1: a 2 x 1 rectangle (axes by hand), cell 2: twice its area, cell 3: no wall
  const double axes_major = 4.0 * std::sqrt(4.0 / 12.0), axes_minor = 4.0 * std::sqrt(1.0 / 12.0);
  for (int c : {1, 2}) {
    const double f = (c == 1) ? 1.0 : std::sqrt(2.0);
    g.area[c] = 2.0 * f * f;
    g.perimeter[c] = 6.0 * f;
    g.major[c] = axes_major * f;
    g.minor[c] = axes_minor * f;
    g.mfluid[c] = c;
  }
  double q[PlantCellRegistry::NQ];
  cells.cell_quantities(1, q);
  EXPECT_DOUBLE_EQ(q[PlantCellRegistry::Q_AREA], 2.0);
  EXPECT_NEAR(q[PlantCellRegistry::Q_DIAMETER], std::sqrt(8.0 / M_PI), 1e-15);
  EXPECT_NEAR(q[PlantCellRegistry::Q_ROUNDNESS], 4.0 * M_PI * 2.0 / 36.0, 1e-15);
  EXPECT_NEAR(q[PlantCellRegistry::Q_ELONGATION], 2.0, 1e-15);
  // means over the internal cells with a wall (cell 3 has none): areas 2 and 4
  double mean[PlantCellRegistry::NQ], sd[PlantCellRegistry::NQ];
  cells.internal_means(std::vector<double>(), mean, sd);
  EXPECT_NEAR(mean[PlantCellRegistry::Q_AREA], 3.0, 1e-15);
  EXPECT_NEAR(sd[PlantCellRegistry::Q_AREA], std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(mean[PlantCellRegistry::Q_ELONGATION], 2.0, 1e-15);    // same shape
  cells.schedule_rw().internal[2] = 0;
  cells.internal_means(std::vector<double>(), mean, sd);
  EXPECT_DOUBLE_EQ(mean[PlantCellRegistry::Q_AREA], 2.0);
  EXPECT_DOUBLE_EQ(sd[PlantCellRegistry::Q_AREA], 0.0);
  // normalized by a reference: cell 1 against itself -> 1
  std::vector<double> ref(PlantCellRegistry::NQ * 4, 0.0);
  cells.cell_quantities(1, &ref[PlantCellRegistry::NQ * 1]);
  cells.internal_means(ref, mean, sd);
  for (int k = 0; k < PlantCellRegistry::NQ; k++) EXPECT_DOUBLE_EQ(mean[k], 1.0) << k;
  // growing keeps values and gives new cells the defaults
  cells.resize(5);
  EXPECT_DOUBLE_EQ(cells.geometry().area[1], 2.0);
  EXPECT_DOUBLE_EQ(cells.geometry().z[5], 1e-4);
  EXPECT_EQ(cells.schedule().internal[5], 1);
}
