#include "calibration_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "config_keys.h"
#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "lf/log/event_format.h"
#include "run_config.h"
#include "yaml_file.h"

namespace lf::app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const YAML::Node& at, const std::string& key,
                       const std::string& problem) {
  app::fail(path, line_of(at), key, problem);
}

/// Every value the file holds is a config key's (calibration.*) and goes through that key's range
/// in the key table (config_keys.h); where each came from, for the errors that name it.
class Ranges {
 public:
  explicit Ranges(const std::string& path) : path_(path) {}

  /// Fails naming the file key unless v is a good value of config_key.
  void check(const YAML::Node& at, const std::string& file_key, const std::string& config_key,
             double v) {
    // Only the key's range and type are wanted, not scratch_'s value.
    const auto check_range = [&](const KeySpec& spec, const auto& field) {
      if (const auto problem = value_problem(spec, field, v)) {
        fail(path_, at, file_key, format_number(v) + ": " + *problem + " (as " + config_key + ")");
      }
    };
    const bool known = visit_config_key(std::as_const(scratch_), config_key, check_range);
    if (!known) throw std::logic_error("calibration file: no config key " + config_key);
    origins_[config_key] = {line_of(at), file_key};
  }

  /// The file's values against each other, as check_config does a run's.
  void check_together(const CalibrationFile& f) {
    apply_calibration(f, scratch_.controller.calibration);
    const auto conflict = config_conflict(scratch_);
    if (!conflict) return;
    const auto it = origins_.find(conflict->key);
    const auto [line, file_key] =
        it != origins_.end() ? it->second : std::pair<int, std::string>{0, ""};
    app::fail(path_, line, file_key, conflict->problem);
  }

 private:
  const std::string& path_;
  RunConfig scratch_;
  std::map<std::string, std::pair<int, std::string>> origins_;
};

/// A mapping's entries: only the allowed keys, each once.
void check_keys(const std::string& path, const YAML::Node& node, const std::string& key,
                const std::set<std::string>& allowed) {
  if (!node.IsMap()) fail(path, node, key, "expected a mapping");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const std::string full = key.empty() ? name : key + "." + name;
    if (!allowed.count(name)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(path, kv.first, full, "unknown key (expected " + list + ")");
    }
    if (!seen.insert(name).second) fail(path, kv.first, full, "duplicate key");
  }
}

class EntryReader {
 public:
  EntryReader(const std::string& path, const YAML::Node& node, std::string key,
              std::set<std::string> allowed)
      : path_(path), node_(node), key_(std::move(key)) {
    check_keys(path_, node, key_, allowed);
  }
  double number(const std::string& name, bool required = true, double fallback = 0.0) const {
    const YAML::Node v = node_[name];
    if (!v) {
      if (required) fail(path_, node_, key_ + "." + name, "missing");
      return fallback;
    }
    return finite_number(path_, v, key_ + "." + name);
  }
  /// A value of config_key (its range): `name` itself, or its `value` when it is an estimate.
  double ranged(Ranges& ranges, const std::string& name, const std::string& config_key,
                std::optional<double> fallback = std::nullopt) const {
    const YAML::Node v = node_[name];
    if (!v && fallback) return *fallback;
    const double x = number(name);
    ranges.check(v, key_ + "." + name, config_key, x);
    return x;
  }
  std::string text(const std::string& name) const {
    const YAML::Node v = node_[name];
    if (!v) return {};
    if (!v.IsScalar()) fail(path_, v, key_ + "." + name, "expected text");
    return v.Scalar();
  }
  Estimate estimate(Ranges& ranges, const std::string& name, const std::string& config_key) const {
    const YAML::Node v = node_[name];
    if (!v) fail(path_, node_, key_ + "." + name, "missing");
    const EntryReader r(path_, v, key_ + "." + name, {"value", "uncertainty"});
    return {r.ranged(ranges, "value", config_key), r.uncertainty()};
  }
  /// 1 sigma: finite and >= 0; 0 when absent.
  double uncertainty() const {
    const double u = number("uncertainty", false);
    if (u < 0) fail(path_, node_["uncertainty"], key_ + ".uncertainty", "must be >= 0");
    return u;
  }
  CalibrationProvenance provenance() const { return {text("method"), text("date"), text("rig")}; }
  const YAML::Node& node() const { return node_; }

