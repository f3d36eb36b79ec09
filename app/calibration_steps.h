#pragma once
// The four calibrations as `linefocus calibrate` (the twin) and `linefocus rig calibrate` (the
// rig) both run them: each procedure configured from what is already calibrated, run by the
// mode's runner, its result stored in the calibration file and printed with its uncertainty, and
// on the twin with the true value beside it.
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "calibration_file.h"
#include "calibration_procedure_log.h"
#include "lf/core/input_error.h"
#include "lf/sim/calibration_truth.h"
#include "run_config.h"

namespace lf::app {

// The block x-steps sweeps: the laser's 2.1 mm spot blurs the ends of a shorter one into one
// climb; a longer one, with the 15 mm back-off and margin either side, leaves the X stage's
// 490 mm travel.
inline constexpr double kMinBlockLengthMm = 5.0;
inline constexpr double kMaxBlockLengthMm = 400.0;

struct CalibrationContext {
  RunConfig cfg;    ///< the beliefs the procedures plan with, and on the twin its truth
  std::string rig;  ///< the rig's identity, recorded with every result
  std::optional<sim::CalibrationTruth> truth;  ///< the twin's; none on the rig
  CalibrationFile file;                        ///< the file being updated
  double length_mm = 50.0;                     ///< x-steps: the block's measured length
  /// Runs one procedure to its end; throws std::runtime_error with its reason when it fails.
  std::function<void(const ProcedureConfig&, Controller&, const std::string& label)> run;

  CalibrationProvenance provenance(const std::string& method) const {
    return {method, utc_date(std::chrono::system_clock::now()), rig};
  }
  double x_counts_per_mm() const {
    return file.x_counts_per_mm ? file.x_counts_per_mm->estimate.value
                                : cfg.controller.calibration.x_counts_per_mm;
  }
  double x_counts_per_mm_uncertainty() const {
    return file.x_counts_per_mm ? file.x_counts_per_mm->estimate.uncertainty : 0.0;
  }
  double laser_delay_s() const {
    return file.laser_delay_s ? file.laser_delay_s->estimate.value : 0.0;
  }
};

/// The scene each calibration runs on by default on the twin (and the emulated rig).
std::string default_calibration_scene(const std::string& what);

/// Throws lf::InputError unless what is x-steps, laser-offset, tilt, z-velocity or all.
void check_calibration_name(const std::string& what);

/// Runs what (one of them, or all four in order) through s.run, updating s.file.
void run_calibrations(const std::string& what, CalibrationContext& s);

/// Writes file to path (unless no_save), once it reads back as a scan would read it; prints what
/// it did. The exit code: 0, or 1 with the problem on stderr (the file left as it was).
int save_calibrations(const CalibrationFile& file, const std::string& path, bool no_save);

}  // namespace lf::app
