#pragma once
// Which readings marked valid can be distances at all. The ILD1302-200 reports 60..260 mm from
// the sensor (lf/io/ild1302.h); a number far outside that is no measurement but a garbled frame,
// a unit mix-up or a corrupted log, and one such reading turned into a Z target sends the stage
// to the end of its travel. The bound is generous on purpose: readings outside the measuring
// range but near it still reach the policies, whose own filters (the track map's outlier
// rejection, the thesis's `< 1` test) are what the thesis and its logs are explained by.
#include <cmath>

#include "lf/io/ild1302.h"

namespace lf {

/// A metre either way: almost four times the far end of the ILD1302-200's range
/// (ild1302::kRangeStartMm + ild1302::kRangeMm = 260 mm), and farther than a sensor mounted
/// ahead of the camera on a rig like this one, whatever its model, could read.
inline constexpr double kPlausibleDistanceMm = 1000.0;
static_assert(kPlausibleDistanceMm > 2 * (ild1302::kRangeStartMm + ild1302::kRangeMm));

/// Finite and within kPlausibleDistanceMm of the sensor.
inline bool plausible_distance(double distance_mm) {
  return std::isfinite(distance_mm) && std::abs(distance_mm) <= kPlausibleDistanceMm;
}

}  // namespace lf
