#pragma once
// XAutoFocus::update and addDisplacementValue (thesis 7.8.1, lines 184-295), defects included:
// integer-mm refocus trigger (fires at 4 mm for a 3 mm period), target position truncated to whole
// mm, integer laser offset and X steps/mm, the 0.75 factor, the speed clamp, an invalid laser value
// as 0 filtered by `< 1`, the last-sent target updated even when nothing is sent. Not the
// thesis's: targets are clamped to the Z travel (z_travel.h), which changes nothing inside it.
#include <cstdint>
#include <deque>

#include "lf/core/controller_config.h"
#include "lf/core/refocus_policy.h"
#include "lf/core/velocity_law.h"
#include "lf/core/z_travel.h"

namespace lf {

class ThesisCompatRefocus final : public RefocusPolicy {
 public:
  /// x_last_refocus_counts: mXLastRefocusPos, set in pre-run phase 4 (the X-back position).
  ThesisCompatRefocus(const ControllerConfig& config, const PreRunResult& prerun,
                      std::int64_t x_last_refocus_counts);
  void add_sample(const ScanObservation& obs) override;
  void refocus(const ScanObservation& obs, Output& out) override;

 private:
  struct FocusPoint {
    int xpos_in_um = 0;  ///< laser position relative to the start, negative along the scan
    int zfinal_position = 0;
  };
  int refocus_dist_mm_;
  int x_steps_per_mm_;
  int laser_offset_mm_;
  int z_steps_per_mm_;
  VelocityLaw law_;
  ZTravel travel_;
  std::int64_t x_last_refocus_counts_;
  std::int64_t z_last_sent_counts_ = 0;
  std::deque<FocusPoint> points_;
};

}  // namespace lf
