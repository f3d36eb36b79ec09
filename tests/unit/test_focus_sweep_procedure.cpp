// The initial focus sweep as a procedure, driven by hand: a Z stage that arrives where it is
// sent and a camera whose window shows more contrast the nearer the focal plane is to a focus
// height chosen here, so the height the procedure must end at is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "lf/core/focus_sweep_procedure.h"
#include "lf/runtime/session.h"

namespace lf {
namespace {

Time at_s(double t_s) { return time_from_seconds(t_s); }

constexpr std::int64_t kStartCounts = 1000000;
constexpr double kCountsPerMm = 1555.0;

/// Runs the procedure to its end against the hand rig; the camera's contrast is
/// 1 / (1 + ((z - focus) / 2)^2), z the camera's height in mm up from the start.
struct HandRig {
  explicit HandRig(double focus) : focus_mm(focus) {}
  double focus_mm;
  std::vector<std::int64_t> windows_at_counts;  ///< where Z stood for each window asked for
  std::int64_t z_counts = kStartCounts;
  Output last;

  void run(FocusSweepProcedure& p) {
    Session session(p, nullptr);
    double t = 0.0;
    auto z_state = [&](bool moving) {
      return AxisState{AxisId::kZ, z_counts, moving, false, false, false, at_s(t)};
    };
    session.dispatch(AxisState{AxisId::kX, 0, false, false, false, false, at_s(t)});
    session.dispatch(z_state(false));
    Output out = session.dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, at_s(t)});
    for (int guard = 0; guard < 100000 && p.state() == ControllerState::kCalibrating; ++guard) {
      std::optional<std::int64_t> target;
      bool window = false;
      for (const Command& c : out.commands) {
        if (const auto* a = std::get_if<AxisCommand>(&c);
            a && a->kind == AxisCommand::Kind::kMoveAbsolute) {
          target = a->value;
        }
        if (const auto* cc = std::get_if<CameraCommand>(&c);
            cc && cc->kind == CameraCommand::Kind::kCaptureWindow) {
          window = true;
        }
      }
      t += 0.02;
      if (target) {
        // The stage is seen moving once, then at its target.
        session.dispatch(z_state(true));
        z_counts = *target;
      }
      if (window) {
        windows_at_counts.push_back(z_counts);
        const double z_mm = static_cast<double>(kStartCounts - z_counts) / kCountsPerMm;
        const double d = (z_mm - focus_mm) / 2.0;
        const double contrast = 1.0 / (1.0 + d * d);
        std::vector<double> samples;
        // A texture of period 8 px, which the measures' 3 x 3 stencils see whole.
        for (int i = 0; i < 64; ++i) {
          samples.push_back(1.0 + 0.1 * contrast * std::sin(2.0 * 3.141592653589793 * i / 8.0));
        }
        out = session.dispatch(CameraWindow{samples, 20, at_s(t)});
        if (p.state() != ControllerState::kCalibrating) break;
        if (!out.commands.empty()) continue;
      }
      session.dispatch(z_state(false));
      out = session.dispatch(TimerTick{at_s(t)});
    }
    last = out;
  }
};

TEST(FocusSweepProcedure, MeasuresAtEveryHeightOfTheSweepAndEndsAtTheFocus) {
  for (double focus_mm : {-3.3, 0.0, 2.45}) {
    FocusSweepProcedureConfig c;
    c.z_counts_per_mm = kCountsPerMm;
    FocusSweepProcedure p(c);
    HandRig rig(focus_mm);
    rig.run(p);
    ASSERT_EQ(p.state(), ControllerState::kDone) << p.failure();
    // One window per curve point, each taken with Z where the sweep's height puts it.
    const auto& curve = p.sweep().curve();
    ASSERT_EQ(rig.windows_at_counts.size(), curve.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
      EXPECT_EQ(rig.windows_at_counts[i],
                kStartCounts - std::llround(curve[i].z_mm * kCountsPerMm));
      EXPECT_EQ(p.curve_z_counts()[i], rig.windows_at_counts[i]);
    }
    // The contrast is symmetric about the focus: the fitted peak is there to within the
    // planner's fine step, and Z ends at it.
    ASSERT_TRUE(p.chosen_z_mm());
    EXPECT_NEAR(*p.chosen_z_mm(), focus_mm, 0.05) << focus_mm;
    EXPECT_EQ(p.z_final_counts(), kStartCounts - std::llround(*p.chosen_z_mm() * kCountsPerMm));
    ASSERT_TRUE(rig.last.end);
    EXPECT_EQ(rig.last.end->kind, RunEnd::Kind::kDone);
  }
}

TEST(FocusSweepProcedure, ThePickReplacesThePeak) {
  FocusSweepProcedureConfig c;
  c.z_counts_per_mm = kCountsPerMm;
  c.pick_z_mm = -1.5;
  FocusSweepProcedure p(c);
  HandRig rig(2.0);
  rig.run(p);
  ASSERT_EQ(p.state(), ControllerState::kDone) << p.failure();
  EXPECT_EQ(p.chosen_z_mm(), -1.5);
  EXPECT_EQ(rig.z_counts, kStartCounts - std::llround(-1.5 * kCountsPerMm));
}

TEST(FocusSweepProcedure, TooSmallAWindowFailsTheSweep) {
  FocusSweepProcedure p(FocusSweepProcedureConfig{});
  Session session(p, nullptr);
  session.dispatch(AxisState{AxisId::kX, 0, false, false, false, false, at_s(0)});
  session.dispatch(AxisState{AxisId::kZ, kStartCounts, false, false, false, false, at_s(0)});
  session.dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, at_s(0)});
  // The first height is the range's low end: the stage goes there and stands.
  const std::int64_t first = kStartCounts - std::llround(-8.0 * 1555.0);
  session.dispatch(AxisState{AxisId::kZ, first, true, false, false, false, at_s(0.02)});
  session.dispatch(AxisState{AxisId::kZ, first, false, false, false, false, at_s(0.04)});
  const Output asked = session.dispatch(TimerTick{at_s(0.04)});
  ASSERT_EQ(asked.commands.size(), 1u);
  EXPECT_EQ(std::get<CameraCommand>(asked.commands[0]).kind, CameraCommand::Kind::kCaptureWindow);
  const Output out = session.dispatch(CameraWindow{{1.0, 1.0}, 20, at_s(1.0)});
  EXPECT_EQ(p.state(), ControllerState::kFault);
  ASSERT_TRUE(out.end);
  EXPECT_NE(out.end->reason.find("2 samples"), std::string::npos) << out.end->reason;
}

}  // namespace
}  // namespace lf
