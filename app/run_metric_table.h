#pragma once
// Every figure of sim::RunMetrics once: its metrics.yaml key, unit, which way is better, how much
// worse `linefocus regress` lets it get, and where the struct holds it. metrics.yaml, compare's
// tables, sweep.csv, the regression baseline and the regression check are written from here.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "lf/sim/run_metrics.h"

namespace lf::app {

/// Which way a metric improves. kNeither: counts such as adjustments, speeds, lines, where a
/// change is not by itself better or worse.
enum class Better : std::int8_t { kLower = -1, kNeither = 0, kHigher = 1 };

/// Where RunMetrics holds a metric: a real figure or a count.
using RunMetricField = std::variant<double sim::RunMetrics::*, std::int64_t sim::RunMetrics::*>;

struct RunMetric {
  std::string_view name;  ///< metrics.yaml key; <name>_mean and <name>_sd in compare and sweep
  std::string_view unit;  ///< "" for a fraction or a count
  Better better = Better::kNeither;
  /// How much worse than the baseline, absolute and in unit, `regress` accepts; nullopt: the
  /// regression check leaves it out (counts, speeds). Runs are deterministic, so these only
  /// absorb deliberate small model changes.
  std::optional<double> regress_tolerance;
  /// false for a position (where the longest stretch out of focus starts): metrics.yaml has it,
  /// the tables of means over seeds and points do not.
  bool tabulated = true;
  RunMetricField field;

  double value(const sim::RunMetrics& m) const;
  /// Its value in m as metrics.yaml writes it: a count in digits, a real figure as YamlNumber.
  void emit(YAML::Emitter& out, const sim::RunMetrics& m) const;
  /// +1 higher is better, -1 lower is better, 0 neither.
  int improvement_sign() const { return static_cast<int>(better); }
};

/// Every metric, in metrics.yaml order.
std::span<const RunMetric> run_metrics();
/// The tabulated ones, in the same order: the columns of compare.csv, compare.md and sweep.csv
/// and the metrics of the regression baseline.
std::span<const RunMetric> tabulated_run_metrics();
/// The position of field in tabulated_run_metrics() (a defect if it is not there: throws
/// std::logic_error).
std::size_t tabulated_index(RunMetricField field);
/// The tabulated metric called name, or null.
const RunMetric* find_tabulated_run_metric(std::string_view name);

/// metrics.yaml: one "name: value" line per metric.
std::string metrics_yaml(const sim::RunMetrics& m);

}  // namespace lf::app
