// The tilted laser against its geometry, the ILD1302's 12-bit output, and its failure modes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lf/sim/laser_model.h"

namespace lf::sim {
namespace {

const double kTilt = 15.0 * std::numbers::pi / 180.0;

Scene scene_from(const std::string& height_yaml, const std::string& extra = "") {
  return load_scene_from_string(
      "description: test scene\n"
      "scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}\n"
      "grid: {mm_per_px: 0.1, x_range_mm: [-30, 80], y_range_mm: [-45, 45]}\n"
      "height:\n" + height_yaml +
          "materials: [paper_white]\n"
          "surface:\n  base: paper_white\n  texture: {amplitude: 0, correlation_mm: 1, seed: 1}\n" +
          extra,
      "test");
}

LaserParams quiet() {
  LaserParams p;
  p.noise_mm = 0;
  p.correlated_noise_mm = 0;
  p.linearity_mm = 0;
  return p;
}

TEST(Ild1302, ConversionMatchesTheThesisLog) {
  // The first arm calibration row of the thesis log: raw 2331 printed as 174.095 mm.
  EXPECT_NEAR(ild1302::distance_from_raw(2331), 174.0947265625, 1e-10);
  EXPECT_EQ(ild1302::raw_from_distance(174.095), 2331);
  // One count is 204/4096 mm.
  EXPECT_NEAR(ild1302::distance_from_raw(41) - ild1302::distance_from_raw(40), 0.0498046875, 1e-12);
}

TEST(LaserModel, FlatSurfaceBelowTheFocalPlane) {
  const Scene s = scene_from("  generator: flat\n  height_mm: 0\n");
  const LaserModel laser(s, quiet());
  // Focal plane 4 mm above the table: the beam runs 4 / cos(15 deg) mm further than the standoff
  // and lands 4 * tan(15 deg) mm behind (towards the camera line) where it crosses the focal plane.
  const SpotReading r = laser.read_spot(10.0, 4.0);
  ASSERT_EQ(r.status, DistanceStatus::kValid);
  // The footprint's reading: off-axis points of an oblique plane triangulate a little off the
  // axis value (a perspective effect of a few hundredths of a mm); the centre ray is exact.
  EXPECT_NEAR(r.distance_mm, 170.0 + 4.0 / std::cos(kTilt), 0.05);
  EXPECT_NEAR(r.spot_x_mm, 10.0 + 13.65 - 4.0 * std::tan(kTilt), 1e-6);
  EXPECT_NEAR(*laser.centre_distance_mm(10.0, 4.0), 170.0 + 4.0 / std::cos(kTilt), 1e-6);
}

TEST(LaserModel, TiltedPlaneCentreRay) {
  // h = 0.2 (x + 20): along the centre ray (ox - t sin, oz - t cos), oz - t cos = 0.2 (ox - t sin
  // + 20), so t = (oz - 0.2 (ox + 20)) / (cos - 0.2 sin).
  const Scene s = scene_from("  generator: plane\n  height_at_start_mm: 0\n  start_x_mm: -20\n"
                             "  rise_mm: 0.2\n  run_mm: 1\n");
  const LaserModel laser(s, quiet());
  const double x_fov = 5.0, z_focal = 15.0;
  const double ox = x_fov + 13.65 + 170 * std::sin(kTilt), oz = z_focal + 170 * std::cos(kTilt);
  const double t = (oz - 0.2 * (ox + 20)) / (std::cos(kTilt) - 0.2 * std::sin(kTilt));
  EXPECT_NEAR(*laser.centre_distance_mm(x_fov, z_focal), t, 1e-4);
}

// The reading on a parabola u -> 50 + k u + h'' u^2 / 2 around the spot, less the reading on its
// tangent plane there: the centroid's shift from curvature alone.
double curvature_shift_mm(double curvature_per_mm, double slope) {
  constexpr int kNx = 1001, kNy = 901;
  constexpr double kX0 = -20, kY0 = -45, kPx = 0.1;
  constexpr double kSpotX = 10.0 + 13.65;  // the spot for the camera line at x = 10
  auto reading = [&](double c) {
    Scene scene;
    std::vector<float> heights(static_cast<std::size_t>(kNx) * kNy);
    for (int j = 0; j < kNy; ++j) {
      for (int i = 0; i < kNx; ++i) {
        const double u = kX0 + i * kPx - kSpotX;
        heights[static_cast<std::size_t>(j) * kNx + i] =
            static_cast<float>(50.0 + slope * u + 0.5 * c * u * u);
      }
    }
    scene.height = HeightField(kNx, kNy, kX0, kY0, kPx, heights);
    scene.scan_length_mm = 40;
    const LaserModel laser(scene, quiet());
    const SpotReading r = laser.read_spot(10.0, 50.0);  // the surface at the focal plane
    EXPECT_EQ(r.status, DistanceStatus::kValid);
    return r.distance_mm;
  };
  return reading(curvature_per_mm) - reading(0.0);
}

TEST(LaserModel, OnACurvedSurfaceTheReadingShiftsByTheFootprintsSpread) {
  // The footprint lies h'' var / 2 off the tangent plane on average. Along the scan the sub-rays
  // sit at u = -1..1 in quarters of the 1/e^2 radius r, weighted exp(-2 u^2): var = 0.2143 r^2
  // across the beam (the continuous Gaussian's r^2 / 4, cut at r), r = 1.105 mm at 170 mm. A
  // beam tilted t onto a slope k stretches it along the scan by 1 / (cos t - k sin t), and a
  // surface dh higher reads dh / (cos t - k sin t) shorter, so the reading is longer by
  // -h'' var / (2 (cos t - k sin t)^3): on the stone's start (h'' -0.25 / mm, slope 0.7) 0.068 mm,
  // which the reference reading there carries into every height after it.
  double sum_w = 0, sum_u2w = 0;
  for (int i = -4; i <= 4; ++i) {
    const double u = 0.25 * i, w = std::exp(-2 * u * u);
    sum_w += w;
    sum_u2w += u * u * w;
  }
  const double var_mm2 = sum_u2w / sum_w * 1.105 * 1.105;
  EXPECT_NEAR(var_mm2 / (1.105 * 1.105), 0.2143, 1e-4);
  for (double slope : {-0.4, 0.0, 0.7}) {
    for (double curvature : {-0.25, 0.15}) {
      const double foreshortening = std::cos(kTilt) - slope * std::sin(kTilt);
      const double expected = -curvature * var_mm2 / (2 * std::pow(foreshortening, 3));
      SCOPED_TRACE(::testing::Message() << "slope " << slope << ", h'' " << curvature);
      // Second order in the footprint: the stretch also varies across it.
      EXPECT_NEAR(curvature_shift_mm(curvature, slope), expected, 0.1 * std::abs(expected));
    }
  }
}

TEST(LaserModel, AveragedOutputIsQuantisedToTwelveBits) {
  const Scene s = scene_from("  generator: flat\n  height_mm: 0\n");
  LaserModel laser(s, quiet());
  std::mt19937_64 rng(1);
  laser.advance_to(time_from_seconds(0.5), 10.0, 1.0, rng);
  const DisplacementSample out = laser.latest();
  ASSERT_TRUE(out.valid());
  const double expected = 170.0 + 1.0 / std::cos(kTilt);
  EXPECT_EQ(out.distance_mm, ild1302::distance_from_raw(ild1302::raw_from_distance(expected)));
  EXPECT_LE(std::abs(out.distance_mm - expected), 0.5 * 204.0 / 4096 + 1e-3);
}

TEST(LaserModel, NothingInRangeIsNoTarget) {
  const Scene s = scene_from("  generator: flat\n  height_mm: 0\n");
  const LaserModel laser(s, quiet());
  // Focal plane 150 mm above the table: 170 + 155 mm is past the 260 mm end of range.
  EXPECT_EQ(laser.read_spot(10.0, 150.0).status, DistanceStatus::kNoTarget);
}

TEST(LaserModel, LampSaturates) {
  const Scene s = scene_from("  generator: flat\n  height_mm: 0\n",
                             "lamps:\n  - {x_mm: 23.65, y_mm: 0, radius_mm: 3, intensity: 5}\n");
  const LaserModel laser(s, quiet());
  EXPECT_EQ(laser.read_spot(10.0, 0.0).status, DistanceStatus::kSaturated);
  EXPECT_EQ(laser.read_spot(40.0, 0.0).status, DistanceStatus::kValid);
}

TEST(LaserModel, WallBetweenSpotAndReceiverOccludes) {
  // With a 40 deg triangulation angle the receiver sits far on the camera side: x = 67.65 -
  // 170 tan(40 deg) cos(15 deg) = -70 mm, 201 mm up, for a spot at 23.65 mm. A 60 mm wall at
  // x 20-22 cuts that line of sight (at x = 21 it is only 5.7 mm up) but not the beam, which comes
  // from the other side.
  const Scene s = scene_from("  generator: block\n  height_mm: 60\n  start_x_mm: 20\n"
                             "  length_mm: 2\n  width_mm: 40\n");
  LaserParams p = quiet();
  p.triangulation_deg = 40;
  const LaserModel laser(s, p);
  EXPECT_EQ(laser.read_spot(10.0, 0.0).status, DistanceStatus::kNoTarget);  // spot at 23.65
  EXPECT_EQ(laser.read_spot(60.0, 0.0).status, DistanceStatus::kValid);  // spot at 73.65, clear
}

}  // namespace
}  // namespace lf::sim
