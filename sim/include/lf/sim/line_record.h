#pragma once
// Ground truth for one camera line: where it was taken and how far out of focus it was.
#include <cstdint>
#include <span>

namespace lf::sim {

struct LineRecord {
  std::int64_t line = 0;
  double t_s = 0.0;
  double x_mm = 0.0;         ///< camera line position along the scan, from the scan start
  double z_focal_mm = 0.0;   ///< focal plane height (world z)
  double surface_mm = 0.0;   ///< surface height on the laser track pixel
  double defocus_mm = 0.0;   ///< |surface - focal plane| on the track pixel
  bool in_dof = false;       ///< defocus_mm <= depth of field on the track pixel
  double in_dof_line = 0.0;  ///< fraction of the line's pixels within the depth of field
  double max_defocus_line_mm = 0.0;
  double rms_defocus_line_mm = 0.0;  ///< RMS |surface - focal plane| over the line's pixels
  /// Along-track displacement of the line of sight by vibration, in pixels (0 until a vibration
  /// model sets it); line_defocus.h says how the distortion below combines it.
  double line_of_sight_offset_px = 0.0;
  double rms_distortion_px = 0.0;  ///< image displacement over the line's pixels (line_defocus.h)
  double max_distortion_px = 0.0;
  /// Focus measure of the line (focus_measure.h) as rendered and rendered all in focus, in DN^2;
  /// both 0 when the run does not measure sharpness.
  double sharpness = 0.0;
  double sharpness_in_focus = 0.0;
  /// The laser's newest output when the line was taken (NaN while it reports no measurement) and
  /// the noise-free distance along its centre ray: their difference is the sensor's error.
  double laser_mm = 0.0;
  double laser_true_mm = 0.0;
  double z_stage_mm = 0.0;  ///< camera height change since the start (true, up positive)
  /// Taken while the X stage stood still after the scan had started, or behind the furthest line
  /// taken so far (pause-and-adjust backs X up for a run-up): a strip of the object already in
  /// the scan. Left out of the cube and the metrics.
  bool paused = false;
};

/// Receives each line as it is captured; bil is empty when no cube is rendered.
class LineSink {
 public:
  virtual ~LineSink() = default;
  virtual void on_line(const LineRecord& record, std::span<const std::uint16_t> bil) = 0;
};

}  // namespace lf::sim
