#pragma once
// The pre-run with correct arithmetic (every policy but thesis-compat): Z counts per mm from a
// least-squares line through the readings on the way down and back, where the sensor's averaging
// lag biases the two directions oppositely; each reading tagged with where the stages were when
// it was measured; then corrected for the surface's slope under the tilted beam (prerun_tilt.h)
// and checked against the calibrated value. The X speed is a fit to the positions X reported
// over the blind area. For the planned policies X backs up past the reference spot and returns,
// and the reference comes from the readings around it, less the spot's footprint bias
// (reference_footprint.h).
#include <vector>

#include "lf/core/prerun.h"
#include "lf/core/prerun_tilt.h"
#include "lf/core/steps_per_mm.h"

namespace lf {

class ThesisPreRun final : public PreRun {
 public:
  using PreRun::PreRun;

 private:
  std::int64_t blind_area_counts() const override;
  void add_z_reading(const ScanObservation& obs, bool down) override;
  std::size_t fit_z_counts_per_laser_mm() override;
  std::int64_t survey_counts() const override;
  void add_x_back_reading(const ScanObservation& obs, bool back) override;
  std::optional<double> reference_reading(const ScanObservation& obs) const override;
  void correct_after_reference(const ScanObservation& obs, Output& out) override;
  double x_counts_per_s(const ScanObservation& obs) const override;
  std::int64_t scan_target_counts(const ScanObservation& obs) const override;

  /// The reference spot in the scan frame, X at rest.
  double reference_spot_mm(const ScanObservation& obs) const;
  /// The reference from the readings around it, less the spot's footprint bias; kept as read
  /// where they do not lie on a smooth surface.
  void correct_reference_for_footprint(const ScanObservation& obs, Output& out);
  /// Corrects Z counts per mm for the surface's slope under the tilted beam.
  void correct_for_tilt(Time t, Output& out);
  /// Warns where Z counts per mm is not believable, and falls back to the calibrated one if
  /// there is one.
  void check_z_counts_per_mm(Time t, Output& out);

  std::vector<DistancePositionPair> pairs_;
  std::vector<BackMoveReading> back_move_;  ///< readings while X moves back (tilt correction)
  std::vector<BackMoveReading> survey_;     ///< readings past the reference spot and back to it
};

}  // namespace lf
