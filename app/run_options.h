#pragma once
// The options a simulated scan and a rig scan share (scene, controller, speed, seed, --set,
// calibration file, run folder, --no-cube), parsed in one place.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "run_config.h"
#include "run_folder.h"

namespace lf::app {

struct RunOptions {
  std::optional<std::string> scene_path;
  std::string controller = "thesis";
  std::string speed = "normal";
  std::optional<std::uint64_t> seed;
  std::vector<std::string> settings;  ///< --set KEY=VALUE, in order
  std::optional<std::string> calibration;
  std::optional<std::string> out_dir;
  bool force = false;  ///< --force: an existing run folder of ours at --out may be replaced
  bool no_cube = false;
};

/// When args[i] is one of the shared options, stores it (and its value, advancing i) and returns
/// true. Throws lf::InputError on a missing or bad value.
bool take_run_option(const std::vector<std::string>& args, std::size_t& i, RunOptions& o);

/// --calibration none: the thesis's values, whatever the default calibration file holds.
inline constexpr const char* kNoCalibration = "none";

/// Seed and --set into cfg, then the calibration file (the run's own or the default) into the
/// controller's beliefs, except for thesis-compat, which is the thesis's code with the thesis's
/// values; then the keys against each other (check_config). Returns the calibration's warnings.
std::vector<std::string> apply_run_options(const RunOptions& o, RunConfig& cfg);

/// The run folder for --out (refused when it exists, unless --force and it is a run folder), or
/// for the default name runs/<default_name>, suffixed _2, _3 ... where a previous run has it.
std::filesystem::path run_folder_path(const RunOptions& o, const std::string& default_name);

}  // namespace lf::app
