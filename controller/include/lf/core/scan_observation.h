#pragma once
// What the controller knows at one timer tick: the newest stage positions and laser reading.
#include <cstdint>

#include "lf/io/samples.h"

namespace lf {

struct ScanObservation {
  Time t{};
  std::int64_t x_counts = 0;
  std::int64_t z_counts = 0;
  bool x_moving = false;
  bool z_moving = false;
  bool z_at_limit = false;
  DisplacementSample laser;
  /// The stages when the laser reading was measured: interpolated between their reports at the
  /// reading's t_sample minus the calibrated sensor delay; x_counts / z_counts without one.
  double laser_x_counts = 0.0;
  double laser_z_counts = 0.0;
};

/// Where the scan started and what the pre-run measured: the frame every refocus works in.
struct PreRunResult {
  std::int64_t x_initial_counts = 0;  ///< X position at the start (the camera line at s = 0)
  std::int64_t z_initial_counts = 0;
  /// Z counts per mm of laser reading (see PreRunSummary::z_counts_per_laser_mm).
  double z_counts_per_laser_mm = 0.0;
  double z_counts_per_laser_mm_stderr = 0.0;  ///< 0 where the method gives none (thesis-compat)
  double x_counts_per_s = 0.0;
  double reference_distance_mm = 0.0;  ///< laser distance at the camera line: the one to follow
  /// The spot's footprint bias there on a curved surface, taken off reference_distance_mm
  /// (reference_footprint.h; the planned policies only, else 0).
  double reference_footprint_bias_mm = 0.0;
  std::int64_t x_scan_target_counts = 0;  ///< where the scan move goes (to resume after a stop)
};

}  // namespace lf
