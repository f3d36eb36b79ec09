#pragma once
// Completes each captured line's ground truth on its way from the harness to the run's sink with
// the line's sharpness against the same line rendered all in focus (focus_measure.h). The harness
// itself fills the defocus and image distortion of every pixel (line_defocus.h).
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "lf/sim/camera_params.h"
#include "lf/sim/focus_measure.h"
#include "lf/sim/line_record.h"
#include "lf/sim/line_renderer.h"
#include "lf/sim/scene.h"

namespace lf::sim {

/// A LineSink that fills LineRecord's sharpness fields, then passes the line on.
///
/// Sharpness is measured on one band, re-rendered here with the camera's model twice per line:
/// with the line's real focal plane (and line-of-sight offset), and with every pixel in focus. Both
/// renderings use the same noise draw, so the ratio of their gradient energies measures the blur
/// and not the noise. Rendering one band instead of reading the cube keeps the measure available
/// when no cube is rendered (--no-cube, compare) and identical whether one is or not.
class LineQualityProbe final : public LineSink {
 public:
  /// Mid-visible: where the scenes' materials and textures show contrast.
  static constexpr double kBandNm = 550.0;

  /// The scene must outlive the probe; next may be null. Without measure_sharpness it only passes
  /// lines on.
  LineQualityProbe(const Scene& scene, const CameraParams& camera, bool measure_sharpness,
                   std::uint64_t seed, LineSink* next);

  void on_line(const LineRecord& record, std::span<const std::uint16_t> bil) override;

  bool measures_sharpness() const { return measure_sharpness_; }
  std::int64_t lines() const { return lines_; }
  /// The band as rendered (real focal plane), one row per line the cube keeps (not the paused
  /// ones), as a 16-bit grayscale PNG: a band image of the scan that exists without the cube.
  /// Stretched for the eye, DN band_stretch().first black and .second white, linear between:
  /// unstretched, the table's 14000 DN of 65535 looked nearly black. Throws std::runtime_error
  /// naming the path on failure, or when sharpness is off or no line arrived.
  void write_band_png(const std::string& path) const;
  /// The 1st and 99th percentiles (DN) of the band rendered all in focus over the same lines: the
  /// stretch hangs on the scene and the lines scanned, not on how well they were focused (blur
  /// narrows an image's range, which a stretch of its own would widen again), so every run of a
  /// scene, in focus or not, gets nearly the same grey scale and their band images compare.
  std::pair<int, int> band_stretch() const;
  static constexpr double kStretchLow = 0.01;
  static constexpr double kStretchHigh = 0.99;

 private:
  const Scene& scene_;
  CameraParams camera_;
  bool measure_sharpness_;
  LineRenderer band_;  ///< the camera reduced to kBandNm
  std::mt19937_64 rng_;
  LineSink* next_;
  GradientEnergy as_rendered_, in_focus_;
  std::vector<float> surface_mm_, zero_dz_mm_, reflectance_;
  std::vector<std::uint16_t> line_, line_in_focus_;
  std::vector<std::uint16_t> image_;  ///< the band as rendered, line-major, paused lines left out
  std::vector<std::size_t> in_focus_histogram_;  ///< DN counts of the all-in-focus band, same lines
  std::int64_t lines_ = 0;
};

}  // namespace lf::sim
