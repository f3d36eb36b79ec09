#include "lf/sim/line_quality_probe.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "lf/sim/line_defocus.h"
#include "lf/sim/png_file.h"
#include "lf/sim/random_stream.h"

namespace lf::sim {
namespace {

CameraParams one_band(CameraParams camera) {
  camera.bands = 1;
  camera.wavelength_min_nm = LineQualityProbe::kBandNm;
  camera.wavelength_max_nm = LineQualityProbe::kBandNm;
  return camera;
}

}  // namespace

LineQualityProbe::LineQualityProbe(const Scene& scene, const CameraParams& camera,
                                   bool measure_sharpness, std::uint64_t seed, LineSink* next)
    : scene_(scene),
      camera_(camera),
      measure_sharpness_(measure_sharpness),
      band_(scene, one_band(camera)),
      rng_(random_stream(seed, RandomStream::kLineProbe)),
      next_(next) {
  const auto pixels = static_cast<std::size_t>(camera.pixels);
  surface_mm_.resize(pixels);
  zero_dz_mm_.assign(pixels, 0.0f);
  reflectance_.resize(pixels);
  line_.resize(pixels);
  line_in_focus_.resize(pixels);
  in_focus_histogram_.assign(measure_sharpness ? 65536 : 0, 0);
}

void LineQualityProbe::on_line(const LineRecord& record, std::span<const std::uint16_t> bil) {
  // The harness fills the per-pixel defocus and distortion (line_defocus.h); this adds sharpness.
  LineRecord r = record;
  if (measure_sharpness_) {
    const double x_world_mm = scene_.scan_start_x_mm + record.x_mm;
    // The camera sees the ground its (vibrating) line of sight points at; the all-in-focus ideal
    // is the nominal line.
    const double seen_x_mm = x_world_mm + record.line_of_sight_offset_px * camera_.gsd_mm;
    band_.surface_heights(seen_x_mm, surface_mm_);
    std::mt19937_64 same_noise = rng_;
    band_.render(seen_x_mm, record.z_focal_mm, surface_mm_, rng_, line_);
    band_.sample_reflectance(x_world_mm, zero_dz_mm_, reflectance_);
    band_.expose(zero_dz_mm_, reflectance_, same_noise, line_in_focus_);
    r.sharpness = as_rendered_.add_line(line_);
    r.sharpness_in_focus = in_focus_.add_line(line_in_focus_);
    // A line over ground already scanned (pause-and-adjust) repeats one before it: the band image
    // leaves it out, as the cube does, so that its rows are the cube's.
    if (!record.paused) {
      image_.insert(image_.end(), line_.begin(), line_.end());
      for (const std::uint16_t v : line_in_focus_) ++in_focus_histogram_[v];
    }
  }
  ++lines_;
  if (next_) next_->on_line(r, bil);
}

std::pair<int, int> LineQualityProbe::band_stretch() const {
  std::size_t total = 0;
  for (const std::size_t n : in_focus_histogram_) total += n;
  const auto at = [&](double share) {
    const auto count = std::max<std::size_t>(
        static_cast<std::size_t>(std::ceil(share * static_cast<double>(total))), 1);
    std::size_t cumulative = 0;
    for (int v = 0; v < 65536; ++v) {
      cumulative += in_focus_histogram_[static_cast<std::size_t>(v)];
      if (cumulative >= count) return v;
    }
    return 65535;
  };
  const int low = at(kStretchLow);
  const int high = std::max(at(kStretchHigh), low + 1);  // a flat image: a one-level range
  return {low, high};
}

void LineQualityProbe::write_band_png(const std::string& path) const {
  const std::size_t pixels = static_cast<std::size_t>(camera_.pixels);
  const auto rows = static_cast<int>(image_.size() / pixels);
  if (!measure_sharpness_ || rows == 0) {
    throw std::runtime_error(path + ": no band image (sharpness not measured or no lines)");
  }
  const auto [low, high] = band_stretch();
  cv::Mat image(rows, camera_.pixels, CV_16UC1);
  for (int row = 0; row < rows; ++row) {
    const std::uint16_t* src = image_.data() + static_cast<std::size_t>(row) * pixels;
    auto* dst = image.ptr<std::uint16_t>(row);
    for (std::size_t p = 0; p < pixels; ++p) {
      const double scaled = 65535.0 * (static_cast<double>(src[p]) - low) / (high - low);
      dst[p] = static_cast<std::uint16_t>(std::clamp(scaled, 0.0, 65535.0) + 0.5);
    }
  }
  write_png_file(image, path);
}

}  // namespace lf::sim
