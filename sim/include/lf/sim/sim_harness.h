#pragma once
// The simulator's loop owner: advances the plant at a fixed step, delivers what devices produce
// to the controller through the Session at the time it arrives, and applies the controller's
// commands after their latency. Single-threaded and deterministic given the seed.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lf/runtime/session.h"
#include "lf/sim/focus_camera.h"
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
  /// Ground truth: the focal plane's height (world) when each focus window was read out, and at
  /// the end.
  std::vector<double> window_z_focal_mm;
  double z_focal_final_mm = 0.0;
};

/// progress(phase, fraction of the scan done 0..1), called a few hundred times per run.
using ProgressFn = std::function<void(ControllerState, double)>;

class SimHarness {
 public:
  SimHarness(const Scene& scene, const RigConfig& rig, const SimParams& sim);
  RunResult run(Session& session, LineSink* lines, const ProgressFn& progress = {});
  /// The sessions one after the other on one world, each from its start request to its end, as
  /// an operator runs them on the rig (the initial focus sweep, then the scan): the stages stay
  /// where the last left them and time goes on. Stops after a session that does not end done;
  /// one result per session run. progress is the last session's.
  std::vector<RunResult> run_in_turn(std::span<Session* const> sessions, LineSink* lines,
                                     const ProgressFn& progress = {});
  /// Lets driver ask for the Z stage's moves while the camera captures (the oracle), as ZRequest
  /// inputs to the controller; null for none. The driver must outlive run().
  void set_z_driver(ZDriver* driver) { z_driver_ = driver; }
  /// The camera's focus window for CameraCommand::kCaptureWindow (the initial focus sweep):
  /// which samples of the line and in which channel it reports. Without it such a command is a
  /// defect (std::logic_error).
  void set_focus_window(const FocusImageConfig& image) { focus_window_ = image; }

 private:
  const Scene& scene_;
  RigConfig rig_;
  SimParams sim_;
  ZDriver* z_driver_ = nullptr;
  std::optional<FocusImageConfig> focus_window_;
};

}  // namespace lf::sim
