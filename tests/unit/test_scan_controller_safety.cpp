// The scan controller keeps Z inside [z_low_counts, z_high_counts] and takes readings that are
// no distance as dropouts, in every policy, on the scripted kinematic rig.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/core/scan_controller.h"
#include "scripted_rig.h"

namespace lf {
namespace {

constexpr FocusPolicy kPolicies[] = {FocusPolicy::kThesis, FocusPolicy::kThesisCompat,
                                     FocusPolicy::kPlanned, FocusPolicy::kPauseAndAdjust};

std::vector<std::int64_t> z_moves(const test::ScriptedRig& rig) {
  std::vector<std::int64_t> out;
  for (const auto& o : rig.outputs) {
    for (const auto& c : o.commands) {
      const auto* a = std::get_if<AxisCommand>(&c);
      if (a && a->axis == AxisId::kZ && a->kind == AxisCommand::Kind::kMoveAbsolute) {
        out.push_back(a->value);
      }
    }
  }
  return out;
}

std::vector<Diagnostic> warnings_containing(const test::ScriptedRig& rig, const std::string& s) {
  std::vector<Diagnostic> out;
  for (const auto& d : rig.diagnostics("warning")) {
    if (d.text.find(s) != std::string::npos) out.push_back(d);
  }
  return out;
}

// The reported readings (1e308, -1e6) and the non-finite ones, each for a stretch of the scan
// long enough that the thesis policies would aim at one of them.
TEST(ScanControllerSafety, ReadingsThatAreNoDistanceAreDropouts) {
  for (FocusPolicy policy : kPolicies) {
    ControllerConfig cfg;
    cfg.policy = policy;
    cfg.scan_length_mm = 60.0;
    test::ScriptedRig rig;
    int corrupt = 0;
    // The rig reads standoff - Z - surface: a "surface" of -1e308 reads 1e308, one of 1e6 + 170
    // reads -1e6, and so on. Laser positions s, in mm along the scan.
    rig.surface_mm = [&corrupt](double s) {
      const bool bad =
          (s > 20 && s < 24) || (s > 30 && s < 34) || (s > 40 && s < 41) || (s > 45 && s < 46);
      corrupt += bad;
      if (s > 20 && s < 24) return -1e308;
      if (s > 30 && s < 34) return 1e6 + 170.0;
      if (s > 40 && s < 41) return -std::numeric_limits<double>::infinity();
      if (s > 45 && s < 46) return std::numeric_limits<double>::quiet_NaN();
      return 0.1 * s;
    };
    ScanController c(cfg);
    rig.run(c);
    const std::string name(to_string(policy));
    ASSERT_EQ(c.state(), ControllerState::kDone) << name;
    ASSERT_GT(corrupt, 40) << name;  // 10 mm of them, 0.21 mm apart
    EXPECT_EQ(c.rejected_laser_readings(), corrupt) << name;
    for (std::int64_t z : z_moves(rig)) {
      EXPECT_GE(z, cfg.z_low_counts) << name;
      EXPECT_LE(z, cfg.z_high_counts) << name;
    }
    // Nothing reached a policy, so nothing needed clamping.
    EXPECT_TRUE(rig.diagnostics("z_clamped").empty()) << name;
    // One warning, at the first: 1e308 is finite and named.
    const auto warned = warnings_containing(rig, "taken as a dropout");
    ASSERT_EQ(warned.size(), 1u) << name;
    EXPECT_EQ(warned[0].value("distance_mm"), rig.standoff_mm + 1e308) << name;
    // The count at the end, before the scan's own end.
    const auto counted = rig.diagnostics("laser_rejected");
    ASSERT_EQ(counted.size(), 1u) << name;
    EXPECT_EQ(counted[0].value("readings"), static_cast<double>(corrupt)) << name;
  }
}

TEST(ScanControllerSafety, TargetsBeyondTheTravelAreClampedInEveryPolicy) {
  for (FocusPolicy policy : kPolicies) {
    ControllerConfig cfg;
    cfg.policy = policy;
    cfg.scan_length_mm = 60.0;
    // A surface rising 0.3 mm per mm, 18 mm over the scan, with 5 mm of travel above the start:
    // fewer counts raise the camera.
    const test::ScriptedRig defaults;
    cfg.z_low_counts = defaults.z0 - 5 * 1555;
    // Below the 0.9 mm steps, so that the thesis policy's last step reaches the travel's end
    // rather than stopping within the dead-band of it.
    cfg.deadband_mm = 0.1;
    test::ScriptedRig rig;
    rig.surface_mm = [](double s) { return 0.3 * s; };
    ScanController c(cfg);
    rig.run(c);
    const std::string name(to_string(policy));
    ASSERT_EQ(c.state(), ControllerState::kDone) << name;
    const auto moves = z_moves(rig);
    ASSERT_FALSE(moves.empty()) << name;
    for (std::int64_t z : moves) EXPECT_GE(z, cfg.z_low_counts) << name;
    EXPECT_EQ(rig.z, cfg.z_low_counts) << name;
    for (const auto& d : rig.diagnostics("refocus")) {
      EXPECT_GE(*d.value("target_counts"), static_cast<double>(cfg.z_low_counts)) << name;
    }
    if (policy == FocusPolicy::kThesis || policy == FocusPolicy::kThesisCompat) {
      // Sent once, and not again: the thesis policies remember what they sent (the clamped
      // target), so Z at the travel's end has no move left to make.
      EXPECT_EQ(std::count(moves.begin(), moves.end(), cfg.z_low_counts), 1) << name;
      // They aim at the surface, past the travel: one clamp, warned once.
      const auto clamped = rig.diagnostics("z_clamped");
      ASSERT_EQ(clamped.size(), 1u) << name;
      EXPECT_LT(*clamped[0].value("requested_counts"), static_cast<double>(cfg.z_low_counts));
      EXPECT_EQ(clamped[0].value("z_counts"), static_cast<double>(cfg.z_low_counts)) << name;
      EXPECT_EQ(warnings_containing(rig, "outside the travel").size(), 1u) << name;
    }
  }
}

TEST(ScanControllerSafety, ThePreRunMoveStopsAtTheTravelEnd) {
  ControllerConfig cfg;
  cfg.policy = FocusPolicy::kThesis;
  cfg.scan_length_mm = 20.0;
  const test::ScriptedRig defaults;
  cfg.z_high_counts = defaults.z0 + 5000;  // the pre-run asks for 8000 counts down
  test::ScriptedRig rig;
  ScanController c(cfg);
  rig.run(c);
  EXPECT_EQ(c.state(), ControllerState::kDone);
  const auto moves = z_moves(rig);
  ASSERT_GE(moves.size(), 2u);
  EXPECT_EQ(moves[0], cfg.z_high_counts);
  EXPECT_EQ(moves[1], defaults.z0);
  const auto clamped = rig.diagnostics("z_clamped");
  ASSERT_EQ(clamped.size(), 1u);
  EXPECT_EQ(clamped[0].value("requested_counts"), static_cast<double>(defaults.z0 + 8000));
  // 5000 counts of exact readings still give the rig's counts per mm.
  ASSERT_TRUE(rig.prerun());
  EXPECT_NEAR(rig.prerun()->z_counts_per_laser_mm, 1555.0, 1.0);
}

TEST(ScanControllerSafety, AScanDoesNotStartWithZOutsideTheTravel) {
  ControllerConfig cfg;
  const test::ScriptedRig defaults;
  cfg.z_low_counts = defaults.z0 + 1;
  test::ScriptedRig rig;
  ScanController c(cfg);
  rig.run(c);
  EXPECT_EQ(c.state(), ControllerState::kFault);
  EXPECT_TRUE(z_moves(rig).empty());
  const auto ends = rig.ends();
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(ends[0].kind, RunEnd::Kind::kFault);
  EXPECT_NE(ends[0].reason.find("outside controller.z_low_counts..z_high_counts"),
            std::string::npos)
      << ends[0].reason;
}

TEST(ScanControllerSafety, AnEmptyTravelIsAConfigError) {
  ControllerConfig cfg;
  cfg.z_low_counts = cfg.z_high_counts + 1;
  EXPECT_THROW(ScanController c(cfg), InputError);
}

TEST(ScanControllerSafety, TheRangeItReportsIsItsConfig) {
  ControllerConfig cfg;
  cfg.z_low_counts = 990000;
  const ScanController c(cfg);
  const auto range = c.z_command_range();
  ASSERT_TRUE(range);
  EXPECT_EQ(range->first, 990000);
  EXPECT_EQ(range->second, cfg.z_high_counts);
}

}  // namespace
}  // namespace lf
