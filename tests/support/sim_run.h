#pragma once
// One simulated scan of a scene file from scenes/, in process (see lf/sim/scan_run.h), and a
// controller calibrated for the twin.
#include <string>

#include "lf/sim/calibration_truth.h"
#include "lf/sim/scan_run.h"

namespace lf::test {

/// A controller that believes the twin's true calibration (what 'linefocus calibrate all' finds
/// to within 0.5 %, tests/integration/test_calibration.cpp): a test then compares policies, not
/// calibrations.
inline ControllerConfig believing_the_twin(const sim::RigConfig& rig) {
  const sim::CalibrationTruth t = sim::calibration_truth(rig);
  ControllerConfig c;
  CalibrationBelief& b = c.calibration;
  b.x_counts_per_mm = t.x_counts_per_mm;
  b.laser_offset_mm = t.laser_offset_mm;
  b.laser_tilt_deg = t.laser_tilt_deg;
  b.laser_delay_s = t.laser_delay_s;
  b.z_speed_counts_per_s = t.z_speed_counts_per_s;
  b.z_accel_counts_per_s2 = t.z_accel_counts_per_s2;
  b.z_decel_counts_per_s2 = t.z_decel_counts_per_s2;
  b.z_latency_s = t.z_latency_s;
  b.z_pause_s = t.z_pause_s;
  return c;
}

inline sim::ScanRun simulate(const std::string& scene_file, FocusPolicy policy,
                             bool high_speed = false, std::uint64_t seed = 1,
                             sim::RigConfig rig = {}, ControllerConfig controller = {}) {
  const sim::Scene scene = sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/" + scene_file);
  controller.policy = policy;
  sim::apply_scan_speed(high_speed, controller, rig);
  sim::SimParams params;
  params.seed = seed;
  return sim::run_scan(scene, controller, rig, params);
}

}  // namespace lf::test