 private:
  const std::string& path_;
  YAML::Node node_;
  std::string key_;
};

CalibrationEntry read_entry(const std::string& path, Ranges& ranges, const YAML::Node& n,
                            const std::string& key) {
  const EntryReader r(path, n, key, {"value", "uncertainty", "method", "date", "rig"});
  CalibrationEntry e;
  e.estimate = {r.ranged(ranges, "value", "calibration." + key), r.uncertainty()};
  e.provenance = r.provenance();
  return e;
}

ZVelocityEntry read_z_velocity(const std::string& path, Ranges& ranges, const YAML::Node& n) {
  const EntryReader r(path, n, "z_velocity",
                      {"method", "date", "rig", "microstep_max_setting", "speed_counts_per_s",
                       "accel_counts_per_s2", "decel_counts_per_s2", "latency_s", "pause_s"});
  ZVelocityEntry z;
  z.provenance = r.provenance();
  z.microstep_max_setting = static_cast<std::int64_t>(
      r.ranged(ranges, "microstep_max_setting", "calibration.z_microstep_max_setting", 600.0));
  const YAML::Node speeds = n["speed_counts_per_s"];
  if (!speeds || !speeds.IsMap()) fail(path, n, "z_velocity.speed_counts_per_s", "missing");
  std::set<std::string> names;
  for (auto s : kZSpeedSettings) names.insert(std::to_string(s));
  const EntryReader sr(path, speeds, "z_velocity.speed_counts_per_s", names);
  for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
    const std::string name = std::to_string(kZSpeedSettings[i]);
    if (speeds[name]) {
      z.speed_counts_per_s[i] =
          sr.estimate(ranges, name, "calibration.z_speed.setting_" + name + "_counts_per_s");
    }
  }
  z.accel_counts_per_s2 =
      r.estimate(ranges, "accel_counts_per_s2", "calibration.z_accel_counts_per_s2");
  z.decel_counts_per_s2 =
      r.estimate(ranges, "decel_counts_per_s2", "calibration.z_decel_counts_per_s2");
  z.latency_s = r.estimate(ranges, "latency_s", "calibration.z_latency_s");
  z.pause_s = r.estimate(ranges, "pause_s", "calibration.z_pause_s");
  return z;
}

void emit_estimate(YAML::Emitter& out, const Estimate& e) {
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "value" << YAML::Value << format_number(e.value);
  out << YAML::Key << "uncertainty" << YAML::Value << format_number(e.uncertainty);
  out << YAML::EndMap;
}

void emit_provenance(YAML::Emitter& out, const CalibrationProvenance& p) {
  out << YAML::Key << "method" << YAML::Value << YAML::DoubleQuoted << p.method;
  out << YAML::Key << "date" << YAML::Value << YAML::DoubleQuoted << p.date;
  out << YAML::Key << "rig" << YAML::Value << YAML::DoubleQuoted << p.rig;
}

void emit_entry(YAML::Emitter& out, const char* key, const std::optional<CalibrationEntry>& e) {
  if (!e) return;
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "value" << YAML::Value << format_number(e->estimate.value);
  out << YAML::Key << "uncertainty" << YAML::Value << format_number(e->estimate.uncertainty);
  emit_provenance(out, e->provenance);
  out << YAML::EndMap;
}

std::optional<std::time_t> parse_utc(const std::string& date) {
  std::tm tm{};
  char z = 0;
  if (std::sscanf(date.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &z) != 7 ||
      z != 'Z') {
    return std::nullopt;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return timegm(&tm);
}

}  // namespace

