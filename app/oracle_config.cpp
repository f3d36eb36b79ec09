#include "oracle_config.h"

#include "lf/log/event_format.h"

namespace lf::app {

sim::OracleOptions oracle_options(const RunConfig& cfg, bool no_vibration_artifacts) {
  sim::OracleOptions o;
  o.setting_min = cfg.controller.speed_setting_min;
  o.setting_max = cfg.controller.speed_setting_max;
  o.no_vibration_artifacts = no_vibration_artifacts;
  return o;
}

std::string oracle_config_yaml(bool no_vibration_artifacts) {
  const sim::OracleOptions o;
  return "oracle:\n  driver: oracle\n  no_vibration_artifacts: " +
         std::string(no_vibration_artifacts ? "true" : "false") +
         "\n  knot_period_s: " + format_number(o.knot_period_s) +
         "\n  z_step_mm: " + format_number(o.z_step_mm) + "\n";
}

}  // namespace lf::app
