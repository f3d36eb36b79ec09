#pragma once
// The results a controller reports as types rather than as diagnostics: what the pre-run
// measured and how the run ended. An Output carries each on the one output where it happens;
// harnesses and writers read them there. The event log writes them as the "prerun", "done" and
// "fault" diagnostics (lf/log/result_diagnostics.h), so people reading a log see them as before.
#include <cstdint>
#include <optional>
#include <string>

#include "lf/io/time.h"

namespace lf {

/// What the scan works with once the pre-run is over.
struct PreRunSummary {
  Time t{};                            ///< when the pre-run ended
  /// Z counts per mm of laser reading (the thesis's FOCUS_ZSTEPS_PER_MM, logged under that name
  /// as z_steps_per_mm); not the stage's counts per mm of height (calibration.z_counts_per_mm),
  /// which is 1/cos(tilt) times as many on a flat table: the tilted beam reads a height change
  /// 1/cos(tilt) times as long.
  double z_counts_per_laser_mm = 0.0;
  double z_counts_per_laser_mm_stderr = 0.0;  ///< 0 where the method gives none (thesis-compat)
  double x_counts_per_s = 0.0;
  double reference_distance_mm = 0.0;  ///< laser distance at the camera line: the one to follow
  /// The spot's footprint bias on a curved surface, already taken off reference_distance_mm;
  /// only where the pre-run surveyed around the reference spot (the planned policies).
  std::optional<double> reference_footprint_bias_mm;
  friend bool operator==(const PreRunSummary&, const PreRunSummary&) = default;
};

/// How a run (a scan or a calibration procedure) ended.
struct RunEnd {
  enum class Kind : std::uint8_t { kDone, kFault };
  Kind kind = Kind::kDone;
  std::string reason;  ///< for people: "scan length reached", "a stage reported a fault"
  friend bool operator==(const RunEnd&, const RunEnd&) = default;
};

}  // namespace lf
