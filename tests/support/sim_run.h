#pragma once
// One simulated scan of a scene file from scenes/, in process (see lf/sim/scan_run.h).
#include <string>

#include "lf/sim/scan_run.h"

namespace lf::test {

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
