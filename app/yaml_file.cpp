#include "yaml_file.h"

#include <fstream>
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
