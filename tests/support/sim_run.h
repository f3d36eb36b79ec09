#pragma once
// Runs one simulated scan in process and returns its metrics (no files written).
#include <string>

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"

namespace lf::test {

struct SimRun {
  sim::RunResult result;
  sim::RunMetrics metrics;
  std::vector<sim::LineRecord> lines;
};

inline SimRun simulate(const std::string& scene_file, FocusPolicy policy,
                       std::int64_t scan_speed_setting = 150, std::uint64_t seed = 1,
                       sim::RigConfig rig = {}, ControllerConfig controller = {}) {
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  controller.policy = policy;
  controller.scan_speed_setting = scan_speed_setting;
  controller.scan_length_mm = scene.scan_length_mm;
  if (scan_speed_setting == 450) rig.camera.frame_period_s = 0.010;
  sim::SimParams params;
  params.seed = seed;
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
  sim::SimHarness harness(scene, rig, params);
  SimRun run;
  run.result = harness.run(session, &sink);
  std::int64_t adjustments = 0;
  for (const auto& d : run.result.diagnostics) adjustments += d.name == "refocus";
  run.metrics = sink.acc.result(adjustments, run.result.max_z_speed_mm_s);
  run.lines = std::move(sink.lines);
  return run;
}

}  // namespace lf::test
