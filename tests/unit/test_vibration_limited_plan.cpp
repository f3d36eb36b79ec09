// Plans held below the camera-shake limit by the vibration belief: a plan that waits on full-step
// moves the forecast forbids is made again without them; one within the limit is kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lf/core/vibration_limited_plan.h"

namespace lf {
namespace {

constexpr double kGsdMm = 0.055;
constexpr std::int64_t kMicrostepMax = 600;

// The 8SMC1 Z stage in focal-plane mm by the thesis's velocity law (setting = a + b counts/s,
// 1561 counts/mm): 3.55 mm/s at setting 600, the microstep range's top, 5.83 mm/s at 1000.
PlanStage thesis_stage() {
  PlanStage st;
  st.accel_mm_s2 = 5.0;
  st.decel_mm_s2 = 10.0;
  st.setting_min = 50;
  for (std::int64_t s = 50; s <= 1000; ++s) {
    st.speed_mm_s.push_back((static_cast<double>(s) + 22.1491) / 0.112218 / 1561.0);
  }
  return st;
}

// One line per control tick (0.1 s), as the policy scores its plans: flat until 3 s, then
// `steps` drops of 5 mm, each at 8 mm/s (faster than any setting) and 1.2 s apart, then flat.
std::vector<PlanLine> stairs_down(int steps) {
  constexpr double kDropMm = 5.0, kFallMmS = 8.0, kTreadS = 1.2, kFirstS = 3.0;
  const double end_s = kFirstS + steps * (kDropMm / kFallMmS + kTreadS) + 3.0;
  std::vector<PlanLine> lines;
  for (int i = 0; i * 0.1 <= end_s; ++i) {
    const double t = i * 0.1;
    double z = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double t0 = kFirstS + k * (kDropMm / kFallMmS + kTreadS);
      z -= std::clamp((t - t0) * kFallMmS, 0.0, kDropMm);
    }
    lines.push_back({t, z});
  }
  return lines;
}

PlanParams planned_params() {
  PlanParams p;  // as the planned policy sets them at normal speed
  p.knot_period_s = 0.2;
  p.z_step_mm = 0.1;
  p.first_move_s = 0.08;
  p.max_move_s = 6.0;
  p.no_vibration_artifacts = true;
  p.vibration_above_setting = kMicrostepMax;
  p.vibration_free_move_mm = 5.0;
  p.start_height_always_allowed = true;
  p.move_cost_mm2 = 0.3;
  return p;
}

double forecast_px(const VibrationForecast& f, const ZPlan& plan, const PlanStage& st,
                   double end_s) {
  return f.peak_px(timed_moves(plan, st, 0.0, kMicrostepMax), 0.0, end_s);
}

TEST(VibrationLimitedPlan, AWaitingPlanThatWouldShakeIsMadeAgainWithoutFullStepMoves) {
  const PlanStage st = thesis_stage();
  const auto lines = stairs_down(5);
  PlanParams params = planned_params();
  const ZPlan free = plan_z_trajectory(lines, st, params);
  const VibrationForecast forecast(VibrationParams{}, kGsdMm);
  // The case: the thesis's rule allows each 5 mm full-step move, and the plan waits for the first;
  // five of them 1.8-2 s apart ring the lightly damped mode up past the limit.
  ASSERT_FALSE(free.moves.empty());
  ASSERT_GT(free.moves.front().start_s, params.first_move_s + 0.5);
  ASSERT_GT(forecast_px(forecast, free, st, lines.back().t_s), 0.5);

  const ZPlan still =
      keep_within_vibration_limit(free, lines, st, params, forecast, 0.0, {0.5, kMicrostepMax, 3});
  EXPECT_LE(forecast_px(forecast, still, st, lines.back().t_s), 0.5);
  // Stricter rules are a subset of the moves the free plan chose from: never fewer misses.
  EXPECT_GE(still.out_of_dof_lines, free.out_of_dof_lines);
  // The first stricter rule is enough here: no full-step move at all (microstep moves down the
  // same stairs, two treads in one), on the same knots.
  EXPECT_EQ(params.vibration_free_move_mm, 0.0);
  EXPECT_EQ(params.knot_period_s, 0.2);
  ASSERT_FALSE(still.moves.empty());
  for (const auto& m : still.moves) EXPECT_LE(m.setting, kMicrostepMax);
}

TEST(VibrationLimitedPlan, APlanWithinTheLimitIsKeptAsItIs) {
  const PlanStage st = thesis_stage();
  const auto lines = stairs_down(1);  // one 5 mm drop: one full-step move, within the limit
  PlanParams params = planned_params();
  const ZPlan plan = plan_z_trajectory(lines, st, params);
  const VibrationForecast forecast(VibrationParams{}, kGsdMm);
  ASSERT_EQ(plan.moves.size(), 1u);
  ASSERT_GT(plan.moves.front().setting, kMicrostepMax);
  ASSERT_LE(forecast_px(forecast, plan, st, lines.back().t_s), 0.5);
  const ZPlan kept =
      keep_within_vibration_limit(plan, lines, st, params, forecast, 0.0, {0.5, kMicrostepMax, 3});
  ASSERT_EQ(kept.moves.size(), plan.moves.size());
  for (std::size_t i = 0; i < plan.moves.size(); ++i) {
    EXPECT_EQ(kept.moves[i].start_s, plan.moves[i].start_s);
    EXPECT_EQ(kept.moves[i].setting, plan.moves[i].setting);
    EXPECT_EQ(kept.moves[i].target_mm, plan.moves[i].target_mm);
  }
  EXPECT_EQ(params.vibration_free_move_mm, 5.0);  // the rules it was made with
  EXPECT_EQ(params.knot_period_s, 0.2);
}

TEST(VibrationLimitedPlan, AHorizonShorterThanTheCoarserKnotsIsStillPlanned) {
  // Up to a pause planned 0.3 s ahead, with the camera still ringing from a long full-step move
  // (20 mm at 5.83 mm/s, just over): every rule is tried, the last on knots 0.8 s apart, longer
  // than the horizon the policy caps its moves at.
  const PlanStage st = thesis_stage();
  VibrationForecast forecast(VibrationParams{}, kGsdMm);
  const MoveProfile ringing(20.0, st.speed_mm_s.back(), st.accel_mm_s2, st.decel_mm_s2);
  forecast.add_move({-ringing.duration_s(), -1.0, ringing, true});
  const std::vector<PlanLine> lines{{0.0, 0.0}, {0.1, -0.5}, {0.2, -1.0}, {0.3, -1.5}};
  PlanParams params = planned_params();
  params.max_move_s = 0.3;
  const ZPlan plan = plan_z_trajectory(lines, st, params);
  ASSERT_GT(forecast_px(forecast, plan, st, lines.back().t_s), 0.5);
  const ZPlan kept =
      keep_within_vibration_limit(plan, lines, st, params, forecast, 0.0, {0.5, kMicrostepMax, 3});
  EXPECT_EQ(params.vibration_free_move_mm, 0.0);
  EXPECT_EQ(params.knot_period_s, 0.8);
  EXPECT_GE(params.max_move_s, params.knot_period_s);
  // The strictest plan: microstep moves only, none before the command latency.
  for (const auto& m : kept.moves) {
    EXPECT_LE(m.setting, kMicrostepMax);
    EXPECT_GE(m.start_s, params.first_move_s);
  }
}

}  // namespace
}  // namespace lf
