// Run metrics from synthetic lines whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lf/sim/run_metrics.h"

namespace lf::sim {
namespace {

constexpr double kPitchMm = 0.1;
constexpr double kDofMm = 2.5;

// A line at x = i * pitch whose track pixel (and every pixel) is defocus_mm out of focus.
LineRecord line(int i, double defocus_mm) {
  LineRecord r;
  r.line = i;
  r.x_mm = i * kPitchMm;
  r.defocus_mm = defocus_mm;
  r.in_dof = defocus_mm <= kDofMm;
  r.in_dof_line = r.in_dof ? 1.0 : 0.0;
  r.rms_defocus_line_mm = defocus_mm;
  r.max_defocus_line_mm = defocus_mm;
  return r;
}

TEST(RunMetrics, FlatSceneInFocusIsPerfect) {
  MetricsAccumulator acc;
  for (int i = 0; i < 500; ++i) acc.add(line(i, 0.0));
  const RunMetrics m = acc.result(0, 0.0);
  EXPECT_EQ(m.lines, 500);
  EXPECT_EQ(m.in_dof_track, 1.0);
  EXPECT_EQ(m.in_dof_line, 1.0);
  EXPECT_EQ(m.rms_defocus_mm, 0.0);
  EXPECT_EQ(m.max_defocus_mm, 0.0);
  EXPECT_EQ(m.rms_defocus_line_mm, 0.0);
  EXPECT_EQ(m.longest_out_of_focus_mm, 0.0);
  EXPECT_EQ(m.artifact_lines, 0);
  EXPECT_EQ(m.rms_distortion_px, 0.0);
  EXPECT_EQ(m.sharpness_ratio, 0.0);  // not measured
}

TEST(RunMetrics, TiltAlongTrackGivesTheAnalyticRms) {
  // Focal plane held while the surface rises g mm per mm: line i is g * i * pitch out of focus.
  // RMS = g * pitch * sqrt(sum i^2 / n) = g * pitch * sqrt((n - 1)(2n - 1) / 6); the DOF is left
  // at g * x = 2.5, i.e. after line 2.5 / (g * pitch).
  const double g = 0.05;
  const int n = 1000;  // x up to 99.9 mm, defocus up to 4.995 mm
  MetricsAccumulator acc;
  for (int i = 0; i < n; ++i) acc.add(line(i, g * i * kPitchMm));
  const RunMetrics m = acc.result(0, 0.0);
  const double rms = g * kPitchMm * std::sqrt((n - 1.0) * (2.0 * n - 1.0) / 6.0);
  EXPECT_NEAR(m.rms_defocus_mm, rms, 1e-9);
  EXPECT_NEAR(m.rms_defocus_line_mm, rms, 1e-9);
  EXPECT_NEAR(m.max_defocus_mm, g * (n - 1) * kPitchMm, 1e-12);
  // Lines 0..500 are in (defocus 2.5 at line 500 counts as in), 501..999 out: 499 lines, running
  // to the end, so 499 pitches long.
  EXPECT_NEAR(m.in_dof_track, 501.0 / n, 1e-12);
  EXPECT_NEAR(m.longest_out_of_focus_mm, 499 * kPitchMm, 1e-9);
  EXPECT_NEAR(m.longest_out_of_focus_start_mm, 501 * kPitchMm, 1e-9);
}

TEST(RunMetrics, LongestOutOfFocusStretchIsTheLongestRun) {
  // in x10, out x7, in x3, out x5 (to the end): the closed run of 7 is longest.
  MetricsAccumulator acc;
  int i = 0;
  for (int k = 0; k < 10; ++k) acc.add(line(i++, 0.0));
  for (int k = 0; k < 7; ++k) acc.add(line(i++, 4.0));
  for (int k = 0; k < 3; ++k) acc.add(line(i++, 0.0));
  for (int k = 0; k < 5; ++k) acc.add(line(i++, 4.0));
  const RunMetrics m = acc.result(0, 0.0);
  EXPECT_NEAR(m.longest_out_of_focus_mm, 7 * kPitchMm, 1e-12);
  EXPECT_NEAR(m.longest_out_of_focus_start_mm, 10 * kPitchMm, 1e-12);
  EXPECT_NEAR(m.in_dof_track, 13.0 / 25.0, 1e-12);
}

TEST(RunMetrics, JitterAboveHalfAPixelMakesArtifactLines) {
  MetricsAccumulator acc;
  const double offsets_px[] = {0.0, 0.4, 0.6, -0.8, 0.5, -0.49};
  int i = 0;
  for (double o : offsets_px) {
    LineRecord r = line(i++, 0.0);
    r.line_of_sight_offset_px = o;
    r.rms_distortion_px = std::abs(o);
    r.max_distortion_px = std::abs(o);
    acc.add(r);
  }
  const RunMetrics m = acc.result(0, 0.0);
  EXPECT_EQ(m.artifact_lines, 2);  // 0.6 and 0.8; 0.5 is not above the threshold
  EXPECT_DOUBLE_EQ(m.max_jitter_px, 0.8);
  EXPECT_DOUBLE_EQ(m.max_distortion_px, 0.8);
  // RMS over lines of equal pixel count: sqrt(mean of squares).
  const double mean_sq = (0.16 + 0.36 + 0.64 + 0.25 + 0.49 * 0.49) / 6.0;
  EXPECT_NEAR(m.rms_distortion_px, std::sqrt(mean_sq), 1e-12);
}

TEST(RunMetrics, SharpnessRatioIsTheRatioOfSums) {
  MetricsAccumulator acc;
  LineRecord a = line(0, 0.0), b = line(1, 3.0);
  a.sharpness = 90.0;
  a.sharpness_in_focus = 100.0;
  b.sharpness = 10.0;
  b.sharpness_in_focus = 100.0;
  acc.add(a);
  acc.add(b);
  EXPECT_DOUBLE_EQ(acc.result(0, 0.0).sharpness_ratio, 0.5);
}

}  // namespace
}  // namespace lf::sim
