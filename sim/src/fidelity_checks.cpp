#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "lf/sim/fidelity.h"
#include "lf/sim/laser_model.h"
#include "lf/sim/scan_run.h"

namespace lf::sim {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

Scene scene(const std::string& dir, const std::string& name) {
  return load_scene(dir + "/" + name + ".yaml");
}

ScanRun run(const Scene& s, FocusPolicy policy, bool high, std::uint64_t seed = 1,
            double scan_length_mm = 0) {
  ControllerConfig c;
  c.policy = policy;
  RigConfig rig;
  apply_scan_speed(high, c, rig);
  c.scan_length_mm = scan_length_mm > 0 ? scan_length_mm : s.scan_length_mm;
  SimParams p;
  p.seed = seed;
  return run_scan(s, c, rig, p);
}

/// A figure of the run's pre-run; NaN when it never finished.
double prerun_value(const ScanRun& r, double PreRunSummary::*figure) {
  return r.result.prerun ? (*r.result.prerun).*figure : std::nan("");
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double median_refocus_spacing_mm(const ScanRun& r) {
  std::vector<double> x;
  for (const auto& d : r.result.diagnostics) {
    if (const RefocusEvent* e = d.refocus()) x.push_back(e->x_mm);
  }
  std::vector<double> gaps;
  for (std::size_t i = 1; i < x.size(); ++i) gaps.push_back(x[i] - x[i - 1]);
  return median(gaps);
}

bool in(double v, double lo, double hi) { return v >= lo && v <= hi; }

double max_line_of_sight_px(const ScanRun& r) {
  double m = 0;
  for (const auto& l : r.lines) m = std::max(m, std::abs(l.line_of_sight_offset_px));
  return m;
}

// The thesis's figure 29 quantity: the surface height the laser implies at x (camera height plus
// the change in distance, tagged 13 mm ahead as the thesis code tags it) against the camera
// height when the camera line is at x. Largest gap outside [skip_from, skip_to].
double max_track_laser_gap_mm(const ScanRun& r, double reference_mm, double skip_from,
                              double skip_to) {
  const double cos_tilt = std::cos(15.0 * std::numbers::pi / 180.0);
  std::vector<std::pair<double, double>> profile;
  for (const auto& l : r.lines) {
    if (std::isnan(l.laser_mm)) continue;
    profile.emplace_back(l.x_mm + 13.0, l.z_stage_mm - (l.laser_mm - reference_mm) * cos_tilt);
  }
  double worst = 0;
  for (const auto& l : r.lines) {
    if (l.x_mm >= skip_from && l.x_mm <= skip_to) continue;
    auto it = std::lower_bound(profile.begin(), profile.end(), std::make_pair(l.x_mm, -1e300));
    if (it == profile.begin() || it == profile.end()) continue;
    const auto& [x1, y1] = *it;
    const auto& [x0, y0] = *(it - 1);
    const double y = x1 > x0 ? y0 + (y1 - y0) * (l.x_mm - x0) / (x1 - x0) : y1;
    worst = std::max(worst, std::abs(y - l.z_stage_mm));
  }
  return worst;
}

}  // namespace

FidelityRow check_f1_prerun_steps_per_mm(const std::string& dir) {
  // Mean over seeds: the thesis estimator scatters by ~1.5 % run to run.
  constexpr int kSeeds = 6;
  auto mean_spm = [&](const std::string& name) {
    const Scene s = scene(dir, name);
    double sum = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      sum += prerun_value(run(s, FocusPolicy::kThesisCompat, false, seed, 1.0),
                          &PreRunSummary::z_counts_per_laser_mm);
    }
    return sum / kSeeds;
  };
  const double flat = mean_spm("flat"), arm = mean_spm("arm"), stone = mean_spm("stone");
  const double arm_pct = 100 * (arm / 1555 - 1), stone_pct = 100 * (stone / 1555 - 1);
  FidelityRow row{"F1", "pre-run Z steps/mm on flat, arm, stone (thesis-compat, mean of 6 seeds)",
                  "1555, 1729 (+11.2 %), 1632-1667; tol: flat +-2 %, arm +7..+15 %, stone +3..+10 %",
                  fmt("%.0f, %.0f (%+.1f %%), %.0f", flat, arm, arm_pct, stone) +
                      fmt(" (%+.1f %%)", stone_pct),
                  false};
  row.within = std::abs(flat / 1555 - 1) <= 0.02 && in(arm_pct, 7, 15) && in(stone_pct, 3, 10);
  return row;
}

