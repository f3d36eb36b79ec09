// The one conversion of a computed Z target to counts: saturating where a plain cast would be
// undefined, clamped to the travel, and the Session's check that holds a controller to its range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/core/z_travel.h"
#include "lf/runtime/session.h"

namespace lf {
namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ZTravel, SaturatingRoundMatchesLlroundInsideAndSaturatesOutside) {
  // Inside the int64 range the rule is std::llround's: halves away from zero.
  for (double x : {0.0, 0.4, 0.5, -0.5, 1.5, -1.5, 2.5, 971858.49, -1516470645.0, 1e15 + 0.5,
                   9.2e18, -9.2e18}) {
    ASSERT_TRUE(saturating_llround(x)) << x;
    EXPECT_EQ(*saturating_llround(x), std::llround(x)) << x;
  }
  EXPECT_EQ(saturating_llround(1e308), kMax);
  EXPECT_EQ(saturating_llround(-1e308), kMin);
  EXPECT_EQ(saturating_llround(kInf), kMax);
  EXPECT_EQ(saturating_llround(-kInf), kMin);
  // 2^63 is the first double past the maximum; -2^63 is the minimum itself.
  EXPECT_EQ(saturating_llround(std::ldexp(1.0, 63)), kMax);
  EXPECT_EQ(saturating_llround(-std::ldexp(1.0, 63)), kMin);
  EXPECT_EQ(saturating_llround(std::nextafter(std::ldexp(1.0, 63), 0.0)),
            static_cast<std::int64_t>(std::nextafter(std::ldexp(1.0, 63), 0.0)));
  EXPECT_FALSE(saturating_llround(kNaN));
}

TEST(ZTravel, SaturatingIntTruncatesAsTheThesisCastDoes) {
  EXPECT_EQ(saturating_int(-1.7), -1);
  EXPECT_EQ(saturating_int(1.7), 1);
  EXPECT_EQ(saturating_int(2147483647.9), 2147483647);
  EXPECT_EQ(saturating_int(2147483648.0), std::numeric_limits<int>::max());
  EXPECT_EQ(saturating_int(-2147483648.9), std::numeric_limits<int>::min());
  EXPECT_EQ(saturating_int(-1e308), std::numeric_limits<int>::min());
  EXPECT_EQ(saturating_int(kInf), std::numeric_limits<int>::max());
  EXPECT_FALSE(saturating_int(kNaN));
}

TEST(ZTravel, SaturatingAdd) {
  EXPECT_EQ(saturating_add(1000000, 8000), 1008000);
  EXPECT_EQ(saturating_add(kMax - 5, 8000), kMax);
  EXPECT_EQ(saturating_add(kMin + 5, -8000), kMin);
  EXPECT_EQ(saturating_add(kMin, 8000), kMin + 8000);
}

TEST(ZTravel, TargetsAreClampedAndSayWhatWasAsked) {
  const ZTravel travel(990000, 1078050);
  const ZTarget inside = travel.target(std::int64_t{1000000});
  EXPECT_EQ(inside.counts, 1000000);
  EXPECT_FALSE(inside.clamped());
  const ZTarget low = travel.target(std::int64_t{971858});
  EXPECT_EQ(low.counts, 990000);
  EXPECT_EQ(low.requested_counts, 971858);
  EXPECT_TRUE(low.clamped());
  // The reported cases: a reading of 1e308 gave a target past int64, -1e6 one of -1.5e9.
  EXPECT_EQ(travel.target(-1e308)->counts, 990000);
  EXPECT_EQ(travel.target(-1e308)->requested_counts, kMin);
  EXPECT_EQ(travel.target(1e308)->counts, 1078050);
  EXPECT_EQ(travel.target(-1516470645.0)->counts, 990000);
  EXPECT_EQ(travel.target(1078050.4)->counts, 1078050);
  EXPECT_FALSE(travel.target(1078050.4)->clamped());
  EXPECT_FALSE(travel.target(kNaN));
  EXPECT_THROW(ZTravel(1000001, 1000000), InputError);
}

