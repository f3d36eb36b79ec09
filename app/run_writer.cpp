#include "run_writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "lf/log/event_format.h"
#include "lf/sim/band_binning.h"
#include "run_metric_table.h"
#include "yaml_number.h"

namespace lf::app {
namespace {

std::FILE* open_or_throw(const std::filesystem::path& p) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) throw std::runtime_error(p.string() + ": cannot open for writing");
  return f;
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(p.string() + ": write failed");
}

std::string n(double v) { return format_number(v); }

/// A time of the run's clock, which counts integer nanoseconds: to_seconds() multiplies the count
/// by 1e-9 and leaves float noise (24.2 s comes out 24.200000000000003); the count divided by 1e9
/// is the double nearest the exact time, so the text is the time the clock had (24.2).
std::string seconds(double t_s) {
  if (!std::isfinite(t_s)) return n(t_s);
  return n(static_cast<double>(std::llround(t_s * 1e9)) / 1e9);
}

/// prerun.yaml: the pre-run's figures, an empty map when it never finished.
std::string prerun_yaml(const std::optional<PreRunSummary>& prerun) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  if (prerun) {
    y << YAML::Key << "z_steps_per_mm" << YAML::Value << YamlNumber{prerun->z_counts_per_laser_mm};
    y << YAML::Key << "z_steps_per_mm_stderr" << YAML::Value
      << YamlNumber{prerun->z_counts_per_laser_mm_stderr};
    y << YAML::Key << "x_counts_per_s" << YAML::Value << YamlNumber{prerun->x_counts_per_s};
    y << YAML::Key << "reference_distance_mm" << YAML::Value
      << YamlNumber{prerun->reference_distance_mm};
    // 0 where nothing was taken off (no survey around the reference spot).
    y << YAML::Key << "reference_footprint_bias_mm" << YAML::Value
      << YamlNumber{prerun->reference_footprint_bias_mm.value_or(0.0)};
  }
  y << YAML::EndMap;
  return yaml_document(y);
}

/// Each band's width: the twin's bands are contiguous and evenly spaced (it samples each at its
/// centre), so a band is as wide as the step between centres, and a binned band k steps. The step
/// is taken from the camera's range, not from differences of the centres, which carry float
/// noise (26.086956521739125 for 26.08695652173913). One band alone has no width to give: none.
std::vector<double> contiguous_fwhm_nm(const sim::CameraParams& camera, int out_bands) {
  if (camera.bands < 2 || out_bands < 1) return {};
  const double step =
      (camera.wavelength_max_nm - camera.wavelength_min_nm) / static_cast<double>(camera.bands - 1);
  return std::vector<double>(static_cast<std::size_t>(out_bands),
                             std::abs(step) * std::max(camera.band_binning, 1));
}

#ifndef LF_VERSION
#define LF_VERSION "unknown"
#endif

}  // namespace

RunWriter::RunWriter(const RunFolder& folder, const sim::CameraParams& camera, bool cube,
                     const std::string& description, CubeRunInfo info)
    : folder_(folder) {
  lines_csv_ = open_or_throw(folder.file("lines.csv"));
  std::fputs("line,t_s,x_mm,z_focal_mm,surface_mm,defocus_mm,in_dof,in_dof_line,max_defocus_line_mm,"
             "rms_defocus_line_mm,line_of_sight_offset_px,rms_distortion_px,max_distortion_px,"
             "sharpness,sharpness_in_focus,laser_mm,laser_true_mm,z_stage_mm,paused\n",
             lines_csv_);
  if (cube) {
    pixels_ = camera.pixels;
    bands_ = camera.bands;
    binning_ = std::max(camera.band_binning, 1);
    const int out_bands = sim::binned_band_count(camera.bands, binning_);
    const auto wavelengths = sim::binned_wavelengths_nm(sim::band_wavelengths_nm(camera), binning_);
    binned_.resize(static_cast<std::size_t>(camera.pixels) * static_cast<std::size_t>(out_bands));
    quicklook_ = std::make_unique<sim::Quicklook>(camera.pixels, out_bands, wavelengths,
                                                  camera.dark_offset_dn);
    cube_metadata_.fwhm_nm = contiguous_fwhm_nm(camera, out_bands);
    // The quicklook's bands (nearest 640, 550, 460 nm), so a viewer opens the same picture.
    cube_metadata_.default_bands = quicklook_->rgb_bands();
    // Across: a sample's footprint; along: the mean line spacing, known once the lines are in.
    cube_metadata_.pixel_size_m = std::pair{camera.gsd_mm * 1e-3, camera.gsd_mm * 1e-3};
    auto& f = cube_metadata_.fields;
    if (!info.scene.empty()) f.emplace_back("linefocus scene", info.scene);
    if (!info.controller.empty()) f.emplace_back("linefocus controller", info.controller);
    if (!info.speed.empty()) f.emplace_back("linefocus speed", info.speed);
    f.emplace_back("linefocus seed", std::to_string(info.seed));
    f.emplace_back("linefocus version", LF_VERSION);
    cube_ = std::make_unique<EnviWriter>(folder.file("cube").string(), camera.pixels,
                                         out_bands, wavelengths, description, cube_metadata_);
  }
}

