// Whole simulated scans, metrics only (no cube, no files): how much faster than real time the twin
// runs. The counter "realtime_x" is simulated seconds per wall second. The thesis method costs
// little; `planned` plans again every 0.5 s, and while a move runs weighs cutting it short, so its
// scans are measured too, with the controller calibrated for the twin (as after 'linefocus
// calibrate all'): without a calibration no move is cut short.
#include <benchmark/benchmark.h>

#include <string>

#include "lf/sim/scan_run.h"
#include "sim_run.h"

namespace {

void scan(benchmark::State& state, const char* scene_file, lf::FocusPolicy policy,
          bool calibrated = false) {
  const lf::sim::Scene scene =
      lf::sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  lf::ControllerConfig cfg;
  if (calibrated) cfg = lf::test::believing_the_twin(lf::sim::RigConfig{});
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

void BM_ScanArmPlannedCalibratedNoCube(benchmark::State& state) {
  scan(state, "arm.yaml", lf::FocusPolicy::kPlanned, true);
}
BENCHMARK(BM_ScanArmPlannedCalibratedNoCube)->Unit(benchmark::kMillisecond);

void BM_ScanStonePlannedCalibratedNoCube(benchmark::State& state) {
  scan(state, "stone.yaml", lf::FocusPolicy::kPlanned, true);
}
BENCHMARK(BM_ScanStonePlannedCalibratedNoCube)->Unit(benchmark::kMillisecond);

}  // namespace