FidelityRow check_f2_refocus_spacing(const std::string& dir) {
  const Scene s = scene(dir, "arm");
  const double cn = median_refocus_spacing_mm(run(s, FocusPolicy::kThesisCompat, false));
  const double ch = median_refocus_spacing_mm(run(s, FocusPolicy::kThesisCompat, true));
  const double tn = median_refocus_spacing_mm(run(s, FocusPolicy::kThesis, false));
  const double th = median_refocus_spacing_mm(run(s, FocusPolicy::kThesis, true));
  FidelityRow row{"F2", "median refocus spacing on the arm: compat normal/high, thesis normal/high",
                  "4.0-4.25 / 4.32-4.41 mm; tol 4.0-4.3 / 4.25-4.5; thesis 3.0-3.3",
                  fmt("%.2f / %.2f mm; thesis %.2f / %.2f mm", cn, ch, tn, th), false};
  row.within = in(cn, 4.0, 4.3) && in(ch, 4.25, 4.5) && in(tn, 3.0, 3.3) && in(th, 3.0, 3.3);
  return row;
}

FidelityRow check_f4_prerun_x_speed(const std::string& dir) {
  const Scene s = scene(dir, "flat");
  const RigConfig rig;
  const double cn = prerun_value(run(s, FocusPolicy::kThesisCompat, false, 1, 1.0),
                                 &PreRunSummary::x_counts_per_s);
  const double ch = prerun_value(run(s, FocusPolicy::kThesisCompat, true, 1, 1.0),
                                 &PreRunSummary::x_counts_per_s);
  const double tn =
      prerun_value(run(s, FocusPolicy::kThesis, false, 1, 1.0), &PreRunSummary::x_counts_per_s);
  const double th =
      prerun_value(run(s, FocusPolicy::kThesis, true, 1, 1.0), &PreRunSummary::x_counts_per_s);
  const double true_n = rig.x.speed_gain_counts_per_s * 150 + rig.x.speed_offset_counts_per_s;
  const double true_h = rig.x.speed_gain_counts_per_s * 450 + rig.x.speed_offset_counts_per_s;
  FidelityRow row{"F4", "pre-run X counts/s at settings 150 / 450",
                  "1323.06 / 3906.19 (8203 counts over 62 / 21 ticks); corrected: true within 1 %",
                  fmt("compat %.2f / %.2f; corrected %.1f / %.1f", cn, ch, tn, th) +
                      fmt(" (true %.1f / %.1f)", true_n, true_h),
                  false};
  row.within = std::abs(cn - 8203.0 * 1000 / 6200) < 1e-6 &&
               std::abs(ch - 8203.0 * 1000 / 2100) < 1e-6 && std::abs(tn / true_n - 1) <= 0.01 &&
               std::abs(th / true_h - 1) <= 0.01;
  return row;
}

FidelityRow check_f5_laser_offset(const std::string& dir) {
  // After the pre-run's move back by the believed offset, the spot must be on the camera line's
  // first position. The corrected pre-run moves back 13.65 mm; the thesis code 13 mm (defect 8).
  const Scene s = scene(dir, "flat");
  const RigConfig rig;
  const LaserModel laser(s, rig.laser);
  const double z = s.height_mm(s.scan_start_x_mm, s.track_y_mm);
  const double start = s.scan_start_x_mm;
  const double thesis_err = laser.read_spot(start - 13.65, z).spot_x_mm - start;
  const double compat_err = laser.read_spot(start - 13.0, z).spot_x_mm - start;
  FidelityRow row{"F5", "laser spot vs camera line after the pre-run's move back",
                  "13.65 mm auto vs 13.5 by hand; tol: corrected pre-run within 0.2 mm",
                  fmt("corrected %+.3f mm, compat %+.3f mm (13 mm int)", thesis_err, compat_err),
                  false};
  row.within = std::abs(thesis_err) <= 0.2 && std::abs(compat_err - 0.65) < 0.05;
  return row;
}

FidelityRow check_f6_stripes_ripple(const std::string& dir) {
  const Scene s = scene(dir, "stripes");
  const ScanRun r = run(s, FocusPolicy::kThesisCompat, false);
  double lo = 1e9, hi = -1e9, h_lo = 1e9, h_hi = -1e9;
  for (const auto& l : r.lines) {
    if (std::isnan(l.laser_mm) || std::isnan(l.laser_true_mm)) continue;
    const double spot_x = s.scan_start_x_mm + l.x_mm + 13.65;
    if (spot_x < 11 || spot_x > 29) continue;  // the bars lie at x 10-30
    lo = std::min(lo, l.laser_mm - l.laser_true_mm);
    hi = std::max(hi, l.laser_mm - l.laser_true_mm);
    const double h = s.height_mm(spot_x, s.track_y_mm);
    h_lo = std::min(h_lo, h);
    h_hi = std::max(h_hi, h);
  }
  FidelityRow row{"F6", "laser error over black/white bars finer than the spot (flat paper)",
                  "ripples and a peak at the black bar (fig. 26); tol: >= 0.5 mm peak to peak",
                  fmt("%.2f mm peak to peak, true height spread %.3f mm", hi - lo, h_hi - h_lo),
                  false};
  row.within = hi - lo >= 0.5 && h_hi - h_lo < 1e-6;
  return row;
}

