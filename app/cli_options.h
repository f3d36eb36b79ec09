#pragma once
// The options several commands take, each defined once: its name, the name of its value in the
// help, how its value is read (cli_args.h) and checked. What it does is said by the caller where
// it differs between commands. A repeated single-valued option keeps its last value.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lf::app {

/// An option taking one value, which take reads (throwing lf::InputError on a bad one).
CLI::Option* add_value(CLI::App& app, const std::string& name,
                       std::function<void(const std::string&)> take, const std::string& value_name,
                       const std::string& description);
/// A text option: the value as given. Its default shown as the target's value, when not empty.
CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& target,
                      const std::string& value_name, const std::string& description);
CLI::Option* add_text(CLI::App& app, const std::string& name, std::optional<std::string>& target,
                      const std::string& value_name, const std::string& description);
/// A whole number in lo..hi (hi INT_MAX: no upper limit); its default shown as the target's value.
CLI::Option* add_whole(CLI::App& app, const std::string& name, int& target, int lo, int hi,
                       const std::string& value_name, const std::string& description);
/// A flag: true when given.
CLI::Option* add_flag(CLI::App& app, const std::string& name, bool& target,
                      const std::string& description);

/// A scene file argument (named SCENE.yaml in the help), that must exist.
CLI::Option* add_scene(CLI::App& app, std::optional<std::string>& target,
                       const std::string& description);
/// One or more scene files, each of which must exist.
CLI::Option* add_scenes(CLI::App& app, std::vector<std::string>& target,
                        const std::string& description);

/// --seed N (default 1): the twin's random seed; what it drives says description.
CLI::Option* add_seed(CLI::App& app, std::optional<std::uint64_t>& target,
                      const std::string& description);
/// --set KEY=VALUE, repeatable, in the order given.
CLI::Option* add_settings(CLI::App& app, std::vector<std::string>& target,
                          const std::string& description);
/// --controller NAME; checked by the command, which knows the ones it runs.
CLI::Option* add_controller(CLI::App& app, std::string& target, const std::string& description);

/// --calibration none: the thesis's values, whatever the default calibration file holds.
inline constexpr const char* kNoCalibration = "none";

/// What a --calibration FILE is for.
enum class CalibrationUse {
  kRead,        ///< believed: FILE must exist
  kReadOrNone,  ///< believed: FILE must exist, or be 'none' (kNoCalibration: the thesis's values)
  kUpdate,      ///< written: created when missing
};
CLI::Option* add_calibration(CLI::App& app, std::optional<std::string>& target, CalibrationUse use,
                             const std::string& description);

/// --out DIR or FILE.
CLI::Option* add_out(CLI::App& app, std::optional<std::string>& target,
                     const std::string& value_name, const std::string& description);
/// --jobs N, N >= 1 and at most max; 0 (not given): the command's default, which description says.
CLI::Option* add_jobs(CLI::App& app, int& target, int max, const std::string& description);
/// --seeds N: seeds 1..N, N from 1 to max.
CLI::Option* add_seeds(CLI::App& app, int& target, int max, const std::string& description);
/// --speeds LIST: comma-separated speed names (normal, high), each once.
CLI::Option* add_speeds(CLI::App& app, std::vector<std::string>& target,
                        const std::string& description);
/// --plots: after the run, draws `what` with scripts/<script>.
CLI::Option* add_plots(CLI::App& app, bool& target, const std::string& what,
                       const std::string& script);

/// The speeds a simulated scan runs at: normal, high.
const std::vector<std::string>& scan_speeds();

}  // namespace lf::app
