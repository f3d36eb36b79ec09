#include "run_config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "lf/core/input_error.h"
#include "lf/log/event_format.h"
#include "lf/sim/scan_run.h"

namespace lf::app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void stage_keys(std::vector<ConfigKey>& keys, const std::string& prefix, sim::StageParams& s) {
  keys.push_back({prefix + "counts_per_mm", &s.counts_per_mm, 1, 1e6, false, "true counts per mm"});
  keys.push_back({prefix + "speed_gain_counts_per_s", &s.speed_gain_counts_per_s, 0, 1e6, true,
                  "counts/s per speed-setting unit"});
  keys.push_back({prefix + "speed_offset_counts_per_s", &s.speed_offset_counts_per_s, -1e6, 1e6,
                  false, "counts/s at setting 0"});
  keys.push_back({prefix + "max_speed_mm_s", &s.max_speed_mm_s, 0, 1000, true, "speed cap"});
  keys.push_back({prefix + "accel_mm_s2", &s.accel_mm_s2, 0, 1e5, true, "acceleration"});
  keys.push_back({prefix + "decel_mm_s2", &s.decel_mm_s2, 0, 1e5, true, "deceleration"});
  keys.push_back({prefix + "pause_s", &s.pause_s, 0, 10, false,
                  "pause when a new command arrives during a move"});
  keys.push_back({prefix + "slip_above_setting", &s.slip_above_setting, 1, 1e6, false,
                  "speed setting above which the motor loses counts"});
  keys.push_back({prefix + "slip_fraction", &s.slip_fraction, 0, 1, false,
                  "fraction of travel lost above that setting"});
  keys.push_back({prefix + "microstep_max_setting", &s.microstep_max_setting, 0, 1e6, false,
                  "highest setting in 1/8-step mode"});
}

bool parse_double(const std::string& text, double& out) {
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

}  // namespace

