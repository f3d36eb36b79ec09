#pragma once
// Event log records as JSON lines: one line per dispatch, {"n":..,"in":{..},"out":{..}}.
// Numbers are written in their shortest exactly round-tripping form (std::to_chars, not
// nlohmann-json's dump()), so a log read back gives the same bits; times are integer nanoseconds.
// Strings are escaped by nlohmann-json, control characters included, and read back byte for byte.
#include <cstdint>
#include <string>

#include "lf/io/events.h"

namespace lf {

/// The shortest text that reads back as the same double; "null" for NaN and the infinities.
std::string format_number(double value);
std::string to_json(const Input& input);
std::string to_json(const Output& output);
std::string to_json_record(std::uint64_t index, const Input& input, const Output& output);

}  // namespace lf
