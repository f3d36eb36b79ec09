// Stage positions between reports, and the least-squares lines the estimators share.
#include <gtest/gtest.h>

#include "lf/core/line_fit.h"
#include "lf/core/position_track.h"

namespace lf {
namespace {

TEST(PositionTrack, InterpolatesBetweenReportsAndHoldsOutside) {
  PositionTrack track;
  EXPECT_FALSE(track.at(time_from_seconds(1.0)));
  track.add(time_from_seconds(1.0), 1000);
  track.add(time_from_seconds(1.1), 1200);
  track.add(time_from_seconds(1.3), 1200);
  EXPECT_DOUBLE_EQ(*track.at(time_from_seconds(1.05)), 1100.0);
  EXPECT_DOUBLE_EQ(*track.at(time_from_seconds(1.2)), 1200.0);
  EXPECT_DOUBLE_EQ(*track.at(time_from_seconds(0.5)), 1000.0);
  EXPECT_DOUBLE_EQ(*track.at(time_from_seconds(2.0)), 1200.0);
  track.add(time_from_seconds(1.2), 5);  // older than the newest: ignored
  EXPECT_EQ(track.reports().size(), 3u);
}

TEST(PositionTrack, KeepsOnlyItsCapacity) {
  PositionTrack track(2);
  for (int i = 0; i < 5; ++i) track.add(time_from_seconds(i), i * 10);
  ASSERT_EQ(track.reports().size(), 2u);
  EXPECT_EQ(track.reports().front().counts, 30);
}

TEST(LineFit, ExactLineAndItsCrossing) {
  const auto f = fit_line({1, 2, 3, 4}, {3, 5, 7, 9});  // y = 1 + 2 x
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->slope, 2.0);
  EXPECT_DOUBLE_EQ(f->at(0.0), 1.0);
  EXPECT_DOUBLE_EQ(f->x_at(6.0), 2.5);
  EXPECT_DOUBLE_EQ(f->sigma, 0.0);
  // With no residual the crossing's error is the floor's: sqrt(s^2 / n + dx^2 s^2 / sxx) / slope.
  EXPECT_NEAR(f->x_at_stderr(6.0, 0.1), std::sqrt(0.01 / 4 + 0.0) / 2.0, 1e-12);
  EXPECT_FALSE(fit_line({1, 1, 1}, {1, 2, 3}));
  EXPECT_FALSE(fit_line({1}, {1}));
}

TEST(LineFit, CorrelatedResidualsWidenTheErrors) {
  // Residuals in runs of two (-1 -1 +1 +1 ...): lag-1 products +1 and -1 alike, r1 = 0, no
  // widening; runs of four: r1 = (3 - 1) / 4 = 0.5, a factor sqrt(1.5 / 0.5) = sqrt(3).
  std::vector<double> x, y_white, y_runs;
  for (int i = 0; i < 400; ++i) {
    x.push_back(i);
    y_white.push_back(i + ((i / 2) % 2 ? 1.0 : -1.0));
    y_runs.push_back(i + ((i / 4) % 2 ? 1.0 : -1.0));
  }
  EXPECT_NEAR(fit_line(x, y_white)->correlation_factor, 1.0, 0.02);
  EXPECT_NEAR(fit_line(x, y_runs)->correlation_factor, std::sqrt(3.0), 0.05);
}

}  // namespace
}  // namespace lf
