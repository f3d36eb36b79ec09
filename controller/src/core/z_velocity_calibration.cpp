#include "lf/core/z_velocity_calibration.h"

#include <algorithm>
#include <cmath>

#include "lf/core/calibration_error.h"
#include "lf/core/line_fit.h"

namespace lf {
namespace {

// The cruise fit starts this long after the end of the acceleration as first estimated.
constexpr double kRampGuardS = 0.05;
constexpr std::size_t kMinCruiseReports = 5;

// counts(t) over the reports in [t0, t1].
std::optional<CentredLine> fit_window(const ZTimedMove& m, double t0, double t1) {
  std::vector<double> ts, ps;
  for (const auto& [t, p] : m.reports) {
    if (t >= t0 && t <= t1) {
      ts.push_back(t);
      ps.push_back(p);
    }
  }
  if (ts.size() < kMinCruiseReports) return std::nullopt;
  return fit_line(ts, ps);
}

// Time at which the line is at position p.
double time_at(const CentredLine& line, double p) { return line.x_at(p); }

double position_before(const ZTimedMove& m, double t_s) {
  double p = m.reports.front().second;
  for (const auto& [t, c] : m.reports) {
    if (t > t_s) break;
    p = c;
  }
  return p;
}

struct Cruise {
  CentredLine line;
  double start_counts = 0.0;
  double start_delay_s = 0.0;  ///< command to where the cruise line leaves the start position
};

// The cruise of the segment commanded at t_cmd and ended at t_end, acceleration excluded: a first
// fit over the segment's last 40 % bounds the ramp (its start delay is latency + v / (2 a), the
// ramp ends by twice that), the final fit starts after it.
Cruise fit_cruise(const ZTimedMove& m, double t_cmd, double t_end, double start_counts) {
  const auto first = fit_window(m, t_cmd + 0.6 * (t_end - t_cmd), t_end);
  if (!first || first->slope == 0.0) {
    throw CalibrationError("the Z stage did not move at setting " + std::to_string(m.setting));
  }
  const double delay0_s = std::max(0.0, time_at(*first, start_counts) - t_cmd);
  const auto line = fit_window(m, t_cmd + 2 * delay0_s + kRampGuardS, t_end);
  if (!line) {
    throw CalibrationError("at setting " + std::to_string(m.setting) +
                           " the Z stage had too little constant-speed travel: lengthen the moves");
  }
  return {*line, start_counts, time_at(*line, start_counts) - t_cmd};
}

}  // namespace

ZVelocityEstimate estimate_z_motion(const std::vector<ZTimedMove>& moves,
                                    std::int64_t microstep_max_setting) {
  ZVelocityEstimate out;
  std::vector<double> v, delay, run_per_v;
  for (const auto& m : moves) {
    if (m.recommand_s >= 0) continue;
    if (m.reports.size() < 2 * kMinCruiseReports) {
      throw CalibrationError("too few Z reports at setting " + std::to_string(m.setting));
    }
    const Cruise c = fit_cruise(m, m.command_s, m.stop_command_s, position_before(m, m.command_s));
    const double speed = std::abs(c.line.slope);
    out.speeds.push_back({m.setting, {speed, c.line.slope_stderr()}});
    // Past the stop command the stage runs on v * latency + v^2 / (2 d).
    const double run_on = std::abs(m.reports.back().second - c.line.at(m.stop_command_s));
    v.push_back(speed);
    delay.push_back(c.start_delay_s);
    run_per_v.push_back(run_on / speed);
  }
  if (v.size() < 3) throw CalibrationError("the Z velocity model needs at least three settings");
  std::sort(out.speeds.begin(), out.speeds.end(),
            [](const ZSpeedPoint& a, const ZSpeedPoint& b) { return a.setting < b.setting; });
  // delay = latency + v / (2 a); run_on / v = latency + v / (2 d).
  const auto up = fit_line(v, delay);
  const auto down = fit_line(v, run_per_v);
  if (!up || !down || !(up->slope > 0) || !(down->slope > 0)) {
    throw CalibrationError("the Z ramps could not be measured: the speeds did not differ enough");
  }
  auto rate = [](const CentredLine& l) {
    const double value = 0.5 / l.slope;
    return Estimate{value, value * l.slope_stderr() / l.slope};
  };
  auto intercept = [](const CentredLine& l) {
    const double dx = l.x_mean;
    return Estimate{l.at(0.0), std::sqrt(l.sigma * l.sigma / static_cast<double>(l.n) +
                                         dx * dx * l.slope_stderr() * l.slope_stderr())};
  };
  out.accel_counts_per_s2 = rate(*up);
  out.decel_counts_per_s2 = rate(*down);
  const Estimate l_up = intercept(*up), l_down = intercept(*down);
  out.latency_s = {0.5 * (l_up.value + l_down.value),
                   0.5 * std::hypot(l_up.uncertainty, l_down.uncertainty)};

  ZMotionModel& model = out.model;
  model.microstep_max_setting = microstep_max_setting;
  for (const auto& p : out.speeds) {
    auto& table = p.setting <= microstep_max_setting ? model.microstep : model.fullstep;
    table.emplace_back(static_cast<double>(p.setting), p.counts_per_s.value);
  }
  model.accel_counts_per_s2 = out.accel_counts_per_s2.value;
  model.decel_counts_per_s2 = out.decel_counts_per_s2.value;
  model.latency_s = out.latency_s.value;

  // The re-commanded move: the stage stops where the second command finds it, pauses, and
  // starts again from rest; its new cruise line leaves that point latency + pause + v / (2 a)
  // after the second command.
  for (const auto& m : moves) {
    if (m.recommand_s < 0) continue;
    const Cruise first = fit_cruise(m, m.command_s, m.recommand_s, position_before(m, m.command_s));
    const double frozen = first.line.at(m.recommand_s + model.latency_s);
    const Cruise second = fit_cruise(m, m.recommand_s, m.stop_command_s, frozen);
    const double speed = std::abs(second.line.slope);
    out.pause_s.value = std::max(
        0.0, second.start_delay_s - model.latency_s - speed / (2 * model.accel_counts_per_s2));
    out.pause_s.uncertainty = std::hypot(
        out.latency_s.uncertainty, speed * out.accel_counts_per_s2.uncertainty /
                                       (2 * model.accel_counts_per_s2 * model.accel_counts_per_s2));
    model.pause_s = out.pause_s.value;
  }
  return out;
}

ZVelocityCalibration::ZVelocityCalibration(const ZVelocityCalibrationConfig& config)
    : CalibrationProcedure(config.tick_s, 0.0), config_(config) {}

void ZVelocityCalibration::begin(Time t, Output& out) {
  z_start_counts_ = axis_state(AxisId::kZ).position_counts;
  index_ = 0;
  start_move(t, out);
}

void ZVelocityCalibration::start_move(Time t, Output& out) {
  const bool pause_test = index_ == config_.settings.size();
  ZTimedMove m;
  m.setting = pause_test ? config_.pause_test_setting : config_.settings[index_];
  m.command_s = to_seconds(t);
  // Alternate directions so the stage stays near where it started.
  move_axis(AxisId::kZ,
            z_start_counts_ + static_cast<std::int64_t>(direction_) * config_.far_counts, m.setting,
            out);
  moves_.push_back(std::move(m));
  phase_ = Phase::kMoving;
}

void ZVelocityCalibration::collect_reports(ZTimedMove& move) const {
  const auto& reports = track(AxisId::kZ).reports();
  const double from_s = move.command_s - config_.tick_s;
  for (const auto& r : reports) {
    const double t = to_seconds(r.t);
    if (t >= from_s) move.reports.emplace_back(t, static_cast<double>(r.counts));
  }
}

void ZVelocityCalibration::step(Time t, Output& out) {
  const double t_s = to_seconds(t);
  switch (phase_) {
    case Phase::kMoving: {
      ZTimedMove& m = moves_.back();
      const bool pause_test = index_ == config_.settings.size();
      if (move_done(AxisId::kZ)) {
        fail(out,
             "Z velocity calibration: the Z stage stopped before the stop command (at a "
             "travel end?): start with the stage near the middle of its travel");
        return;
      }
      if (pause_test && m.recommand_s < 0 && t_s >= m.command_s + config_.run_s) {
        // A new target during the move, same direction: the stage stops, pauses, restarts.
        move_axis(
            AxisId::kZ,
            z_start_counts_ + static_cast<std::int64_t>(direction_) * (config_.far_counts + 1),
            m.setting, out);
        m.recommand_s = t_s;
        break;
      }
      const double run_until = (pause_test ? m.recommand_s : m.command_s) + config_.run_s;
      if ((!pause_test || m.recommand_s >= 0) && t_s >= run_until) {
        stop_axis_now(AxisId::kZ, out);
        m.stop_command_s = t_s;
        phase_ = Phase::kStopping;
      }
      break;
    }
    case Phase::kStopping:
      if (!move_done(AxisId::kZ)) break;
      collect_reports(moves_.back());
      direction_ = -direction_;
      if (++index_ <= config_.settings.size()) {
        start_move(t, out);
      } else {
        move_axis(AxisId::kZ, z_start_counts_, config_.return_speed_setting, out);
        phase_ = Phase::kReturn;
      }
      break;
    case Phase::kReturn: {
      if (!move_done(AxisId::kZ)) break;
      try {
        result_ = estimate_z_motion(moves_, config_.microstep_max_setting);
      } catch (const CalibrationError& e) {
        fail(out, std::string("Z velocity calibration: ") + e.what());
        return;
      }
      Diagnostic d;
      d.name = "z_velocity_calibration";
      d.values = {{"t_s", t_s},
                  {"accel_counts_per_s2", result_->accel_counts_per_s2.value},
                  {"decel_counts_per_s2", result_->decel_counts_per_s2.value},
                  {"latency_s", result_->latency_s.value},
                  {"pause_s", result_->pause_s.value}};
      for (const auto& p : result_->speeds) {
        d.values.emplace_back("setting_" + std::to_string(p.setting) + "_counts_per_s",
                              p.counts_per_s.value);
      }
      finish(out, std::move(d));
      break;
    }
  }
}

}  // namespace lf
