#pragma once
// The calibration file: what `linefocus calibrate` measured, read by `linefocus scan`. YAML, one
// entry per calibrated quantity, each with its value, uncertainty (1 sigma), method, date (UTC)
// and the identity of the rig it was measured on, so a partial recalibration keeps the others and
// a scan can tell a stale entry. Format:
//
//   x_counts_per_mm: {value: 631.8, uncertainty: 0.06, method: "...", date: "2026-12-12T23:30:00Z",
//                     rig: "sim twin 1a2b..."}
//   laser_offset_mm: {...}    laser_delay_s: {...}    laser_tilt_deg: {...}
//   z_counts_per_mm: {...}
//   z_velocity: {method: ..., date: ..., rig: ..., microstep_max_setting: 600,
//                speed_counts_per_s: {100: {value: 1088.5, uncertainty: 0.04}, ..., 1000: {...}},
//                accel_counts_per_s2: {value, uncertainty}, decel_counts_per_s2: {...},
//                latency_s: {...}, pause_s: {...}}
#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "lf/core/controller_config.h"
#include "lf/core/tagged_reading.h"

namespace lf::app {

struct CalibrationProvenance {
  std::string method;
  std::string date;  ///< ISO 8601 UTC, "YYYY-MM-DDTHH:MM:SSZ"
  std::string rig;   ///< identity of the rig measured
};

struct CalibrationEntry {
  Estimate estimate;
  CalibrationProvenance provenance;
};

struct ZVelocityEntry {
  std::array<Estimate, 10> speed_counts_per_s{};  ///< at kZSpeedSettings
  std::int64_t microstep_max_setting = 600;
  Estimate accel_counts_per_s2, decel_counts_per_s2, latency_s, pause_s;
  CalibrationProvenance provenance;
};

struct CalibrationFile {
  std::optional<CalibrationEntry> x_counts_per_mm, laser_offset_mm, laser_delay_s, laser_tilt_deg,
      z_counts_per_mm;
  std::optional<ZVelocityEntry> z_velocity;
  bool empty() const {
    return !x_counts_per_mm && !laser_offset_mm && !laser_delay_s && !laser_tilt_deg &&
           !z_counts_per_mm && !z_velocity;
  }
};

/// $XDG_CONFIG_HOME/linefocus/calibration.yaml, else $HOME/.config/linefocus/calibration.yaml.
std::string default_calibration_path();

/// Throws lf::InputError "<file>:<line>: <key>: <problem>" on a malformed file: an unknown or
/// duplicate key, a quoted or non-finite number, a second YAML document, a value outside the
/// range of its calibration.* config key (the table --set uses) or values that contradict each
/// other as check_config would find them. An absent file is the caller's business (check first).
CalibrationFile read_calibration_file(const std::string& path);

/// What is wrong with the values of `file` by the same rules (the ranges of the calibration.*
/// keys, uncertainties finite and >= 0, the keys against each other); nullopt when it may be
/// saved.
std::optional<std::string> calibration_problem(const CalibrationFile& file);
/// Writes atomically (a temporary file renamed over the old one), creating the directory.
void write_calibration_file(const std::string& path, const CalibrationFile& file);

/// The file's values, as the controller's beliefs (entries absent keep belief's values).
void apply_calibration(const CalibrationFile& file, CalibrationBelief& belief);

/// One line per entry measured on another rig or longer ago than max_age_days.
std::vector<std::string> stale_entries(const CalibrationFile& file, const std::string& rig,
                                       std::chrono::system_clock::time_point now,
                                       int max_age_days = 90);

/// "YYYY-MM-DDTHH:MM:SSZ" for t.
std::string utc_date(std::chrono::system_clock::time_point t);

}  // namespace lf::app
