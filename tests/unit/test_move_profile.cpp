// The closed-form move the oracle plans with, against hand-computed durations and against the
// stage model it stands for.
#include <gtest/gtest.h>

#include <cmath>

#include "lf/core/move_profile.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/stage_model.h"

namespace lf::sim {
namespace {

TEST(MoveProfile, TrapezoidDurationByHand) {
  // 9 mm at 5.66 mm/s, 5 up, 10 down: 9/5.66 + 5.66/10 + 5.66/20 = 1.59011 + 0.566 + 0.283.
  const MoveProfile m(9.0, 5.66, 5.0, 10.0);
  EXPECT_NEAR(m.duration_s(), 9.0 / 5.66 + 0.566 + 0.283, 1e-12);
  EXPECT_DOUBLE_EQ(m.peak_speed_mm_s(), 5.66);
  // Speeding up ends at 5.66/5 s, 0.5 * 5 * 1.1320^2 = 3.20356 mm in.
  EXPECT_NEAR(m.position_mm(5.66 / 5.0), 0.5 * 5.66 * 5.66 / 5.0, 1e-12);
  EXPECT_EQ(m.position_mm(-1.0), 0.0);
  EXPECT_EQ(m.position_mm(10.0), 9.0);
}

TEST(MoveProfile, TriangularWhenTooShortToCruise) {
  // 0.5 mm never reaches 5.66 mm/s: v^2 (1/10 + 1/20) = 0.5 -> v = sqrt(10/3) = 1.8257 mm/s, up
  // for v/5 and down for v/10.
  const MoveProfile m(0.5, 5.66, 5.0, 10.0);
  const double v = std::sqrt(10.0 / 3.0);
  EXPECT_NEAR(m.peak_speed_mm_s(), v, 1e-12);
  EXPECT_NEAR(m.duration_s(), v / 5.0 + v / 10.0, 1e-12);
  EXPECT_NEAR(m.position_mm(v / 5.0), 0.5 * v * v / 5.0, 1e-12);
}

TEST(MoveProfile, FollowsTheStageModel) {
  // The Z stage of the twin, setting 1000 and setting 200, over a long and a short move.
  const StageParams z = RigConfig::default_z_stage();
  for (const std::int64_t setting : {1000, 200}) {
    for (const double distance_mm : {9.0, 0.4}) {
      StageModel stage(AxisId::kZ, z);
      stage.command(set_speed(AxisId::kZ, setting), Time{});
      const auto target = z.start_counts + std::llround(distance_mm * z.counts_per_mm);
      stage.command(move_absolute(AxisId::kZ, target), Time{});
      const double v_mm_s = stage.speed_counts_per_s(setting) / z.counts_per_mm;
      const MoveProfile m(static_cast<double>(target - z.start_counts) / z.counts_per_mm, v_mm_s,
                          z.accel_mm_s2, z.decel_mm_s2);
      const double dt = 0.0005;
      double worst_mm = 0.0, t_end = 0.0;
      for (int i = 1; i < 20000; ++i) {
        stage.advance(dt);
        // A step's advance covers [t - dt, t] and moves at the end-of-step speed.
        worst_mm = std::max(worst_mm, std::abs(stage.travel_mm() - m.position_mm(i * dt)));
        if (!stage.moving()) {
          t_end = i * dt;
          break;
        }
      }
      EXPECT_LT(worst_mm, v_mm_s * dt * 1.01) << setting << " " << distance_mm;
      EXPECT_NEAR(t_end, m.duration_s(), 2 * dt) << setting << " " << distance_mm;
    }
  }
}

}  // namespace
}  // namespace lf::sim
