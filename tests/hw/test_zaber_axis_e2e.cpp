// ZaberAxis <-> pseudo-terminal <-> ZaberEmulator: the command lines on the wire are compared
// with lines written out by hand (syntax and checksum: Zaber ASCII protocol, docs/protocols.md §4;
// checksums summed by hand), including targets outside the Z safe range.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "lf/hw/pty_pair.h"
#include "lf/hw/zaber_axis.h"
#include "lf/hw/zaber_emulator.h"

namespace lf::hw {
namespace {

using namespace std::chrono_literals;

struct CollectingInbox final : Inbox {
  std::vector<Input> inputs;
  void push(const Input& input) override { inputs.push_back(input); }
};

struct Rig {
  PtyPair pty;
  ZaberEmulator emulator{pty.open_master(), 2000};
  PosixSerialPort port{pty.slave_path(), SerialConfig{115200, 1}};  // 115200 8N1
  ZaberAxis axis{port, ZaberAxisConfig{AxisId::kZ, 1, 1, 0, 100000, 500ms}, [] { return Time{}; }};

  AxisState poll() {
    CollectingInbox inbox;
    axis.report(Time{}, inbox);
    return std::get<AxisState>(inbox.inputs.at(0));
  }
};

TEST(ZaberAxisEndToEnd, MoveAndPollThePosition) {
  Rig rig;
  rig.axis.command(move_absolute(AxisId::kZ, 2500), Time{});
  EXPECT_EQ(rig.emulator.received(), "/1 1 move abs 2500:6A\n");
  EXPECT_EQ(rig.axis.link_status(), ZaberLinkStatus::kOk);
  AxisState s;
  for (int i = 0; i < 100; ++i) {
    s = rig.poll();
    if (!s.moving) break;
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_FALSE(s.moving);
  EXPECT_FALSE(s.fault);
  EXPECT_EQ(s.position_counts, 2500);
  EXPECT_EQ(rig.emulator.received().substr(22, 15), "/1 1 get pos:AC");
}

TEST(ZaberAxisEndToEnd, TargetsOutsideTheSafeRangeAreClampedOnTheWire) {
  Rig rig;
  rig.axis.command(move_absolute(AxisId::kZ, 999999), Time{});
  rig.axis.command(move_absolute(AxisId::kZ, -1), Time{});
  EXPECT_EQ(rig.emulator.received(), "/1 1 move abs 100000:10\n/1 1 move abs 0:01\n");
  ASSERT_EQ(rig.axis.clamped_targets().size(), 2u);
  EXPECT_EQ(rig.axis.clamped_targets()[0], (ClampResult{999999, 100000, true}));
  EXPECT_EQ(rig.axis.clamped_targets()[1], (ClampResult{-1, 0, true}));
  rig.axis.command({AxisId::kZ, AxisCommand::Kind::kMoveRelative, 500000}, Time{});
  EXPECT_EQ(rig.emulator.target(), 100000);
}

TEST(ZaberAxisEndToEnd, SpeedStopAndFaultFlag) {
  Rig rig;
  rig.axis.command(set_speed(AxisId::kZ, 50000), Time{});
  rig.axis.command(stop_axis(AxisId::kZ), Time{});
  EXPECT_EQ(rig.emulator.received(), "/1 1 set maxspeed 50000:86\n/1 1 stop:98\n");
  rig.emulator.set_warning_flag("FS");  // stalled and stopped
  EXPECT_TRUE(rig.poll().fault);
  EXPECT_EQ(rig.axis.last_warning_flag(), "FS");
  rig.emulator.set_warning_flag("WR");  // a warning is not a fault
  EXPECT_FALSE(rig.poll().fault);
}

TEST(ZaberAxisEndToEnd, SilentDeviceIsReportedAsFault) {
  PtyPair pty;
  PosixSerialPort port(pty.slave_path(), SerialConfig{115200, 1});
  ZaberAxis axis(port, ZaberAxisConfig{AxisId::kZ, 1, 1, 0, 10, 30ms}, [] { return Time{}; });
  CollectingInbox inbox;
  axis.report(Time{}, inbox);
  EXPECT_TRUE(std::get<AxisState>(inbox.inputs.at(0)).fault);
  EXPECT_EQ(axis.link_status(), ZaberLinkStatus::kNoReply);
}

}  // namespace
}  // namespace lf::hw