std::string default_calibration_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "linefocus" / "calibration.yaml").string();
  const char* home = std::getenv("HOME");
  return (fs::path(home && *home ? home : ".") / ".config" / "linefocus" / "calibration.yaml")
      .string();
}

CalibrationFile read_calibration_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "the calibration file");
  CalibrationFile f;
  if (root.IsNull()) return f;
  if (!root.IsMap()) fail(path, root, "", "expected a mapping of calibrations");
  check_keys(path, root, "",
             {"x_counts_per_mm", "laser_offset_mm", "laser_delay_s", "laser_tilt_deg",
              "z_counts_per_mm", "z_velocity"});
  Ranges ranges(path);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "x_counts_per_mm") {
      f.x_counts_per_mm = read_entry(path, ranges, kv.second, key);
    } else if (key == "laser_offset_mm") {
      f.laser_offset_mm = read_entry(path, ranges, kv.second, key);
    } else if (key == "laser_delay_s") {
      f.laser_delay_s = read_entry(path, ranges, kv.second, key);
    } else if (key == "laser_tilt_deg") {
      f.laser_tilt_deg = read_entry(path, ranges, kv.second, key);
    } else if (key == "z_counts_per_mm") {
      f.z_counts_per_mm = read_entry(path, ranges, kv.second, key);
    } else if (key == "z_velocity") {
      f.z_velocity = read_z_velocity(path, ranges, kv.second);
    }
  }
  ranges.check_together(f);
  return f;
}

std::optional<std::string> calibration_problem(const CalibrationFile& file) {
  RunConfig scratch;
  apply_calibration(file, scratch.controller.calibration);
  std::optional<std::string> out_of_range;  // the first calibration.* key's
  visit_config_keys(std::as_const(scratch), [&](const KeySpec& spec, const auto& field) {
    if (out_of_range || !spec.key.starts_with("calibration.")) return;
    const auto v = static_cast<double>(field);
    if (const auto problem = value_problem(spec, field, v)) {
      out_of_range = std::string(spec.key) + " = " + format_number(v) + ": " + *problem;
    }
  });
  if (out_of_range) return out_of_range;
  std::vector<const Estimate*> estimates;
  for (const auto* e : {&file.x_counts_per_mm, &file.laser_offset_mm, &file.laser_delay_s,
                        &file.laser_tilt_deg, &file.z_counts_per_mm}) {
    if (*e) estimates.push_back(&(*e)->estimate);
  }
  if (file.z_velocity) {
    for (const auto& e : file.z_velocity->speed_counts_per_s) estimates.push_back(&e);
    for (const auto* e :
         {&file.z_velocity->accel_counts_per_s2, &file.z_velocity->decel_counts_per_s2,
          &file.z_velocity->latency_s, &file.z_velocity->pause_s}) {
      estimates.push_back(e);
    }
  }
  for (const Estimate* e : estimates) {
    if (!std::isfinite(e->uncertainty) || e->uncertainty < 0) {
      return "an uncertainty of " + format_number(e->uncertainty) + ": must be a finite value >= 0";
    }
  }
  if (const auto conflict = config_conflict(scratch)) return conflict->problem;
  return std::nullopt;
}

