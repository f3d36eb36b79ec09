#pragma once
// The table of every config key: its dotted name, the range its value must lie in, its help
// text and the RunConfig member it sets. One visitor walks it for everything a key is used for
// (--set, config.yaml, --help-keys, the calibration file's ranges, sweep's --vary, the rig's
// identity), so a key is added, renamed or re-ranged here and nowhere else.
#include <array>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "key_name.h"
#include "lf/log/event_format.h"
#include "run_config.h"

namespace lf::app {

/// What a key is: its name, the range its value must lie in and what it means.
struct KeySpec {
  std::string_view key;
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;  ///< value must be > min rather than >= min
  std::string_view help;
};

namespace config_keys_detail {

template <std::size_t... I>
constexpr std::array<std::string_view, sizeof...(I)> z_speed_keys(std::index_sequence<I...>) {
  return {joined_key<"calibration.z_speed.setting_", number_text<kZSpeedSettings[I]>(),
                     "_counts_per_s">...};
}

/// One stage's keys (the X and the Z stage have the same), named Prefix + the member's name.
template <KeyText Prefix, class Stage, class Visitor>
void visit_stage_keys(Stage& s, Visitor& v) {
  v(KeySpec{joined_key<Prefix, "counts_per_mm">, 1, 1e6, false, "true counts per mm"},
    s.counts_per_mm);
  v(KeySpec{joined_key<Prefix, "speed_gain_counts_per_s">, 0, 1e6, true,
            "counts/s per speed-setting unit"},
    s.speed_gain_counts_per_s);
  v(KeySpec{joined_key<Prefix, "speed_offset_counts_per_s">, -1e6, 1e6, false,
            "counts/s at setting 0"},
    s.speed_offset_counts_per_s);
  v(KeySpec{joined_key<Prefix, "max_speed_mm_s">, 0, 1000, true, "speed cap"}, s.max_speed_mm_s);
  v(KeySpec{joined_key<Prefix, "accel_mm_s2">, 0, 1e5, true, "acceleration"}, s.accel_mm_s2);
  v(KeySpec{joined_key<Prefix, "decel_mm_s2">, 0, 1e5, true, "deceleration"}, s.decel_mm_s2);
  v(KeySpec{joined_key<Prefix, "pause_s">, 0, 10, false,
            "pause when a new command arrives during a move"},
    s.pause_s);
  v(KeySpec{joined_key<Prefix, "slip_above_setting">, 1, 1e6, false,
            "speed setting above which the motor loses counts"},
    s.slip_above_setting);
  v(KeySpec{joined_key<Prefix, "slip_fraction">, 0, 1, false,
            "fraction of travel lost above that setting"},
    s.slip_fraction);
  v(KeySpec{joined_key<Prefix, "microstep_max_setting">, 0, 1e6, false,
            "highest setting in 1/8-step mode"},
    s.microstep_max_setting);
}

}  // namespace config_keys_detail

/// "calibration.z_speed.setting_<S>_counts_per_s" for each setting S of kZSpeedSettings.
inline constexpr auto kZSpeedKeys =
    config_keys_detail::z_speed_keys(std::make_index_sequence<kZSpeedSettings.size()>{});

/// Calls v(spec, field) for every key in table order (the order of --help-keys and config.yaml),
/// field being the double, int64_t, int or uint64_t member of cfg the key sets; const when cfg
/// is.
template <class Cfg, class Visitor>
requires std::same_as<std::remove_const_t<Cfg>, RunConfig>
void visit_config_keys(Cfg& cfg, Visitor&& v) {
  // The camera: the sensor, its optics and its noise.
  auto& cam = cfg.rig.camera;
  v(KeySpec{"camera.pixels", 1, 16384, false, "spatial pixels per line"}, cam.pixels);
  v(KeySpec{"camera.bands", 1, 1024, false, "spectral bands"}, cam.bands);
  v(KeySpec{"camera.band_binning", 1, 1024, false,
            "adjacent bands averaged into one in the written cube"},
    cam.band_binning);
  v(KeySpec{"camera.wavelength_min_nm", 200, 3000, false, "first band"}, cam.wavelength_min_nm);
  v(KeySpec{"camera.wavelength_max_nm", 200, 3000, false, "last band"}, cam.wavelength_max_nm);
  v(KeySpec{"camera.gsd_mm", 0.001, 10, false, "pixel footprint across the line"}, cam.gsd_mm);
  // 1 kHz: above any push-broom camera of this class; shorter only fills the disk with lines.
  v(KeySpec{"camera.frame_period_s", 0.001, 10, false, "time between lines"}, cam.frame_period_s);
  v(KeySpec{"camera.dof_mm", 0, 100, true, "depth of field either side of focus"}, cam.dof_mm);
  v(KeySpec{"camera.sigma0_px", 0, 100, true, "in-focus blur (Gaussian sigma)"}, cam.sigma0_px);
  v(KeySpec{"camera.read_noise_dn", 0, 65535, false, "read noise"}, cam.read_noise_dn);
  v(KeySpec{"camera.dark_offset_dn", 0, 65535, false,
            "dark current over one exposure (adds its shot noise)"},
    cam.dark_offset_dn);
  v(KeySpec{"camera.signal_dn_at_white", 0, 65535, true, "mean DN of a white target"},
    cam.signal_dn_at_white);
  v(KeySpec{"camera.focus_distance_mm", 1, 1e5, false, "camera to focal plane"},
    cam.focus_distance_mm);

  // The laser triangulation sensor: its mounting, its noise and its spot.
  auto& rig = cfg.rig;
  auto& laser = rig.laser;
  v(KeySpec{"rig.laser.tilt_deg", 0, 60, false, "beam tilt from vertical"}, laser.tilt_deg);
  v(KeySpec{"rig.laser.offset_mm", 0, 200, false, "true laser-to-FOV distance at the focal plane"},
    laser.offset_mm);
  v(KeySpec{"rig.laser.standoff_mm", 60, 260, false, "reading with the surface at the focal plane"},
    laser.standoff_mm);
  v(KeySpec{"rig.laser.noise_mm", 0, 50, false, "raw white noise (1 sigma)"}, laser.noise_mm);
  v(KeySpec{"rig.laser.average_count", 1, 4096, false, "sensor moving average (raw samples)"},
    laser.average_count);
  v(KeySpec{"rig.laser.raw_rate_hz", 1, 100000, false, "raw rate"}, laser.raw_rate_hz);
  v(KeySpec{"rig.laser.latency_s", 0, 1, false, "sensor to application"}, laser.latency_s);
  v(KeySpec{"rig.laser.correlated_noise_mm", 0, 50, false, "correlated (AR(1)) noise, 1 sigma"},
    laser.correlated_noise_mm);
  v(KeySpec{"rig.laser.correlated_noise_time_s", 1e-4, 10, false, "correlation time of that noise"},
    laser.correlated_noise_time_s);
  v(KeySpec{"rig.laser.linearity_mm", 0, 10, false, "amplitude of the fixed linearity error"},
    laser.linearity_mm);
  v(KeySpec{"rig.laser.triangulation_deg", 1, 80, false, "angle between beam and receiver"},
    laser.triangulation_deg);
  v(KeySpec{"rig.laser.spot_diameter_start_mm", 0.01, 20, false,
            "spot 1/e^2 diameter at the range start"},
    laser.spot_diameter_start_mm);
  v(KeySpec{"rig.laser.spot_diameter_end_mm", 0.01, 20, false,
            "spot 1/e^2 diameter at the range end"},
    laser.spot_diameter_end_mm);
  v(KeySpec{"rig.laser.min_return", 0, 1, false, "weakest relative return that still reads"},
    laser.min_return);
  v(KeySpec{"rig.laser.saturation", 0, 1e6, true, "specular and lamp light that saturates"},
    laser.saturation);
  v(KeySpec{"rig.laser.specular_gain", 0, 1e6, false, "light a fully specular patch sends back"},
    laser.specular_gain);
  v(KeySpec{"rig.laser.footprint_rate_hz", 1, 100000, false, "spot evaluations per second"},
    laser.footprint_rate_hz);

  // The stages' true motors: the same keys for X and Z.
  config_keys_detail::visit_stage_keys<"rig.x.">(rig.x, v);
  config_keys_detail::visit_stage_keys<"rig.z.">(rig.z, v);

  // The camera's rocking on its mount, and what excites it.
  auto& vib = rig.vibration;
  v(KeySpec{"rig.vibration.frequency_hz", 0.1, 1000, false, "camera rocking mode"},
    vib.frequency_hz);
  v(KeySpec{"rig.vibration.damping", 1e-4, 2, false, "its damping ratio"}, vib.damping);
  v(KeySpec{"rig.vibration.accel_gain", 0, 1e4, false,
            "line of sight per quasi-static stage deflection"},
    vib.accel_gain);
  v(KeySpec{"rig.vibration.ripple_gain", 0, 1e4, false,
            "full-step ripple excitation per mm/s above the threshold"},
    vib.ripple_gain);
  v(KeySpec{"rig.vibration.ripple_speed_mm_s", 0, 100, false,
            "Z speed above which full-step ripple shakes the camera"},
    vib.ripple_speed_mm_s);
  v(KeySpec{"rig.vibration.ripple_phase_deg", 0, 360, false,
            "step ripple's phase against the rocking at t = 0 (arbitrary)"},
    vib.ripple_phase_deg);

  // The rig's timing, and where the focal plane starts.
  v(KeySpec{"rig.timing.command_latency_s", 0, 1, false, "controller to stage"},
    rig.timing.command_latency_s);
  v(KeySpec{"rig.timing.tick_jitter_s", 0, 1, false, "timer ticks fire up to this late"},
    rig.timing.tick_jitter_s);
  v(KeySpec{"rig.focus_offset_mm", -50, 50, false, "focal plane above the surface at the start"},
    rig.focus_offset_mm);

  // The controller's configuration, and what the planned policies believe of the rig.
  auto& c = cfg.controller;
  v(KeySpec{"controller.refocus_period_mm", 0, 100, true, "travel between refocus decisions"},
    c.refocus_period_mm);
  v(KeySpec{"controller.deadband_mm", 0, 100, false, "smallest adjustment"}, c.deadband_mm);
  v(KeySpec{"controller.recommand_threshold_mm", 0, 100, false,
            "do not interrupt a move for a target this close"},
    c.recommand_threshold_mm);
  v(KeySpec{"controller.tick_period_s", 0.001, 10, false, "control period"}, c.tick_period_s);
  v(KeySpec{"controller.scan_speed_setting", 1, 1000, false, "X speed setting during the scan"},
    c.scan_speed_setting);
  v(KeySpec{"controller.scan_length_mm", 0, 480, true, "scan length (default: the scene's)"},
    c.scan_length_mm);
  v(KeySpec{"controller.prerun_z_travel_counts", 1, 1e6, false, "pre-run Z calibration move"},
    c.prerun_z_travel_counts);
  v(KeySpec{"controller.prerun_z_speed_setting", 1, 1000, false, "pre-run Z speed setting"},
    c.prerun_z_speed_setting);
  v(KeySpec{"controller.speed_setting_min", 1, 1000, false, ""}, c.speed_setting_min);
  v(KeySpec{"controller.speed_setting_max", 1, 1000, false, ""}, c.speed_setting_max);
  v(KeySpec{"controller.z_low_counts", -1e12, 1e12, false,
            "lowest Z position the controller may command (Z safe range)"},
    c.z_low_counts);
  v(KeySpec{"controller.z_high_counts", -1e12, 1e12, false,
            "highest Z position the controller may command"},
    c.z_high_counts);
  v(KeySpec{"controller.dof_mm", 0, 100, true,
            "depth of field the planned policies keep the surface in (+-)"},
    c.dof_mm);
  v(KeySpec{"controller.max_vibration_px", 0, 1e12, false,
            "planned policies: largest camera shake a move may cause"},
    c.max_vibration_px);
  v(KeySpec{"controller.vibration.frequency_hz", 0.1, 1000, false,
            "believed camera rocking mode (the planned policies' forecast)"},
    c.vibration.frequency_hz);
  v(KeySpec{"controller.vibration.damping", 1e-4, 2, false, ""}, c.vibration.damping);
  v(KeySpec{"controller.vibration.accel_gain", 0, 1e4, false, ""}, c.vibration.accel_gain);
  v(KeySpec{"controller.vibration.ripple_gain", 0, 1e4, false, ""}, c.vibration.ripple_gain);
  v(KeySpec{"controller.vibration.ripple_speed_mm_s", 0, 100, false, ""},
    c.vibration.ripple_speed_mm_s);
  v(KeySpec{"controller.camera_gsd_mm", 0, 100, true,
            "believed camera pixel at the object (shake in pixels)"},
    c.camera_gsd_mm);

  // The controller's calibrated beliefs: what the calibration file sets.
  auto& cal = c.calibration;
  v(KeySpec{"calibration.x_counts_per_mm", 1, 1e6, false, "believed X counts per mm"},
    cal.x_counts_per_mm);
  v(KeySpec{"calibration.laser_offset_mm", 0, 200, false, "believed laser-to-FOV distance"},
    cal.laser_offset_mm);
  v(KeySpec{"calibration.z_velocity_a", -1e6, 1e6, false,
            "velocity law: setting = a + b * counts/s"},
    cal.z_velocity_a);
  v(KeySpec{"calibration.z_velocity_b", 0, 1e6, true, ""}, cal.z_velocity_b);
  v(KeySpec{"calibration.laser_tilt_deg", 0, 60, false,
            "believed beam tilt (0: no tilt correction, the thesis)"},
    cal.laser_tilt_deg);
  v(KeySpec{"calibration.z_counts_per_mm", 0, 1e6, false,
            "believed Z counts per mm of height, which checks the pre-run's and replaces it "
            "when far off (0: the thesis's flat-table 1555 per laser mm checks it, warning "
            "only)"},
    cal.z_counts_per_mm);
  v(KeySpec{"calibration.laser_delay_s", 0, 1, false,
            "laser reading measured this long before its sample time (0: none)"},
    cal.laser_delay_s);
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    v(KeySpec{kZSpeedKeys[i], 0, 1e6, false,
              i == 0 ? "Z motion model: cruise speed per setting (all 0: the law above)" : ""},
      cal.z_speed_counts_per_s[i]);
  }
  v(KeySpec{"calibration.z_microstep_max_setting", 0, 1e6, false,
            "highest setting in 1/8-step mode"},
    cal.z_microstep_max_setting);
  v(KeySpec{"calibration.z_accel_counts_per_s2", 0, 1e9, false,
            "Z acceleration (0: instantaneous)"},
    cal.z_accel_counts_per_s2);
  v(KeySpec{"calibration.z_decel_counts_per_s2", 0, 1e9, false,
            "Z deceleration (0: instantaneous)"},
    cal.z_decel_counts_per_s2);
  v(KeySpec{"calibration.z_latency_s", 0, 1, false, "Z command to motion"}, cal.z_latency_s);
  v(KeySpec{"calibration.z_pause_s", 0, 10, false, "Z pause on a command during a move"},
    cal.z_pause_s);
  v(KeySpec{"calibration.x_decel_mm_s2", 0, 1e6, true, "X deceleration (the run-on after a stop)"},
    cal.x_decel_mm_s2);

