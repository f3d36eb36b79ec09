#include "run_options.h"

#include "calibration_file.h"
#include "run_calibration.h"

namespace lf::app {

void add_run_options(CLI::App& app, RunOptions& o, const RunOptionsHelp& help) {
  add_scene(app, o.scene_path, help.scene);
  add_controller(app, o.controller, help.controller);
  add_text(app, "--speed", o.speed, "SPEED", help.speed);
  add_seed(app, o.seed, help.seed);
  add_settings(app, o.settings, help.settings);
  add_calibration(app, o.calibration, CalibrationUse::kReadOrNone, help.calibration);
  add_out(app, o.out_dir, "DIR", help.out);
  add_flag(app, "--force", o.force, help.force);
  add_flag(app, "--no-cube", o.no_cube, help.no_cube);
}

std::vector<std::string> apply_run_options(const RunOptions& o, RunConfig& cfg) {
  if (o.seed) cfg.sim.seed = *o.seed;
  for (const auto& s : o.settings) apply_setting(cfg, s, "--set");
  std::vector<std::string> warnings;
  // "--calibration none" asks for the thesis's values whatever the default file holds; a file
  // named on the command line exists (add_calibration). Only the default file may be missing.
  if (o.calibration && *o.calibration == kNoCalibration) {
    cfg.calibration_file = kNoCalibration;
    cfg.calibration_status = "none: the thesis's values";
  } else if (cfg.controller.policy != FocusPolicy::kThesisCompat) {
    warnings = load_run_calibration(
        cfg, o.calibration ? *o.calibration : default_calibration_path(), o.settings);
  }
  check_config(cfg);
  return warnings;
}

std::filesystem::path run_folder_path(const RunOptions& o, const std::string& default_name) {
  if (o.out_dir) return *o.out_dir;
  return first_free_name(std::filesystem::path("runs") / default_name);
}

}  // namespace lf::app
