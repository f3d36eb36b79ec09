// The rocking mode against the closed forms of a damped oscillator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lf/core/vibration_model.h"

namespace lf::sim {
namespace {

TEST(VibrationModel, ConstantAccelerationGivesTheStaticDeflection) {
  VibrationParams p;
  p.damping = 0.5;  // settles quickly
  p.accel_gain = 2.0;
  VibrationModel v(p);
  for (int i = 0; i < 20000; ++i) v.advance(0.0005, 10.0, 0.0, false);
  // q = -gain * a / w^2.
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  EXPECT_NEAR(v.offset_mm(), -2.0 * 10.0 / (w * w), 1e-6);
}

TEST(VibrationModel, ResonantRippleReachesItsSteadyAmplitude) {
  VibrationParams p;
  p.damping = 0.05;
  p.accel_gain = 0.0;
  p.ripple_gain = 1.0;
  p.ripple_speed_mm_s = 3.0;
  VibrationModel v(p);
  const double w = 2 * std::numbers::pi * p.frequency_hz;
  // Driven at resonance with force F = 1 * (5 - 3): amplitude F / (2 zeta w^2). 10 time constants
  // (1 / (zeta w) = 0.32 s), then the peak over one more period.
  double peak = 0;
  for (int i = 0; i < 8000; ++i) v.advance(0.0005, 0.0, 5.0, true);
  for (int i = 0; i < 200; ++i) {
    v.advance(0.0005, 0.0, 5.0, true);
    peak = std::max(peak, std::abs(v.offset_mm()));
  }
  EXPECT_NEAR(peak, 2.0 / (2 * 0.05 * w * w), 0.02 * 2.0 / (2 * 0.05 * w * w));
}

TEST(VibrationModel, NoRippleInMicrostepModeOrBelowTheThreshold) {
  VibrationParams p;
  p.accel_gain = 0.0;
  VibrationModel micro(p), slow(p);
  for (int i = 0; i < 4000; ++i) {
    micro.advance(0.0005, 0.0, 5.0, false);
    slow.advance(0.0005, 0.0, p.ripple_speed_mm_s - 0.1, true);
  }
  EXPECT_EQ(micro.offset_mm(), 0.0);
  EXPECT_EQ(slow.offset_mm(), 0.0);
}

}  // namespace
}  // namespace lf::sim
