#pragma once
// A small JSON reader for the logs this project writes (event_format.h): objects keep their
// member order, numbers keep their literal text so that they convert to exactly the double or
// integer that was written. Not a general-purpose JSON library: no streaming, no writer.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lf::json {

/// Malformed JSON text: what is wrong and at which character (0-based) of the text.
class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& what, std::size_t offset)
      : std::runtime_error(what), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

struct Value {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  std::string text;  ///< a number's literal text, or a string's decoded contents
  std::vector<Value> items;
  std::vector<std::pair<std::string, Value>> members;  ///< in the order written

  bool is(Kind k) const { return kind == k; }
};

/// Parses exactly one JSON value (surrounding whitespace allowed). Throws ParseError.
Value parse(std::string_view text);

/// "a number", "a string", ... for messages.
std::string_view describe(Value::Kind kind);

/// The number's exact double (the shortest-round-trip text written by format_number gives back
/// the same bits); null reads as NaN, since the writer writes non-finite values as null.
/// Throws std::invalid_argument naming the problem for anything else.
double to_double(const Value& v);
/// The number as a whole integer, exactly (no detour through double). Throws
/// std::invalid_argument for a fraction, an exponent, a non-number or an out-of-range value.
std::int64_t to_int64(const Value& v);
std::uint64_t to_uint64(const Value& v);

}  // namespace lf::json
