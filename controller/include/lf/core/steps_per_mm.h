#pragma once
// Z stage counts per laser mm from (laser distance, Z position) pairs recorded while Z moves over
// a still target: the pre-run calibration (thesis 5.4.2).
#include <cstdint>
#include <optional>
#include <vector>

namespace lf {

struct DistancePositionPair {
  double distance_mm = 0.0;
  std::int64_t z_counts = 0;
};

/// DisplacementSensor::addCalibratedPosition / getCalibratedStepsPerMm (7.8.3), defects included:
/// a reading is stored only if it is below the last stored one; the result is the mean of
/// int(|dP|)/|dD| over consecutive stored pairs, truncated to int. The list is never cleared by
/// the thesis code (defect 9): keep one instance across scans to reproduce that.
class ThesisCompatCalibrationList {
 public:
  /// Returns true when the pair was stored. A distance below 1 mm is the thesis's "invalid".
  bool add(double distance_mm, std::int64_t z_counts);
  /// -1 when empty, as in the thesis.
  int steps_per_mm() const;
  const std::vector<DistancePositionPair>& pairs() const { return pairs_; }

 private:
  std::vector<DistancePositionPair> pairs_;
};

/// Mean of truncated pairwise ratios as above, on an already selected list of pairs.
int thesis_compat_steps_per_mm(const std::vector<DistancePositionPair>& stored_pairs);

struct LinearFit {
  double slope = 0.0;         ///< counts per mm
  double intercept = 0.0;     ///< counts at distance 0
  double slope_stderr = 0.0;  ///< standard error of the slope (counts per mm)
  double residual_rms = 0.0;  ///< counts
  std::size_t n = 0;
};

/// The thesis's pre-run on its flat table: 1555 Z counts per mm of laser reading (table 7).
inline constexpr double kThesisFlatCountsPerLaserMm = 1555.0;
/// How far the pre-run's Z counts per laser mm may lie from what flat ground gives and still be
/// believed: a slope under the spot moves it 7-11 % in the thesis (table 7, docs/fidelity.md F1: up
/// to 15 %), a few % after the tilt correction. A spot on an edge or a step while Z moves gives
/// anything.
inline constexpr double kPrerunCountsTolerance = 0.2;

/// What the pre-run reads on flat ground: z_counts_per_mm per mm of height (0: not calibrated,
/// the thesis's flat-table value) seen through a beam tilted by tilt_deg, whose reading grows by
/// 1 / cos(tilt) mm per mm of height.
double flat_counts_per_laser_mm(double z_counts_per_mm, double tilt_deg);

/// Least squares of z counts against distance over every pair; |slope| is counts per laser mm.
/// nullopt with fewer than 3 pairs or no spread in distance.
std::optional<LinearFit> fit_counts_per_mm(const std::vector<DistancePositionPair>& pairs);

}  // namespace lf
