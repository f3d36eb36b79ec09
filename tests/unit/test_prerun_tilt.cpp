// The pre-run's Z counts per laser mm corrected for a sloped target under the tilted beam, on
// readings computed by ray geometry: a plane of known slope, the camera moved down in Z at the
// start (the pairs) and back along X (the surface map).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lf/core/prerun_tilt.h"

namespace lf {
namespace {

constexpr double kTiltDeg = 15.0, kOffsetMm = 13.65, kZCountsPerMm = 1561.0, kRefMm = 170.0;

struct Readings {
  std::vector<DistancePositionPair> pairs;
  std::vector<BackMoveReading> back_move;
};

// The surface z = slope * x (scan frame; 0 at the camera line's start, where the focal plane is
// at 0). The beam passes the focal plane kOffsetMm ahead of the camera line and leans back
// towards it going down; its reading there is kRefMm.
Readings plane_readings(double slope, double noise_mm, unsigned seed) {
  const double t = kTiltDeg * std::numbers::pi / 180;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_mm > 0 ? noise_mm : 1.0);
  auto reading = [&](double scan_mm, double focal_mm) {
    // Along the beam from its focal-plane point (scan + offset, focal): x = x0 - s sin, z = f - s
    // cos.
    const double x0 = scan_mm + kOffsetMm;
    const double s = (focal_mm - slope * x0) / (std::cos(t) - slope * std::sin(t));
    return kRefMm + s + (noise_mm > 0 ? noise_mm * noise(rng) : 0.0);
  };
  Readings r;
  // Z down 8000 counts (higher counts move the camera down) and back, at X's start.
  for (int i = 0; i <= 40; ++i) {
    const std::int64_t z = 1000000 + (i <= 20 ? i : 40 - i) * 400;
    r.pairs.push_back({reading(0.0, -static_cast<double>(z - 1000000) / kZCountsPerMm), z});
  }
  for (int j = 0; j <= 60; ++j) r.back_move.push_back({-0.2 * j, reading(-0.2 * j, 0.0)});
  return r;
}

double flat_truth() { return kZCountsPerMm * std::cos(kTiltDeg * std::numbers::pi / 180); }

TEST(PrerunTilt, APlaneSlopeIsTakenOutExactly) {
  for (double slope : {-0.306, -0.15, 0.2}) {
    const Readings r = plane_readings(slope, 0.0, 1);
    const double raw = std::abs(fit_counts_per_mm(r.pairs)->slope);
    // Uncorrected, the fit reads (1 - slope tan(tilt)) times the flat value.
    EXPECT_NEAR(raw, flat_truth() * (1 - slope * std::tan(kTiltDeg * std::numbers::pi / 180)),
                1e-6 * raw);
    const auto c = tilt_corrected_counts_per_mm(r.pairs, r.back_move, kRefMm, kOffsetMm, kTiltDeg);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->surface_slope.value, slope, 1e-9);
    EXPECT_NEAR(c->counts_per_mm.value, flat_truth(), 1e-6 * flat_truth()) << slope;
  }
}

TEST(PrerunTilt, AFlatTargetIsLeftAlone) {
  const Readings r = plane_readings(0.0, 0.0, 1);
  const auto c = tilt_corrected_counts_per_mm(r.pairs, r.back_move, kRefMm, kOffsetMm, kTiltDeg);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->counts_per_mm.value, std::abs(fit_counts_per_mm(r.pairs)->slope), 1e-9);
}

TEST(PrerunTilt, NoisyReadingsOfTheArmsSlope) {
  // The arm's 17 deg: +8.2 % uncorrected; 0.02 mm of noise leaves well under 1 %.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Readings r = plane_readings(-0.3057, 0.02, seed);
    const auto c = tilt_corrected_counts_per_mm(r.pairs, r.back_move, kRefMm, kOffsetMm, kTiltDeg);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->counts_per_mm.value, flat_truth(), 0.01 * flat_truth()) << "seed " << seed;
    EXPECT_GT(c->counts_per_mm.uncertainty, 0.0);
  }
}

TEST(PrerunTilt, TooFewReadingsGiveNothing) {
  Readings r = plane_readings(-0.3, 0.0, 1);
  r.back_move.resize(2);
  EXPECT_FALSE(tilt_corrected_counts_per_mm(r.pairs, r.back_move, kRefMm, kOffsetMm, kTiltDeg));
}

}  // namespace
}  // namespace lf
