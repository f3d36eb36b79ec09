#include "cli_args.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "lf/core/input_error.h"

namespace lf::app {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

std::uint64_t parse_seed(const std::string& text) {
  errno = 0;
  const unsigned long long v = all_digits(text) ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!all_digits(text) || errno == ERANGE) {
    throw InputError("--seed " + text + ": not a non-negative whole number");
  }
  return v;
}

long long parse_whole(const std::string& option, const std::string& text, long long lo,
                      long long hi) {
  const bool negative = !text.empty() && text.front() == '-';
  const std::string digits = negative ? text.substr(1) : text;
  errno = 0;
  const long long v = all_digits(digits) ? std::strtoll(text.c_str(), nullptr, 10) : 0;
  if (!all_digits(digits) || errno == ERANGE || v < lo || v > hi) {
    const std::string range = hi == LLONG_MAX
                                  ? ">= " + std::to_string(lo)
                                  : "from " + std::to_string(lo) + " to " + std::to_string(hi);
    throw InputError(option + " " + text + ": must be a whole number " + range);
  }
  return v;
}

double parse_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v)) {
    throw InputError(option + " " + text + ": not a number");
  }
  return v;
}

std::pair<double, double> parse_range_mm(const std::string& option, const std::string& text) {
  const auto colon = text.find(':', 1);  // from 1: the first number may carry a minus sign
  if (colon == std::string::npos) throw InputError(option + " " + text + ": expected a:b in mm");
  const double a = parse_number(option, text.substr(0, colon));
  const double b = parse_number(option, text.substr(colon + 1));
  if (!(a < b)) throw InputError(option + " " + text + ": need a < b");
  return {a, b};
}

std::vector<std::string> parse_name_list(const std::string& option, const std::string& text,
                                         const std::string& noun,
                                         const std::vector<std::string>& known) {
  const std::string given = option + " '" + text + "': ";
  if (text.empty()) throw InputError(given + "give at least one " + noun);
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  if (text.back() == ',') out.emplace_back();  // "normal,": an empty last name
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].empty()) throw InputError(given + "an empty " + noun + " name");
    if (std::find(known.begin(), known.end(), out[i]) == known.end()) {
      throw InputError(given + "unknown " + noun + " '" + out[i] +
                       "' (known: " + join_names(known) + ")");
    }
    if (std::find(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(i), out[i]) !=
        out.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InputError(given + out[i] + " is listed twice");
    }
  }
  return out;
}

std::string join_names(const std::vector<std::string>& names, const char* separator) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

}  // namespace lf::app
