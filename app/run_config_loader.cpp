#include "run_config_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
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
};

void collect_leaves(const std::string& file, const YAML::Node& map, const std::string& prefix,
                    std::vector<Leaf>& leaves) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string name = kv.first.Scalar();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (!seen.insert(name).second) fail(file, line_of(kv.first), key, "duplicate key");
    if (kv.second.IsMap()) {
      collect_leaves(file, kv.second, key, leaves);
    } else if (kv.second.IsScalar()) {
      leaves.push_back({key, kv.second.Scalar(), line_of(kv.second)});
    } else {
      fail(file, line_of(kv.first), key, "expected a value or a mapping");
    }
  }
}

}  // namespace

RunConfig load_run_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "the run config");
  if (!root.IsMap()) fail(path, 0, "", "expected a mapping of config keys");

  std::vector<Leaf> leaves;
  collect_leaves(path, root, "", leaves);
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
        cfg.controller.policy = parse_focus_policy(leaf.value);
      } catch (const InputError& e) {
        fail(path, leaf.line, leaf.key, e.what());
      }
    } else {
      // apply_setting names the key and the problem; the origin gives file:line.
      apply_setting(cfg, leaf.key + "=" + leaf.value, path + ":" + std::to_string(leaf.line) + ":");
    }
  }
  return cfg;
}

}  // namespace lf::app
