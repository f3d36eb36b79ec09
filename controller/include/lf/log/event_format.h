#pragma once
// Event log records as JSON lines: one line per dispatch, {"n":..,"in":{..},"out":{..}}.
// Numbers are written in their shortest exactly round-tripping form, so a log read back gives
// the same bits; times are integer nanoseconds.
#include <cstdint>
#include <string>

#include "lf/io/events.h"

namespace lf {

std::string format_number(double value);
std::string to_json(const Input& input);
std::string to_json(const Output& output);
std::string to_json_record(std::uint64_t index, const Input& input, const Output& output);

}  // namespace lf
