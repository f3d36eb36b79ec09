#pragma once
// The parameter grid of `linefocus sweep`: --vary KEY=SPEC, SPEC being a:b:step or a comma list.
#include <string>
#include <vector>

#include "run_config.h"

namespace lf::app {

struct VariedKey {
  std::string key;
  std::vector<double> values;
};

/// Parses "KEY=a:b:step" or "KEY=v1,v2,..". Throws lf::InputError naming the problem: no '=',
/// a non-number, an empty range (a > b), a step <= 0, a key that is not a config key or a value
/// out of its range (checked against cfg, which is left unchanged).
VariedKey parse_vary(const std::string& text, const RunConfig& cfg);

/// Every combination of the varied values, the first key varying slowest.
std::vector<std::vector<double>> grid_points(const std::vector<VariedKey>& keys);

/// The value of a config key in cfg, as a number.
double config_value(const RunConfig& cfg, const std::string& key);

}  // namespace lf::app
