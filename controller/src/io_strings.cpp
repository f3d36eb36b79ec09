// Names for the contract's enums (logs and messages use these) and small accessors.
#include <type_traits>

#include "lf/io/events.h"

namespace lf {

std::string_view to_string(AxisId axis) { return axis == AxisId::kX ? "X" : "Z"; }

std::string_view to_string(DistanceStatus status) {
  switch (status) {
    case DistanceStatus::kValid: return "valid";
    case DistanceStatus::kNoTarget: return "no_target";
    case DistanceStatus::kSaturated: return "saturated";
    case DistanceStatus::kError: return "error";
  }
  return "error";
}

std::string_view to_string(ControllerState state) {
  switch (state) {
    case ControllerState::kIdle: return "idle";
    case ControllerState::kPreRun: return "prerun";
    case ControllerState::kScanning: return "scanning";
    case ControllerState::kDone: return "done";
    case ControllerState::kFault: return "fault";
    case ControllerState::kCalibrating: return "calibrating";
  }
  return "fault";
}

Time time_of(const Input& input) {
  return std::visit(
      [](const auto& in) -> Time {
        using T = std::decay_t<decltype(in)>;
        if constexpr (std::is_same_v<T, DisplacementSample>) {
          return in.t_arrival;
        } else if constexpr (std::is_same_v<T, AxisState>) {
          return in.t_sample;
        } else {
          return in.t;
        }
      },
      input);
}

std::optional<double> Diagnostic::value(std::string_view key) const {
  for (const auto& [k, v] : values) {
    if (k == key) return v;
  }
  return std::nullopt;
}

Diagnostic make_diagnostic(std::string name, Time t,
                           std::vector<std::pair<std::string, double>> values, std::string text) {
  Diagnostic d;
  d.name = std::move(name);
  d.values.emplace_back("t_s", to_seconds(t));
  for (auto& v : values) d.values.push_back(std::move(v));
  d.text = std::move(text);
  return d;
}

}  // namespace lf
