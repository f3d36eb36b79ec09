#include "lf/core/thesis_compat_refocus.h"

#include <cmath>
#include <cstdlib>

namespace lf {

ThesisCompatRefocus::ThesisCompatRefocus(const ControllerConfig& config, const PreRunResult& prerun,
                                         std::int64_t x_last_refocus_counts)
    // The thesis keeps these in ints (FOCUS_REFOCUS_DIST, FOCUS_XSTEPS_PER_MM,
    // FOCUS_MEASUREMENT_DISPLACEMENT, getCalibratedStepsPerMm): 13.65 mm becomes 13 mm.
    : RefocusPolicy(prerun),
      refocus_dist_mm_(static_cast<int>(config.refocus_period_mm)),
      x_steps_per_mm_(static_cast<int>(config.calibration.x_counts_per_mm)),
      laser_offset_mm_(static_cast<int>(config.calibration.laser_offset_mm)),
      z_steps_per_mm_(static_cast<int>(prerun.z_counts_per_laser_mm)),
      law_{config.calibration.z_velocity_a, config.calibration.z_velocity_b},
      travel_(config),
      x_last_refocus_counts_(x_last_refocus_counts) {}

void ThesisCompatRefocus::add_sample(const ScanObservation& obs) {
  // getDisplacement() returns 0 for anything outside raw 40..4055.
  const double displacement = obs.laser.valid() ? obs.laser.distance_mm : 0.0;
  if (displacement < 1) return;
  FocusPoint point;
  point.xpos_in_um = static_cast<int>(
      (static_cast<double>(obs.x_counts - prerun_.x_initial_counts) / x_steps_per_mm_ -
       laser_offset_mm_) *
      1000);
  const double displacement_in_mm = displacement - prerun_.reference_distance_mm;
  // The thesis's int cast, saturated where the thesis program's would be undefined; NaN (which
  // passes the `< 1` test) gives no point.
  const auto zfinal =
      saturating_int(static_cast<double>(obs.z_counts) + displacement_in_mm * z_steps_per_mm_);
  if (!zfinal) return;
  point.zfinal_position = *zfinal;
  points_.push_back(point);
}

void ThesisCompatRefocus::refocus(const ScanObservation& obs, Output& out) {
  const std::int64_t xcur = obs.x_counts;
  const std::int64_t zcur = obs.z_counts;
  // Integer division: fires once 4 whole mm have passed for FOCUS_REFOCUS_DIST = 3 (defect 1).
  if (std::llabs((xcur - x_last_refocus_counts_) / x_steps_per_mm_) <= std::abs(refocus_dist_mm_)) {
    return;
  }
  x_last_refocus_counts_ = xcur;
  if (points_.empty()) return;
  std::int64_t zfinal_requested = zcur;
  // Truncated to whole mm before comparing (defect 2).
  const int target_xpos = static_cast<int>(
      static_cast<double>(xcur - prerun_.x_initial_counts) / x_steps_per_mm_ - refocus_dist_mm_);
  while (!points_.empty() && points_.front().xpos_in_um >= target_xpos * 1000) {
    zfinal_requested = points_.front().zfinal_position;
    points_.pop_front();
  }
  // Not in the thesis: inside the travel before the step count, the speed and the last-sent
  // target are taken from it, so they all describe the move sent; the same as the thesis
  // wherever no clamp is needed.
  const ZTarget target = travel_.target(zfinal_requested);
  const std::int64_t zfinal = target.counts;
  const std::int64_t number_of_steps = std::llabs(zcur - zfinal);
  if (!(std::abs(static_cast<double>(number_of_steps) / z_steps_per_mm_) > 0.5)) return;

  const ThesisCompatSpeed speed = thesis_compat_speed(number_of_steps, law_, refocus_dist_mm_,
                                                      x_steps_per_mm_, prerun_.x_counts_per_s);
  const bool adjust = !(obs.z_moving &&
                        std::abs(static_cast<double>(z_last_sent_counts_ - zfinal) /
                                 z_steps_per_mm_) < 0.5);
  z_last_sent_counts_ = zfinal;  // updated even when the command is not sent
  if (!adjust) return;

  out.commands.push_back(set_speed(AxisId::kZ, speed.commanded));
  push_z_move(target, travel_, obs.t, "thesis-compat refocus", out);
  out.diagnostics.push_back(make_refocus(RefocusEvent{
      to_seconds(obs.t), -static_cast<double>(xcur - prerun_.x_initial_counts) / x_steps_per_mm_,
      static_cast<double>(zcur - zfinal) / z_steps_per_mm_, speed.commanded, zfinal,
      speed.printed}));
}

}  // namespace lf
