#include "lf/core/focus_sweep_procedure.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "lf/core/gray_window.h"
#include "lf/core/input_error.h"

namespace lf {
namespace {

std::string mm_text(double z_mm) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.3f mm", z_mm);
  return text;
}

}  // namespace

FocusSweepProcedure::FocusSweepProcedure(const FocusSweepProcedureConfig& config)
    : CalibrationProcedure(config.tick_s, 0.0), config_(config), sweep_(config.sweep) {
  if (config.frames_per_step < 1) {
    throw InputError("focus sweep: frames per height must be 1 or more");
  }
}

std::int64_t FocusSweepProcedure::counts_at(double z_mm) const {
  return z_start_counts_ - static_cast<std::int64_t>(std::llround(z_mm * config_.z_counts_per_mm));
}

void FocusSweepProcedure::move_to(double z_mm, Output& out) {
  move_axis(AxisId::kZ, counts_at(z_mm), config_.z_speed_setting, out);
}

void FocusSweepProcedure::begin(Time /*t*/, Output& out) {
  z_start_counts_ = axis_state(AxisId::kZ).position_counts;
  move_to(*sweep_.next_z_mm(), out);
  wait_ = Wait::kMove;
}

void FocusSweepProcedure::step(Time t, Output& out) {
  if (wait_ != Wait::kMove && wait_ != Wait::kFinalMove) return;
  if (!move_done(AxisId::kZ)) return;
  const AxisState& z = axis_state(AxisId::kZ);
  if (z.limit_low || z.limit_high) {
    const double z_mm = wait_ == Wait::kMove ? *sweep_.next_z_mm() : *chosen_z_mm_;
    fail(out, "focus sweep: Z stage at its travel end at " + mm_text(z_mm) +
                  "; narrow the sweep's range");
    return;
  }
  if (wait_ == Wait::kFinalMove) {
    z_final_counts_ = z.position_counts;
    finish(out,
           make_diagnostic("focus", t,
                           {{"chosen_z_mm", *chosen_z_mm_},
                            {"z_counts", static_cast<double>(z.position_counts)},
                            {"points", static_cast<double>(sweep_.curve().size())}}),
           "focus sweep finished: Z at " + mm_text(*chosen_z_mm_));
    wait_ = Wait::kNothing;
    return;
  }
  out.commands.push_back(
      CameraCommand{CameraCommand::Kind::kCaptureWindow, config_.frames_per_step});
  wait_ = Wait::kWindow;
}

void FocusSweepProcedure::on_camera_window(const CameraWindow& window, Output& out) {
  if (wait_ != Wait::kWindow) return;
  // The mean line, repeated for the measures' 3 x 3 stencils: along track a still camera has no
  // structure to measure.
  const int rows = min_rows(config_.measure);
  const int cols = static_cast<int>(window.samples.size());
  if (cols < 3) {
    fail(out, "focus sweep: the camera's focus window has " + std::to_string(cols) +
                  " samples, the measure needs 3 or more");
    return;
  }
  window_rows_.clear();
  for (int r = 0; r < rows; ++r) {
    window_rows_.insert(window_rows_.end(), window.samples.begin(), window.samples.end());
  }
  const double z_mm = *sweep_.next_z_mm();
  const double value = focus_measure(config_.measure, GrayWindow(window_rows_, rows, cols));
  curve_z_counts_.push_back(axis_state(AxisId::kZ).position_counts);
  sweep_.record(value);
  out.diagnostics.push_back(
      make_diagnostic("focus_point", window.t,
                      {{"z_mm", z_mm},
                       {"value", value},
                       {"fine", sweep_.curve().back().phase == SweepPhase::kFine ? 1.0 : 0.0}}));
  if (const auto next = sweep_.next_z_mm()) {
    move_to(*next, out);
    wait_ = Wait::kMove;
    return;
  }
  chosen_z_mm_ = config_.pick_z_mm.value_or(sweep_.peak().z_mm);
  move_to(*chosen_z_mm_, out);
  wait_ = Wait::kFinalMove;
}

}  // namespace lf
