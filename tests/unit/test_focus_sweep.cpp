// The initial focus sweep as a state machine, driven with focus curves whose peak is known.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lf/core/focus_sweep.h"
#include "lf/core/input_error.h"

namespace lf {
namespace {

// Runs the sweep on value(z) until it is done; returns the number of measurements.
template <class Curve>
int drive(FocusSweep& sweep, Curve value) {
  int n = 0;
  while (const auto z = sweep.next_z_mm()) {
    sweep.record(value(*z));
    ++n;
  }
  return n;
}

TEST(FocusSweep, FindsThePeakOfASymmetricCurveBetweenSteps) {
  // A broad peak on a floor, like a gradient measure against defocus: 1 + 4 / (1 + (dz/2.5)^2).
  for (double focus_mm : {-4.93, 0.0, 1.234, 6.1}) {
    FocusSweep sweep(FocusSweepConfig{});
    const int n = drive(sweep, [&](double z) {
      const double d = (z - focus_mm) / 2.5;
      return 1.0 + 4.0 / (1.0 + d * d);
    });
    ASSERT_TRUE(sweep.done());
    EXPECT_EQ(n, static_cast<int>(sweep.curve().size()));
    const FocusPeak p = sweep.peak();
    EXPECT_TRUE(p.interpolated);
    EXPECT_FALSE(p.at_range_edge);
    // The curve is no parabola, and the points about the peak are symmetric only to within one
    // 0.2 mm step: a few hundredths of a mm of bias, far below the 0.2 mm the sweep must reach.
    EXPECT_NEAR(p.z_mm, focus_mm, 0.03) << "focus at " << focus_mm;
  }
}

TEST(FocusSweep, CoarseThenFineAroundTheCoarsePeak) {
  FocusSweepConfig c;
  c.range_low_mm = -2.0;
  c.range_high_mm = 2.0;
  c.coarse_step_mm = 1.0;
  c.fine_step_mm = 0.5;
  c.fine_half_span_mm = 1.0;
  FocusSweep sweep(c);
  // Coarse -2, -1, 0, 1, 2 on an exact parabola peaking at 0.3: the coarse parabola vertex is
  // 0.3, so the fine sweep is -0.7 .. 1.3 in 0.5 steps.
  drive(sweep, [](double z) { return 10.0 - (z - 0.3) * (z - 0.3); });
  const auto& curve = sweep.curve();
  ASSERT_EQ(curve.size(), 10u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(curve[i].phase, SweepPhase::kCoarse);
    EXPECT_DOUBLE_EQ(curve[i].z_mm, -2.0 + i);
  }
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(curve[5 + i].phase, SweepPhase::kFine);
    EXPECT_NEAR(curve[5 + i].z_mm, -0.7 + 0.5 * i, 1e-12);
  }
  EXPECT_NEAR(sweep.peak().z_mm, 0.3, 1e-9);
}

TEST(FocusSweep, FlagsAPeakAtTheEdgeOfTheRange) {
  FocusSweep sweep(FocusSweepConfig{});
  drive(sweep, [](double z) { return z; });  // rising through the whole range
  EXPECT_TRUE(sweep.peak().at_range_edge);
  EXPECT_FALSE(sweep.peak().interpolated);  // a straight line has no maximum
  EXPECT_DOUBLE_EQ(sweep.peak().z_mm, 8.0);  // falls back to the best sample
}

TEST(FocusSweep, RejectsBadConfigAndMisuse) {
  FocusSweepConfig c;
  c.range_low_mm = 3;
  c.range_high_mm = 3;
  EXPECT_THROW(FocusSweep{c}, InputError);
  c = FocusSweepConfig{};
  c.fine_step_mm = 0;
  EXPECT_THROW(FocusSweep{c}, InputError);
  FocusSweep sweep(FocusSweepConfig{});
  EXPECT_THROW(sweep.peak(), std::logic_error);
  drive(sweep, [](double) { return 1.0; });
  EXPECT_THROW(sweep.record(1.0), std::logic_error);
}

TEST(ParabolaPeak, ExactVertexOfAParabola) {
  std::vector<FocusCurvePoint> pts;
  for (int i = 0; i < 7; ++i) {
    const double z = 0.2 * i;
    pts.push_back({SweepPhase::kFine, z, 5.0 - 3.0 * (z - 0.77) * (z - 0.77)});
  }
  ASSERT_TRUE(parabola_peak_z(pts).has_value());
  EXPECT_NEAR(*parabola_peak_z(pts), 0.77, 1e-12);
  // Opening upwards, or a vertex outside the points: none.
  for (auto& p : pts) p.value = -p.value;
  EXPECT_FALSE(parabola_peak_z(pts).has_value());
}

}  // namespace
}  // namespace lf
