#pragma once
// One simulated scan of a scene file from scenes/, in process (see lf/sim/scan_run.h), and a
// controller calibrated for the twin.
#include <fstream>
#include <iterator>
#include <stdexcept>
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
  b.z_counts_per_mm = t.z_counts_per_mm;
  b.laser_delay_s = t.laser_delay_s;
  b.z_speed_counts_per_s = t.z_speed_counts_per_s;
  b.z_accel_counts_per_s2 = t.z_accel_counts_per_s2;
  b.z_decel_counts_per_s2 = t.z_decel_counts_per_s2;
  b.z_latency_s = t.z_latency_s;
  b.z_pause_s = t.z_pause_s;
  return c;
}

/// scenes/lego.yaml with other step heights, the structure starting at start_x_mm instead of 19.
inline sim::Scene lego_with_steps(double first_step_mm, double second_step_mm,
                                  double start_x_mm = 19.0) {
  std::ifstream in(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto set = [&](const std::string& from, double value) {
    const auto at = yaml.find(from);
    if (at == std::string::npos) throw std::runtime_error("scenes/lego.yaml has no '" + from + "'");
    const auto end = yaml.find('\n', at);
    yaml.replace(at, end - at, from + " " + std::to_string(value));
  };
  set("  start_x_mm:", start_x_mm);
  set("first_step_height_mm:", first_step_mm);
  set("second_step_height_mm:", second_step_mm);
  return sim::load_scene_from_string(yaml, "lego.yaml with steps of " +
                                               std::to_string(first_step_mm) + " and " +
                                               std::to_string(second_step_mm) + " mm");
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
