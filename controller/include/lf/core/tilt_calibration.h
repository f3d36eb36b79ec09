#pragma once
// Laser tilt from data (the thesis never measured it, 5.4.2): sweep the laser over a block's end
// at two heights of the camera. Raising the camera by dz moves the spot, at the height of the
// block's top, back by dz * tan(tilt), so the end is crossed that much later; the same raise
// lengthens the reading on the top by dz / cos(tilt). Their ratio is sin(tilt), with no need to
// know Z counts per mm: shift_mm = reading_change_mm * sin(tilt). The end used is the one facing
// the camera (in the beam's shadow: a clean step at any tilt, lf/core/block_edges.h); both passes
// run the same way at the same speed, so the sensor's delay cancels in the shift.
#include <cstdint>
#include <optional>

#include "lf/core/block_edges.h"
#include "lf/core/calibration_procedure.h"

namespace lf {

struct TiltEstimate {
  Estimate tilt_deg;
  /// Z counts per real mm (the raise in counts over dz = reading change * cos(tilt)).
  Estimate z_counts_per_mm;
  double shift_counts = 0.0;       ///< the edge crossed this much later (signed, X counts)
  double reading_change_mm = 0.0;  ///< on the block's top, high minus low
};

/// low_pass, high_pass: one sweep each over the block's end facing the camera, the second with
/// the camera raised by raise_z_counts (positive; the Z stage moves the camera up towards lower
/// counts). Throws CalibrationError when a pass did not cross that end or the shift is not one
/// a beam leaning back towards the camera gives.
TiltEstimate estimate_tilt(const Sweep& low_pass, const Sweep& high_pass,
                           std::int64_t raise_z_counts, double x_counts_per_mm,
                           double x_counts_per_mm_uncertainty = 0.0, double min_step_mm = 5.0);

struct TiltCalibrationConfig {
  double x_counts_per_mm = 631.0;  ///< from the X calibration
  double x_counts_per_mm_uncertainty = 0.0;
  double back_off_mm = 15.0;  ///< as the X calibration: the sweep starts before the block
  double sweep_mm = 35.0;     ///< from there, far enough to cross the end at both heights
  /// 12.8 mm on the thesis rig: the edge moves 3.4 mm at 15 deg.
  std::int64_t raise_z_counts = 20000;
  std::int64_t sweep_speed_setting = 300;
  std::int64_t travel_speed_setting = 700;
  std::int64_t z_speed_setting = 600;
  double min_step_mm = 5.0;
  double tick_s = 0.02;
  double laser_delay_s = 0.0;
};

class TiltCalibration final : public CalibrationProcedure {
 public:
  explicit TiltCalibration(const TiltCalibrationConfig& config);
  const std::optional<TiltEstimate>& result() const { return result_; }

 private:
  enum class Phase { kBackOff, kSweepLow, kReturnLow, kRaise, kSweepHigh, kRestore };
  void begin(Time t, Output& out) override;
  void step(Time t, Output& out) override;
  std::int64_t counts(double mm) const;

  TiltCalibrationConfig config_;
  Phase phase_ = Phase::kBackOff;
  std::int64_t x_start_counts_ = 0, z_start_counts_ = 0;
  Sweep low_pass_, high_pass_;
  std::optional<TiltEstimate> result_;
};

}  // namespace lf
