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
#include "cli_args.h"
#include "cli_options.h"
#include "lf/core/input_error.h"
#include "lf/core/laser_offset_calibration.h"
#include "lf/core/tilt_calibration.h"
#include "lf/core/x_counts_calibration.h"
#include "lf/core/z_velocity_calibration.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_log_writer.h"
#include "lf/sim/calibration_truth.h"
#include "lf/sim/scene.h"
#include "run_calibration.h"
#include "run_config.h"
#include "run_folder.h"

namespace lf::app {
namespace {

// The block x-steps sweeps: the laser's 2.1 mm spot blurs the ends of a shorter one into one
// climb; a longer one, with the 15 mm back-off and margin either side, leaves the X stage's
// 490 mm travel.
constexpr double kMinBlockLengthMm = 5.0;
constexpr double kMaxBlockLengthMm = 400.0;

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

std::string default_scene(const std::string& what) {
  const std::string dir = std::string(LF_SOURCE_DIR) + "/scenes/";
  if (what == "laser-offset") return dir + "laser_offset_block.yaml";
  if (what == "z-velocity") return dir + "flat.yaml";
  return dir + "gauge_block.yaml";
}

/// Everything one `calibrate` invocation shares: the twin, the file being updated.
struct CalibrationRun {
  RunConfig cfg;
  std::string rig;
  sim::CalibrationTruth truth;
  CalibrationFile file;
  std::optional<std::string> scene_override;
  double length_mm = 50.0;
  std::filesystem::path logs_dir;  ///< each procedure's event log in a folder of its own here

