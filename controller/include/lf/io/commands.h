#pragma once
// Commands the controller sends to devices.
#include <cstdint>
#include <variant>

#include "lf/io/samples.h"

namespace lf {

/// A stage command. Speeds are the controller's integer speed setting (8SMC1 semantics: the
/// stage maps it to counts/s); a move starts at the last speed set on that axis.
struct AxisCommand {
  enum class Kind : std::uint8_t { kMoveAbsolute = 0, kMoveRelative = 1, kSetSpeed = 2, kStop = 3 };
  AxisId axis = AxisId::kX;
  Kind kind = Kind::kStop;
  std::int64_t value = 0;  ///< target counts, relative counts, or speed setting
  friend bool operator==(const AxisCommand&, const AxisCommand&) = default;
};

struct CameraCommand {
  /// kStart / kStop: the scan's line capture. kCaptureWindow: with the camera still, capture
  /// `frames` frames and report the mean of each focus-window sample over them (a CameraWindow
  /// input); the focus window and the channel are the camera's set-up, not the controller's.
  enum class Kind : std::uint8_t { kStart = 0, kStop = 1, kCaptureWindow = 2 };
  Kind kind = Kind::kStart;
  std::int32_t frames = 0;  ///< kCaptureWindow only
  friend bool operator==(const CameraCommand&, const CameraCommand&) = default;
};

using Command = std::variant<AxisCommand, CameraCommand>;

inline AxisCommand move_absolute(AxisId axis, std::int64_t target_counts) {
  return {axis, AxisCommand::Kind::kMoveAbsolute, target_counts};
}
inline AxisCommand set_speed(AxisId axis, std::int64_t setting) {
  return {axis, AxisCommand::Kind::kSetSpeed, setting};
}
inline AxisCommand stop_axis(AxisId axis) { return {axis, AxisCommand::Kind::kStop, 0}; }

}  // namespace lf
