// `linefocus rig focus`: the initial focus sweep of `linefocus focus`, the same procedure, run by
// the real-time harness through the real drivers, the camera delivering the focus windows. On
// the emulated rig only for now: the rig file's camera delivers scan lines, not focus windows.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "calibration_procedure_log.h"
#include "cli_args.h"
#include "cli_options.h"
#include "embedded_scene.h"
#include "emulated_rig.h"
#include "focus_command.h"
#include "interrupt_flag.h"
#include "lf/core/focus_sweep_procedure.h"
#include "lf/core/input_error.h"
#include "lf/hw/realtime_harness.h"
#include "lf/log/event_log_writer.h"
#include "lf/runtime/session.h"
#include "rig_command.h"
#include "rig_devices.h"
#include "rig_file.h"
#include "run_config.h"
#include "run_folder.h"

namespace lf::app {
namespace {

struct RigFocusOptions {
  std::optional<std::string> scene_path;
  std::optional<double> pick_z_mm;
  std::optional<std::pair<double, double>> range_mm;
  std::vector<std::string> settings;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> log;
};

HelpText rig_focus_help() {
  HelpText h;
  h.examples = {"linefocus rig --emulate focus scenes/flat.yaml --set rig.focus_offset_mm=4"};
  h.usage = {"linefocus rig --emulate focus [SCENE.yaml] [options]"};
  h.synopsis = "focus [SCENE.yaml]";
  h.about =
      R"(The initial focus sweep of 'linefocus focus', the same procedure, run by the real-time harness
through the real drivers: Z to each height, the still camera's focus window averaged over 40
frames there, the focus measure, the peak, Z moved to it. Its log (config.yaml, events.jsonl)
replays with 'linefocus replay'. Needs --emulate for now: the rig file's camera delivers scan
lines, not focus windows.
)";
  h.footer =
      "exit codes: 0 success, 1 the sweep failed or stopped, 2 bad usage or input, 130 Ctrl-C.\n";
  return h;
}

void add_rig_focus_options(CLI::App& app, RigFocusOptions& o) {
  add_scene(app, o.scene_path, "the scene the twin holds (default: the built-in scenes/lego.yaml)");
  add_value(
      app, "--pick", [&o](const std::string& v) { o.pick_z_mm = parse_number("--pick", v); }, "Z",
      "move to height Z (mm) instead of the found peak");
  add_value(
      app, "--range-mm",
      [&o](const std::string& v) { o.range_mm = parse_range_mm("--range-mm", v); }, "A:B",
      "heights to sweep, camera up positive, relative to where it starts (default -8:8)");
  add_settings(app, o.settings, "override a config key, as for 'linefocus rig scan'");
  add_seed(app, o.seed, "the twin's random seed");
  add_value(
      app, "--log", [&o](const std::string& v) { o.log = v; }, "DIR",
      "the sweep's run folder; default runs/rig-focus, or runs/rig-focus_2 ... when taken");
}

int run_rig_focus(const RigGlobalOptions& global, const RigFocusOptions& opt) {
  require_rig_mode(global);
  if (!global.emulate) {
    throw InputError(
        "rig focus needs a camera that delivers focus windows, which the rig file's "
        "does not yet: use --emulate, or 'linefocus focus' on the twin");
  }
  const RigFile rig =
      global.config.empty() ? RigFile::thesis_defaults() : load_rig_file(global.config);
  RunConfig cfg;
  if (opt.seed) cfg.sim.seed = *opt.seed;
  for (const auto& s : opt.settings) apply_setting(cfg, s, "--set");
  check_config(cfg);
  const sim::Scene scene = opt.scene_path ? sim::load_scene(*opt.scene_path)
                                          : sim::load_scene_from_string(
                                                kEmbeddedLegoYaml, "(embedded) scenes/lego.yaml");
  cfg.scene_path = opt.scene_path ? *opt.scene_path : "(embedded) scenes/lego.yaml";
  sim::FocusSweepRunConfig sweep = focus_sweep_for(cfg.rig.camera);
  sweep.pick_z_mm = opt.pick_z_mm;
  if (opt.range_mm) std::tie(sweep.sweep.range_low_mm, sweep.sweep.range_high_mm) = *opt.range_mm;
  const FocusSweepProcedureConfig config = sim::focus_procedure_config(sweep);
  FocusSweepProcedure procedure(config);

  RunFolder folder(opt.log ? std::filesystem::path(*opt.log) : first_free_name("runs/rig-focus"),
                   false);
  write_procedure_run_config(folder.file("config.yaml"), cfg, config);
  EventLogWriter events(folder.file("events.jsonl").string());
  Session session(procedure, &events);
  const hw::RealtimeClock clock;
  EmulatedRig emulated(scene, cfg.rig, cfg.sim, nullptr, clock);
  emulated.set_focus_window(sweep.image);
  hw::RealtimeResult r;
  {
    RigDevices devices(rig, emulated.ports(), clock);
    hw::RealtimeHarness harness(devices.realtime(&emulated.camera()), devices.params(), clock);
    std::cerr << "linefocus: rig focus running (emulated rig); Ctrl-C stops every axis\n";
    r = harness.run(session, &install_interrupt_flag());
  }
  const double error_mm = emulated.z_focal_mm() - emulated.focus_window_surface_mm();
  emulated.finish(rig.z_safe_min_counts, rig.z_safe_max_counts);
  events.flush();
  if (r.final_state != ControllerState::kDone) {
    std::cerr << "linefocus: focus sweep failed: " << r.end_reason << " (log kept in "
              << folder.work_path().string() << ")\n";
    return r.end == hw::RealtimeResult::End::kInterrupted ? 130 : 1;
  }
  folder.commit();
  const FocusPeak peak = procedure.sweep().peak();
  std::cout << "linefocus rig focus: " << scene.name << " (emulated rig, "
            << to_string(config.measure) << ", " << procedure.sweep().curve().size()
            << " heights)\n";
  std::cout << "  peak         z = " << fmt("%+.3f", peak.z_mm) << " mm ("
            << (peak.interpolated ? "parabola fit" : "best sample, no fit") << ")\n";
  std::cout << "  chosen       z = " << fmt("%+.3f", *procedure.chosen_z_mm()) << " mm"
            << (opt.pick_z_mm ? " (--pick)" : " (peak)") << "\n";
  std::cout << "  focal plane  " << fmt("%+.3f", error_mm)
            << " mm from the surface at the end (truth, emulated rig only)\n";
  std::cout << "  time         " << fmt("%.1f", r.duration_s) << " s\n";
  std::cout << "  run folder   " << folder.final_path().string() << "\n";
  return 0;
}

}  // namespace

Command add_rig_focus(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global) {
  auto opt = std::make_shared<RigFocusOptions>();
  CLI::App& app =
      add_command(rig, "focus", "the initial focus sweep through the real drivers (--emulate)",
                  rig_focus_help());
  add_rig_focus_options(app, *opt);
  return {&app, [global, opt] { return run_rig_focus(*global, *opt); }};
}

}  // namespace lf::app
