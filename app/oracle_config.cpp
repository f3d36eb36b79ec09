#include "oracle_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "lf/core/input_error.h"
#include "lf/log/event_format.h"

namespace lf::app {

bool is_oracle(const std::string& controller) {
  return controller == "oracle" || controller == "oracle-lookahead";
}

const std::vector<std::string>& simulated_controllers() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (auto p : all_focus_policies()) v.emplace_back(to_string(p));
    v.insert(v.end(), {"oracle", "oracle-lookahead"});
    return v;
  }();
  return names;
}

FocusPolicy simulated_controller_policy(const std::string& controller) {
  if (is_oracle(controller)) return FocusPolicy::kOracleDriven;
  const auto& names = simulated_controllers();
  if (std::find(names.begin(), names.end(), controller) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown controller '" + controller + "' (known: " + known + ")");
  }
  return parse_focus_policy(controller);
}

sim::OracleOptions oracle_options(const RunConfig& cfg, const std::string& controller,
                                  bool no_vibration_artifacts) {
  sim::OracleOptions o =
      controller == "oracle-lookahead"
          ? sim::lookahead_oracle_options(cfg.rig.laser.offset_mm, cfg.rig.laser.tilt_deg)
          : sim::OracleOptions{};
  o.setting_min = cfg.controller.speed_setting_min;
  o.setting_max = cfg.controller.speed_setting_max;
  o.no_vibration_artifacts = no_vibration_artifacts;
  return o;
}

std::string oracle_config_yaml(const std::string& controller, const sim::OracleOptions& options) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "oracle" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "driver" << YAML::Value << controller;
  y << YAML::Key << "no_vibration_artifacts" << YAML::Value << options.no_vibration_artifacts;
  y << YAML::Key << "knot_period_s" << YAML::Value << format_number(options.knot_period_s);
  y << YAML::Key << "z_step_mm" << YAML::Value << format_number(options.z_step_mm);
  if (options.lookahead_mm) {
    y << YAML::Key << "lookahead_mm" << YAML::Value << format_number(*options.lookahead_mm);
    y << YAML::Key << "lookahead_tilt_deg" << YAML::Value
      << format_number(options.lookahead_tilt_deg);
  }
  y << YAML::EndMap << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace lf::app
