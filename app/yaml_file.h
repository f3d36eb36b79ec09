#pragma once
// Reading the program's own YAML files (run configs, calibration files, rig files) with errors
// that name the file, the line and the key, as every file the program reads does.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

namespace lf::app {

/// 1-based line of a node in its file; 0 when unknown.
int line_of(const YAML::Node& node);

/// Throws lf::InputError "file:line: key: problem" (the line and key left out when 0 / empty).
[[noreturn]] void fail(const std::string& file, int line, const std::string& key,
                       const std::string& problem);

/// Calls visit(key, key_node, value_node) for every entry of map and of the maps nested in it
/// whose value is not itself a map, in file order, with the key dotted from the top
/// ("rig.z.counts_per_mm"). A key twice in one map is an error naming its line.
using LeafVisitor =
    std::function<void(const std::string& key, const YAML::Node& key_node, const YAML::Node& value)>;
void for_each_leaf(const std::string& file, const YAML::Node& map, const LeafVisitor& visit,
                   const std::string& prefix = "");

/// The parsed document; what ("the run config", ...) names the file in the error when it cannot
/// be opened. Malformed YAML is an error naming the line, and so is a second document (a `---`
/// after the first): it would be ignored.
YAML::Node load_yaml_file(const std::string& path, const std::string& what);

/// True for a quoted scalar ("12.5", '12.5'): YAML text, never a number.
bool is_quoted(const YAML::Node& node);

/// A plain scalar that is a finite number. Throws lf::InputError "file:line: key: problem" for a
/// list or mapping, quoted text, anything else that is not a number, NaN and infinities.
double finite_number(const std::string& file, const YAML::Node& node, const std::string& key);

}  // namespace lf::app
