#pragma once
// The push-broom camera's image formation for one line: what the surface reflects at each pixel
// and band, blurred by defocus along and across track, turned into noisy uint16 DN in BIL order.
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <vector>

#include "lf/sim/camera_params.h"
#include "lf/sim/scene.h"

namespace lf::sim {

/// What the renderer samples: the scene as functions of world (x, y) plus the material spectra
/// already sampled at the camera's bands. A Scene adapts to it (line_scene_from); tests and
/// benchmarks build one from lambdas without a scene file.
struct LineScene {
  std::function<double(double x_mm, double y_mm)> height_mm;
  std::function<SurfacePoint(double x_mm, double y_mm)> surface_at;
  /// Reflectance 0..1 of each material at each band: [material][band], indexed by SurfacePoint.
  std::vector<std::vector<float>> material_reflectance;
  double track_y_mm = 0.0;  ///< world y of the camera line's centre pixel
  /// When set, heights are read from it directly (the hot path of every simulated line) rather
  /// than through height_mm.
  const HeightField* height_field = nullptr;
};

/// Views a Scene as a LineScene. The scene is referenced, not copied: it must outlive the result.
/// Throws lf::InputError if the scene has no materials or a spectrum has the wrong band count.
LineScene line_scene_from(const Scene& scene, const std::vector<double>& wavelengths_nm);

/// Renders camera lines over a scene. Holds scratch buffers sized in the constructor, so rendering
/// a line allocates nothing; not thread-safe (one renderer per thread).
class LineRenderer {
 public:
  /// Throws lf::InputError on bad params or scene. The scene must outlive the renderer.
  LineRenderer(const Scene& scene, const CameraParams& params);
  LineRenderer(LineScene scene, const CameraParams& params);

  const CameraParams& params() const { return params_; }
  /// The pixel that sits on the laser track (world y = track_y_mm).
  int track_pixel() const { return params_.pixels / 2; }
  /// World y of pixel i: track_y_mm + (i - track_pixel()) * gsd_mm * magnification.
  double pixel_y_mm(int pixel) const;
  /// For the next lines: the footprint scale (object distance / focus distance: the lens is not
  /// telecentric, so a nearer object is seen smaller) and the along-scan motion during one
  /// exposure in mm. Defaults 1 and 0.
  void set_line_geometry(double magnification, double smear_mm);

  /// Ground-truth surface height under each pixel of the line at scan position x_fov_mm.
  /// out_mm.size() must be pixels.
  void surface_heights(double x_fov_mm, std::span<float> out_mm) const;

  /// Renders the line the camera sees at scan position x_fov_mm with its focal plane at world
  /// height z_focal_mm; surface_mm is the height under each pixel (from surface_heights). Writes
  /// pixels * bands samples in BIL order, out_bil[b * pixels + p] (ENVI BIL keeps, per line, all
  /// pixels of band 0, then of band 1, ...). Draws one number from rng per line.
  void render(double x_fov_mm, double z_focal_mm, std::span<const float> surface_mm,
              std::mt19937_64& rng, std::span<std::uint16_t> out_bil);

  // The two halves of render(), on plain arrays, for callers that bring their own reflectance.

  /// Reflectance per pixel and band (pixel-major, out[p * bands + b]) at scan position x_fov_mm,
  /// averaged along track over the defocus PSF. dz_mm[p] = surface height - focal plane height.
  void sample_reflectance(double x_fov_mm, std::span<const float> dz_mm,
                          std::span<float> out) const;
  /// Blurs a pixel-major reflectance line across track for each pixel's dz_mm, converts it to DN,
  /// adds read and shot noise and writes the BIL line. Draws one number from rng.
  void expose(std::span<const float> dz_mm, std::span<const float> reflectance,
              std::mt19937_64& rng, std::span<std::uint16_t> out_bil);

 private:
  void check_line_sizes(std::span<const float> per_pixel, std::size_t per_band_size,
                        const char* what) const;

  CameraParams params_;
  LineScene scene_;
  double magnification_ = 1.0;
  double smear_mm_ = 0.0;
  std::vector<float> material_reflectance_;  // flat [material * bands + band]
  std::vector<float> normal_quantiles_;      // unit-variance Gaussian by inverse CDF, see .cpp
  // Along-track quadrature: offsets in units of the along-track sigma and their weights.
  std::vector<double> along_nodes_;
  std::vector<double> along_weights_;
  // Per-line scratch, sized once so a line allocates nothing.
  std::vector<float> dz_mm_;
  std::vector<float> sigma_px_;
  std::vector<float> reflectance_;
  // One block of kBlockPixels pixels (pixel-major) on its way from reflectance to DN.
  static constexpr std::size_t kBlockPixels = 16;
  std::vector<float> blurred_;
  std::vector<float> noise_;
  std::vector<float> noise_sigma_;
  std::vector<std::uint16_t> dn_block_;
};

}  // namespace lf::sim
