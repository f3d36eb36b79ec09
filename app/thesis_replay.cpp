#include "thesis_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lf/core/controller_config.h"
#include "lf/core/input_error.h"

namespace lf::app {
namespace {

// Thesis table 6: the pre-run X speeds printed at settings 150 and 450, counts/s. They are the
// blind-area move over a whole number of 100 ms ticks (docs/thesis-method.md defect 8); the tick
// counts are recovered from them.
constexpr double kTable6NormalCountsPerS = 1323.0;
constexpr double kTable6HighCountsPerS = 3906.0;
// docs/thesis-method.md, "During the scan": the text's velocity calibration,
// speed = a + b * counts/s.
constexpr VelocityLaw kTextLaw{-22.8728, 0.112553};

std::vector<DistancePositionPair> pairs_of(const ThesisRunLog& log) {
  std::vector<DistancePositionPair> pairs;
  for (const auto& r : log.calibration) {
    pairs.push_back({thesis_sensor_distance_mm(r.raw_count), r.zstage_steps});
  }
  return pairs;
}

// As the thesis program printed it (cout: 6 significant digits).
std::string print_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string first_clause(const std::string& flag) {
  const auto colon = flag.find(':');
  return colon == std::string::npos ? flag : flag.substr(0, colon);
}

/// Why a run's own rows give no steps per mm (the thesis's -1), in words.
std::string too_few_stored(const ThesisRunReplay& r) {
  return "its own rows give none: " + std::to_string(r.own_stored) + " of its " +
         std::to_string(r.calibration_rows) +
         " readings stored (a reading is kept only below the last stored one), and steps per mm "
         "need two";
}

std::string explain_z(const ThesisRunReplay& r) {
  if (r.own_z < 0 && !r.printed_z) return too_few_stored(r) + "; no printed value (no summary.csv)";
  if (!r.printed_z) return "no printed value to compare with (no summary.csv)";
  const std::string printed = std::to_string(*r.printed_z);
  const std::string in_use = r.whole_step_z == r.printed_z
                                 ? "every printed adjustment is a whole number of steps at " +
                                       printed + ", so that value was in use"
                                 : "the adjustments do not confirm " + printed + " by whole steps";
  if (r.own_z == *r.printed_z) return "reproduced from the run's own rows; " + in_use;
  if (r.carried && r.carried->z == *r.printed_z) {
    return "not from its own rows (" + std::to_string(r.own_z) +
           "): the calibration list is never cleared; after " + r.carried->from + "'s rows only " +
           std::to_string(r.carried->stored) + " of this run's " +
           std::to_string(r.calibration_rows) + " rows are stored (a reading is kept only below " +
           "the last stored one, " + print_g(r.carried->last_stored_mm) +
           " mm), so the normal-speed value is reused; " + in_use;
  }
  std::string s = r.own_z < 0 ? too_few_stored(r) : "its own rows give " + std::to_string(r.own_z);
  if (r.carried) {
    s += " and the list carried over from " + r.carried->from + " gives " +
         std::to_string(r.carried->z) + " (" + std::to_string(r.carried->stored) + " of " +
         std::to_string(r.calibration_rows) + " rows stored)";
  }
  return s + ", not " + printed + "; " + in_use +
         "; the list must have held readings of an earlier pre-run (data/thesis-logs README)";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<LoggedSpeed> testable_speeds(const ThesisRunReplay& r) {
  std::vector<LoggedSpeed> rows;
  for (const auto& row : r.rows) {
    if (row.row.testable && row.steps) {
      rows.push_back({*row.steps, *row.row.velocity, r.x_counts_per_s});
    }
  }
  return rows;
}

// One list for the session, as in the thesis code: the normal run's rows, then this run's.
ThesisRunReplay::CarriedOver carried_over(const std::vector<DistancePositionPair>& pairs,
                                          const ThesisRunLog& normal_run) {
  ThesisCompatCalibrationList session;
  for (const auto& p : pairs_of(normal_run)) session.add(p.distance_mm, p.z_counts);
  ThesisRunReplay::CarriedOver c;
  c.from = normal_run.name;
  c.last_stored_mm = session.pairs().empty() ? 0.0 : session.pairs().back().distance_mm;
  for (const auto& p : pairs) c.stored += session.add(p.distance_mm, p.z_counts);
  c.z = session.steps_per_mm();
  return c;
}

// The pre-run rows: through a fresh thesis-compat list, through the list carried over from the
// normal run (normal_run may be null), and through the least squares.
void replay_z_calibration(const ThesisRunLog& log, const ThesisRunLog* normal_run,
                          ThesisRunReplay& r) {
  const auto pairs = pairs_of(log);
  ThesisCompatCalibrationList own;
  for (const auto& p : pairs) r.own_stored += own.add(p.distance_mm, p.z_counts);
  r.own_z = own.steps_per_mm();
  if (normal_run) r.carried = carried_over(pairs, *normal_run);
  r.least_squares = fit_counts_per_mm(pairs);
}

// The Z steps/mm the adjustments are turned into steps with: the printed one, else the one that
// makes every testable adjustment whole steps, else the run's own rows'. Throws without any.
void choose_z_in_use(const ThesisRunLog& log, ThesisRunReplay& r) {
  std::vector<double> testable_a;
  for (const auto& row : log.refocus) {
    if (row.testable) testable_a.push_back(*row.adjust_mm);
  }
  r.whole_step_z = whole_step_steps_per_mm(testable_a, 100, 10000);
  r.z_in_use = r.printed_z ? *r.printed_z : r.whole_step_z.value_or(r.own_z);
  r.z_explanation = explain_z(r);
  if (r.z_in_use < 1) {
    throw InputError(log.name +
                     "_calibration.csv: no Z steps per mm to replay the adjustments "
                     "with: " +
                     r.z_explanation +
                     ", and the adjustments are whole numbers of "
                     "steps at no steps per mm from 100 to 10000");
  }
}

// Why a row is not reproduced or not testable; empty for a testable row reproduced.
std::string row_why(const ThesisRefocusRow& row, bool reproduced) {
  if (row.testable) return reproduced ? "" : "testable row not reproduced";
  if (!row.adjust_mm || !row.velocity) {
    return "not testable: A or V unknown (" + first_clause(row.flag) + ")";
  }
  return "not testable: " + first_clause(row.flag) +
         " (A or V was recovered, possibly with the law)";
}

// A refocus row's adjustment through the thesis-compat law and the `thesis` policy, at the run's
// Z steps/mm and X speed; t_adj_s: the time the policy gives a move.
ThesisRowReplay replay_row(const ThesisRefocusRow& row, const ThesisRunReplay& r,
                           const ThesisReplayParams& params, double t_adj_s) {
  ThesisRowReplay out;
  out.row = row;
  if (row.adjust_mm) {
    out.steps = adjustment_steps(*row.adjust_mm, r.z_in_use);
    out.predicted = thesis_compat_speed(*out.steps, params.law, params.arithmetic.refocus_dist_mm,
                                        params.arithmetic.x_steps_per_mm, r.x_counts_per_s)
                        .printed;
    out.thesis_setting =
        speed_setting_for_move(static_cast<double>(*out.steps), t_adj_s, params.law,
                               params.speed_setting_min, params.speed_setting_max);
  }
  out.reproduced = out.predicted && row.velocity && *out.predicted == *row.velocity;
  out.why = row_why(row, out.reproduced);
  return out;
}

// Every refocus row replayed (r.rows), with the counts of rows reproduced, the `thesis` policy's
// speed against the logged one, and the spacing of the refocus events.
void replay_refocus_rows(const ThesisRunLog& log, const ThesisReplayParams& params,
                         ThesisRunReplay& r) {
  const double t_adj_s =
      params.arithmetic.refocus_dist_mm * params.arithmetic.x_steps_per_mm / r.x_counts_per_s;
  std::vector<double> ratios;
  std::vector<std::optional<double>> x_positions;
  for (const auto& row : log.refocus) {
    // An unrecoverable row's X may be a spacing estimate itself: not evidence of the spacing.
    x_positions.push_back(row.flag.starts_with("unrecoverable") ? std::nullopt : row.x_mm);
    const ThesisRowReplay out = replay_row(row, r, params, t_adj_s);
    if (row.adjust_mm) {
      r.thesis_at_max += *out.thesis_setting == params.speed_setting_max;
      if (row.velocity) {
        const auto logged =
            std::clamp(*row.velocity, params.speed_setting_min, params.speed_setting_max);
        ratios.push_back(static_cast<double>(*out.thesis_setting) / static_cast<double>(logged));
      }
    }
    if (row.testable) {
      ++r.testable;
      r.reproduced_testable += out.reproduced;
    }
    r.rows.push_back(out);
  }
  r.thesis_speed_ratio = median(ratios);
  r.spacing = refocus_spacing(x_positions);
}

// --fit: the law found from this run's testable rows alone, and how many its centre reproduces.
void fit_law_alone(const std::vector<LoggedSpeed>& speeds, const ThesisReplayParams& params,
                   ThesisRunReplay& r) {
  r.fit = fit_law_at_tick_quantised_speed(speeds, params.blind_area_counts, params.tick_period_s,
                                          params.prior, params.arithmetic);
  if (!r.fit) return;
  auto at_fit = speeds;
  for (auto& s : at_fit) s.x_counts_per_s = r.fit->x_counts_per_s;
  r.fit_reproduced = rows_reproduced(at_fit, r.fit->region.centre, params.arithmetic);
}

}  // namespace

ThesisReplayParams default_thesis_replay_params() {
  const ControllerConfig c;
  ThesisReplayParams p;
  p.law = {c.calibration.z_velocity_a, c.calibration.z_velocity_b};
  p.arithmetic = {static_cast<int>(c.refocus_period_mm),
                  static_cast<int>(c.calibration.x_counts_per_mm)};
  p.blind_area_counts = static_cast<std::int64_t>(static_cast<int>(c.calibration.laser_offset_mm) *
                                                  static_cast<int>(c.calibration.x_counts_per_mm));
  p.tick_period_s = c.tick_period_s;
  const double tick_ms = std::round(c.tick_period_s * 1000);
  p.ticks_normal = static_cast<int>(std::lround(static_cast<double>(p.blind_area_counts) * 1000 /
                                                (kTable6NormalCountsPerS * tick_ms)));
  p.ticks_high = static_cast<int>(std::lround(static_cast<double>(p.blind_area_counts) * 1000 /
                                              (kTable6HighCountsPerS * tick_ms)));
  p.speed_setting_min = c.speed_setting_min;
  p.speed_setting_max = c.speed_setting_max;
  p.prior = kTextLaw;
  return p;
}

ThesisRunReplay replay_thesis_run(const ThesisRunLog& log, const ThesisRunLog* normal_run,
                                  const ThesisReplayParams& params, bool fit) {
  ThesisRunReplay r;
  r.name = log.name;
  r.speed = log.speed;
  r.printed_z = log.printed_z_steps_per_mm;
  r.calibration_rows = log.calibration.size();
  replay_z_calibration(log, normal_run, r);
  choose_z_in_use(log, r);
  r.ticks = log.speed == "high" ? params.ticks_high : params.ticks_normal;
  r.x_counts_per_s =
      tick_quantised_counts_per_s(params.blind_area_counts, r.ticks, params.tick_period_s);
  replay_refocus_rows(log, params, r);
  const auto speeds = testable_speeds(r);
  r.implied_x_counts_per_s = implied_x_counts_per_s(speeds, params.law, params.arithmetic);
  if (fit) fit_law_alone(speeds, params, r);
  return r;
}

JointFit joint_fit(const std::vector<ThesisRunReplay>& runs, const ThesisReplayParams& params) {
  std::vector<LoggedSpeed> all, at_params;
  for (const auto& r : runs) {
    if (!r.fit) continue;
    for (auto s : testable_speeds(r)) {
      at_params.push_back(s);
      s.x_counts_per_s = r.fit->x_counts_per_s;
      all.push_back(s);
    }
  }
  JointFit j;
  j.rows = static_cast<int>(all.size());
  j.region = law_region(all, params.arithmetic);
  if (!j.region.empty())
    j.reproduced_by_centre = rows_reproduced(all, j.region.centre, params.arithmetic);
  j.reproduced_by_params_law = rows_reproduced(at_params, params.law, params.arithmetic);
  return j;
}

}  // namespace lf::app
