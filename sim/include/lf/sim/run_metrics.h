#pragma once
// Focus quality of a run from its ground-truth lines.
#include <cstdint>
#include <span>
#include <vector>

#include "lf/io/events.h"

#include "lf/sim/line_record.h"

namespace lf::sim {

struct RunMetrics {
  double in_dof_track = 0.0;    ///< fraction of lines whose laser-track pixel is within the DOF
  double in_dof_line = 0.0;     ///< fraction of all pixels of all lines within the DOF
  double rms_defocus_mm = 0.0;  ///< on the track pixel
  double max_defocus_mm = 0.0;  ///< on the track pixel
  double rms_defocus_line_mm = 0.0;  ///< over every pixel of every line
  double max_defocus_line_mm = 0.0;
  /// Longest run of consecutive lines out of the DOF on the track, as scan distance: each line
  /// stands for the distance to the next one (the last for the pitch before it).
  double longest_out_of_focus_mm = 0.0;
  double longest_out_of_focus_start_mm = 0.0;  ///< scan position of that run's first line
  /// Lines whose line of sight is off by more than kVisibleJitterPx (line_defocus.h).
  std::int64_t artifact_lines = 0;
  double max_jitter_px = 0.0;
  double rms_distortion_px = 0.0;  ///< over every pixel of every line
  double max_distortion_px = 0.0;
  /// Sum of the lines' focus measures over the same sum rendered all in focus (1 = as sharp as
  /// the ideal); 0 when sharpness was not measured.
  double sharpness_ratio = 0.0;
  std::int64_t adjustments = 0;
  double max_z_speed_mm_s = 0.0;
  std::int64_t lines = 0;  ///< lines of the scan (the paused ones not counted)
  std::int64_t paused_lines = 0;  ///< over ground already scanned (LineRecord::paused)
  double pause_time_s = 0.0;  ///< X stopped for Z and backing up (the controller's pause records)
};

/// Accumulates lines one at a time, in capture order (the cube is never held).
class MetricsAccumulator {
 public:
  void add(const LineRecord& line);
  /// adjustments and max_z_speed come from the controller's log and the harness.
  RunMetrics result(std::int64_t adjustments, double max_z_speed_mm_s) const;
  /// The same with the adjustments (refocus events) and the pause time (pause events' durations)
  /// counted from the controller's diagnostics.
  RunMetrics result(std::span<const Diagnostic> diagnostics, double max_z_speed_mm_s) const;

 private:
  std::int64_t lines_ = 0;
  std::int64_t paused_lines_ = 0;
  std::int64_t in_track_ = 0;
  double in_line_sum_ = 0.0;
  double sum_sq_ = 0.0;
  double max_ = 0.0;
  double line_sum_sq_mm2_ = 0.0;
  double line_max_mm_ = 0.0;
  std::int64_t artifact_lines_ = 0;
  double max_jitter_px_ = 0.0;
  double distortion_sum_sq_px2_ = 0.0;
  double distortion_max_px_ = 0.0;
  double sharpness_sum_ = 0.0;
  double sharpness_in_focus_sum_ = 0.0;
  // The out-of-focus run in progress and the longest finished one.
  double last_x_mm_ = 0.0;
  double last_pitch_mm_ = 0.0;
  bool in_run_ = false;
  double run_start_mm_ = 0.0;
  double longest_mm_ = 0.0;
  double longest_start_mm_ = 0.0;
};

}  // namespace lf::sim