  CalibrationProvenance provenance(const std::string& method) const {
    return {method, utc_date(std::chrono::system_clock::now()), rig};
  }
  double x_counts_per_mm() const {
    return file.x_counts_per_mm ? file.x_counts_per_mm->estimate.value
                                : cfg.controller.calibration.x_counts_per_mm;
  }
  double x_counts_per_mm_uncertainty() const {
    return file.x_counts_per_mm ? file.x_counts_per_mm->estimate.uncertainty : 0.0;
  }
  double laser_delay_s() const {
    return file.laser_delay_s ? file.laser_delay_s->estimate.value : 0.0;
  }
  /// Runs the procedure on its scene into its log folder (logs_dir/<what>, a .partial one if it
  /// fails); throws std::runtime_error with the procedure's reason.
  void run(const ProcedureConfig& config, Controller& procedure, const std::string& label) const {
    const std::string what(procedure_name(config));
    const std::string path = scene_override ? *scene_override : default_scene(what);
    const sim::Scene scene = sim::load_scene(path);
    RunFolder folder(logs_dir / what, false);
    RunConfig recorded = cfg;
    recorded.scene_path = path;
    write_file_atomically(folder.file("config.yaml"),
                          resolved_config_yaml(recorded) + procedure_config_yaml(config));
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

void print_value(const char* label, const Estimate& e, const char* unit, const char* f,
                 double truth, const char* diff_f, bool relative) {
  const double diff = relative ? 100 * (e.value / truth - 1) : e.value - truth;
  std::cout << "    " << label << " " << fmt(f, e.value) << " +- " << fmt(f, e.uncertainty) << " "
            << unit << "   true " << fmt(f, truth) << " (" << fmt(diff_f, diff)
            << (relative ? " %" : std::string(" ") + unit) << ")\n";
}

void calibrate_x(CalibrationRun& s) {
  if (!s.file.x_counts_per_mm) {
    std::cerr << "linefocus: note: planning the X sweep with " << fmt("%.1f", s.x_counts_per_mm())
              << " counts/mm (no X calibration yet)\n";
  }
  XCountsCalibrationConfig c;
  c.block_length_mm = s.length_mm;
  c.planning_counts_per_mm = s.x_counts_per_mm();
  XCountsCalibration p(c);
  s.run(c, p, "x-steps: sweeping a " + fmt("%g", s.length_mm) + " mm block both ways");
  const XCountsEstimate& e = *p.result();
  s.file.x_counts_per_mm = CalibrationEntry{
      e.counts_per_mm,
      s.provenance("block of " + fmt("%g", s.length_mm) + " mm swept both ways at setting " +
                   std::to_string(c.sweep_speed_setting) + ", ends located to sub-sample" +
                   (e.reflectance_ratio
                        ? ", the shadowed one with a top/table reflectance ratio of " +
                              fmt("%.2f", *e.reflectance_ratio) + " fitted"
                        : ", the shadowed one half-way up its step") +
                   (e.lit_wall_hidden ? " (far wall hidden: coarser)" : ""))};
  print_value("X counts/mm  ", e.counts_per_mm, "counts/mm", "%.3f", s.truth.x_counts_per_mm,
              "%+.3f", true);
  std::cout << (e.reflectance_ratio
                    ? "    shadowed end placed for a top/table reflectance ratio of " +
                          fmt("%.2f", *e.reflectance_ratio) + "\n"
                    : std::string("    shadowed end placed half-way up its step (top and table "
                                  "taken to reflect alike)\n"));
}

void calibrate_laser_offset(CalibrationRun& s) {
  LaserOffsetCalibrationConfig c;
  c.x_counts_per_mm = s.x_counts_per_mm();
  c.x_counts_per_mm_uncertainty = s.x_counts_per_mm_uncertainty();
  LaserOffsetCalibration p(c);
  s.run(c, p, "laser-offset: moving the spot back to the edge on the camera line");
  const LaserOffsetEstimate& e = *p.result();
  s.file.laser_offset_mm = CalibrationEntry{
      e.offset_mm, s.provenance("block edge on the camera line crossed both ways at setting " +
                                std::to_string(c.sweep_speed_setting))};
  s.file.laser_delay_s = CalibrationEntry{
      e.residual_delay_s, s.provenance("from the laser-to-FOV edge crossed both ways")};
  print_value("laser-to-FOV ", e.offset_mm, "mm", "%.4f", s.truth.laser_offset_mm, "%+.4f", false);
  print_value("laser delay  ", e.residual_delay_s, "s", "%.4f", s.truth.laser_delay_s, "%+.4f",
              false);
}

void calibrate_tilt(CalibrationRun& s) {
  TiltCalibrationConfig c;
  c.x_counts_per_mm = s.x_counts_per_mm();
  c.x_counts_per_mm_uncertainty = s.x_counts_per_mm_uncertainty();
  c.laser_delay_s = s.laser_delay_s();
  TiltCalibration p(c);
  s.run(c, p, "tilt: sweeping the block's near edge at two camera heights");
  const TiltEstimate& e = *p.result();
  s.file.laser_tilt_deg = CalibrationEntry{
      e.tilt_deg, s.provenance("block edge swept at two camera heights " +
                               std::to_string(c.raise_z_counts) + " counts apart")};
  s.file.z_counts_per_mm = CalibrationEntry{
      e.z_counts_per_mm, s.provenance("camera raised " + std::to_string(c.raise_z_counts) +
                                      " counts over a block, the reading's change through the "
                                      "tilted beam")};
  print_value("laser tilt   ", e.tilt_deg, "deg", "%.3f", s.truth.laser_tilt_deg, "%+.3f", false);
  print_value("Z counts/mm  ", e.z_counts_per_mm, "counts/mm", "%.1f", s.truth.z_counts_per_mm,
              "%+.2f", true);
}

void calibrate_z_velocity(CalibrationRun& s) {
  ZVelocityCalibrationConfig c;
  c.microstep_max_setting = s.cfg.controller.calibration.z_microstep_max_setting;
  ZVelocityCalibration p(c);
  s.run(c, p, "z-velocity: timing moves at settings 100-1000");
  const ZVelocityEstimate& e = *p.result();
  ZVelocityEntry z;
  z.provenance = s.provenance(
      "cruise fits at settings 100-1000 excluding the ramps; ramps from "
      "start delays and run-on; pause from a re-commanded move");
  z.microstep_max_setting = c.microstep_max_setting;
  double worst_speed = 0;
  for (const auto& point : e.speeds) {
    for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
      if (kZSpeedSettings[i] != point.setting) continue;
      z.speed_counts_per_s[i] = point.counts_per_s;
      worst_speed = std::max(
          worst_speed, std::abs(point.counts_per_s.value / s.truth.z_speed_counts_per_s[i] - 1));
    }
  }
  z.accel_counts_per_s2 = e.accel_counts_per_s2;
  z.decel_counts_per_s2 = e.decel_counts_per_s2;
  z.latency_s = e.latency_s;
  z.pause_s = e.pause_s;
  s.file.z_velocity = z;
  std::cout << "    Z speed       settings 100-1000: worst " << fmt("%.3f", 100 * worst_speed)
            << " % from true\n";
  print_value("Z accel      ", e.accel_counts_per_s2, "counts/s^2", "%.0f",
              s.truth.z_accel_counts_per_s2, "%+.2f", true);
  print_value("Z decel      ", e.decel_counts_per_s2, "counts/s^2", "%.0f",
              s.truth.z_decel_counts_per_s2, "%+.2f", true);
  print_value("Z latency    ", e.latency_s, "s", "%.4f", s.truth.z_latency_s, "%+.4f", false);
  print_value("Z pause      ", e.pause_s, "s", "%.4f", s.truth.z_pause_s, "%+.4f", false);
  double worst_move = 0;
  for (std::int64_t setting = 100; setting <= 1000; setting += 50) {
    for (double mm : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
      const double truth = sim::true_z_move_s(s.cfg.rig, mm, setting);
      const double predicted = e.model.profile_s(mm * s.truth.z_counts_per_mm, setting);
      worst_move = std::max(worst_move, std::abs(predicted / truth - 1));
    }
  }
  std::cout << "    Z move time   0.5-20 mm at settings 100-1000: worst "
            << fmt("%.3f", 100 * worst_move) << " % from true\n";
}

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
  const std::vector<std::string> known = {"x-steps", "laser-offset", "tilt", "z-velocity", "all"};
  if (opt.what.empty()) {
    throw InputError(
        "calibrate: say what to calibrate (x-steps, laser-offset, tilt, z-velocity, "
        "all)");
  }
  if (std::find(known.begin(), known.end(), opt.what) == known.end()) {
    throw InputError("calibrate " + opt.what +
                     ": unknown calibration (known: x-steps, laser-offset, tilt, z-velocity, all)");
  }
  if (opt.what == "all" && opt.scene_path) {
    throw InputError("calibrate all runs each calibration on its own scene: no SCENE argument");
  }
  CalibrationRun s;
  if (opt.seed) s.cfg.sim.seed = *opt.seed;
  for (const auto& setting : opt.settings) apply_setting(s.cfg, setting, "--set");
  check_config(s.cfg);
  if (opt.scene_path) sim::load_scene(*opt.scene_path);  // bad scene: usage error before any run
  s.scene_override = opt.scene_path;
  s.length_mm = opt.length_mm;
  s.rig = sim_rig_identity(s.cfg);
  s.truth = sim::calibration_truth(s.cfg.rig);
  s.logs_dir = opt.logs ? std::filesystem::path(*opt.logs) : first_free_name("runs/calibrate");
  std::filesystem::create_directories(s.logs_dir);
  const std::string path = opt.calibration ? *opt.calibration : default_calibration_path();
  if (std::filesystem::exists(path)) s.file = read_calibration_file(path);

  std::cout << "linefocus calibrate " << opt.what << ": simulated rig '" << s.rig << "' (seed "
            << s.cfg.sim.seed << ")\n";
  try {
    const bool all = opt.what == "all";
    if (all || opt.what == "x-steps") calibrate_x(s);
    if (all || opt.what == "laser-offset") calibrate_laser_offset(s);
    if (all || opt.what == "tilt") calibrate_tilt(s);
    if (all || opt.what == "z-velocity") calibrate_z_velocity(s);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    std::cerr << "linefocus: calibration failed: " << e.what() << "\n";
    return 1;
  }
  // What would be saved must read back: a scan refuses the file otherwise.
  if (const auto problem = calibration_problem(s.file)) {
    std::cerr << "linefocus: calibration failed: " << *problem << " ("
              << (opt.no_save ? "--no-save" : "not saved to " + path) << ")\n";
    return 1;
  }
  if (opt.no_save) {
    std::cout << "  not saved (--no-save)\n";
  } else {
    write_calibration_file(path, s.file);
    std::cout << "  saved to " << path << "\n";
  }
  return 0;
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