TEST(ZTravel, PushZMoveLogsAClampWithBothCounts) {
  const ZTravel travel(990000, 1078050);
  Output out;
  push_z_move(travel.target(std::int64_t{1000000}), travel, Time{}, "test move", out);
  EXPECT_TRUE(out.diagnostics.empty());
  push_z_move(travel.target(std::int64_t{971858}), travel, time_from_seconds(2.5), "test move",
              out);
  ASSERT_EQ(out.commands.size(), 2u);
  EXPECT_EQ(std::get<AxisCommand>(out.commands[1]), move_absolute(AxisId::kZ, 990000));
  ASSERT_EQ(out.diagnostics.size(), 1u);
  const Diagnostic& d = out.diagnostics[0];
  EXPECT_EQ(d.name, "z_clamped");
  EXPECT_EQ(d.value("t_s"), 2.5);
  EXPECT_EQ(d.value("requested_counts"), 971858.0);
  EXPECT_EQ(d.value("z_counts"), 990000.0);
  EXPECT_NE(d.text.find("test move"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("971858"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("990000..1078050"), std::string::npos) << d.text;
}

TEST(ZTravel, TheFinalPassClampsOnlyZMovesOutside) {
  const ZTravel travel(990000, 1078050);
  Output out;
  out.commands = {move_absolute(AxisId::kX, 5), move_absolute(AxisId::kZ, kMin),
                  set_speed(AxisId::kZ, 5000000), move_absolute(AxisId::kZ, 1000000),
                  move_absolute(AxisId::kZ, 2000000)};
  EXPECT_EQ(clamp_z_moves(out, travel, Time{}), 2);
  const std::vector<Command> expected = {
      move_absolute(AxisId::kX, 5), move_absolute(AxisId::kZ, 990000),
      set_speed(AxisId::kZ, 5000000), move_absolute(AxisId::kZ, 1000000),
      move_absolute(AxisId::kZ, 1078050)};
  EXPECT_EQ(out.commands, expected);
  ASSERT_EQ(out.diagnostics.size(), 2u);
  EXPECT_EQ(out.diagnostics[0].value("requested_counts"), static_cast<double>(kMin));
  EXPECT_EQ(out.diagnostics[1].value("requested_counts"), 2000000.0);
}

/// Emits one Z move to target_counts for every input, and reports the range it was given.
class FakeController final : public Controller {
 public:
  FakeController(std::int64_t target_counts,
                 std::optional<std::pair<std::int64_t, std::int64_t>> range)
      : target_counts_(target_counts), range_(range) {}
  Output handle(const Input&) override {
    Output out;
    out.commands = {set_speed(AxisId::kZ, 400), move_absolute(AxisId::kZ, target_counts_)};
    return out;
  }
  ControllerState state() const override { return ControllerState::kScanning; }
  std::optional<std::pair<std::int64_t, std::int64_t>> z_command_range() const override {
    return range_;
  }

 private:
  std::int64_t target_counts_;
  std::optional<std::pair<std::int64_t, std::int64_t>> range_;
};

struct CountingSink final : EventSink {
  std::vector<Output> outputs;
  void record(const Input&, const Output& out) override { outputs.push_back(out); }
};

TEST(ZTravel, TheSessionThrowsForAZMoveOutsideTheControllersRange) {
  FakeController rogue(kMin, std::pair<std::int64_t, std::int64_t>{990000, 1078050});
  CountingSink sink;
  Session session(rogue, &sink);
  try {
    session.dispatch(TimerTick{time_from_seconds(1.0)});
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("move_absolute -9223372036854775808"), std::string::npos) << what;
    EXPECT_NE(what.find("990000..1078050"), std::string::npos) << what;
  }
  // Recorded before the throw, so the log shows the command that stopped the run.
  ASSERT_EQ(sink.outputs.size(), 1u);

  // The bounds themselves are allowed; one count past either is not.
  FakeController at_low(990000, std::pair<std::int64_t, std::int64_t>{990000, 1078050});
  EXPECT_NO_THROW(Session(at_low, nullptr).dispatch(TimerTick{}));
  FakeController at_high(1078050, std::pair<std::int64_t, std::int64_t>{990000, 1078050});
  EXPECT_NO_THROW(Session(at_high, nullptr).dispatch(TimerTick{}));
  FakeController past_high(1078051, std::pair<std::int64_t, std::int64_t>{990000, 1078050});
  EXPECT_THROW(Session(past_high, nullptr).dispatch(TimerTick{}), std::logic_error);
  // A controller told no range is not checked.
  FakeController unbounded(kMin, std::nullopt);
  EXPECT_NO_THROW(Session(unbounded, nullptr).dispatch(TimerTick{}));
}

}  // namespace
}  // namespace lf
