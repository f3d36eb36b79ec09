#include "calibrate_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "calibration_file.h"
#include "calibration_procedure_log.h"
#include "calibration_steps.h"
#include "cli_args.h"
#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/log/event_log_writer.h"
#include "lf/sim/calibration_truth.h"
#include "lf/sim/scene.h"
#include "run_calibration.h"
#include "run_config.h"
#include "run_folder.h"

namespace lf::app {
namespace {

struct CalibrateOptions {
  std::string what;
  std::optional<std::string> scene_path;
  double length_mm = 50.0;
  std::optional<std::string> calibration;
  std::vector<std::string> settings;
  std::optional<std::uint64_t> seed;
  bool no_save = false;
  std::optional<std::string> logs;
};

/// The twin's runner: each procedure on its scene (default_calibration_scene, or the one given),
/// into its log folder (logs_dir/<what>, a .partial one if it fails).
struct TwinProcedureRunner {
  const RunConfig& cfg;
  std::optional<std::string> scene_override;
  std::filesystem::path logs_dir;

  void operator()(const ProcedureConfig& config, Controller& procedure,
                  const std::string& label) const {
    const std::string what(procedure_name(config));
    const std::string path = scene_override ? *scene_override : default_calibration_scene(what);
    const sim::Scene scene = sim::load_scene(path);
    RunFolder folder(logs_dir / what, false);
    RunConfig recorded = cfg;
    recorded.scene_path = path;
    write_procedure_run_config(folder.file("config.yaml"), recorded, config);
    EventLogWriter events(folder.file("events.jsonl").string());
    const sim::RunResult r = sim::run_procedure(scene, procedure, cfg.rig, cfg.sim, &events);
    events.flush();
    if (r.final_state != ControllerState::kDone) {
      throw std::runtime_error(r.end_reason + " (log in " + folder.work_path().string() + ")");
    }
    folder.commit();
    std::cout << "  " << label << " on " << std::filesystem::path(path).filename().string() << ", "
              << fmt("%.1f", r.sim_time_s) << " s simulated, log in "
              << folder.final_path().string() << "\n";
  }
};

HelpText calibrate_help() {
  HelpText h;
  h.examples = {
      "linefocus calibrate all   # X counts/mm, laser-to-FOV, tilt, Z velocity: the default file",
      "linefocus calibrate x-steps --length-mm 50 --set rig.x.counts_per_mm=700 --no-save"};
  h.usage = {"linefocus calibrate WHAT [SCENE.yaml] [options]"};
  h.synopsis = "calibrate WHAT";
  h.about =
      R"(Runs a calibration procedure on the digital twin through the same controller session a scan
uses, prints each value with its uncertainty (1 sigma) and the twin's true value, and stores the
results in the calibration file that 'linefocus scan' loads. Each procedure's inputs and outputs
are logged in a folder of their own (--logs), which 'linefocus replay' replays.

WHAT:
  x-steps        X counts/mm: the laser sweeps a flat block of known length both ways
                 (--length-mm, default 50); default scene scenes/gauge_block.yaml
  laser-offset   laser-to-FOV distance and the sensor's delay: a block's edge on the camera line,
                 the spot moved back to it and across it both ways; scenes/laser_offset_block.yaml
  tilt           laser tilt: the block's near edge swept at two camera heights;
                 scenes/gauge_block.yaml
  z-velocity     Z motion model: speed per setting 100-1000 on the constant-speed part of each
                 move, ramps, command latency, pause on a new command; scenes/flat.yaml
  all            all four in the order above, each on its default scene
)";
  h.footer =
      R"(laser-offset and tilt use the X counts/mm already in the file (x-steps first); entries not
calibrated now are kept. Results are checked against the ranges of their calibration.* keys
('linefocus scan --help-keys') before they are saved: a result outside them fails the
calibration (exit 1) and leaves the file as it was.

exit codes: 0 success, 1 a procedure failed, 2 bad usage or bad input.
)";
  return h;
}

