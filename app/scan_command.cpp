#include "scan_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_args.h"
#include "config_keys.h"
#include "embedded_scene.h"
#include "focus_command.h"
#include "lf/core/input_error.h"
#include "lf/core/scan_controller.h"
#include "lf/sim/oracle_driver.h"
#include "lf/sim/scene.h"
#include "oracle_config.h"
#include "plot_scripts.h"
#include "progress_bar.h"
#include "run_config.h"
#include "run_folder.h"
#include "run_options.h"
#include "run_writer.h"
#include "sim_run.h"

namespace lf::app {
namespace {

// Bands a scan renders unless --set camera.bands says otherwise: 1600 x 40 x ~1270 lines x 2
// bytes = 163 MB for lego, written in a few seconds; the full 160 bands would be 650 MB (1.1 GB
// for the arm at high speed).
constexpr int kDefaultRunBands = 40;

struct ScanOptions {
  RunOptions run;
  bool plots = false;
  bool no_vibration_artifacts = false;
  bool initial_focus = false;
  bool help_keys = false;
};

HelpText scan_help() {
  HelpText h;
  h.examples = {
      "linefocus scan scenes/lego.yaml --controller planned --no-cube   # metrics and logs, "
      "seconds",
      "linefocus scan scenes/arm.yaml --speed high --seed 4 --set controller.refocus_period_mm=2"};
  h.usage = {"linefocus scan [SCENE.yaml] [options]"};
  h.synopsis = "scan [SCENE.yaml]";
  h.about =
      R"(Simulates one scan of SCENE on the digital twin of the thesis rig: the controller runs the
pre-run (Z steps/mm against the laser, reference distance at the camera line, blind-area map and
X speed), then scans while refocusing the camera with the chosen policy. Without a scene it runs
the built-in default: scenes/lego.yaml, normal speed, the thesis controller. The cube holds 40 of
the camera's 160 bands (about 160 MB for lego); --set camera.bands=160 gives all of them, four
times the size (650 MB for lego, 1.1 GB for the arm at high speed).
)";
  h.footer =
      R"(
The run folder holds config.yaml (fully resolved config), events.jsonl (every controller input
and output, for replay), lines.csv (ground truth per camera line), refocus.csv (one row per Z
adjustment), prerun.yaml, metrics.yaml, cube.hdr + cube.raw (ENVI BIL uint16), quicklook.png and
focus_band.png (the 550 nm band the sharpness is measured on, 16-bit; not with --no-cube).
It is written as <DIR>.partial and renamed when complete.

exit codes: 0 success, 1 runtime failure, 2 bad usage or bad input.
)";
  return h;
}

RunOptionsHelp scan_option_help() {
  RunOptionsHelp h;
  h.scene = "the scene to scan (default: the built-in scenes/lego.yaml)";
  h.controller =
      "none | thesis | thesis-compat | planned | pause-and-adjust | oracle | oracle-lookahead\n"
      "  none           pre-run and scan, Z never moves during the scan\n"
      "  thesis         the thesis method with correct arithmetic\n"
      "  thesis-compat  the thesis code bit for bit, defects included\n"
      "  planned        Z trajectory planned over the surface the laser has mapped ahead, "
      "re-planned as it grows; robust to false laser readings, keeps vibration below "
      "controller.max_vibration_px, warns before the surface leaves the Z travel\n"
      "  pause-and-adjust  planned, and X stops before a step Z cannot follow while scanning (or "
      "where a slope too steep to follow ends), backs up for a run-up once Z is there and "
      "resumes; the lines over ground already scanned are marked (lines.csv 'paused') and left "
      "out of the cube\n"
      "  oracle         the physical limit (sim only): Z planned from the exact surface under the "
      "stage's real limits; defines 100 %\n"
      "  oracle-lookahead  the limit of what the laser can show (sim only): the exact surface, "
      "but only where the tilted beam has met it (rig.laser.offset_mm ahead at the focal plane, "
      "nearer below it), planned again as it comes into view, on the planned policies' grid. "
      "Below oracle: what the lead costs; above planned: what the sensing costs";
  h.seed = "random seed of the twin (laser noise, camera noise, timing)";
  h.calibration =
      "calibration file from 'linefocus calibrate' (default $XDG_CONFIG_HOME/linefocus/"
      "calibration.yaml, else ~/.config/linefocus/calibration.yaml); a FILE named here must "
      "exist (exit 2); 'none': the thesis's values; the default file missing or stale: a "
      "warning and the thesis's values; thesis-compat always uses the thesis's values";
  h.out =
      "run folder (default runs/<scene>-<controller>-<speed>-<seed>, with _2, _3 ... appended "
      "when a previous run has that name); an existing DIR is refused";
  h.force =
      "replace an existing --out DIR, and only when it is a run folder of ours (nothing in it "
      "but the files a run writes); the swap is atomic";
  h.no_cube =
      "skip rendering the hyperspectral cube (metrics and logs only, fast; no sharpness ratio, "
      "which needs rendered lines)";
  return h;
}

