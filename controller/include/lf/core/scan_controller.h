#pragma once
// The scan procedure of the thesis (docs/thesis-method.md): a pre-run that calibrates Z
// steps/mm against the laser, reads the reference distance at the camera line and maps the blind
// area while measuring the X speed, then the scan with continuous refocusing by the chosen policy.
// Pure: time arrives in the inputs, nothing here reads a clock or touches a device.
// Safety: a laser reading no sensor could give (laser_plausibility.h) counts as a dropout, and
// no Z move leaves [z_low_counts, z_high_counts] (z_travel.h): each clamp is logged as z_clamped,
// the first one also as a warning.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lf/core/controller.h"
#include "lf/core/controller_config.h"
#include "lf/core/position_track.h"
#include "lf/core/prerun_tilt.h"
#include "lf/core/refocus_policy.h"
#include "lf/core/scan_observation.h"
#include "lf/core/steps_per_mm.h"
#include "lf/core/z_travel.h"
#include "lf/io/events.h"

namespace lf {

class ScanController final : public Controller {
 public:
  explicit ScanController(const ControllerConfig& config);
  ~ScanController() override;
  ScanController(const ScanController&) = delete;
  ScanController& operator=(const ScanController&) = delete;

  Output handle(const Input& input) override;

  ControllerState state() const override;
  /// [z_low_counts, z_high_counts]: every Z move_absolute this controller sends lies inside.
  std::optional<std::pair<std::int64_t, std::int64_t>> z_command_range() const override;
  /// Laser readings marked valid that were no distance (not finite, or beyond
  /// kPlausibleDistanceMm) and so were taken as dropouts.
  std::int64_t rejected_laser_readings() const { return rejected_laser_readings_; }
  /// Valid once the pre-run is over.
  const PreRunResult& prerun() const { return prerun_; }
  const ControllerConfig& config() const { return config_; }

 private:
  enum class Phase {
    kIdle,
    kZDown,
    kZUp,
    kXBack,
    kXBackWait,
    kXReturnToReference,
    kXForward,
    kScanning,
    kDone,
    kFault
  };

  void on_axis(const AxisState& s);
  void on_z_request(const ZRequest& r, Output& out);
  /// The reading as the controller takes it: a dropout where it is no distance.
  DisplacementSample screened(const DisplacementSample& in, Output& out);
  /// At the end: how many readings screened() rejected, if any.
  void count_rejected_readings(Output& out) const;
  /// Clamps any Z move the policies let through, and warns once about clamps.
  void guard_z_moves(Time t, Output& out);
  void on_tick(Time t, Output& out);
  // The tick in each phase: the pre-run's Z calibration down and back, the reference survey
  // (X back over the start and return), the scan.
  void on_z_down(const ScanObservation& obs, Output& out);
  void on_z_up(const ScanObservation& obs, Output& out);
  void on_reference_survey(const ScanObservation& obs, Output& out);
  void on_scanning(const ScanObservation& obs, Output& out);
  void start(Time t, Output& out);
  void stop(Output& out, Phase end_phase, const std::string& why);
  ScanObservation observe(Time t) const;
  void finish_z_calibration(Time t, Output& out);
  void finish_x_speed(const ScanObservation& obs, Output& out);
  /// Reads the reference distance at the camera line (X at rest there) and starts the forward
  /// move that maps the blind area.
  void take_reference(const ScanObservation& obs, Output& out);
  /// How far past the reference position the pre-run backs X up before it returns, so that the
  /// readings around the reference spot show the surface's curvature on both sides of it: the
  /// planned policies, at scan speeds that read densely enough for the fit; else 0.
  std::int64_t reference_survey_counts() const;
  bool surveyed() const { return survey_end_counts_ != x_reference_counts_; }
  /// The reference spot in the scan frame, X at rest.
  double reference_spot_mm(const ScanObservation& obs) const;
  /// The reference from the readings around it, less the spot's footprint bias
  /// (reference_footprint.h); kept as read where they do not lie on a smooth surface.
  void correct_reference_for_footprint(const ScanObservation& obs, Output& out);
  /// Corrects the pre-run's Z counts per mm for the surface's slope under the tilted beam.
  void correct_for_tilt(Time t, Output& out);
  /// Warns where the pre-run's Z counts per mm is not believable, and falls back to the
  /// calibrated one if there is one.
  void check_z_counts_per_mm(Time t, Output& out);
  /// Why the run must end because X's limit switch is closed, if it is.
  std::optional<std::string> x_limit_reached() const;
  bool compat() const { return config_.policy == FocusPolicy::kThesisCompat; }
  std::int64_t blind_area_counts() const;

  ControllerConfig config_;
  ZTravel z_travel_;  ///< from config_; throws on an empty travel before anything runs
  Phase phase_ = Phase::kIdle;
  std::optional<AxisState> x_state_, z_state_;
  DisplacementSample laser_;
  PreRunResult prerun_;
  ThesisCompatCalibrationList compat_pairs_;
  std::vector<DistancePositionPair> pairs_;
  int prerun_tick_counter_ = 0;  ///< mPreRunCounter: ticks spent moving X forward (compat)
  std::int64_t x_last_refocus_counts_ = 0;
  int reference_wait_ticks_ = 0;
  struct TimedPosition {
    Time t;
    std::int64_t counts;
  };
  std::vector<TimedPosition> x_forward_track_;
  PositionTrack x_track_{64}, z_track_{64};   ///< recent reports, to tag laser readings
  std::vector<BackMoveReading> back_move_;    ///< readings while X moves back (tilt correction)
  std::vector<BackMoveReading> survey_;       ///< readings past the reference spot and back to it
  std::int64_t x_reference_counts_ = 0;  ///< X with the spot on the camera line's start
  std::int64_t survey_end_counts_ = 0;   ///< where the move back ends: past it if surveying
  std::unique_ptr<RefocusPolicy> refocus_;
  std::int64_t rejected_laser_readings_ = 0;
  bool warned_z_clamped_ = false;
};

}  // namespace lf