void add_calibrate_options(CLI::App& app, CalibrateOptions& o) {
  add_text(app, "WHAT", o.what, "", "");  // in the prose above
  add_scene(app, o.scene_path, "the scene instead of WHAT's default one (not with all)");
  add_value(
      app, "--length-mm",
      [&o](const std::string& v) {
        o.length_mm = parse_number("--length-mm", v);
        if (!(o.length_mm >= kMinBlockLengthMm && o.length_mm <= kMaxBlockLengthMm)) {
          throw InputError("--length-mm " + v + ": out of range, the block must be " +
                           fmt("%g", kMinBlockLengthMm) + " to " + fmt("%g", kMaxBlockLengthMm) +
                           " mm long");
        }
      },
      "L",
      "x-steps: the block's measured length, " + fmt("%g", kMinBlockLengthMm) + ".." +
          fmt("%g", kMaxBlockLengthMm) + " mm")
      ->default_str(fmt("%g", o.length_mm));
  add_calibration(app, o.calibration, CalibrationUse::kUpdate,
                  "the calibration file to update (default $XDG_CONFIG_HOME/linefocus/"
                  "calibration.yaml, else ~/.config/linefocus/calibration.yaml)");
  add_settings(app, o.settings,
               "override a config key as for scan, e.g. the twin's truth: --set "
               "rig.x.counts_per_mm=700 --set rig.laser.tilt_deg=10");
  add_seed(app, o.seed, "random seed of the twin");
  add_flag(app, "--no-save", o.no_save, "print the results, do not write the file");
  add_value(
      app, "--logs", [&o](const std::string& v) { o.logs = v; }, "DIR",
      "where each procedure's event log goes, in DIR/<what> (config.yaml, events.jsonl; "
      "'linefocus replay DIR/<what>' replays it); default runs/calibrate, or runs/calibrate_2 "
      "... when taken");
}

int run_calibrate(const CalibrateOptions& opt) {
  check_calibration_name(opt.what);
  if (opt.what == "all" && opt.scene_path) {
    throw InputError("calibrate all runs each calibration on its own scene: no SCENE argument");
  }
  CalibrationContext s;
  if (opt.seed) s.cfg.sim.seed = *opt.seed;
  for (const auto& setting : opt.settings) apply_setting(s.cfg, setting, "--set");
  check_config(s.cfg);
  if (opt.scene_path) sim::load_scene(*opt.scene_path);  // bad scene: usage error before any run
  s.length_mm = opt.length_mm;
  s.rig = sim_rig_identity(s.cfg);
  s.truth = sim::calibration_truth(s.cfg.rig);
  const std::filesystem::path logs =
      opt.logs ? std::filesystem::path(*opt.logs) : first_free_name("runs/calibrate");
  std::filesystem::create_directories(logs);
  s.run = TwinProcedureRunner{s.cfg, opt.scene_path, logs};
  const std::string path = opt.calibration ? *opt.calibration : default_calibration_path();
  if (std::filesystem::exists(path)) s.file = read_calibration_file(path);

  std::cout << "linefocus calibrate " << opt.what << ": simulated rig '" << s.rig << "' (seed "
            << s.cfg.sim.seed << ")\n";
  try {
    run_calibrations(opt.what, s);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    std::cerr << "linefocus: calibration failed: " << e.what() << "\n";
    return 1;
  }
  return save_calibrations(s.file, path, opt.no_save);
}

}  // namespace

Command add_calibrate_command(CLI::App& root) {
  auto opt = std::make_shared<CalibrateOptions>();
  CLI::App& app = add_command(root, "calibrate",
                              "x-steps, laser-offset, tilt, z-velocity or all into the "
                              "calibration file",
                              calibrate_help());
  add_calibrate_options(app, *opt);
  return {&app, [opt] { return run_calibrate(*opt); }};
}

}  // namespace lf::app
