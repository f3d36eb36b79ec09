#pragma once
// The events during a scan that programs act on, as types: the refocus.csv rows, the
// pause-and-adjust stops, the warnings for the operator and the Z targets clamped to the travel.
// Each travels inside the Diagnostic that logs it (Diagnostic::event), which the functions in
// events.h build from the event, so that the log's record and the type never disagree.
#include <cstdint>
#include <optional>
#include <variant>

namespace lf {

/// A Z adjustment during the scan.
struct RefocusEvent {
  double t_s = 0.0;
  double x_mm = 0.0;       ///< the camera line's scan position when the move was sent
  double adjust_mm = 0.0;  ///< in laser mm, thesis sign: positive moves the camera up
  std::int64_t speed_setting = 0;
  std::int64_t target_counts = 0;
  /// thesis-compat: the velocity the thesis code printed for the move (not the one it sent).
  std::optional<std::int64_t> velocity_printed;
  friend bool operator==(const RefocusEvent&, const RefocusEvent&) = default;
};

/// X stopped for Z at a step and resumed (pause-and-adjust), logged when it resumes.
struct PauseEvent {
  double t_s = 0.0;
  double x_mm = 0.0;
  double edge_mm = 0.0;     ///< where the step it stopped for is
  double duration_s = 0.0;  ///< from the stop to the resume
  friend bool operator==(const PauseEvent&, const PauseEvent&) = default;
};

/// Something the operator should know; the diagnostic's text says what.
struct WarningEvent {
  double t_s = 0.0;
  friend bool operator==(const WarningEvent&, const WarningEvent&) = default;
};

/// A Z target clamped to the travel; the diagnostic's values say which and where.
struct ZClampEvent {
  double t_s = 0.0;
  friend bool operator==(const ZClampEvent&, const ZClampEvent&) = default;
};

using ScanEvent = std::variant<std::monostate, RefocusEvent, PauseEvent, WarningEvent, ZClampEvent>;

}  // namespace lf
