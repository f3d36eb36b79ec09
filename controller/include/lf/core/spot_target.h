#pragma once
// Where a laser reading was taken along the scan and the Z position that focuses the camera there:
// the tagging every refocus policy shares.
//
// A reading longer than the reference saw the surface lower than the focal plane, where the tilted
// beam is nearer the camera line by (d - d_ref) * sin(tilt). The Z counts per laser mm are the
// flat-surface value (the pre-run corrects them), so the height needs no more.
#include "lf/core/controller_config.h"
#include "lf/core/scan_observation.h"

namespace lf {

/// Scan position of the camera line at X = x_counts, in mm from the scan's start. The scan runs
/// towards lower X counts (the thesis's startBackward).
double scan_position_mm(double x_counts, const PreRunResult& prerun,
                        const CalibrationBelief& calibration);

/// Scan position of a reading's spot for the camera line at camera_scan_mm: beyond_mm longer than
/// the reference, the tilted beam met the surface that much lower, nearer the camera line.
inline double spot_scan_mm(double camera_scan_mm, double beyond_mm, double laser_offset_mm,
                           double sin_tilt) {
  return camera_scan_mm + laser_offset_mm - beyond_mm * sin_tilt;
}

struct SpotTarget {
  double s_mm = 0.0;      ///< scan position of the spot when the reading was measured
  double z_counts = 0.0;  ///< Z position that puts that point in focus
};

/// For a valid reading. sin_tilt: of the believed beam tilt (0 for none).
SpotTarget spot_target(const ScanObservation& obs, const PreRunResult& prerun,
                       const CalibrationBelief& calibration, double sin_tilt);

/// Where the spot of an invalid reading would be on a surface at the reference distance.
double nominal_spot_mm(const ScanObservation& obs, const PreRunResult& prerun,
                       const CalibrationBelief& calibration);

}  // namespace lf
