// The real-time harness over the protocol emulators: real drivers, real pseudo-terminals, the
// wall clock. A scripted controller stands in for the scan controller so each test knows exactly
// which commands went out; the faults are injected in the emulators.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "lf/hw/ild1302_emulator.h"
#include "lf/hw/ild1302_sensor.h"
#include "lf/hw/pty_pair.h"
#include "lf/hw/realtime_harness.h"
#include "lf/hw/ximc_axis.h"
#include "lf/hw/ximc_emulator.h"
#include "lf/hw/ximc_request_log.h"
#include "lf/io/ild1302.h"
#include "lf/log/event_log_reader.h"
#include "lf/log/event_log_writer.h"

namespace lf::hw {
namespace {

using namespace std::chrono_literals;

constexpr std::int64_t kSafeMin = 10000, kSafeMax = 50000, kStart = 20000;
constexpr std::uint16_t kRaw = 2000;

/// Starts a long Z move, then ticks every 50 ms; after `z_targets` are sent (one per tick) and
/// `done_after_ticks` ticks it stops both axes and is done.
class ScriptedController final : public Controller {
 public:
  ScriptedController(std::vector<std::int64_t> z_targets, int done_after_ticks)
      : z_targets_(std::move(z_targets)), done_after_(done_after_ticks) {}
  Output handle(const Input& in) override {
    Output out;
    if (const auto* r = std::get_if<OperatorRequest>(&in)) {
      if (r->kind == OperatorRequest::Kind::kStartScan) {
        state_ = ControllerState::kScanning;
        out.commands.push_back(set_speed(AxisId::kZ, 1000));
        out.commands.push_back(move_absolute(AxisId::kZ, kStart + 20000));
      } else {
        stop(out);
      }
    } else if (std::holds_alternative<TimerTick>(in) && state_ == ControllerState::kScanning) {
      if (next_ < z_targets_.size()) out.commands.push_back(move_absolute(AxisId::kZ, z_targets_[next_++]));
      if (++ticks_ >= done_after_) stop(out);
    }
    out.state = state_;
    if (state_ == ControllerState::kScanning && !std::holds_alternative<AxisState>(in) &&
        !std::holds_alternative<DisplacementSample>(in)) {
      out.wake_at = time_of(in) + 50ms;
    }
    return out;
  }
  ControllerState state() const override { return state_; }
  int ticks() const { return ticks_; }

 private:
  void stop(Output& out) {
    out.commands.push_back(stop_axis(AxisId::kX));
    out.commands.push_back(stop_axis(AxisId::kZ));
    out.end = RunEnd{RunEnd::Kind::kDone, "script finished"};
    state_ = ControllerState::kDone;
  }
  std::vector<std::int64_t> z_targets_;
  std::size_t next_ = 0;
  int done_after_;
  int ticks_ = 0;
  ControllerState state_ = ControllerState::kIdle;
};

/// Emulated laser and two XIMC stages on pseudo-terminals, the real drivers on the slave side.
struct EmulatedBench {
  PtyPair laser_pty, x_pty, z_pty;
  Ild1302Emulator laser_emu{laser_pty, kRaw, 2ms};
  XimcEmulator x_emu{x_pty.open_master(), 1000000, 1750};
  XimcEmulator z_emu{z_pty.open_master(), kStart, 4027};
  RealtimeClock clock;
  PosixSerialPort laser_port{laser_pty.slave_path(), SerialConfig{115200, 1}};
  PosixSerialPort x_port{x_pty.slave_path(), SerialConfig{115200, 2}};
  PosixSerialPort z_port{z_pty.slave_path(), SerialConfig{115200, 2}};
  Ild1302Sensor laser{laser_port, Ild1302SensorConfig{}, [c = clock] { return c.now(); }};
  XimcAxis x{x_port, XimcAxisConfig{AxisId::kX, 0, 2000000, 1000, 1000, 300ms},
             [c = clock] { return c.now(); }};
  XimcAxis z{z_port, XimcAxisConfig{AxisId::kZ, kSafeMin, kSafeMax, 1000, 1000, 300ms},
             [c = clock] { return c.now(); }};

