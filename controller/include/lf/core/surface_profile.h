#pragma once
// The surface profile along the laser track, rebuilt from what the controller was told during a
// run: laser distances and the stage positions at the time each reading was taken. Nothing here
// knows the true surface; this is how a real object becomes a simulated one.
//
// Geometry (as in the rig, docs/rig.md): the beam is tilted tilt_deg from vertical in the scan
// plane, crosses the focal plane laser_offset_mm ahead of the camera line at the reading
// standoff_mm, and leans back towards the camera line as it goes down. Z counts grow downwards. A
// reading d with the focal plane at height z_f then hits the surface at
//   height = z_f + (standoff_mm - d) * cos(tilt),  x = x_fov + laser_offset_mm + (standoff_mm - d)
//   * sin(tilt),
// and the pre-run Z calibration (counts per laser mm, k) gives z_f = z_f0 - dz_counts * cos(tilt) /
// k.
#include <cstdint>
#include <vector>

#include "lf/core/steps_per_mm.h"
#include "lf/io/events.h"

namespace lf {

struct ProfileGeometry {
  double tilt_deg = 15.0;
  double laser_offset_mm = 13.65;
  double standoff_mm = 170.0;  ///< the reading with the surface at the focal plane
  double x_counts_per_mm = 631.0;
  /// The sensor's moving-average window ((average_count - 1) / raw rate): a reading describes
  /// the surface half a window before its t_sample.
  double laser_window_s = 74.0 / 750.0;
};

struct ProfilePoint {
  double x_mm = 0.0;       ///< along the scan from the camera line's start position
  double height_mm = 0.0;  ///< above the focal plane at the start of the run
};

struct RebuiltProfile {
  std::vector<ProfilePoint> samples;  ///< one per valid laser reading, in time order
  LinearFit z_calibration;            ///< Z counts per laser mm from the pre-run's own pairs
  std::int64_t x_initial_counts = 0;  ///< X at the start request: the scan's origin
  std::int64_t z_initial_counts = 0;
};

/// Rebuilds the profile from a run's inputs in dispatch order. The Z calibration is the least
/// squares of the pre-run's (distance, Z) pairs (every tick after the start request with Z moving
/// and X not yet moved), both directions, as the corrected pre-run does. Throws lf::InputError
/// when the inputs hold no start request, no stage positions or too few pre-run pairs.
RebuiltProfile rebuild_surface_profile(const std::vector<Input>& inputs,
                                       const ProfileGeometry& geometry);

/// One point per bin_mm of x that holds samples: the samples' mean x and median height. The
/// result's x strictly increases.
std::vector<ProfilePoint> binned_profile(std::vector<ProfilePoint> samples, double bin_mm);

}  // namespace lf
