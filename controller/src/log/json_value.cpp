#include "lf/log/json_value.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace lf::json {
namespace {

// Our records nest three levels; anything this deep is garbage, and recursion must stay bounded.
constexpr int kMaxDepth = 64;

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  Value parse_document() {
    skip_space();
    Value v = parse_value(0);
    skip_space();
    if (pos_ != s_.size()) fail("unexpected text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ParseError(what, pos_); }

  bool at_end() const { return pos_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[pos_]; }

  void skip_space() {
    while (!at_end() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r' || s_[pos_] == '\n')) {
      ++pos_;
    }
  }

  void expect(char c) {
    if (peek() != c) {
      if (at_end()) fail(std::string("text ends where '") + c + "' was expected");
      fail(std::string("expected '") + c + "', found '" + peek() + "'");
    }
    ++pos_;
  }

  void literal(std::string_view word) {
    if (s_.substr(pos_, word.size()) != word) fail("unknown word (expected a JSON value)");
    pos_ += word.size();
  }

  Value parse_value(int depth) {
    if (depth > kMaxDepth) fail("nested too deeply");
    Value v;
    switch (peek()) {
      case '{':
        parse_object(v, depth);
        break;
      case '[':
        parse_array(v, depth);
        break;
      case '"':
        v.kind = Value::Kind::kString;
        v.text = parse_string();
        break;
      case 't':
        literal("true");
        v.kind = Value::Kind::kBool;
        v.boolean = true;
        break;
      case 'f':
        literal("false");
        v.kind = Value::Kind::kBool;
        break;
      case 'n':
        literal("null");
        break;
      case '\0':
        if (at_end()) fail("text ends where a value was expected");
        fail("unexpected character (expected a JSON value)");
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9')) {
          v.kind = Value::Kind::kNumber;
          v.text = parse_number();
        } else {
          fail(std::string("unexpected character '") + peek() + "' (expected a JSON value)");
        }
    }
    return v;
  }

  void parse_object(Value& v, int depth) {
    v.kind = Value::Kind::kObject;
    expect('{');
    skip_space();
    if (peek() == '}') {
      ++pos_;
      return;
    }
    while (true) {
      skip_space();
      if (peek() != '"') fail(at_end() ? "text ends inside an object" : "expected a member name");
      std::string key = parse_string();
      skip_space();
      expect(':');
      skip_space();
      Value member = parse_value(depth + 1);
      v.members.emplace_back(std::move(key), std::move(member));
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == '}') {
        ++pos_;
        return;
      }
      fail(at_end() ? "text ends inside an object" : "expected ',' or '}' in an object");
    }
  }

  void parse_array(Value& v, int depth) {
    v.kind = Value::Kind::kArray;
    expect('[');
    skip_space();
    if (peek() == ']') {
      ++pos_;
      return;
    }
    while (true) {
      skip_space();
      v.items.push_back(parse_value(depth + 1));
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        return;
      }
      fail(at_end() ? "text ends inside a list" : "expected ',' or ']' in a list");
    }
  }

  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  std::string parse_string() {
    expect('"');
    std::string out;
    while (true) {
      if (at_end()) fail("text ends inside a string");
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character inside a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_end()) fail("text ends inside a string");
      const char e = s_[pos_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          if (pos_ + 4 > s_.size()) fail("text ends inside a \\u escape");
          unsigned cp = 0;
          const auto r = std::from_chars(s_.data() + pos_, s_.data() + pos_ + 4, cp, 16);
          if (r.ec != std::errc() || r.ptr != s_.data() + pos_ + 4) fail("bad \\u escape");
          pos_ += 4;
          append_utf8(out, cp);  // surrogate pairs are not joined: our logs never hold them
          break;
        }
        default:
          --pos_;
          fail(std::string("unknown escape '\\") + e + "'");
      }
    }
  }

  std::string parse_number() {
    // JSON grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (!at_end() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      return pos_ - from;
    };
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
    } else if (digits() == 0) {
      fail("malformed number");
    }
    if (peek() == '.') {
      ++pos_;
      if (digits() == 0) fail("malformed number (no digits after '.')");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (digits() == 0) fail("malformed number (no digits in the exponent)");
    }
    return std::string(s_.substr(start, pos_ - start));
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

template <typename Int>
Int to_integer(const Value& v) {
  if (!v.is(Value::Kind::kNumber)) {
    throw std::invalid_argument("expected a whole number, got " + std::string(describe(v.kind)));
  }
  Int out = 0;
  const char* b = v.text.data();
  const char* e = b + v.text.size();
  const auto r = std::from_chars(b, e, out);
  if (r.ec == std::errc::result_out_of_range) {
    throw std::invalid_argument("whole number " + v.text + " is out of range");
  }
  if (r.ec != std::errc() || r.ptr != e) {
    throw std::invalid_argument("expected a whole number, got " + v.text);
  }
  return out;
}

}  // namespace

Value parse(std::string_view text) { return Parser(text).parse_document(); }

std::string_view describe(Value::Kind kind) {
  switch (kind) {
    case Value::Kind::kNull:
      return "null";
    case Value::Kind::kBool:
      return "true/false";
    case Value::Kind::kNumber:
      return "a number";
    case Value::Kind::kString:
      return "a string";
    case Value::Kind::kArray:
      return "a list";
    case Value::Kind::kObject:
      return "an object";
  }
  return "a value";
}

double to_double(const Value& v) {
  if (v.is(Value::Kind::kNull)) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is(Value::Kind::kNumber)) {
    throw std::invalid_argument("expected a number, got " + std::string(describe(v.kind)));
  }
  double out = 0;
  const char* b = v.text.data();
  const char* e = b + v.text.size();
  const auto r = std::from_chars(b, e, out);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(out)) {
    throw std::invalid_argument("number " + v.text + " is not a finite double");
  }
  return out;
}

std::int64_t to_int64(const Value& v) { return to_integer<std::int64_t>(v); }
std::uint64_t to_uint64(const Value& v) { return to_integer<std::uint64_t>(v); }

}  // namespace lf::json
