// The Z motion model (durations by hand, the inverse, both step modes) and its estimator on
// synthetic stage tracks of known speeds, ramps, latency and pause, polled and rounded like the
// stage's reports.
#include <gtest/gtest.h>

#include <cmath>

#include "lf/core/calibration_error.h"
#include "lf/core/z_motion_model.h"
#include "lf/core/z_velocity_calibration.h"

namespace lf {
namespace {

ZMotionModel linear_model() {
  ZMotionModel m;
  m.microstep = {{100, 1000}, {600, 6000}};   // 10 counts/s per setting
  m.fullstep = {{700, 7100}, {1000, 10100}};  // 10 per setting, 100 more than micro would give
  m.accel_counts_per_s2 = 10000;
  m.decel_counts_per_s2 = 20000;
  m.latency_s = 0.005;
  m.pause_s = 0.08;
  return m;
}

TEST(ZMotionModel, SpeedsPerStepModeInterpolateAndExtend) {
  const ZMotionModel m = linear_model();
  EXPECT_DOUBLE_EQ(m.counts_per_s(350), 3500);
  EXPECT_DOUBLE_EQ(m.counts_per_s(50), 500);    // extended below the table
  EXPECT_DOUBLE_EQ(m.counts_per_s(601), 6110);  // full steps: 7100 - 99 * 10
  EXPECT_DOUBLE_EQ(m.counts_per_s(850), 8600);
}

TEST(ZMotionModel, DurationsByHand) {
  const ZMotionModel m = linear_model();
  // k = 1/10000 + 1/20000 = 1.5e-4 s^2/count. At 5000 counts/s (setting 500) the ramps need
  // 5000^2 * k / 2 = 1875 counts: 10000 counts take 10000/5000 + 5000 * k / 2 = 2.375 s.
  EXPECT_NEAR(m.profile_s(10000, 500), 2.375, 1e-12);
  EXPECT_NEAR(m.profile_s(-10000, 500), 2.375, 1e-12);
  // 1000 counts never reach 5000 counts/s: a triangle, sqrt(2 * 1000 * k) = sqrt(0.3) s.
  EXPECT_NEAR(m.profile_s(1000, 500), std::sqrt(0.3), 1e-12);
  EXPECT_NEAR(m.arrival_s(10000, 500, false), 2.380, 1e-12);
  EXPECT_NEAR(m.arrival_s(10000, 500, true), 2.460, 1e-12);
}

TEST(ZMotionModel, TheLowestSettingThatArrivesInTime) {
  const ZMotionModel m = linear_model();
  // 10000 counts in 2.38 s: setting 500 exactly (see above); 499 is too slow.
  EXPECT_EQ(m.setting_for_move(10000, 2.380 + 1e-9, false, 50, 1000), 500);
  EXPECT_GT(m.arrival_s(10000, 499, false), 2.380);
  // Impossible: the fastest setting.
  EXPECT_EQ(m.setting_for_move(10000, 0.5, false, 50, 1000), 1000);
  // Plenty of time: the slowest.
  EXPECT_EQ(m.setting_for_move(100, 10.0, false, 50, 1000), 50);
}

// A stage from first principles: after the latency it accelerates at a to v, cruises, and after
// a stop command (plus latency) decelerates at d; a second move command during a move stops it
// at once, it pauses, then starts again from rest (the 8SMC1 as the twin models it).
struct Stage {
  double v, a, d, latency, pause;
};

double position_at(const Stage& s, double t, double t_cmd, double t_stop) {
  // Distance covered t after t_cmd in a move that is stopped at t_stop (absolute times).
  auto run = [&](double tau) {  // accelerating then cruising, tau after motion began
    if (tau <= 0) return 0.0;
    const double ta = s.v / s.a;
    return tau < ta ? 0.5 * s.a * tau * tau : 0.5 * s.a * ta * ta + s.v * (tau - ta);
  };
  const double start = t_cmd + s.latency, brake = t_stop + s.latency;
  if (t <= brake) return run(t - start);
  const double v_brake = std::min(s.v, s.a * (brake - start));
  const double tb = std::min(t - brake, v_brake / s.d);
  return run(brake - start) + v_brake * tb - 0.5 * s.d * tb * tb;
}

ZTimedMove timed_move(const Stage& s, std::int64_t setting, double t_cmd, double run_s,
                      double direction, double p0) {
  ZTimedMove m;
  m.setting = setting;
  m.command_s = t_cmd;
  m.stop_command_s = t_cmd + run_s;
  for (double t = t_cmd - 0.02; t <= m.stop_command_s + s.v / s.d + 0.1; t += 0.02) {
    m.reports.emplace_back(t,
                           std::round(p0 + direction * position_at(s, t, t_cmd, m.stop_command_s)));
  }
  return m;
}

ZTimedMove recommanded_move(const Stage& s, std::int64_t setting, double t_cmd, double run_s,
                            double p0) {
  ZTimedMove m;
  m.setting = setting;
  m.command_s = t_cmd;
  m.recommand_s = t_cmd + run_s;
  m.stop_command_s = m.recommand_s + run_s;
  const double frozen = position_at(s, m.recommand_s + s.latency, t_cmd, 1e9);
  // The second move: from rest at `frozen`, starting latency + pause after the second command.
  const Stage again{s.v, s.a, s.d, s.latency + s.pause, 0.0};
  for (double t = t_cmd - 0.02; t <= m.stop_command_s + s.v / s.d + 0.1; t += 0.02) {
    const double p =
        t <= m.recommand_s + s.latency
            ? position_at(s, t, t_cmd, 1e9)
            : frozen + position_at(again, t, m.recommand_s, m.stop_command_s - s.pause);
    m.reports.emplace_back(t, std::round(p0 + p));
  }
  return m;
}

TEST(ZMotionEstimate, RecoversSpeedsRampsLatencyAndPause) {
  const double a = 15610, d = 31220, latency = 0.005, pause = 0.08;
  std::vector<ZTimedMove> moves;
  std::vector<double> truth;
  double t = 1.0, direction = 1;
  for (std::int64_t setting = 100; setting <= 1000; setting += 100) {
    const double v = 8.911226 * static_cast<double>(setting) + 197.3756;
    truth.push_back(v);
    moves.push_back(timed_move({v, a, d, latency, pause}, setting, t, 2.5, direction, 1e6));
    t += 4;
    direction = -direction;
  }
  const double v500 = 8.911226 * 500 + 197.3756;
  moves.push_back(recommanded_move({v500, a, d, latency, pause}, 500, t, 2.5, 1e6));
  const ZVelocityEstimate e = estimate_z_motion(moves, 600);
  ASSERT_EQ(e.speeds.size(), 10u);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(e.speeds[i].counts_per_s.value, truth[i], 1e-3 * truth[i]) << i;
  }
  EXPECT_NEAR(e.accel_counts_per_s2.value, a, 0.02 * a);
  EXPECT_NEAR(e.decel_counts_per_s2.value, d, 0.03 * d);
  EXPECT_NEAR(e.latency_s.value, latency, 0.002);
  EXPECT_NEAR(e.pause_s.value, pause, 0.005);
  EXPECT_EQ(e.model.microstep.size(), 6u);
  EXPECT_EQ(e.model.fullstep.size(), 4u);
  // The model's durations follow the stage's: 1 and 20 mm (1561 counts/mm) at 100 and 1000.
  for (double mm : {1.0, 20.0}) {
    for (std::size_t i : {0u, 9u}) {
      const double v = truth[i], counts = mm * 1561;
      const double k = 1 / a + 1 / d;
      const double exact =
          counts >= 0.5 * v * v * k ? counts / v + 0.5 * v * k : std::sqrt(2 * counts * k);
      EXPECT_NEAR(e.model.profile_s(counts, static_cast<std::int64_t>(100 * (i + 1))), exact,
                  0.01 * exact);
    }
  }
}

TEST(ZMotionEstimate, AMoveWithoutCruiseIsAnError) {
  // Accelerating for the whole run: there is no constant-speed part to fit.
  std::vector<ZTimedMove> moves;
  for (std::int64_t setting = 100; setting <= 300; setting += 100) {
    const double t_cmd = 1.0 + 0.2 * static_cast<double>(setting);
    moves.push_back(timed_move({9000, 1000, 2000, 0.005, 0.08}, setting, t_cmd, 2.5, 1, 1e6));
  }
  EXPECT_THROW(estimate_z_motion(moves, 600), CalibrationError);
}

}  // namespace
}  // namespace lf
