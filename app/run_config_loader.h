#pragma once
#include <string>

#include "run_config.h"

namespace lf::app {

/// Reads a run's config.yaml (the text resolved_config_yaml writes) back into a RunConfig. The
/// top-level `scene`, `speed` (a preset, applied before the other keys), `controller_policy`,
/// `calibration_file` and `calibration_status` (a record: the values are the calibration.* keys)
/// are special, and the record of what drove the run (an oracle run's `oracle`, a calibration's
/// `procedure`) is skipped; every other leaf is
/// a dotted key set through apply_setting, so ranges and types are checked exactly as for --set.
/// Strict: an unknown or duplicate key, a list, a quoted number, a bad value or a second YAML
/// document throws lf::InputError "<file>:<line>: <key>: <problem>". Keys left out keep their
/// defaults. The keys are not checked against each other here (check_config, once any --set is
/// applied too).
RunConfig load_run_config(const std::string& config_yaml_path);

}  // namespace lf::app
