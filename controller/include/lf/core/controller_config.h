#pragma once
// Plain configuration of the scan controller: what it is told (procedure parameters) and what it
// believes about the rig (calibration results). The twin's true parameters live in sim/ and are
// never visible here.
#include <array>
#include <cstdint>

#include "lf/core/focus_policy.h"
#include "lf/core/vibration_model.h"
#include "lf/core/z_motion_model.h"

namespace lf {

/// What the controller believes about the rig. Until calibrations run, these are the thesis's
/// values (docs/thesis-method.md "Calibrations"; data/thesis-logs README for the fitted velocity
/// law).
struct CalibrationBelief {
  double x_counts_per_mm = 631.0;  ///< horizontal stage, automatic calibration
  double laser_offset_mm = 13.65;  ///< laser spot ahead of the camera line, along x
  /// Z velocity law: speed_setting = a + b * counts_per_s. The coefficients in force during the
  /// thesis's logged runs (fitted to all 81 testable refocus rows).
  double z_velocity_a = -22.1491;
  double z_velocity_b = 0.112218;

  // From the calibration procedures (lf/core/*_calibration.h). Each default is the thesis's
  // belief, under which the controller behaves exactly as without them.
  /// Beam tilt from vertical in the scan plane. 0: no correction of where a reading was taken
  /// (the spot sits (d - d_ref) * sin(tilt) nearer the camera when the surface is lower) nor of
  /// the pre-run's Z counts per mm on a sloped surface.
  double laser_tilt_deg = 0.0;
  /// Z counts per mm of height (the tilt calibration raises the camera over a block). The
  /// pre-run measures Z counts per mm of laser reading before every scan; far from what this
  /// gives through the tilted beam, the spot was on an edge, and this is used instead
  /// (steps_per_mm.h). 0: not calibrated, the thesis's flat-table pre-run value checks the
  /// pre-run, with a warning only.
  double z_counts_per_mm = 0.0;
  /// How long before its t_sample a reading was measured (the sensor's moving average). 0: a
  /// reading is tagged with the stage positions polled with it.
  double laser_delay_s = 0.0;
  /// Z cruise speed at the settings kZSpeedSettings; all 0: not calibrated, the velocity law
  /// above picks the speed (no ramps).
  std::array<double, 10> z_speed_counts_per_s{};
  std::int64_t z_microstep_max_setting = 600;  ///< the 8SMC1 runs settings above in full steps
  double z_accel_counts_per_s2 = 0.0;
  double z_decel_counts_per_s2 = 0.0;
  double z_latency_s = 0.0;  ///< command to motion
  double z_pause_s = 0.0;    ///< extra for a command during a move
  /// X deceleration (docs/rig.md: the twin's Isel stage, 50 mm/s^2): how far the camera line runs
  /// on after a stop, which pause-and-adjust plans for.
  double x_decel_mm_s2 = 50.0;

  /// The Z motion model those give; empty while the speeds are 0.
  ZMotionModel z_motion() const;
};

/// The settings the z-velocity calibration measures (the thesis's 100..1000 in steps of 100).
inline constexpr std::array<std::int64_t, 10> kZSpeedSettings = {100, 200, 300, 400, 500,
                                                                 600, 700, 800, 900, 1000};

struct ControllerConfig {
  FocusPolicy policy = FocusPolicy::kThesis;
  double refocus_period_mm = 3.0;
  double deadband_mm = 0.5;           ///< no adjustment smaller than this
  double recommand_threshold_mm = 0.5;  ///< no new target within this of a running move's target
  double tick_period_s = 0.1;         ///< FOCUS_FRAMERATE in the thesis code
  std::int64_t scan_speed_setting = 150;  ///< 150 normal (2.1 mm/s), 450 high (6.2 mm/s)
  double scan_length_mm = 80.0;       ///< the scan ends when the camera line has moved this far
  std::int64_t prerun_z_travel_counts = 8000;  ///< pre-run Z calibration move (down)
  std::int64_t prerun_z_speed_setting = 400;
  std::int64_t speed_setting_min = 50;
  std::int64_t speed_setting_max = 1000;  ///< above 1000 the 8SMC1 Z stage slips
  /// The Z positions the controller may command (the travel, or the safe range inside it). The
  /// defaults are the reference rig's 100 mm travel around its start position.
  std::int64_t z_low_counts = 1000000 - 50 * 1561;
  std::int64_t z_high_counts = 1000000 + 50 * 1561;

  // The planned policies (planned_refocus.h).
  double dof_mm = 2.5;  ///< the camera's depth of field: in focus within +-dof_mm of the surface
  /// The largest camera shake (line-of-sight offset, in pixels) a planned move may cause; the
  /// default is the threshold at which the thesis saw line artifacts (0.5 px).
  double max_vibration_px = 0.5;
  /// The camera's rocking mode as the controller believes it: by default the model fitted to the
  /// thesis's observations (vibration_model.h), the same fit the twin uses unless its rig.vibration
  /// keys are changed; and the camera's pixel size at the object, to express it in pixels.
  VibrationParams vibration;
  double camera_gsd_mm = 0.055;
  CalibrationBelief calibration;
};

}  // namespace lf
