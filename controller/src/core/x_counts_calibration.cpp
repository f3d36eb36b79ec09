#include "lf/core/x_counts_calibration.h"

#include <cmath>

#include "lf/core/calibration_error.h"

namespace lf {

namespace {

struct PassEdges {
  EdgeCrossing shadowed, lit;
};

PassEdges pass_edges(const Sweep& pass, double min_step_mm, const char* which) {
  std::optional<EdgeCrossing> shadowed, lit;
  for (const auto& e : locate_edges(pass, min_step_mm, ShadowedEdge::kReflectanceFitted)) {
    auto& slot = e.kind == EdgeKind::kShadowed ? shadowed : lit;
    if (slot) {
      throw CalibrationError(std::string("the ") + which +
                             " pass crossed more than two block edges: use one flat block "
                             "with nothing else in the laser's path");
    }
    slot = e;
  }
  if (!shadowed || !lit) {
    throw CalibrationError(std::string("the ") + which +
                           " pass did not cross both ends of the block: start with the laser "
                           "spot on the block or just in front of its near end");
  }
  return {*shadowed, *lit};
}

}  // namespace

XCountsEstimate estimate_x_counts_per_mm(const Sweep& forward_pass, const Sweep& backward_pass,
                                         double block_length_mm, double min_step_mm) {
  if (!(block_length_mm > 0)) throw CalibrationError("the block length must be > 0 mm");
  PassEdges f = pass_edges(forward_pass, min_step_mm, "first");
  PassEdges b = pass_edges(backward_pass, min_step_mm, "second");
  // The shadowed end's absolute position counts, so its reflectance fit is used; placed alike in
  // both passes, or the sensor's delay taken from them would carry the two placements'
  // difference.
  const bool fitted = f.shadowed.reflectance_fitted && b.shadowed.reflectance_fitted;
  if (!fitted) {
    f.shadowed.x_counts = f.shadowed.half_way_counts;
    b.shadowed.x_counts = b.shadowed.half_way_counts;
  }
  const auto speed = [](const Sweep& s, const EdgeCrossing& e) {
    return sweep_speed_counts_per_s(s, e.t_s);
  };
  const DelayFreeEdge shadowed = delay_free_edge(f.shadowed, speed(forward_pass, f.shadowed),
                                                 b.shadowed, speed(backward_pass, b.shadowed));
  XCountsEstimate out;
  out.shadowed_counts = shadowed.x_counts;
  if (fitted) {
    out.reflectance_ratio = 0.5 * (f.shadowed.reflectance_ratio + b.shadowed.reflectance_ratio);
  }
  out.delay_s = shadowed.delay_s;
  if (!f.lit.wall_hidden && !b.lit.wall_hidden) {
    out.lit_counts =
        delay_free_edge(f.lit, speed(forward_pass, f.lit), b.lit, speed(backward_pass, b.lit))
            .x_counts;
  } else {
    // Only the pass that left the top over the hidden wall has both marks on the top's side:
    // the onset, delayed like any reading, and the failure, which is not (one bad raw sample
    // fails the sensor's whole average at once).
    const bool forward_leaves = f.lit.direction * (f.lit.onset_counts - f.lit.gap_counts) < 0;
    const EdgeCrossing& e = forward_leaves ? f.lit : b.lit;
    const Sweep& pass = forward_leaves ? forward_pass : backward_pass;
    const double onset = e.onset_counts - speed(pass, e) * shadowed.delay_s.value;
    out.lit_counts.value = 0.5 * (onset + e.gap_counts);
    out.lit_counts.uncertainty = e.x_counts.uncertainty;
    out.lit_wall_hidden = true;
  }
  const double block_counts = std::abs(out.lit_counts.value - out.shadowed_counts.value);
  out.counts_per_mm.value = block_counts / block_length_mm;
  out.counts_per_mm.uncertainty =
      std::hypot(out.lit_counts.uncertainty, out.shadowed_counts.uncertainty) / block_length_mm;
  return out;
}

XCountsCalibration::XCountsCalibration(const XCountsCalibrationConfig& config)
    : CalibrationProcedure(config.tick_s, config.laser_delay_s), config_(config) {}

std::int64_t XCountsCalibration::counts(double mm) const {
  return std::llround(mm * config_.planning_counts_per_mm);
}

void XCountsCalibration::begin(Time, Output& out) {
  x_start_counts_ = axis_state(AxisId::kX).position_counts;
  // Higher counts move the camera line (and the spot) back, against the scan direction.
  move_axis(AxisId::kX, x_start_counts_ + counts(config_.back_off_mm), config_.travel_speed_setting,
            out);
  phase_ = Phase::kBackOff;
}

void XCountsCalibration::step(Time t, Output& out) {
  if (!move_done(AxisId::kX)) return;
  const std::int64_t back_off = x_start_counts_ + counts(config_.back_off_mm);
  switch (phase_) {
    case Phase::kBackOff:
      start_recording();
      move_axis(AxisId::kX, x_start_counts_ - counts(config_.block_length_mm + config_.margin_mm),
                config_.sweep_speed_setting, out);
      phase_ = Phase::kForward;
      break;
    case Phase::kForward:
      forward_ = take_recording();
      start_recording();
      move_axis(AxisId::kX, back_off, config_.sweep_speed_setting, out);
      phase_ = Phase::kBackward;
      break;
    case Phase::kBackward:
      backward_ = take_recording();
      move_axis(AxisId::kX, x_start_counts_, config_.travel_speed_setting, out);
      phase_ = Phase::kReturn;
      break;
    case Phase::kReturn: {
      try {
        result_ = estimate_x_counts_per_mm(forward_, backward_, config_.block_length_mm,
                                           config_.min_step_mm);
      } catch (const CalibrationError& e) {
        fail(out, std::string("X counts/mm calibration: ") + e.what());
        return;
      }
      Diagnostic d;
      d.name = "x_counts_calibration";
      d.values = {{"t_s", to_seconds(t)},
                  {"x_counts_per_mm", result_->counts_per_mm.value},
                  {"x_counts_per_mm_stderr", result_->counts_per_mm.uncertainty},
                  {"shadowed_edge_counts", result_->shadowed_counts.value},
                  {"lit_edge_counts", result_->lit_counts.value},
                  {"laser_delay_s", laser_delay_s() + result_->delay_s.value},
                  {"lit_wall_hidden", result_->lit_wall_hidden ? 1.0 : 0.0}};
      finish(out, std::move(d));
      break;
    }
  }
}

}  // namespace lf
