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
  const auto prerun = rig.prerun();
  ASSERT_TRUE(prerun);
  // Exact distances, constant speeds: least squares recovers 1555 counts/mm; the X speed fitted on
  // timestamps is the rig's llround(132.3) = 132 counts per 0.1 s tick = 1320 counts/s; the
  // reference is read with the spot llround(13.65 * 631) = 8613 counts back, i.e. at
  // s = 13.65 - 8613/631 on the 0.3 slope: 170 - 0.3 * (13.65 - 8613/631) mm.
  EXPECT_NEAR(prerun->z_counts_per_laser_mm, 1555.0, 1.0);
  EXPECT_NEAR(prerun->x_counts_per_s, 1320.0, 1e-6);
  EXPECT_NEAR(prerun->reference_distance_mm, 170.0 - 0.3 * (13.65 - 8613.0 / 631),
              1e-9);
}

// The scripted rig's beam is vertical. A tilt of 1e-6 degrees lets the planned pre-run survey
// the reference spot (it needs a calibrated tilt) and tags every spot as if vertical.
std::int64_t furthest_x_commanded(const test::ScriptedRig& rig) {
  std::int64_t furthest = rig.x0;
  for (const auto& o : rig.outputs) {
    for (const auto& cmd : o.commands) {
      const auto* a = std::get_if<AxisCommand>(&cmd);
      if (a && a->axis == AxisId::kX && a->kind == AxisCommand::Kind::kMoveAbsolute) {
        furthest = std::max(furthest, a->value);
      }
    }
  }
  return furthest;
}

// The pre-run and the scan's start on h'' = -0.2 / mm within 3 mm of the reference spot (s = 13.65
// - 8613/631 = 0.0002), flat beyond, where the pre-run's Z calibration reads.
test::ScriptedRig prerun_on_a_curved_start(const ControllerConfig& cfg) {
  test::ScriptedRig rig;
  rig.surface_mm = [](double s) { return std::abs(s) <= 3.0 ? -0.1 * s * s : -0.9; };
  ScanController c(cfg);
  rig.run(c, 400);
  return rig;
}

TEST(ScanController, PlannedPreRunReadsTheReferenceFromAQuadraticAroundIt) {
  ControllerConfig cfg = config_for(FocusPolicy::kPlanned);
  cfg.calibration.laser_tilt_deg = 1e-6;
  const auto rig = prerun_on_a_curved_start(cfg);
  // Backed up 3 mm (3 * 631 = 1893 counts) past the laser offset's 8613, returned.
  EXPECT_EQ(furthest_x_commanded(rig), rig.x0 + 8613 + 1893);
  const auto footprint = rig.diagnostics("reference_footprint");
  ASSERT_EQ(footprint.size(), 1u);
  // Exact readings of an exact quadratic: the fit is the surface, and the spot (r = 1.105 mm at
  // 170 mm) reads 0.2 * 1.105^2 / 8 = 0.030526 mm long on it.
  EXPECT_NEAR(*footprint[0].value("curvature_per_mm"), -0.2, 1e-6);
  EXPECT_NEAR(*footprint[0].value("fitted_mm"), 170.0, 1e-6);
  EXPECT_NEAR(*footprint[0].value("bias_mm"), 0.030526, 1e-6);
  const auto prerun = rig.prerun();
  ASSERT_TRUE(prerun);
  EXPECT_NEAR(prerun->reference_distance_mm, 170.0 - 0.030526, 1e-6);

  // The thesis method reads the reference as the thesis did: one reading, no survey. Nor does
  // planned at high speed (setting 450: 450 * 8.8 counts/s * 0.1 s / 631 = 0.63 mm per reading).
  ControllerConfig thesis_cfg = cfg;
  thesis_cfg.policy = FocusPolicy::kThesis;
  ControllerConfig high_cfg = cfg;
  high_cfg.scan_speed_setting = 450;
  for (const ControllerConfig& c : {thesis_cfg, high_cfg}) {
    const auto other = prerun_on_a_curved_start(c);
    EXPECT_EQ(furthest_x_commanded(other), other.x0 + 8613);
    EXPECT_TRUE(other.diagnostics("reference_footprint").empty());
  }
}

TEST(ScanController, ThesisCompatPreRunCountsTicks) {
  ScanController c(config_for(FocusPolicy::kThesisCompat));
  auto rig = sloped_rig();
  rig.run(c);
  const auto prerun = rig.prerun();
  ASSERT_TRUE(prerun);
  // The blind-area move is 13 * 631 = 8203 counts; at 132 counts per tick (llround(132.3)) it spans
  // 62 ticks, so X counts/s = 8203 * 1000 / (62 * 100) = 1323.06 (the thesis's table 6 value).
  EXPECT_NEAR(prerun->x_counts_per_s, 8203.0 * 1000 / 6200, 1e-9);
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
