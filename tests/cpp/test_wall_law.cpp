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
