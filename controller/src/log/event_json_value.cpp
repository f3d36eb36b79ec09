#include "event_json_value.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lf/core/input_error.h"

namespace lf::event_json {

/// Text from the log as a message shows it: on one line, control characters escaped as in JSON
/// and bytes that are not UTF-8 as U+FFFD.
std::string shown(std::string_view text) {
  if (std::none_of(text.begin(), text.end(), [](char c) {
        const auto b = static_cast<unsigned char>(c);
        return b < 0x20 || b >= 0x80;
      })) {
    return std::string(text);
  }
  const std::string quoted =
      nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return quoted.substr(1, quoted.size() - 2);
}

namespace {

// Our records nest four levels; anything this deep is garbage, and the tree must stay shallow.
constexpr std::size_t kMaxDepth = 64;

/// Builds the Value of one line from nlohmann-json's SAX events; on malformed text, keeps what is
/// wrong, where, and in which field.
class ValueBuilder {
 public:
  explicit ValueBuilder(Value& root) : root_(root) {}

  bool null() { return put(Value{}); }
  bool boolean(bool b) { return put(Value{.kind = Kind::kBool, .u = b}); }
  // The lexer calls this for a number with a minus sign only, so 0 here is "-0".
  bool number_integer(std::int64_t n) {
    return put(Value{.kind = Kind::kNumber, .number = Number::kNegative, .i = n});
  }
  bool number_unsigned(std::uint64_t n) { return put(Value{.kind = Kind::kNumber, .u = n}); }
  bool number_float(double n, const std::string& literal) {
    return put(Value{.kind = Kind::kNumber, .number = Number::kFloat, .d = n, .text = literal});
  }
  bool string(std::string& s) { return put(Value{.kind = Kind::kString, .text = std::move(s)}); }
  bool binary(nlohmann::json::binary_t&) { return false; }  // not in JSON text
  bool start_object(std::size_t) { return open(Kind::kObject); }
  bool key(std::string& k) {
    key_ = std::move(k);
    have_key_ = true;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(Kind::kArray); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::json::exception& e) {
    column_ = position;
    if (e.id == 406) {  // out_of_range.406: a number beyond a double's range, such as 1e999
      problem_ = "number " + last_token + " is not a finite double";
    } else {
      // "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error ..."
      problem_ = e.what();
      if (const auto tag = problem_.find("] "); tag != std::string::npos) {
        problem_.erase(0, tag + 2);
      }
      if (problem_.starts_with("parse error")) {
        if (const auto colon = problem_.find(": "); colon != std::string::npos) {
          problem_.erase(0, colon + 2);
        }
      }
    }
    return false;
  }

  /// Why the parse stopped, as one line: "column 12: in.mm: syntax error while parsing ...".
  std::string error() const {
    std::string out;
    if (column_ > 0) out += "column " + std::to_string(column_) + ": ";
    const std::string at = path();
    if (!at.empty()) out += at + ": ";
    return out + shown(problem_);
  }

 private:
  bool put(Value v) {
    have_key_ = false;
    if (stack_.empty()) {
      root_ = std::move(v);
    } else if (stack_.back()->is(Kind::kArray)) {
      stack_.back()->items.push_back(std::move(v));
    } else {
      stack_.back()->members.emplace_back(std::move(key_), std::move(v));
    }
    return true;
  }

