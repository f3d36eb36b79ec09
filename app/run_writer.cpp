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

/// prerun.yaml: the pre-run's figures, an empty map when it never finished.
std::string prerun_yaml(const std::optional<PreRunSummary>& prerun) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  if (prerun) {
    y << YAML::Key << "z_steps_per_mm" << YAML::Value << YamlNumber{prerun->z_steps_per_mm};
    y << YAML::Key << "z_steps_per_mm_stderr" << YAML::Value
      << YamlNumber{prerun->z_steps_per_mm_stderr};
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

}  // namespace

RunWriter::RunWriter(const RunFolder& folder, const sim::CameraParams& camera, bool cube,
                     const std::string& description)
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
    cube_ = std::make_unique<EnviWriter>(folder.file("cube").string(), camera.pixels,
                                         out_bands, wavelengths, description);
    quicklook_ = std::make_unique<sim::Quicklook>(camera.pixels, out_bands, wavelengths);
  }
}

RunWriter::~RunWriter() {
  if (lines_csv_) std::fclose(lines_csv_);
}

void RunWriter::on_line(const sim::LineRecord& r, std::span<const std::uint16_t> bil) {
  metrics_.add(r);
  std::string row = std::to_string(r.line) + "," + n(r.t_s) + ",";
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
  }
}

sim::RunMetrics RunWriter::finish(const sim::RunResult& result) {
  std::fclose(lines_csv_);
  lines_csv_ = nullptr;
  std::string refocus = "t_s,x_mm,adjust_mm,speed_setting\n";
  for (const auto& d : result.diagnostics) {
    if (const RefocusEvent* e = d.refocus()) {
      refocus += n(e->t_s) + "," + n(e->x_mm) + "," + n(e->adjust_mm) + "," +
                 std::to_string(e->speed_setting) + "\n";
    }
  }
  write_text(folder_.file("refocus.csv"), refocus);
  write_text(folder_.file("prerun.yaml"), prerun_yaml(result.prerun));
  const sim::RunMetrics m = metrics_.result(result.diagnostics, result.max_z_speed_mm_s);
  write_text(folder_.file("metrics.yaml"), metrics_yaml(m));
  if (cube_) {
    cube_->finish();
    quicklook_->write_png(folder_.file("quicklook.png").string());
  }
  return m;
}

}  // namespace lf::app