void write_calibration_file(const std::string& path, const CalibrationFile& f) {
  YAML::Emitter out;
  out << YAML::Comment(
      "linefocus calibration: written by 'linefocus calibrate', read by "
      "'linefocus scan'");
  out << YAML::BeginMap;
  emit_entry(out, "x_counts_per_mm", f.x_counts_per_mm);
  emit_entry(out, "laser_offset_mm", f.laser_offset_mm);
  emit_entry(out, "laser_delay_s", f.laser_delay_s);
  emit_entry(out, "laser_tilt_deg", f.laser_tilt_deg);
  emit_entry(out, "z_counts_per_mm", f.z_counts_per_mm);
  if (f.z_velocity) {
    const ZVelocityEntry& z = *f.z_velocity;
    out << YAML::Key << "z_velocity" << YAML::Value << YAML::BeginMap;
    emit_provenance(out, z.provenance);
    out << YAML::Key << "microstep_max_setting" << YAML::Value << z.microstep_max_setting;
    out << YAML::Key << "speed_counts_per_s" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
      if (!(z.speed_counts_per_s[i].value > 0)) continue;
      out << YAML::Key << kZSpeedSettings[i] << YAML::Value;
      emit_estimate(out, z.speed_counts_per_s[i]);
    }
    out << YAML::EndMap;
    const std::pair<const char*, const Estimate*> ramps[] = {
        {"accel_counts_per_s2", &z.accel_counts_per_s2},
        {"decel_counts_per_s2", &z.decel_counts_per_s2},
        {"latency_s", &z.latency_s},
        {"pause_s", &z.pause_s}};
    for (const auto& [name, e] : ramps) {
      out << YAML::Key << name << YAML::Value;
      emit_estimate(out, *e);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  write_file_atomically(target, std::string(out.c_str()) + "\n");
}

void apply_calibration(const CalibrationFile& f, CalibrationBelief& b) {
  if (f.x_counts_per_mm) b.x_counts_per_mm = f.x_counts_per_mm->estimate.value;
  if (f.laser_offset_mm) b.laser_offset_mm = f.laser_offset_mm->estimate.value;
  if (f.laser_delay_s) b.laser_delay_s = f.laser_delay_s->estimate.value;
  if (f.laser_tilt_deg) b.laser_tilt_deg = f.laser_tilt_deg->estimate.value;
  if (f.z_counts_per_mm) b.z_counts_per_mm = f.z_counts_per_mm->estimate.value;
  if (f.z_velocity) {
    const ZVelocityEntry& z = *f.z_velocity;
    for (std::size_t i = 0; i < kZSpeedSettings.size(); ++i) {
      b.z_speed_counts_per_s[i] = z.speed_counts_per_s[i].value;
    }
    b.z_microstep_max_setting = z.microstep_max_setting;
    b.z_accel_counts_per_s2 = z.accel_counts_per_s2.value;
    b.z_decel_counts_per_s2 = z.decel_counts_per_s2.value;
    b.z_latency_s = z.latency_s.value;
    b.z_pause_s = z.pause_s.value;
  }
}

std::vector<std::string> stale_entries(const CalibrationFile& f, const std::string& rig,
                                       std::chrono::system_clock::time_point now,
                                       int max_age_days) {
  std::vector<std::string> out;
  auto check = [&](const char* name, const CalibrationProvenance& p) {
    if (p.rig != rig) {
      out.push_back(std::string(name) + " was measured on rig '" + p.rig + "', this is '" + rig +
                    "'");
      return;
    }
    const auto t = parse_utc(p.date);
    if (!t) {
      out.push_back(std::string(name) + " has no valid date");
      return;
    }
    const double age_days = std::difftime(std::chrono::system_clock::to_time_t(now), *t) / 86400;
    if (age_days > max_age_days) {
      out.push_back(std::string(name) + " is " + std::to_string(static_cast<int>(age_days)) +
                    " days old");
    }
  };
  if (f.x_counts_per_mm) check("x_counts_per_mm", f.x_counts_per_mm->provenance);
  if (f.laser_offset_mm) check("laser_offset_mm", f.laser_offset_mm->provenance);
  if (f.laser_delay_s) check("laser_delay_s", f.laser_delay_s->provenance);
  if (f.laser_tilt_deg) check("laser_tilt_deg", f.laser_tilt_deg->provenance);
  if (f.z_counts_per_mm) check("z_counts_per_mm", f.z_counts_per_mm->provenance);
  if (f.z_velocity) check("z_velocity", f.z_velocity->provenance);
  return out;
}

std::string utc_date(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace lf::app
