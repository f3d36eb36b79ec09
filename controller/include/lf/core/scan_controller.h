#pragma once
// The scan procedure of the thesis (docs/thesis-method.md): a pre-run that calibrates Z
// steps/mm against the laser, reads the reference distance at the camera line and maps the blind
// area while measuring the X speed (prerun.h), then the scan with continuous refocusing by the
// chosen policy (refocus_policy.h); each is a strategy picked by the policy.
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
#include "lf/core/prerun.h"
#include "lf/core/refocus_policy.h"
#include "lf/core/scan_observation.h"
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
  const PreRunResult& prerun() const { return prerun_->result(); }
  const ControllerConfig& config() const { return config_; }

 private:
  enum class Phase { kIdle, kPreRun, kScanning, kDone, kFault };

  void on_axis(const AxisState& s);
  void on_z_request(const ZRequest& r, Output& out);
  /// The reading as the controller takes it: a dropout where it is no distance.
  DisplacementSample screened(const DisplacementSample& in, Output& out);
  /// At the end: how many readings screened() rejected, if any.
  void count_rejected_readings(Output& out) const;
  /// Clamps any Z move the policies let through, and warns once about clamps.
  void guard_z_moves(Time t, Output& out);
  void on_tick(Time t, Output& out);
  void on_prerun(const ScanObservation& obs, Output& out);
  void on_scanning(const ScanObservation& obs, Output& out);
  void start(Time t, Output& out);
  /// The pre-run is over: the scan move and the camera start.
  void start_scan(const ScanObservation& obs, Output& out);
  void stop(Output& out, Phase end_phase, const std::string& why);
  ScanObservation observe(Time t) const;
  /// The refocus policy, once the pre-run has read the reference with X at x_counts.
  std::unique_ptr<RefocusPolicy> make_policy(std::int64_t x_counts) const;
  /// Why the run must end because X's limit switch is closed, if it is.
  std::optional<std::string> x_limit_reached() const;

  ControllerConfig config_;
  ZTravel z_travel_;  ///< from config_; throws on an empty travel before anything runs
  std::unique_ptr<PreRun> prerun_;
  Phase phase_ = Phase::kIdle;
  std::optional<AxisState> x_state_, z_state_;
  DisplacementSample laser_;
  PositionTrack x_track_{64}, z_track_{64};  ///< recent reports, to tag laser readings
  std::unique_ptr<RefocusPolicy> refocus_;
  std::int64_t rejected_laser_readings_ = 0;
  bool warned_z_clamped_ = false;
};

}  // namespace lf
