#pragma once
// What goes into the controller and what comes out.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "lf/io/commands.h"
#include "lf/io/run_results.h"
#include "lf/io/samples.h"

namespace lf {

using Input = std::variant<AxisState, DisplacementSample, LineStats, TimerTick, OperatorRequest>;

/// Time an input carries (t_arrival for laser samples: that is when the controller can know it).
Time time_of(const Input& input);

/// kCalibrating: a calibration procedure is running (lf/core/*_calibration.h).
enum class ControllerState : std::uint8_t {
  kIdle = 0,
  kPreRun = 1,
  kScanning = 2,
  kDone = 3,
  kFault = 4,
  kCalibrating = 5,
};

std::string_view to_string(ControllerState state);

/// A named record for the logs: refocus events, warnings. Values are numbers so that logs stay
/// machine-readable; text is for people. Results a program acts on are typed (run_results.h).
struct Diagnostic {
  std::string name;
  std::vector<std::pair<std::string, double>> values;
  std::string text;
  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
  /// The value called key; nullopt when absent.
  std::optional<double> value(std::string_view key) const;
};

/// A diagnostic whose first value is t_s, the time it refers to.
Diagnostic make_diagnostic(std::string name, Time t,
                           std::vector<std::pair<std::string, double>> values,
                           std::string text = {});

struct Output {
  std::vector<Command> commands;
  std::optional<Time> wake_at;
  ControllerState state = ControllerState::kIdle;
  std::vector<Diagnostic> diagnostics;
  /// On the output where the pre-run ends.
  std::optional<PreRunSummary> prerun;
  /// On the output that ends the run (its state then kDone or kFault).
  std::optional<RunEnd> end;
  friend bool operator==(const Output&, const Output&) = default;
};

}  // namespace lf
