#include "run_replay.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "calibration_procedure_log.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_format.h"
#include "lf/log/event_log_reader.h"
#include "lf/runtime/replay_harness.h"
#include "run_config_loader.h"

namespace lf::app {
namespace {

std::string seconds(Time t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", to_seconds(t));
  return buf;
}

std::string mm(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

int adjustments(const std::vector<Output>& outputs) {
  int n = 0;
  for (const auto& o : outputs) {
    for (const auto& d : o.diagnostics) n += d.refocus() != nullptr;
  }
  return n;
}

/// The pre-run's Z counts per mm as the recorded run reported it (0 when it never got there).
double recorded_z_counts_per_laser_mm(const std::vector<EventRecord>& records) {
  for (const auto& r : records) {
    if (r.output.prerun) return r.output.prerun->z_counts_per_laser_mm;
  }
  return 0.0;
}

/// Commanded Z target after each output during the scan (the newest Z move), nullopt elsewhere.
std::vector<std::optional<std::int64_t>> z_targets(const std::vector<Output>& outputs) {
  std::vector<std::optional<std::int64_t>> out;
  std::optional<std::int64_t> target;
  for (const auto& o : outputs) {
    for (const auto& c : o.commands) {
      const auto* a = std::get_if<AxisCommand>(&c);
      if (a && a->axis == AxisId::kZ && a->kind == AxisCommand::Kind::kMoveAbsolute) {
        target = a->value;
      }
    }
    out.push_back(o.state == ControllerState::kScanning ? target : std::nullopt);
  }
  return out;
}

struct TargetDifference {
  int compared = 0;
  int differing = 0;
  double mean_abs_mm = 0.0;
  double max_abs_mm = 0.0;
};

TargetDifference compare_targets(const std::vector<Output>& recorded,
                                 const std::vector<Output>& replayed, double counts_per_mm) {
  const auto a = z_targets(recorded);
  const auto b = z_targets(replayed);
  TargetDifference d;
  double sum = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (!a[i] || !b[i]) continue;
    ++d.compared;
    // In double: a recorded target may be anything a log holds (INT64_MIN from a controller that
    // overflowed), and the difference of two int64 can overflow.
    const double diff_mm = std::abs(static_cast<double>(*a[i]) - static_cast<double>(*b[i])) /
                           (counts_per_mm > 0 ? counts_per_mm : 1.0);
    if (diff_mm > 0) ++d.differing;
    sum += diff_mm;
    d.max_abs_mm = std::max(d.max_abs_mm, diff_mm);
  }
  d.mean_abs_mm = d.compared ? sum / d.compared : 0.0;
  return d;
}

/// What a replay found: the outputs against the recorded ones, and for a what-if the refocus
/// adjustments and Z targets of both.
struct ReplayReport {
  const RunReplayOptions& options;
  const EventLog& log;
  const ReplayResult& result;
  int adjustments_recorded = 0;
  int adjustments_replayed = 0;
  TargetDifference targets;
};

void print_identity(const ReplayReport& r, std::ostream& out) {
  const std::size_t n = r.result.dispatched;
  if (r.result.identical == n) {
    out << "  " << n << "/" << n << " outputs identical\n";
    return;
  }
  const auto& d = *r.result.first_divergence;
  out << "  " << r.result.identical << "/" << n << " outputs identical; first divergence at input "
      << d.index << ", t = " << seconds(d.t) << " s\n";
  out << "    input     " << to_json(r.log.records[d.index].input) << "\n";
  out << "    expected  " << to_json(d.expected) << "\n";
  out << "    got       " << to_json(d.got) << "\n";
}

void print_what_if(const ReplayReport& r, std::ostream& out) {
  out << "  what-if      ";
  for (const auto& s : r.options.settings) out << s << " ";
  out << "\n  outputs      " << r.result.identical << "/" << r.result.dispatched << " identical";
  if (r.result.first_divergence) {
    out << "; first divergence at input " << r.result.first_divergence->index
        << ", t = " << seconds(r.result.first_divergence->t) << " s";
  }
  out << "\n  adjustments  " << r.adjustments_recorded << " recorded, " << r.adjustments_replayed
      << " replayed\n";
  out << "  Z targets    during the scan the commanded Z target differs at " << r.targets.differing
      << " of " << r.targets.compared << " inputs: mean " << mm(r.targets.mean_abs_mm)
      << " mm, max " << mm(r.targets.max_abs_mm) << " mm\n";
  out << "  (open loop: the replayed controller sees the recorded positions, not what its own "
         "commands would have done; run 'linefocus scan' for a closed-loop answer)\n";
}

void write_replay_yaml(const ReplayReport& r, const std::filesystem::path& path) {
  const ReplayResult& result = r.result;
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "run" << YAML::Value << r.options.run_dir.string();
  y << YAML::Key << "settings" << YAML::Value << YAML::Flow << r.options.settings;
  y << YAML::Key << "outputs" << YAML::Value << result.dispatched;
  y << YAML::Key << "identical" << YAML::Value << result.identical;
  y << YAML::Key << "truncated_final_record" << YAML::Value
    << r.log.truncated_final_record.has_value();
  if (result.first_divergence) {
    y << YAML::Key << "first_divergence" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "input" << YAML::Value << result.first_divergence->index;
    y << YAML::Key << "t_s" << YAML::Value
      << format_number(to_seconds(result.first_divergence->t));
    y << YAML::Key << "expected" << YAML::Value << to_json(result.first_divergence->expected);
    y << YAML::Key << "got" << YAML::Value << to_json(result.first_divergence->got);
    y << YAML::EndMap;
  }
  y << YAML::Key << "adjustments_recorded" << YAML::Value << r.adjustments_recorded;
  y << YAML::Key << "adjustments_replayed" << YAML::Value << r.adjustments_replayed;
  y << YAML::Key << "z_target_differences" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "compared" << YAML::Value << r.targets.compared;
  y << YAML::Key << "differing" << YAML::Value << r.targets.differing;
  y << YAML::Key << "mean_abs_mm" << YAML::Value << format_number(r.targets.mean_abs_mm);
  y << YAML::Key << "max_abs_mm" << YAML::Value << format_number(r.targets.max_abs_mm);
  y << YAML::EndMap;
  y << YAML::EndMap;
  write_file_atomically(path, std::string(y.c_str()) + "\n");
}

}  // namespace

int replay_run(const RunReplayOptions& options, std::ostream& out, std::ostream& err) {
  const std::filesystem::path config_path = options.run_dir / "config.yaml";
  const std::filesystem::path events_path = options.run_dir / "events.jsonl";
  const std::optional<ProcedureConfig> procedure = recorded_procedure(config_path.string());
  if (procedure && !options.settings.empty()) {
    throw InputError("--set: " + config_path.string() + " records a calibration procedure (" +
                     std::string(procedure_name(*procedure)) +
                     "), which replays as recorded; --set changes a scan's controller");
  }
  RunConfig cfg = load_run_config(config_path.string());
  for (const auto& s : options.settings) apply_setting(cfg, s, "--set");
  if (const auto conflict = config_conflict(cfg)) {
    throw InputError(config_path.string() + (options.settings.empty() ? "" : " with --set") +
                     ": " + conflict->problem);
  }
  const EventLog log = read_event_log(events_path.string());
  if (log.truncated_final_record)
    err << "linefocus: warning: " << *log.truncated_final_record << "\n";
  if (log.records.empty()) throw InputError(events_path.string() + ": no records to replay");

  const ReplayResult result = procedure ? replay_events(*make_procedure(*procedure), log.records)
                                        : replay_events(cfg.controller, log.records);
  const bool what_if = !options.settings.empty();
  const std::string replayed_by =
      procedure ? std::string(procedure_name(*procedure)) + " calibration procedure"
                : std::string("controller");
  out << "linefocus replay " << options.run_dir.string()
      << " (open loop: the recorded inputs, in order, through a fresh " << replayed_by
      << " built from config.yaml" << (what_if ? " and --set" : "") << ")\n";
  if (log.truncated_final_record) out << "  final record truncated: not replayed\n";

  std::vector<Output> recorded;
  recorded.reserve(log.records.size());
  for (const auto& r : log.records) recorded.push_back(r.output);
  const ReplayReport report{
      options,
      log,
      result,
      adjustments(recorded),
      adjustments(result.outputs),
      compare_targets(recorded, result.outputs, recorded_z_counts_per_laser_mm(log.records))};
  if (what_if) {
    print_what_if(report, out);
  } else {
    print_identity(report, out);
  }
  if (options.out_yaml) write_replay_yaml(report, *options.out_yaml);
  if (what_if) return 0;
  return result.identical == result.dispatched ? 0 : 1;
}

}  // namespace lf::app
