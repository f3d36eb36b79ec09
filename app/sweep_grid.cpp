#include "sweep_grid.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "config_keys.h"
#include "lf/core/input_error.h"
#include "lf/log/event_format.h"

namespace lf::app {
namespace {

double number(const std::string& text, const std::string& what) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v)) {
    throw InputError("--vary " + what + ": '" + text + "' is not a number");
  }
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, sep);) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

}  // namespace

double config_value(const RunConfig& cfg, const std::string& key) {
  double value = 0;
  const bool known = visit_config_key(
      cfg, key, [&](const KeySpec&, const auto& field) { value = static_cast<double>(field); });
  if (!known) {
    throw InputError("--vary " + key + ": unknown config key (see 'linefocus scan --help-keys')");
  }
  return value;
}

VariedKey parse_vary(const std::string& text, const RunConfig& cfg) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--vary '" + text + "': expected KEY=a:b:step or KEY=v1,v2,...");
  }
  VariedKey v;
  v.key = text.substr(0, eq);
  const std::string spec = text.substr(eq + 1);
  RunConfig scratch = cfg;
  config_value(scratch, v.key);  // unknown keys fail here, before any value is parsed
  if (spec.empty()) throw InputError("--vary " + v.key + ": no values");
  if (spec.find(':') != std::string::npos) {
    const auto parts = split(spec, ':');
    if (parts.size() != 3) throw InputError("--vary " + v.key + "=" + spec + ": expected a:b:step");
    const double a = number(parts[0], v.key), b = number(parts[1], v.key),
                 step = number(parts[2], v.key);
    if (!(step > 0)) throw InputError("--vary " + v.key + "=" + spec + ": step must be > 0");
    if (a > b) throw InputError("--vary " + v.key + "=" + spec + ": empty range (a > b)");
    // Count the points first so that rounding never drops or adds the end point.
    const auto n = static_cast<long>(std::floor((b - a) / step + 1e-9)) + 1;
    if (n > 100000) throw InputError("--vary " + v.key + "=" + spec + ": more than 100000 values");
    for (long i = 0; i < n; ++i) {
      // 12 significant digits: 0.1 * 3 is 0.3 in the table, not 0.30000000000000004.
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.12g", a + static_cast<double>(i) * step);
      v.values.push_back(std::strtod(buf, nullptr));
    }
  } else {
    for (const auto& part : split(spec, ',')) v.values.push_back(number(part, v.key));
  }
  for (double value : v.values) {
    apply_setting(scratch, v.key + "=" + format_number(value), "--vary");
  }
  return v;
}

std::vector<std::vector<double>> grid_points(const std::vector<VariedKey>& keys) {
  std::vector<std::vector<double>> points{{}};
  for (const auto& k : keys) {
    std::vector<std::vector<double>> next;
    for (const auto& p : points) {
      for (double v : k.values) {
        auto q = p;
        q.push_back(v);
        next.push_back(std::move(q));
      }
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace lf::app
