#pragma once
// Reads events.jsonl (the format event_format.h writes) back into the contract's types, exactly:
// every Input variant, every Output field, the same bits for every number, the same bytes for
// every string. Parsed by nlohmann-json. Strict: malformed JSON (NaN, a number beyond a double, a
// duplicate key included), an unknown or missing key, a wrong type or a record out of sequence is
// a one-line error naming the line and the field.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lf/io/events.h"

namespace lf {

/// One logged dispatch: the n-th input and the output the controller gave for it.
struct EventRecord {
  std::uint64_t index = 0;
  Input input;
  Output output;
};

/// Parses one line (without its newline). Throws lf::InputError with the problem but no location
/// (the caller knows the file and line), e.g. "in.pos: expected a whole number, got a string".
EventRecord parse_event_record(std::string_view line);

struct EventLog {
  std::vector<EventRecord> records;
  /// Set when the last line has no newline and does not parse: a run cut short (crash, full disk)
  /// while writing it. The records before it are intact. Holds "<name>:<line>: <problem>".
  std::optional<std::string> truncated_final_record;
};

/// Parses a whole log. A bad line anywhere else throws lf::InputError "<name>:<line>: <problem>".
EventLog parse_event_log(std::string_view text, const std::string& name_for_errors);
/// Reads and parses the file; InputError when it cannot be opened.
EventLog read_event_log(const std::string& path);

}  // namespace lf