RunWriter::~RunWriter() {
  if (lines_csv_) std::fclose(lines_csv_);
}

void RunWriter::on_line(const sim::LineRecord& r, std::span<const std::uint16_t> bil) {
  metrics_.add(r);
  std::string row = std::to_string(r.line) + "," + seconds(r.t_s) + ",";
  row += n(r.x_mm) + ",";
  row += n(r.z_focal_mm) + ",";
  row += n(r.surface_mm) + ",";
  row += n(r.defocus_mm) + ",";
  row += (r.in_dof ? "1," : "0,");
  row += n(r.in_dof_line) + ",";
  row += n(r.max_defocus_line_mm) + ",";
  row += n(r.rms_defocus_line_mm) + ",";
  row += n(r.line_of_sight_offset_px) + ",";
  row += n(r.rms_distortion_px) + ",";
  row += n(r.max_distortion_px) + ",";
  row += n(r.sharpness) + ",";
  row += n(r.sharpness_in_focus) + ",";
  // An invalid laser reading is an empty field, not a number that looks like a distance.
  row += (std::isnan(r.laser_mm) ? std::string() : n(r.laser_mm)) + ",";
  row += (std::isnan(r.laser_true_mm) ? std::string() : n(r.laser_true_mm)) + ",";
  row += n(r.z_stage_mm) + (r.paused ? ",1\n" : ",0\n");
  // One flush per row: a killed run leaves whole rows only, one per line written (a line takes
  // 10-30 ms of scan; the flush is one system call).
  if (std::fputs(row.c_str(), lines_csv_) < 0 || std::fflush(lines_csv_) != 0) {
    throw std::runtime_error(folder_.file("lines.csv").string() + ": write failed");
  }
  if (cube_ && !bil.empty() && !r.paused) {
    std::span<const std::uint16_t> line = bil;
    if (binning_ > 1) {
      sim::bin_bands(bil, pixels_, bands_, binning_, binned_);
      line = binned_;
    }
    cube_->append_line(line);
    quicklook_->add_line(line);
    if (cube_lines_ == 0) first_cube_x_mm_ = r.x_mm;
    last_cube_x_mm_ = r.x_mm;
    ++cube_lines_;
  }
}

sim::RunMetrics RunWriter::finish(const sim::RunResult& result) {
  std::fclose(lines_csv_);
  lines_csv_ = nullptr;
  std::string refocus = "t_s,x_mm,adjust_mm,speed_setting\n";
  for (const auto& d : result.diagnostics) {
    if (const RefocusEvent* e = d.refocus()) {
      refocus += seconds(e->t_s) + "," + n(e->x_mm) + "," + n(e->adjust_mm) + "," +
                 std::to_string(e->speed_setting) + "\n";
    }
  }
  write_text(folder_.file("refocus.csv"), refocus);
  write_text(folder_.file("prerun.yaml"), prerun_yaml(result.prerun));
  const sim::RunMetrics m = metrics_.result(result.diagnostics, result.max_z_speed_mm_s);
  write_text(folder_.file("metrics.yaml"), metrics_yaml(m));
  if (cube_) {
    if (cube_lines_ >= 2) {
      const double spacing_mm =
          std::abs(last_cube_x_mm_ - first_cube_x_mm_) / static_cast<double>(cube_lines_ - 1);
      if (spacing_mm > 0.0) cube_metadata_.pixel_size_m->second = spacing_mm * 1e-3;
    }
    cube_->set_metadata(cube_metadata_);
    cube_->finish();
    quicklook_->write_png(folder_.file("quicklook.png").string());
  }
  return m;
}

}  // namespace lf::app
