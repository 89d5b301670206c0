// Where fix plantcell/drying's schedule is (plantcell_drying_progress.h): the values it puts
// into the registry for the forces of step n, against the schedule worked by hand (a state
// that starts at the end of step S acts from step S + 1 on; settling, then the contraction
// ramped in over as many steps), and its restart record read back.

#include "plantcell_drying_progress.h"
#include "plantcell_registry.h"
#include "plantcell_schedule.h"
#include "plantcell_steady_window.h"

#include <gtest/gtest.h>

#include <vector>

using namespace LAMMPS_NS;

namespace {
// three states of 1,000 steps, each settling its first 100; two cells, P_T0 = 2e5
PlantCellSchedule schedule()
{
  PlantCellSchedule s;
  s.states = {1.0, 0.6, 0.4};
  s.steps_per_state = 1000;
  s.settle_fraction = 0.1;
  s.settle_first_only = 0;
  s.water_mass = 0;
  return s;
}

// the second state started at the end of step 1,000, the first at the end of step 0
PlantCellDryingProgress in_second_state()
{
  PlantCellDryingProgress p;
  p.state = 1;
  p.state_start = 1000;
  p.prev_start = 0;
  p.last_step = 1000;
  p.radial = {0.0, 0.0, 1.0};
  return p;
}
}    // namespace

TEST(PlantCellDryingProgress, ScheduleForTheForcesOfStepN)
{
  const PlantCellSchedule s = schedule();
  const PlantCellDryingProgress p = in_second_state();
  PlantCellRegistry cells(1e-4, 2e5);
  cells.resize(2);
  const auto &sch = cells.schedule();

  // step 1,000 still belongs to the first state: its 999 steps before are past settling
  p.apply(s, cells, 1000);
  EXPECT_EQ(sch.bending_on, 1);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 1.0);
  EXPECT_DOUBLE_EQ(sch.moisture[1], 1.0);
  EXPECT_DOUBLE_EQ(sch.turgor[2], 2e5);

  // step 1,001: the second state's first step, settling (bending and contraction off)
  p.apply(s, cells, 1001);
  EXPECT_EQ(sch.bending_on, 0);
  EXPECT_EQ(sch.contraction_on, 0);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 0.0);
  EXPECT_DOUBLE_EQ(sch.moisture[1], 0.6);
  EXPECT_DOUBLE_EQ(sch.moisture[2], 0.6);    // no hardening: X_c = X_i at every radius
  EXPECT_DOUBLE_EQ(sch.turgor[1], 0.6 * 2e5);

  // 100 steps done: settled, contraction on at scale 0, then ramped in over 100 more steps
  p.apply(s, cells, 1101);
  EXPECT_EQ(sch.bending_on, 1);
  EXPECT_EQ(sch.contraction_on, 1);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 0.0);
  p.apply(s, cells, 1151);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 0.5);
  p.apply(s, cells, 1201);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 1.0);
  p.apply(s, cells, 1900);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 1.0);

  // a quasi-static state: its end values, settled and contracted
  p.apply_settled(s, cells);
  EXPECT_EQ(sch.bending_on, 1);
  EXPECT_DOUBLE_EQ(sch.contraction_scale, 1.0);
  EXPECT_DOUBLE_EQ(sch.turgor[2], 0.6 * 2e5);

  // before the schedule (state -1): the registry's defaults are left alone
  PlantCellRegistry fresh(1e-4, 2e5);
  fresh.resize(2);
  PlantCellDryingProgress before;
  before.apply(s, fresh, 5);
  EXPECT_DOUBLE_EQ(fresh.schedule().moisture[1], 1.0);
  EXPECT_DOUBLE_EQ(fresh.schedule().turgor[1], 2e5);
}

TEST(PlantCellDryingProgress, RestartRecordReadBack)
{
  PlantCellRegistry cells(1e-4, 2e5);
  cells.resize(2);
  auto &fresh = cells.schedule_rw().fresh;
  fresh.assign(PlantCellRegistry::NQ * 3, 0.0);
  for (int k = 0; k < (int) fresh.size(); k++) fresh[k] = 0.25 * k;
  PlantCellDryingProgress p = in_second_state();
  p.radial = {0.0, 0.125, 0.875};
  p.area_at_90 = 3.5e-9;
  PlantCellSteadyWindow window;
  const std::vector<double> record = p.pack_record(cells, window);
  ASSERT_EQ(PlantCellDryingProgress::record_ncell(record.data()), 2);
  // the layout restart files have: ncell, state, its start, the one before, the last step,
  // the area at 90 %, fresh values kept; then per cell r_c and its NQ fresh values
  const int nq = PlantCellRegistry::NQ;
  ASSERT_GE(record.size(), (std::size_t) (7 + 2 * (1 + nq)));
  const std::vector<double> header = {2.0, 1.0, 1000.0, 0.0, 1000.0, 3.5e-9, 1.0};
  for (int k = 0; k < 7; k++) EXPECT_DOUBLE_EQ(record[k], header[k]) << "entry " << k;
  EXPECT_DOUBLE_EQ(record[7], 0.125);
  EXPECT_DOUBLE_EQ(record[8], fresh[nq * 1]);
  EXPECT_DOUBLE_EQ(record[7 + 1 + nq], 0.875);

  PlantCellRegistry back(1e-4, 2e5);
  back.resize(2);
  PlantCellDryingProgress q;
  PlantCellSteadyWindow window2;
  q.unpack_record(record.data(), back, window2);
  EXPECT_EQ(q.state, 1);
  EXPECT_EQ(q.state_start, 1000);
  EXPECT_EQ(q.prev_start, 0);
  EXPECT_EQ(q.last_step, 1000);
  EXPECT_DOUBLE_EQ(q.area_at_90, 3.5e-9);
  ASSERT_EQ(q.radial.size(), 3u);
  EXPECT_DOUBLE_EQ(q.radial[1], 0.125);
  EXPECT_DOUBLE_EQ(q.radial[2], 0.875);
  const auto &fresh2 = back.schedule().fresh;
  ASSERT_EQ(fresh2.size(), fresh.size());
  for (int c = 1; c <= 2; c++)    // cell 0 is not a cell: not in the record
    for (int k = 0; k < PlantCellRegistry::NQ; k++)
      EXPECT_DOUBLE_EQ(fresh2[PlantCellRegistry::NQ * c + k],
                       fresh[PlantCellRegistry::NQ * c + k]);
}
