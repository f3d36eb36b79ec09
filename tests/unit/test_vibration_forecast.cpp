// The vibration forecast on a case solved by hand: a stage accelerating from rest at a constant
// rate shakes a lightly damped mode to twice its static deflection (the undamped step response).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lf/core/vibration_forecast.h"

namespace lf {
namespace {

VibrationParams no_ripple() {
  VibrationParams p;
  p.frequency_hz = 10.0;
  p.damping = 0.003;
  p.accel_gain = 0.3;
  p.ripple_gain = 0.0;
  return p;
}

TEST(VibrationForecast, AccelerationStepPeaksAtTwiceTheStaticDeflection) {
  const VibrationParams p = no_ripple();
  VibrationForecast forecast(p, 1.0);  // 1 mm per pixel: the forecast reads in mm
  // 10 mm/s^2 for a second (cruise 10 mm/s), far longer than the 0.1 s period.
  const std::vector<TimedMove> move{{0.0, 1.0, MoveProfile(100.0, 10.0, 10.0, 10.0), false}};
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  const double static_mm = p.accel_gain * 10.0 / (w * w);
  const double peak = forecast.peak_px(move, 0.0, 0.5);
  EXPECT_NEAR(peak, 2.0 * static_mm, 0.05 * 2.0 * static_mm);
}

TEST(VibrationForecast, AtRestAndUndrivenTheForecastIsZero) {
  const VibrationForecast forecast(no_ripple(), 0.055);
  EXPECT_EQ(forecast.peak_px({}, 2.0, 5.0), 0.0);
}

TEST(VibrationForecast, ASwingLeftByAPastMoveAddsToTheForecast) {
  // After a move the mode keeps swinging; a forecast with no new move still reports it.
  const VibrationParams p = no_ripple();
  VibrationForecast forecast(p, 1.0);
  // A 0.89 s triangle: 2 mm at 10 mm/s^2, over by t = 1 s.
  forecast.add_move({0.0, 1.0, MoveProfile(2.0, 10.0, 10.0, 10.0), false});
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  const double static_mm = p.accel_gain * 10.0 / (w * w);
  const double left = forecast.peak_px({}, 1.0, 1.5);
  EXPECT_GT(left, 0.1 * static_mm);
  // At most its three kicks added up: +a, -2a at the peak, +a at the stop = 4 static deflections.
  EXPECT_LT(left, 4.0 * static_mm);
  // It decays at the mode's damping: by e after 1 / (zeta w) = 5.3 s.
  EXPECT_NEAR(forecast.peak_px({}, 1.0 + 1.0 / (p.damping * w), 1.5), left / std::exp(1.0),
              1e-9 * left);
}

TEST(VibrationForecast, AnInstantStopLeavesTheSwingOfAnImpulse) {
  // The speed falling from v to 0 at once is an impulse of the acceleration: the mode's rate
  // jumps by accel_gain * v, which leaves a free swing of amplitude accel_gain * v / w.
  const VibrationParams p = no_ripple();
  VibrationForecast forecast(p, 1.0);
  forecast.add_stop(2.0, 3.5);
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  const double expected_mm = p.accel_gain * 3.5 / w;  // 0.0167 mm
  EXPECT_NEAR(forecast.swing_px(2.0), expected_mm, 0.01 * expected_mm);
  EXPECT_NEAR(forecast.peak_px({}, 2.0, 2.5), expected_mm, 0.01 * expected_mm);
  // Then it decays at the mode's damping.
  EXPECT_NEAR(forecast.swing_px(2.0 + 1.0 / (p.damping * w)), expected_mm / std::exp(1.0),
              0.01 * expected_mm);
}

}  // namespace
}  // namespace lf