  bool open(Kind kind) {
    if (stack_.size() >= kMaxDepth) {
      problem_ = "nested more than " + std::to_string(kMaxDepth) + " levels deep";
      return false;
    }
    put(Value{.kind = kind});
    // The new container's place stays put while it is open: nothing else joins its parent.
    Value* opened = &root_;
    if (!stack_.empty()) {
      Value& parent = *stack_.back();
      opened = parent.is(Kind::kArray) ? &parent.items.back() : &parent.members.back().second;
    }
    stack_.push_back(opened);
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  /// The field being read: "in.mm", "out.diagnostics[2].text"; "" at the top.
  std::string path() const {
    std::string out;
    auto append_key = [&](const std::string& k) {
      if (!out.empty()) out += '.';
      out += shown(k);
    };
    for (std::size_t level = 0; level < stack_.size(); ++level) {
      const Value& c = *stack_[level];
      const bool innermost = level + 1 == stack_.size();
      if (c.is(Kind::kArray)) {
        // Below the innermost, the item being read is the last one; in it, the next one.
        const std::size_t at = innermost ? c.items.size() : c.items.size() - 1;
        out += "[" + std::to_string(at) + "]";
      } else if (!innermost) {
        append_key(c.members.back().first);
      } else if (have_key_) {
        append_key(key_);
      } else if (!c.members.empty()) {
        append_key(c.members.back().first);  // what follows it is wrong: "1" after "mm":0
      }
    }
    return out;
  }

  Value& root_;
  std::vector<Value*> stack_;  ///< the open objects and lists, outermost first
  std::string key_;            ///< the innermost object's key whose value comes next
  bool have_key_ = false;
  std::size_t column_ = 0;
  std::string problem_;
};

/// A whole number written beyond 64 bits, which the lexer reads as a double.
bool is_big_whole(const Value& v) {
  return v.number == Number::kFloat && v.text.find_first_of(".eE") == std::string::npos;
}

}  // namespace

/// Parses exactly one JSON value (surrounding whitespace allowed). Throws InputError naming the
/// column and the field.
Value parse_json(std::string_view text) {
  // nlohmann-json skips a byte order mark at the start of its input: here it is a stray byte.
  if (text.starts_with("\xEF\xBB\xBF")) {
    throw InputError("column 1: a byte order mark (U+FEFF), not the start of a record");
  }
  Value root;
  ValueBuilder builder(root);
  if (!nlohmann::json::sax_parse(text.begin(), text.end(), &builder,
                                 nlohmann::json::input_format_t::json, /*strict=*/true,
                                 /*ignore_comments=*/false)) {
    throw InputError(builder.error());
  }
  return root;
}

/// "a number", "a string", ... for messages.
std::string describe(const Value& v) {
  static constexpr const char* kNames[] = {"null",     "true/false", "a number",
                                           "a string", "a list",     "an object"};
  return kNames[static_cast<int>(v.kind)];
}

/// A number as it was written.
std::string number_text(const Value& v) {
  if (v.number == Number::kUnsigned) return std::to_string(v.u);
  if (v.number == Number::kNegative) return v.i == 0 ? "-0" : std::to_string(v.i);
  return v.text;
}

/// The number's exact double: the lexer's conversion is exact (the shortest-round-trip text
/// format_number writes gives back the same bits), and -0 keeps its sign. null reads as NaN,
/// since the writer writes non-finite values as null. Throws std::invalid_argument for anything
/// else.
double to_double(const Value& v) {
  if (v.is(Kind::kNull)) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is(Kind::kNumber)) throw std::invalid_argument("expected a number, got " + describe(v));
  if (v.number == Number::kUnsigned) return static_cast<double>(v.u);
  if (v.number == Number::kNegative) return v.i == 0 ? -0.0 : static_cast<double>(v.i);
  return v.d;
}

/// The number as a whole integer, exactly (never through a double). Throws std::invalid_argument
/// for a fraction, an exponent, a non-number or an out-of-range value.
std::int64_t to_int64(const Value& v) {
  if (!v.is(Kind::kNumber)) {
    throw std::invalid_argument("expected a whole number, got " + describe(v));
  }
  if (v.number == Number::kNegative) return v.i;
  if ((v.number == Number::kUnsigned &&
       v.u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) ||
      is_big_whole(v)) {
    throw std::invalid_argument("whole number " + number_text(v) + " is out of range");
  }
  if (v.number == Number::kFloat) {
    throw std::invalid_argument("expected a whole number, got " + number_text(v));
  }
  return static_cast<std::int64_t>(v.u);
}

std::uint64_t to_uint64(const Value& v) {
  if (!v.is(Kind::kNumber)) {
    throw std::invalid_argument("expected a whole number, got " + describe(v));
  }
  if (v.number == Number::kUnsigned) return v.u;
  if (is_big_whole(v) && !v.text.starts_with('-')) {
    throw std::invalid_argument("whole number " + number_text(v) + " is out of range");
  }
  throw std::invalid_argument("expected a whole number, got " + number_text(v));
}

}  // namespace lf::event_json
