#include "lf/core/thesis_refocus.h"

#include <cmath>
#include <numbers>

#include "lf/core/spot_target.h"

namespace lf {

ThesisRefocus::ThesisRefocus(const ControllerConfig& config, const PreRunResult& prerun)
    : RefocusPolicy(prerun),
      config_(config),
      law_{config.calibration.z_velocity_a, config.calibration.z_velocity_b},
      z_motion_(config.calibration.z_motion()),
      travel_(config),
      sin_tilt_(std::sin(config.calibration.laser_tilt_deg * std::numbers::pi / 180.0)) {}

void ThesisRefocus::add_sample(const ScanObservation& obs) {
  if (!obs.laser.valid()) return;
  const SpotTarget t = spot_target(obs, prerun_, config_.calibration, sin_tilt_);
  targets_.push_back({t.s_mm, t.z_counts});
}

void ThesisRefocus::refocus(const ScanObservation& obs, Output& out) {
  if (obs.z_at_limit && !warned_limit_) {
    warned_limit_ = true;
    out.diagnostics.push_back(
        make_warning(obs.t, {{"z_counts", static_cast<double>(obs.z_counts)}},
                     "Z stage is at a travel end: focus cannot follow the surface further"));
  }
  const double s_mm =
      scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration);
  if (last_refocus_s_mm_ && s_mm - *last_refocus_s_mm_ < config_.refocus_period_mm) return;
  last_refocus_s_mm_ = s_mm;

  // The move made now should be done when the camera line reaches s + period.
  const double aim_s_mm = s_mm + config_.refocus_period_mm;
  std::optional<double> z_target;
  while (!targets_.empty() && targets_.front().laser_s_mm <= aim_s_mm) {
    z_target = targets_.front().z_counts;
    targets_.pop_front();
  }
  if (!z_target) return;
  // Inside the travel before anything is decided, so that the dead-band, the re-command test and
  // the speed see the move that is sent, and last_sent_counts_ what was.
  const std::optional<ZTarget> target = travel_.target(*z_target);
  if (!target) return;
  const std::int64_t target_counts = target->counts;
  const double move_counts = static_cast<double>(target_counts - obs.z_counts);
  if (std::abs(move_counts) / prerun_.z_counts_per_laser_mm <= config_.deadband_mm) return;
  if (obs.z_moving && last_sent_counts_ &&
      std::abs(static_cast<double>(*last_sent_counts_ - target_counts)) /
              prerun_.z_counts_per_laser_mm <
          config_.recommand_threshold_mm) {
    return;
  }
  const double time_s =
      config_.refocus_period_mm * config_.calibration.x_counts_per_mm / prerun_.x_counts_per_s;
  const std::int64_t setting =
      z_motion_.empty()
          ? speed_setting_for_move(move_counts, time_s, law_, config_.speed_setting_min,
                                   config_.speed_setting_max)
          : z_motion_.setting_for_move(move_counts, time_s, obs.z_moving,
                                       config_.speed_setting_min, config_.speed_setting_max);
  out.commands.push_back(set_speed(AxisId::kZ, setting));
  push_z_move(*target, travel_, obs.t, "thesis refocus", out);
  last_sent_counts_ = target_counts;
  out.diagnostics.push_back(make_refocus(RefocusEvent{to_seconds(obs.t), s_mm,
                                                      -move_counts / prerun_.z_counts_per_laser_mm,
                                                      setting, target_counts, std::nullopt}));
}

}  // namespace lf
