#pragma once
// Laser-to-FOV distance (thesis 5.4.3, CalibrationDialog performLaserCalibration): the user puts
// a flat block's edge on the camera line, with the camera focused on the block's top; X moves the
// spot back towards the edge and the distance moved until the spot reaches it is the offset.
// Unlike the thesis (first sample past a 10 mm jump), the edge is located to a fraction of the
// sample spacing and crossed in both directions at the same speed: the sensor's averaging delays
// the reading by the same time either way, so the mean of the two crossings is free of it, and
// their difference measures that delay, which the other calibrations and the scan then use.
//
// The thesis's set-up is the one to use: the block ahead of the camera line, its end facing the
// camera on the line. That end is in the beam's shadow, a clean step at any tilt; its half-step
// point is where half the spot has left the top, provided top and table reflect alike (a brighter
// top pulls it by up to ~0.15 mm; lf/core/block_edges.h). The far end would be found on its lit
// wall, which the receiver cannot see when the tilt is below the triangulation angle.
#include <cstdint>
#include <optional>

#include "lf/core/block_edges.h"
#include "lf/core/calibration_procedure.h"

namespace lf {

struct LaserOffsetEstimate {
  Estimate offset_mm;
  /// How long before its tagged time a reading was measured, beyond the delay already applied.
  Estimate residual_delay_s;
  EdgeCrossing back, forth;  ///< the crossing moving the spot back, and the one returning
  double edge_counts = 0.0;  ///< X position with the spot on the edge, free of the delay
};

/// start_counts: X with the edge on the camera line. Each pass must cross the edge once.
/// Throws CalibrationError otherwise.
LaserOffsetEstimate estimate_laser_offset(const Sweep& back_pass, const Sweep& forth_pass,
                                          double start_counts, double x_counts_per_mm,
                                          double x_counts_per_mm_uncertainty = 0.0,
                                          double min_step_mm = 5.0);

struct LaserOffsetCalibrationConfig {
  double x_counts_per_mm = 631.0;  ///< from the X calibration
  double x_counts_per_mm_uncertainty = 0.0;
  double max_travel_mm = 60.0;  ///< gives up if the spot has not reached an edge by then
  /// How far past the first jump of the reading the spot goes before turning back, so the edge's
  /// whole transition and the plateau beyond it are recorded.
  double settle_mm = 10.0;
  std::int64_t sweep_speed_setting = 200;  ///< the thesis's calibration speed (2.8 mm/s)
  double min_step_mm = 5.0;
  double tick_s = 0.02;
  double laser_delay_s = 0.0;
};

class LaserOffsetCalibration final : public CalibrationProcedure {
 public:
  explicit LaserOffsetCalibration(const LaserOffsetCalibrationConfig& config);
  const std::optional<LaserOffsetEstimate>& result() const { return result_; }

 private:
  enum class Phase { kBack, kStopping, kForth };
  void begin(Time t, Output& out) override;
  void step(Time t, Output& out) override;
  std::int64_t counts(double mm) const;
  bool reached_edge();

  LaserOffsetCalibrationConfig config_;
  Phase phase_ = Phase::kBack;
  std::int64_t x_start_counts_ = 0;
  Sweep back_pass_;
  std::optional<double> start_level_mm_;
  std::optional<double> jump_counts_;
  std::optional<LaserOffsetEstimate> result_;
};

}  // namespace lf
