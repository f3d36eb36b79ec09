// The focus metrics of whole simulated scans (harness + line-quality probe + accumulator) on
// scenes whose answers are known: a flat table in focus, and a board tilted along the scan.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/line_quality_probe.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"

namespace lf {
namespace {

struct ProbedRun {
  sim::RunResult result;
  sim::RunMetrics metrics;
  std::vector<sim::LineRecord> lines;
};

ProbedRun run_none(const std::string& scene_file, bool sharpness) {
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  ControllerConfig controller;
  controller.policy = FocusPolicy::kNone;
  controller.scan_length_mm = scene.scan_length_mm;
  const sim::RigConfig rig;
  sim::SimParams params;
  params.render_cube = false;
  ScanController c(controller);
  Session session(c, nullptr);
  struct Sink final : sim::LineSink {
    sim::MetricsAccumulator acc;
    std::vector<sim::LineRecord> lines;
    void on_line(const sim::LineRecord& r, std::span<const std::uint16_t>) override {
      acc.add(r);
      lines.push_back(r);
    }
  } sink;
  sim::LineQualityProbe probe(scene, rig.camera, sharpness, params.seed, &sink);
  sim::SimHarness harness(scene, rig, params);
  ProbedRun run;
  run.result = harness.run(session, &probe);
  run.metrics = sink.acc.result(0, run.result.max_z_speed_mm_s);
  run.lines = std::move(sink.lines);
  return run;
}

TEST(FocusMetrics, FlatTableInFocusIsPerfect) {
  // Focused on the table at the start, Z never moves in the scan: every pixel of every line is
  // exactly in focus, and the image is as sharp as the all-in-focus rendering of itself.
  const ProbedRun run = run_none("flat.yaml", true);
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  const auto& m = run.metrics;
  EXPECT_GT(m.lines, 500);
  EXPECT_EQ(m.in_dof_track, 1.0);
  EXPECT_EQ(m.in_dof_line, 1.0);
  EXPECT_EQ(m.rms_defocus_mm, 0.0);
  EXPECT_EQ(m.max_defocus_mm, 0.0);
  EXPECT_EQ(m.rms_defocus_line_mm, 0.0);
  EXPECT_EQ(m.longest_out_of_focus_mm, 0.0);
  EXPECT_EQ(m.artifact_lines, 0);
  // Only what rocking the pre-run left can displace the image: far below a pixel.
  EXPECT_LT(m.max_distortion_px, 0.05);
  EXPECT_NEAR(m.sharpness_ratio, 1.0, 1e-3);
}

TEST(FocusMetrics, TiltedBoardGivesTheAnalyticRms) {
  // The board rises 6 mm per 34.65 mm of scan from 20 mm at x = 0, the same across the line; the
  // focal plane stays at 20 mm. Line i is g * x_i out of focus on every pixel, g = 6 / 34.65:
  // RMS = g * sqrt(mean x_i^2), in the DOF while g * x_i <= 2.5, i.e. x_i <= 14.44 mm.
  const ProbedRun run = run_none("tilted_wood.yaml", false);
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  const double g = 6.0 / 34.65;
  double sum_sq = 0.0;
  int in = 0;
  for (const auto& l : run.lines) {
    sum_sq += l.x_mm * l.x_mm;
    in += g * l.x_mm <= 2.5;
  }
  const double n = static_cast<double>(run.lines.size());
  const double rms = g * std::sqrt(sum_sq / n);
  const auto& m = run.metrics;
  EXPECT_NEAR(m.rms_defocus_mm, rms, 1e-3);
  EXPECT_NEAR(m.rms_defocus_line_mm, rms, 1e-3);
  EXPECT_NEAR(m.in_dof_track, in / n, 2.0 / n);
  EXPECT_NEAR(m.in_dof_line, in / n, 2.0 / n);
  // A uniform scan from 0 to L gives g L / sqrt(3): the same to within the start's acceleration.
  EXPECT_NEAR(m.rms_defocus_mm, g * run.lines.back().x_mm / std::sqrt(3.0), 0.02);
  // Out of focus from x = 14.44 mm to the end of the scan.
  EXPECT_NEAR(m.longest_out_of_focus_start_mm, 2.5 / g, 0.1);
}

}  // namespace
}  // namespace lf
