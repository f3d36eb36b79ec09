#pragma once
// A kinematic stand-in for the rig that drives a ScanController tick by tick without the
// simulator: stages move at constant speed (no acceleration), the laser reads the exact distance
// to a given surface profile with no noise or averaging. Small enough to reason about by hand.
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "lf/core/scan_controller.h"

namespace lf::test {

struct ScriptedRig {
  std::function<double(double)> surface_mm = [](double) { return 0.0; };  ///< height at scan s
  double x_counts_per_mm = 631.0;
  double z_counts_per_laser_mm = 1555.0;
  double x_speed_counts_per_s = 1323.0;
  double z_speed_counts_per_s = 3000.0;
  double laser_offset_mm = 13.65;
  double standoff_mm = 170.0;
  double tick_s = 0.1;
  std::int64_t x0 = 1000000, z0 = 1000000;

  std::int64_t x = x0, z = z0;
  std::int64_t x_target = x0, z_target = z0;
  std::vector<Output> outputs;

  double distance_mm() const {
    const double s_laser = static_cast<double>(x0 - x) / x_counts_per_mm + laser_offset_mm;
    return standoff_mm - static_cast<double>(z - z0) / z_counts_per_laser_mm - surface_mm(s_laser);
  }

  /// Runs until the controller is done or faults, or max_ticks pass.
  void run(ScanController& c, int max_ticks = 20000) {
    auto deliver = [&](double t_s, const Input& in) {
      Output out = c.handle(in);
      for (const auto& cmd : out.commands) {
        if (const auto* a = std::get_if<AxisCommand>(&cmd)) {
          if (a->kind == AxisCommand::Kind::kMoveAbsolute) {
            (a->axis == AxisId::kX ? x_target : z_target) = a->value;
          } else if (a->kind == AxisCommand::Kind::kStop) {
            (a->axis == AxisId::kX ? x_target : z_target) = (a->axis == AxisId::kX ? x : z);
          }
        }
      }
      (void)t_s;
      outputs.push_back(std::move(out));
    };
    auto poll = [&](double t_s) {
      const Time t = time_from_seconds(t_s);
      deliver(t_s, AxisState{AxisId::kX, x, x != x_target, false, false, false, t});
      deliver(t_s, AxisState{AxisId::kZ, z, z != z_target, false, false, false, t});
      DisplacementSample s;
      s.status = DistanceStatus::kValid;
      s.distance_mm = distance_mm();
      s.t_sample = s.t_arrival = t;
      deliver(t_s, s);
    };
    poll(0.0);
    deliver(0.0, OperatorRequest{OperatorRequest::Kind::kStartScan, Time{}});
    for (int i = 1; i <= max_ticks; ++i) {
      const double t_s = i * tick_s;
      auto step = [&](std::int64_t& p, std::int64_t target, double v) {
        const auto max_step = static_cast<std::int64_t>(std::llround(v * tick_s));
        const std::int64_t d = target - p;
        p += std::abs(d) <= max_step ? d : (d > 0 ? max_step : -max_step);
      };
      step(x, x_target, x_speed_counts_per_s);
      step(z, z_target, z_speed_counts_per_s);
      poll(t_s);
      deliver(t_s, TimerTick{time_from_seconds(t_s)});
      if (c.state() == ControllerState::kDone || c.state() == ControllerState::kFault) return;
    }
  }

  /// What the pre-run reported; nullopt when it never finished.
  std::optional<PreRunSummary> prerun() const {
    for (const auto& o : outputs) {
      if (o.prerun) return o.prerun;
    }
    return std::nullopt;
  }

  /// Every end the controller reported (one, once it has ended).
  std::vector<RunEnd> ends() const {
    std::vector<RunEnd> out;
    for (const auto& o : outputs) {
      if (o.end) out.push_back(*o.end);
    }
    return out;
  }

  std::vector<Diagnostic> diagnostics(const std::string& name) const {
    std::vector<Diagnostic> out;
    for (const auto& o : outputs) {
      for (const auto& d : o.diagnostics) {
        if (d.name == name) out.push_back(d);
      }
    }
    return out;
  }
};

}  // namespace lf::test
