#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "lf/sim/scene.h"
#include "lf/sim/scene_generators.h"

namespace lf::sim {
namespace {

std::string scene_path(const std::string& file) {
  return std::string(LF_SOURCE_DIR) + "/scenes/" + file;
}

TEST(SceneGenerators, FlatIsConstant) {
  const FlatGenerator g{3.5};
  EXPECT_EQ(flat_height_mm(g, 0.0, 0.0), 3.5);
  EXPECT_EQ(generator_height_mm(HeightGenerator{g}, -40.0, 17.0), 3.5);
}

TEST(SceneGenerators, PlaneRisesByRiseOverRun) {
  const PlaneGenerator g{0.0, 20.0, 6.0, 34.65};
  // 6 / 34.65 = 0.17316017 mm per mm.
  EXPECT_NEAR(plane_height_mm(g, 10.0, 0.0), 21.7316017, 1e-6);
  EXPECT_NEAR(plane_height_mm(g, 34.65, 5.0), 26.0, 1e-12);
  const double slope = (plane_height_mm(g, 25.0, 0.0) - plane_height_mm(g, 5.0, 0.0)) / 20.0;
  EXPECT_NEAR(slope, 0.17316017, 1e-7);
  EXPECT_EQ(plane_height_mm(g, -500.0, 0.0), 0.0);  // never below the table
}

TEST(SceneGenerators, BlockInsideAndOutside) {
  const BlockGenerator g{10.0, 50.0, 30.0, 0.0, 12.0};
  EXPECT_EQ(block_height_mm(g, 9.9, 0.0), 0.0);
  EXPECT_EQ(block_height_mm(g, 10.0, 0.0), 12.0);
  EXPECT_EQ(block_height_mm(g, 59.9, 14.9), 12.0);
  // Both ends and sides are the top's, so that on a height grid the top spans all of it (a grid
  // sample's coordinate may be a rounding error past the end).
  EXPECT_EQ(block_height_mm(g, 60.0, 0.0), 12.0);
  EXPECT_EQ(block_height_mm(g, 60.0 + 1e-9, 15.0), 12.0);
  EXPECT_EQ(block_height_mm(g, 60.1, 0.0), 0.0);
  EXPECT_EQ(block_height_mm(g, 30.0, 15.1), 0.0);
}

// A lego structure at x 15-63, first step 16 mm (studs at x 19, 27), second 32 mm (studs at
// x 35, 43, 51, 59), 32 mm wide centred on y = 0 (studs at y -12, -4, 4, 12).
LegoGenerator thesis_lego() {
  LegoGenerator g;
  g.start_x_mm = 15.0;
  g.length_mm = 48.0;
  g.first_step_length_mm = 16.0;
  return g;
}

TEST(SceneGenerators, LegoTableStepsAndStuds) {
  const LegoGenerator g = thesis_lego();
  EXPECT_EQ(lego_height_mm(g, 10.0, 0.0), 0.0);   // table before
  EXPECT_EQ(lego_height_mm(g, 70.0, 0.0), 0.0);   // table after
  EXPECT_EQ(lego_height_mm(g, 20.0, 17.0), 0.0);  // beside the structure
  // Between studs: (23, 0) is 4 mm from the nearest centre in x and y, 5.66 mm > 2.4 mm radius.
  EXPECT_EQ(lego_height_mm(g, 23.0, 0.0), 9.0);
  EXPECT_EQ(lego_height_mm(g, 39.0, 0.0), 18.0);
  // On studs: 9 + 1.8 and 18 + 1.8.
  EXPECT_NEAR(lego_height_mm(g, 19.0, 4.0), 10.8, 1e-12);
  EXPECT_NEAR(lego_height_mm(g, 21.0, 4.0), 10.8, 1e-12);  // 2.0 mm from the centre: on it
  EXPECT_EQ(lego_height_mm(g, 21.6, 4.0), 9.0);            // 2.6 mm: just off it
  EXPECT_NEAR(lego_height_mm(g, 35.0, -12.0), 19.8, 1e-12);
  EXPECT_NEAR(lego_height_mm(g, 59.0, 12.0), 19.8, 1e-12);
}

TEST(SceneGenerators, ArmSlopeAndCylinder) {
  ArmGenerator g;
  g.height_at_start_mm = 88.0;
  const double slope = (arm_height_mm(g, 20.0, 0.0) - arm_height_mm(g, 60.0, 0.0)) / 40.0;
  EXPECT_NEAR(slope, std::tan(17.0 * std::numbers::pi / 180.0), 1e-9);
  // 20 mm off the axis of a 35 mm cylinder: 35 - sqrt(35^2 - 20^2) = 6.27719 mm lower.
  EXPECT_NEAR(arm_height_mm(g, 0.0, 0.0) - arm_height_mm(g, 0.0, 20.0), 6.27719, 1e-5);
  EXPECT_EQ(arm_height_mm(g, 0.0, 36.0), 0.0);  // past the arm's side: the table
}

TEST(SceneGenerators, ArmFeaturesAreGaussiansWithFwhmWidth) {
  ArmGenerator plain;
  ArmGenerator g;
  g.features = {{50.0, 0.0, 2.0, 6.0}, {30.0, 5.0, -1.5, 4.0}};
  EXPECT_NEAR(arm_height_mm(g, 50.0, 0.0) - arm_height_mm(plain, 50.0, 0.0), 2.0, 1e-6);
  EXPECT_NEAR(arm_height_mm(g, 53.0, 0.0) - arm_height_mm(plain, 53.0, 0.0), 1.0,
              1e-6);  // half max
  EXPECT_NEAR(arm_height_mm(g, 30.0, 5.0) - arm_height_mm(plain, 30.0, 5.0), -1.5, 1e-6);
}

TEST(SceneGenerators, ArmFileSlopesAt17Degrees) {
  const Scene s = load_scene(scene_path("arm.yaml"));
  // Between x = 10 and 50 the wound (x >= 65) adds nothing.
  const double slope = (s.height_mm(10.0, s.track_y_mm) - s.height_mm(50.0, s.track_y_mm)) / 40.0;
  EXPECT_NEAR(slope, std::tan(17.0 * std::numbers::pi / 180.0), 0.01);
  // The lift over the scan: 140 mm * tan 17 deg = 42.8 mm.
  const double drop = s.height_mm(0.0, 0.0) - s.height_mm(140.0, 0.0);
  EXPECT_NEAR(drop, 42.8, 1.0);
  // The bump near x = 88 stands above the line through its surroundings.
  const double line_88 = 0.5 * (s.height_mm(80.0, 0.0) + s.height_mm(96.0, 0.0));
  EXPECT_GT(s.height_mm(88.0, 0.0), line_88 + 1.0);
}

TEST(SceneGenerators, StoneFileMatchesThesisF10) {
  const Scene s = load_scene(scene_path("stone.yaml"));
  auto h = [&](double dx) { return s.height_mm(s.scan_start_x_mm + dx, s.track_y_mm); };
  const double h0 = h(0.0);
  EXPECT_GE(std::abs(h(12.3) - h0), 2.5);
  EXPECT_LE(std::abs(h(12.3) - h0), 4.5);
  EXPECT_LT(std::abs(h(30.0) - h0), 1.5);
  EXPECT_GE(std::abs(h(47.0) - h0), 9.0);
  EXPECT_LE(std::abs(h(47.0) - h0), 14.0);
  EXPECT_NEAR(h(52.0), 0.0, 1e-9);  // the table
  double worst_first_half = 0.0;
  for (double dx = 0.0; dx <= 25.0; dx += 0.1)
    worst_first_half = std::max(worst_first_half, std::abs(h(dx) - h0));
  EXPECT_GE(worst_first_half, 2.5);
  EXPECT_LE(worst_first_half, 4.5);
  EXPECT_GT(s.height.max_height_mm(), 22.0);  // "about 25 mm tall"
  EXPECT_LT(s.height.max_height_mm(), 28.0);
}

TEST(SceneGenerators, MonotoneCubicThroughPointsWithoutOvershoot) {
  const std::vector<std::pair<double, double>> line{{0.0, 1.0}, {2.0, 2.0}, {5.0, 3.5}};
  EXPECT_NEAR(monotone_cubic(line, 1.0), 1.5, 1e-12);  // collinear data: the line itself
  EXPECT_NEAR(monotone_cubic(line, 4.0), 3.0, 1e-12);
  const std::vector<std::pair<double, double>> hill{{0.0, 0.0}, {1.0, 1.0}, {2.0, 1.0}, {3.0, 0.0}};
  EXPECT_EQ(monotone_cubic(hill, 1.0), 1.0);
  EXPECT_EQ(monotone_cubic(hill, -1.0), 0.0);  // held at the end value
  for (double x = 0.0; x <= 3.0; x += 0.01) EXPECT_LE(monotone_cubic(hill, x), 1.0 + 1e-12);
}

TEST(SceneGenerators, ValueNoiseIsBoundedSmoothAndSeeded) {
  double min = 1.0, max = -1.0, sum = 0.0;
  int n = 0;
  for (double x = 0.0; x < 100.0; x += 0.37) {
    for (double y = 0.0; y < 100.0; y += 0.41) {
      const double v = value_noise(x, y, 2.0, 5);
      min = std::min(min, v);
      max = std::max(max, v);
      sum += v;
      ++n;
    }
  }
  EXPECT_GE(min, -1.0);
  EXPECT_LE(max, 1.0);
  EXPECT_LT(min, -0.5);  // it does vary over ~2500 lattice cells
  EXPECT_GT(max, 0.5);
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  // Continuous: a 1 um step moves it by far less than its range.
  EXPECT_NEAR(value_noise(3.3, 4.4, 2.0, 5), value_noise(3.301, 4.4, 2.0, 5), 0.01);
  EXPECT_EQ(value_noise(3.3, 4.4, 2.0, 5), value_noise(3.3, 4.4, 2.0, 5));
  EXPECT_NE(value_noise(3.3, 4.4, 2.0, 5), value_noise(3.3, 4.4, 2.0, 6));
}

TEST(SceneGenerators, LoadingTwiceGivesBitIdenticalGrids) {
  const Scene a = load_scene(scene_path("stone.yaml"));
  const Scene b = load_scene(scene_path("stone.yaml"));
  EXPECT_TRUE(a.height.heights_mm() == b.height.heights_mm());
}

}  // namespace
}  // namespace lf::sim
