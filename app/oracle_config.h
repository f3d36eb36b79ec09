#pragma once
// How a run's configuration selects and records the oracles (`--controller oracle` and
// `--controller oracle-lookahead`, lf/sim/oracle_driver.h).
#include <string>
#include <vector>

#include "lf/sim/oracle_driver.h"
#include "run_config.h"

namespace lf::app {

/// The oracles, which are not controller policies: the controller runs `none` and the oracle
/// drives Z. `oracle` knows the whole surface; `oracle-lookahead` only where the twin's tilted
/// laser beam has met it (rig.laser.offset_mm, tilt_deg), and plans as it comes into view.
bool is_oracle(const std::string& controller);

/// What a simulated run can be driven by: every controller policy, then the oracles.
const std::vector<std::string>& simulated_controllers();

/// The controller policy a simulated run uses: `none` for the oracles. Throws lf::InputError
/// naming every simulated controller for an unknown name.
FocusPolicy simulated_controller_policy(const std::string& controller);

/// The oracle's limits for a run: the controller's speed-setting range, the vibration rule when
/// no_vibration_artifacts, and for oracle-lookahead the laser's lead.
sim::OracleOptions oracle_options(const RunConfig& cfg, const std::string& controller,
                                  bool no_vibration_artifacts);

/// YAML appended to config.yaml for an oracle run: controller_policy there says none (the
/// controller runs without refocusing while the oracle drives Z), this says who did.
std::string oracle_config_yaml(const std::string& controller, const sim::OracleOptions& options);

}  // namespace lf::app