std::vector<ConfigKey> config_keys(RunConfig& cfg) {
  std::vector<ConfigKey> k;
  auto& cam = cfg.rig.camera;
  k.push_back({"camera.pixels", &cam.pixels, 1, 16384, false, "spatial pixels per line"});
  k.push_back({"camera.bands", &cam.bands, 1, 1024, false, "spectral bands"});
  k.push_back({"camera.band_binning", &cam.band_binning, 1, 1024, false,
               "adjacent bands averaged into one in the written cube"});
  k.push_back({"camera.wavelength_min_nm", &cam.wavelength_min_nm, 200, 3000, false, "first band"});
  k.push_back({"camera.wavelength_max_nm", &cam.wavelength_max_nm, 200, 3000, false, "last band"});
  k.push_back({"camera.gsd_mm", &cam.gsd_mm, 0.001, 10, false, "pixel footprint across the line"});
  // 1 kHz: above any push-broom camera of this class; shorter only fills the disk with lines.
  k.push_back(
      {"camera.frame_period_s", &cam.frame_period_s, 0.001, 10, false, "time between lines"});
  k.push_back({"camera.dof_mm", &cam.dof_mm, 0, 100, true, "depth of field either side of focus"});
  k.push_back({"camera.sigma0_px", &cam.sigma0_px, 0, 100, true, "in-focus blur (Gaussian sigma)"});
  k.push_back({"camera.read_noise_dn", &cam.read_noise_dn, 0, 65535, false, "read noise"});
  k.push_back({"camera.dark_offset_dn", &cam.dark_offset_dn, 0, 65535, false,
               "dark current over one exposure (adds its shot noise)"});
  k.push_back({"camera.signal_dn_at_white", &cam.signal_dn_at_white, 0, 65535, true,
               "mean DN of a white target"});
  k.push_back({"camera.focus_distance_mm", &cam.focus_distance_mm, 1, 1e5, false,
               "camera to focal plane"});
  auto& rig = cfg.rig;
  k.push_back({"rig.laser.tilt_deg", &rig.laser.tilt_deg, 0, 60, false, "beam tilt from vertical"});
  k.push_back({"rig.laser.offset_mm", &rig.laser.offset_mm, 0, 200, false,
               "true laser-to-FOV distance at the focal plane"});
  k.push_back({"rig.laser.standoff_mm", &rig.laser.standoff_mm, 60, 260, false,
               "reading with the surface at the focal plane"});
  k.push_back({"rig.laser.noise_mm", &rig.laser.noise_mm, 0, 50, false, "raw white noise (1 sigma)"});
  k.push_back({"rig.laser.average_count", &rig.laser.average_count, 1, 4096, false,
               "sensor moving average (raw samples)"});
  k.push_back({"rig.laser.raw_rate_hz", &rig.laser.raw_rate_hz, 1, 100000, false, "raw rate"});
  k.push_back({"rig.laser.latency_s", &rig.laser.latency_s, 0, 1, false, "sensor to application"});
  k.push_back({"rig.laser.correlated_noise_mm", &rig.laser.correlated_noise_mm, 0, 50, false,
               "correlated (AR(1)) noise, 1 sigma"});
  k.push_back({"rig.laser.correlated_noise_time_s", &rig.laser.correlated_noise_time_s, 1e-4, 10,
               false, "correlation time of that noise"});
  k.push_back({"rig.laser.linearity_mm", &rig.laser.linearity_mm, 0, 10, false,
               "amplitude of the fixed linearity error"});
  k.push_back({"rig.laser.triangulation_deg", &rig.laser.triangulation_deg, 1, 80, false,
               "angle between beam and receiver"});
  k.push_back({"rig.laser.spot_diameter_start_mm", &rig.laser.spot_diameter_start_mm, 0.01, 20,
               false, "spot 1/e^2 diameter at the range start"});
  k.push_back({"rig.laser.spot_diameter_end_mm", &rig.laser.spot_diameter_end_mm, 0.01, 20, false,
               "spot 1/e^2 diameter at the range end"});
  k.push_back({"rig.laser.min_return", &rig.laser.min_return, 0, 1, false,
               "weakest relative return that still reads"});
  k.push_back({"rig.laser.saturation", &rig.laser.saturation, 0, 1e6, true,
               "specular and lamp light that saturates"});
  k.push_back({"rig.laser.specular_gain", &rig.laser.specular_gain, 0, 1e6, false,
               "light a fully specular patch sends back"});
  k.push_back({"rig.laser.footprint_rate_hz", &rig.laser.footprint_rate_hz, 1, 100000, false,
               "spot evaluations per second"});
  stage_keys(k, "rig.x.", rig.x);
  stage_keys(k, "rig.z.", rig.z);
  k.push_back({"rig.vibration.frequency_hz", &rig.vibration.frequency_hz, 0.1, 1000, false,
               "camera rocking mode"});
  k.push_back({"rig.vibration.damping", &rig.vibration.damping, 1e-4, 2, false, "its damping ratio"});
  k.push_back({"rig.vibration.accel_gain", &rig.vibration.accel_gain, 0, 1e4, false,
               "line of sight per quasi-static stage deflection"});
  k.push_back({"rig.vibration.ripple_gain", &rig.vibration.ripple_gain, 0, 1e4, false,
               "full-step ripple excitation per mm/s above the threshold"});
  k.push_back({"rig.vibration.ripple_speed_mm_s", &rig.vibration.ripple_speed_mm_s, 0, 100, false,
               "Z speed above which full-step ripple shakes the camera"});
  k.push_back({"rig.vibration.ripple_phase_deg", &rig.vibration.ripple_phase_deg, 0, 360, false,
               "step ripple's phase against the rocking at t = 0 (arbitrary)"});
  k.push_back({"rig.timing.command_latency_s", &rig.timing.command_latency_s, 0, 1, false,
               "controller to stage"});
  k.push_back({"rig.timing.tick_jitter_s", &rig.timing.tick_jitter_s, 0, 1, false,
               "timer ticks fire up to this late"});
  k.push_back({"rig.focus_offset_mm", &rig.focus_offset_mm, -50, 50, false,
               "focal plane above the surface at the start"});
  auto& c = cfg.controller;
  k.push_back({"controller.refocus_period_mm", &c.refocus_period_mm, 0, 100, true,
               "travel between refocus decisions"});
  k.push_back({"controller.deadband_mm", &c.deadband_mm, 0, 100, false, "smallest adjustment"});
  k.push_back({"controller.recommand_threshold_mm", &c.recommand_threshold_mm, 0, 100, false,
               "do not interrupt a move for a target this close"});
  k.push_back({"controller.tick_period_s", &c.tick_period_s, 0.001, 10, false, "control period"});
  k.push_back({"controller.scan_speed_setting", &c.scan_speed_setting, 1, 1000, false,
               "X speed setting during the scan"});
  k.push_back({"controller.scan_length_mm", &c.scan_length_mm, 0, 480, true,
               "scan length (default: the scene's)"});
  k.push_back({"controller.prerun_z_travel_counts", &c.prerun_z_travel_counts, 1, 1e6, false,
               "pre-run Z calibration move"});
  k.push_back({"controller.prerun_z_speed_setting", &c.prerun_z_speed_setting, 1, 1000, false,
               "pre-run Z speed setting"});
  k.push_back({"controller.speed_setting_min", &c.speed_setting_min, 1, 1000, false, ""});
  k.push_back({"controller.speed_setting_max", &c.speed_setting_max, 1, 1000, false, ""});
  k.push_back({"controller.z_low_counts", &c.z_low_counts, -1e12, 1e12, false,
               "lowest Z position the controller may command (Z safe range)"});
  k.push_back({"controller.z_high_counts", &c.z_high_counts, -1e12, 1e12, false,
               "highest Z position the controller may command"});
  k.push_back({"controller.dof_mm", &c.dof_mm, 0, 100, true,
               "depth of field the planned policies keep the surface in (+-)"});
  k.push_back({"controller.max_vibration_px", &c.max_vibration_px, 0, 1e12, false,
               "planned policies: largest camera shake a move may cause"});
  k.push_back({"controller.vibration.frequency_hz", &c.vibration.frequency_hz, 0.1, 1000, false,
               "believed camera rocking mode (the planned policies' forecast)"});
  k.push_back({"controller.vibration.damping", &c.vibration.damping, 1e-4, 2, false, ""});
  k.push_back({"controller.vibration.accel_gain", &c.vibration.accel_gain, 0, 1e4, false, ""});
  k.push_back({"controller.vibration.ripple_gain", &c.vibration.ripple_gain, 0, 1e4, false, ""});
  k.push_back({"controller.vibration.ripple_speed_mm_s", &c.vibration.ripple_speed_mm_s, 0, 100,
               false, ""});
  k.push_back({"controller.camera_gsd_mm", &c.camera_gsd_mm, 0, 100, true,
               "believed camera pixel at the object (shake in pixels)"});
  auto& cal = c.calibration;
  k.push_back({"calibration.x_counts_per_mm", &cal.x_counts_per_mm, 1, 1e6, false,
               "believed X counts per mm"});
  k.push_back({"calibration.laser_offset_mm", &cal.laser_offset_mm, 0, 200, false,
               "believed laser-to-FOV distance"});
  k.push_back({"calibration.z_velocity_a", &cal.z_velocity_a, -1e6, 1e6, false,
               "velocity law: setting = a + b * counts/s"});
  k.push_back({"calibration.z_velocity_b", &cal.z_velocity_b, 0, 1e6, true, ""});
  k.push_back({"calibration.laser_tilt_deg", &cal.laser_tilt_deg, 0, 60, false,
               "believed beam tilt (0: no tilt correction, the thesis)"});
  k.push_back({"calibration.z_counts_per_mm", &cal.z_counts_per_mm, 0, 1e6, false,
               "believed Z counts per mm of height, which checks the pre-run's and replaces it "
               "when far off (0: the thesis's flat-table 1555 per laser mm checks it, warning "
               "only)"});
  k.push_back({"calibration.laser_delay_s", &cal.laser_delay_s, 0, 1, false,
               "laser reading measured this long before its sample time (0: none)"});
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    k.push_back({"calibration.z_speed.setting_" + std::to_string(kZSpeedSettings[i]) +
                     "_counts_per_s",
                 &cal.z_speed_counts_per_s[i], 0, 1e6, false,
                 i == 0 ? "Z motion model: cruise speed per setting (all 0: the law above)" : ""});
  }
  k.push_back({"calibration.z_microstep_max_setting", &cal.z_microstep_max_setting, 0, 1e6, false,
               "highest setting in 1/8-step mode"});
  k.push_back({"calibration.z_accel_counts_per_s2", &cal.z_accel_counts_per_s2, 0, 1e9, false,
               "Z acceleration (0: instantaneous)"});
  k.push_back({"calibration.z_decel_counts_per_s2", &cal.z_decel_counts_per_s2, 0, 1e9, false,
               "Z deceleration (0: instantaneous)"});
  k.push_back({"calibration.z_latency_s", &cal.z_latency_s, 0, 1, false, "Z command to motion"});
  k.push_back({"calibration.z_pause_s", &cal.z_pause_s, 0, 10, false,
               "Z pause on a command during a move"});
  k.push_back({"calibration.x_decel_mm_s2", &cal.x_decel_mm_s2, 0, 1e6, true,
               "X deceleration (the run-on after a stop)"});
  k.push_back({"sim.dt_s", &cfg.sim.dt_s, 1e-6, 0.01, false, "simulation time step"});
  k.push_back({"sim.seed", &cfg.sim.seed, 0, 1.8e19, false, "random seed"});
  k.push_back({"sim.max_time_s", &cfg.sim.max_time_s, 1, 1e6, false, "simulated-time limit"});
  return k;
}

