// Ild1302Sensor <-> pseudo-terminal <-> Ild1302Emulator: the driver decodes the exact stream
// bytes (ILD1402 manual p.34), maps raw values to statuses and timestamps what it receives.
// Distances are the thesis conversion (thesis §7.8.3), computed by hand.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "lf/hw/ild1302_emulator.h"
#include "lf/hw/ild1302_sensor.h"
#include "lf/hw/pty_pair.h"
#include "lf/io/ild1302.h"

namespace lf::hw {
namespace {

using namespace std::chrono_literals;

struct CollectingInbox final : Inbox {
  std::vector<Input> inputs;
  void push(const Input& input) override { inputs.push_back(input); }
};

Time steady_now() { return Time(std::chrono::steady_clock::now().time_since_epoch()); }

struct Rig {
  explicit Rig(std::uint16_t raw, Ild1Resolution resolution = Ild1Resolution::k12Bit)
      : emulator(pty, raw, 1ms),
        sensor(port, Ild1302SensorConfig{resolution, 115200, 100ms}, steady_now) {}
  PtyPair pty;
  PosixSerialPort port{pty.slave_path(), SerialConfig{115200, 1}};
  Ild1302Emulator emulator;
  Ild1302Sensor sensor;

  void pump_for(Duration d) {
    const auto end = std::chrono::steady_clock::now() + d;
    while (std::chrono::steady_clock::now() < end) sensor.pump(5ms);
  }
  DisplacementSample latest() {
    CollectingInbox inbox;
    sensor.report(steady_now(), inbox);
    return std::get<DisplacementSample>(inbox.inputs.at(0));
  }
};

TEST(Ild1302Conversion, ThesisValuesByHand) {
  EXPECT_EQ(ild1302::distance_from_raw(40), 59.9921875);
  EXPECT_EQ(ild1302::distance_from_raw(2331), 174.0947265625);
  EXPECT_EQ(ild1302::distance_from_raw(4055), 259.9580078125);
  EXPECT_EQ(ild1302::raw_from_distance(174.095), 2331);
}

TEST(Ild1302SensorEndToEnd, ConstantDistanceIsDecodedAndTimestamped) {
  Rig rig(2331);
  const Time before = steady_now();
  rig.pump_for(60ms);
  const DisplacementSample s = rig.latest();
  EXPECT_EQ(s.status, DistanceStatus::kValid);
  EXPECT_EQ(s.distance_mm, 174.0947265625);
  EXPECT_GT(s.t_sample, before);
  EXPECT_LT(s.t_sample, s.t_arrival);
  EXPECT_LE(s.t_arrival, steady_now());
  EXPECT_GT(rig.sensor.values_received(), 20u);
  EXPECT_EQ(rig.sensor.stream_faults(), 0u);
}

TEST(Ild1302SensorEndToEnd, OutOfRangeValuesAreNoTarget) {
  for (const std::uint16_t raw : {std::uint16_t{39}, std::uint16_t{4056}}) {
    Rig rig(raw);
    rig.pump_for(30ms);
    EXPECT_EQ(rig.latest().status, DistanceStatus::kNoTarget) << raw;
    EXPECT_EQ(rig.sensor.last_condition(), Ild1Condition::kOutOfRange);
  }
}

// 14-bit error codes from the stream (ILD1402 p.31; docs/protocols.md §1.2.6).
TEST(Ild1302SensorEndToEnd, FourteenBitErrorCodesBecomeStatuses) {
  Rig rig(16370, Ild1Resolution::k14Bit);
  rig.pump_for(30ms);
  EXPECT_EQ(rig.latest().status, DistanceStatus::kNoTarget);
  EXPECT_EQ(rig.sensor.last_condition(), Ild1Condition::kNoObject);
  rig.emulator.set_raw(16378);
  rig.pump_for(30ms);
  EXPECT_EQ(rig.latest().status, DistanceStatus::kError);
  EXPECT_EQ(rig.sensor.last_condition(), Ild1Condition::kLaserOff);
  rig.emulator.set_raw(8000);  // (8000 * 1.02 / 16368 - 0.01) * 200 + 60 by hand
  rig.pump_for(30ms);
  EXPECT_DOUBLE_EQ(rig.latest().distance_mm, 157.70674486803517);
}

TEST(Ild1302SensorEndToEnd, GarbageOnTheLineIsCountedAndSkipped) {
  Rig rig(2331);
  rig.pump_for(20ms);
  rig.emulator.inject({0x33});  // an L byte with no H (ILD1402 p.34 flag bit)
  rig.pump_for(20ms);
  rig.emulator.inject({0x90});  // an H byte followed by the next value's H byte
  rig.pump_for(20ms);
  EXPECT_EQ(rig.sensor.stream_faults(), 2u);
  EXPECT_EQ(rig.latest().distance_mm, 174.0947265625);
}

TEST(Ild1302SensorEndToEnd, NoDataIsReportedAsError) {
  Rig rig(2331);
  CollectingInbox inbox;
  rig.sensor.report(steady_now(), inbox);  // nothing pumped yet
  EXPECT_EQ(std::get<DisplacementSample>(inbox.inputs.at(0)).status, DistanceStatus::kError);
  rig.pump_for(20ms);
  rig.sensor.report(steady_now() + 1s, inbox);  // the newest value is stale by then
  EXPECT_EQ(std::get<DisplacementSample>(inbox.inputs.at(1)).status, DistanceStatus::kError);
}

}  // namespace
}  // namespace lf::hw

