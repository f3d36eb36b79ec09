#include "config_keys.h"

#include <cmath>
#include <sstream>

namespace lf::app::config_keys_detail {

std::optional<std::string> value_problem(const KeySpec& spec, double v, bool whole_number) {
  if (!std::isfinite(v)) return "not a finite number";
  const bool low = spec.min_exclusive ? !(v > spec.min) : !(v >= spec.min);
  if (low || v > spec.max) {
    std::ostringstream os;
    os << "out of range, must be " << (spec.min_exclusive ? "> " : ">= ") << spec.min
       << " and <= " << spec.max;
    return os.str();
  }
  if (whole_number && v != std::floor(v)) return "must be a whole number";
  return std::nullopt;
}

}  // namespace lf::app::config_keys_detail
