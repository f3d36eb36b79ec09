#pragma once
// The twin's true parameters: what the rig really is. The controller never sees these; it
// learns them by calibration (or believes the values in its CalibrationBelief).
#include <cstdint>

#include "lf/sim/camera_params.h"
#include "lf/sim/laser_model.h"
#include "lf/sim/stage_model.h"
#include "lf/core/vibration_model.h"

namespace lf::sim {

struct TimingParams {
  double command_latency_s = 0.005;  ///< controller -> stage (USB round trip)
  double tick_jitter_s = 0.0;        ///< each timer tick fires up to this much late (uniform)
};

/// Defaults: docs/rig.md and docs/physics.md section 5.
struct RigConfig {
  StageParams x = default_x_stage();
  StageParams z = default_z_stage();
  LaserParams laser;
  CameraParams camera;
  VibrationParams vibration;
  TimingParams timing;
  /// Focal plane height at the start relative to the surface under the camera line (0: the
  /// initial focusing put the first line in focus).
  double focus_offset_mm = 0.0;

  static StageParams default_x_stage();
  static StageParams default_z_stage();
};

struct SimParams {
  double dt_s = 0.0005;
  std::uint64_t seed = 1;
  double max_time_s = 1800.0;  ///< a run that is not done by then is a runtime failure
  bool render_cube = true;
};

}  // namespace lf::sim
