#include "run_options.h"

#include <filesystem>

#include "calibration_file.h"
#include "cli_args.h"
#include "run_calibration.h"

namespace lf::app {

bool take_run_option(const std::vector<std::string>& args, std::size_t& i, RunOptions& o) {
  const std::string& a = args[i];
  if (a == "--controller") {
    o.controller = need_value(args, i);
  } else if (a == "--speed") {
    o.speed = need_value(args, i);
  } else if (a == "--seed") {
    o.seed = parse_seed(need_value(args, i));
  } else if (a == "--set") {
    o.settings.push_back(need_value(args, i));
  } else if (a == "--calibration") {
    o.calibration = need_value(args, i);
  } else if (a == "--out") {
    o.out_dir = need_value(args, i);
  } else if (a == "--force") {
    o.force = true;
  } else if (a == "--no-cube") {
    o.no_cube = true;
  } else {
    return false;
  }
  return true;
}

std::vector<std::string> apply_run_options(const RunOptions& o, RunConfig& cfg) {
  if (o.seed) cfg.sim.seed = *o.seed;
  for (const auto& s : o.settings) apply_setting(cfg, s, "--set");
  std::vector<std::string> warnings;
  // "--calibration none" asks for the thesis's values whatever the default file holds. A file
  // named on the command line that is not there is a typo, not that wish: refused, as compare
  // refuses it. Only the default file may be missing.
  const bool none = o.calibration && *o.calibration == kNoCalibration;
  if (o.calibration && !none && !std::filesystem::exists(*o.calibration)) {
    throw InputError("--calibration " + *o.calibration +
                     ": no such file (--calibration none runs on the thesis's values)");
  }
  if (none) {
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