FidelityRow check_f7_glare(const std::string& dir) {
  const Scene s = scene(dir, "specular");
  const ScanRun r = run(s, FocusPolicy::kThesisCompat, false);
  int invalid = 0, moves = 0;
  for (const auto& l : r.lines) invalid += std::isnan(l.laser_mm) ? 1 : 0;
  for (const auto& d : r.result.diagnostics) moves += d.refocus() != nullptr;
  double z_travel = 0;
  for (const auto& l : r.lines) z_travel = std::max(z_travel, std::abs(l.z_stage_mm));
  FidelityRow row{"F7", "specular patch and lamp on the laser path (flat table)",
                  "no measurement, the system keeps its last target; tol: error status, no Z move",
                  fmt("%.0f lines without a reading, %.0f adjustments, Z moved %.3f mm", invalid,
                      moves, z_travel),
                  false};
  row.within = invalid > 0 && moves == 0 && z_travel < 1e-9;
  return row;
}

FidelityRow check_f8_vibration(const std::string& dir) {
  const double lego = max_line_of_sight_px(run(scene(dir, "lego"), FocusPolicy::kThesisCompat, false));
  const double arm = max_line_of_sight_px(run(scene(dir, "arm"), FocusPolicy::kThesisCompat, true));
  FidelityRow row{"F8", "line-of-sight jitter: lego normal speed vs arm high speed",
                  "visible artifacts on lego (7-21 mm at 639-1000), none on arm high (5.35 mm at "
                  "1000); tol: > 0.5 px / < 0.5 px",
                  fmt("lego %.2f px, arm high %.2f px", lego, arm), false};
  row.within = lego > 0.5 && arm < 0.5;
  return row;
}

FidelityRow check_f9_arm_tracking(const std::string& dir) {
  const Scene s = scene(dir, "arm");
  const ScanRun n = run(s, FocusPolicy::kThesisCompat, false);
  const ScanRun h = run(s, FocusPolicy::kThesisCompat, true);
  // Outside the wound bump (x 80-100 mm), as the thesis reads its figure 29.
  const double gn =
      max_track_laser_gap_mm(n, prerun_value(n, &PreRunSummary::reference_distance_mm), 80, 100);
  const double gh =
      max_track_laser_gap_mm(h, prerun_value(h, &PreRunSummary::reference_distance_mm), 80, 100);
  FidelityRow row{"F9", "arm: largest gap between laser profile and stage (outside the bump)",
                  "~1.5 mm normal, ~2.2 mm high; tol +-50 %: 0.75-2.25 / 1.1-3.3",
                  fmt("%.2f mm normal, %.2f mm high", gn, gh), false};
  row.within = in(gn, 0.75, 2.25) && in(gh, 1.1, 3.3);
  return row;
}

FidelityRow check_f10_stone(const std::string& dir) {
  const Scene s = scene(dir, "stone");
  const ScanRun none = run(s, FocusPolicy::kNone, false);
  const ScanRun compat = run(s, FocusPolicy::kThesisCompat, false);
  double first_half = 0, at47 = 0, n47 = 0, drop = 0, in_before = 0, n_before = 0;
  for (const auto& l : none.lines) {
    if (l.x_mm < 30) first_half = std::max(first_half, l.defocus_mm);
    if (l.x_mm > 46.5 && l.x_mm < 47.5) {
      at47 += l.defocus_mm;
      ++n47;
    }
  }
  at47 /= std::max(n47, 1.0);
  for (const auto& l : compat.lines) {
    if (l.x_mm < 45) {
      in_before += l.in_dof;
      ++n_before;
    }
    if (l.x_mm > 47 && l.x_mm < 53) drop = std::max(drop, l.defocus_mm);
  }
  in_before /= std::max(n_before, 1.0);
  FidelityRow row{"F10", "stone: none defocus in the first half and at 47 mm; compat before/at drop",
                  "3.54 mm at 12.3, 11.55 at 47; tol none 2.5-4.5 / 9-14, compat in-DOF >= 0.95 "
                  "before the drop, out of DOF at it",
                  fmt("none %.2f / %.2f mm; compat in-DOF %.3f before, %.2f mm at the drop",
                      first_half, at47, in_before, drop),
                  false};
  row.within = in(first_half, 2.5, 4.5) && in(at47, 9, 14) && in_before >= 0.95 && drop > 2.5;
  return row;
}

const std::vector<FidelityCheck>& fidelity_checks() {
  static const std::vector<FidelityCheck> checks = {
      check_f1_prerun_steps_per_mm, check_f2_refocus_spacing, check_f4_prerun_x_speed,
      check_f5_laser_offset,        check_f6_stripes_ripple,  check_f7_glare,
      check_f8_vibration,           check_f9_arm_tracking,    check_f10_stone};
  return checks;
}

}  // namespace lf::sim
