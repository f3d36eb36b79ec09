#include "lf/core/move_profile.h"

#include <algorithm>
#include <cmath>

namespace lf {

MoveProfile::MoveProfile(double distance_mm, double cruise_mm_s, double accel_mm_s2,
                         double decel_mm_s2)
    : distance_mm_(std::max(distance_mm, 0.0)), accel_(accel_mm_s2), decel_(decel_mm_s2) {
  // Distance spent speeding up and slowing down at a peak speed v: v^2/2a + v^2/2d.
  const double ramp_per_v2 = 0.5 / accel_ + 0.5 / decel_;
  peak_mm_s_ = std::min(cruise_mm_s, std::sqrt(distance_mm_ / ramp_per_v2));
  if (peak_mm_s_ <= 0.0) return;  // no move: every time is past the end
  accel_distance_mm_ = 0.5 * peak_mm_s_ * peak_mm_s_ / accel_;
  const double brake_distance_mm = 0.5 * peak_mm_s_ * peak_mm_s_ / decel_;
  t_cruise_s_ = peak_mm_s_ / accel_;
  t_brake_s_ = t_cruise_s_ +
               std::max(0.0, distance_mm_ - accel_distance_mm_ - brake_distance_mm) / peak_mm_s_;
  t_stop_s_ = t_brake_s_ + peak_mm_s_ / decel_;
}

double MoveProfile::duration_s(double distance_mm, double cruise_mm_s, double accel_mm_s2,
                               double decel_mm_s2) {
  return MoveProfile(distance_mm, cruise_mm_s, accel_mm_s2, decel_mm_s2).duration_s();
}

}  // namespace lf
