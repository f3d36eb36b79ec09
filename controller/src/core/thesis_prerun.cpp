#include "lf/core/thesis_prerun.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "lf/core/reference_footprint.h"
#include "lf/core/spot_target.h"
#include "lf/io/ild1302.h"

namespace lf {
namespace {

// The other policies move X this far past the scan's end: the scan ends at the first tick past
// its length, at most 0.7 mm further at high speed, with X still at full speed (it decelerates
// in the last 0.4 mm before its target). A rig's safe range then clamps, and warns about, only a
// scan longer than its X travel.
constexpr double kScanOverrunMm = 5.0;
// The planned policies' pre-run backs X up this much further than the laser offset, then returns,
// so that readings reach past the reference spot as far as its fit does (reference_footprint.h,
// 2.5 mm) on both sides. On a surface that rises by k per mm the tilted beam's spot moves
// 1 / (1 - k tan 15 deg) times as far as the camera line, so 3 mm reach 2.5 mm down to k = -0.8.
constexpr double kReferenceSurveyMm = 3.0;
// The survey is made where X moves at most this far per tick at the scan speed, as the 8SMC1 moves
// it (docs/rig.md: settings 150 and 450 gave 1323 and 3906 counts/s, 8.8 counts/s per unit).
constexpr double kSurveyReadingMm = 0.4;
constexpr double kXCountsPerSPerSetting = 8.8;

// X speed from the timestamps of the positions reported while X moved forward: a least-squares
// slope over the middle 80 % of the move, which leaves out the acceleration and deceleration.
std::optional<double> fitted_speed_counts_per_s(const std::vector<std::pair<double, double>>& tx) {
  if (tx.size() < 4) return std::nullopt;
  const double t0 = tx.front().first, t1 = tx.back().first;
  const double lo = t0 + 0.1 * (t1 - t0), hi = t1 - 0.1 * (t1 - t0);
  double n = 0, st = 0, sx = 0;
  for (const auto& [t, x] : tx) {
    if (t < lo || t > hi) continue;
    n += 1;
    st += t;
    sx += x;
  }
  if (n < 3) return std::nullopt;
  const double mt = st / n, mx = sx / n;
  double stt = 0, stx = 0;
  for (const auto& [t, x] : tx) {
    if (t < lo || t > hi) continue;
    stt += (t - mt) * (t - mt);
    stx += (t - mt) * (x - mx);
  }
  if (stt <= 0) return std::nullopt;
  return std::abs(stx / stt);
}

}  // namespace

std::int64_t ThesisPreRun::blind_area_counts() const {
  return std::llround(config_.calibration.laser_offset_mm * config_.calibration.x_counts_per_mm);
}

void ThesisPreRun::add_z_reading(const ScanObservation& obs, bool /*down*/) {
  // Both ways: the sensor's averaging lag biases the two directions in opposite ways, so
  // together they cancel.
  if (obs.laser.valid())
    pairs_.push_back({obs.laser.distance_mm, std::llround(obs.laser_z_counts)});
}

std::size_t ThesisPreRun::fit_z_counts_per_laser_mm() {
  if (const auto fit = fit_counts_per_mm(pairs_)) {
    result_.z_counts_per_laser_mm = std::abs(fit->slope);
    result_.z_counts_per_laser_mm_stderr = fit->slope_stderr;
  }
  return pairs_.size();
}

std::int64_t ThesisPreRun::survey_counts() const {
  if (!(config_.calibration.laser_tilt_deg > 0) ||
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

void ThesisPreRun::add_x_back_reading(const ScanObservation& obs, bool back) {
  if (!obs.laser.valid() || !(config_.calibration.laser_tilt_deg > 0)) return;
  (back ? back_move_ : survey_)
      .push_back({scan_position_mm(obs.laser_x_counts, result_, config_.calibration),
                  obs.laser.distance_mm});
}

std::optional<double> ThesisPreRun::reference_reading(const ScanObservation& obs) const {
  if (!obs.laser.valid()) return std::nullopt;
  return obs.laser.distance_mm;
}

void ThesisPreRun::correct_after_reference(const ScanObservation& obs, Output& out) {
  if (surveyed()) correct_reference_for_footprint(obs, out);
  correct_for_tilt(obs.t, out);
  check_z_counts_per_mm(obs.t, out);
}

double ThesisPreRun::x_counts_per_s(const ScanObservation& /*obs*/) const {
  std::vector<std::pair<double, double>> tx;
  tx.reserve(x_forward_track_.size());
  for (const auto& p : x_forward_track_) {
    tx.emplace_back(to_seconds(p.t), static_cast<double>(p.counts));
  }
  return fitted_speed_counts_per_s(tx).value_or(0.0);
}

std::int64_t ThesisPreRun::scan_target_counts(const ScanObservation& /*obs*/) const {
  return result_.x_initial_counts - std::llround((config_.scan_length_mm + kScanOverrunMm) *
                                                 config_.calibration.x_counts_per_mm);
}

double ThesisPreRun::reference_spot_mm(const ScanObservation& obs) const {
  // Where the spot is with X at rest: the reading in hand was averaged partly before X stopped.
  return scan_position_mm(static_cast<double>(obs.x_counts), result_, config_.calibration) +
         config_.calibration.laser_offset_mm;
}

void ThesisPreRun::correct_reference_for_footprint(const ScanObservation& obs, Output& out) {
  const CalibrationBelief& cal = config_.calibration;
  std::vector<BackMoveReading> around = back_move_;
  around.insert(around.end(), survey_.begin(), survey_.end());
  const double reading_mm = result_.reference_distance_mm;
  const ReferenceFootprint f =
      reference_footprint(around, reading_mm, reference_spot_mm(obs), cal.laser_offset_mm,
                          cal.laser_tilt_deg, 0.5 * ild1302::spot_diameter_mm(reading_mm));
  if (!f.rejected.empty()) {
    out.diagnostics.push_back(make_diagnostic("reference_footprint", obs.t,
                                              {{"readings", static_cast<double>(f.readings)}},
                                              "reference kept as read at rest: " + f.rejected));
    return;
  }
  result_.reference_distance_mm = f.distance_mm - f.bias_mm;
  result_.reference_footprint_bias_mm = f.bias_mm;
  out.diagnostics.push_back(make_diagnostic("reference_footprint", obs.t,
                                            {{"reading_mm", reading_mm},
                                             {"fitted_mm", f.distance_mm},
                                             {"bias_mm", f.bias_mm},
                                             {"curvature_per_mm", f.curvature_per_mm},
                                             {"slope", f.slope},
                                             {"residual_mm", f.residual_mm},
                                             {"readings", static_cast<double>(f.readings)}}));
}

void ThesisPreRun::correct_for_tilt(Time t, Output& out) {
  if (!(config_.calibration.laser_tilt_deg > 0)) return;
  const auto c = tilt_corrected_counts_per_mm(pairs_, back_move_, result_.reference_distance_mm,
                                              config_.calibration.laser_offset_mm,
                                              config_.calibration.laser_tilt_deg);
  if (!c) {
    out.diagnostics.push_back(make_warning(
        t, {}, "too few laser readings on the move back to correct Z counts/mm for the tilt"));
    return;
  }
  const double raw = result_.z_counts_per_laser_mm;
  result_.z_counts_per_laser_mm = c->counts_per_mm.value;
  result_.z_counts_per_laser_mm_stderr = c->counts_per_mm.uncertainty;
  out.diagnostics.push_back(
      make_diagnostic("tilt_correction", t,
                      {{"surface_slope", c->surface_slope.value},
                       {"surface_slope_stderr", c->surface_slope.uncertainty},
                       {"spot_mm", c->spot_mm},
                       {"z_steps_per_mm_uncorrected", raw},
                       {"z_steps_per_mm", result_.z_counts_per_laser_mm},
                       {"readings", static_cast<double>(c->surface_readings)}}));
}

void ThesisPreRun::check_z_counts_per_mm(Time t, Output& out) {
  const CalibrationBelief& cal = config_.calibration;
  const double flat = flat_counts_per_laser_mm(cal.z_counts_per_mm, cal.laser_tilt_deg);
  const double measured = result_.z_counts_per_laser_mm;
  const double off = measured / flat - 1.0;
  if (std::abs(off) <= kPrerunCountsTolerance) return;
  // The laser's spot on a step's edge or wall while Z moved (an object too near the start): the
  // readings follow the spot across the edge, not Z. Left so, every refocus would be off by the
  // same factor, the whole scan out of focus. A calibrated value is this rig's and replaces it;
  // the thesis's is only another rig's, and a warning is all it gives.
  const bool calibrated = cal.z_counts_per_mm > 0;
  char text[400];
  if (calibrated) {
    std::snprintf(text, sizeof text,
                  "pre-run: Z moved %.0f counts per mm of laser reading, %+.0f %% off the "
                  "calibrated %.0f of flat ground: the laser's spot was on an edge or a step; the "
                  "scan uses %.0f (leave flat ground under the spot, %.1f mm ahead of the camera "
                  "line, at the start)",
                  measured, 100.0 * off, flat, flat, cal.laser_offset_mm);
  } else {
    std::snprintf(text, sizeof text,
                  "pre-run: Z moved %.0f counts per mm of laser reading, %+.0f %% off the %.0f "
                  "of the thesis's rig on flat ground: the laser's spot was probably on an edge "
                  "or a step, and every refocus will be off by that much (leave flat ground under "
                  "the spot, %.1f mm ahead of the camera line, at the start; with 'linefocus "
                  "calibrate tilt' the scan uses the calibrated value instead)",
                  measured, 100.0 * off, flat, cal.laser_offset_mm);
  }
  out.diagnostics.push_back(make_warning(
      t, {{"z_steps_per_mm_measured", measured}, {"z_steps_per_mm", calibrated ? flat : measured}},
      text));
  if (!calibrated) return;
  result_.z_counts_per_laser_mm = flat;
  result_.z_counts_per_laser_mm_stderr = 0.0;  // the calibration's, in the calibration file
}

}  // namespace lf