  RealtimeResult run(Controller& controller, const std::string& log_path,
                     const std::atomic<bool>* interrupt = nullptr) {
    RealtimeDevices d;
    d.stages = {stage_link(x, "X stage"), stage_link(z, "Z stage")};
    d.laser = &laser;
    RealtimeParams p;
    p.laser.invalid_limit = 1s;
    p.laser.silence_limit = 500ms;
    RealtimeHarness harness(d, p, clock);
    EventLogWriter log(log_path);
    Session session(controller, &log);
    return harness.run(session, interrupt);
  }
};

std::string log_path(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(LF_BINARY_DIR) / "test-work" / "realtime";
  std::filesystem::create_directories(dir);
  return (dir / (name + ".jsonl")).string();
}

/// Every request the emulator received, in order.
std::vector<XimcSentRequest> requests(const XimcEmulator& emu) {
  return split_ximc_requests(emu.received());
}
bool got_stop(const XimcEmulator& emu) {
  for (const auto& r : requests(emu)) {
    if (r.name == "sstp") return true;
  }
  return false;
}

/// Runs the injection after `delay` on its own thread.
class Later {
 public:
  Later(std::chrono::milliseconds delay, std::function<void()> f)
      : thread_([delay, f = std::move(f)] {
          std::this_thread::sleep_for(delay);
          f();
        }) {}
  ~Later() { thread_.join(); }

 private:
  std::thread thread_;
};

void expect_readable_log(const std::string& path) {
  const EventLog log = read_event_log(path);
  ASSERT_GT(log.records.size(), 3u);
  EXPECT_FALSE(log.truncated_final_record);
  // The log ends with the controller's stop (dispatched by the harness).
  const auto* req = std::get_if<OperatorRequest>(&log.records.back().input);
  ASSERT_NE(req, nullptr);
  EXPECT_EQ(req->kind, OperatorRequest::Kind::kStop);
}

TEST(RealtimeHarness, RunsTheControllerOnTicksAndLogsEveryInput) {
  EmulatedBench bench;
  ScriptedController controller({}, 6);
  const std::string path = log_path("completes");
  const RealtimeResult r = bench.run(controller, path);
  ASSERT_TRUE(r.ok()) << r.end_reason;
  EXPECT_EQ(r.end_reason, "script finished");
  EXPECT_EQ(controller.ticks(), 6);
  const EventLog log = read_event_log(path);
  int ticks = 0, x_states = 0, z_states = 0, valid = 0;
  for (const auto& rec : log.records) {
    if (std::holds_alternative<TimerTick>(rec.input)) ++ticks;
    if (const auto* s = std::get_if<AxisState>(&rec.input)) ++(s->axis == AxisId::kX ? x_states : z_states);
    if (const auto* s = std::get_if<DisplacementSample>(&rec.input); s && s->valid()) {
      ++valid;
      EXPECT_EQ(s->distance_mm, ild1302::distance_from_raw(kRaw));
      EXPECT_LE(s->t_sample, s->t_arrival);
    }
  }
  EXPECT_EQ(ticks, 6);
  EXPECT_GT(x_states, 0);
  EXPECT_GT(z_states, 0);
  EXPECT_GT(valid, 0);
  // The controller's stop reached the stage.
  EXPECT_TRUE(got_stop(bench.z_emu));
  EXPECT_FALSE(bench.z_emu.moving());
}

TEST(RealtimeHarness, ZTargetOutsideTheSafeRangeIsNeverSent) {
  EmulatedBench bench;
  ScriptedController controller({kSafeMax + 5000, kSafeMin - 7000, 30000}, 5);
  const RealtimeResult r = bench.run(controller, log_path("safe_range"));
  ASSERT_TRUE(r.ok()) << r.end_reason;
  std::vector<std::int32_t> moves;
  for (const auto& req : requests(bench.z_emu)) {
    if (req.name == "move" || req.name == "movr") {
      ASSERT_EQ(req.name, "move");
      moves.push_back(*req.position);
    }
  }
  // The start's in-range move, the two clamped targets at the range's ends, the in-range one.
  EXPECT_EQ(moves, (std::vector<std::int32_t>{static_cast<std::int32_t>(kStart + 20000),
                                              static_cast<std::int32_t>(kSafeMax),
                                              static_cast<std::int32_t>(kSafeMin), 30000}));
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].text.find(std::to_string(kSafeMax + 5000)), std::string::npos);
  EXPECT_NE(r.warnings[1].text.find("outside the safe range"), std::string::npos);
}