void add_scan_options(CLI::App& app, ScanOptions& o) {
  add_run_options(app, o.run, scan_option_help());
  add_flag(app, "--initial-focus", o.initial_focus,
           "before the pre-run, focus the camera on the start line as 'linefocus focus' does (Z "
           "sweep, contrast peak) on the same twin, and start the scan with Z where it ended "
           "instead of assuming it is in focus: rig.focus_offset_mm then says where the camera "
           "starts the sweep; the sweep's log is in the run folder's focus/");
  add_flag(app, "--no-vibration-artifacts", o.no_vibration_artifacts,
           "the oracles only: no line of sight off by more than 0.5 px (the visible jitter "
           "threshold) at any phase of the step ripple: the loosest limit on full-step moves "
           "(above setting 600) whose plan, replayed through the twin's vibration model, shows no "
           "jitter (no limit, then at most 12 ... 3 mm, then no full-step move, then moves "
           "further apart)");
  add_plots(app, o.plots,
            "track.png, defocus.png and excerpt.png (not with --no-cube: no image to draw it "
            "from) into the run folder",
            "plot_run.py");
  add_flag(app, "--help-keys", o.help_keys,
           "list every config key --set accepts, with its range, and exit");
}

/// --help-keys: every key with its range (the table does not depend on the values, so a default
/// config is walked), then the policy key and the checks across keys.
void print_config_keys() {
  const RunConfig defaults;
  visit_config_keys(defaults, [](const KeySpec& k, const auto& /*field*/) {
    std::cout << k.key << "  (" << (k.min_exclusive ? ">" : ">=") << " " << k.min
              << ", <= " << k.max << ")  " << k.help << "\n";
  });
  std::cout << "controller.policy  (none | thesis | thesis-compat | planned | pause-and-adjust)\n";
  std::cout << "checked together once all are set: camera.wavelength_min_nm < "
               "camera.wavelength_max_nm, camera.band_binning <= camera.bands, "
               "controller.z_low_counts < controller.z_high_counts, "
               "controller.speed_setting_min <= controller.speed_setting_max, "
               "calibration.z_speed.* rising with the setting within each step mode\n";
}

// The run as the command line asks for it, validated before any file is written.
struct PreparedScan {
  RunConfig cfg;
  sim::Scene scene;
  bool embedded = false;  ///< the default run: the embedded lego scene
  std::optional<sim::OracleOptions> oracle_opts;
  std::string controller_name;
  std::string run_name;
  std::vector<std::string> calibration_warnings;
};

