#pragma once
// The options a simulated scan and a rig scan share (scene, controller, speed, seed, --set,
// calibration file, run folder, --force, --no-cube), defined in one place.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli_options.h"
#include "run_config.h"
#include "run_folder.h"

namespace lf::app {

struct RunOptions {
  std::optional<std::string> scene_path;
  std::string controller = "thesis";
  std::string speed = "normal";
  std::optional<std::uint64_t> seed;
  std::vector<std::string> settings;       ///< --set KEY=VALUE, in order
  std::optional<std::string> calibration;  ///< an existing file, or kNoCalibration
  std::optional<std::string> out_dir;
  bool force = false;  ///< --force: an existing run folder of ours at --out may be replaced
  bool no_cube = false;
};

/// What each of them does, in the command's words.
struct RunOptionsHelp {
  std::string scene, controller, seed, calibration, out, force, no_cube;
  std::string speed =
      "normal (X setting 150, 2.1 mm/s, 30 ms lines) | high (450, 6.2 mm/s, 10 ms lines)";
  std::string settings =
      "override any config key, e.g. --set controller.refocus_period_mm=2; repeatable; "
      "'linefocus scan --help-keys' lists every key with its range";
};

/// Adds them to app, storing into o (which must outlive the parse).
void add_run_options(CLI::App& app, RunOptions& o, const RunOptionsHelp& help);

/// Seed and --set into cfg, then the calibration file (the run's own or the default) into the
/// controller's beliefs, except for thesis-compat, which is the thesis's code with the thesis's
/// values; then the keys against each other (check_config). Returns the calibration's warnings.
std::vector<std::string> apply_run_options(const RunOptions& o, RunConfig& cfg);

/// The run folder for --out (refused when it exists, unless --force and it is a run folder), or
/// for the default name runs/<default_name>, suffixed _2, _3 ... where a previous run has it.
std::filesystem::path run_folder_path(const RunOptions& o, const std::string& default_name);

}  // namespace lf::app
