#pragma once
// How a run finds its calibration: which rig it runs on (the identity a calibration file records),
// and loading the file into the controller's beliefs with a warning when it is missing or stale.
#include <optional>
#include <string>
#include <vector>

#include "calibration_file.h"
#include "run_config.h"

namespace lf::app {

/// The simulated rig's identity: "sim twin " and a hash of every rig.* value, so a calibration
/// measured on a twin with other true parameters (--set rig....) reads as stale.
std::string sim_rig_identity(const RunConfig& cfg);

/// Reads the calibration file at path into cfg.controller.calibration and records the file in
/// cfg; nullopt when there is none (the thesis's values stay, and warnings says so). Throws
/// lf::InputError on a malformed file. A run applies its --set after it, so they win over the
/// file, then checks the file against the rig it runs on.
std::optional<CalibrationFile> read_run_calibration(RunConfig& cfg, const std::string& path,
                                                   std::vector<std::string>& warnings);
/// The file's status in cfg (loaded, stale for the rig cfg describes, empty) and a warning for
/// each stale entry and for an empty file.
void check_run_calibration(RunConfig& cfg, const CalibrationFile& file, const std::string& path,
                           std::vector<std::string>& warnings);
/// Both, for a run without --set.
std::vector<std::string> load_run_calibration(RunConfig& cfg, const std::string& path);

}  // namespace lf::app