/// The scripted controller that promises a Z range and then breaks the promise: the Session
/// refuses that output by throwing.
class PromiseBreakingController final : public Controller {
 public:
  explicit PromiseBreakingController(std::vector<std::int64_t> z_targets)
      : inner_(std::move(z_targets), 1000000) {}
  Output handle(const Input& in) override { return inner_.handle(in); }
  ControllerState state() const override { return inner_.state(); }
  std::optional<std::pair<std::int64_t, std::int64_t>> z_command_range() const override {
    return std::make_pair(kSafeMin, kSafeMax);
  }

 private:
  ScriptedController inner_;
};

TEST(RealtimeHarness, AControllerThatThrowsStopsEveryAxisFirst) {
  EmulatedBench bench;
  // The start's long move (to kStart + 20000, at the slow speed still running), then on the
  // first tick a target past the promised range.
  PromiseBreakingController controller({kSafeMax + 1});
  EXPECT_THROW(bench.run(controller, log_path("throws")), std::logic_error);
  // The move under way was stopped, and no move past the range reached the stage.
  EXPECT_TRUE(got_stop(bench.x_emu));
  EXPECT_TRUE(got_stop(bench.z_emu));
  for (const auto& req : requests(bench.z_emu)) {
    if (req.name == "move") {
      EXPECT_LE(*req.position, kSafeMax);
    }
  }
}

/// The scripted controller, taking `each_tick` of wall time with every tick.
class SlowController final : public Controller {
 public:
  SlowController(int ticks, std::chrono::milliseconds each_tick)
      : inner_({}, ticks), each_tick_(each_tick) {}
  Output handle(const Input& in) override {
    if (std::holds_alternative<TimerTick>(in)) std::this_thread::sleep_for(each_tick_);
    return inner_.handle(in);
  }
  ControllerState state() const override { return inner_.state(); }

 private:
  ScriptedController inner_;
  std::chrono::milliseconds each_tick_;
};

TEST(RealtimeHarness, AnInputHandledSlowerThanTheLasersPeriodIsWarnedAndCounted) {
  EmulatedBench bench;
  // 6 ticks of 4 ms each: three times the 1.33 ms between the ILD1302's readings.
  SlowController controller(6, 4ms);
  const RealtimeResult r = bench.run(controller, log_path("slow"));
  ASSERT_TRUE(r.ok()) << r.end_reason;
  EXPECT_GE(r.slow_handles, 6);
  EXPECT_GE(r.worst_handle_ms, 4.0);
  // One warning at the first, one summary at the end with the count and the longest.
  int first = 0, summary = 0;
  for (const auto& w : r.warnings) {
    first += w.text.find("longer than the laser's 1.33 ms between readings: inputs wait") !=
             std::string::npos;
    summary += w.text.find(std::to_string(r.slow_handles) +
                           " controller inputs took longer than the laser's 1.33 ms") !=
               std::string::npos;
  }
  EXPECT_EQ(first, 1);
  EXPECT_EQ(summary, 1);
}

TEST(RealtimeHarness, UnpluggedLaserStopsEveryAxis) {
  EmulatedBench bench;
  ScriptedController controller({}, 1000000);
  const std::string path = log_path("laser_unplug");
  RealtimeResult r;
  {
    Later unplug(400ms, [&] {
      bench.laser_emu.unplug();
      bench.laser_pty.close_master();
    });
    r = bench.run(controller, path);
  }
  EXPECT_EQ(r.end, RealtimeResult::End::kDeviceFault);
  EXPECT_NE(r.end_reason.find("laser"), std::string::npos) << r.end_reason;
  EXPECT_TRUE(r.end_reason.find("connection lost") != std::string::npos ||
              r.end_reason.find("no data") != std::string::npos)
      << r.end_reason;
  EXPECT_TRUE(got_stop(bench.z_emu));
  EXPECT_TRUE(got_stop(bench.x_emu));
  EXPECT_FALSE(bench.z_emu.moving());
  expect_readable_log(path);
}

