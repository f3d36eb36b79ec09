// What one controller input costs the planned policies, over whole simulated scans: the mean and
// the worst time of ScanController::handle() per input. On the rig the laser delivers a reading
// every 1.33 ms (ILD1302 at 750 Hz), so a handle() slower than that makes the controller fall
// behind its inputs. The counters are wall-clock microseconds of the handle() calls alone (the
// twin's own work between them is not counted); mean_us and worst_us over the benchmark's scans.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "lf/core/scan_controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/scan_run.h"
#include "lf/sim/sim_harness.h"
#include "sim_run.h"

namespace {

/// Times every handle() of the controller it wraps.
class TimedController final : public lf::Controller {
 public:
  explicit TimedController(lf::Controller& inner) : inner_(inner) {}
  lf::Output handle(const lf::Input& input) override {
    const auto t0 = std::chrono::steady_clock::now();
    lf::Output out = inner_.handle(input);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    total_us += us;
    worst_us = std::max(worst_us, us);
    ++inputs;
    return out;
  }
  lf::ControllerState state() const override { return inner_.state(); }
  double total_us = 0.0, worst_us = 0.0;
  long long inputs = 0;

 private:
  lf::Controller& inner_;
};

struct NoLines final : lf::sim::LineSink {
  void on_line(const lf::sim::LineRecord&, std::span<const std::uint16_t>) override {}
};

void planned_handle(benchmark::State& state, const char* scene_file, lf::FocusPolicy policy,
                    bool high_speed) {
  const lf::sim::Scene scene =
      lf::sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  lf::sim::RigConfig rig;
  // Calibrated for the twin, as after 'linefocus calibrate all': without the calibrated pause
  // no move is ever cut short, and the search that weighs cutting it is not exercised.
  lf::ControllerConfig cfg = lf::test::believing_the_twin(rig);
  cfg.policy = policy;
  cfg.scan_length_mm = scene.scan_length_mm;
  lf::sim::apply_scan_speed(high_speed, cfg, rig);
  double total_us = 0.0, worst_us = 0.0;
  long long inputs = 0;
  for (auto _ : state) {
    lf::ScanController controller(cfg);
    TimedController timed(controller);
    lf::Session session(timed, nullptr);
    lf::sim::SimParams params;
    params.render_cube = false;
    lf::sim::SimHarness harness(scene, rig, params);
    NoLines lines;
    const lf::sim::RunResult result = harness.run(session, &lines);
    benchmark::DoNotOptimize(result.lines);
    total_us += timed.total_us;
    worst_us = std::max(worst_us, timed.worst_us);
    inputs += timed.inputs;
  }
  state.counters["mean_us"] = total_us / static_cast<double>(std::max(inputs, 1LL));
  state.counters["worst_us"] = worst_us;
  state.counters["inputs"] = static_cast<double>(inputs);
}

#define LF_PLANNED_HANDLE(name, scene, policy, high)                                       \
  void name(benchmark::State& state) { planned_handle(state, scene, policy, high); }      \
  BENCHMARK(name)->Unit(benchmark::kMillisecond)->Iterations(1)

LF_PLANNED_HANDLE(BM_PlannedHandleArmNormal, "arm.yaml", lf::FocusPolicy::kPlanned, false);
LF_PLANNED_HANDLE(BM_PlannedHandleArmHigh, "arm.yaml", lf::FocusPolicy::kPlanned, true);
LF_PLANNED_HANDLE(BM_PlannedHandleLegoNormal, "lego.yaml", lf::FocusPolicy::kPlanned, false);
LF_PLANNED_HANDLE(BM_PlannedHandleLegoHigh, "lego.yaml", lf::FocusPolicy::kPlanned, true);
LF_PLANNED_HANDLE(BM_PlannedHandleStoneNormal, "stone.yaml", lf::FocusPolicy::kPlanned, false);
LF_PLANNED_HANDLE(BM_PlannedHandleStoneHigh, "stone.yaml", lf::FocusPolicy::kPlanned, true);
LF_PLANNED_HANDLE(BM_PlannedHandleWoodNormal, "tilted_wood.yaml", lf::FocusPolicy::kPlanned,
                  false);
LF_PLANNED_HANDLE(BM_PlannedHandleWoodHigh, "tilted_wood.yaml", lf::FocusPolicy::kPlanned, true);
LF_PLANNED_HANDLE(BM_PlannedHandlePauseLegoHigh, "lego.yaml", lf::FocusPolicy::kPauseAndAdjust,
                  true);
LF_PLANNED_HANDLE(BM_PlannedHandlePauseStoneHigh, "stone.yaml", lf::FocusPolicy::kPauseAndAdjust,
                  true);

}  // namespace
