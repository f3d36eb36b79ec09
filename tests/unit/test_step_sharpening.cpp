// Ramps the laser spot blurs steps into, put back as steps; worked out by hand on short series.
#include <gtest/gtest.h>

#include <vector>

#include "lf/core/step_sharpening.h"

namespace lf {
namespace {

TEST(StepSharpening, ARiseBecomesAStepWhereTheReadingsReachTheUpperSide) {
  // 0 -> 9 mm over 2 mm (0.5 mm spacing): 9 * 0.9 = 8.1, first reached at 8.5 (index 5).
  std::vector<double> f{0, 0, 2, 4, 6, 8.5, 9, 9};
  sharpen_steps(f, 0.5, SharpenRamps::kRises);
  EXPECT_EQ(f, (std::vector<double>{0, 0, 0, 0, 0, 9, 9, 9}));
}

TEST(StepSharpening, AFallIsLeftAloneUnlessAskedAndThenSplitAtHalfHeight) {
  const std::vector<double> fall{9, 9, 7, 5, 3, 1, 0, 0};
  std::vector<double> f = fall;
  sharpen_steps(f, 0.5, SharpenRamps::kRises);
  EXPECT_EQ(f, fall);  // a face the beam saw may be a real flank
  sharpen_steps(f, 0.5, SharpenRamps::kRisesAndFalls);
  EXPECT_EQ(f, (std::vector<double>{9, 9, 9, 9, 0, 0, 0, 0}));  // half height 4.5
}

TEST(StepSharpening, SlopesWideRampsAndSmallStepsStay) {
  // 17 deg (0.3 mm/mm), a 9 mm rise over 7 mm (wider than the spot plus its shadow), and a
  // 0.8 mm step (below the 1 mm that counts).
  std::vector<double> slope{0, 0.15, 0.3, 0.45, 0.6, 0.75};
  std::vector<double> wide;
  for (int i = 0; i <= 14; ++i) wide.push_back(9.0 * i / 14);
  std::vector<double> small{0, 0, 0.4, 0.8, 0.8};
  const auto s0 = slope, w0 = wide, m0 = small;
  sharpen_steps(slope, 0.5, SharpenRamps::kRisesAndFalls);
  sharpen_steps(wide, 0.5, SharpenRamps::kRisesAndFalls);
  sharpen_steps(small, 0.5, SharpenRamps::kRisesAndFalls);
  EXPECT_EQ(slope, s0);
  EXPECT_EQ(wide, w0);
  EXPECT_EQ(small, m0);
}

}  // namespace
}  // namespace lf
