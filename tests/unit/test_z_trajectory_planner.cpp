// The Z trajectory planner (given the true surface, the oracle's) on surfaces whose best focus
// trajectory can be worked out by hand: ramps within and beyond the stage's speed, and steps.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "lf/core/z_trajectory_planner.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/stage_model.h"

namespace lf::sim {
namespace {

constexpr double kLineS = 0.03;  // normal-speed frame period
constexpr double kDofMm = 2.5;

// The twin's Z stage (its ramps and its true speed for settings 50..1000).
PlanStage z_stage(double z0_mm) {
  const StageParams p = RigConfig::default_z_stage();
  const StageModel model(AxisId::kZ, p);
  PlanStage s;
  s.z0_mm = z0_mm;
  s.accel_mm_s2 = p.accel_mm_s2;
  s.decel_mm_s2 = p.decel_mm_s2;
  s.setting_min = 50;
  for (std::int64_t setting = 50; setting <= 1000; ++setting) {
    s.speed_mm_s.push_back(model.speed_counts_per_s(setting) / p.counts_per_mm);
  }
  return s;
}

std::vector<PlanLine> lines_of(const std::function<double(double)>& surface_mm, double end_s) {
  std::vector<PlanLine> out;
  for (int i = 0; i * kLineS <= end_s; ++i) out.push_back({i * kLineS, surface_mm(i * kLineS)});
  return out;
}

PlanParams params() {
  PlanParams p;
  p.dof_mm = kDofMm;
  return p;
}

struct Outcome {
  int out_lines = 0;
  double first_out_s = -1, last_out_s = -1;
  double rms_mm = 0;
};

// Scores the plan on the lines with planned_focal_mm, independently of the planner's own sums.
Outcome score(const ZPlan& plan, const PlanStage& stage, const std::vector<PlanLine>& lines) {
  Outcome o;
  double sq = 0;
  for (const auto& l : lines) {
    const double d = std::abs(planned_focal_mm(plan, stage, l.t_s) - l.surface_mm);
    sq += d * d;
    if (d > kDofMm) {
      ++o.out_lines;
      if (o.first_out_s < 0) o.first_out_s = l.t_s;
      o.last_out_s = l.t_s;
    }
  }
  o.rms_mm = std::sqrt(sq / static_cast<double>(lines.size()));
  return o;
}

TEST(ZTrajectoryPlanner, RampWithinTheSpeedLimitIsFollowedEverywhere) {
  // 1 mm/s, inside the 0.4..5.8 mm/s of settings 50..1000: slow moves track it; the only errors
  // are the lag while the stage speeds up from rest, at most v^2 / 2a, and the 0.05 mm z grid.
  const auto lines = lines_of([](double t) { return 10.0 + 1.0 * t; }, 20.0);
  const PlanStage stage = z_stage(10.0);
  const ZPlan plan = plan_z_trajectory(lines, stage, params());
  const Outcome o = score(plan, stage, lines);
  EXPECT_EQ(plan.out_of_dof_lines, 0);
  EXPECT_EQ(o.out_lines, 0);
  EXPECT_LT(o.rms_mm, 1.0 / (2 * stage.accel_mm_s2) + 0.05);
  EXPECT_NEAR(std::sqrt(plan.sum_sq_defocus_mm2 / static_cast<double>(lines.size())), o.rms_mm,
              1e-9);
}

TEST(ZTrajectoryPlanner, RampBeyondTheSpeedLimitMissesOnlyWhatSpeedForces) {
  // The surface climbs 20 mm at R = 10 mm/s from t = 5 s; the stage tops out at V = 5.66 mm/s.
  // Best (by hand): reach the top of the DOF (e = z - surface = +2.5) at full speed as the ramp
  // starts; e then falls at R - V and leaves the DOF after 2 dof / (R - V); the stage, still at V,
  // re-enters the DOF of the top level when z = 20 - 2.5, (20 - 2 dof) / V after the ramp start.
  // Speeding up (3.2 mm) and slowing down (1.6 mm) fit inside the DOF band on either side.
  const auto lines =
      lines_of([](double t) { return t < 5 ? 0.0 : (t < 7 ? 10.0 * (t - 5) : 20.0); }, 14.0);
  const PlanStage stage = z_stage(0.0);
  const double v = stage.speed_mm_s.back();
  const double out_s = (20.0 - 2 * kDofMm) / v - 2 * kDofMm / (10.0 - v);
  const ZPlan plan = plan_z_trajectory(lines, stage, params());
  const Outcome o = score(plan, stage, lines);
  EXPECT_EQ(o.out_lines, plan.out_of_dof_lines);
  EXPECT_GE(o.out_lines, std::floor(out_s / kLineS) - 1);  // cannot beat the speed limit
  EXPECT_LE(o.out_lines, std::ceil(out_s / kLineS) + 4);   // the knot grid costs a few lines
}

TEST(ZTrajectoryPlanner, StepIsCrossedAtFullSpeedCentredOnTheEdge) {
  // 9 mm up at t = 5 s. The focal plane must cross the 4 mm between the two DOF bands; at full
  // speed that is (9 - 2 dof) / V out of focus. Which lines are lost does not change their
  // number, the RMS does: it is least with the crossing centred on the edge, so the move starts
  // before the edge by more than half the crossing.
  const auto lines = lines_of([](double t) { return t < 5 ? 0.0 : 9.0; }, 12.0);
  const PlanStage stage = z_stage(0.0);
  const double crossing_s = (9.0 - 2 * kDofMm) / stage.speed_mm_s.back();
  const ZPlan plan = plan_z_trajectory(lines, stage, params());
  const Outcome o = score(plan, stage, lines);
  EXPECT_GE(o.out_lines, std::floor(crossing_s / kLineS) - 1);
  EXPECT_LE(o.out_lines, std::ceil(crossing_s / kLineS) + 3);
  // Move starts lie on the 0.1 s knot grid: centred to within a knot period and a line.
  EXPECT_NEAR(0.5 * (o.first_out_s + o.last_out_s), 5.0, 0.1 + kLineS);
  bool started_early = false;
  for (const auto& m : plan.moves) {
    if (m.target_mm > 4.5) {
      started_early = m.start_s < 5.0 - 0.5 * crossing_s;
      break;
    }
  }
  EXPECT_TRUE(started_early);
}

TEST(ZTrajectoryPlanner, StepCentringSharpensWithAFinerKnotGrid) {
  // The same step on a 0.02 s grid: the crossing is centred to within that and a line.
  const auto lines = lines_of([](double t) { return t < 5 ? 0.0 : 9.0; }, 8.0);
  const PlanStage stage = z_stage(0.0);
  PlanParams fine = params();
  fine.knot_period_s = 0.02;
  fine.max_move_s = 3.0;
  const ZPlan plan = plan_z_trajectory(lines, stage, fine);
  const Outcome o = score(plan, stage, lines);
  EXPECT_NEAR(0.5 * (o.first_out_s + o.last_out_s), 5.0, 0.02 + kLineS);
  // A finer grid contains the coarse grid's plans (0.1 = 5 x 0.02), so it is never worse.
  const ZPlan coarse = plan_z_trajectory(lines, stage, params());
  EXPECT_LE(plan.out_of_dof_lines, coarse.out_of_dof_lines);
}

TEST(ZTrajectoryPlanner, DropIsCrossedAtFullSpeedToo) {
  // 18 mm down (the lego structure's end): (18 - 2 dof) / V out of focus, slowing down at 10.
  const auto lines = lines_of([](double t) { return t < 5 ? 18.0 : 0.0; }, 12.0);
  const PlanStage stage = z_stage(18.0);
  const double crossing_s = (18.0 - 2 * kDofMm) / stage.speed_mm_s.back();
  const ZPlan plan = plan_z_trajectory(lines, stage, params());
  const Outcome o = score(plan, stage, lines);
  EXPECT_GE(o.out_lines, std::floor(crossing_s / kLineS) - 1);
  EXPECT_LE(o.out_lines, std::ceil(crossing_s / kLineS) + 3);
  EXPECT_NEAR(0.5 * (o.first_out_s + o.last_out_s), 5.0, 0.1 + kLineS);
}

TEST(ZTrajectoryPlanner, NoVibrationArtifactsKeepsLongMovesInMicrostepMode) {
  const auto lines = lines_of([](double t) { return t < 5 ? 0.0 : 9.0; }, 12.0);
  const PlanStage stage = z_stage(0.0);
  PlanParams quiet = params();
  quiet.no_vibration_artifacts = true;
  const ZPlan plan = plan_z_trajectory(lines, stage, quiet);
  double z = stage.z0_mm;
  for (const auto& m : plan.moves) {
    if (std::abs(m.target_mm - z) > quiet.vibration_free_move_mm) {
      EXPECT_LE(m.setting, quiet.vibration_above_setting) << m.start_s;
    }
    z = m.target_mm;
  }
  // Slower than full speed, but no worse than one crossing at setting 600.
  const double v600 = stage.speed_mm_s[600 - 50];
  const Outcome o = score(plan, stage, lines);
  EXPECT_GT(o.out_lines, score(plan_z_trajectory(lines, stage, params()), stage, lines).out_lines);
  EXPECT_LE(o.out_lines, std::ceil((9.0 - 2 * kDofMm) / v600 / kLineS) + 3);
}

TEST(ZTrajectoryPlanner, DropTooCloseToTheEndIsNotChased) {
  // A 20 mm drop 1 s before the end: crossing the 15 mm between the two DOF bands takes 2.6 s at
  // the top speed (5.8 mm/s), so no line after the drop can be brought into focus, and every line
  // before it can: the best plan loses exactly the lines after the drop. Lower RMS then comes
  // from setting off for the table once the top is no longer in view, and being cut off by the
  // end of the plan: the last line is nearer to focus than at the top.
  const auto lines = lines_of([](double t) { return t < 5 ? 0.0 : -20.0; }, 6.0);
  const PlanStage stage = z_stage(0.0);
  const ZPlan plan = plan_z_trajectory(lines, stage, params());
  const Outcome o = score(plan, stage, lines);
  int after_drop = 0;
  for (const auto& l : lines) after_drop += l.t_s >= 5.0;
  EXPECT_EQ(o.out_lines, after_drop);
  EXPECT_EQ(o.first_out_s, lines[lines.size() - static_cast<std::size_t>(after_drop)].t_s);
  EXPECT_LT(planned_focal_mm(plan, stage, lines.back().t_s), -kDofMm);
}

TEST(ZTrajectoryPlanner, ACostPerMissedLineTradesALineForDefocusOnlyAtThatPrice) {
  // A flat surface with one line on a 4.7 mm spike. Keeping that line in focus takes a detour to
  // 2.2-2.5 mm and back, which defocuses the lines around it; staying put loses it, at a sum of
  // squares of 4.7^2 and nothing else. The strict planner makes the detour; with a cost per miss
  // the planner gives the line up when that cost plus 4.7^2 is below the detour's sum of squares,
  // and otherwise makes the same detour.
  const auto lines = lines_of([](double t) { return std::abs(t - 1.5) < 0.01 ? 4.7 : 0.0; }, 3.0);
  const PlanStage stage = z_stage(0.0);
  const auto sum_sq = [&](const ZPlan& plan) {
    double sq = 0;
    for (const auto& l : lines) {
      const double d = planned_focal_mm(plan, stage, l.t_s) - l.surface_mm;
      sq += d * d;
    }
    return sq;
  };
  const ZPlan strict = plan_z_trajectory(lines, stage, params());
  ASSERT_EQ(score(strict, stage, lines).out_lines, 0);
  const double detour_mm2 = sum_sq(strict);
  const double stay_mm2 = 4.7 * 4.7;
  ASSERT_GT(detour_mm2, stay_mm2);
  for (const double miss_cost_mm2 : {0.5 * (detour_mm2 - stay_mm2), 2.0 * detour_mm2}) {
    SCOPED_TRACE(miss_cost_mm2);
    PlanParams weighted = params();
    weighted.miss_cost_mm2 = miss_cost_mm2;
    const ZPlan plan = plan_z_trajectory(lines, stage, weighted);
    if (miss_cost_mm2 + stay_mm2 < detour_mm2) {
      // Staying put is one plan with one miss: the best of them defocuses no more.
      EXPECT_EQ(score(plan, stage, lines).out_lines, 1);
      EXPECT_LE(sum_sq(plan), stay_mm2 + 1e-9);
    } else {
      EXPECT_EQ(score(plan, stage, lines).out_lines, 0);
      EXPECT_NEAR(sum_sq(plan), detour_mm2, 1e-9);
    }
  }
}

TEST(ZTrajectoryPlanner, StaysInsideTheTravel) {
  // The stage may not rise above 5 mm: the 9 mm level (in focus from 6.5) is out of reach, so
  // every line from the edge on is lost, and nothing before it need be.
  const auto lines = lines_of([](double t) { return t < 5 ? 0.0 : 9.0; }, 8.0);
  PlanStage stage = z_stage(0.0);
  stage.z_max_mm = 5.0;
  const ZPlan plan = plan_z_trajectory(lines, stage, params());
  const Outcome o = score(plan, stage, lines);
  int after_edge = 0;
  for (const auto& l : lines) after_edge += l.t_s >= 5.0;
  EXPECT_EQ(o.out_lines, after_edge);
  for (const auto& m : plan.moves) EXPECT_LE(m.target_mm, 5.0);
}

}  // namespace
}  // namespace lf::sim
