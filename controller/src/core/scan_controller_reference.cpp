// The planned policies' reference: read after a survey around the camera line's start, from a
// quadratic through the readings there, less the spot's footprint bias (reference_footprint.h).
#include <cmath>

#include "lf/core/reference_footprint.h"
#include "lf/core/scan_controller.h"
#include "lf/core/spot_target.h"
#include "lf/io/ild1302.h"

namespace lf {
namespace {

// The planned policies' pre-run backs X up this much further than the laser offset, then returns,
// so that readings reach past the reference spot as far as its fit does (reference_footprint.h,
// 2.5 mm) on both sides. On a surface that rises by k per mm the tilted beam's spot moves
// 1 / (1 - k tan 15 deg) times as far as the camera line, so 3 mm reach 2.5 mm down to k = -0.8.
constexpr double kReferenceSurveyMm = 3.0;
// The survey is made where X moves at most this far per tick at the scan speed, as the 8SMC1 moves
// it (docs/rig.md: settings 150 and 450 gave 1323 and 3906 counts/s, 8.8 counts/s per unit).
constexpr double kSurveyReadingMm = 0.4;
constexpr double kXCountsPerSPerSetting = 8.8;

}  // namespace

std::int64_t ScanController::reference_survey_counts() const {
  if (compat() || !(config_.calibration.laser_tilt_deg > 0) ||
      (config_.policy != FocusPolicy::kPlanned && config_.policy != FocusPolicy::kPauseAndAdjust)) {
    return 0;
  }
  // The fit needs readings at most kSurveyReadingMm apart (one per tick): at high speed (setting
  // 450, 0.62 mm) the move back leaves three after the spot, and the survey would only cost time.
  const double reading_spacing_mm = static_cast<double>(config_.scan_speed_setting) *
                                    kXCountsPerSPerSetting * config_.tick_period_s /
                                    config_.calibration.x_counts_per_mm;
  if (reading_spacing_mm > kSurveyReadingMm) return 0;
  return std::llround(kReferenceSurveyMm * config_.calibration.x_counts_per_mm);
}

double ScanController::reference_spot_mm(const ScanObservation& obs) const {
  // Where the spot is with X at rest: the reading in hand was averaged partly before X stopped.
  return scan_position_mm(static_cast<double>(obs.x_counts), prerun_, config_.calibration) +
         config_.calibration.laser_offset_mm;
}

void ScanController::correct_reference_for_footprint(const ScanObservation& obs, Output& out) {
  const CalibrationBelief& cal = config_.calibration;
  std::vector<BackMoveReading> around = back_move_;
  around.insert(around.end(), survey_.begin(), survey_.end());
  const double reading_mm = prerun_.reference_distance_mm;
  const ReferenceFootprint f =
      reference_footprint(around, reading_mm, reference_spot_mm(obs), cal.laser_offset_mm,
                          cal.laser_tilt_deg, 0.5 * ild1302::spot_diameter_mm(reading_mm));
  if (!f.rejected.empty()) {
    out.diagnostics.push_back(make_diagnostic("reference_footprint", obs.t,
                                              {{"readings", static_cast<double>(f.readings)}},
                                              "reference kept as read at rest: " + f.rejected));
    return;
  }
  prerun_.reference_distance_mm = f.distance_mm - f.bias_mm;
  prerun_.reference_footprint_bias_mm = f.bias_mm;
  out.diagnostics.push_back(make_diagnostic("reference_footprint", obs.t,
                                            {{"reading_mm", reading_mm},
                                             {"fitted_mm", f.distance_mm},
                                             {"bias_mm", f.bias_mm},
                                             {"curvature_per_mm", f.curvature_per_mm},
                                             {"slope", f.slope},
                                             {"residual_mm", f.residual_mm},
                                             {"readings", static_cast<double>(f.readings)}}));
}

}  // namespace lf
