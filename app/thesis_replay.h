#pragma once
// Replays a transcribed thesis focus-test log through the estimators: the pre-run rows through
// the thesis-compat Z steps/mm calibration list (and the corrected least squares), the refocus
// rows through the thesis-compat velocity law (and the corrected `thesis` speed choice).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lf/core/steps_per_mm.h"
#include "lf/core/thesis_log_replay.h"
#include "lf/core/velocity_law.h"
#include "lf/core/velocity_law_fit.h"
#include "thesis_log_files.h"

namespace lf::app {

/// What the thesis program held during the logged runs (docs/thesis-method.md and
/// data/thesis-logs/README.md).
struct ThesisReplayParams {
  VelocityLaw law;                     ///< the law in force (CalibrationBelief's defaults)
  ThesisCompatArithmetic arithmetic;   ///< FOCUS_REFOCUS_DIST, FOCUS_XSTEPS_PER_MM
  std::int64_t blind_area_counts = 0;  ///< int(laser offset) * int(X steps/mm) = 8203
  double tick_period_s = 0.1;
  int ticks_normal = 0;  ///< pre-run ticks at each speed, from Table 6's printed X speeds
  int ticks_high = 0;
  std::int64_t speed_setting_min = 50;
  std::int64_t speed_setting_max = 1000;
  VelocityLaw prior;  ///< the thesis text's velocity calibration: sets the scale in --fit
};

/// The defaults, derived from ControllerConfig{} and the thesis's printed pre-run speeds.
ThesisReplayParams default_thesis_replay_params();

struct ThesisRowReplay {
  ThesisRefocusRow row;
  std::optional<std::int64_t> steps;      ///< round(|A| * Z in use)
  std::optional<std::int64_t> predicted;  ///< the printed V the law gives
  bool reproduced = false;
  std::optional<std::int64_t> thesis_setting;  ///< what the `thesis` policy would command
  std::string why;                             ///< for a row not reproduced or not testable
};

struct ThesisRunReplay {
  std::string name;
  std::string speed;
  std::optional<int> printed_z;
  int own_z = -1;  ///< the run's own rows through a fresh ThesisCompatCalibrationList
  std::size_t own_stored = 0;
  std::size_t calibration_rows = 0;
  struct CarriedOver {
    std::string from;  ///< the normal-speed run whose list was not cleared
    int z = -1;
    std::size_t stored = 0;  ///< of this run's rows
    double last_stored_mm = 0.0;
  };
  std::optional<CarriedOver> carried;
  std::optional<int> whole_step_z;  ///< the Z that makes every printed A whole steps
  int z_in_use = 0;                 ///< for the step counts: printed, else whole-step
  std::string z_explanation;
  std::optional<LinearFit> least_squares;
  int ticks = 0;
  double x_counts_per_s = 0.0;
  std::vector<ThesisRowReplay> rows;
  int testable = 0;
  int reproduced_testable = 0;
  std::optional<SpeedInterval> implied_x_counts_per_s;
  std::optional<RefocusSpacing> spacing;
  double thesis_speed_ratio = 0.0;  ///< median of thesis setting / logged commanded setting
  int thesis_at_max = 0;
  std::optional<LawFit> fit;  ///< --fit only
  int fit_reproduced = 0;
};

/// `normal_run` (the same object's normal-speed run, for a high-speed run) may be null.
ThesisRunReplay replay_thesis_run(const ThesisRunLog& log, const ThesisRunLog* normal_run,
                                  const ThesisReplayParams& params, bool fit);

/// --fit over several runs: every testable row at its run's fitted X speed.
struct JointFit {
  LawRegion region;
  int rows = 0;
  int reproduced_by_centre = 0;
  int reproduced_by_params_law = 0;  ///< by ThesisReplayParams::law
};
JointFit joint_fit(const std::vector<ThesisRunReplay>& runs, const ThesisReplayParams& params);

}  // namespace lf::app
