#pragma once
// The camera shake the planned policies expect from their Z moves, by the vibration belief
// (vibration_model.h). A plan that would shake the camera beyond max_vibration_px is planned again
// with stricter rules (planned_refocus.h).
//
// The mode is linear, so the rocking is the sum of each move's response; the phase of each (the
// step ripple's against the rocking, and the moves' exact timing) is not known to a belief, so the
// forecast is a bound: the amplitudes left by the moves made, each decaying at the mode's damping,
// plus the worst response of the planned moves from rest over the ripple's phase.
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
      : params_(params), gsd_mm_(gsd_mm) {}

  /// A move made: the amplitude it leaves behind counts in every later forecast.
  void add_move(const TimedMove& move);
  /// A move cut short at t_s, at speed_mm_s: a new command during a move stops the 8SMC1's motor
  /// at once, and the step in speed kicks the camera like an impulse. The swing it leaves counts
  /// in every later forecast, on top of the cut move's own (counted in full: a bound).
  void add_stop(double t_s, double speed_mm_s);
  /// The bound on the swing the moves made leave at now_s.
  double swing_px(double now_s) const { return swing_mm(now_s) / gsd_mm_; }
  /// The bound on the line-of-sight offset, in pixels, between now_s and until_s if the planned
  /// moves (after every move made) were made. Every instant counts: camera lines come every
  /// 10-30 ms, a third of the mode's period or less.
  double peak_px(const std::vector<TimedMove>& planned, double now_s, double until_s) const;

 private:
  /// The largest |offset| of the moves' response from rest, over the ripple's phase, between
  /// from_s and until_s; and the largest free-swing amplitude at until_s.
  struct Response {
    double peak_mm = 0.0;
    double amplitude_at_end_mm = 0.0;
  };
  Response response(const std::vector<TimedMove>& moves, double from_s, double until_s) const;
  double swing_mm(double now_s) const;

  VibrationParams params_;
  double gsd_mm_;
  struct Left {
    double t_s;  ///< when the move ended
    double amplitude_mm;
  };
  std::vector<Left> left_;
};

}  // namespace lf
