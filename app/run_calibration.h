#pragma once
// How a run finds its calibration: which rig it runs on (the identity a calibration file records),
// and loading the file into the controller's beliefs with a warning when it is missing or stale.
#include <string>
#include <vector>

#include "run_config.h"

namespace lf::app {

/// The simulated rig's identity: "sim twin " and a hash of every rig.* value, so a calibration
/// measured on a twin with other true parameters (--set rig....) reads as stale.
std::string sim_rig_identity(RunConfig& cfg);

/// Loads the calibration file at path into cfg.controller.calibration, then applies settings
/// (the run's --set, so they win over the file), and records the file and its status in cfg.
/// Returns the one-line warnings to print: a missing file (the thesis's values are used), stale
/// entries. Throws lf::InputError on a malformed file.
std::vector<std::string> load_run_calibration(RunConfig& cfg, const std::string& path,
                                              const std::vector<std::string>& settings);

}  // namespace lf::app