  // The simulation itself.
  v(KeySpec{"sim.dt_s", 1e-6, 0.01, false, "simulation time step"}, cfg.sim.dt_s);
  v(KeySpec{"sim.seed", 0, 1.8e19, false, "random seed"}, cfg.sim.seed);
  v(KeySpec{"sim.max_time_s", 1, 1e6, false, "simulated-time limit"}, cfg.sim.max_time_s);
}

/// Calls f(spec, field) for the key named `key` only; false when no key has that name.
template <class Cfg, class F>
bool visit_config_key(Cfg& cfg, std::string_view key, F&& f) {
  bool found = false;
  visit_config_keys(cfg, [&](const KeySpec& spec, auto& field) {
    if (found || spec.key != key) return;
    found = true;
    f(spec, field);
  });
  return found;
}

namespace config_keys_detail {
std::optional<std::string> value_problem(const KeySpec& spec, double v, bool whole_number);
}

/// What is wrong with v as the value of the key spec describes, held in `field`: not finite, out
/// of the key's range, or not whole for an integer field; nullopt when v may be stored. The one
/// check every source of a key's value goes through (--set, a run's config.yaml, the
/// calibration file, calibrate's results).
template <class Field>
std::optional<std::string> value_problem(const KeySpec& spec, const Field& /*field*/, double v) {
  return config_keys_detail::value_problem(spec, v, std::is_integral_v<Field>);
}

/// Stores v, which value_problem accepted, in the key's field.
template <class Field>
void store_value(Field& field, double v) {
  field = static_cast<Field>(v);
}

/// A key's value as config.yaml writes it: a double as its shortest round-trip text, an integer
/// in full (a uint64_t seed does not survive a trip through double).
template <class Field>
std::string value_text(const Field& field) {
  if constexpr (std::is_floating_point_v<Field>) {
    return format_number(field);
  } else {
    return std::to_string(field);
  }
}

}  // namespace lf::app
