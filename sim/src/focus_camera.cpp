#include "lf/sim/focus_camera.h"

#include <cmath>

#include "lf/sim/random_stream.h"

namespace lf::sim {
namespace {

FocusWindowPx whole_line(int pixels) { return {0, pixels}; }

}  // namespace

FocusCamera::FocusCamera(const Scene& scene, const CameraParams& camera,
                         const FocusImageConfig& image, std::uint64_t seed)
    : scene_(scene),
      image_(image),
      renderer_(scene, camera),
      window_extractor_(camera.pixels, camera.bands, image.bands, image.window,
                        image.normalise_rows),
      full_extractor_(camera.pixels, camera.bands, image.bands, whole_line(camera.pixels),
                      image.normalise_rows),
      rng_(random_stream(seed, RandomStream::kFocusCapture)),
      surface_mm_(static_cast<std::size_t>(camera.pixels)),
      bil_(static_cast<std::size_t>(camera.pixels) * static_cast<std::size_t>(camera.bands)),
      window_(static_cast<std::size_t>(image.window.width())),
      full_line_(static_cast<std::size_t>(camera.pixels)) {}

std::span<const double> FocusCamera::capture(double x_world_mm, double z_focal_mm) {
  renderer_.surface_heights(x_world_mm, surface_mm_);
  renderer_.render(x_world_mm, z_focal_mm, surface_mm_, rng_, bil_);
  window_extractor_.extract(bil_, window_);
  full_extractor_.extract(bil_, full_line_);
  return window_;
}

double FocusCamera::window_centre_height_mm(double x_world_mm) const {
  const double c = image_.window.centre_px();
  const int p0 = static_cast<int>(std::floor(c));
  const double f = c - p0;
  const double y0 = renderer_.pixel_y_mm(p0), y1 = renderer_.pixel_y_mm(p0 + 1);
  return scene_.height_mm(x_world_mm, y0 + f * (y1 - y0));
}

}  // namespace lf::sim
