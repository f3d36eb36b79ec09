// The streaming focus window: the same numbers as the whole-window measures on every window of
// a stream of lines, and the per-line bookkeeping that makes an update O(line).
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "lf/core/focus_measures.h"
#include "lf/core/streaming_focus.h"

namespace lf {
namespace {

TEST(StreamingFocusMeasure, EqualsTheWholeWindowMeasureOnEverySlidingWindow) {
  const int lines = 6, width = 23, total = 25;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<double> stream(static_cast<std::size_t>(total * width));
  for (double& x : stream) x = u(rng);
  for (FocusMeasure m : all_focus_measures()) {
    StreamingFocusMeasure s(m, lines, width);
    for (int n = 0; n < total; ++n) {
      s.push(std::span<const double>(stream).subspan(static_cast<std::size_t>(n * width),
                                                     static_cast<std::size_t>(width)));
      ASSERT_EQ(s.full(), n + 1 >= lines);
      if (!s.full()) continue;
      const GrayWindow w(std::span<const double>(stream).subspan(
                             static_cast<std::size_t>((n + 1 - lines) * width),
                             static_cast<std::size_t>(lines * width)),
                         lines, width);
      // Bit for bit: the same per-row numbers added in the same order.
      ASSERT_EQ(s.value(), focus_measure(m, w)) << to_string(m) << " at line " << n;
    }
  }
}

TEST(StreamingFocusMeasure, GradientIsTheMovingAverageOfTheLineEnergies) {
  // Equation 5 over k = 3 lines of equation 4: lines with energies 1, 4, 9, 16 (a single step of
  // 1, 2, 3, 4 between two pixels... plus a flat third pixel).
  StreamingFocusMeasure s(FocusMeasure::kGradient, 3, 3);
  for (double step : {1.0, 2.0, 3.0, 4.0}) {
    const std::vector<double> line = {0.0, step, step};
    s.push(line);
  }
  EXPECT_DOUBLE_EQ(s.value(), (4.0 + 9.0 + 16.0) / 3.0);
}

TEST(StreamingFocusMeasure, ValueBeforeTheWindowIsFullIsAnError) {
  StreamingFocusMeasure s(FocusMeasure::kLaplacian, 3, 4);
  s.push(std::vector<double>(4, 1.0));
  EXPECT_THROW(s.value(), std::logic_error);
  EXPECT_THROW(s.push(std::vector<double>(5, 1.0)), std::invalid_argument);
  EXPECT_THROW(StreamingFocusMeasure(FocusMeasure::kTenengrad, 2, 10), std::invalid_argument);
}

}  // namespace
}  // namespace lf
