#pragma once
// The simulator's loop owner: advances the plant at a fixed step, delivers what devices produce
// to the controller through the Session at the time it arrives, and applies the controller's
// commands after their latency. Single-threaded and deterministic given the seed.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lf/runtime/session.h"
#include "lf/sim/line_record.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/scene.h"
#include "lf/sim/z_driver.h"

namespace lf::sim {

struct RunResult {
  ControllerState final_state = ControllerState::kIdle;
  std::string end_reason;
  std::optional<PreRunSummary> prerun;  ///< once the pre-run is over
  double sim_time_s = 0.0;
  std::int64_t lines = 0;
  double max_z_speed_mm_s = 0.0;        ///< during the scan (camera capturing)
  /// The records of the controller and the Z driver, in order (the pre-run and end are above).
  std::vector<Diagnostic> diagnostics;
};

/// progress(phase, fraction of the scan done 0..1), called a few hundred times per run.
using ProgressFn = std::function<void(ControllerState, double)>;

class SimHarness {
 public:
  SimHarness(const Scene& scene, const RigConfig& rig, const SimParams& sim);
  RunResult run(Session& session, LineSink* lines, const ProgressFn& progress = {});
  /// Lets driver ask for the Z stage's moves while the camera captures (the oracle), as ZRequest
  /// inputs to the controller; null for none. The driver must outlive run().
  void set_z_driver(ZDriver* driver) { z_driver_ = driver; }

 private:
  const Scene& scene_;
  RigConfig rig_;
  SimParams sim_;
  ZDriver* z_driver_ = nullptr;
};

}  // namespace lf::sim
