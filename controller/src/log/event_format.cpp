#include "lf/log/event_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>
#include <type_traits>
#include <vector>

#include "lf/log/result_diagnostics.h"

namespace lf {
namespace {

// A string as JSON text, by nlohmann-json's serializer: '"', '\\' and every control character
// escaped (\n, \t, \u001f ...), anything else as it is, UTF-8 included, so the reader gives back
// the same bytes. Bytes that are not UTF-8 cannot be JSON; they are written as U+FFFD (the
// controller's texts are ASCII). Printable ASCII without '"' or '\\', which the serializer would
// copy as it is (every key and name the log has), is copied here: a call to dump() costs a few
// times what the rest of a record does.
void append_string(std::string& out, std::string_view s) {
  if (std::all_of(s.begin(), s.end(),
                  [](char c) { return c >= 0x20 && c < 0x7F && c != '"' && c != '\\'; })) {
    out += '"';
    out += s;
    out += '"';
    return;
  }
  out += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// One JSON object, member by member, in the order the log has always had. Strings go through
// nlohmann-json (append_string); numbers do not: dump() writes whole doubles with ".0" (170.0,
// -0.0) and small ones in fixed point (0.0001 where std::to_chars writes 1e-04), and the log keeps
// format_number's shortest form, so that logs written before and after compare byte for byte.
// Integers are plain decimal, as dump() writes them too. The members are appended as they come,
// not gathered in a json object first: a diagnostic's values keep their order and could even
// repeat a key.
class Object {
 public:
  explicit Object(std::string& out) : out_(out) { out_ += '{'; }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  Object& text(std::string_view key, std::string_view value) {
    name(key);
    append_string(out_, value);
    return *this;
  }
  template <typename Int>
  requires std::is_integral_v<Int> Object& whole(std::string_view key, Int value) {
    name(key);
    out_ += std::to_string(value);
    return *this;
  }
  Object& number(std::string_view key, double value) {
    name(key);
    out_ += format_number(value);
    return *this;
  }
  Object& time(std::string_view key, Time t) { return whole(key, t.time_since_epoch().count()); }
  // The log's flags are 0 and 1, not true and false.
  Object& flag(std::string_view key, bool value) { return whole(key, value ? 1 : 0); }
  /// Starts the member key; the caller appends its value (an object or a list) to the text.
  std::string& member(std::string_view key) {
    name(key);
    return out_;
  }
  void close() { out_ += '}'; }

 private:
  void name(std::string_view key) {
    if (!first_) out_ += ',';
    first_ = false;
    append_string(out_, key);
    out_ += ':';
  }

  std::string& out_;
  bool first_ = true;
};

void append_command(std::string& out, const Command& command) {
  Object o(out);
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, AxisCommand>) {
          static constexpr const char* kKinds[] = {"move_abs", "move_rel", "set_speed", "stop"};
          o.text("axis", to_string(c.axis))
              .text("cmd", kKinds[static_cast<int>(c.kind)])
              .whole("v", c.value);
        } else {
          static constexpr const char* kCameraKinds[] = {"start", "stop", "capture_window"};
          o.text("camera", kCameraKinds[static_cast<int>(c.kind)]);
          if (c.kind == CameraCommand::Kind::kCaptureWindow) o.whole("frames", c.frames);
        }
      },
      command);
  o.close();
}

void append_diagnostic(std::string& out, const Diagnostic& d) {
  Object o(out);
  o.text("name", d.name);
  for (const auto& [k, v] : d.values) o.number(k, v);
  if (!d.text.empty()) o.text("text", d.text);
  o.close();
}

void append_input(std::string& out, const Input& input) {
  Object o(out);
  std::visit(
      [&](const auto& in) {
        using T = std::decay_t<decltype(in)>;
        if constexpr (std::is_same_v<T, AxisState>) {
          o.text("type", "axis")
              .text("axis", to_string(in.axis))
              .whole("pos", in.position_counts)
              .flag("moving", in.moving)
              .flag("limit_low", in.limit_low)
              .flag("limit_high", in.limit_high)
              .flag("fault", in.fault)
              .time("t", in.t_sample);
        } else if constexpr (std::is_same_v<T, DisplacementSample>) {
          o.text("type", "laser")
              .number("mm", in.distance_mm)
              .text("status", to_string(in.status))
              .time("t", in.t_sample)
              .time("t_arrival", in.t_arrival);
        } else if constexpr (std::is_same_v<T, ZRequest>) {
          o.text("type", "z_request")
              .text("cmd", in.kind == ZRequest::Kind::kMoveAbsolute ? "move_abs" : "set_speed")
              .whole("v", in.value)
              .time("t", in.t);
        } else if constexpr (std::is_same_v<T, TimerTick>) {
          o.text("type", "tick").time("t", in.t);
        } else if constexpr (std::is_same_v<T, CameraWindow>) {
          o.text("type", "camera_window").whole("frames", in.frames);
          std::string& list = o.member("samples");
          list += '[';
          for (std::size_t i = 0; i < in.samples.size(); ++i) {
            if (i) list += ',';
            list += format_number(in.samples[i]);
          }
          list += ']';
          o.time("t", in.t);
        } else {
          o.text("type", "operator")
              .text("request", in.kind == OperatorRequest::Kind::kStartScan ? "start_scan" : "stop")
              .time("t", in.t);
        }
      },
      input);
  o.close();
}

void append_output(std::string& out, const Output& output) {
  Object o(out);
  o.text("state", to_string(output.state));
  if (output.wake_at) o.time("wake_at", *output.wake_at);
  if (!output.commands.empty()) {
    std::string& list = o.member("commands");
    list += '[';
    for (std::size_t i = 0; i < output.commands.size(); ++i) {
      if (i) list += ',';
      append_command(list, output.commands[i]);
    }
    list += ']';
  }
  // The typed results are logged after the output's own diagnostics (result_diagnostics.h).
  const std::vector<Diagnostic> results = result_diagnostics(output);
  if (!output.diagnostics.empty() || !results.empty()) {
    std::string& list = o.member("diagnostics");
    list += '[';
    bool first = true;
    for (const auto* ds : {&output.diagnostics, &results}) {
      for (const Diagnostic& d : *ds) {
        if (!first) list += ',';
        first = false;
        append_diagnostic(list, d);
      }
    }
    list += ']';
  }
  o.close();
}

}  // namespace

std::string format_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

std::string to_json(const Input& input) {
  std::string s;
  append_input(s, input);
  return s;
}

std::string to_json(const Output& output) {
  std::string s;
  append_output(s, output);
  return s;
}

std::string to_json_record(std::uint64_t index, const Input& input, const Output& output) {
  std::string s;
  Object o(s);
  o.whole("n", index);
  append_input(o.member("in"), input);
  append_output(o.member("out"), output);
  o.close();
  return s;
}

}  // namespace lf
