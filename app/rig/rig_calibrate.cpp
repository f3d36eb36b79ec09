// `linefocus rig calibrate WHAT`: the calibrations of `linefocus calibrate`, the same procedures,
// run by the real-time harness through the real drivers, on real ports or on the emulated rig,
// each into a log folder that replays, the results into the same calibration file.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibration_steps.h"
#include "cli_args.h"
#include "cli_options.h"
#include "emulated_rig.h"
#include "interrupt_flag.h"
#include "lf/core/input_error.h"
#include "lf/hw/realtime_harness.h"
#include "lf/log/event_log_writer.h"
#include "lf/runtime/session.h"
#include "rig_command.h"
#include "rig_devices.h"
#include "rig_file.h"
#include "run_calibration.h"
#include "run_config.h"
#include "run_folder.h"

namespace lf::app {
namespace {

struct RigCalibrateOptions {
  std::string what;
  std::optional<std::string> scene_path;
  double length_mm = 50.0;
  std::optional<std::string> calibration;
  std::vector<std::string> settings;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> logs;
  bool yes = false;
  bool no_save = false;
};

/// What the operator sets up before each procedure (thesis appendix 7.1).
std::string setup_instruction(const std::string& what, double length_mm) {
  if (what == "x-steps" || what == "tilt") {
    return "put the " + fmt("%g", length_mm) +
           " mm gauge block on the table, its long side along X, with the laser spot on the "
           "table just in front of it";
  }
  if (what == "laser-offset") {
    return "put a block with a straight edge across X so that the edge lies on the camera line";
  }
  return "leave flat ground under the laser spot, clear of Z's travel";
}

/// The rig's runner: each procedure through the real-time harness, its log in logs_dir/<what>.
struct RigProcedureRunner {
  const RigGlobalOptions& global;
  const RigFile& rig;
  const RunConfig& cfg;
  std::optional<std::string> scene_override;
  std::filesystem::path logs_dir;
  bool ask;
  double length_mm;

  void operator()(const ProcedureConfig& config, Controller& procedure,
                  const std::string& label) const {
    const std::string what(procedure_name(config));
    if (ask) confirm(what);
    RunFolder folder(logs_dir / what, false);
    RunConfig recorded = cfg;
    const std::string scene_path =
        scene_override ? *scene_override : default_calibration_scene(what);
    recorded.scene_path = global.emulate ? scene_path : "(real rig)";
    write_procedure_run_config(folder.file("config.yaml"), recorded, config);
    EventLogWriter events(folder.file("events.jsonl").string());
    Session session(procedure, &events);
    const hw::RealtimeClock clock;
    std::optional<sim::Scene> scene;
    std::optional<EmulatedRig> emulated;
    RigPorts ports{rig.laser_port, rig.x.port, rig.z.port};
    if (global.emulate) {
      scene = sim::load_scene(scene_path);
      emulated.emplace(*scene, cfg.rig, cfg.sim, nullptr, clock);
      ports = emulated->ports();
    }
    hw::RealtimeResult r;
    {
      RigDevices devices(rig, ports, clock);
      hw::RealtimeHarness harness(devices.realtime(nullptr), devices.params(), clock);
      r = harness.run(session, &install_interrupt_flag());
    }
    if (emulated) emulated->finish(rig.z_safe_min_counts, rig.z_safe_max_counts);
    events.flush();
    if (r.final_state != ControllerState::kDone) {
      throw std::runtime_error(r.end_reason + " (log in " + folder.work_path().string() + ")");
    }
    folder.commit();
    std::cout << "  " << label << ", " << fmt("%.1f", r.duration_s) << " s, log in "
              << folder.final_path().string() << "\n";
  }

