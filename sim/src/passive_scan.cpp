#include "lf/sim/passive_scan.h"

#include <cmath>
#include <deque>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "lf/core/streaming_focus.h"
#include "lf/core/thesis_compat_focus.h"
#include "lf/sim/png_file.h"

namespace lf::sim {

PassiveScanResult run_passive_scan(const Scene& scene, const RigConfig& rig, const SimParams& sim,
                                   const PassiveScanConfig& config) {
  FocusCamera camera(scene, rig.camera, config.image, sim.seed);
  PassiveScanResult out;
  std::vector<StreamingFocusMeasure> measures;
  const std::vector<ThesisCompatMeasure> compat = {
      ThesisCompatMeasure::kGradient, ThesisCompatMeasure::kLaplacian, ThesisCompatMeasure::kWavelet};
  const int width = config.image.window.width();
  if (config.thesis_compat) {
    for (ThesisCompatMeasure m : compat) out.measure_names.emplace_back(to_string(m));
  } else {
    for (FocusMeasure m : config.measures) {
      measures.emplace_back(m, config.window_lines, width);
      out.measure_names.emplace_back(to_string(m));
    }
  }
  // The compat measures see the whole window: the newest window_lines lines, oldest first.
  std::deque<double> recent;
  std::vector<double> window_copy;
  out.z_focal_mm =
      scene.height_mm(scene.scan_start_x_mm, scene.track_y_mm) + rig.focus_offset_mm;
  const auto n_lines =
      static_cast<std::int64_t>(std::floor(scene.scan_length_mm / rig.camera.line_pitch_mm)) + 1;
  out.lines.reserve(static_cast<std::size_t>(n_lines));
  out.image.reserve(static_cast<std::size_t>(n_lines) * static_cast<std::size_t>(rig.camera.pixels));
  for (std::int64_t i = 0; i < n_lines; ++i) {
    const double x_mm = static_cast<double>(i) * rig.camera.line_pitch_mm;
    const double x_world_mm = scene.scan_start_x_mm + x_mm;
    const std::span<const double> window = camera.capture(x_world_mm, out.z_focal_mm);
    PassiveLine line;
    line.x_mm = x_mm;
    line.surface_mm = camera.window_centre_height_mm(x_world_mm);
    line.defocus_mm = line.surface_mm - out.z_focal_mm;
    for (auto& m : measures) {
      m.push(window);
      line.values.push_back(m.full() ? m.value() : std::numeric_limits<double>::quiet_NaN());
    }
    if (config.thesis_compat) {
      recent.insert(recent.end(), window.begin(), window.end());
      if (recent.size() > static_cast<std::size_t>(config.window_lines * width)) {
        recent.erase(recent.begin(), recent.begin() + width);
      }
      const bool full = recent.size() == static_cast<std::size_t>(config.window_lines * width);
      window_copy.assign(recent.begin(), recent.end());
      for (ThesisCompatMeasure m : compat) {
        line.values.push_back(
            full ? thesis_compat_focus_measure(
                       m, GrayWindow(window_copy, config.window_lines, width))
                 : std::numeric_limits<double>::quiet_NaN());
      }
    }
    out.lines.push_back(std::move(line));
    for (double v : camera.last_full_line()) out.image.push_back(static_cast<float>(v));
  }
  return out;
}

void write_passive_image_png(const PassiveScanResult& result, int pixels, const std::string& path) {
  const auto total = result.image.size();
  if (pixels <= 0 || total == 0 || total % static_cast<std::size_t>(pixels) != 0) {
    throw std::runtime_error(path + ": no passive image to write");
  }
  double mean = 0.0;
  for (float v : result.image) mean += v;
  mean /= static_cast<double>(total);
  const double scale = mean > 0.0 ? 255.0 / (2.0 * mean) : 1.0;
  cv::Mat out(static_cast<int>(total / static_cast<std::size_t>(pixels)), pixels, CV_8UC1);
  for (std::size_t i = 0; i < total; ++i) {
    out.data[i] = cv::saturate_cast<std::uint8_t>(result.image[i] * scale);
  }
  write_png_file(out, path);
}

}  // namespace lf::sim
