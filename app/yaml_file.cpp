#include "yaml_file.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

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
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text.str());
  } catch (const YAML::Exception& e) {
    fail(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
  }
  if (documents.size() > 1) {
    fail(path, line_of(documents[1]), "",
         "a second YAML document: " + what + " is one document (no '---' after its start)");
  }
  return documents.empty() ? YAML::Node() : documents.front();
}

bool is_quoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

double finite_number(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(file, line_of(node), key, "not a number (a list or a mapping)");
  if (is_quoted(node)) {
    fail(
        file, line_of(node), key,
        "not a number: '" + node.Scalar() + "' is quoted, so it is text (write it without quotes)");
  }
  double v = 0;
  if (!YAML::convert<double>::decode(node, v)) {
    fail(file, line_of(node), key, "not a number ('" + node.Scalar() + "')");
  }
  if (!std::isfinite(v))
    fail(file, line_of(node), key, "not a finite number (" + node.Scalar() + ")");
  return v;
}

}  // namespace lf::app
