#include "lf/core/laser_offset_calibration.h"

#include <cmath>

#include "lf/core/calibration_error.h"

namespace lf {
namespace {

// Readings averaged for the level the spot starts on.
constexpr std::size_t kStartReadings = 5;

EdgeCrossing single_edge(const Sweep& pass, double min_step_mm, const char* which) {
  const std::vector<EdgeCrossing> edges = locate_edges(pass, min_step_mm);
  if (edges.size() != 1) {
    throw CalibrationError(std::string("the ") + which + " pass crossed " +
                           std::to_string(edges.size()) +
                           " edges, expected one: only the block's edge may be in the laser's "
                           "path between the camera line and the spot");
  }
  return edges.front();
}

}  // namespace

LaserOffsetEstimate estimate_laser_offset(const Sweep& back_pass, const Sweep& forth_pass,
                                          double start_counts, double x_counts_per_mm,
                                          double x_counts_per_mm_uncertainty, double min_step_mm) {
  LaserOffsetEstimate out;
  out.back = single_edge(back_pass, min_step_mm, "outward");
  out.forth = single_edge(forth_pass, min_step_mm, "return");
  if (out.back.kind != out.forth.kind || out.back.direction == out.forth.direction) {
    throw CalibrationError("the two passes did not cross the same edge in opposite directions");
  }
  const DelayFreeEdge edge =
      delay_free_edge(out.back, sweep_speed_counts_per_s(back_pass, out.back.t_s), out.forth,
                      sweep_speed_counts_per_s(forth_pass, out.forth.t_s));
  out.edge_counts = edge.x_counts.value;
  out.residual_delay_s = edge.delay_s;
  const double edge_stderr = edge.x_counts.uncertainty;
  const double moved_counts = std::abs(out.edge_counts - start_counts);
  out.offset_mm.value = moved_counts / x_counts_per_mm;
  out.offset_mm.uncertainty =
      std::hypot(edge_stderr / x_counts_per_mm,
                 out.offset_mm.value * x_counts_per_mm_uncertainty / x_counts_per_mm);
  return out;
}

LaserOffsetCalibration::LaserOffsetCalibration(const LaserOffsetCalibrationConfig& config)
    : CalibrationProcedure(config.tick_s, config.laser_delay_s), config_(config) {}

std::int64_t LaserOffsetCalibration::counts(double mm) const {
  return std::llround(mm * config_.x_counts_per_mm);
}

void LaserOffsetCalibration::begin(Time, Output& out) {
  x_start_counts_ = axis_state(AxisId::kX).position_counts;
  start_recording();
  // Higher counts move the camera line back; the spot follows it towards the edge.
  move_axis(AxisId::kX, x_start_counts_ + counts(config_.max_travel_mm),
            config_.sweep_speed_setting, out);
  phase_ = Phase::kBack;
}

bool LaserOffsetCalibration::reached_edge() {
  const Sweep& rec = recording();
  if (!start_level_mm_) {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& r : rec) {
      if (!r.valid) continue;
      sum += r.distance_mm;
      if (++n == kStartReadings) break;
    }
    if (n < kStartReadings) return false;
    start_level_mm_ = sum / static_cast<double>(n);
  }
  const TaggedReading& newest = rec.back();
  if (!newest.valid || std::abs(newest.distance_mm - *start_level_mm_) < config_.min_step_mm) {
    jump_counts_.reset();
    return false;
  }
  if (!jump_counts_) jump_counts_ = newest.x_counts;
  return std::abs(newest.x_counts - *jump_counts_) >= config_.settle_mm * config_.x_counts_per_mm;
}

void LaserOffsetCalibration::step(Time t, Output& out) {
  switch (phase_) {
    case Phase::kBack:
      if (!recording().empty() && reached_edge()) {
        stop_axis_now(AxisId::kX, out);
        phase_ = Phase::kStopping;
      } else if (move_done(AxisId::kX)) {
        fail(out, "laser-to-FOV calibration: the spot met no edge within " +
                      std::to_string(config_.max_travel_mm) +
                      " mm: put the block's edge on the camera line, the block under the laser");
      }
      break;
    case Phase::kStopping:
      if (!move_done(AxisId::kX)) break;
      back_pass_ = take_recording();
      start_recording();
      move_axis(AxisId::kX, x_start_counts_, config_.sweep_speed_setting, out);
      phase_ = Phase::kForth;
      break;
    case Phase::kForth: {
      if (!move_done(AxisId::kX)) break;
      const Sweep forth_pass = take_recording();
      try {
        result_ = estimate_laser_offset(
            back_pass_, forth_pass, static_cast<double>(x_start_counts_), config_.x_counts_per_mm,
            config_.x_counts_per_mm_uncertainty, config_.min_step_mm);
      } catch (const CalibrationError& e) {
        fail(out, std::string("laser-to-FOV calibration: ") + e.what());
        return;
      }
      Diagnostic d;
      d.name = "laser_offset_calibration";
      d.values = {{"t_s", to_seconds(t)},
                  {"laser_offset_mm", result_->offset_mm.value},
                  {"laser_offset_mm_stderr", result_->offset_mm.uncertainty},
                  {"laser_delay_s", laser_delay_s() + result_->residual_delay_s.value},
                  {"laser_delay_s_stderr", result_->residual_delay_s.uncertainty},
                  {"edge_counts", result_->edge_counts}};
      finish(out, std::move(d));
      break;
    }
  }
}

}  // namespace lf
