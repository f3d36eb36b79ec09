// Closed-loop scans on the twin: focusing must beat not focusing where the surface moves.
#include <gtest/gtest.h>

#include "sim_run.h"

namespace lf {
namespace {

TEST(ClosedLoop, ThesisBeatsNoneOnLego) {
  const auto none = test::simulate("lego.yaml", FocusPolicy::kNone);
  const auto thesis = test::simulate("lego.yaml", FocusPolicy::kThesis);
  ASSERT_EQ(none.result.final_state, ControllerState::kDone) << none.result.end_reason;
  ASSERT_EQ(thesis.result.final_state, ControllerState::kDone) << thesis.result.end_reason;
  std::printf("lego in_dof_track: none %.3f, thesis %.3f\n", none.metrics.in_dof_track,
              thesis.metrics.in_dof_track);
  // The 9 and 18 mm steps are far outside the 2.5 mm depth of field: without focusing most of the
  // structure is out of focus; with it most lines are in.
  EXPECT_GT(thesis.metrics.in_dof_track, none.metrics.in_dof_track + 0.3);
  EXPECT_GT(thesis.metrics.adjustments, 3);
  EXPECT_EQ(none.metrics.adjustments, 0);
}

TEST(ClosedLoop, FlatSceneStaysInFocusWithoutAdjustments) {
  const auto run = test::simulate("flat.yaml", FocusPolicy::kThesis);
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  EXPECT_DOUBLE_EQ(run.metrics.in_dof_track, 1.0);
  EXPECT_EQ(run.metrics.adjustments, 0);  // laser noise stays inside the 0.5 mm dead-band
  EXPECT_LT(run.metrics.max_defocus_mm, 0.5);
}

TEST(ClosedLoop, ThesisCompatRunsToTheEndOnLego) {
  const auto run = test::simulate("lego.yaml", FocusPolicy::kThesisCompat);
  ASSERT_EQ(run.result.final_state, ControllerState::kDone) << run.result.end_reason;
  EXPECT_GT(run.metrics.adjustments, 3);
}

TEST(ClosedLoop, SameSeedSameLines) {
  const auto a = test::simulate("lego.yaml", FocusPolicy::kThesis, false, 7);
  const auto b = test::simulate("lego.yaml", FocusPolicy::kThesis, false, 7);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    ASSERT_EQ(a.lines[i].z_focal_mm, b.lines[i].z_focal_mm) << i;
  }
  const auto c = test::simulate("lego.yaml", FocusPolicy::kThesis, false, 8);
  bool differs = a.lines.size() != c.lines.size();
  for (std::size_t i = 0; !differs && i < a.lines.size(); ++i) {
    differs = a.lines[i].z_focal_mm != c.lines[i].z_focal_mm;
  }
  EXPECT_TRUE(differs) << "a different seed should change the laser noise and so the run";
}

}  // namespace
}  // namespace lf
