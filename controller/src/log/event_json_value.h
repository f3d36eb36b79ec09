#pragma once
// One JSON value of an event-log record as the reader sees it, parsed by nlohmann-json's SAX
// interface into a small tree of its own (why not an nlohmann::json: see Value), and the exact
// conversions the reader's field checks use. Private to the event-log reader.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lf::event_json {

/// One JSON value of a record, as nlohmann-json parsed it. Not an nlohmann::json: that keeps an
/// object's members sorted or, ordered, keeps one of two members of the same name, where a
/// diagnostic's values keep their order (and may repeat a key) and a record's fields must show a
/// duplicate to refuse it; and it reads -0 as the integer 0, where a distance of -0.0 must keep
/// its sign.
struct Value {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  /// How the lexer read a number: a whole number without or with a minus sign, or anything else.
  enum class Number { kUnsigned, kNegative, kFloat };
  Kind kind = Kind::kNull;
  Number number = Number::kUnsigned;
  std::uint64_t u = 0;  ///< kUnsigned; a kBool (0 or 1)
  std::int64_t i = 0;   ///< kNegative (0 is -0)
  double d = 0;         ///< kFloat, always finite (nlohmann-json refuses an overflow)
  std::string text{};   ///< a string's contents; a kFloat number's text as written
  std::vector<Value> items{};
  std::vector<std::pair<std::string, Value>> members{};  ///< in the order written

  bool is(Kind k) const { return kind == k; }
};
using Kind = Value::Kind;
using Number = Value::Number;

/// Text from the log as a message shows it: on one line, control characters escaped as in JSON
/// and bytes that are not UTF-8 as U+FFFD.
std::string shown(std::string_view text);
/// Parses exactly one JSON value (surrounding whitespace allowed). Throws InputError naming the
/// column and the field.
Value parse_json(std::string_view text);
/// "a number", "a string", ... for messages.
std::string describe(const Value& v);
/// A number as it was written.
std::string number_text(const Value& v);
/// The number's exact double (-0 keeps its sign); null reads as NaN, since the writer writes
/// non-finite values as null. Throws std::invalid_argument for anything else.
double to_double(const Value& v);
/// The number as a whole integer, exactly (never through a double). Throws std::invalid_argument
/// for a fraction, an exponent, a non-number or an out-of-range value.
std::int64_t to_int64(const Value& v);
std::uint64_t to_uint64(const Value& v);

}  // namespace lf::event_json
