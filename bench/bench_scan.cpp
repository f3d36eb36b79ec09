// Whole simulated scans, metrics only (no cube, no files): how much faster than real time the twin
// runs. The counter "realtime_x" is simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <string>

#include "lf/sim/scan_run.h"

namespace {

void scan(benchmark::State& state, const char* scene_file, lf::FocusPolicy policy) {
  const lf::sim::Scene scene =
      lf::sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  lf::ControllerConfig cfg;
  cfg.policy = policy;
  double simulated_s = 0;
  for (auto _ : state) {
    const auto run = lf::sim::run_scan(scene, cfg, lf::sim::RigConfig{}, lf::sim::SimParams{}, false);
    simulated_s += run.result.sim_time_s;
    benchmark::DoNotOptimize(run.metrics.in_dof_track);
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
