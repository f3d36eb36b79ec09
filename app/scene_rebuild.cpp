#include "scene_rebuild.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "lf/core/input_error.h"
#include "lf/core/surface_profile.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_format.h"
#include "lf/log/event_log_reader.h"
#include "lf/sim/scene.h"
#include "run_config_loader.h"

namespace lf::app {
namespace {

// Profile resolution: a laser reading every 100 ms tick is 0.21 mm of travel at normal speed;
// finer bins would hold single noisy readings.
constexpr double kBinMm = 0.2;
// The scene loader's margins (scenes/README.md "grid").
constexpr double kScanMarginMm = 20.0;
constexpr double kHalfWidthMm = 45.0;

/// printf into a string of whatever length it takes (a huge value prints 300 digits with %f).
template <typename... Args>
std::string fmt(const char* f, Args... args) {
  const int n = std::snprintf(nullptr, 0, f, args...);
  std::string s(static_cast<std::size_t>(std::max(n, 0)), '\0');
  std::snprintf(s.data(), s.size() + 1, f, args...);
  return s;
}

/// v to `decimals` places, written in the fewest digits that read back as that double.
std::string num(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(v * scale) / scale;
  return format_number(std::isfinite(rounded) ? rounded : v);
}

/// The reference distance the recorded pre-run measured at the camera line, if it got there.
std::optional<double> recorded_reference_mm(const std::vector<EventRecord>& records) {
  for (const auto& r : records) {
    if (r.output.prerun) return r.output.prerun->reference_distance_mm;
  }
  return std::nullopt;
}

// For a double-quoted YAML string: no quotes or backslashes to escape.
std::string plain(std::string s) {
  std::replace(s.begin(), s.end(), '"', '\'');
  std::replace(s.begin(), s.end(), '\\', '/');
  return s;
}

}  // namespace

void rebuild_scene(const std::filesystem::path& run_dir, const std::filesystem::path& scene_path,
                   std::ostream& out) {
  const RunConfig cfg = load_run_config((run_dir / "config.yaml").string());
  const EventLog log = read_event_log((run_dir / "events.jsonl").string());
  std::vector<Input> inputs;
  inputs.reserve(log.records.size());
  for (const auto& r : log.records) inputs.push_back(r.input);

  ProfileGeometry g;
  g.tilt_deg = cfg.rig.laser.tilt_deg;
  g.laser_offset_mm = cfg.controller.calibration.laser_offset_mm;
  // The pre-run's reference reading: the camera was focused on the surface there.
  g.standoff_mm = recorded_reference_mm(log.records).value_or(cfg.rig.laser.standoff_mm);
  g.x_counts_per_mm = cfg.controller.calibration.x_counts_per_mm;
  g.laser_window_s = (cfg.rig.laser.average_count - 1) / cfg.rig.laser.raw_rate_hz;
  const RebuiltProfile rebuilt = rebuild_surface_profile(inputs, g);
  std::vector<ProfilePoint> points = binned_profile(rebuilt.samples, kBinMm);
  if (points.size() < 2) {
    throw InputError(run_dir.string() + ": too few valid laser samples to rebuild a profile");
  }
  // Heights above the lowest point seen: for a scan that sees the table, the table is z = 0.
  double lowest_mm = points.front().height_mm, highest_mm = lowest_mm;
  for (const auto& p : points) {
    lowest_mm = std::min(lowest_mm, p.height_mm);
    highest_mm = std::max(highest_mm, p.height_mm);
  }
  const std::string events = (run_dir / "events.jsonl").string();
  for (const auto& p : points) {
    if (!std::isfinite(p.x_mm) || !std::isfinite(p.height_mm)) {
      throw InputError(events + ": a profile point rebuilt from it is not finite (x = " +
                       format_number(p.x_mm) + " mm): its positions or readings are not usable");
    }
  }
  const double length_mm = cfg.controller.scan_length_mm;
  const double x_lo = std::min(-kScanMarginMm, std::floor(points.front().x_mm) - 1);
  const double x_hi = std::max(length_mm + kScanMarginMm, std::ceil(points.back().x_mm) + 1);

  std::string y;
  y += "# Rebuilt by 'linefocus replay --to-scene " + run_dir.string() + "' from the run's laser\n";
  y += "# samples and stage positions: x along the scan from the camera line's start, heights\n";
  y += "# above the lowest point seen. Materials are not measured: the table stands in for all.\n";
  y += "description: \"profile rebuilt from " + plain(run_dir.string()) +
       fmt(" (%zu laser readings in ", rebuilt.samples.size()) +
       fmt("%.1f mm bins; Z %.1f +- %.1f counts per laser mm from the pre-run)\"\n", kBinMm,
           std::abs(rebuilt.z_calibration.slope), rebuilt.z_calibration.slope_stderr);
  y += "scan: {start_x_mm: 0, length_mm: " + format_number(length_mm) + ", track_y_mm: 0}\n";
  y += "grid: {mm_per_px: 0.1, x_range_mm: [" + format_number(x_lo) + ", " + format_number(x_hi) +
       "], y_range_mm: [" + format_number(-kHalfWidthMm) + ", " + format_number(kHalfWidthMm) +
       "]}\n";
  y += "height:\n  generator: profile\n  profile_mm:\n";
  // x to 1 um and heights to 0.1 um: the bins are 0.2 mm apart, the readings noisier than that.
  for (const auto& p : points) {
    y += "    - [" + num(p.x_mm, 3) + ", " + num(p.height_mm - lowest_mm, 4) + "]\n";
  }
  y += "materials: [table]\nsurface:\n  base: table\n";
  // The run's values must make a scene that loads (a profile kilometres long, heights beyond
  // the loader's limits): said about the run, before anything is written.
  try {
    sim::load_scene_from_string(y, scene_path.string());
  } catch (const InputError& e) {
    throw InputError(run_dir.string() + ": the scene rebuilt from this run would not load (" +
                     e.what() + ")");
  }

  if (scene_path.has_parent_path()) std::filesystem::create_directories(scene_path.parent_path());
  // What we write must load (load_scene throws InputError otherwise); it is checked under the
  // temporary name, so a scene that does not load is never left under the final one.
  write_file_atomically(scene_path, y,
                        [](const std::filesystem::path& tmp) { sim::load_scene(tmp.string()); });
  out << "linefocus replay --to-scene: " << scene_path.string() << "\n";
  if (log.truncated_final_record) out << "  " << *log.truncated_final_record << "\n";
  out << fmt("  %zu laser readings -> %zu profile points, x %.1f..%.1f mm, heights 0..%.2f mm\n",
             rebuilt.samples.size(), points.size(), points.front().x_mm, points.back().x_mm,
             highest_mm - lowest_mm);
  out << fmt("  Z %.1f +- %.1f counts per laser mm (least squares over %zu pre-run readings)\n",
             std::abs(rebuilt.z_calibration.slope), rebuilt.z_calibration.slope_stderr,
             rebuilt.z_calibration.n);
}

}  // namespace lf::app
