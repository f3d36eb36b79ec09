// What keeps the scan controller's commands safe whatever its inputs: readings that are no
// distance become dropouts before any policy sees them, no Z move leaves the travel, and a closed
// X limit switch ends the run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "lf/core/laser_plausibility.h"
#include "lf/core/scan_controller.h"

namespace lf {

std::optional<std::string> ScanController::x_limit_reached() const {
  if (!x_state_->limit_low && !x_state_->limit_high) return std::nullopt;
  // The rig's stage worker raises an alarm on a closed limit switch and the run stops; the twin
  // closes its switches at the same travel ends, and without this a scan longer than the travel
  // would stand at the switch until the simulation's time limit.
  char text[200];
  std::snprintf(text, sizeof text,
                "X reached its limit switch at the %s-count end of its travel, %.1f mm from where "
                "the run started: the scan is longer than the X travel from there",
                x_state_->limit_low ? "low" : "high",
                std::abs(static_cast<double>(x_state_->position_counts -
                                             prerun_->result().x_initial_counts)) /
                    config_.calibration.x_counts_per_mm);
  return std::string(text);
}

std::optional<std::pair<std::int64_t, std::int64_t>> ScanController::z_command_range() const {
  return std::pair{z_travel_.low_counts(), z_travel_.high_counts()};
}

DisplacementSample ScanController::screened(const DisplacementSample& in, Output& out) {
  if (!in.valid() || plausible_distance(in.distance_mm)) return in;
  // A copy: the Session logs the input as it arrived, so a replay screens it the same way.
  DisplacementSample s = in;
  s.status = DistanceStatus::kError;
  s.distance_mm = 0.0;
  if (++rejected_laser_readings_ > 1) return s;
  // Only a finite reading goes into the values: the log writes infinity and NaN alike as null.
  char text[300];
  std::vector<std::pair<std::string, double>> values;
  if (std::isfinite(in.distance_mm)) {
    values.emplace_back("distance_mm", in.distance_mm);
    std::snprintf(text, sizeof text,
                  "a laser reading of %g mm marked valid is no distance the sensor gives (more "
                  "than %.0f mm from it): taken as a dropout, as are any more (counted at the end)",
                  in.distance_mm, kPlausibleDistanceMm);
  } else {
    std::snprintf(text, sizeof text,
                  "a laser reading marked valid is not a finite number: taken as a dropout, as "
                  "are any more (counted at the end)");
  }
  out.diagnostics.push_back(make_warning(in.t_arrival, std::move(values), text));
  return s;
}

void ScanController::count_rejected_readings(Output& out) const {
  if (rejected_laser_readings_ == 0) return;
  out.diagnostics.push_back(
      {"laser_rejected",
       {{"readings", static_cast<double>(rejected_laser_readings_)}},
       std::to_string(rejected_laser_readings_) +
           " laser readings marked valid were no distance and were taken as dropouts",
       {}});
}

void ScanController::guard_z_moves(Time t, Output& out) {
  clamp_z_moves(out, z_travel_, t);
  if (warned_z_clamped_) return;
  const auto first = std::find_if(out.diagnostics.begin(), out.diagnostics.end(),
                                  [](const Diagnostic& d) { return d.z_clamp() != nullptr; });
  if (first == out.diagnostics.end()) return;
  warned_z_clamped_ = true;
  // Once: the operator learns that focus is limited by the travel; the log has every clamp.
  std::string text = first->text + "; every Z target clamped to the travel is logged as z_clamped";
  out.diagnostics.push_back(make_warning(t, {}, std::move(text)));
}

}  // namespace lf
