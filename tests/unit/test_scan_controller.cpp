// The scan procedure and the refocus trigger of both thesis policies, driven by a scripted
// kinematic rig whose numbers can be followed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lf/core/scan_controller.h"
#include "scripted_rig.h"

namespace lf {
namespace {

ControllerConfig config_for(FocusPolicy p) {
  ControllerConfig c;
  c.policy = p;
  c.scan_length_mm = 60.0;
  return c;
}

std::vector<double> spacings_mm(const std::vector<Diagnostic>& refocus) {
  std::vector<double> out;
  for (std::size_t i = 1; i < refocus.size(); ++i) {
    out.push_back(*refocus[i].value("x_mm") - *refocus[i - 1].value("x_mm"));
  }
  return out;
}

// A 0.3 mm/mm slope changes the target by 0.9 mm every 3 mm: every refocus passes the 0.5 mm
// dead-band, so every trigger shows up as an adjustment.
test::ScriptedRig sloped_rig() {
  test::ScriptedRig rig;
  rig.surface_mm = [](double s) { return 0.3 * s; };
  return rig;
}

TEST(ScanController, ThesisCompatTriggersAfterFourWholeMillimetres) {
  ScanController c(config_for(FocusPolicy::kThesisCompat));
  auto rig = sloped_rig();
  rig.run(c);
  ASSERT_EQ(c.state(), ControllerState::kDone);
  const auto refocus = rig.diagnostics("refocus");
  ASSERT_GE(refocus.size(), 10u);
  // int((x - x_last) / 631) > 3 needs 2524 counts; at 1323 counts/s and 0.1 s ticks the trigger
  // fires on the first tick past that: 2524..2524+133 counts = 4.00..4.21 mm.
  for (double s : spacings_mm(refocus)) {
    EXPECT_GE(s, 4.0 - 1e-9);
    EXPECT_LE(s, 4.0 + 133.0 / 631 + 1e-9);
  }
}

TEST(ScanController, ThesisTriggersEveryRefocusPeriod) {
  ScanController c(config_for(FocusPolicy::kThesis));
  auto rig = sloped_rig();
  rig.run(c);
  ASSERT_EQ(c.state(), ControllerState::kDone);
  const auto refocus = rig.diagnostics("refocus");
  ASSERT_GE(refocus.size(), 15u);
  // s - s_last >= 3 mm, checked every 132.3 counts = 0.2097 mm of travel.
  for (double s : spacings_mm(refocus)) {
    EXPECT_GE(s, 3.0 - 1e-9);
    EXPECT_LE(s, 3.0 + 1323.0 * 0.1 / 631 + 1e-9);
  }
}

TEST(ScanController, NonePolicyNeverMovesZDuringTheScan) {
  ScanController c(config_for(FocusPolicy::kNone));
  auto rig = sloped_rig();
  rig.run(c);
  ASSERT_EQ(c.state(), ControllerState::kDone);
  EXPECT_TRUE(rig.diagnostics("refocus").empty());
  EXPECT_EQ(rig.z, rig.z0);
}

TEST(ScanController, PreRunMeasuresWhatTheScriptedRigIs) {
  ScanController c(config_for(FocusPolicy::kThesis));
  auto rig = sloped_rig();
  rig.run(c);
  const auto prerun = rig.diagnostics("prerun");
  ASSERT_EQ(prerun.size(), 1u);
  // Exact distances, constant speeds: least squares recovers 1555 counts/mm; the X speed fitted on
  // timestamps is the rig's llround(132.3) = 132 counts per 0.1 s tick = 1320 counts/s; the
  // reference is read with the spot llround(13.65 * 631) = 8613 counts back, i.e. at
  // s = 13.65 - 8613/631 on the 0.3 slope: 170 - 0.3 * (13.65 - 8613/631) mm.
  EXPECT_NEAR(*prerun[0].value("z_steps_per_mm"), 1555.0, 1.0);
  EXPECT_NEAR(*prerun[0].value("x_counts_per_s"), 1320.0, 1e-6);
  EXPECT_NEAR(*prerun[0].value("reference_distance_mm"), 170.0 - 0.3 * (13.65 - 8613.0 / 631),
              1e-9);
}

TEST(ScanController, ThesisCompatPreRunCountsTicks) {
  ScanController c(config_for(FocusPolicy::kThesisCompat));
  auto rig = sloped_rig();
  rig.run(c);
  const auto prerun = rig.diagnostics("prerun");
  ASSERT_EQ(prerun.size(), 1u);
  // The blind-area move is 13 * 631 = 8203 counts; at 132 counts per tick (llround(132.3)) it spans
  // 62 ticks, so X counts/s = 8203 * 1000 / (62 * 100) = 1323.06 (the thesis's table 6 value).
  EXPECT_NEAR(*prerun[0].value("x_counts_per_s"), 8203.0 * 1000 / 6200, 1e-9);
}

TEST(ScanController, ThesisReachesTheSlopeTargets) {
  ScanController c(config_for(FocusPolicy::kThesis));
  auto rig = sloped_rig();
  rig.run(c);
  // At the end the camera must have followed the slope: a laser reading near the reference
  // (standoff) means the Z position keeps the surface at focus, within a refocus period's rise
  // (0.3 * 3 mm) plus the dead-band.
  const double s_fov = static_cast<double>(rig.x0 - rig.x) / 631;
  const double camera_follow_mm = static_cast<double>(rig.z - rig.z0) / 1555.0;
  EXPECT_NEAR(-camera_follow_mm, 0.3 * s_fov, 0.9 + 0.5 + 0.3);
}

}  // namespace
}  // namespace lf
