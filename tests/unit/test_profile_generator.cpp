// The `profile` height generator: a measured 1-D profile, straight lines between its points,
// held at the ends, constant across y; and its scene-file form.
#include <gtest/gtest.h>

#include <string>

#include "lf/core/input_error.h"
#include "lf/sim/scene.h"
#include "lf/sim/scene_generators.h"

namespace lf::sim {
namespace {

TEST(ProfileGenerator, InterpolatesLinearlyAndHoldsTheEnds) {
  const ProfileGenerator g{{{0.0, 0.0}, {10.0, 5.0}, {20.0, 5.0}, {20.5, 1.0}}};
  EXPECT_DOUBLE_EQ(profile_height_mm(g, 5.0, 0.0), 2.5);
  EXPECT_DOUBLE_EQ(profile_height_mm(g, 10.0, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(profile_height_mm(g, 15.0, 40.0), 5.0);  // the same for every y
  EXPECT_DOUBLE_EQ(profile_height_mm(g, 20.25, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(profile_height_mm(g, -3.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(profile_height_mm(g, 99.0, -7.0), 1.0);
  EXPECT_DOUBLE_EQ(generator_height_mm(HeightGenerator{g}, 5.0, 0.0), 2.5);
}

std::string scene_with(const std::string& height) {
  return "description: a measured profile\n"
         "scan: {start_x_mm: 0, length_mm: 10}\n"
         "grid: {mm_per_px: 0.5}\n" +
         height +
         "materials: [table]\n"
         "surface: {base: table}\n";
}

TEST(ProfileGenerator, LoadsFromASceneFile) {
  const Scene s = load_scene_from_string(
      scene_with("height: {generator: profile, profile_mm: [[0, 0], [4, 9], [30, 9]]}\n"),
      "p.yaml");
  EXPECT_NEAR(s.height_mm(2.0, 0.0), 4.5, 1e-6);
  EXPECT_NEAR(s.height_mm(20.0, 30.0), 9.0, 1e-6);
  EXPECT_NEAR(s.height_mm(-10.0, 0.0), 0.0, 1e-6);
}

void expect_error(const std::string& height, const std::string& must_mention) {
  try {
    load_scene_from_string(scene_with(height), "p.yaml");
    ADD_FAILURE() << "no error for " << height;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(must_mention), std::string::npos) << e.what();
  }
}

TEST(ProfileGenerator, RejectsBadProfiles) {
  expect_error("height: {generator: profile, profile_mm: [[0, 0]]}\n", "at least two");
  expect_error("height: {generator: profile, profile_mm: [[0, 0], [0, 1]]}\n",
               "p.yaml:4: height.profile_mm[1]: x must increase");
  expect_error("height: {generator: profile, profile_mm: [[0, 0], [1, -1]]}\n",
               "height must be >= 0");
  expect_error("height: {generator: profile, profile_mm: [[0, 0], [1, 1]], seed: 3}\n",
               "height.seed: unknown key");
  expect_error("height: {generator: profile}\n", "height.profile_mm: missing required key");
}

}  // namespace
}  // namespace lf::sim
