#include "harness_report.h"

#include <yaml-cpp/yaml.h>

#include "yaml_number.h"

namespace lf::app {
namespace {

const char* end_name(hw::RealtimeResult::End e) {
  switch (e) {
    case hw::RealtimeResult::End::kDone: return "done";
    case hw::RealtimeResult::End::kControllerFault: return "controller fault";
    case hw::RealtimeResult::End::kDeviceFault: return "device fault";
    case hw::RealtimeResult::End::kInterrupted: return "interrupted";
    case hw::RealtimeResult::End::kTimeLimit: return "time limit";
  }
  return "?";
}

void emit_warnings(YAML::Emitter& y, const std::vector<hw::RunWarning>& warnings) {
  y << YAML::Key << "warnings" << YAML::Value;
  // An empty list as "[]": a bare "warnings:" would read back as null.
  if (warnings.empty()) y << YAML::Flow;
  y << YAML::BeginSeq;
  for (const auto& w : warnings) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "t_s" << YAML::Value << YamlNumber{to_seconds(w.t)};
    y << YAML::Key << "text" << YAML::Value << YAML::DoubleQuoted << w.text;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
}

void emit_emulator(YAML::Emitter& y, const EmulatorReport& r) {
  y << YAML::Key << "emulator" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "z_moves" << YAML::Value << r.z_moves;
  y << YAML::Key << "z_moves_outside_safe_range" << YAML::Value << r.z_moves_outside_safe_range;
  y << YAML::Key << "z_stops" << YAML::Value << r.z_stops;
  y << YAML::Key << "x_stops" << YAML::Value << r.x_stops;
  y << YAML::Key << "z_moving_at_end" << YAML::Value << r.z_moving_at_end;
  y << YAML::Key << "x_moving_at_end" << YAML::Value << r.x_moving_at_end;
  y << YAML::Key << "fault_injected" << YAML::Value << !r.fault_injected.empty();
  y << YAML::EndMap;
}

void emit_camera(YAML::Emitter& y, const hw::CameraRecorderStats& c,
                 std::optional<std::int64_t> paused_cube_lines) {
  y << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "lines" << YAML::Value << c.lines;
  y << YAML::Key << "bad_frames" << YAML::Value << c.bad_frames;
  if (paused_cube_lines) y << YAML::Key << "paused_lines" << YAML::Value << *paused_cube_lines;
  y << YAML::Key << "error" << YAML::Value << YAML::DoubleQuoted << c.error.value_or("");
  y << YAML::EndMap;
}

}  // namespace

std::string harness_yaml(const hw::RealtimeResult& result, const EmulatorReport* emulator,
                         const hw::CameraRecorderStats* camera,
                         std::optional<std::int64_t> paused_cube_lines) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "end" << YAML::Value << YAML::DoubleQuoted << end_name(result.end);
  y << YAML::Key << "reason" << YAML::Value << YAML::DoubleQuoted << result.end_reason;
  y << YAML::Key << "duration_s" << YAML::Value << YamlNumber{result.duration_s};
  y << YAML::Key << "slow_handles" << YAML::Value << result.slow_handles;
  y << YAML::Key << "worst_handle_ms" << YAML::Value << YamlNumber{result.worst_handle_ms};
  emit_warnings(y, result.warnings);
  if (emulator) emit_emulator(y, *emulator);
  if (camera) emit_camera(y, *camera, paused_cube_lines);
  y << YAML::EndMap;
  return yaml_document(y);
}

}  // namespace lf::app
