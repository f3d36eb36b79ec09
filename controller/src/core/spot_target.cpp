#include "lf/core/spot_target.h"

namespace lf {

double scan_position_mm(double x_counts, const PreRunResult& prerun,
                        const CalibrationBelief& calibration) {
  return (static_cast<double>(prerun.x_initial_counts) - x_counts) / calibration.x_counts_per_mm;
}

SpotTarget spot_target(const ScanObservation& obs, const PreRunResult& prerun,
                       const CalibrationBelief& calibration, double sin_tilt) {
  const double beyond_mm = obs.laser.distance_mm - prerun.reference_distance_mm;
  SpotTarget t;
  t.s_mm = spot_scan_mm(scan_position_mm(obs.laser_x_counts, prerun, calibration), beyond_mm,
                        calibration.laser_offset_mm, sin_tilt);
  t.z_counts = obs.laser_z_counts + beyond_mm * prerun.z_counts_per_laser_mm;
  return t;
}

double nominal_spot_mm(const ScanObservation& obs, const PreRunResult& prerun,
                       const CalibrationBelief& calibration) {
  return scan_position_mm(obs.laser_x_counts, prerun, calibration) + calibration.laser_offset_mm;
}

}  // namespace lf
