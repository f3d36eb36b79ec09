#pragma once
// Everything one run is configured by: the rig's truth, the controller's configuration and
// beliefs, the camera, the simulation. Every value has a dotted key that --set can override and
// that config.yaml records.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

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

/// One configurable value: where it lives, its unit and the range it must lie in.
struct ConfigKey {
  std::string key;
  std::variant<double*, std::int64_t*, int*, std::uint64_t*> target;
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;  ///< value must be > min rather than >= min
  std::string help;
};

/// The table of every key. Pointers point into cfg.
std::vector<ConfigKey> config_keys(RunConfig& cfg);

/// Applies "dotted.key=value". Throws lf::InputError naming the key and the problem (unknown key,
/// not a number, out of range).
void apply_setting(RunConfig& cfg, const std::string& assignment, const std::string& origin);

/// Applies a speed preset: normal (setting 150, 30 ms frames) or high (450, 10 ms frames, so the
/// line pitch on the object stays the same). Throws lf::InputError for anything else.
void apply_speed_preset(RunConfig& cfg, const std::string& speed);

/// The fully resolved config as YAML text (every key, plus the scene and the speed).
std::string resolved_config_yaml(RunConfig& cfg);

}  // namespace lf::app
