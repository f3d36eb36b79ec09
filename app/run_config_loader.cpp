#include "run_config_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "lf/core/input_error.h"
#include "yaml_file.h"

namespace lf::app {
namespace {

struct Leaf {
  std::string key;    ///< dotted
  std::string value;  ///< the scalar's text
  int line = 0;       ///< 1-based
  bool quoted = false;  ///< "12.5": text, not a number
};

}  // namespace

RunConfig load_run_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "the run config");
  if (!root.IsMap()) fail(path, 0, "", "expected a mapping of config keys");

  std::vector<Leaf> leaves;
  for_each_leaf(path, root,
                [&](const std::string& key, const YAML::Node& key_node, const YAML::Node& value) {
                  // A record of what drove the run, not a setting: the oracle (oracle_config.h) or
                  // a calibration procedure (calibration_procedure_log.h).
                  if (key.starts_with("oracle.") || key.starts_with("procedure.")) return;
                  if (!value.IsScalar())
                    fail(path, line_of(key_node), key, "expected a value or a mapping");
                  leaves.push_back({key, value.Scalar(), line_of(value), is_quoted(value)});
                });
  RunConfig cfg;
  // The speed preset first: the recorded keys after it hold the values actually used.
  for (const Leaf& leaf : leaves) {
    if (leaf.key != "speed") continue;
    try {
      apply_speed_preset(cfg, leaf.value);
    } catch (const InputError& e) {
      fail(path, leaf.line, leaf.key, e.what());
    }
  }
  for (const Leaf& leaf : leaves) {
    if (leaf.key == "speed") continue;
    if (leaf.key == "scene") {
      cfg.scene_path = leaf.value;
    } else if (leaf.key == "calibration_file") {
      cfg.calibration_file = leaf.value;
    } else if (leaf.key == "calibration_status") {
      cfg.calibration_status = leaf.value;
    } else if (leaf.key == "controller_policy") {
      try {
        cfg.controller.policy = parse_recorded_focus_policy(leaf.value);
      } catch (const InputError& e) {
        fail(path, leaf.line, leaf.key, e.what());
      }
    } else {
      if (leaf.quoted) {
        fail(path, leaf.line, leaf.key,
             "not a number: '" + leaf.value +
                 "' is quoted, so it is text (write it without quotes)");
      }
      // apply_setting names the key and the problem; the origin gives file:line.
      apply_setting(cfg, leaf.key + "=" + leaf.value, path + ":" + std::to_string(leaf.line) + ":");
    }
  }
  return cfg;
}

}  // namespace lf::app
