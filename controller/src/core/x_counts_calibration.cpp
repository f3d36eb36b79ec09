#include "lf/core/x_counts_calibration.h"

#include <cmath>

#include "lf/core/calibration_error.h"

namespace lf {

XCountsEstimate estimate_x_counts_per_mm(const Sweep& sweep, double block_length_mm,
                                         double min_step_mm) {
  if (!(block_length_mm > 0)) throw CalibrationError("the block length must be > 0 mm");
  const std::vector<EdgeCrossing> edges = locate_edges(sweep, min_step_mm);
  std::optional<EdgeCrossing> shadowed, lit;
  for (const auto& e : edges) {
    auto& slot = e.kind == EdgeKind::kShadowed ? shadowed : lit;
    if (slot) {
      throw CalibrationError("the sweep crossed more than two block edges: use one flat block "
                             "with nothing else in the laser's path");
    }
    slot = e;
  }
  if (!shadowed || !lit) {
    throw CalibrationError("the sweep did not cross both ends of the block: start with the laser "
                           "spot in front of the block's near end");
  }
  XCountsEstimate out;
  out.shadowed = *shadowed;
  out.lit = *lit;
  const double block_counts = std::abs(lit->x_counts.value - shadowed->x_counts.value);
  out.counts_per_mm.value = block_counts / block_length_mm;
  out.counts_per_mm.uncertainty =
      std::hypot(lit->x_counts.uncertainty, shadowed->x_counts.uncertainty) / block_length_mm;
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
  move_axis(AxisId::kX, x_start_counts_ + counts(config_.back_off_mm),
            config_.travel_speed_setting, out);
  phase_ = Phase::kBackOff;
}

void XCountsCalibration::step(Time t, Output& out) {
  if (!move_done(AxisId::kX)) return;
  switch (phase_) {
    case Phase::kBackOff:
      start_recording();
      move_axis(AxisId::kX,
                x_start_counts_ - counts(config_.block_length_mm + config_.margin_mm),
                config_.sweep_speed_setting, out);
      phase_ = Phase::kSweep;
      break;
    case Phase::kSweep:
      sweep_ = take_recording();
      move_axis(AxisId::kX, x_start_counts_, config_.travel_speed_setting, out);
      phase_ = Phase::kReturn;
      break;
    case Phase::kReturn: {
      try {
        result_ = estimate_x_counts_per_mm(sweep_, config_.block_length_mm, config_.min_step_mm);
      } catch (const CalibrationError& e) {
        fail(out, std::string("X counts/mm calibration: ") + e.what());
        return;
      }
      Diagnostic d;
      d.name = "x_counts_calibration";
      d.values = {{"t_s", to_seconds(t)},
                  {"x_counts_per_mm", result_->counts_per_mm.value},
                  {"x_counts_per_mm_stderr", result_->counts_per_mm.uncertainty},
                  {"shadowed_edge_counts", result_->shadowed.x_counts.value},
                  {"lit_edge_counts", result_->lit.x_counts.value},
                  {"readings", static_cast<double>(sweep_.size())}};
      finish(out, std::move(d));
      break;
    }
  }
}

}  // namespace lf
