#include "run_config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "config_keys.h"
#include "lf/core/input_error.h"
#include "lf/log/event_format.h"
#include "lf/sim/scan_run.h"

namespace lf::app {
namespace {

bool parse_double(const std::string& text, double& out) {
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

}  // namespace

void apply_setting(RunConfig& cfg, const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(origin + " '" + assignment + "': expected key=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  if (key == kPolicyKey) {
    cfg.controller.policy = parse_focus_policy(text);
    return;
  }
  const bool known = visit_config_key(cfg, key, [&](const KeySpec& spec, auto& field) {
    double v = 0;
    if (!parse_double(text, v)) {
      throw InputError(origin + " " + key + "='" + text + "': not a number");
    }
    if (const auto problem = value_problem(spec, field, v)) {
      throw InputError(origin + " " + key + "=" + text + ": " + *problem);
    }
    store_value(field, v);
  });
  if (!known) {
    throw InputError(origin + " " + key +
                     ": unknown config key (see 'linefocus scan --help-keys')");
  }
}

std::optional<ConfigConflict> config_conflict(const RunConfig& cfg) {
  auto value = [](double v) { return format_number(v); };
  const auto& cam = cfg.rig.camera;
  if (!(cam.wavelength_max_nm > cam.wavelength_min_nm)) {
    return ConfigConflict{"camera.wavelength_max_nm",
                          "camera.wavelength_max_nm (" + value(cam.wavelength_max_nm) +
                              ") must be above camera.wavelength_min_nm (" +
                              value(cam.wavelength_min_nm) + ")"};
  }
  if (cam.band_binning > cam.bands) {
    return ConfigConflict{"camera.band_binning",
                          "camera.band_binning (" + std::to_string(cam.band_binning) +
                              ") must not exceed camera.bands (" + std::to_string(cam.bands) +
                              "): the cube would hold no band"};
  }
  const auto& c = cfg.controller;
  if (!(c.z_low_counts < c.z_high_counts)) {
    return ConfigConflict{"controller.z_low_counts",
                          "controller.z_low_counts (" + std::to_string(c.z_low_counts) +
                              ") must be below controller.z_high_counts (" +
                              std::to_string(c.z_high_counts) + ")"};
  }
  if (c.speed_setting_min > c.speed_setting_max) {
    return ConfigConflict{"controller.speed_setting_max",
                          "controller.speed_setting_max (" + std::to_string(c.speed_setting_max) +
                              ") must not be below controller.speed_setting_min (" +
                              std::to_string(c.speed_setting_min) + ")"};
  }
  // A higher setting drives the stage faster within one step mode (the 8SMC1 switches from 1/8
  // to full steps above z_microstep_max_setting, where the speed may jump either way).
  const auto& cal = c.calibration;
  std::optional<std::size_t> previous[2];
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    if (!(cal.z_speed_counts_per_s[i] > 0)) continue;
    const int mode = kZSpeedSettings[i] <= cal.z_microstep_max_setting ? 0 : 1;
    if (previous[mode] &&
        !(cal.z_speed_counts_per_s[i] > cal.z_speed_counts_per_s[*previous[mode]])) {
      auto key = [](std::size_t j) { return std::string(kZSpeedKeys[j]); };
      return ConfigConflict{key(i), key(i) + " (" + value(cal.z_speed_counts_per_s[i]) +
                                        ") must be above " + key(*previous[mode]) + " (" +
                                        value(cal.z_speed_counts_per_s[*previous[mode]]) +
                                        "): a higher setting moves Z faster"};
    }
    previous[mode] = i;
  }
  return std::nullopt;
}

void check_config(const RunConfig& cfg) {
  if (const auto conflict = config_conflict(cfg)) throw InputError(conflict->problem);
}

void apply_speed_preset(RunConfig& cfg, const std::string& speed) {
  if (speed == "normal" || speed == "high") {
    sim::apply_scan_speed(speed == "high", cfg.controller, cfg.rig);
  } else {
    throw InputError("--speed " + speed + ": unknown speed (known: normal, high)");
  }
  cfg.speed = speed;
}

std::string resolved_config_yaml(const RunConfig& cfg) {
  // Nested maps from dotted keys, in table order.
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "scene" << YAML::Value << cfg.scene_path;
  out << YAML::Key << "speed" << YAML::Value << cfg.speed;
  out << YAML::Key << "controller_policy" << YAML::Value
      << std::string(to_string(cfg.controller.policy));
  if (!cfg.calibration_file.empty()) {
    out << YAML::Key << "calibration_file" << YAML::Value << cfg.calibration_file;
    out << YAML::Key << "calibration_status" << YAML::Value << cfg.calibration_status;
  }
  std::vector<std::string> open;  // the maps the previous key is in, outermost first
  visit_config_keys(cfg, [&](const KeySpec& spec, const auto& field) {
    std::vector<std::string> parts;
    std::stringstream ss{std::string(spec.key)};
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    const std::string leaf = parts.back();
    parts.pop_back();
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    while (open.size() > common) {
      out << YAML::EndMap;
      open.pop_back();
    }
    while (open.size() < parts.size()) {
      out << YAML::Key << parts[open.size()] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[open.size()]);
    }
    out << YAML::Key << leaf << YAML::Value << value_text(field);
  });
  while (!open.empty()) {
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lf::app
