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
  const std::vector<TimedMove> none;
  forecast.advance_to(0.0, none);
  // 10 mm/s^2 for a second (cruise 10 mm/s), far longer than the 0.1 s period.
  const std::vector<TimedMove> move{{0.0, 1.0, MoveProfile(100.0, 10.0, 10.0, 10.0), false}};
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  const double static_mm = p.accel_gain * 10.0 / (w * w);
  const double peak = forecast.peak_px(none, move, 0.5);
  EXPECT_NEAR(peak, 2.0 * static_mm, 0.05 * 2.0 * static_mm);
}

TEST(VibrationForecast, AtRestAndUndrivenTheForecastIsZero) {
  VibrationForecast forecast(no_ripple(), 0.055);
  const std::vector<TimedMove> none;
  forecast.advance_to(0.0, none);
  forecast.advance_to(2.0, none);
  EXPECT_EQ(forecast.peak_px(none, none, 5.0), 0.0);
}

TEST(VibrationForecast, ASwingLeftByAPastMoveAddsToTheForecast) {
  // After a move the mode keeps swinging; a forecast with no new move still reports it.
  const VibrationParams p = no_ripple();
  VibrationForecast forecast(p, 1.0);
  const std::vector<TimedMove> past{{0.0, 1.0, MoveProfile(2.0, 10.0, 10.0, 10.0), false}};
  forecast.advance_to(0.0, past);
  forecast.advance_to(1.0, past);  // the move (a 0.89 s triangle: 2 mm at 10 mm/s^2) is over
  const std::vector<TimedMove> none;
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  const double static_mm = p.accel_gain * 10.0 / (w * w);
  const double left = forecast.peak_px(past, none, 1.5);
  EXPECT_GT(left, 0.1 * static_mm);
  // At most its three kicks added up: +a, -2a at the peak, +a at the stop = 4 static deflections.
  EXPECT_LT(left, 4.0 * static_mm);
}

}  // namespace
}  // namespace lf
