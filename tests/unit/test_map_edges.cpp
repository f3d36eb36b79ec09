// Edges on a height grid, as pause-and-adjust locates them: hand-built grids with the answer known.
#include "lf/core/map_edges.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace lf {
namespace {

// A grid every 0.05 mm from 0 to to_mm of height(s).
EdgeGrid grid(double to_mm, const std::function<double(double)>& height) {
  EdgeGrid g;
  for (int i = 0; i * 0.05 <= to_mm + 1e-9; ++i) {
    g.at_mm.push_back(i * 0.05);
    g.height_mm.push_back(height(i * 0.05));
  }
  return g;
}

TEST(MapEdges, AStepIsPlacedAtTheCellBeforeItsLargestChange) {
  // 0 up to 10.0, then 6 mm: the change lies between the cells at 10.00 and 10.05.
  const EdgeGrid g = grid(20.0, [](double s) { return s <= 10.0 + 1e-9 ? 0.0 : 6.0; });
  const EdgeRules rules;
  const auto edge = largest_step(g, 5.0, 15.0, rules);
  ASSERT_TRUE(edge);
  EXPECT_NEAR(*edge, 10.0, 1e-9);
  // Outside the window it is not seen.
  EXPECT_FALSE(largest_step(g, 11.0, 15.0, rules));
  const auto first = first_step(g, 0.0, rules);
  ASSERT_TRUE(first);
  EXPECT_NEAR(*first, 10.0, 1e-9);
}

TEST(MapEdges, AStepWithinTheDepthOfFieldIsNoEdge) {
  const EdgeGrid g = grid(20.0, [](double s) { return s < 10.0 ? 0.0 : 2.0; });  // < 2.5 mm
  EXPECT_FALSE(largest_step(g, 0.0, 20.0, EdgeRules{}));
  EXPECT_FALSE(first_step(g, 0.0, EdgeRules{}));
}

TEST(MapEdges, TheStepXLastStoppedAtIsDoneAndTheNextOneIsFound) {
  // Steps of 5 mm at 6 and at 14.
  const EdgeGrid g = grid(20.0, [](double s) { return s < 6.0 ? 0.0 : (s < 14.0 ? 5.0 : 10.0); });
  EdgeRules rules;
  rules.last_edge_mm = 5.95;
  const auto next = first_step(g, 0.0, rules);
  ASSERT_TRUE(next);
  EXPECT_NEAR(*next, 13.95, 1e-9);
}

TEST(MapEdges, ASteepSlopeEndsWhereTheMapComesWithinHalfTheDepthOfField) {
  // Flat at 0 to 5 mm, a 2:1 slope up to 10 mm at x = 10, then flat: with Z following at most a
  // 0.5 slope, the slope ends where the height is within 1.25 mm of 10, at x = 9.4 (first cell
  // with 2 (s - 5) >= 8.75 is s = 9.4, as 2 * 4.35 = 8.7 is short).
  const EdgeGrid g = grid(20.0, [](double s) { return std::clamp(2.0 * (s - 5.0), 0.0, 10.0); });
  const auto end = steep_slope_end(g, 0.0, 20.0, 0.5, EdgeRules{});
  ASSERT_TRUE(end);
  EXPECT_NEAR(*end, 9.4, 1e-9);
  // A slope Z can follow is no edge.
  EXPECT_FALSE(steep_slope_end(g, 0.0, 20.0, 2.5, EdgeRules{}));
  // Nor one that runs on to the grid's end (no level stretch after it).
  const EdgeGrid on = grid(9.0, [](double s) { return std::max(0.0, 2.0 * (s - 5.0)); });
  EXPECT_FALSE(steep_slope_end(on, 0.0, 9.0, 0.5, EdgeRules{}));
}

}  // namespace
}  // namespace lf