TEST(RealtimeHarness, GarbageOnTheLaserLineStopsTheScan) {
  EmulatedBench bench;
  ScriptedController controller({}, 1000000);
  const std::string path = log_path("laser_garbage");
  RealtimeResult r;
  {
    Later garbage(300ms, [&] { bench.laser_emu.set_garbage(true); });
    r = bench.run(controller, path);
  }
  EXPECT_EQ(r.end, RealtimeResult::End::kDeviceFault);
  EXPECT_NE(r.end_reason.find("no valid distance"), std::string::npos) << r.end_reason;
  EXPECT_NE(r.end_reason.find("corrupted"), std::string::npos) << r.end_reason;
  EXPECT_TRUE(got_stop(bench.z_emu));
  EXPECT_FALSE(bench.z_emu.moving());
  // No value decoded from the garbage reached the controller as a valid distance.
  const EventLog log = read_event_log(path);
  for (const auto& rec : log.records) {
    if (const auto* s = std::get_if<DisplacementSample>(&rec.input); s && s->valid()) {
      EXPECT_EQ(s->distance_mm, ild1302::distance_from_raw(kRaw));
    }
  }
  expect_readable_log(path);
}

TEST(RealtimeHarness, StageThatStopsAnsweringStopsEveryAxis) {
  EmulatedBench bench;
  ScriptedController controller({}, 1000000);
  const std::string path = log_path("z_silent");
  RealtimeResult r;
  {
    Later silence(300ms, [&] { bench.z_emu.set_replying(false); });
    r = bench.run(controller, path);
  }
  EXPECT_EQ(r.end, RealtimeResult::End::kDeviceFault);
  EXPECT_NE(r.end_reason.find("Z stage"), std::string::npos) << r.end_reason;
  EXPECT_NE(r.end_reason.find("no reply"), std::string::npos) << r.end_reason;
  // The stop went out on the silent line too, and the emulator carried it out.
  EXPECT_TRUE(got_stop(bench.z_emu));
  EXPECT_FALSE(bench.z_emu.moving());
  EXPECT_TRUE(got_stop(bench.x_emu));
  expect_readable_log(path);
}

TEST(RealtimeHarness, LimitSwitchStopsEveryAxis) {
  EmulatedBench bench;
  ScriptedController controller({}, 1000000);
  const std::string path = log_path("z_limit");
  RealtimeResult r;
  {
    Later limit(300ms, [&] { bench.z_emu.set_limit_switch(false, true); });
    r = bench.run(controller, path);
  }
  EXPECT_EQ(r.end, RealtimeResult::End::kDeviceFault);
  EXPECT_NE(r.end_reason.find("limit switch"), std::string::npos) << r.end_reason;
  EXPECT_NE(r.end_reason.find("high"), std::string::npos) << r.end_reason;
  EXPECT_TRUE(got_stop(bench.z_emu));
  EXPECT_FALSE(bench.z_emu.moving());
  expect_readable_log(path);
}

TEST(RealtimeHarness, InterruptStopsEveryAxis) {
  EmulatedBench bench;
  ScriptedController controller({}, 1000000);
  const std::string path = log_path("interrupt");
  std::atomic<bool> interrupted{false};
  RealtimeResult r;
  {
    Later ctrl_c(300ms, [&] { interrupted = true; });
    r = bench.run(controller, path, &interrupted);
  }
  EXPECT_EQ(r.end, RealtimeResult::End::kInterrupted);
  EXPECT_TRUE(got_stop(bench.z_emu));
  EXPECT_TRUE(got_stop(bench.x_emu));
  EXPECT_FALSE(bench.z_emu.moving());
  expect_readable_log(path);
}

}  // namespace
}  // namespace lf::hw