std::optional<std::string> value_problem(const ConfigKey& k, double v) {
  if (!std::isfinite(v)) return "not a finite number";
  const bool low = k.min_exclusive ? !(v > k.min) : !(v >= k.min);
  if (low || v > k.max) {
    std::ostringstream os;
    os << "out of range, must be " << (k.min_exclusive ? "> " : ">= ") << k.min
       << " and <= " << k.max;
    return os.str();
  }
  if (!std::holds_alternative<double*>(k.target) && v != std::floor(v)) {
    return "must be a whole number";
  }
  return std::nullopt;
}

void store_value(const ConfigKey& k, double v) {
  std::visit([&](auto* p) { *p = static_cast<std::remove_pointer_t<decltype(p)>>(v); }, k.target);
}

void apply_setting(RunConfig& cfg, const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(origin + " '" + assignment + "': expected key=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  if (key == kPolicyKey) {
    cfg.controller.policy = parse_focus_policy(text);
    return;
  }
  for (auto& k : config_keys(cfg)) {
    if (k.key != key) continue;
    double v = 0;
    if (!parse_double(text, v)) {
      throw InputError(origin + " " + key + "='" + text + "': not a number");
    }
    if (const auto problem = value_problem(k, v)) {
      throw InputError(origin + " " + key + "=" + text + ": " + *problem);
    }
    store_value(k, v);
    return;
  }
  throw InputError(origin + " " + key + ": unknown config key (see 'linefocus scan --help-keys')");
}

