// One test per thesis observation (docs/fidelity.md F1-F10, F3 is replay's): each prints the
// simulated figure next to the thesis's.
#include <gtest/gtest.h>

#include <cstdio>

#include "lf/sim/fidelity.h"

namespace lf::sim {
namespace {

const std::string kScenes = std::string(LF_SOURCE_DIR) + "/scenes";

void expect_within(const FidelityRow& row) {
  std::printf("%s  %s\n     thesis:    %s\n     simulated: %s\n", row.id.c_str(),
              row.observation.c_str(), row.thesis.c_str(), row.simulated.c_str());
  EXPECT_TRUE(row.within) << row.id << ": " << row.simulated << " (thesis " << row.thesis << ")";
}

TEST(Fidelity, F1PreRunStepsPerMm) { expect_within(check_f1_prerun_steps_per_mm(kScenes)); }
TEST(Fidelity, F2RefocusSpacing) { expect_within(check_f2_refocus_spacing(kScenes)); }
TEST(Fidelity, F4PreRunXSpeed) { expect_within(check_f4_prerun_x_speed(kScenes)); }
TEST(Fidelity, F5LaserOffset) { expect_within(check_f5_laser_offset(kScenes)); }
TEST(Fidelity, F6StripesRipple) { expect_within(check_f6_stripes_ripple(kScenes)); }
TEST(Fidelity, F7Glare) { expect_within(check_f7_glare(kScenes)); }
TEST(Fidelity, F8Vibration) { expect_within(check_f8_vibration(kScenes)); }
TEST(Fidelity, F9ArmTracking) { expect_within(check_f9_arm_tracking(kScenes)); }
TEST(Fidelity, F10Stone) { expect_within(check_f10_stone(kScenes)); }

}  // namespace
}  // namespace lf::sim
