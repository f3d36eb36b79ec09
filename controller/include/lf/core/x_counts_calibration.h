#pragma once
// X counts per mm with a flat block of user-measured length (thesis 5.4.1, CalibrationDialog
// performXCalibration): sweep the laser over the whole block at constant speed, there and back,
// and divide the counts between its two ends by the length. Unlike the thesis, each end is
// located to a fraction of the sample spacing (lf/core/block_edges.h), every reading is tagged
// with the X position at its measurement time and each end is crossed both ways, so neither the
// polling rate, the speed nor the sensor's averaging delay biases the result, and the end in the
// beam's shadow is placed with the block's and the table's reflectance ratio fitted (a block that
// reflects more than the table reads half its step before the edge).
#include <cstdint>
#include <optional>

#include "lf/core/block_edges.h"
#include "lf/core/calibration_procedure.h"

namespace lf {

struct XCountsEstimate {
  Estimate counts_per_mm;
  /// The block's ends as X counts, free of the sensor's delay: the end facing the camera (in
  /// the beam's shadow) and the one facing away (lit).
  Estimate shadowed_counts, lit_counts;
  Estimate delay_s;              ///< the sensor's delay the two passes show
  bool lit_wall_hidden = false;  ///< the lit end came from the coarser hidden-wall estimate
  /// The block's top over the table at the laser line, as the shadowed end's climb shows it;
  /// nullopt where that fit failed and the end was placed half-way up its step.
  std::optional<double> reflectance_ratio;
};

/// From two passes over the whole block at one speed, one each way. Each end is crossed twice,
/// so the sensor's delay cancels. Throws CalibrationError unless each pass crossed exactly one
/// end of each kind.
XCountsEstimate estimate_x_counts_per_mm(const Sweep& forward_pass, const Sweep& backward_pass,
                                         double block_length_mm, double min_step_mm = 5.0);

struct XCountsCalibrationConfig {
  double block_length_mm = 50.0;  ///< measured by the user (calliper)
  /// The procedure first backs the spot off by this much, so the sweep starts before the block
  /// whether the spot started just in front of it (the thesis's instruction) or on it.
  double back_off_mm = 15.0;
  double margin_mm = 15.0;                  ///< the sweep runs this far past the block's length
  std::int64_t sweep_speed_setting = 300;   ///< 2661 counts/s on the thesis rig (4.2 mm/s)
  std::int64_t travel_speed_setting = 700;  ///< the thesis's calibration speed
  /// Only plans the travel; the result does not depend on it.
  double planning_counts_per_mm = 631.0;
  double min_step_mm = 5.0;  ///< the block must stand at least this far above the table
  double tick_s = 0.02;
  double laser_delay_s = 0.0;
};

class XCountsCalibration final : public CalibrationProcedure {
 public:
  explicit XCountsCalibration(const XCountsCalibrationConfig& config);
  const std::optional<XCountsEstimate>& result() const { return result_; }
  const Sweep& forward_pass() const { return forward_; }
  const Sweep& backward_pass() const { return backward_; }

 private:
  enum class Phase { kBackOff, kForward, kBackward, kReturn };
  void begin(Time t, Output& out) override;
  void step(Time t, Output& out) override;
  std::int64_t counts(double mm) const;

  XCountsCalibrationConfig config_;
  Phase phase_ = Phase::kBackOff;
  std::int64_t x_start_counts_ = 0;
  Sweep forward_, backward_;
  std::optional<XCountsEstimate> result_;
};

}  // namespace lf
