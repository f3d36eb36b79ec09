// Stage kinematics against the trapezoid formulas and the 8SMC1 behaviours the twin models.
#include <gtest/gtest.h>

#include <cmath>

#include "lf/sim/stage_model.h"

namespace lf::sim {
namespace {

// 1000 counts/mm, 10 counts/s per setting unit: setting 100 = 1000 counts/s = 1 mm/s;
// ramps 1 mm/s^2 up and 2 mm/s^2 down.
StageParams simple_stage() {
  StageParams p;
  p.counts_per_mm = 1000;
  p.speed_gain_counts_per_s = 10;
  p.speed_offset_counts_per_s = 0;
  p.max_speed_mm_s = 100;
  p.accel_mm_s2 = 1;
  p.decel_mm_s2 = 2;
  p.pause_s = 0.1;
  p.start_counts = 1000000;
  p.limit_low_counts = 900000;
  p.limit_high_counts = 1100000;
  return p;
}

constexpr double kDt = 0.0005;

double move_duration_s(StageModel& s, std::int64_t target, double limit_s = 100) {
  s.command(move_absolute(AxisId::kZ, target), Time{});
  double t = 0;
  while (s.moving() && t < limit_s) {
    s.advance(kDt);
    t += kDt;
  }
  return t;
}

TEST(StageModel, TrapezoidDuration) {
  StageModel s(AxisId::kZ, simple_stage());
  s.command(set_speed(AxisId::kZ, 100), Time{});
  // L/v + v/(2a) + v/(2d) = 5 + 0.5 + 0.25 s for 5 mm at 1 mm/s.
  EXPECT_NEAR(move_duration_s(s, 1005000), 5.75, 3 * kDt);
  EXPECT_DOUBLE_EQ(s.position_counts(), 1005000);
}

TEST(StageModel, TriangleDurationWhenTheMoveIsTooShortToCruise) {
  StageModel s(AxisId::kZ, simple_stage());
  s.command(set_speed(AxisId::kZ, 100), Time{});
  // 0.3 mm: peak v = sqrt(2 L a d / (a + d)) = sqrt(0.4) mm/s, t = v/a + v/d.
  const double v = std::sqrt(2 * 0.3 * 1 * 2 / 3.0);
  EXPECT_NEAR(move_duration_s(s, 1000300), v / 1 + v / 2, 3 * kDt);
}

TEST(StageModel, SpeedSettingMapping) {
  StageParams p = simple_stage();
  p.speed_offset_counts_per_s = 200;
  const StageModel s(AxisId::kZ, p);
  EXPECT_DOUBLE_EQ(s.speed_counts_per_s(150), 10 * 150 + 200);
  // Capped at the stage's maximum speed: 100 mm/s = 100000 counts/s.
  EXPECT_DOUBLE_EQ(s.speed_counts_per_s(1000000), 100000);
}

TEST(StageModel, NewCommandDuringAMoveStopsPausesAndRestarts) {
  StageModel s(AxisId::kZ, simple_stage());
  s.command(set_speed(AxisId::kZ, 100), Time{});
  s.command(move_absolute(AxisId::kZ, 1005000), Time{});
  for (int i = 0; i < 4000; ++i) s.advance(kDt);  // 2 s: 1.5 mm cruising
  const double at = s.position_counts();
  // Retarget 2 mm further on from here: pause 0.1 s, then a fresh trapezoid of 2 mm:
  // 2 + 0.5 + 0.25 s.
  const auto target = static_cast<std::int64_t>(at) + 2000;
  EXPECT_NEAR(move_duration_s(s, target), 0.1 + 2.75, 4 * kDt);
}

TEST(StageModel, LimitSwitchStopsTheMotion) {
  StageModel s(AxisId::kZ, simple_stage());
  s.command(set_speed(AxisId::kZ, 1000), Time{});
  move_duration_s(s, 1200000);
  EXPECT_FALSE(s.moving());
  EXPECT_TRUE(s.at_limit_high());
  EXPECT_NEAR(s.physical_counts(), 1100000, 1.0);
  EXPECT_TRUE(s.state(Time{}).limit_high);
}

TEST(StageModel, SlipsAboveSetting1000) {
  StageParams p = simple_stage();
  p.slip_fraction = 0.03;
  StageModel s(AxisId::kZ, p);
  s.command(set_speed(AxisId::kZ, 1100), Time{});
  move_duration_s(s, 1010000);
  // The counter says 10 mm; the motor moved 3 % less.
  EXPECT_DOUBLE_EQ(s.position_counts(), 1010000);
  EXPECT_NEAR(s.travel_mm(), 10 * 0.97, 0.01);
  // At 1000 nothing is lost.
  StageModel ok(AxisId::kZ, p);
  ok.command(set_speed(AxisId::kZ, 1000), Time{});
  move_duration_s(ok, 1010000);
  EXPECT_NEAR(ok.travel_mm(), 10.0, 1e-9);
}

TEST(StageModel, StepModeFollowsTheDivisorRule) {
  StageModel s(AxisId::kZ, simple_stage());
  s.command(set_speed(AxisId::kZ, 600), Time{});
  EXPECT_FALSE(s.full_step_mode());
  s.command(set_speed(AxisId::kZ, 601), Time{});
  EXPECT_TRUE(s.full_step_mode());
}

}  // namespace
}  // namespace lf::sim
