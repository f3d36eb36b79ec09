#pragma once
// The thesis method with correct arithmetic: refocus every refocus_period_mm of travel (not at
// whole-mm boundaries), aim at the newest sample whose laser position the camera line reaches by
// the end of the coming period, skip moves inside the dead-band, do not interrupt a running move
// for a target within the re-command threshold, and pick the speed that covers the move in the
// period's time from the calibrated velocity law, within the stage's speed-setting limits.
// With the calibrations (CalibrationBelief): a reading is placed where its spot was, tilt and
// sensor delay included, and the speed is the lowest that arrives in time by the Z motion model,
// ramps, latency and pause included.
#include <cstdint>
#include <deque>
#include <optional>

#include "lf/core/controller_config.h"
#include "lf/core/refocus_policy.h"
#include "lf/core/velocity_law.h"
#include "lf/core/z_motion_model.h"
#include "lf/core/z_travel.h"

namespace lf {

class ThesisRefocus final : public RefocusPolicy {
 public:
  ThesisRefocus(const ControllerConfig& config, const PreRunResult& prerun);
  void add_sample(const ScanObservation& obs) override;
  void refocus(const ScanObservation& obs, Output& out) override;

 private:
  struct Target {
    double laser_s_mm = 0.0;  ///< scan position of the spot when sampled
    double z_counts = 0.0;    ///< Z position that puts that point in focus
  };
  ControllerConfig config_;
  VelocityLaw law_;
  ZMotionModel z_motion_;  ///< empty: the law above
  ZTravel travel_;
  double sin_tilt_;
  std::optional<double> last_refocus_s_mm_;
  std::optional<std::int64_t> last_sent_counts_;
  bool warned_limit_ = false;
  std::deque<Target> targets_;
};

}  // namespace lf
