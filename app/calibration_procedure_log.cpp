#include "calibration_procedure_log.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/log/atomic_file.h"
#include "yaml_file.h"
#include "yaml_number.h"

namespace lf::app {
namespace {

// Every value of each procedure's configuration, by the name the log gives it. One list serves
// the writer and the reader, so a value added to a configuration is added here once.
template <class Config, class Visit>
requires std::is_same_v<std::remove_const_t<Config>, XCountsCalibrationConfig>
void visit_fields(Config& c, Visit&& v) {
  v("block_length_mm", c.block_length_mm);
  v("back_off_mm", c.back_off_mm);
  v("margin_mm", c.margin_mm);
  v("sweep_speed_setting", c.sweep_speed_setting);
  v("travel_speed_setting", c.travel_speed_setting);
  v("planning_counts_per_mm", c.planning_counts_per_mm);
  v("min_step_mm", c.min_step_mm);
  v("tick_s", c.tick_s);
  v("laser_delay_s", c.laser_delay_s);
}

template <class Config, class Visit>
requires std::is_same_v<std::remove_const_t<Config>, LaserOffsetCalibrationConfig>
void visit_fields(Config& c, Visit&& v) {
  v("x_counts_per_mm", c.x_counts_per_mm);
  v("x_counts_per_mm_uncertainty", c.x_counts_per_mm_uncertainty);
  v("max_travel_mm", c.max_travel_mm);
  v("settle_mm", c.settle_mm);
  v("sweep_speed_setting", c.sweep_speed_setting);
  v("min_step_mm", c.min_step_mm);
  v("tick_s", c.tick_s);
  v("laser_delay_s", c.laser_delay_s);
}

template <class Config, class Visit>
requires std::is_same_v<std::remove_const_t<Config>, TiltCalibrationConfig>
void visit_fields(Config& c, Visit&& v) {
  v("x_counts_per_mm", c.x_counts_per_mm);
  v("x_counts_per_mm_uncertainty", c.x_counts_per_mm_uncertainty);
  v("back_off_mm", c.back_off_mm);
  v("sweep_mm", c.sweep_mm);
  v("raise_z_counts", c.raise_z_counts);
  v("sweep_speed_setting", c.sweep_speed_setting);
  v("travel_speed_setting", c.travel_speed_setting);
  v("z_speed_setting", c.z_speed_setting);
  v("min_step_mm", c.min_step_mm);
  v("tick_s", c.tick_s);
  v("laser_delay_s", c.laser_delay_s);
}

template <class Config, class Visit>
requires std::is_same_v<std::remove_const_t<Config>, ZVelocityCalibrationConfig>
void visit_fields(Config& c, Visit&& v) {
  v("settings", c.settings);
  v("run_s", c.run_s);
  v("pause_test_setting", c.pause_test_setting);
  v("far_counts", c.far_counts);
  v("return_speed_setting", c.return_speed_setting);
  v("microstep_max_setting", c.microstep_max_setting);
  v("tick_s", c.tick_s);
}

template <class Config, class Visit>
requires std::is_same_v<std::remove_const_t<Config>, FocusSweepProcedureConfig>
void visit_fields(Config& c, Visit&& v) {
  v("range_low_mm", c.sweep.range_low_mm);
  v("range_high_mm", c.sweep.range_high_mm);
  v("coarse_step_mm", c.sweep.coarse_step_mm);
  v("fine_step_mm", c.sweep.fine_step_mm);
  v("fine_half_span_mm", c.sweep.fine_half_span_mm);
  v("measure", c.measure);
  v("frames_per_step", c.frames_per_step);
  v("z_speed_setting", c.z_speed_setting);
  v("z_counts_per_mm", c.z_counts_per_mm);
  v("pick_z_mm", c.pick_z_mm);
  v("tick_s", c.tick_s);
}

/// The names, in the order ProcedureConfig's alternatives are.
constexpr std::string_view kNames[] = {"x-steps", "laser-offset", "tilt", "z-velocity", "focus"};

struct FieldWriter {
  YAML::Emitter& y;
  void operator()(const char* key, double v) {
    y << YAML::Key << key << YAML::Value << YamlNumber{v};
  }
  void operator()(const char* key, std::int64_t v) { y << YAML::Key << key << YAML::Value << v; }
  void operator()(const char* key, int v) { y << YAML::Key << key << YAML::Value << v; }
  void operator()(const char* key, const std::vector<std::int64_t>& v) {
    y << YAML::Key << key << YAML::Value << YAML::Flow << v;
  }
  void operator()(const char* key, FocusMeasure m) {
    y << YAML::Key << key << YAML::Value << std::string(to_string(m));
  }
  /// Left out when unset.
  void operator()(const char* key, const std::optional<double>& v) {
    if (v) (*this)(key, *v);
  }
};

/// Reads each field from the procedure's map, strictly: each present once, none unknown.
class FieldReader {
 public:
  FieldReader(const std::string& path, const YAML::Node& map) : path_(path), map_(map) {}