std::optional<ConfigConflict> config_conflict(const RunConfig& cfg) {
  auto value = [](double v) { return format_number(v); };
  const auto& cam = cfg.rig.camera;
  if (!(cam.wavelength_max_nm > cam.wavelength_min_nm)) {
    return ConfigConflict{"camera.wavelength_max_nm",
                          "camera.wavelength_max_nm (" + value(cam.wavelength_max_nm) +
                              ") must be above camera.wavelength_min_nm (" +
                              value(cam.wavelength_min_nm) + ")"};
  }
  if (cam.band_binning > cam.bands) {
    return ConfigConflict{"camera.band_binning",
                          "camera.band_binning (" + std::to_string(cam.band_binning) +
                              ") must not exceed camera.bands (" + std::to_string(cam.bands) +
                              "): the cube would hold no band"};
  }
  const auto& c = cfg.controller;
  if (!(c.z_low_counts < c.z_high_counts)) {
    return ConfigConflict{"controller.z_low_counts",
                          "controller.z_low_counts (" + std::to_string(c.z_low_counts) +
                              ") must be below controller.z_high_counts (" +
                              std::to_string(c.z_high_counts) + ")"};
  }
  if (c.speed_setting_min > c.speed_setting_max) {
    return ConfigConflict{"controller.speed_setting_max",
                          "controller.speed_setting_max (" + std::to_string(c.speed_setting_max) +
                              ") must not be below controller.speed_setting_min (" +
                              std::to_string(c.speed_setting_min) + ")"};
  }
  // A higher setting drives the stage faster within one step mode (the 8SMC1 switches from 1/8
  // to full steps above z_microstep_max_setting, where the speed may jump either way).
  const auto& cal = c.calibration;
  std::optional<std::size_t> previous[2];
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    if (!(cal.z_speed_counts_per_s[i] > 0)) continue;
    const int mode = kZSpeedSettings[i] <= cal.z_microstep_max_setting ? 0 : 1;
    if (previous[mode] &&
        !(cal.z_speed_counts_per_s[i] > cal.z_speed_counts_per_s[*previous[mode]])) {
      auto key = [](std::size_t j) {
        return "calibration.z_speed.setting_" + std::to_string(kZSpeedSettings[j]) +
               "_counts_per_s";
      };
      return ConfigConflict{key(i), key(i) + " (" + value(cal.z_speed_counts_per_s[i]) +
                                        ") must be above " + key(*previous[mode]) + " (" +
                                        value(cal.z_speed_counts_per_s[*previous[mode]]) +
                                        "): a higher setting moves Z faster"};
    }
    previous[mode] = i;
  }
  return std::nullopt;
}

