// Whole simulated scans, metrics only (no cube, no files): how much faster than real time the twin
// runs. The counter "realtime_x" is simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <string>

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"

namespace {

struct MetricsSink final : lf::sim::LineSink {
  lf::sim::MetricsAccumulator acc;
  void on_line(const lf::sim::LineRecord& r, std::span<const std::uint16_t>) override { acc.add(r); }
};

void scan(benchmark::State& state, const char* scene_file, lf::FocusPolicy policy) {
  const lf::sim::Scene scene = lf::sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  lf::sim::RigConfig rig;
  lf::sim::SimParams params;
  params.render_cube = false;
  double simulated_s = 0;
  for (auto _ : state) {
    lf::ControllerConfig cfg;
    cfg.policy = policy;
    cfg.scan_length_mm = scene.scan_length_mm;
    lf::ScanController controller(cfg);
    lf::Session session(controller, nullptr);
    MetricsSink sink;
    lf::sim::SimHarness harness(scene, rig, params);
    const auto result = harness.run(session, &sink);
    simulated_s += result.sim_time_s;
    benchmark::DoNotOptimize(sink.acc.result(0, 0).in_dof_track);
  }
  state.counters["realtime_x"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

void BM_ScanLegoThesisNoCube(benchmark::State& state) {
  scan(state, "lego.yaml", lf::FocusPolicy::kThesis);
}
BENCHMARK(BM_ScanLegoThesisNoCube)->Unit(benchmark::kMillisecond);

void BM_ScanArmThesisNoCube(benchmark::State& state) {
  scan(state, "arm.yaml", lf::FocusPolicy::kThesis);
}
BENCHMARK(BM_ScanArmThesisNoCube)->Unit(benchmark::kMillisecond);

}  // namespace
