#pragma once
// What the commands' option values are read with, once for every command: each parser takes the
// option's name and the text given, and throws lf::InputError with one line naming both
// ("--seed abc: not a non-negative whole number"). And fmt, for the commands' output.
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace lf::app {

/// A --seed value: a non-negative whole number, digits only.
std::uint64_t parse_seed(const std::string& text);

/// A whole number, digits with an optional minus sign, in lo..hi.
long long parse_whole(const std::string& option, const std::string& text, long long lo,
                      long long hi);

/// A finite number.
double parse_number(const std::string& option, const std::string& text);

/// "a:b" in mm with a < b.
std::pair<double, double> parse_range_mm(const std::string& option, const std::string& text);

/// A comma-separated list of names, each one of `known`, none empty or given twice, at least one.
/// noun names an item in messages ("speed": "--speeds 'fast': unknown speed 'fast' (known:
/// normal, high)").
std::vector<std::string> parse_name_list(const std::string& option, const std::string& text,
                                         const std::string& noun,
                                         const std::vector<std::string>& known);

/// "a, b, c".
std::string join_names(const std::vector<std::string>& names, const char* separator = ", ");

/// printf of one number into a string.
inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace lf::app
