#pragma once
// The thesis's passive-focus experiments (section 4.2.1, figures 14-16) on the twin: scan the
// scene with the camera height fixed and compute every focus measure over a sliding window of the
// newest lines, as a continuous passive autofocus would see them.
#include <string>
#include <vector>

#include "lf/core/focus_measures.h"
#include "lf/sim/focus_camera.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/scene.h"

namespace lf::sim {

struct PassiveScanConfig {
  std::vector<FocusMeasure> measures = all_focus_measures();
  FocusImageConfig image;      ///< thesis defaults: luminance, 200 px window, rows normalised
  int window_lines = 20;       ///< the thesis's num_rows
  /// Instead of `measures`, the three measures of the thesis's MATLAB prototype with its defects
  /// (lf/core/thesis_compat_focus.h), computed on the whole window at each line.
  bool thesis_compat = false;
};

struct PassiveLine {
  double x_mm = 0.0;        ///< from the scan start
  double surface_mm = 0.0;  ///< truth under the window's centre
  double defocus_mm = 0.0;  ///< surface - focal plane (positive: surface above focus)
  /// One per measure, in config order; NaN until the window holds window_lines lines.
  std::vector<double> values;
};

struct PassiveScanResult {
  std::vector<std::string> measure_names;  ///< one per PassiveLine::values entry
  double z_focal_mm = 0.0;  ///< the fixed focal plane (world height)
  std::vector<PassiveLine> lines;
  /// The selected image of every full line (line-major, camera.pixels per line), for plots.
  std::vector<float> image;
};

/// Lines every camera.line_pitch_mm from the scan start over its length; the focal plane stays
/// rig.focus_offset_mm above the surface under the laser track at the start. Noise from sim.seed.
PassiveScanResult run_passive_scan(const Scene& scene, const RigConfig& rig, const SimParams& sim,
                                   const PassiveScanConfig& config);

/// The result's image as an 8-bit grayscale PNG, one row per line, twice the image's mean at
/// full white. Throws std::runtime_error naming the path on failure.
void write_passive_image_png(const PassiveScanResult& result, int pixels, const std::string& path);

}  // namespace lf::sim
