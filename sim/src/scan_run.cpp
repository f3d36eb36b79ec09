#include "lf/sim/scan_run.h"

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"

namespace lf::sim {
namespace {

class CollectingSink final : public LineSink {
 public:
  explicit CollectingSink(bool keep) : keep_(keep) {}
  void on_line(const LineRecord& r, std::span<const std::uint16_t>) override {
    acc.add(r);
    if (keep_) lines.push_back(r);
  }
  MetricsAccumulator acc;
  std::vector<LineRecord> lines;

 private:
  bool keep_;
};

}  // namespace

ScanRun run_scan(const Scene& scene, ControllerConfig controller, const RigConfig& rig,
                 SimParams sim, bool keep_lines) {
  if (controller.scan_length_mm == ControllerConfig{}.scan_length_mm) {
    controller.scan_length_mm = scene.scan_length_mm;
  }
  sim.render_cube = false;
  ScanController c(controller);
  Session session(c, nullptr);
  CollectingSink sink(keep_lines);
  SimHarness harness(scene, rig, sim);
  ScanRun run;
  run.result = harness.run(session, &sink);
  run.metrics = sink.acc.result(run.result.diagnostics, run.result.max_z_speed_mm_s);
  run.lines = std::move(sink.lines);
  return run;
}

void apply_scan_speed(bool high, ControllerConfig& controller, RigConfig& rig) {
  controller.scan_speed_setting = high ? 450 : 150;
  rig.camera.frame_period_s = high ? 0.010 : 0.030;
}

}  // namespace lf::sim
