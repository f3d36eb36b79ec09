#pragma once
// Reads the transcribed thesis focus-test logs (data/thesis-logs, format in its README.md):
// <run>_calibration.csv, <run>_refocus.csv, and where present summary.csv (the printed steps/mm)
// and audit_refocus.csv (which rows the velocity law can test).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::app {

struct ThesisCalibrationRow {
  int index = 0;
  double displacement_mm = 0.0;  ///< as printed (6 significant digits)
  std::int64_t zstage_steps = 0;
  int raw_count = 0;  ///< the sensor count behind the printed distance
  std::string flag;
};

struct ThesisRefocusRow {
  int index = 0;
  std::optional<double> x_mm;  ///< empty: unknown (unrecoverable rows only)
  std::optional<double> adjust_mm;
  std::optional<std::int64_t> velocity;  ///< printed V
  std::string flag;
  bool testable = false;  ///< A and V both from the OCR (audit_refocus.csv), or a clean row
};

struct ThesisRunLog {
  std::string name;    ///< e.g. arm_normal
  std::string object;  ///< arm
  std::string speed;   ///< normal | high
  std::vector<ThesisCalibrationRow> calibration;
  std::vector<ThesisRefocusRow> refocus;
  std::optional<int> printed_z_steps_per_mm;  ///< from summary.csv (the log's own print)
  std::string testable_from;                  ///< where `testable` came from
};

/// `prefix` is <dir>/<run>, e.g. data/thesis-logs/arm_normal. Throws lf::InputError naming the
/// file and line of anything malformed.
ThesisRunLog read_thesis_run(const std::filesystem::path& prefix);

/// True when <prefix>_calibration.csv exists.
bool is_thesis_run(const std::filesystem::path& prefix);

/// The runs in a directory (every <run>_calibration.csv), sorted by name.
std::vector<std::string> thesis_runs_in(const std::filesystem::path& dir);

}  // namespace lf::app