  void operator()(const char* key, double& v) {
    v = finite_number(path_, need(key), "procedure." + std::string(key));
    if (std::string_view(key) == "tick_s" && !(v > 0)) problem(key, "must be > 0");
  }
  void operator()(const char* key, std::int64_t& v) { v = whole(need(key), key); }
  void operator()(const char* key, int& v) {
    const std::int64_t w = whole(need(key), key);
    if (w < 1 || w > 1000000) problem(key, "out of range, must be 1 to 1000000");
    v = static_cast<int>(w);
  }
  void operator()(const char* key, FocusMeasure& m) {
    const YAML::Node n = need(key);
    try {
      m = parse_focus_measure(n.IsScalar() ? n.Scalar() : std::string());
    } catch (const InputError& e) {
      fail(path_, line_of(n), "procedure." + std::string(key), e.what());
    }
  }
  void operator()(const char* key, std::optional<double>& v) {
    if (!map_[key]) {
      v.reset();
      return;
    }
    double d = 0;
    (*this)(key, d);
    v = d;
  }
  void operator()(const char* key, std::vector<std::int64_t>& v) {
    const YAML::Node n = need(key);
    if (!n.IsSequence() || n.size() == 0) problem(key, "expected a list of speed settings");
    v.clear();
    for (const YAML::Node& item : n) v.push_back(whole(item, key));
  }

  /// Fails on a key no field has.
  void check_no_other_keys() const {
    for (const auto& entry : map_) {
      const std::string key = entry.first.Scalar();
      if (key == "name") continue;
      if (!read_.contains(key)) {
        fail(path_, line_of(entry.first), "procedure." + key, "unknown value of this procedure");
      }
    }
  }

 private:
  YAML::Node need(const char* key) {
    read_.insert(key);
    const YAML::Node n = map_[key];
    if (!n) fail(path_, line_of(map_), "procedure." + std::string(key), "missing");
    return n;
  }
  std::int64_t whole(const YAML::Node& n, const char* key) const {
    const double v = finite_number(path_, n, "procedure." + std::string(key));
    if (v != std::floor(v) || std::abs(v) > 9.0e15) {
      fail(path_, line_of(n), "procedure." + std::string(key), "expected a whole number");
    }
    return static_cast<std::int64_t>(v);
  }
  [[noreturn]] void problem(const char* key, const std::string& what) const {
    fail(path_, line_of(map_[key]), "procedure." + std::string(key), what);
  }

  const std::string& path_;
  const YAML::Node& map_;
  std::set<std::string> read_;
};

template <class Config>
ProcedureConfig read_fields(const std::string& path, const YAML::Node& map) {
  Config c;
  FieldReader reader(path, map);
  visit_fields(c, reader);
  reader.check_no_other_keys();
  return c;
}

}  // namespace

std::string_view procedure_name(const ProcedureConfig& config) { return kNames[config.index()]; }

std::string procedure_config_yaml(const ProcedureConfig& config) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "procedure" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << std::string(procedure_name(config));
  std::visit([&](const auto& c) { visit_fields(c, FieldWriter{y}); }, config);
  y << YAML::EndMap << YAML::EndMap;
  return yaml_document(y);
}

void write_procedure_run_config(const std::filesystem::path& path, const RunConfig& run,
                                const ProcedureConfig& config) {
  write_file_atomically(path, resolved_config_yaml(run) + procedure_config_yaml(config));
}

std::optional<ProcedureConfig> recorded_procedure(const std::string& config_yaml_path) {
  const YAML::Node root = load_yaml_file(config_yaml_path, "the run config");
  if (!root.IsMap() || !root["procedure"]) return std::nullopt;
  const YAML::Node map = root["procedure"];
  if (!map.IsMap()) fail(config_yaml_path, line_of(map), "procedure", "expected a mapping");
  const YAML::Node name = map["name"];
  if (!name || !name.IsScalar()) fail(config_yaml_path, line_of(map), "procedure.name", "missing");
  const std::string n = name.Scalar();
  if (n == kNames[0]) return read_fields<XCountsCalibrationConfig>(config_yaml_path, map);
  if (n == kNames[1]) return read_fields<LaserOffsetCalibrationConfig>(config_yaml_path, map);
  if (n == kNames[2]) return read_fields<TiltCalibrationConfig>(config_yaml_path, map);
  if (n == kNames[3]) return read_fields<ZVelocityCalibrationConfig>(config_yaml_path, map);
  if (n == kNames[4]) return read_fields<FocusSweepProcedureConfig>(config_yaml_path, map);
  fail(config_yaml_path, line_of(name), "procedure.name",
       "unknown procedure '" + n + "' (known: x-steps, laser-offset, tilt, z-velocity, focus)");
}

std::unique_ptr<Controller> make_procedure(const ProcedureConfig& config) {
  return std::visit(
      [](const auto& c) -> std::unique_ptr<Controller> {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, XCountsCalibrationConfig>) {
          return std::make_unique<XCountsCalibration>(c);
        } else if constexpr (std::is_same_v<C, LaserOffsetCalibrationConfig>) {
          return std::make_unique<LaserOffsetCalibration>(c);
        } else if constexpr (std::is_same_v<C, TiltCalibrationConfig>) {
          return std::make_unique<TiltCalibration>(c);
        } else if constexpr (std::is_same_v<C, ZVelocityCalibrationConfig>) {
          return std::make_unique<ZVelocityCalibration>(c);
        } else {
          return std::make_unique<FocusSweepProcedure>(c);
        }
      },
      config);
}

}  // namespace lf::app
