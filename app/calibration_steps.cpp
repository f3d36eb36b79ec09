#include "calibration_steps.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "cli_args.h"
#include "lf/core/laser_offset_calibration.h"
#include "lf/core/tilt_calibration.h"
#include "lf/core/x_counts_calibration.h"
#include "lf/core/z_velocity_calibration.h"

namespace lf::app {
namespace {

/// The twin's true value of a calibrated quantity, where there is a twin.
std::optional<double> truth_of(const CalibrationContext& s, double sim::CalibrationTruth::*value) {
  if (!s.truth) return std::nullopt;
  return (*s.truth).*value;
}

/// One result: value +- uncertainty, and on the twin its true value and the difference.
void print_value(const char* label, const Estimate& e, const char* unit, const char* f,
                 std::optional<double> truth, const char* diff_f, bool relative) {
  std::cout << "    " << label << " " << fmt(f, e.value) << " +- " << fmt(f, e.uncertainty) << " "
            << unit;
  if (truth) {
    const double diff = relative ? 100 * (e.value / *truth - 1) : e.value - *truth;
    std::cout << "   true " << fmt(f, *truth) << " (" << fmt(diff_f, diff)
              << (relative ? " %" : std::string(" ") + unit) << ")";
  }
  std::cout << "\n";
}

void calibrate_x(CalibrationContext& s) {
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
  print_value("X counts/mm  ", e.counts_per_mm, "counts/mm", "%.3f",
              truth_of(s, &sim::CalibrationTruth::x_counts_per_mm), "%+.3f", true);
  std::cout << (e.reflectance_ratio
                    ? "    shadowed end placed for a top/table reflectance ratio of " +
                          fmt("%.2f", *e.reflectance_ratio) + "\n"
                    : std::string("    shadowed end placed half-way up its step (top and table "
                                  "taken to reflect alike)\n"));
}

void calibrate_laser_offset(CalibrationContext& s) {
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
  print_value("laser-to-FOV ", e.offset_mm, "mm", "%.4f",
              truth_of(s, &sim::CalibrationTruth::laser_offset_mm), "%+.4f", false);
  print_value("laser delay  ", e.residual_delay_s, "s", "%.4f",
              truth_of(s, &sim::CalibrationTruth::laser_delay_s), "%+.4f", false);
}

void calibrate_tilt(CalibrationContext& s) {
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
  print_value("laser tilt   ", e.tilt_deg, "deg", "%.3f",
              truth_of(s, &sim::CalibrationTruth::laser_tilt_deg), "%+.3f", false);
  print_value("Z counts/mm  ", e.z_counts_per_mm, "counts/mm", "%.1f",
              truth_of(s, &sim::CalibrationTruth::z_counts_per_mm), "%+.2f", true);
}

void calibrate_z_velocity(CalibrationContext& s) {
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
      if (!s.truth) continue;
      worst_speed = std::max(
          worst_speed, std::abs(point.counts_per_s.value / s.truth->z_speed_counts_per_s[i] - 1));
    }
  }
  z.accel_counts_per_s2 = e.accel_counts_per_s2;
  z.decel_counts_per_s2 = e.decel_counts_per_s2;
  z.latency_s = e.latency_s;
  z.pause_s = e.pause_s;
  s.file.z_velocity = z;
  if (s.truth) {
    std::cout << "    Z speed       settings 100-1000: worst " << fmt("%.3f", 100 * worst_speed)
              << " % from true\n";
  }
  print_value("Z accel      ", e.accel_counts_per_s2, "counts/s^2", "%.0f",
              truth_of(s, &sim::CalibrationTruth::z_accel_counts_per_s2), "%+.2f", true);
  print_value("Z decel      ", e.decel_counts_per_s2, "counts/s^2", "%.0f",
              truth_of(s, &sim::CalibrationTruth::z_decel_counts_per_s2), "%+.2f", true);
  print_value("Z latency    ", e.latency_s, "s", "%.4f",
              truth_of(s, &sim::CalibrationTruth::z_latency_s), "%+.4f", false);
  print_value("Z pause      ", e.pause_s, "s", "%.4f",
              truth_of(s, &sim::CalibrationTruth::z_pause_s), "%+.4f", false);
  if (!s.truth) return;
  double worst_move = 0;
  for (std::int64_t setting = 100; setting <= 1000; setting += 50) {
    for (double mm : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
      const double truth = sim::true_z_move_s(s.cfg.rig, mm, setting);
      const double predicted = e.model.profile_s(mm * s.truth->z_counts_per_mm, setting);
      worst_move = std::max(worst_move, std::abs(predicted / truth - 1));
    }
  }
  std::cout << "    Z move time   0.5-20 mm at settings 100-1000: worst "
            << fmt("%.3f", 100 * worst_move) << " % from true\n";
}

}  // namespace

std::string default_calibration_scene(const std::string& what) {
  const std::string dir = std::string(LF_SOURCE_DIR) + "/scenes/";
  if (what == "laser-offset") return dir + "laser_offset_block.yaml";
  if (what == "z-velocity") return dir + "flat.yaml";
  return dir + "gauge_block.yaml";
}

void check_calibration_name(const std::string& what) {
  if (what.empty()) {
    throw InputError(
        "calibrate: say what to calibrate (x-steps, laser-offset, tilt, z-velocity, all)");
  }
  for (const char* known : {"x-steps", "laser-offset", "tilt", "z-velocity", "all"}) {
    if (what == known) return;
  }
  throw InputError("calibrate " + what +
                   ": unknown calibration (known: x-steps, laser-offset, tilt, z-velocity, all)");
}

void run_calibrations(const std::string& what, CalibrationContext& s) {
  const bool all = what == "all";
  if (all || what == "x-steps") calibrate_x(s);
  if (all || what == "laser-offset") calibrate_laser_offset(s);
  if (all || what == "tilt") calibrate_tilt(s);
  if (all || what == "z-velocity") calibrate_z_velocity(s);
}

int save_calibrations(const CalibrationFile& file, const std::string& path, bool no_save) {
  // What would be saved must read back: a scan refuses the file otherwise.
  if (const auto problem = calibration_problem(file)) {
    std::cerr << "linefocus: calibration failed: " << *problem << " ("
              << (no_save ? "--no-save" : "not saved to " + path) << ")\n";
    return 1;
  }
  if (no_save) {
    std::cout << "  not saved (--no-save)\n";
  } else {
    write_calibration_file(path, file);
    std::cout << "  saved to " << path << "\n";
  }
  return 0;
}

}  // namespace lf::app
