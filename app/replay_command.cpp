#include "replay_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "run_replay.h"
#include "scene_rebuild.h"
#include "thesis_log_files.h"
#include "thesis_replay.h"
#include "thesis_replay_output.h"

namespace lf::app {
namespace {

namespace fs = std::filesystem;

struct ReplayOptions {
  std::optional<std::string> path;
  std::vector<std::string> settings;
  std::optional<std::string> out;
  bool fit = false;
  bool to_scene = false;
};

int replay_thesis(const fs::path& path, const ReplayOptions& o) {
  // A directory of logs replays every run in it; <dir>/<run> replays one.
  std::vector<fs::path> prefixes;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const auto& run : thesis_runs_in(path)) prefixes.push_back(path / run);
  } else {
    prefixes.push_back(path);
  }
  const ThesisReplayParams params = default_thesis_replay_params();
  std::vector<ThesisRunReplay> runs;
  for (const auto& prefix : prefixes) {
    const ThesisRunLog log = read_thesis_run(prefix);
    // A high-speed run followed its normal-speed run in the same session (README rule 2).
    std::optional<ThesisRunLog> normal;
    const fs::path normal_prefix = prefix.parent_path() / (log.object + "_normal");
    if (log.speed == "high" && is_thesis_run(normal_prefix))
      normal = read_thesis_run(normal_prefix);
    runs.push_back(replay_thesis_run(log, normal ? &*normal : nullptr, params, o.fit));
  }
  std::optional<JointFit> joint;
  if (o.fit) joint = joint_fit(runs, params);
  print_thesis_replay(std::cout, path.string(), runs, params, joint);
  const fs::path yaml = o.out ? fs::path(*o.out) : fs::path("replay.yaml");
  write_file_atomically(yaml, thesis_replay_yaml(path.string(), runs, params, joint));
  std::cout << "\nwrote " << yaml.string() << "\n";
  return 0;
}

HelpText replay_help() {
  HelpText h;
  h.examples = {"linefocus replay runs/lego-thesis-normal-1   # N/N outputs identical",
                "linefocus replay data/thesis-logs --fit      # the thesis's six logged runs"};
  h.usage = {"linefocus replay RUN_DIR [--set KEY=VALUE]... [-o REPORT.yaml]",
             "linefocus replay THESIS_LOG [--fit] [-o REPORT.yaml]",
             "linefocus replay --to-scene RUN_DIR -o SCENE.yaml"};
  h.synopsis = "replay PATH";
  h.about =
      R"(
Replay is OPEN LOOP: the recorded inputs (stage positions, laser readings, ticks) are fed in the
recorded order whatever the replayed controller commands; nothing is simulated. It needs only the
run's events.jsonl and config.yaml, not its scene.

RUN_DIR (a run folder written by 'linefocus scan', 'linefocus rig scan', or a calibration
procedure's log from 'linefocus calibrate'): dispatches every recorded input through a fresh
controller (or procedure) built from config.yaml and compares each output (commands, wake-up,
state, diagnostics) with the recorded one. Prints 'N/N outputs identical' and exits 0, or the first
divergence (input index, time, expected and replayed output) and exits 1. A truncated final
record (a run cut short) is reported and the rest is replayed. With --set: what-if (see below).

THESIS_LOG (data/thesis-logs/<run>, or the directory for all six runs): the transcribed thesis
focus-test logs. The pre-run rows go through the thesis-compat Z steps/mm estimator (distances
from the raw sensor counts) and the least squares; the refocus rows through the thesis-compat
velocity law (a = -22.1491, b = 0.112218, tick-quantised X speed) and the corrected 'thesis'
speed choice. Prints a table and writes REPORT.yaml (default ./replay.yaml).

--to-scene RUN_DIR -o SCENE.yaml: rebuilds the surface profile along the laser track from the
run's laser readings and stage positions into a scene (a 'profile' height generator, x from the
camera line's start, heights above the lowest point seen) that 'linefocus scan' can scan again.
)";
  h.footer =
      "exit codes: 0 success, 1 divergence (or runtime failure), 2 bad usage or bad input.\n";
  return h;
}

void add_replay_options(CLI::App& app, ReplayOptions& o) {
  add_text(app, "PATH", o.path, "", "");  // in the usage and the prose above
  add_settings(app, o.settings,
               "RUN_DIR, what-if: change a config key before replaying (repeatable; keys as for "
               "'linefocus scan --help-keys'), e.g. --set controller.refocus_period_mm=2; reports "
               "the first divergence, the number of Z adjustments and how far the commanded Z "
               "targets move; exits 0");
  add_text(app, "-o,--out", o.out, "FILE",
           "the report (REPORT.yaml, default ./replay.yaml), or with --to-scene the scene "
           "written");
  add_flag(app, "--fit", o.fit,
           "THESIS_LOG: also find the velocity law from each log alone: the X speed fixed at the "
           "tick-quantised value, the region of (a, b) reproducing every testable row");
  add_flag(app, "--to-scene", o.to_scene,
           "RUN_DIR: rebuild the scene from the run's laser readings into -o SCENE.yaml");
}

int run_replay(const ReplayOptions& o) {
  if (!o.path)
    throw InputError("replay needs a run folder or a thesis log (see 'linefocus replay --help')");
  const fs::path path = *o.path;
  std::error_code ec;
  const bool is_run = fs::is_regular_file(path / "events.jsonl", ec);
  const bool is_thesis = !is_run && (is_thesis_run(path) ||
                                     (fs::is_directory(path, ec) && !thesis_runs_in(path).empty()));
  if (o.to_scene) {
    if (!is_run)
      throw InputError(path.string() + ": --to-scene needs a run folder (no events.jsonl)");
    if (!o.out) throw InputError("--to-scene needs -o SCENE.yaml");
    if (o.fit || !o.settings.empty()) throw InputError("--to-scene takes no --fit or --set");
    rebuild_scene(path, *o.out, std::cout);
    return 0;
  }
  if (is_run) {
    if (o.fit) throw InputError("--fit is for thesis logs; " + path.string() + " is a run folder");
    return replay_run({path, o.settings, o.out ? std::optional<fs::path>(*o.out) : std::nullopt},
                      std::cout, std::cerr);
  }
  if (is_thesis) {
    if (!o.settings.empty())
      throw InputError("--set is for run folders; " + path.string() + " is a thesis log");
    return replay_thesis(path, o);
  }
  throw InputError(path.string() +
                   ": neither a run folder (no events.jsonl) nor a thesis log (no " +
                   path.filename().string() + "_calibration.csv)");
}

}  // namespace

Command add_replay_command(CLI::App& root) {
  auto opt = std::make_shared<ReplayOptions>();
  CLI::App& app =
      add_command(root, "replay", "replay a run folder or a thesis log, open loop", replay_help());
  add_replay_options(app, *opt);
  return {&app, [opt] { return run_replay(*opt); }};
}

}  // namespace lf::app
