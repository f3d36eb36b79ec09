// XimcAxis <-> pseudo-terminal <-> XimcEmulator. The bytes the emulator received are compared
// with request frames written out by hand (layout: libximc protocol.xi `move`; CRCs computed by
// hand with a separate CRC-16/MODBUS), including targets outside the Z safe range.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "lf/hw/pty_pair.h"
#include "lf/hw/ximc_axis.h"
#include "lf/hw/ximc_emulator.h"

namespace lf::hw {
namespace {

using namespace std::chrono_literals;

struct CollectingInbox final : Inbox {
  std::vector<Input> inputs;
  void push(const Input& input) override { inputs.push_back(input); }
};

Bytes move_frame(std::initializer_list<std::uint8_t> position_le, std::uint8_t crc_lo,
                 std::uint8_t crc_hi) {
  Bytes out = {'m', 'o', 'v', 'e'};
  for (const auto b : position_le) out.push_back(b);
  out.resize(4 + 12, 0);
  out.push_back(crc_lo);
  out.push_back(crc_hi);
  return out;
}

struct Rig {
  PtyPair pty;
  XimcEmulator emulator{pty.open_master(), 500};
  PosixSerialPort port{pty.slave_path(), SerialConfig{115200, 2}};  // 8N2 (manual p.210)
  XimcAxis axis{port, XimcAxisConfig{AxisId::kZ, 0, 100000, 1000, 1000, 500ms},
                [] { return Time(std::chrono::steady_clock::now().time_since_epoch()); }};

  AxisState poll() {
    CollectingInbox inbox;
    axis.report(Time{}, inbox);
    return std::get<AxisState>(inbox.inputs.at(0));
  }
};

TEST(XimcAxisEndToEnd, MoveInsideTheRangeSendsTheExactFrame) {
  Rig rig;
  rig.axis.command(set_speed(AxisId::kZ, 100000), Time{});
  rig.axis.command(move_absolute(AxisId::kZ, 1000), Time{});
  EXPECT_EQ(rig.axis.link_status(), XimcLinkStatus::kOk);
  EXPECT_TRUE(rig.axis.clamped_targets().empty());
  const Bytes sent = rig.emulator.received();
  const Bytes expected = move_frame({0xE8, 0x03, 0x00, 0x00}, 0x08, 0x67);  // CRC 0x6708
  ASSERT_GE(sent.size(), expected.size());
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), sent.end() - 18));
  AxisState state;
  for (int i = 0; i < 100; ++i) {
    state = rig.poll();
    if (!state.moving) break;
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_FALSE(state.moving);
  EXPECT_FALSE(state.fault);
  EXPECT_EQ(state.position_counts, 1000);
  EXPECT_EQ(state.axis, AxisId::kZ);
}

TEST(XimcAxisEndToEnd, AStopIsTheSoftStopThatDeceleratesAsTheControllerExpects) {
  // The frame by hand: the 4-byte command name alone (libximc protocol.xi: sstp, like stop, is
  // written without data or CRC and answered by a 4-byte echo).
  Rig rig;
  rig.axis.command(stop_axis(AxisId::kZ), Time{});
  EXPECT_EQ(rig.axis.link_status(), XimcLinkStatus::kOk);
  EXPECT_EQ(rig.emulator.received(), (Bytes{'s', 's', 't', 'p'}));
}

TEST(XimcAxisEndToEnd, TargetsOutsideTheSafeRangeAreClampedOnTheWire) {
  Rig rig;
  rig.axis.command(move_absolute(AxisId::kZ, 250000), Time{});
  // 100000 = 0x000186A0, CRC 0x4C01.
  EXPECT_EQ(rig.emulator.received(), move_frame({0xA0, 0x86, 0x01, 0x00}, 0x01, 0x4C));
  rig.axis.command(move_absolute(AxisId::kZ, -7), Time{});
  const Bytes sent = rig.emulator.received();
  const Bytes to_zero = move_frame({0x00, 0x00, 0x00, 0x00}, 0x64, 0x02);  // CRC 0x0264
  ASSERT_EQ(sent.size(), 36u);
  EXPECT_TRUE(std::equal(to_zero.begin(), to_zero.end(), sent.begin() + 18));
  ASSERT_EQ(rig.axis.clamped_targets().size(), 2u);
  EXPECT_EQ(rig.axis.clamped_targets()[0], (ClampResult{250000, 100000, true}));
  EXPECT_EQ(rig.axis.clamped_targets()[1], (ClampResult{-7, 0, true}));
  EXPECT_EQ(rig.emulator.target_steps(), 0);
}

TEST(XimcAxisEndToEnd, RelativeMovesAreClampedAsAbsoluteTargets) {
  Rig rig;  // the emulated stage starts at 500 steps
  rig.axis.command({AxisId::kZ, AxisCommand::Kind::kMoveRelative, 1000}, Time{});
  const Bytes sent = rig.emulator.received();
  // gpos, then move to 1500 = 0x05DC, CRC 0x60A7.
  const Bytes expected_move = move_frame({0xDC, 0x05, 0x00, 0x00}, 0xA7, 0x60);
  ASSERT_EQ(sent.size(), 4u + 18u);
  EXPECT_EQ(Bytes(sent.begin(), sent.begin() + 4), (Bytes{'g', 'p', 'o', 's'}));
  EXPECT_TRUE(std::equal(expected_move.begin(), expected_move.end(), sent.begin() + 4));
  rig.axis.command({AxisId::kZ, AxisCommand::Kind::kMoveRelative, 1000000}, Time{});
  ASSERT_EQ(rig.axis.clamped_targets().size(), 1u);
  EXPECT_EQ(rig.axis.clamped_targets()[0].target_counts, 100000);
  EXPECT_EQ(rig.emulator.target_steps(), 100000);
}

TEST(XimcAxisEndToEnd, SilentControllerIsReportedAsFault) {
  PtyPair pty;  // nobody serves the master
  PosixSerialPort port(pty.slave_path(), SerialConfig{115200, 2});
  XimcAxis axis(port, XimcAxisConfig{AxisId::kZ, 0, 1000, 1000, 1000, 30ms}, [] { return Time{}; });
  CollectingInbox inbox;
  axis.report(Time{}, inbox);
  ASSERT_EQ(inbox.inputs.size(), 1u);
  EXPECT_TRUE(std::get<AxisState>(inbox.inputs[0]).fault);
  EXPECT_EQ(axis.link_status(), XimcLinkStatus::kNoReply);
}

TEST(SafeRange, ClampsAndRejectsAnInvertedRange) {
  const SafeRange r(-10, 10);
  EXPECT_EQ(r.clamp(5), (ClampResult{5, 5, false}));
  EXPECT_EQ(r.clamp(11), (ClampResult{11, 10, true}));
  EXPECT_EQ(r.clamp(-11), (ClampResult{-11, -10, true}));
  EXPECT_THROW(SafeRange(1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace lf::hw
