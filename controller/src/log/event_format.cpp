#include "lf/log/event_format.h"

#include <charconv>
#include <cmath>
#include <type_traits>
#include <vector>

#include "lf/log/result_diagnostics.h"

namespace lf {
namespace {

std::string ns(Time t) { return std::to_string(t.time_since_epoch().count()); }
std::string b(bool v) { return v ? "1" : "0"; }

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

std::string command_json(const Command& command) {
  return std::visit(
      [](const auto& c) -> std::string {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, AxisCommand>) {
          static constexpr const char* kKinds[] = {"move_abs", "move_rel", "set_speed", "stop"};
          return std::string("{\"axis\":\"") + std::string(to_string(c.axis)) + "\",\"cmd\":\"" +
                 kKinds[static_cast<int>(c.kind)] + "\",\"v\":" + std::to_string(c.value) + "}";
        } else {
          return std::string("{\"camera\":\"") +
                 (c.kind == CameraCommand::Kind::kStart ? "start" : "stop") + "\"}";
        }
      },
      command);
}

std::string diagnostic_json(const Diagnostic& d) {
  std::string s = "{\"name\":" + quoted(d.name);
  // Appended piece by piece: "," + quoted(k) makes GCC 12 warn falsely (-Wrestrict).
  for (const auto& [k, v] : d.values) {
    s += ',';
    s += quoted(k);
    s += ':';
    s += format_number(v);
  }
  if (!d.text.empty()) s += ",\"text\":" + quoted(d.text);
  s += '}';
  return s;
}

}  // namespace

std::string format_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

std::string to_json(const Input& input) {
  return std::visit(
      [](const auto& in) -> std::string {
        using T = std::decay_t<decltype(in)>;
        if constexpr (std::is_same_v<T, AxisState>) {
          return "{\"type\":\"axis\",\"axis\":\"" + std::string(to_string(in.axis)) +
                 "\",\"pos\":" + std::to_string(in.position_counts) + ",\"moving\":" +
                 b(in.moving) + ",\"limit_low\":" + b(in.limit_low) + ",\"limit_high\":" +
                 b(in.limit_high) + ",\"fault\":" + b(in.fault) + ",\"t\":" + ns(in.t_sample) +
                 "}";
        } else if constexpr (std::is_same_v<T, DisplacementSample>) {
          return "{\"type\":\"laser\",\"mm\":" + format_number(in.distance_mm) +
                 ",\"status\":\"" + std::string(to_string(in.status)) + "\",\"t\":" +
                 ns(in.t_sample) + ",\"t_arrival\":" + ns(in.t_arrival) + "}";
        } else if constexpr (std::is_same_v<T, LineStats>) {
          return "{\"type\":\"line\",\"line\":" + std::to_string(in.line) + ",\"sharpness\":" +
                 format_number(in.sharpness) + ",\"mean\":" + format_number(in.mean) +
                 ",\"t\":" + ns(in.t_sample) + "}";
        } else if constexpr (std::is_same_v<T, TimerTick>) {
          return "{\"type\":\"tick\",\"t\":" + ns(in.t) + "}";
        } else {
          return std::string("{\"type\":\"operator\",\"request\":\"") +
                 (in.kind == OperatorRequest::Kind::kStartScan ? "start_scan" : "stop") +
                 "\",\"t\":" + ns(in.t) + "}";
        }
      },
      input);
}

std::string to_json(const Output& output) {
  std::string s = "{\"state\":\"" + std::string(to_string(output.state)) + "\"";
  if (output.wake_at) s += ",\"wake_at\":" + ns(*output.wake_at);
  if (!output.commands.empty()) {
    s += ",\"commands\":[";
    for (std::size_t i = 0; i < output.commands.size(); ++i) {
      if (i) s += ',';
      s += command_json(output.commands[i]);
    }
    s += ']';
  }
  // The typed results are logged after the output's own diagnostics (result_diagnostics.h).
  const std::vector<Diagnostic> results = result_diagnostics(output);
  if (!output.diagnostics.empty() || !results.empty()) {
    s += ",\"diagnostics\":[";
    bool first = true;
    for (const auto* list : {&output.diagnostics, &results}) {
      for (const Diagnostic& d : *list) {
        if (!first) s += ',';
        first = false;
        s += diagnostic_json(d);
      }
    }
    s += ']';
  }
  s += '}';
  return s;
}

std::string to_json_record(std::uint64_t index, const Input& input, const Output& output) {
  return "{\"n\":" + std::to_string(index) + ",\"in\":" + to_json(input) +
         ",\"out\":" + to_json(output) + "}";
}

}  // namespace lf
