#include "lf/core/tilt_calibration.h"

#include <cmath>
#include <numbers>

#include "lf/core/calibration_error.h"

namespace lf {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

EdgeCrossing shadowed_edge(const Sweep& pass, double min_step_mm, const char* which) {
  std::optional<EdgeCrossing> found;
  for (const auto& e : locate_edges(pass, min_step_mm)) {
    if (e.kind != EdgeKind::kShadowed) continue;
    if (found) {
      throw CalibrationError(std::string("the ") + which +
                             " pass crossed two block ends facing the camera: use one block");
    }
    found = e;
  }
  if (!found) {
    throw CalibrationError(std::string("the ") + which +
                           " pass did not cross the block's end facing the camera: start with "
                           "the laser spot on the block or just in front of it");
  }
  return *found;
}

}  // namespace

TiltEstimate estimate_tilt(const Sweep& low_pass, const Sweep& high_pass,
                           std::int64_t raise_z_counts, double x_counts_per_mm,
                           double x_counts_per_mm_uncertainty, double min_step_mm) {
  if (raise_z_counts <= 0) throw CalibrationError("the camera must be raised between the passes");
  const EdgeCrossing low = shadowed_edge(low_pass, min_step_mm, "first");
  const EdgeCrossing high = shadowed_edge(high_pass, min_step_mm, "second");
  if (low.direction != high.direction) {
    throw CalibrationError("the two passes must run the same way");
  }
  TiltEstimate out;
  out.shift_counts = high.x_counts.value - low.x_counts.value;
  out.reading_change_mm = high.near_mm - low.near_mm;
  if (!(out.reading_change_mm > 0)) {
    throw CalibrationError("raising the camera did not lengthen the reading on the block");
  }
  // Raised, the spot sits further back: the end is reached later, towards lower counts.
  const double shift_mm = -out.shift_counts / x_counts_per_mm;
  const double s = shift_mm / out.reading_change_mm;
  if (!(s > 0 && s < 1)) {
    throw CalibrationError("the edge moved " + std::to_string(shift_mm) +
                           " mm when the camera rose: not a beam leaning back towards the camera");
  }
  const double tilt_rad = std::asin(s);
  // sigma of sin(tilt): the shift's (both edges and counts/mm), the reading change's (quantum).
  const double shift_stderr_mm =
      std::hypot(std::hypot(low.x_counts.uncertainty, high.x_counts.uncertainty) / x_counts_per_mm,
                 shift_mm * x_counts_per_mm_uncertainty / x_counts_per_mm);
  const double change_stderr_mm = 0.0498 / std::sqrt(6.0);
  const double s_stderr = std::hypot(shift_stderr_mm / out.reading_change_mm,
                                     s * change_stderr_mm / out.reading_change_mm);
  out.tilt_deg.value = tilt_rad * kRadToDeg;
  out.tilt_deg.uncertainty = s_stderr / std::cos(tilt_rad) * kRadToDeg;
  const double raise_mm = out.reading_change_mm * std::cos(tilt_rad);
  out.z_counts_per_mm.value = static_cast<double>(raise_z_counts) / raise_mm;
  out.z_counts_per_mm.uncertainty =
      out.z_counts_per_mm.value * std::hypot(change_stderr_mm / out.reading_change_mm,
                                             std::tan(tilt_rad) * s_stderr / std::cos(tilt_rad));
  return out;
}

TiltCalibration::TiltCalibration(const TiltCalibrationConfig& config)
    : CalibrationProcedure(config.tick_s, config.laser_delay_s), config_(config) {}

std::int64_t TiltCalibration::counts(double mm) const {
  return std::llround(mm * config_.x_counts_per_mm);
}

void TiltCalibration::begin(Time, Output& out) {
  x_start_counts_ = axis_state(AxisId::kX).position_counts;
  z_start_counts_ = axis_state(AxisId::kZ).position_counts;
  move_axis(AxisId::kX, x_start_counts_ + counts(config_.back_off_mm), config_.travel_speed_setting,
            out);
  phase_ = Phase::kBackOff;
}

void TiltCalibration::step(Time t, Output& out) {
  if (!move_done(AxisId::kX) || !move_done(AxisId::kZ)) return;
  const std::int64_t back_off = x_start_counts_ + counts(config_.back_off_mm);
  const std::int64_t sweep_end = back_off - counts(config_.sweep_mm);
  switch (phase_) {
    case Phase::kBackOff:
      start_recording();
      move_axis(AxisId::kX, sweep_end, config_.sweep_speed_setting, out);
      phase_ = Phase::kSweepLow;
      break;
    case Phase::kSweepLow:
      low_pass_ = take_recording();
      move_axis(AxisId::kX, back_off, config_.travel_speed_setting, out);
      phase_ = Phase::kReturnLow;
      break;
    case Phase::kReturnLow:
      move_axis(AxisId::kZ, z_start_counts_ - config_.raise_z_counts, config_.z_speed_setting, out);
      phase_ = Phase::kRaise;
      break;
    case Phase::kRaise:
      start_recording();
      move_axis(AxisId::kX, sweep_end, config_.sweep_speed_setting, out);
      phase_ = Phase::kSweepHigh;
      break;
    case Phase::kSweepHigh:
      high_pass_ = take_recording();
      move_axis(AxisId::kX, x_start_counts_, config_.travel_speed_setting, out);
      move_axis(AxisId::kZ, z_start_counts_, config_.z_speed_setting, out);
      phase_ = Phase::kRestore;
      break;
    case Phase::kRestore: {
      try {
        result_ =
            estimate_tilt(low_pass_, high_pass_, config_.raise_z_counts, config_.x_counts_per_mm,
                          config_.x_counts_per_mm_uncertainty, config_.min_step_mm);
      } catch (const CalibrationError& e) {
        fail(out, std::string("tilt calibration: ") + e.what());
        return;
      }
      Diagnostic d;
      d.name = "tilt_calibration";
      d.values = {{"t_s", to_seconds(t)},
                  {"laser_tilt_deg", result_->tilt_deg.value},
                  {"laser_tilt_deg_stderr", result_->tilt_deg.uncertainty},
                  {"z_counts_per_mm", result_->z_counts_per_mm.value},
                  {"z_counts_per_mm_stderr", result_->z_counts_per_mm.uncertainty},
                  {"shift_counts", result_->shift_counts},
                  {"reading_change_mm", result_->reading_change_mm}};
      finish(out, std::move(d));
      break;
    }
  }
}

}  // namespace lf
