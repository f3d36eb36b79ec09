#pragma once
// The pre-run's Z counts per laser mm on a sloped surface (thesis 5.4.2, fig. 23 right; table 7:
// arm +11.2 %, stone +7.2 %). While Z moves by dz the tilted beam's spot slides along x by
// dz * tan(tilt), onto surface that is higher or lower by slope * dz * tan(tilt), so the reading
// changes by dz / (cos(tilt) (1 - slope tan(tilt))) instead of dz / cos(tilt): fitted as they are,
// the pairs give (1 - slope tan(tilt)) times the flat-surface value every adjustment needs.
//
// The correction: map the surface just behind the pre-run's spot from the readings the pre-run
// takes while X moves back by the laser offset (Z still), each placed where its spot was; place
// each pre-run pair's spot the same way; and replace its reading by the one a flat surface at the
// height under the pairs' mean spot would have given. The corrected pairs are fitted as before.
#include <optional>
#include <vector>

#include "lf/core/steps_per_mm.h"
#include "lf/core/tagged_reading.h"

namespace lf {

/// A reading during the move back: the camera line's scan position then, and the distance.
struct BackMoveReading {
  double scan_mm = 0.0;
  double distance_mm = 0.0;
};

struct TiltCorrectedFit {
  Estimate counts_per_mm;  ///< |slope| of Z counts against the corrected readings
  Estimate surface_slope;  ///< dz/dx along the scan at the pairs' mean spot
  double spot_mm = 0.0;    ///< that spot, in the scan frame
  std::size_t surface_readings = 0;
};

/// pairs: the pre-run's (distance, Z counts), taken with X at scan 0. back_move: readings from
/// the move back, in order, Z at its start. reference_distance_mm: the reading at the camera
/// line's start (the focal plane's distance). The surface is fitted over spots within window_mm
/// behind the move's first. nullopt with too few readings or pairs.
std::optional<TiltCorrectedFit> tilt_corrected_counts_per_mm(
    const std::vector<DistancePositionPair>& pairs, const std::vector<BackMoveReading>& back_move,
    double reference_distance_mm, double laser_offset_mm, double tilt_deg, double window_mm = 3.0);

}  // namespace lf
