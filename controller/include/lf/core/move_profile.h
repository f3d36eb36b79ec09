#pragma once
// A rest-to-rest stage move in closed form, as StageModel runs one: accelerate at accel_mm_s2 to
// the cruise speed, cruise, decelerate at decel_mm_s2 to stop on the target; a move too short to
// reach the cruise speed is triangular. The Z trajectory planner scores
// its moves with it.

#include <cstddef>
#include <span>

namespace lf {

class MoveProfile {
 public:
  /// distance_mm >= 0 (direction is the caller's), cruise and rates > 0.
  MoveProfile(double distance_mm, double cruise_mm_s, double accel_mm_s2, double decel_mm_s2);

  double duration_s() const { return t_stop_s_; }
  double peak_speed_mm_s() const { return peak_mm_s_; }
  /// Distance covered t_s after the start: 0 before it, distance_mm after the end.
  double position_mm(double t_s) const {
    if (t_s <= 0.0) return 0.0;
    if (t_s < t_cruise_s_) return speeding_up_mm(t_s);
    if (t_s < t_brake_s_) return cruising_mm(t_s);
    if (t_s < t_stop_s_) return slowing_down_mm(t_s);
    return distance_mm_;
  }
  /// position_mm at each of t_s (non-decreasing), handed to visit(index, position_mm) in order
  /// while it returns true; false if a visit stopped it. The phases are found once per run
  /// instead of once per time, which is what a planner scoring many moves over the same camera
  /// lines spends its time on; the arithmetic is position_mm's.
  template <class Visit>
  bool for_each_position(std::span<const double> t_s, Visit&& visit) const {
    std::size_t i = 0;
    const std::size_t n = t_s.size();
    for (; i < n && t_s[i] <= 0.0; ++i) {
      if (!visit(i, 0.0)) return false;
    }
    for (; i < n && t_s[i] < t_cruise_s_; ++i) {
      if (!visit(i, speeding_up_mm(t_s[i]))) return false;
    }
    for (; i < n && t_s[i] < t_brake_s_; ++i) {
      if (!visit(i, cruising_mm(t_s[i]))) return false;
    }
    for (; i < n && t_s[i] < t_stop_s_; ++i) {
      if (!visit(i, slowing_down_mm(t_s[i]))) return false;
    }
    for (; i < n; ++i) {
      if (!visit(i, distance_mm_)) return false;
    }
    return true;
  }

  /// Speed and acceleration t_s after the start (along the move, >= 0 speed); 0 outside it.
  double velocity_mm_s(double t_s) const {
    if (t_s <= 0.0 || t_s >= t_stop_s_) return 0.0;
    if (t_s < t_cruise_s_) return accel_ * t_s;
    if (t_s < t_brake_s_) return peak_mm_s_;
    return decel_ * (t_stop_s_ - t_s);
  }
  double acceleration_mm_s2(double t_s) const {
    if (t_s <= 0.0 || t_s >= t_stop_s_) return 0.0;
    if (t_s < t_cruise_s_) return accel_;
    if (t_s < t_brake_s_) return 0.0;
    return -decel_;
  }

  /// Time a move of distance_mm takes at this cruise speed.
  static double duration_s(double distance_mm, double cruise_mm_s, double accel_mm_s2,
                           double decel_mm_s2);

 private:
  double speeding_up_mm(double t_s) const { return 0.5 * accel_ * t_s * t_s; }
  double cruising_mm(double t_s) const {
    return accel_distance_mm_ + peak_mm_s_ * (t_s - t_cruise_s_);
  }
  double slowing_down_mm(double t_s) const {
    const double left_s = t_stop_s_ - t_s;
    return distance_mm_ - 0.5 * decel_ * left_s * left_s;
  }

  double distance_mm_, accel_, decel_;
  double peak_mm_s_ = 0.0;
  double accel_distance_mm_ = 0.0;
  double t_cruise_s_ = 0.0;  ///< end of the acceleration
  double t_brake_s_ = 0.0;   ///< start of the deceleration
  double t_stop_s_ = 0.0;
};

}  // namespace lf
