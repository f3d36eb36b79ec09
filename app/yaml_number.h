#pragma once
// Numbers in the YAML files the program writes, as its logs and tables write them: the shortest
// text that reads back as the same double (lf/log/event_format.h), null where not finite.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "lf/log/event_format.h"

namespace lf::app {

/// Streams into a YAML::Emitter as a plain scalar.
struct YamlNumber {
  double value;
};

inline YAML::Emitter& operator<<(YAML::Emitter& out, YamlNumber n) {
  if (!std::isfinite(n.value)) return out << YAML::LowerNull << YAML::Null;
  return out << format_number(n.value);
}

/// The emitter's document as a file holds it, ending in a newline.
inline std::string yaml_document(const YAML::Emitter& out) {
  return std::string(out.c_str()) + "\n";
}

}  // namespace lf::app