void check_config(const RunConfig& cfg) {
  if (const auto conflict = config_conflict(cfg)) throw InputError(conflict->problem);
}

void apply_speed_preset(RunConfig& cfg, const std::string& speed) {
  if (speed == "normal" || speed == "high") {
    sim::apply_scan_speed(speed == "high", cfg.controller, cfg.rig);
  } else {
    throw InputError("--speed " + speed + ": unknown speed (known: normal, high)");
  }
  cfg.speed = speed;
}

std::string resolved_config_yaml(RunConfig& cfg) {
  // Nested maps from dotted keys, in table order.
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "scene" << YAML::Value << cfg.scene_path;
  out << YAML::Key << "speed" << YAML::Value << cfg.speed;
  out << YAML::Key << "controller_policy" << YAML::Value
      << std::string(to_string(cfg.controller.policy));
  if (!cfg.calibration_file.empty()) {
    out << YAML::Key << "calibration_file" << YAML::Value << cfg.calibration_file;
    out << YAML::Key << "calibration_status" << YAML::Value << cfg.calibration_status;
  }
  std::vector<std::string> open;
  for (auto& k : config_keys(cfg)) {
    std::vector<std::string> parts;
    std::stringstream ss(k.key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    const std::string leaf = parts.back();
    parts.pop_back();
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    while (open.size() > common) {
      out << YAML::EndMap;
      open.pop_back();
    }
    while (open.size() < parts.size()) {
      out << YAML::Key << parts[open.size()] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[open.size()]);
    }
    out << YAML::Key << leaf << YAML::Value;
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) {
            out << format_number(*p);
          } else {
            out << std::to_string(*p);
          }
        },
        k.target);
  }
  while (!open.empty()) {
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lf::app
