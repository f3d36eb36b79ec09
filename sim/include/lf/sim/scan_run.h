#pragma once
// One simulated scan in process, metrics and ground truth kept in memory, no files: what tests,
// benchmarks, sweeps, regression runs and the fidelity checks run. Every metric but the sharpness
// ratio (which needs rendered lines) is the same as `linefocus scan --no-cube` reports.
#include <vector>

#include "lf/core/controller_config.h"
#include "lf/sim/line_record.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"

namespace lf::sim {

struct ScanRun {
  RunResult result;
  RunMetrics metrics;
  std::vector<LineRecord> lines;  ///< empty unless keep_lines
};

/// Runs the controller on the scene. The controller's scan length is the scene's unless
/// controller.scan_length_mm was set to something else than its default; no cube is rendered.
ScanRun run_scan(const Scene& scene, ControllerConfig controller, const RigConfig& rig,
                 SimParams sim, bool keep_lines = true);

/// The speed presets of the command line: normal (X setting 150, 30 ms lines) or high (450,
/// 10 ms lines, the same line pitch on the object).
void apply_scan_speed(bool high, ControllerConfig& controller, RigConfig& rig);

}  // namespace lf::sim
