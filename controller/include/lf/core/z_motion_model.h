#pragma once
// How the Z stage moves at a speed setting, as the z-velocity calibration measures it: the cruise
// speed per setting (a piecewise-linear table for each step mode, since the 8SMC1 runs settings up
// to 600 in 1/8 steps and above in full steps), the acceleration and deceleration ramps, the
// delay from a command to motion, and the pause a command during a move causes. It predicts when
// a commanded move arrives, ramps included, so the speed that arrives on time can be chosen
// without a fudge factor (the thesis's 0.75).
#include <cstdint>
#include <utility>
#include <vector>

namespace lf {

struct ZMotionModel {
  /// (setting, counts/s) with ascending settings, per step mode; between and beyond the points
  /// the speed is linear in the setting (extended from the two nearest points).
  std::vector<std::pair<double, double>> microstep, fullstep;
  std::int64_t microstep_max_setting = 600;
  double accel_counts_per_s2 = 0.0;  ///< 0: unknown, taken as instantaneous
  double decel_counts_per_s2 = 0.0;
  double latency_s = 0.0;  ///< from the command to the stage starting
  double pause_s = 0.0;    ///< extra when the command arrives during a move

  bool empty() const { return microstep.empty() && fullstep.empty(); }
  double counts_per_s(std::int64_t setting) const;
  /// A rest-to-rest move of |counts| at the setting's cruise speed: trapezoid, or triangle when
  /// too short to reach it.
  double profile_s(double counts, std::int64_t setting) const;
  /// From the command to arrival: latency, the pause if the stage was moving, the profile.
  double arrival_s(double counts, std::int64_t setting, bool stage_moving) const;
  /// The lowest setting in [min_setting, max_setting] that arrives within time_s; max_setting
  /// when none does.
  std::int64_t setting_for_move(double counts, double time_s, bool stage_moving,
                                std::int64_t min_setting, std::int64_t max_setting) const;
};

}  // namespace lf
