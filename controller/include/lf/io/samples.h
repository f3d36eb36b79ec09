#pragma once
// Typed samples that devices push to the controller.
#include <cstdint>
#include <string_view>
#include <vector>

#include "lf/io/time.h"

namespace lf {

/// The two motorised axes of the rig: X scans, Z refocuses (moves the camera).
enum class AxisId : std::uint8_t { kX = 0, kZ = 1 };

std::string_view to_string(AxisId axis);

/// Position report of one stage, in its native counts (open-loop step counter).
struct AxisState {
  AxisId axis = AxisId::kX;
  std::int64_t position_counts = 0;
  bool moving = false;
  bool limit_low = false;   ///< at the low-count travel end (limit switch closed)
  bool limit_high = false;  ///< at the high-count travel end
  bool fault = false;       ///< controller reported an error (lost connection, overload)
  Time t_sample{};
  friend bool operator==(const AxisState&, const AxisState&) = default;
};

/// Why a displacement sample carries no distance.
enum class DistanceStatus : std::uint8_t {
  kValid = 0,
  kNoTarget = 1,   ///< out of range or too weak a return (raw below 40 or above 4055)
  kSaturated = 2,  ///< too much light on the receiver (lamp, specular patch)
  kError = 3,      ///< garbage from the device or transport
};

std::string_view to_string(DistanceStatus status);

/// One laser triangulation reading (already averaged by the sensor), distance along the beam.
struct DisplacementSample {
  double distance_mm = 0.0;  ///< meaningful only when status == kValid
  DistanceStatus status = DistanceStatus::kNoTarget;
  Time t_sample{};   ///< when the sensor measured it
  Time t_arrival{};  ///< when it reached the application
  bool valid() const { return status == DistanceStatus::kValid; }
  friend bool operator==(const DisplacementSample&, const DisplacementSample&) = default;
};

/// The wake-up the controller asked for with Output::wake_at.
struct TimerTick {
  Time t{};
  friend bool operator==(const TimerTick&, const TimerTick&) = default;
};

/// A Z stage command asked of the controller from outside it. A controller running
/// FocusPolicy::kOracleDriven sends it as its own while it scans; any other refuses it. The
/// oracles (sim only: they read the true surface) drive Z this way, so that a run's log holds
/// every command that moved Z and the run replays like any other.
struct ZRequest {
  enum class Kind : std::uint8_t { kMoveAbsolute = 0, kSetSpeed = 1 };
  Kind kind = Kind::kMoveAbsolute;
  std::int64_t value = 0;  ///< target counts, or speed setting
  Time t{};
  friend bool operator==(const ZRequest&, const ZRequest&) = default;
};

/// The camera's answer to CameraCommand::kCaptureWindow: each focus-window sample averaged over
/// the frames (a still camera sees one line in all of them, so averaging only cuts the noise).
struct CameraWindow {
  std::vector<double> samples;
  std::int32_t frames = 0;
  Time t{};  ///< when the last frame was read out
  friend bool operator==(const CameraWindow&, const CameraWindow&) = default;
};

/// What an operator (or a batch script standing in for one) asks for.
struct OperatorRequest {
  enum class Kind : std::uint8_t { kStartScan = 0, kStop = 1 };
  Kind kind = Kind::kStartScan;
  Time t{};
  friend bool operator==(const OperatorRequest&, const OperatorRequest&) = default;
};

}  // namespace lf
