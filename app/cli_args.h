#pragma once
// Small pieces every subcommand's argument parsing and output share.
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "lf/core/input_error.h"

namespace lf::app {

/// The value after option args[i]; advances i. Throws lf::InputError when it is missing.
inline std::string need_value(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw InputError(args[i] + ": missing value");
  return args[++i];
}

/// A --seed value: a non-negative whole number. Throws lf::InputError otherwise.
inline std::uint64_t parse_seed(const std::string& v) {
  try {
    std::size_t used = 0;
    const unsigned long long s = std::stoull(v, &used);
    if (used != v.size() || v.empty() || v.front() == '-') throw std::invalid_argument(v);
    return s;
  } catch (const std::exception&) {
    throw InputError("--seed " + v + ": not a non-negative whole number");
  }
}

/// printf of one number into a string.
inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace lf::app
