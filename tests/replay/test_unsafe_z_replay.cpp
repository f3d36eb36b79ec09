// Replayed logs with laser readings no sensor gives (1e308, -1e6, NaN, marked valid): the thesis
// policies once commanded INT64_MIN and -1516470645 counts for them. Now they are dropouts, no Z
// command leaves the travel, and the replay harness (in process and `linefocus replay`) still
// runs such logs to the end.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lf/core/scan_controller.h"
#include "lf/log/event_format.h"
#include "lf/log/event_log_reader.h"
#include "lf/runtime/replay_harness.h"
#include "lf/runtime/session.h"
#include "lf/sim/scene.h"
#include "recorded_run.h"
#include "replay_test_dir.h"
#include "run_cli.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

/// A short thesis run over the lego scene's first step, recorded.
std::vector<EventRecord> recorded_run(const ControllerConfig& config) {
  return test::record_sim_run(sim::load_scene(std::string(LF_SOURCE_DIR) + "/scenes/lego.yaml"),
                              config);
}

/// The valid laser inputs recorded in the scan between from_s and to_s after its start.
std::vector<std::size_t> scan_readings(const std::vector<EventRecord>& records, double from_s,
                                       double to_s) {
  std::optional<Time> scan_start;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!scan_start && records[i].output.state == ControllerState::kScanning) {
      scan_start = time_of(records[i].input);
    }
    const auto* s = std::get_if<DisplacementSample>(&records[i].input);
    if (!scan_start || !s || !s->valid()) continue;
    const double t_s = to_seconds(s->t_arrival - *scan_start);
    if (t_s >= from_s && t_s < to_s) out.push_back(i);
  }
  return out;
}

/// records with the readings at `at` replaced: valid with distance_mm, or invalid if nullopt.
std::vector<EventRecord> with_readings(std::vector<EventRecord> records,
                                       const std::vector<std::size_t>& at,
                                       std::optional<double> distance_mm) {
  for (std::size_t i : at) {
    auto& s = std::get<DisplacementSample>(records[i].input);
    s.status = distance_mm ? DistanceStatus::kValid : DistanceStatus::kNoTarget;
    s.distance_mm = distance_mm.value_or(0.0);
  }
  return records;
}

std::vector<std::vector<Command>> commands_of(const std::vector<Output>& outputs) {
  std::vector<std::vector<Command>> out;
  for (const auto& o : outputs) out.push_back(o.commands);
  return out;
}

int count_named(const std::vector<Output>& outputs, const std::string& name,
                const std::string& text_part = {}) {
  int n = 0;
  for (const auto& o : outputs) {
    for (const auto& d : o.diagnostics) {
      n += d.name == name && d.text.find(text_part) != std::string::npos;
    }
  }
  return n;
}

void expect_z_inside(const std::vector<Output>& outputs, const ControllerConfig& config,
                     const std::string& what) {
  int moves = 0;
  for (const auto& o : outputs) {
    for (const auto& c : o.commands) {
      const auto* a = std::get_if<AxisCommand>(&c);
      if (!a || a->axis != AxisId::kZ || a->kind != AxisCommand::Kind::kMoveAbsolute) continue;
      ++moves;
      EXPECT_GE(a->value, config.z_low_counts) << what;
      EXPECT_LE(a->value, config.z_high_counts) << what;
    }
  }
  EXPECT_GT(moves, 2) << what;  // the pre-run's two and refocus moves
}

