#pragma once
// The camera as a focus measure sees it outside a scan: full-model lines (every band, defocus
// blur, noise) rendered at any scan position and focal plane height, reduced to the focus
// window's samples (lf/core/focus_line.h). The initial focus sweep and the passive experiments
// take their lines from here.
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "lf/core/focus_line.h"
#include "lf/sim/camera_params.h"
#include "lf/sim/line_renderer.h"
#include "lf/sim/scene.h"

namespace lf::sim {

/// How camera lines become focus samples.
struct FocusImageConfig {
  BandSelection bands;
  FocusWindowPx window;
  bool normalise_rows = true;  ///< divide each line by its mean (thesis appendix 7.6.3)
};

class FocusCamera {
 public:
  /// The scene must outlive the camera. Throws lf::InputError on bad camera params and
  /// std::invalid_argument when the bands or the window do not fit the camera.
  FocusCamera(const Scene& scene, const CameraParams& camera, const FocusImageConfig& image,
              std::uint64_t seed);

  /// Renders the line seen at world x with the focal plane at world height z_focal_mm; returns
  /// the window's samples (valid until the next call).
  std::span<const double> capture(double x_world_mm, double z_focal_mm);
  /// The selected image (luminance or band) of the whole last line, normalised like the window
  /// when normalise_rows is set: what the passive plots show.
  std::span<const double> last_full_line() const { return full_line_; }
  /// Ground truth: surface height under the window's centre at world x.
  double window_centre_height_mm(double x_world_mm) const;
  const FocusImageConfig& image() const { return image_; }

 private:
  const Scene& scene_;
  FocusImageConfig image_;
  LineRenderer renderer_;
  FocusLineExtractor window_extractor_, full_extractor_;
  std::mt19937_64 rng_;
  std::vector<float> surface_mm_;
  std::vector<std::uint16_t> bil_;
  std::vector<double> window_, full_line_;
};

}  // namespace lf::sim
