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
#include "lf/io/scan_events.h"

namespace lf {

using Input =
    std::variant<AxisState, DisplacementSample, ZRequest, TimerTick, OperatorRequest, CameraWindow>;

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

/// A named record for the logs. Values are numbers so that logs stay machine-readable; text is
/// for people. What programs act on is typed: the results in Output (run_results.h), and the
/// scan's events in the record that logs them (event, scan_events.h).
struct Diagnostic {
  std::string name;
  std::vector<std::pair<std::string, double>> values;
  std::string text;
  /// Set by the make_* functions below for the events they log; empty for other records.
  ScanEvent event;
  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
  /// The value called key; nullopt when absent.
  std::optional<double> value(std::string_view key) const;
  const RefocusEvent* refocus() const { return std::get_if<RefocusEvent>(&event); }
  const PauseEvent* pause() const { return std::get_if<PauseEvent>(&event); }
  const WarningEvent* warning() const { return std::get_if<WarningEvent>(&event); }
  const ZClampEvent* z_clamp() const { return std::get_if<ZClampEvent>(&event); }
};

using DiagnosticValues = std::vector<std::pair<std::string, double>>;

/// A diagnostic whose first value is t_s, the time it refers to.
Diagnostic make_diagnostic(std::string name, Time t, DiagnosticValues values,
                           std::string text = {});

/// "refocus": t_s, x_mm, adjust_mm, speed_setting, velocity_printed (if any), target_counts.
Diagnostic make_refocus(const RefocusEvent& e, std::string text = {});
/// "pause": t_s, x_mm, edge_mm, duration_s.
Diagnostic make_pause(const PauseEvent& e, std::string text);
/// "warning": t_s, then values.
Diagnostic make_warning(Time t, DiagnosticValues values, std::string text);
/// "z_clamped": t_s, then values.
Diagnostic make_z_clamped(Time t, DiagnosticValues values, std::string text);
/// For a diagnostic read back from a log: sets logged.event when the record is exactly what the
/// make_* function of that event writes; anything else (a refocus record of another shape, say)
/// stays a plain record.
void attach_scan_event(Diagnostic& logged);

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
