#include "lf/core/thesis_compat_prerun.h"

#include <cmath>
#include <cstdlib>

namespace lf {
namespace {

// The thesis starts the scan with startBackward: a move 400000 counts away (7.8.4), 630 mm,
// beyond either end of its X travel.
constexpr std::int64_t kScanMoveCounts = 400000;

}  // namespace

std::int64_t ThesisCompatPreRun::blind_area_counts() const {
  // FOCUS_MEASUREMENT_DISPLACEMENT * FOCUS_XSTEPS_PER_MM, both ints: 13 * 631 = 8203 (defect 8).
  return static_cast<std::int64_t>(static_cast<int>(config_.calibration.laser_offset_mm) *
                                   static_cast<int>(config_.calibration.x_counts_per_mm));
}

void ThesisCompatPreRun::add_z_reading(const ScanObservation& obs, bool down) {
  if (down) pairs_.add(obs.laser.valid() ? obs.laser.distance_mm : 0.0, obs.z_counts);
}

std::size_t ThesisCompatPreRun::fit_z_counts_per_laser_mm() {
  result_.z_counts_per_laser_mm = pairs_.steps_per_mm();
  result_.z_counts_per_laser_mm_stderr = 0.0;
  return pairs_.pairs().size();
}

std::optional<double> ThesisCompatPreRun::reference_reading(const ScanObservation& obs) const {
  // mInitialDisp = getDisplacement(): 0 when invalid in the thesis code.
  return obs.laser.valid() ? obs.laser.distance_mm : 0.0;
}

double ThesisCompatPreRun::x_counts_per_s(const ScanObservation& obs) const {
  // time_spent_ms = mPreRunCounter * FOCUS_FRAMERATE: the nominal tick, not a clock (defect 3).
  const double steps_travelled =
      static_cast<double>(std::llabs(obs.x_counts - x_reference_read_counts_));
  const double time_spent_ms = x_forward_ticks_ * std::round(config_.tick_period_s * 1000);
  return time_spent_ms > 0 ? steps_travelled * 1000 / time_spent_ms : 0.0;
}

std::int64_t ThesisCompatPreRun::scan_target_counts(const ScanObservation& obs) const {
  return obs.x_counts - kScanMoveCounts;
}

}  // namespace lf
