// Per-pixel defocus and distortion of one line against closed-form sums.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "lf/sim/line_defocus.h"

namespace lf::sim {
namespace {

constexpr int kPixels = 1600;
constexpr int kAxis = kPixels / 2;

// Mean of q^2 over q = -m .. m-1 (the pixel offsets from the axis of an even line of 2m pixels):
// (2 * sum_{1}^{m-1} q^2 + m^2) / 2m, with sum_{1}^{n} q^2 = n(n+1)(2n+1)/6.
double mean_square_offset_px2(int m) {
  const double n = m - 1.0;
  return (2.0 * n * (n + 1.0) * (2.0 * n + 1.0) / 6.0 + double(m) * m) / (2.0 * m);
}

TEST(LineDefocus, FlatLineInFocusIsPerfect) {
  const std::vector<float> surface(kPixels, 12.5f);
  const LineDefocus d = measure_line_defocus(surface, 12.5, CameraParams{}, 0.0);
  EXPECT_EQ(d.in_dof_fraction, 1.0);
  EXPECT_EQ(d.rms_defocus_mm, 0.0);
  EXPECT_EQ(d.max_defocus_mm, 0.0);
  EXPECT_EQ(d.rms_distortion_px, 0.0);
  EXPECT_EQ(d.max_distortion_px, 0.0);
}

TEST(LineDefocus, TiltAcrossTrackGivesTheAnalyticRms) {
  // Surface rises g mm per mm across the line, focal plane on the axis pixel: pixel p is
  // g * (p - axis) * gsd out of focus. With g * gsd = dof / 400.5 exactly the pixels with
  // |p - axis| <= 400 are in the DOF: 801 of 1600.
  const CameraParams cam;
  const double mm_per_px = cam.dof_mm / 400.5;
  std::vector<float> surface(kPixels);
  for (int p = 0; p < kPixels; ++p) surface[p] = static_cast<float>((p - kAxis) * mm_per_px);
  const LineDefocus d = measure_line_defocus(surface, 0.0, cam, 0.0);
  EXPECT_DOUBLE_EQ(d.in_dof_fraction, 801.0 / 1600.0);
  EXPECT_NEAR(d.rms_defocus_mm, mm_per_px * std::sqrt(mean_square_offset_px2(kAxis)), 1e-5);
  EXPECT_NEAR(d.max_defocus_mm, kAxis * mm_per_px, 1e-5);  // pixel 0
}

TEST(LineDefocus, SurfaceBelowFocusShrinksTheLineByTheMagnification) {
  // Everything 3 mm below the focal plane: object distance 303 instead of 300 mm, the image is
  // scaled by 300/303, so pixel p moves (p - axis) * (300/303 - 1); pixel 0 by 800 * 3/303.
  const CameraParams cam;  // focus distance 300 mm
  const std::vector<float> surface(kPixels, -3.0f);
  const LineDefocus d = measure_line_defocus(surface, 0.0, cam, 0.0);
  const double scale = 300.0 / 303.0 - 1.0;
  EXPECT_EQ(d.in_dof_fraction, 0.0);  // 3 mm > 2.5 mm everywhere
  EXPECT_NEAR(d.rms_defocus_mm, 3.0, 1e-12);
  EXPECT_NEAR(d.max_distortion_px, 800.0 * 3.0 / 303.0, 1e-9);
  EXPECT_NEAR(d.rms_distortion_px, std::abs(scale) * std::sqrt(mean_square_offset_px2(kAxis)),
              1e-9);
}

TEST(LineDefocus, LineOfSightOffsetAddsAlongTrack) {
  const CameraParams cam;
  const std::vector<float> in_focus(kPixels, 0.0f);
  const LineDefocus d = measure_line_defocus(in_focus, 0.0, cam, -0.7);
  EXPECT_NEAR(d.rms_distortion_px, 0.7, 1e-12);
  EXPECT_NEAR(d.max_distortion_px, 0.7, 1e-12);
  // With the magnification shift too, the two parts add as a vector: at pixel 0, 3 mm low.
  const std::vector<float> low(kPixels, -3.0f);
  const LineDefocus both = measure_line_defocus(low, 0.0, cam, 0.7);
  EXPECT_NEAR(both.max_distortion_px, std::hypot(0.7, 800.0 * 3.0 / 303.0), 1e-9);
}

TEST(LineDefocus, RejectsAnEmptyLineAndASurfaceAtTheCamera) {
  const CameraParams cam;
  EXPECT_THROW(measure_line_defocus({}, 0.0, cam, 0.0), std::invalid_argument);
  const std::vector<float> touching(4, 300.0f);
  EXPECT_THROW(measure_line_defocus(touching, 0.0, cam, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim
