#pragma once
// The camera shake the planned policies expect from their Z moves: the vibration belief
// (vibration_model.h) driven by the moves already made and, on a copy, by a plan's moves, read at
// the camera line times. A plan that would shake the camera beyond max_vibration_px is planned
// again with stricter rules (planned_refocus.h).
#include <vector>

#include "lf/core/move_profile.h"
#include "lf/core/vibration_model.h"

namespace lf {

/// A rest-to-rest Z move on the controller's clock.
struct TimedMove {
  double start_s = 0.0;  ///< when the stage starts (the command's time plus the latency)
  double sign = 1.0;     ///< direction of the focal plane (up +1)
  MoveProfile profile;
  bool full_step = false;  ///< a setting above the microstep range (ripple)
};

class VibrationForecast {
 public:
  VibrationForecast(const VibrationParams& params, double gsd_mm)
      : params_(params), model_(params), gsd_mm_(gsd_mm) {}

  /// The moves made so far, in order; the belief follows them up to t_s.
  void advance_to(double t_s, const std::vector<TimedMove>& moves);
  /// The largest line-of-sight offset in pixels from the belief's time to until_s if the planned
  /// moves (after the past ones) were made. Every instant counts: camera lines come every 10-30
  /// ms, a third of the mode's period or less.
  double peak_px(const std::vector<TimedMove>& past, const std::vector<TimedMove>& planned,
                 double until_s) const;

 private:
  static void step(VibrationModel& m, double t_s, double dt_s, const std::vector<TimedMove>& a,
                   const std::vector<TimedMove>& b);

  VibrationParams params_;
  VibrationModel model_;
  double gsd_mm_;
  double t_s_ = 0.0;
  bool started_ = false;
};

}  // namespace lf
