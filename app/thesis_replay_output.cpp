#include "thesis_replay_output.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "lf/log/event_format.h"

namespace lf::app {
namespace {

template <typename... Args>
std::string fmt(const char* f, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

std::string z_carried(const ThesisRunReplay& r) {
  if (!r.carried) return "-";
  return fmt("%d (%zu/%zu kept)", r.carried->z, r.carried->stored, r.calibration_rows);
}

std::string least_squares(const ThesisRunReplay& r) {
  if (!r.least_squares) return "-";
  return fmt("%.1f +- %.1f", std::abs(r.least_squares->slope), r.least_squares->slope_stderr);
}

std::string implied(const ThesisRunReplay& r) {
  if (!r.implied_x_counts_per_s) return "none";
  return fmt("%.2f-%.2f", r.implied_x_counts_per_s->lo_counts_per_s,
             r.implied_x_counts_per_s->hi_counts_per_s);
}

std::string spacing(const ThesisRunReplay& r) {
  if (!r.spacing) return "-";
  return fmt("%.2f (%.2f-%.2f), %d skipped", r.spacing->median_mm, r.spacing->min_mm,
             r.spacing->max_mm, r.spacing->skipped);
}

std::string region_text(const LawRegion& g) {
  if (g.empty()) return "empty";
  return fmt("a [%.3f, %.3f]  b [%.6f, %.6f]  centre (%.4f, %.6f)", g.a_min, g.a_max, g.b_min,
             g.b_max, g.centre.a, g.centre.b);
}

void emit_number(YAML::Emitter& y, const char* key, double v) {
  y << YAML::Key << key << YAML::Value << format_number(v);
}

// The region's bounds and its centre (a, b).
void emit_region(YAML::Emitter& y, const LawRegion& g) {
  emit_number(y, "a_min", g.a_min);
  emit_number(y, "a_max", g.a_max);
  emit_number(y, "b_min", g.b_min);
  emit_number(y, "b_max", g.b_max);
  emit_number(y, "a", g.centre.a);
  emit_number(y, "b", g.centre.b);
}

void emit_z_steps_per_mm(YAML::Emitter& y, const ThesisRunReplay& r) {
  y << YAML::Key << "z_steps_per_mm" << YAML::Value << YAML::BeginMap;
  if (r.printed_z) y << YAML::Key << "printed" << YAML::Value << *r.printed_z;
  y << YAML::Key << "own_rows" << YAML::Value << r.own_z;
  y << YAML::Key << "own_rows_stored" << YAML::Value << r.own_stored;
  y << YAML::Key << "calibration_rows" << YAML::Value << r.calibration_rows;
  if (r.carried) {
    y << YAML::Key << "carried_over" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "from" << YAML::Value << r.carried->from;
    y << YAML::Key << "value" << YAML::Value << r.carried->z;
    y << YAML::Key << "rows_stored" << YAML::Value << r.carried->stored;
    emit_number(y, "last_stored_mm", r.carried->last_stored_mm);
    y << YAML::EndMap;
  }
  if (r.whole_step_z) y << YAML::Key << "whole_steps_at" << YAML::Value << *r.whole_step_z;
  if (r.least_squares) {
    emit_number(y, "least_squares", std::abs(r.least_squares->slope));
    emit_number(y, "least_squares_stderr", r.least_squares->slope_stderr);
  }
  y << YAML::Key << "explanation" << YAML::Value << r.z_explanation;
  y << YAML::EndMap;
}

void emit_law_fit(YAML::Emitter& y, const LawFit& fit, int reproduced) {
  y << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "ticks" << YAML::Value << fit.ticks;
  emit_number(y, "x_counts_per_s", fit.x_counts_per_s);
  emit_region(y, fit.region);
  y << YAML::Key << "reproduced" << YAML::Value << reproduced;
  y << YAML::EndMap;
}

// Each row as a flow map: one line a row.
void emit_rows(YAML::Emitter& y, const std::vector<ThesisRowReplay>& rows) {
  y << YAML::Key << "rows" << YAML::Value << YAML::BeginSeq;
  for (const auto& row : rows) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "index" << YAML::Value << row.row.index;
    if (row.steps) y << YAML::Key << "steps" << YAML::Value << *row.steps;
    if (row.row.velocity) y << YAML::Key << "logged" << YAML::Value << *row.row.velocity;
    if (row.predicted) y << YAML::Key << "law" << YAML::Value << *row.predicted;
    y << YAML::Key << "testable" << YAML::Value << row.row.testable;
    y << YAML::Key << "reproduced" << YAML::Value << row.reproduced;
    if (row.thesis_setting) y << YAML::Key << "thesis_policy" << YAML::Value << *row.thesis_setting;
    if (!row.why.empty()) y << YAML::Key << "why" << YAML::Value << row.why;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
}

void emit_velocity(YAML::Emitter& y, const ThesisRunReplay& r) {
  y << YAML::Key << "velocity" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "ticks" << YAML::Value << r.ticks;
  emit_number(y, "x_counts_per_s", r.x_counts_per_s);
  y << YAML::Key << "testable" << YAML::Value << r.testable;
  y << YAML::Key << "reproduced" << YAML::Value << r.reproduced_testable;
  if (r.implied_x_counts_per_s) {
    emit_number(y, "implied_x_counts_per_s_min", r.implied_x_counts_per_s->lo_counts_per_s);
    emit_number(y, "implied_x_counts_per_s_max", r.implied_x_counts_per_s->hi_counts_per_s);
  }
  if (r.fit) emit_law_fit(y, *r.fit, r.fit_reproduced);
  emit_rows(y, r.rows);
  y << YAML::EndMap;
}

void emit_refocus_spacing(YAML::Emitter& y, const RefocusSpacing& spacing) {
  y << YAML::Key << "refocus_spacing_mm" << YAML::Value << YAML::BeginMap;
  emit_number(y, "median", spacing.median_mm);
  emit_number(y, "min", spacing.min_mm);
  emit_number(y, "max", spacing.max_mm);
  y << YAML::Key << "skipped" << YAML::Value << spacing.skipped;
  y << YAML::EndMap;
}

void emit_run(YAML::Emitter& y, const ThesisRunReplay& r) {
  y << YAML::BeginMap;
  y << YAML::Key << "run" << YAML::Value << r.name;
  emit_z_steps_per_mm(y, r);
  emit_velocity(y, r);
  if (r.spacing) emit_refocus_spacing(y, *r.spacing);
  y << YAML::Key << "thesis_policy" << YAML::Value << YAML::BeginMap;
  emit_number(y, "median_speed_ratio", r.thesis_speed_ratio);
  y << YAML::Key << "at_max" << YAML::Value << r.thesis_at_max;
  y << YAML::EndMap;
  y << YAML::EndMap;
}

void emit_joint_fit(YAML::Emitter& y, const JointFit& joint) {
  y << YAML::Key << "joint_fit" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "rows" << YAML::Value << joint.rows;
  if (!joint.region.empty()) emit_region(y, joint.region);
  y << YAML::Key << "reproduced_by_centre" << YAML::Value << joint.reproduced_by_centre;
  y << YAML::Key << "reproduced_by_velocity_law" << YAML::Value << joint.reproduced_by_params_law;
  y << YAML::EndMap;
}

}  // namespace

void print_thesis_replay(std::ostream& out, const std::string& source,
                         const std::vector<ThesisRunReplay>& runs, const ThesisReplayParams& params,
                         const std::optional<JointFit>& joint) {
  out << "linefocus replay: thesis focus-test logs " << source << "\n";
  out << "  Z steps/mm: the pre-run rows (D from raw_count) through thesis-compat "
         "ThesisCompatCalibrationList; least squares with 1 standard error\n";
  out << fmt(
      "  velocity law: thesis-compat, a = %g, b = %g; X speed %lld counts over %d / %d "
      "ticks of %g ms (normal / high) = %.2f / %.2f counts/s\n",
      params.law.a, params.law.b, static_cast<long long>(params.blind_area_counts),
      params.ticks_normal, params.ticks_high, params.tick_period_s * 1000,
      tick_quantised_counts_per_s(params.blind_area_counts, params.ticks_normal,
                                  params.tick_period_s),
      tick_quantised_counts_per_s(params.blind_area_counts, params.ticks_high,
                                  params.tick_period_s));
  out << "  thesis policy: speed_setting_for_move(steps, 3 mm x 631 / X speed), median ratio to "
         "the logged (clamped) speed\n\n";
  out << fmt("%-13s %10s %11s %-17s %-16s %-12s %-18s %-28s %s\n", "run", "Z printed", "Z own rows",
             "Z carried over", "Z least squares", "V reproduced", "X counts/s implied",
             "spacing mm (median, range)", "thesis policy");
  for (const auto& r : runs) {
    const std::string printed = r.printed_z ? std::to_string(*r.printed_z) : "-";
    // The thesis's -1 for too few stored readings is no steps per mm: the text below says why.
    const std::string own = r.own_z < 0 ? "none" : std::to_string(r.own_z);
    out << fmt("%-13s %10s %11s %-17s %-16s %-12s %-18s %-28s x%.2f, %d at max\n", r.name.c_str(),
               printed.c_str(), own.c_str(), z_carried(r).c_str(), least_squares(r).c_str(),
               fmt("%d/%d", r.reproduced_testable, r.testable).c_str(), implied(r).c_str(),
               spacing(r).c_str(), r.thesis_speed_ratio, r.thesis_at_max);
  }
  out << "\n";
  for (const auto& r : runs) {
    out << r.name << ": steps/mm: " << r.z_explanation << "\n";
    std::string missed;
    int not_testable = 0;
    for (const auto& row : r.rows) {
      if (!row.row.testable) ++not_testable;
      if (row.reproduced) continue;
      missed += (missed.empty() ? "" : "; ") + std::to_string(row.row.index) + " (V " +
                (row.row.velocity ? std::to_string(*row.row.velocity) : "?") + ", law " +
                (row.predicted ? std::to_string(*row.predicted) : "?") + ": " + row.why + ")";
    }
    out << "  V: " << r.reproduced_testable << " of " << r.testable
        << " testable rows reproduced exactly; " << not_testable << " of " << r.rows.size()
        << " rows not testable";
    out << (missed.empty() ? "; every row reproduced\n" : "; not reproduced: " + missed + "\n");
  }
  if (!joint) return;
  out << "\nvelocity law found from each log alone (--fit): X speed fixed at "
      << params.blind_area_counts
      << " counts over a whole number of ticks, the tick count whose (a, b) region lies closest "
         "in b to the thesis text's law ("
      << params.prior.a << ", " << params.prior.b << ")\n";
  for (const auto& r : runs) {
    if (!r.fit) {
      out << fmt("  %-13s no law reproduces every testable row\n", r.name.c_str());
      continue;
    }
    out << fmt("  %-13s %3d ticks %8.2f counts/s  %s  centre reproduces %d/%d\n", r.name.c_str(),
               r.fit->ticks, r.fit->x_counts_per_s, region_text(r.fit->region).c_str(),
               r.fit_reproduced, r.testable);
  }
  out << fmt("  %-13s %s  centre reproduces %d/%d; a = %g, b = %g reproduces %d/%d\n", "all runs",
             region_text(joint->region).c_str(), joint->reproduced_by_centre, joint->rows,
             params.law.a, params.law.b, joint->reproduced_by_params_law, joint->rows);
}

std::string thesis_replay_yaml(const std::string& source, const std::vector<ThesisRunReplay>& runs,
                               const ThesisReplayParams& params,
                               const std::optional<JointFit>& joint) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "source" << YAML::Value << source;
  y << YAML::Key << "velocity_law" << YAML::Value << YAML::BeginMap;
  emit_number(y, "a", params.law.a);
  emit_number(y, "b", params.law.b);
  y << YAML::EndMap;
  y << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : runs) emit_run(y, r);
  y << YAML::EndSeq;
  if (joint) emit_joint_fit(y, *joint);
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace lf::app
