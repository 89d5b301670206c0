// The moisture schedule's pure functions (plantcell_schedule.h) against hand calculations:
// settling steps, the end of the settling/contraction and target-mass ramps, case hardening
// X_c = X_i (1 - H r (1 - X_i)) and the 'water mass' target ramp.

#include "plantcell_schedule.h"

#include <gtest/gtest.h>

using namespace LAMMPS_NS;

namespace {
PlantCellSchedule schedule(double settle, int first_only, int water_mass)
{
  PlantCellSchedule s;
  s.states = {1.0, 0.6, 0.4};
  s.steps_per_state = 1000;
  s.settle_fraction = settle;
  s.settle_first_only = first_only;
  s.water_mass = water_mass;
  return s;
}
}    // namespace

TEST(PlantCellSchedule, SettlingAndRamps)
{
  const PlantCellSchedule all = schedule(0.1, 0, 0);
  EXPECT_EQ(all.settle_steps(0), 100);
  EXPECT_EQ(all.settle_steps(2), 100);
  EXPECT_EQ(all.ramp_end(1), 200);    // settling, then the contraction ramped over as long
  const PlantCellSchedule first = schedule(0.1, 1, 0);
  EXPECT_EQ(first.settle_steps(0), 100);
  EXPECT_EQ(first.settle_steps(1), 0);
  EXPECT_EQ(first.ramp_end(1), 0);
  // water mass: the target mass is ramped over 2 x settle steps, or half a state without
  // settling; the state's ramps end with the later of the two
  const PlantCellSchedule water = schedule(0.1, 1, 1);
  EXPECT_DOUBLE_EQ(water.mass_ramp(0), 200.0);
  EXPECT_DOUBLE_EQ(water.mass_ramp(1), 500.0);
  EXPECT_EQ(water.ramp_end(0), 200);    // the first state drains nothing
  EXPECT_EQ(water.ramp_end(1), 500);
  EXPECT_EQ(schedule(0.3, 0, 1).ramp_end(1), 600);
}

TEST(PlantCellSchedule, HardeningAndTargetMass)
{
  PlantCellSchedule s = schedule(0.1, 0, 1);
  s.hardening = 0.5;
  EXPECT_DOUBLE_EQ(s.moisture(1, 0.0), 0.6);                        // centre cell: X_i
  EXPECT_DOUBLE_EQ(s.moisture(1, 1.0), 0.6 * (1.0 - 0.5 * 0.4));    // edge: 0.48
  EXPECT_DOUBLE_EQ(s.moisture(2, 0.5), 0.4 * (1.0 - 0.5 * 0.5 * 0.6));
  EXPECT_DOUBLE_EQ(s.moisture(0, 1.0), 1.0);    // fresh: no hardening
  // centre cell, state 2 (X 0.6 -> 0.4) ramped over 200 steps, relative to the fresh mass
  EXPECT_DOUBLE_EQ(s.target_mass_ratio(2, 0.0, 0), 0.6);
  EXPECT_DOUBLE_EQ(s.target_mass_ratio(2, 0.0, 100), 0.5);
  EXPECT_DOUBLE_EQ(s.target_mass_ratio(2, 0.0, 200), 0.4);
  EXPECT_DOUBLE_EQ(s.target_mass_ratio(2, 0.0, 900), 0.4);
  // edge cell of state 1: from 1 to 0.48 of its fresh mass
  EXPECT_DOUBLE_EQ(s.target_mass_ratio(1, 1.0, 100), 0.5 * (1.0 + 0.48));
}

TEST(PlantCellSchedule, Transition)
{
  PlantCellSchedule s = schedule(0.1, 1, 0);
  s.transition = 400;
  // the first state has nothing to move from; later ones go from the last X_i to theirs
  EXPECT_DOUBLE_EQ(s.moisture_at(0, 0.0, 0), 1.0);
  EXPECT_DOUBLE_EQ(s.moisture_at(1, 0.0, 0), 1.0);
  EXPECT_DOUBLE_EQ(s.moisture_at(1, 0.0, 100), 0.9);    // a quarter of 1 -> 0.6
  EXPECT_DOUBLE_EQ(s.moisture_at(1, 0.0, 400), 0.6);
  EXPECT_DOUBLE_EQ(s.moisture_at(2, 0.0, 200), 0.5);    // half of 0.6 -> 0.4
  EXPECT_DOUBLE_EQ(s.moisture_at(2, 0.0, 999), 0.4);
  EXPECT_EQ(s.ramp_end(0), 200);    // the first state's settling and ramp only
  EXPECT_EQ(s.ramp_end(1), 400);    // the criterion waits for the transition's end
  // with hardening the edge cell moves between its own X_c: 0.6 (1 - 0.5 0.4) = 0.48 and
  // 0.4 (1 - 0.5 0.6) = 0.28
  s.hardening = 0.5;
  EXPECT_DOUBLE_EQ(s.moisture_at(2, 1.0, 100), 0.48 + 0.25 * (0.28 - 0.48));
  s.transition = 0;    // the paper's: at once
  EXPECT_DOUBLE_EQ(s.moisture_at(1, 0.0, 0), 0.6);
}
