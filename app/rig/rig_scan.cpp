// `linefocus rig scan`: one scan through the real drivers and the real-time harness, on real
// ports or on the emulated world, writing the same run folder as `linefocus scan`.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "cli_args.h"
#include "cli_options.h"
#include "embedded_scene.h"
#include "emulated_rig.h"
#include "harness_report.h"
#include "interrupt_flag.h"
#include "lf/core/input_error.h"
#include "lf/core/scan_controller.h"
#include "lf/hw/camera_recorder.h"
#include "lf/hw/cube_line_times.h"
#include "lf/hw/cube_lines_csv.h"
#if LF_WITH_ARAVIS
#include "lf/hw/aravis_line_camera.h"
#endif
#include "lf/log/event_log_writer.h"
#include "lf/sim/line_quality_probe.h"
#include "oracle_config.h"
#include "rig_command.h"
#include "rig_devices.h"
#include "run_config.h"
#include "run_folder.h"
#include "run_options.h"
#include "run_writer.h"

namespace lf::app {
namespace {

struct RigScanOptions {
  RunOptions run;
  std::optional<std::string> fault;
};

HelpText rig_scan_help() {
  HelpText h;
  h.examples = {
      "linefocus rig --emulate scan scenes/lego.yaml --no-cube --fault laser-unplug:5  # exit 1",
      "linefocus rig --config rig/thesis_rig.yaml scan --controller planned"};
  h.usage = {"linefocus rig [--config RIG.yaml] [--emulate] scan [SCENE.yaml] [options]"};
  h.synopsis = "scan [SCENE.yaml]";
  h.about =
      "Pre-run and scan through the real drivers and the real-time harness, on real ports or on "
      "the\nemulated world ('linefocus rig --help'), into the same run folder as 'linefocus "
      "scan'.\n";
  return h;
}

RunOptionsHelp rig_scan_option_help() {
  RunOptionsHelp h;
  h.scene = "the scene the twin holds: only with --emulate (default scenes/lego.yaml)";
  h.controller =
      "none | thesis | thesis-compat | planned | pause-and-adjust, as for 'linefocus scan' (the "
      "oracles need the simulator)";
  h.speed = "normal | high";
  h.seed = "the twin's random seed (--emulate)";
  h.settings = "any 'linefocus scan --help-keys' key, repeatable";
  h.calibration = "as for 'linefocus scan'";
  h.out =
      "run folder (default runs/rig-[emulated-]<scene>-<controller>-<speed>, _2, _3 ... appended "
      "when taken); an existing DIR is refused";
  h.force = "replace an existing --out DIR that is a run folder of ours";
  h.no_cube =
      "--emulate: do not render the twin's camera cube (metrics still come from the world's true "
      "state)";
  return h;
}

/// The rig file's camera, recording into the run folder's cube (real ports only: with --emulate
/// the twin's camera is the one the scan sees).
struct RigCameraRecording {
  std::unique_ptr<hw::LineSource> source;
  std::unique_ptr<EnviWriter> cube;
  std::unique_ptr<hw::CubeLineTimesJournal> journal;  ///< declared before the recorder using it
  std::unique_ptr<hw::CameraRecorder> recorder;
};

RigCameraRecording open_rig_camera(const RigCamera& c, const RunFolder& folder,
                                   const hw::RealtimeClock& clock) {
  RigCameraRecording r;
  if (c.type != "aravis") return r;
#if !LF_WITH_ARAVIS
  (void)folder;
  (void)clock;
  throw InputError("the rig file asks for camera type aravis, but this linefocus was built "
                   "without Aravis (install libaravis-dev and configure with -DLF_WITH_ARAVIS=ON)");
#else
  hw::AravisCameraConfig config;
  config.device_id = c.device;
  config.pixels = c.pixels;
  config.bands = c.bands;
  config.pixel_format =
      c.pixel_format == "mono8" ? hw::CameraPixelFormat::kMono8 : hw::CameraPixelFormat::kMono16;
  if (c.line_rate_hz > 0) config.line_rate_hz = c.line_rate_hz;
  if (c.exposure_us > 0) config.exposure_us = c.exposure_us;
  auto camera = std::make_unique<hw::AravisLineCamera>(config);
  const int bands = camera->bands();
  std::vector<double> wavelengths_nm(static_cast<std::size_t>(bands));
  for (int b = 0; b < bands; ++b) {
    const double f = bands > 1 ? static_cast<double>(b) / (bands - 1) : 0.0;
    wavelengths_nm[static_cast<std::size_t>(b)] =
        c.wavelength_first_nm + f * (c.wavelength_last_nm - c.wavelength_first_nm);
  }
  r.cube = std::make_unique<EnviWriter>(folder.file("cube").string(), camera->pixels(), bands,
                                        wavelengths_nm,
                                        "linefocus rig scan, " + camera->description());
  r.source = std::move(camera);
  r.journal = std::make_unique<hw::CubeLineTimesJournal>(folder.file("cube_line_times.csv"));
  r.recorder = std::make_unique<hw::CameraRecorder>(*r.source, *r.cube, *r.journal,
                                                    [&clock] { return clock.now(); });
  return r;
#endif
}

// The run as the command line and the rig file ask for it, validated before any file is written.
struct PreparedRigScan {
  RunConfig cfg;
  RigFile rig;
  EmulatedFault fault;
  sim::Scene scene;  ///< the emulated world's; empty on real ports
  std::string scene_name = "hw";
  std::string controller_name;
  std::vector<std::string> calibration_warnings;
};

PreparedRigScan prepare_rig_scan(const RigGlobalOptions& global, const RigScanOptions& opt) {
  PreparedRigScan p;
  RunConfig& cfg = p.cfg;
  if (is_oracle(opt.run.controller)) {
    throw InputError("--controller " + opt.run.controller +
                     " needs the simulator's ground truth: use 'linefocus scan'");
  }
  cfg.controller.policy = parse_focus_policy(opt.run.controller);
  apply_speed_preset(cfg, opt.run.speed);
  if (!global.emulate && opt.run.scene_path) {
    throw InputError("a scene file needs --emulate: on real ports the object is on the table");
  }
  if (!global.emulate && opt.fault) throw InputError("--fault needs --emulate");
  p.rig = global.config.empty() ? RigFile::thesis_defaults() : load_rig_file(global.config);
  if (global.emulate && (p.rig.x.type != "ximc" || p.rig.z.type != "ximc")) {
    throw InputError("rig --emulate emulates XIMC stages only (the rig file names a zaber stage)");
  }
  if (opt.fault) p.fault = parse_emulated_fault(*opt.fault);
  if (global.emulate) {
    if (opt.run.scene_path) {
      p.scene = sim::load_scene(*opt.run.scene_path);
      cfg.scene_path = *opt.run.scene_path;
    } else {
      p.scene = sim::load_scene_from_string(kEmbeddedLegoYaml, "(embedded) scenes/lego.yaml");
      p.scene.name = "lego";
      cfg.scene_path = "(embedded) scenes/lego.yaml";
    }
    p.scene_name = p.scene.name;
    cfg.controller.scan_length_mm = p.scene.scan_length_mm;
  } else {
    cfg.scene_path = "(real rig)";
  }
  p.calibration_warnings = apply_run_options(opt.run, cfg);
  // The controller keeps Z inside the rig file's safe range too, not only inside its own travel:
  // the Z driver clamps a target beyond it, which would move Z where no plan expects it. Narrowed
  // here, config.yaml records the range the controller worked in, and replay sees the same.
  ControllerConfig& controller_cfg = cfg.controller;
  controller_cfg.z_low_counts = std::max(controller_cfg.z_low_counts, p.rig.z_safe_min_counts);
  controller_cfg.z_high_counts = std::min(controller_cfg.z_high_counts, p.rig.z_safe_max_counts);
  if (controller_cfg.z_low_counts >= controller_cfg.z_high_counts) {
    throw InputError("controller.z_low_counts..z_high_counts does not overlap the rig file's "
                     "z_safe_range " + std::to_string(p.rig.z_safe_min_counts) + ".." +
                     std::to_string(p.rig.z_safe_max_counts));
  }
  // The twin's camera renders only in the emulated world; on real ports the rig file's camera
  // (if any) writes its own cube.
  cfg.sim.render_cube = global.emulate && !opt.run.no_cube;
  p.controller_name = std::string(to_string(cfg.controller.policy));
  return p;
}

// What a rig run leaves, once its event log is closed.
struct RigRunOutcome {
  hw::RealtimeResult result;
  sim::RunMetrics metrics;
  std::optional<EmulatorReport> report;
  std::optional<hw::CameraRecorderStats> camera_stats;
};

RigRunOutcome run_on_rig(const RigGlobalOptions& global, PreparedRigScan& p, RunFolder& folder) {
  RunConfig& cfg = p.cfg;
  const RigFile& rig = p.rig;
  RigRunOutcome o;
  EventLogWriter events(folder.file("events.jsonl").string());
  ScanController controller(cfg.controller);
  Session session(controller, &events);
  RunWriter writer(folder, cfg.rig.camera, cfg.sim.render_cube,
                   "linefocus " + std::string(global.emulate ? "emulated " : "") +
                       "rig scan of " + p.scene_name);
  // Sharpness needs the twin's scene: only the emulated world has one.
  std::optional<sim::LineQualityProbe> probe;
  if (global.emulate) {
    probe.emplace(p.scene, cfg.rig.camera, cfg.sim.render_cube, cfg.sim.seed, &writer);
  }
  const hw::RealtimeClock clock;
  std::optional<EmulatedRig> emulated;
  RigPorts ports{rig.laser_port, rig.x.port, rig.z.port};
  if (global.emulate) {
    emulated.emplace(p.scene, cfg.rig, cfg.sim, &*probe, clock, p.fault);
    ports = emulated->ports();
  }
  RigCameraRecording camera;
  if (!global.emulate) camera = open_rig_camera(rig.camera, folder, clock);
  LineCamera* line_camera = camera.recorder ? camera.recorder.get() : nullptr;
  if (emulated) line_camera = &emulated->camera();
  {
    RigDevices devices(rig, ports, clock);
    hw::RealtimeHarness harness(devices.realtime(line_camera), devices.params(), clock);
    const std::atomic<bool>& interrupted = install_interrupt_flag();
    std::cerr << "linefocus: rig scan running (" << (global.emulate ? "emulated rig" : rig.path)
              << "); Ctrl-C stops every axis\n";
    o.result = harness.run(session, &interrupted);
  }
  if (camera.recorder) {
    // Stops acquisition (if the harness did not) and waits for the last line to be written.
    camera.recorder->command(CameraCommand{CameraCommand::Kind::kStop}, clock.now());
    o.camera_stats = camera.recorder->stats();
    camera.cube->finish();
  }
  sim::RunResult r;
  r.final_state = o.result.final_state;
  r.end_reason = o.result.end_reason;
  r.sim_time_s = o.result.duration_s;
  r.prerun = o.result.prerun;
  r.diagnostics = o.result.diagnostics;
  if (emulated) {
    o.report = emulated->finish(rig.z_safe_min_counts, rig.z_safe_max_counts);
    r.lines = emulated->lines();
    r.max_z_speed_mm_s = emulated->max_z_speed_mm_s();
  }
  events.flush();  // here, where a failure to write it is seen
  o.metrics = writer.finish(r);
  return o;
}  // the event log is closed here, whatever happened

void print_rig_summary(const RigGlobalOptions& global, const PreparedRigScan& p,
                       const RigRunOutcome& o, std::optional<std::int64_t> paused_cube_lines,
                       const RunFolder& folder) {
  const PreRunSummary prerun = o.result.prerun.value_or(PreRunSummary{});
  const double spm = prerun.z_counts_per_laser_mm, xsps = prerun.x_counts_per_s;
  const double dref = prerun.reference_distance_mm;
  const sim::RunMetrics& m = o.metrics;
  std::cout << "linefocus rig scan: " << p.scene_name << " (" << p.controller_name << ", "
            << p.cfg.speed << " speed, " << (global.emulate ? "emulated rig" : p.rig.path)
            << ")\n";
  std::cout << "  pre-run      Z " << fmt("%.1f", spm) << " counts/mm, X " << fmt("%.1f", xsps)
            << " counts/s, reference " << fmt("%.3f", dref) << " mm\n";
  if (global.emulate) {
    std::cout << "  lines        " << m.lines << "\n";
    std::cout << "  in DOF       track " << fmt("%.1f", 100 * m.in_dof_track)
              << " %, whole line " << fmt("%.1f", 100 * m.in_dof_line) << " %\n";
    std::cout << "  defocus      RMS " << fmt("%.3f", m.rms_defocus_mm) << " mm, max "
              << fmt("%.3f", m.max_defocus_mm) << " mm (track)\n";
  }
  if (o.camera_stats) {
    std::cout << "  camera       " << o.camera_stats->lines << " lines in cube.raw";
    if (paused_cube_lines && *paused_cube_lines > 0) {
      std::cout << ", " << *paused_cube_lines
                << " over ground already scanned (cube_lines.csv 'paused': not the scan)";
    }
    std::cout << "\n";
  }
  std::cout << "  refocus      " << m.adjustments << " adjustments\n";
  std::cout << "  time         " << fmt("%.1f", o.result.duration_s) << " s wall clock\n";
  std::cout << "  run folder   " << folder.final_path().string() << "\n";
}

int run_rig_scan(const RigGlobalOptions& global, const RigScanOptions& opt) {
  require_rig_mode(global);
  PreparedRigScan p = prepare_rig_scan(global, opt);
  for (const auto& w : p.calibration_warnings) std::cerr << "linefocus: warning: " << w << "\n";
  const std::string run_name = "rig-" + std::string(global.emulate ? "emulated-" : "") +
                               p.scene_name + "-" + p.controller_name + "-" + p.cfg.speed;
  RunFolder folder(run_folder_path(opt.run, run_name), opt.run.force);
  {
    // config.yaml stays what `linefocus replay` reads back; the rig's side goes next to it.
    std::ofstream c(folder.file("config.yaml"));
    c << resolved_config_yaml(p.cfg);
    if (!c) throw std::runtime_error(folder.file("config.yaml").string() + ": write failed");
    std::ofstream rf(folder.file("rig.yaml"));
    rf << "mode: " << (global.emulate ? "emulated" : "hardware") << "\n" << rig_file_yaml(p.rig);
    if (!rf) throw std::runtime_error(folder.file("rig.yaml").string() + ": write failed");
  }
  if (global.emulate && p.rig.camera.type != "none") {
    std::cerr << "linefocus: warning: --emulate records the twin's camera; the rig file's "
              << p.rig.camera.type << " camera is not opened\n";
  }
  const RigRunOutcome o = run_on_rig(global, p, folder);

  // Which cube lines a real camera took over ground already scanned, from the X positions in the
  // log (the same as 'linefocus rig cube-lines' does on a folder a run left when it died).
  std::optional<std::int64_t> paused_cube_lines;
  if (o.camera_stats) {
    try {
      paused_cube_lines = hw::write_cube_lines_of_run(folder.work_path(),
                                                      p.cfg.controller.calibration.x_counts_per_mm)
                              .paused;
    } catch (const std::exception& e) {
      std::cerr << "linefocus: warning: cube_lines.csv not written: " << e.what() << "\n";
    }
  }
  {
    std::ofstream h(folder.file("harness.yaml"));
    h << harness_yaml(o.result, o.report ? &*o.report : nullptr,
                      o.camera_stats ? &*o.camera_stats : nullptr, paused_cube_lines);
  }
  if (!global.emulate) {
    // No camera and no ground truth on real ports: no lines, no focus metrics to report.
    std::filesystem::remove(folder.file("lines.csv"));
    std::filesystem::remove(folder.file("metrics.yaml"));
  }
  for (const auto& w : o.result.warnings) std::cerr << "linefocus: warning: " << w.text << "\n";
  if (o.camera_stats && o.camera_stats->error) {
    std::cerr << "linefocus: warning: the camera stopped recording after "
              << o.camera_stats->lines << " lines: " << *o.camera_stats->error << "\n";
  }
  if (!o.result.ok()) {
    std::cerr << "linefocus: rig scan stopped: " << o.result.end_reason
              << ". Stop sent to X and Z; everything up to here is in "
              << folder.work_path().string() << "\n";
    return o.result.end == hw::RealtimeResult::End::kInterrupted ? 130 : 1;
  }
  folder.commit();
  print_rig_summary(global, p, o, paused_cube_lines, folder);
  return 0;
}

}  // namespace

Command add_rig_scan(CLI::App& rig, std::shared_ptr<const RigGlobalOptions> global) {
  auto opt = std::make_shared<RigScanOptions>();
  CLI::App& app = add_command(rig, "scan",
                              "pre-run and scan (SCENE only with --emulate; default "
                              "scenes/lego.yaml)",
                              rig_scan_help());
  add_run_options(app, opt->run, rig_scan_option_help());
  add_text(app, "--fault", opt->fault, "KIND:S",
           "--emulate: S seconds (0..1800) after the camera starts, inject laser-unplug, "
           "laser-garbage, z-silent, z-limit or x-silent (shows the watchdog)");
  return {&app, [global, opt] { return run_rig_scan(*global, *opt); }};
}

}  // namespace lf::app