PreparedScan prepare_scan(const ScanOptions& opt) {
  PreparedScan p;
  RunConfig& cfg = p.cfg;
  // The oracle is not a controller policy: the controller runs `none` and the oracle drives Z
  // (lf/sim/oracle_driver.h).
  const bool oracle = is_oracle(opt.run.controller);
  cfg.controller.policy = simulated_controller_policy(opt.run.controller);
  if (opt.no_vibration_artifacts && !oracle) {
    throw InputError("--no-vibration-artifacts applies to the oracles only");
  }
  apply_speed_preset(cfg, opt.run.speed);
  p.embedded = !opt.run.scene_path;
  if (p.embedded) {
    p.scene = sim::load_scene_from_string(kEmbeddedLegoYaml, "(embedded) scenes/lego.yaml");
    p.scene.name = "lego";
    cfg.scene_path = "(embedded) scenes/lego.yaml";
  } else {
    p.scene = sim::load_scene(*opt.run.scene_path);
    cfg.scene_path = *opt.run.scene_path;
  }
  cfg.controller.scan_length_mm = p.scene.scan_length_mm;
  cfg.rig.camera.bands = kDefaultRunBands;  // --set camera.bands below wins
  // The calibration's values replace the thesis's beliefs; --set still wins.
  p.calibration_warnings = apply_run_options(opt.run, cfg);
  cfg.sim.render_cube = !opt.run.no_cube;
  if (oracle) p.oracle_opts = oracle_options(cfg, opt.run.controller, opt.no_vibration_artifacts);
  p.controller_name = oracle ? opt.run.controller : std::string(to_string(cfg.controller.policy));
  p.run_name = p.scene.name + "-" + p.controller_name + "-" + cfg.speed + "-" +
               std::to_string(cfg.sim.seed);
  return p;
}

void print_initial_focus(const InitialFocusOutcome& f) {
  if (!f.done) return;  // the scan's failure says why
  std::cout << "linefocus scan: initial focus (" << to_string(default_focus_sweep().measure)
            << "): peak at " << fmt("%+.3f", f.chosen_z_mm) << " mm after "
            << fmt("%.1f", f.sim_time_s) << " s; focal plane "
            << fmt("%+.3f", f.focal_offset_end_mm) << " mm from the surface, was "
            << fmt("%+.3f", f.focal_offset_start_mm) << " (truth, sim only); its log in focus/\n";
}

void print_summary(const PreparedScan& p, const sim::RunResult& result, const sim::RunMetrics& m,
                   double wall_s) {
  const PreRunSummary prerun = result.prerun.value_or(PreRunSummary{});
  const double spm = prerun.z_counts_per_laser_mm, spm_err = prerun.z_counts_per_laser_mm_stderr;
  const double xsps = prerun.x_counts_per_s, dref = prerun.reference_distance_mm;
  std::cout << "linefocus scan: " << p.scene.name << " (" << p.controller_name
            << ", " << p.cfg.speed << " speed, seed " << p.cfg.sim.seed << ")\n";
  std::cout << "  pre-run      Z " << fmt("%.1f", spm)
            << (spm_err > 0 ? " +- " + fmt("%.1f", spm_err) : std::string()) << " counts/mm, X "
            << fmt("%.1f", xsps) << " counts/s, reference " << fmt("%.3f", dref) << " mm\n";
  std::cout << "  lines        " << m.lines << "\n";
  std::cout << "  in DOF       track " << fmt("%.1f", 100 * m.in_dof_track) << " %, whole line "
            << fmt("%.1f", 100 * m.in_dof_line) << " %\n";
  std::cout << "  defocus      RMS " << fmt("%.3f", m.rms_defocus_mm) << " mm, max "
            << fmt("%.3f", m.max_defocus_mm) << " mm (track)\n";
  std::cout << "  out of focus longest " << fmt("%.2f", m.longest_out_of_focus_mm) << " mm (from x = "
            << fmt("%.2f", m.longest_out_of_focus_start_mm) << " mm)\n";
  std::cout << "  image        sharpness "
            << (p.cfg.sim.render_cube ? fmt("%.3f", m.sharpness_ratio) + " of all-in-focus"
                                      : std::string("n/a (--no-cube)"))
            << ", distortion RMS " << fmt("%.2f", m.rms_distortion_px)
            << " px, max " << fmt("%.2f", m.max_distortion_px) << " px, " << m.artifact_lines
            << " jitter lines\n";
  std::cout << "  refocus      " << m.adjustments << " adjustments, Z up to "
            << fmt("%.2f", m.max_z_speed_mm_s) << " mm/s\n";
  if (m.paused_lines > 0 || m.pause_time_s > 0) {
    std::cout << "  pauses       " << fmt("%.1f", m.pause_time_s)
              << " s stopped for Z at steps and backing up; " << m.paused_lines
              << " lines over ground already scanned (marked in lines.csv, not in the cube or the "
              << "figures above)\n";
  }
  std::cout << "  time         " << fmt("%.1f", result.sim_time_s) << " s simulated in "
            << fmt("%.2f", wall_s) << " s\n";
  for (const auto& d : result.diagnostics) {
    if (const WarningEvent* w = d.warning(); w && !d.text.empty()) {
      std::cerr << "linefocus: warning: t = " << fmt("%.1f", w->t_s) << " s: " << d.text << "\n";
    }
  }
}