TEST(UnsafeZReplay, ReadingsThatAreNoDistanceReplayAsDropouts) {
  ControllerConfig recorded_config;
  recorded_config.scan_length_mm = 30;
  const std::vector<EventRecord> records = recorded_run(recorded_config);
  // Bursts of a second or more, each long enough to hold the newest reading a refocus aims at.
  const auto huge = scan_readings(records, 2.0, 4.0);
  const auto negative = scan_readings(records, 6.0, 8.0);
  const auto nan = scan_readings(records, 10.0, 11.0);
  ASSERT_GE(huge.size(), 10u);
  ASSERT_GE(negative.size(), 10u);
  ASSERT_GE(nan.size(), 5u);
  const std::size_t corrupted = huge.size() + negative.size() + nan.size();
  auto corrupt = with_readings(records, huge, 1e308);
  corrupt = with_readings(corrupt, negative, -1e6);
  corrupt = with_readings(corrupt, nan, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> all = huge;
  all.insert(all.end(), negative.begin(), negative.end());
  all.insert(all.end(), nan.begin(), nan.end());
  const auto dropouts = with_readings(records, all, std::nullopt);
  // A control: plausible readings 3 mm off in the same places change what the policy commands,
  // so the bursts lie where it reads.
  auto shifted = records;
  for (std::size_t i : all) std::get<DisplacementSample>(shifted[i].input).distance_mm += 3.0;

  for (FocusPolicy policy : {FocusPolicy::kThesis, FocusPolicy::kThesisCompat}) {
    ControllerConfig config = recorded_config;
    config.policy = policy;
    const std::string name(to_string(policy));
    // The Session inside replay_events throws for a Z command outside the travel.
    ReplayResult got;
    ASSERT_NO_THROW(got = replay_events(config, corrupt)) << name;
    ASSERT_EQ(got.dispatched, records.size()) << name;
    ASSERT_EQ(got.outputs.back().state, ControllerState::kDone) << name;
    expect_z_inside(got.outputs, config, name);
    EXPECT_EQ(count_named(got.outputs, "warning", "taken as a dropout"), 1) << name;
    EXPECT_EQ(count_named(got.outputs, "laser_rejected"), 1) << name;
    for (const auto& o : got.outputs) {
      for (const auto& d : o.diagnostics) {
        if (d.name == "laser_rejected") {
          EXPECT_EQ(d.value("readings"), static_cast<double>(corrupted)) << name;
        }
      }
    }
    EXPECT_EQ(count_named(got.outputs, "z_clamped"), 0) << name;

    const ReplayResult as_dropouts = replay_events(config, dropouts);
    EXPECT_EQ(commands_of(got.outputs), commands_of(as_dropouts.outputs)) << name;
    const ReplayResult control = replay_events(config, shifted);
    EXPECT_NE(commands_of(control.outputs), commands_of(as_dropouts.outputs)) << name;
  }
}

/// Writes records as events.jsonl next to a copy of the recorded run's config.yaml.
void write_run(const fs::path& dir, const fs::path& config_yaml,
               const std::vector<EventRecord>& records) {
  fs::create_directories(dir);
  fs::copy_file(config_yaml, dir / "config.yaml", fs::copy_options::overwrite_existing);
  std::ofstream f(dir / "events.jsonl", std::ios::binary);
  for (const auto& r : records) f << to_json_record(r.index, r.input, r.output) << "\n";
  ASSERT_TRUE(f.good());
}

TEST(UnsafeZReplay, TheReplayCommandRunsALogWithOutOfRangeReadings) {
  const fs::path dir = test::fresh_test_dir();
  const std::string scene = std::string("'") + LF_SOURCE_DIR + "/scenes/lego.yaml'";
  auto r = test::run_linefocus(
      "scan " + scene + " --no-cube --set controller.scan_length_mm=30 --out run", dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const EventLog log = read_event_log((dir / "run" / "events.jsonl").string());
  const auto huge = scan_readings(log.records, 2.0, 4.0);
  const auto negative = scan_readings(log.records, 6.0, 8.0);
  ASSERT_FALSE(huge.empty());
  ASSERT_FALSE(negative.empty());
  auto corrupt = with_readings(log.records, huge, 1e308);
  corrupt = with_readings(corrupt, negative, -1e6);
  write_run(dir / "corrupt", dir / "run" / "config.yaml", corrupt);
  // The log reads back as written: 1e308 and -1e6 are finite.
  const EventLog back = read_event_log((dir / "corrupt" / "events.jsonl").string());
  ASSERT_EQ(back.records.size(), corrupt.size());
  EXPECT_EQ(std::get<DisplacementSample>(back.records[huge[0]].input).distance_mm, 1e308);

  // The recorded outputs are the clean run's: the replay differs first where the first bad
  // reading is warned about, and goes on to the end.
  r = test::run_linefocus("replay corrupt", dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("first divergence at input " + std::to_string(huge[0]) + ","),
            std::string::npos)
      << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("taken as a dropout"), std::string::npos) << r.stdout_text;
  EXPECT_EQ(r.stderr_text.find("failed"), std::string::npos) << r.stderr_text;

  // A log recorded by a controller that did send Z past the travel (as the thesis policy once
  // did for 1e308): the replay reports the difference, its own command inside.
  auto sent_past = log.records;
  std::optional<std::size_t> refocus;
  for (std::size_t i = 0; i < sent_past.size() && !refocus; ++i) {
    if (sent_past[i].output.state != ControllerState::kScanning) continue;
    for (Command& c : sent_past[i].output.commands) {
      auto* a = std::get_if<AxisCommand>(&c);
      if (a && a->axis == AxisId::kZ && a->kind == AxisCommand::Kind::kMoveAbsolute) {
        a->value = std::numeric_limits<std::int64_t>::min();
        refocus = i;
      }
    }
  }
  ASSERT_TRUE(refocus);
  write_run(dir / "sent_past", dir / "run" / "config.yaml", sent_past);
  r = test::run_linefocus("replay sent_past", dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.stdout_text << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("first divergence at input " + std::to_string(*refocus) + ","),
            std::string::npos)
      << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("-9223372036854775808"), std::string::npos) << r.stdout_text;

  // A what-if with a narrower travel and the other thesis policy: a report, no command outside.
  for (const std::string policy : {"thesis", "thesis-compat"}) {
    r = test::run_linefocus("replay corrupt --set controller.policy=" + policy +
                                " --set controller.z_low_counts=990000",
                            dir.string());
    EXPECT_EQ(r.exit_code, 0) << policy << "\n" << r.stdout_text << r.stderr_text;
    EXPECT_NE(r.stdout_text.find("what-if"), std::string::npos) << r.stdout_text;
  }
}

}  // namespace
}  // namespace lf
