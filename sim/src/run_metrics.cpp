#include "lf/sim/run_metrics.h"

#include <algorithm>
#include <cmath>

#include "lf/sim/line_defocus.h"

namespace lf::sim {

void MetricsAccumulator::add(const LineRecord& line) {
  if (line.paused) {
    ++paused_lines_;
    return;
  }
  if (lines_ > 0) last_pitch_mm_ = line.x_mm - last_x_mm_;
  // A run of out-of-focus lines ends at the first line back in focus: its length is the distance
  // from the run's first line to this one.
  if (line.in_dof && in_run_) {
    in_run_ = false;
    if (line.x_mm - run_start_mm_ > longest_mm_) {
      longest_mm_ = line.x_mm - run_start_mm_;
      longest_start_mm_ = run_start_mm_;
    }
  } else if (!line.in_dof && !in_run_) {
    in_run_ = true;
    run_start_mm_ = line.x_mm;
  }
  last_x_mm_ = line.x_mm;

  ++lines_;
  in_track_ += line.in_dof ? 1 : 0;
  in_line_sum_ += line.in_dof_line;
  sum_sq_ += line.defocus_mm * line.defocus_mm;
  max_ = std::max(max_, line.defocus_mm);
  line_sum_sq_mm2_ += line.rms_defocus_line_mm * line.rms_defocus_line_mm;
  line_max_mm_ = std::max(line_max_mm_, line.max_defocus_line_mm);
  const double jitter_px = std::abs(line.line_of_sight_offset_px);
  artifact_lines_ += jitter_px > kVisibleJitterPx ? 1 : 0;
  max_jitter_px_ = std::max(max_jitter_px_, jitter_px);
  distortion_sum_sq_px2_ += line.rms_distortion_px * line.rms_distortion_px;
  distortion_max_px_ = std::max(distortion_max_px_, line.max_distortion_px);
  sharpness_sum_ += line.sharpness;
  sharpness_in_focus_sum_ += line.sharpness_in_focus;
}

RunMetrics MetricsAccumulator::result(std::int64_t adjustments, double max_z_speed_mm_s) const {
  RunMetrics m;
  m.lines = lines_;
  m.adjustments = adjustments;
  m.max_z_speed_mm_s = max_z_speed_mm_s;
  m.paused_lines = paused_lines_;
  if (lines_ == 0) return m;
  const auto n = static_cast<double>(lines_);
  m.in_dof_track = static_cast<double>(in_track_) / n;
  m.in_dof_line = in_line_sum_ / n;
  m.rms_defocus_mm = std::sqrt(sum_sq_ / n);
  m.max_defocus_mm = max_;
  // Every line has the same number of pixels, so the mean of the lines' mean squares is the mean
  // square over all pixels.
  m.rms_defocus_line_mm = std::sqrt(line_sum_sq_mm2_ / n);
  m.max_defocus_line_mm = line_max_mm_;
  m.longest_out_of_focus_mm = longest_mm_;
  m.longest_out_of_focus_start_mm = longest_start_mm_;
  if (in_run_) {
    // Still out of focus at the last line: it counts for one more pitch.
    const double open_mm = last_x_mm_ + last_pitch_mm_ - run_start_mm_;
    if (open_mm > m.longest_out_of_focus_mm) {
      m.longest_out_of_focus_mm = open_mm;
      m.longest_out_of_focus_start_mm = run_start_mm_;
    }
  }
  m.artifact_lines = artifact_lines_;
  m.max_jitter_px = max_jitter_px_;
  m.rms_distortion_px = std::sqrt(distortion_sum_sq_px2_ / n);
  m.max_distortion_px = distortion_max_px_;
  m.sharpness_ratio = sharpness_in_focus_sum_ > 0 ? sharpness_sum_ / sharpness_in_focus_sum_ : 0.0;
  return m;
}

RunMetrics MetricsAccumulator::result(std::span<const Diagnostic> diagnostics,
                                      double max_z_speed_mm_s) const {
  std::int64_t adjustments = 0;
  double pause_s = 0.0;
  for (const auto& d : diagnostics) {
    adjustments += d.refocus() != nullptr;
    if (const PauseEvent* p = d.pause()) pause_s += p->duration_s;
  }
  RunMetrics m = result(adjustments, max_z_speed_mm_s);
  // Nanoseconds are far below the twin's time step: rounding there drops the float sum's last
  // digit, which would otherwise print (11.600000000000001 for pauses of 11.6 s in all).
  m.pause_time_s = std::round(pause_s * 1e9) / 1e9;
  return m;
}

}  // namespace lf::sim