namespace lf::hw {
namespace {

// Command frames and replies over the line (ILD1402 manual p.43-52; reply/error layout
// docs/protocols.md §1.2.3, error codes ILD22xx manual p.48).
TEST(Ild1302SensorEndToEnd, ConfigurationCommandsAreAcknowledged) {
  Rig rig(2331);
  const auto off =
      rig.sensor.exchange_command(encode_ild1_command(Ild1Command::kDataOutputOff), 1s);
  ASSERT_TRUE(off);  // found among the stream bytes that were still coming
  EXPECT_EQ(off->command, 0x2076);
  EXPECT_FALSE(off->error);
  EXPECT_FALSE(rig.emulator.streaming());

  const auto av =
      rig.sensor.exchange_command(encode_ild1_set_averaging(Ild1AveragingType::kMoving, 64), 1s);
  ASSERT_TRUE(av);
  EXPECT_FALSE(av->error);
  EXPECT_EQ(rig.emulator.averaging_count(), 64u);

  const std::uint32_t too_many[] = {0, 200};  // moving average of 200: not allowed (p.51)
  const auto bad =
      rig.sensor.exchange_command(encode_ild1_command(Ild1Command::kSetAveraging, too_many), 1s);
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->error, Ild1ErrorCode::kIncorrectParameterValue);

  const auto unknown =
      rig.sensor.exchange_command(encode_ild1_command(static_cast<Ild1Command>(0x2099)), 1s);
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->error, Ild1ErrorCode::kCommandUnknown);

  const auto on = rig.sensor.exchange_command(encode_ild1_command(Ild1Command::kDataOutputOn), 1s);
  ASSERT_TRUE(on);
  EXPECT_TRUE(rig.emulator.streaming());
  rig.pump_for(30ms);
  EXPECT_EQ(rig.latest().distance_mm, 174.0947265625);
}

TEST(Ild1302SensorEndToEnd, NoReplyTimesOut) {
  PtyPair pty;  // nobody on the master
  PosixSerialPort port(pty.slave_path(), SerialConfig{115200, 1});
  Ild1302Sensor sensor(port, Ild1302SensorConfig{}, steady_now);
  EXPECT_FALSE(sensor.exchange_command(encode_ild1_command(Ild1Command::kGetInfo), 30ms));
}

}  // namespace
}  // namespace lf::hw
