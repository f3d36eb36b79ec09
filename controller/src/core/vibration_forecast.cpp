#include "lf/core/vibration_forecast.h"

#include <algorithm>
#include <cmath>

namespace lf {
namespace {

// Integration step of the belief: the 8-15 Hz mode at 1 ms is w dt < 0.1, well inside the
// semi-implicit Euler's accuracy.
constexpr double kDtS = 0.001;
constexpr int kPhases = 8;

// Z acceleration and speed at t_s from whichever move runs then (moves never overlap: each is
// rest to rest).
void kinematics(const std::vector<TimedMove>& moves, double t_s, double& accel, double& speed,
                bool& full_step) {
  for (auto it = moves.rbegin(); it != moves.rend(); ++it) {
    if (it->start_s > t_s) continue;
    const double u = t_s - it->start_s;
    if (u >= it->profile.duration_s()) return;
    accel = it->sign * it->profile.acceleration_mm_s2(u);
    speed = it->sign * it->profile.velocity_mm_s(u);
    full_step = it->full_step;
    return;
  }
}

}  // namespace

void VibrationForecast::step(VibrationModel& m, double t_s, double dt_s,
                             const std::vector<TimedMove>& a, const std::vector<TimedMove>& b) {
  double accel = 0.0, speed = 0.0;
  bool full = false;
  kinematics(a, t_s, accel, speed, full);
  if (accel == 0.0 && speed == 0.0) kinematics(b, t_s, accel, speed, full);
  m.advance(dt_s, accel, speed, full && speed != 0.0);
}

void VibrationForecast::advance_to(double t_s, const std::vector<TimedMove>& moves) {
  if (!started_) {
    t_s_ = t_s;
    started_ = true;
    return;
  }
  static const std::vector<TimedMove> kNone;
  while (t_s_ + kDtS <= t_s) {
    step(model_, t_s_, kDtS, moves, kNone);
    t_s_ += kDtS;
  }
}

double VibrationForecast::peak_px(const std::vector<TimedMove>& past,
                                  const std::vector<TimedMove>& planned,
                                  double until_s) const {
  // The mode is linear: the rocking ahead is the free swing of what is there now plus the response
  // to the moves from rest. Their phases are not known (the step ripple's phase against the
  // rocking is not, and errors in the past moves' timing shift the swing's), so the forecast is
  // the bound: the swing's amplitude plus the worst response over eight ripple phases.
  double forced_mm = 0.0;
  const double period_s = 1.0 / model_.frequency_hz();
  for (int phase = 0; phase < kPhases; ++phase) {
    VibrationModel m(params_);
    m.shift_ripple_clock(phase * period_s / kPhases);
    for (double t = t_s_; t + kDtS <= until_s; t += kDtS) {
      step(m, t, kDtS, past, planned);
      forced_mm = std::max(forced_mm, std::abs(m.offset_mm()));
    }
  }
  return (model_.amplitude_mm() + forced_mm) / gsd_mm_;
}

}  // namespace lf
