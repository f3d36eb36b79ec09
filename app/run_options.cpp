#include "run_options.h"

#include <optional>
#include <string>
#include <string_view>

#include "calibration_file.h"
#include "lf/core/focus_policy.h"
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

namespace {

// The run's policy: --controller's, or the last one --set names.
FocusPolicy run_policy(const RunOptions& o, FocusPolicy from_controller) {
  FocusPolicy policy = from_controller;
  for (const auto& s : o.settings) {
    if (s.size() > kPolicyKey.size() && s.starts_with(kPolicyKey) && s[kPolicyKey.size()] == '=') {
      policy = parse_focus_policy(s.substr(kPolicyKey.size() + 1));
    }
  }
  return policy;
}

}  // namespace

std::vector<std::string> apply_run_options(const RunOptions& o, RunConfig& cfg) {
  if (o.seed) cfg.sim.seed = *o.seed;
  std::vector<std::string> warnings;
  // The calibration file lies under --set: its values replace the thesis's beliefs, and --set,
  // applied once after it, wins over both. "--calibration none" asks for the thesis's values
  // whatever the default file holds; a file named on the command line exists (add_calibration),
  // only the default file may be missing. thesis-compat believes the thesis's values.
  std::optional<CalibrationFile> file;
  const std::string path = o.calibration ? *o.calibration : default_calibration_path();
  if (o.calibration && *o.calibration == kNoCalibration) {
    cfg.calibration_file = kNoCalibration;
    cfg.calibration_status = "none: the thesis's values";
  } else if (run_policy(o, cfg.controller.policy) != FocusPolicy::kThesisCompat) {
    file = read_run_calibration(cfg, path, warnings);
  }
  for (const auto& s : o.settings) apply_setting(cfg, s, "--set");
  // Checked against the rig the run describes, --set rig.* included.
  if (file) check_run_calibration(cfg, *file, path, warnings);
  check_config(cfg);
  return warnings;
}

std::filesystem::path run_folder_path(const RunOptions& o, const std::string& default_name) {
  if (o.out_dir) return *o.out_dir;
  return first_free_name(std::filesystem::path("runs") / default_name);
}

}  // namespace lf::app
