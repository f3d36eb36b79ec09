#pragma once
// How a run's configuration selects and records the oracle (`--controller oracle`).
#include <string>

#include "lf/sim/oracle_driver.h"
#include "run_config.h"

namespace lf::app {

/// The oracle's limits for a run: the controller's speed-setting range, and the vibration rule
/// when no_vibration_artifacts.
sim::OracleOptions oracle_options(const RunConfig& cfg, bool no_vibration_artifacts);

/// YAML appended to config.yaml for an oracle run: controller_policy there says none (the
/// controller runs without refocusing while the oracle drives Z), this says who did.
std::string oracle_config_yaml(bool no_vibration_artifacts);

}  // namespace lf::app
