#pragma once
// Everything one run is configured by: the rig's truth, the controller's configuration and
// beliefs, the camera, the simulation. Every value has a dotted key (config_keys.h) that --set
// can override and that config.yaml records.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "lf/core/controller_config.h"
#include "lf/sim/rig_config.h"

namespace lf::app {

struct RunConfig {
  std::string scene_path;  ///< "(embedded) scenes/lego.yaml" for the built-in default
  std::string speed = "normal";
  ControllerConfig controller;
  sim::RigConfig rig;
  sim::SimParams sim;
  /// The calibration file the controller's beliefs came from and what became of it ("loaded",
  /// "missing: thesis values", "stale: ..."); empty when none was looked for.
  std::string calibration_file;
  std::string calibration_status;
};

/// The key that names the controller's policy (by name, not a number).
inline constexpr std::string_view kPolicyKey = "controller.policy";

/// Applies "dotted.key=value". Throws lf::InputError naming the key and the problem (unknown key,
/// not a number, out of range).
void apply_setting(RunConfig& cfg, const std::string& assignment, const std::string& origin);

/// Two keys whose values contradict each other: `key` is the one named first in the problem.
struct ConfigConflict {
  std::string key;
  std::string problem;  ///< names both keys and their values
};

/// The keys checked against each other (wavelengths, the Z range, the speed-setting clamp, the
/// band binning, the calibrated Z speeds), once every setting is applied; the first conflict.
std::optional<ConfigConflict> config_conflict(const RunConfig& cfg);

/// Throws lf::InputError "<problem>" on config_conflict(cfg). Called once per run, after the
/// scene, the speed preset, --set and the calibration file are all applied.
void check_config(const RunConfig& cfg);

/// Applies a speed preset: normal (setting 150, 30 ms frames) or high (450, 10 ms frames, so the
/// line pitch on the object stays the same). Throws lf::InputError for anything else.
void apply_speed_preset(RunConfig& cfg, const std::string& speed);

/// The fully resolved config as YAML text (every key, plus the scene and the speed).
std::string resolved_config_yaml(const RunConfig& cfg);

}  // namespace lf::app