  void confirm(const std::string& what) const {
    std::cout << "rig calibrate " << what << ": " << setup_instruction(what, length_mm)
              << ", then press Enter (Ctrl-C stops)" << std::endl;
    std::string line;
    if (!std::getline(std::cin, line)) {
      throw InputError("rig calibrate " + what +
                       ": no answer on the terminal (pass --yes to run without asking)");
    }
  }
};

HelpText rig_calibrate_help() {
  HelpText h;
  h.examples = {"linefocus rig --emulate calibrate all --calibration cal.yaml",
                "linefocus rig --config rig/thesis_rig.yaml calibrate x-steps --length-mm 50"};
  h.usage = {"linefocus rig [--config RIG.yaml] [--emulate] calibrate WHAT [SCENE.yaml] [options]"};
  h.synopsis = "calibrate WHAT";
  h.about =
      R"(The calibrations of 'linefocus calibrate' (x-steps, laser-offset, tilt, z-velocity, all), the
same procedures, run by the real-time harness through the real drivers: on real ports each one
first says what to put under the laser and waits for Enter (--yes: it does not ask); with
--emulate the twin holds each procedure's scene (or SCENE.yaml) behind the emulators. Results go
into the calibration file with their uncertainty, method and date, as on the twin; each
procedure's log (config.yaml, events.jsonl) goes in a folder of its own that 'linefocus replay'
replays.
)";
  h.footer =
      "exit codes: 0 success, 1 a procedure failed or stopped, 2 bad usage or bad input, "
      "130 Ctrl-C.\n";
  return h;
}

void add_rig_calibrate_options(CLI::App& app, RigCalibrateOptions& o) {
  add_text(app, "WHAT", o.what, "", "");  // in the prose above
  add_scene(app, o.scene_path, "--emulate: the scene the twin holds instead of WHAT's own");
  add_value(
      app, "--length-mm",
      [&o](const std::string& v) { o.length_mm = parse_number("--length-mm", v); }, "L",
      "x-steps: the gauge block's measured length (mm)")
      ->default_str(fmt("%g", o.length_mm));
  add_calibration(app, o.calibration, CalibrationUse::kUpdate,
                  "the calibration file to update (default as for 'linefocus calibrate')");
  add_settings(app, o.settings, "override a config key, as for 'linefocus rig scan'");
  add_seed(app, o.seed, "the twin's random seed (--emulate)");
  add_value(
      app, "--logs", [&o](const std::string& v) { o.logs = v; }, "DIR",
      "each procedure's log in DIR/<what>; default runs/rig-calibrate, or runs/rig-calibrate_2 "
      "... when taken");
  add_flag(app, "--yes", o.yes, "do not ask the operator before each procedure (scripts)");
  add_flag(app, "--no-save", o.no_save, "print the results, do not write the file");
}

int run_rig_calibrate(const RigGlobalOptions& global, const RigCalibrateOptions& opt) {
  require_rig_mode(global);
  check_calibration_name(opt.what);
  if (opt.scene_path && !global.emulate) {
    throw InputError("a scene file needs --emulate: on real ports the object is on the table");
  }
  if (!(opt.length_mm >= kMinBlockLengthMm && opt.length_mm <= kMaxBlockLengthMm)) {
    throw InputError("--length-mm " + fmt("%g", opt.length_mm) +
                     ": out of range, the block must be " + fmt("%g", kMinBlockLengthMm) + " to " +
                     fmt("%g", kMaxBlockLengthMm) + " mm long");
  }
  const RigFile rig =
      global.config.empty() ? RigFile::thesis_defaults() : load_rig_file(global.config);
  if (global.emulate && (rig.x.type != "ximc" || rig.z.type != "ximc")) {
    throw InputError("rig --emulate emulates XIMC stages only (the rig file names a zaber stage)");
  }
  CalibrationContext s;
  if (opt.seed) s.cfg.sim.seed = *opt.seed;
  for (const auto& setting : opt.settings) apply_setting(s.cfg, setting, "--set");
  check_config(s.cfg);
  s.length_mm = opt.length_mm;
  // The identity a scan's staleness check compares with (run_calibration.h).
  s.rig = sim_rig_identity(s.cfg);
  if (global.emulate) s.truth = sim::calibration_truth(s.cfg.rig);
  const std::filesystem::path logs =
      opt.logs ? std::filesystem::path(*opt.logs) : first_free_name("runs/rig-calibrate");
  std::filesystem::create_directories(logs);
  s.run = RigProcedureRunner{
      global, rig, s.cfg, opt.scene_path, logs, !opt.yes && !global.emulate, opt.length_mm};
  const std::string path = opt.calibration ? *opt.calibration : default_calibration_path();
  if (std::filesystem::exists(path)) s.file = read_calibration_file(path);

  std::cout << "linefocus rig calibrate " << opt.what << ": "
            << (global.emulate ? "emulated rig" : rig.path) << "\n";
  try {
    run_calibrations(opt.what, s);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    std::cerr << "linefocus: calibration failed: " << e.what() << "\n";
    return install_interrupt_flag().load() ? 130 : 1;
  }
  return save_calibrations(s.file, path, opt.no_save);
}

}  // namespace

Command add_rig_calibrate(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global) {
  auto opt = std::make_shared<RigCalibrateOptions>();
  CLI::App& app = add_command(rig, "calibrate",
                              "x-steps, laser-offset, tilt, z-velocity or all, through the real "
                              "drivers, into the calibration file",
                              rig_calibrate_help());
  add_rig_calibrate_options(app, *opt);
  return {&app, [global, opt] { return run_rig_calibrate(*global, *opt); }};
}

}  // namespace lf::app
