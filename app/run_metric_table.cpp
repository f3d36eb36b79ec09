#include "run_metric_table.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "yaml_number.h"

namespace lf::app {
namespace {

using M = sim::RunMetrics;
using enum Better;

const RunMetric kRunMetrics[] = {
    {"in_dof_track", "", kHigher, 0.01, true, &M::in_dof_track},
    {"in_dof_line", "", kHigher, 0.01, true, &M::in_dof_line},
    {"rms_defocus_mm", "mm", kLower, 0.05, true, &M::rms_defocus_mm},
    {"max_defocus_mm", "mm", kLower, 0.3, true, &M::max_defocus_mm},
    {"rms_defocus_line_mm", "mm", kLower, 0.05, true, &M::rms_defocus_line_mm},
    {"max_defocus_line_mm", "mm", kLower, 0.3, true, &M::max_defocus_line_mm},
    {"longest_out_of_focus_mm", "mm", kLower, 1.0, true, &M::longest_out_of_focus_mm},
    {"longest_out_of_focus_start_mm", "mm", kNeither, std::nullopt, false,
     &M::longest_out_of_focus_start_mm},
    {"artifact_lines", "", kLower, 5, true, &M::artifact_lines},
    {"max_jitter_px", "px", kLower, 0.1, true, &M::max_jitter_px},
    {"rms_distortion_px", "px", kLower, 0.1, true, &M::rms_distortion_px},
    {"max_distortion_px", "px", kLower, 0.3, true, &M::max_distortion_px},
    // Not checked by regress: its runs render no image, so there is no sharpness to compare.
    {"sharpness_ratio", "", kHigher, std::nullopt, true, &M::sharpness_ratio},
    {"adjustments", "", kNeither, std::nullopt, true, &M::adjustments},
    {"max_z_speed_mm_s", "mm/s", kNeither, std::nullopt, true, &M::max_z_speed_mm_s},
    {"lines", "", kNeither, std::nullopt, true, &M::lines},
    {"paused_lines", "", kNeither, std::nullopt, true, &M::paused_lines},
    {"pause_time_s", "s", kNeither, std::nullopt, true, &M::pause_time_s},
};

}  // namespace

double RunMetric::value(const sim::RunMetrics& m) const {
  return std::visit([&](auto member) { return static_cast<double>(m.*member); }, field);
}

void RunMetric::emit(YAML::Emitter& out, const sim::RunMetrics& m) const {
  if (const auto* count = std::get_if<std::int64_t M::*>(&field)) {
    out << m.**count;
  } else {
    out << YamlNumber{m.*std::get<double M::*>(field)};
  }
}

std::span<const RunMetric> run_metrics() { return kRunMetrics; }

std::span<const RunMetric> tabulated_run_metrics() {
  static const std::vector<RunMetric> tabulated = [] {
    std::vector<RunMetric> out;
    std::copy_if(std::begin(kRunMetrics), std::end(kRunMetrics), std::back_inserter(out),
                 [](const RunMetric& r) { return r.tabulated; });
    return out;
  }();
  return tabulated;
}

std::size_t tabulated_index(RunMetricField field) {
  const auto metrics = tabulated_run_metrics();
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    if (metrics[i].field == field) return i;
  }
  throw std::logic_error("a metric that the tables do not have was asked for");
}

const RunMetric* find_tabulated_run_metric(std::string_view name) {
  for (const RunMetric& r : tabulated_run_metrics()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::string metrics_yaml(const sim::RunMetrics& m) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const RunMetric& r : run_metrics()) {
    out << YAML::Key << std::string(r.name) << YAML::Value;
    r.emit(out, m);
  }
  out << YAML::EndMap;
  return yaml_document(out);
}

}  // namespace lf::app