void print_oracle_summary(const OracleRunSummary& oracle) {
  const auto& r = oracle.replayed;
  std::cout << "  oracle       " << oracle.moves << " moves planned for " << oracle.planned_lines
            << " lines: " << oracle.out_of_dof_planned << " out of DOF planned, "
            << r.out_of_dof_lines << " replayed; " << r.jitter_lines << " jitter lines replayed"
            << (oracle.vibration_replans > 0
                    ? " after " + std::to_string(oracle.vibration_replans) + " re-plans"
                    : std::string())
            << "\n";
}

int run_scan(const ScanOptions& opt) {
  if (opt.help_keys) {
    print_config_keys();
    return 0;
  }
  PreparedScan p = prepare_scan(opt);
  RunConfig& cfg = p.cfg;
  const std::filesystem::path out = run_folder_path(opt.run, p.run_name);
  if (cfg.sim.render_cube && cfg.rig.camera.bands == kDefaultRunBands) {
    std::cerr << "linefocus: the cube has " << kDefaultRunBands << " of the camera's 160 bands "
              << "to stay small; --set camera.bands=160 gives the full cube (4x the size)\n";
  }
  for (const auto& w : p.calibration_warnings) std::cerr << "linefocus: warning: " << w << "\n";

  RunFolder folder(out, opt.run.force);
  SimRunSpec spec;
  spec.controller = opt.run.controller;
  spec.oracle = p.oracle_opts;
  spec.description = "linefocus simulated scan of " + p.scene.name;
  spec.info = {p.scene.name, p.controller_name, cfg.speed, cfg.sim.seed};
  // Sharpness renders the focus band twice per line; with --no-cube the scan stays a fast
  // metrics-only run (use `linefocus compare` for sharpness without a cube).
  spec.measure_sharpness = cfg.sim.render_cube;
  spec.write_focus_band = cfg.sim.render_cube;
  if (opt.initial_focus) spec.initial_focus = focus_sweep_for(cfg.rig.camera);
  ProgressBar bar("scan " + p.run_name);
  const SimRunOutcome run = run_sim(p.scene, cfg, spec, folder, [&](ControllerState s, double f) {
    bar.update(std::string(to_string(s)), f);
  });
  bar.update(std::string(to_string(run.result.final_state)), 1.0);
  bar.finish();
  if (run.focus) print_initial_focus(*run.focus);
  if (!run.done()) {
    std::cerr << "linefocus: scan failed: " << run.result.end_reason << " (partial run kept in "
              << folder.work_path().string() << ")\n";
    return 1;
  }
  folder.commit();
  print_summary(p, run.result, run.metrics, run.wall_s);
  if (run.oracle) print_oracle_summary(*run.oracle);
  std::cout << "  run folder   " << folder.final_path().string() << "\n";
  if (opt.plots) return run_plot_script("plot_run.py", folder.final_path()) ? 0 : 1;
  return 0;
}

}  // namespace

Command add_scan_command(CLI::App& root) {
  auto opt = std::make_shared<ScanOptions>();
  CLI::App& app = add_command(root, "scan",
                              "simulate a scan on the digital twin (default scene: "
                              "scenes/lego.yaml)",
                              scan_help());
  add_scan_options(app, *opt);
  return {&app, [opt] { return run_scan(*opt); }};
}

}  // namespace lf::app
