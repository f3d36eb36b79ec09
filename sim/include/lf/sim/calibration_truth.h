#pragma once
// What the calibrations should find on the twin: its true parameters in the controller's units.
// Tests and `linefocus calibrate` compare estimates against these; the controller never sees them.
#include <array>
#include <cstdint>

#include "lf/core/controller.h"
#include "lf/runtime/session.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/scene.h"
#include "lf/sim/sim_harness.h"

namespace lf::sim {

struct CalibrationTruth {
  double x_counts_per_mm = 0.0;
  double laser_offset_mm = 0.0;
  double laser_tilt_deg = 0.0;
  /// The sensor's averaging delays a reading by half its window, and the spot is evaluated at
  /// footprint_rate_hz and held in between (half a period more): approximate, a model property.
  double laser_delay_s = 0.0;
  double z_counts_per_mm = 0.0;  ///< per real mm
  /// What the pre-run reads on a flat table: counts per real mm * cos(tilt).
  double z_counts_per_laser_mm_flat = 0.0;
  std::array<double, 10> z_speed_counts_per_s{};  ///< at lf::kZSpeedSettings
  double z_accel_counts_per_s2 = 0.0, z_decel_counts_per_s2 = 0.0;
  double z_latency_s = 0.0, z_pause_s = 0.0;
};

CalibrationTruth calibration_truth(const RigConfig& rig);

/// How long the twin's Z stage takes for a rest-to-rest move of distance_mm at a setting,
/// from the moment the command reaches it.
double true_z_move_s(const RigConfig& rig, double distance_mm, std::int64_t setting);

/// Runs a calibration procedure (or any controller) on the twin until it is done or faults;
/// events (may be null) records every input and output, as a scan's event log does.
RunResult run_procedure(const Scene& scene, Controller& procedure, const RigConfig& rig,
                        SimParams sim, EventSink* events = nullptr);

}  // namespace lf::sim
