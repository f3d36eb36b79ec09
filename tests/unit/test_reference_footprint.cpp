// The reference's footprint bias: the closed form by hand, the quadratic fit on exact readings of
// known surfaces, and the refusals. The twin's laser model is held to the same closed form in
// test_laser_model.cpp (OnACurvedSurfaceTheReadingShiftsByTheFootprintsSpread).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "lf/core/reference_footprint.h"

namespace lf {
namespace {

constexpr double kTiltDeg = 15.0;
constexpr double kOffsetMm = 13.65;
constexpr double kReferenceMm = 170.0;

// The exact reading for the camera line at scan_mm on a surface h(u) given relative to the
// focal plane, u measured from the reference spot (at scan -offset): the axis point at reading d
// lies at u = scan + offset - (d - 170) sin t, height -(d - 170) cos t. Bisection on d.
double axis_reading_mm(double scan_mm, const std::function<double(double)>& h) {
  const double t = kTiltDeg * std::numbers::pi / 180.0;
  auto gap = [&](double d) {
    const double u = scan_mm + kOffsetMm - (d - kReferenceMm) * std::sin(t);
    return -(d - kReferenceMm) * std::cos(t) - h(u);
  };
  double lo = kReferenceMm - 20, hi = kReferenceMm + 20;  // gap(lo) > 0 > gap(hi)
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The pre-run's readings: the camera line from -offset + 2.6 back to -offset - 2.6 and forward
// again, every 0.2 mm (normal speed).
std::vector<BackMoveReading> survey(const std::function<double(double)>& h) {
  std::vector<BackMoveReading> out;
  for (int i = 0; i <= 26; ++i) {
    const double scan = -kOffsetMm + 2.6 - 0.2 * i;
    out.push_back({scan, axis_reading_mm(scan, h)});
  }
  for (int i = 0; i <= 13; ++i) {
    const double scan = -kOffsetMm - 2.6 + 0.2 * i;
    out.push_back({scan, axis_reading_mm(scan, h)});
  }
  return out;
}

TEST(FootprintBias, IsTheClosedFormWorkedByHand) {
  // h'' = -0.2 / mm on a slope of 0.5, r = 1.105 mm: cos 15 - 0.5 sin 15 = 0.836516, cubed
  // 0.585360; 0.2 * 1.105^2 / (8 * 0.585360) = 0.052148 mm.
  EXPECT_NEAR(footprint_bias_mm(-0.2, 0.5, kTiltDeg, 1.105), 0.052148, 1e-6);
  // Vertical beam, no slope: 0.2 * 1.105^2 / 8 = 0.030526 mm; convex the other way round.
  EXPECT_NEAR(footprint_bias_mm(0.2, 0.0, 0.0, 1.105), -0.030526, 1e-6);
  EXPECT_EQ(footprint_bias_mm(0.0, 0.7, kTiltDeg, 1.105), 0.0);
}

TEST(ReferenceFootprint, RecoversTheCurvatureSlopeAndDistanceOfAParabola) {
  // 0.3 mm below the focal plane at the reference spot, rising 0.5 per mm, h'' = -0.2 / mm.
  auto h = [](double u) { return -0.3 + 0.5 * u - 0.1 * u * u; };
  const auto f = reference_footprint(survey(h), kReferenceMm, 0.0, kOffsetMm, kTiltDeg, 1.105);
  ASSERT_TRUE(f.rejected.empty()) << f.rejected;
  EXPECT_NEAR(f.curvature_per_mm, -0.2, 1e-6);
  EXPECT_NEAR(f.slope, 0.5, 1e-6);
  EXPECT_LT(f.residual_mm, 1e-6);
  // 0.3 mm lower on the axis: 0.3 / cos 15 = 0.310583 mm further.
  EXPECT_NEAR(f.distance_mm, kReferenceMm + 0.310583, 1e-6);
  EXPECT_NEAR(f.bias_mm, 0.052148, 1e-6);
  // Readings spaced 0.2 mm over +-2.5 mm of spot, both legs on the near side: about 37.
  EXPECT_GT(f.readings, 30u);
}

TEST(ReferenceFootprint, AnEdgeBesideTheReferenceSpotIsNotCorrectedFor) {
  // A 1 mm step up 1 mm after the reference spot: no quadratic goes through it.
  auto h = [](double u) { return u > 1.0 ? 1.0 : 0.0; };
  const auto f = reference_footprint(survey(h), kReferenceMm, 0.0, kOffsetMm, kTiltDeg, 1.105);
  EXPECT_FALSE(f.rejected.empty());
  EXPECT_NE(f.rejected.find("scatter"), std::string::npos) << f.rejected;
  EXPECT_EQ(f.bias_mm, 0.0);
}

TEST(ReferenceFootprint, ReadingsOnOneSideOnlyAreNotEnough) {
  auto h = [](double u) { return -0.1 * u * u; };
  std::vector<BackMoveReading> after_only;
  for (const auto& r : survey(h)) {
    if (r.scan_mm > -kOffsetMm + 0.6) after_only.push_back(r);
  }
  const auto f = reference_footprint(after_only, kReferenceMm, 0.0, kOffsetMm, kTiltDeg, 1.105);
  EXPECT_NE(f.rejected.find("too few"), std::string::npos) << f.rejected;
  EXPECT_EQ(f.bias_mm, 0.0);
}

TEST(ReferenceFootprint, ABiasPastTheLimitIsNotCorrectedFor) {
  // h'' = -0.2 / mm on a level surface: 0.2 * 1.105^2 / (8 cos^3 15) = 0.033871 mm, past a
  // limit of 0.03 mm and within one of 0.04 mm.
  auto h = [](double u) { return -0.1 * u * u; };
  ReferenceFootprintParams params;
  params.max_bias_mm = 0.03;
  const auto f =
      reference_footprint(survey(h), kReferenceMm, 0.0, kOffsetMm, kTiltDeg, 1.105, params);
  EXPECT_NE(f.rejected.find("curved"), std::string::npos) << f.rejected;
  EXPECT_EQ(f.bias_mm, 0.0);
  params.max_bias_mm = 0.04;
  const auto g =
      reference_footprint(survey(h), kReferenceMm, 0.0, kOffsetMm, kTiltDeg, 1.105, params);
  ASSERT_TRUE(g.rejected.empty()) << g.rejected;
  EXPECT_NEAR(g.bias_mm, 0.033871, 1e-6);
}

}  // namespace
}  // namespace lf
