#include "lf/core/vibration_forecast.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
  accel = speed = 0.0;
  full_step = false;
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

VibrationForecast::Response VibrationForecast::response(const std::vector<TimedMove>& moves,
                                                        double from_s, double until_s) const {
  // The stage's motion is the same at every phase of the ripple: found once per step.
  struct Drive {
    double accel_mm_s2, speed_mm_s;
    bool ripple;
  };
  std::vector<Drive> drive;
  drive.reserve(static_cast<std::size_t>(std::max(0.0, (until_s - from_s) / kDtS)) + 1);
  bool any_ripple = false;
  for (double t = from_s; t + kDtS <= until_s; t += kDtS) {
    double accel = 0.0, speed = 0.0;
    bool full = false;
    kinematics(moves, t, accel, speed, full);
    drive.push_back({accel, speed, full && speed != 0.0});
    any_ripple = any_ripple || drive.back().ripple;
  }
  // The phase only shifts the ripple's clock: without ripple every phase swings alike.
  const int phases = any_ripple ? kPhases : 1;
  Response r;
  const double period_s = 1.0 / params_.frequency_hz;
  for (int phase = 0; phase < phases; ++phase) {
    VibrationModel m(params_);
    m.shift_ripple_clock(phase * period_s / kPhases);
    for (const Drive& d : drive) {
      m.advance(kDtS, d.accel_mm_s2, d.speed_mm_s, d.ripple);
      r.peak_mm = std::max(r.peak_mm, std::abs(m.offset_mm()));
    }
    r.amplitude_at_end_mm = std::max(r.amplitude_at_end_mm, m.amplitude_mm());
  }
  return r;
}

void VibrationForecast::add_move(const TimedMove& move) {
  const double end_s = move.start_s + move.profile.duration_s();
  left_.push_back({end_s, response({move}, move.start_s, end_s + kDtS).amplitude_at_end_mm});
}

void VibrationForecast::add_stop(double t_s, double speed_mm_s) {
  // The speed falls to 0 within one step of the belief, as the twin's stage does in one of its.
  VibrationModel m(params_);
  m.advance(kDtS, -speed_mm_s / kDtS, 0.0, false);
  left_.push_back({t_s, m.amplitude_mm()});
}

double VibrationForecast::swing_mm(double now_s) const {
  const double decay_per_s = params_.damping * 2 * std::numbers::pi * params_.frequency_hz;
  double swing = 0.0;
  for (const auto& l : left_) {
    swing += l.amplitude_mm * std::exp(-decay_per_s * std::max(0.0, now_s - l.t_s));
  }
  return swing;
}

double VibrationForecast::peak_px(const std::vector<TimedMove>& planned, double now_s,
                                  double until_s) const {
  const double forced_mm = planned.empty() ? 0.0 : response(planned, now_s, until_s).peak_mm;
  return (swing_mm(now_s) + forced_mm) / gsd_mm_;
}

}  // namespace lf
