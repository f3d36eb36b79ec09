#pragma once
// Runs the initial focus sweep (lf/core/focus_sweep_procedure.h) on the twin through the sim
// harness, like any procedure: the Z stage model moves the camera to each height the sweep asks
// for, the twin's camera captures frames of the focus window there at the scan's start position,
// and the procedure turns their mean into a focus value. Ground truth (the focal plane and the
// surface under the focus window) is recorded, never given to the procedure.
#include <cstdint>
#include <optional>
#include <vector>

#include "lf/core/focus_measures.h"
#include "lf/core/focus_sweep.h"
#include "lf/core/focus_sweep_procedure.h"
#include "lf/runtime/session.h"
#include "lf/sim/focus_camera.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/scene.h"

namespace lf::sim {

struct FocusSweepRunConfig {
  FocusSweepConfig sweep;
  FocusMeasure measure = FocusMeasure::kTenengrad;
  FocusImageConfig image;
  /// Frames captured and averaged at each height (the camera is still: they see the same line).
  int lines_per_step = 20;
  std::int64_t z_speed_setting = 400;
  /// Z counts per mm the sweep converts heights with: the controller's belief (the thesis's
  /// flat-table calibration), not the twin's truth. The peak is found and reached in the same
  /// counts, so an error here only scales the printed heights.
  double z_counts_per_mm = 1555.0;
  /// The operator's choice (thesis 7.1 step 7: "click on what you consider the focus peak"):
  /// a height on the curve's axis that replaces the found peak.
  std::optional<double> pick_z_mm;
};

struct FocusSweepRunResult {
  std::vector<FocusCurvePoint> curve;
  std::vector<double> curve_z_focal_mm;  ///< truth: focal plane height at each curve point
  FocusPeak peak;
  double chosen_z_mm = 0.0;         ///< the peak, or the pick
  double z_focal_start_mm = 0.0;    ///< truth, world heights
  double z_focal_final_mm = 0.0;
  double true_focus_mm = 0.0;       ///< surface height under the window's centre
  double sim_time_s = 0.0;
  double error_mm() const { return z_focal_final_mm - true_focus_mm; }
};

/// The procedure's configuration for a run configured so.
FocusSweepProcedureConfig focus_procedure_config(const FocusSweepRunConfig& config);

/// The camera starts with its focal plane rig.focus_offset_mm above the surface under the laser
/// track at the scan start (as a scan would) and looks at the scan's start line; events (may be
/// null) records the procedure's inputs and outputs. Throws std::runtime_error with the
/// procedure's reason when it fails (Z at a travel end, say).
FocusSweepRunResult run_focus_sweep(const Scene& scene, const RigConfig& rig, SimParams sim,
                                    const FocusSweepRunConfig& config, EventSink* events = nullptr);

}  // namespace lf::sim
