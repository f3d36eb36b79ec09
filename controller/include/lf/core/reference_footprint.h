#pragma once
// The reference distance from the readings around the camera line's start, freed of the spot's
// footprint bias on a curved surface and of the single reading's quantisation.
//
// The laser reads the centroid over its spot (1/e^2 diameter 2.1-2.3 mm), not the point under the
// beam's axis. On a plane the two agree up to a constant every reading shares. On a curved
// surface they do not: the spot lies h'' var_x / 2 off the surface's tangent on average, where
// var_x is the footprint's spread along the scan. A Gaussian spot of 1/e^2 radius r has r^2 / 4
// across the beam; a beam tilted by t onto a slope k stretches it along the scan by
// 1 / (cos t - k sin t), and a surface raised by dh shortens the reading by
// dh / (cos t - k sin t). So the reading is longer than the axis distance by
//     bias = -h'' r^2 / (8 (cos t - k sin t)^3).
// The reference, one reading at one place, carries its bias into every height the scan follows:
// on the stone's start (h'' about -0.14 / mm as the readings show it, on a slope of 0.8) that is
// 0.05 mm. Elsewhere on a smooth track the bias is a few thousandths.
//
// The curvature comes from a quadratic fitted to the readings around the reference spot, on both
// sides of it: the pre-run backs X up past the camera line and returns
// (scan_controller_reference.cpp). The readings are the spot's own, so the fit has the
// footprint-averaged curvature, which is what the bias needs. The same fit gives the reference
// itself: its reading at the reference spot, from some thirty readings, where the single reading
// at rest is quantised to 0.05 mm. Across the track the footprint also spans 2.2 mm; that
// curvature the track's readings cannot show, and it is left out.
#include <cstddef>
#include <string>
#include <vector>

#include "lf/core/prerun_tilt.h"

namespace lf {

struct ReferenceFootprintParams {
  /// Readings with their spots within this of the reference spot are fitted: wider than the
  /// stretched footprint (about +-1.4 mm on the stone's start), narrow enough for a quadratic.
  double half_span_mm = 2.5;
  /// At least this many readings on each side, more than 0.5 mm from the reference spot. At high
  /// speed (0.6 mm per reading) the move back leaves three after it: too few for a fit that beats
  /// the single reading (arm at high speed, 5 seeds: RMS 0.289 mm kept, 0.305 fitted).
  std::size_t min_readings_per_side = 4;
  /// Above this residual RMS the readings do not lie on a smooth surface (an edge, print, a
  /// specular patch): no correction.
  double max_residual_mm = 0.1;
  /// A larger correction than this means a surface curved too tightly for a quadratic over the
  /// span, or a fit thrown by a few readings: none is made.
  double max_bias_mm = 0.25;
};

struct ReferenceFootprint {
  double curvature_per_mm = 0.0;  ///< h'' at the reference spot (height up, along the scan)
  double slope = 0.0;             ///< dh/ds there
  double residual_mm = 0.0;       ///< RMS of the readings' heights about the quadratic
  /// The quadratic's reading at the reference spot: some thirty readings, where the single one
  /// at rest is quantised to the 12-bit output's 0.05 mm.
  double distance_mm = 0.0;
  std::size_t readings = 0;
  double bias_mm = 0.0;  ///< how much longer the reading is than the axis distance (0 if rejected)
  /// Empty when the bias is usable; else why it is not, as a sentence for the run's log.
  std::string rejected;
};

/// readings: (camera line's scan position, distance) with Z at its pre-run start, as the pre-run
/// took them near the reference. reference_spot_mm: the reference reading's spot in the scan
/// frame. spot_radius_mm: the 1/e^2 radius at the reference distance (ild1302::spot_diameter_mm).
ReferenceFootprint reference_footprint(const std::vector<BackMoveReading>& readings,
                                       double reference_distance_mm, double reference_spot_mm,
                                       double laser_offset_mm, double tilt_deg,
                                       double spot_radius_mm,
                                       const ReferenceFootprintParams& params = {});

/// The bias above for a curvature h'' and slope k under a beam tilted tilt_deg.
double footprint_bias_mm(double curvature_per_mm, double slope, double tilt_deg,
                         double spot_radius_mm);

}  // namespace lf
