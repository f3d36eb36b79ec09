#include "yaml_file.h"

#include <fstream>
#include <set>
#include <sstream>

#include "lf/core/input_error.h"

namespace lf::app {

int line_of(const YAML::Node& node) {
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

void fail(const std::string& file, int line, const std::string& key, const std::string& problem) {
  throw InputError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                   (key.empty() ? std::string() : key + ": ") + problem);
}

void for_each_leaf(const std::string& file, const YAML::Node& map, const LeafVisitor& visit,
                   const std::string& prefix) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string name = kv.first.Scalar();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (!seen.insert(name).second) fail(file, line_of(kv.first), key, "duplicate key");
    if (kv.second.IsMap()) {
      for_each_leaf(file, kv.second, visit, key);
    } else {
      visit(key, kv.first, kv.second);
    }
  }
}

YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    fail(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
  }
}

}  // namespace lf::app
