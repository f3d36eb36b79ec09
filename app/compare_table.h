#pragma once
// The table `linefocus compare` prints and writes: one row per scene, speed and controller, every
// metric as the mean and spread over the seeds, and each controller's in-DOF fraction relative to
// the oracle's (the physical limit, 100 %).
#include <optional>
#include <string>
#include <vector>

#include "compare_run.h"
#include "lf/sim/run_metrics.h"
#include "run_metric_table.h"

namespace lf::app {

struct MeanSpread {
  double mean = 0.0;
  double sd = 0.0;  ///< sample standard deviation over the seeds; 0 for a single run
};

struct CompareRow {
  std::string scene, speed, controller;
  int runs = 0;                    ///< finished runs the statistics are over
  int failed = 0;                  ///< runs that did not finish (left out)
  std::vector<MeanSpread> values;  ///< by tabulated_run_metrics()
  /// Mean in_dof_track over the oracle's for the same scene and speed.
  std::optional<double> in_dof_vs_oracle;
};

/// Rows ordered by scene, speed, then controller as listed; results may come in any order.
std::vector<CompareRow> summarise(const std::vector<CompareResult>& results,
                                  const std::vector<std::string>& scene_names,
                                  const std::vector<std::string>& speeds,
                                  const std::vector<std::string>& controllers);

/// CSV with a header: scene,speed,controller,runs,failed, then <metric>_mean,<metric>_sd for each
/// metric, then in_dof_track_vs_oracle (empty without an oracle row). Numbers round-trip.
std::string compare_csv(const std::vector<CompareRow>& rows);
/// A Markdown report: a short main table, then every metric as mean +- spread.
std::string compare_markdown(const std::vector<CompareRow>& rows, const std::string& title);
/// The main table as fixed-width text for the terminal.
std::string compare_console(const std::vector<CompareRow>& rows);
/// One line for every row whose in-DOF fraction is above the oracle's, saying why that can be.
std::vector<std::string> above_oracle_notes(const std::vector<CompareRow>& rows);

}  // namespace lf::app
