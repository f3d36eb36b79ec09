// Gradient energy against sums done by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "lf/sim/focus_measure.h"

namespace lf::sim {
namespace {

TEST(GradientEnergy, UniformImageHasNone) {
  GradientEnergy g;
  const std::vector<std::uint16_t> flat(64, 1234);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.add_line(flat), 0.0);
  EXPECT_EQ(g.total(), 0.0);
}

TEST(GradientEnergy, SinusoidAcrossTrackMatchesTheClosedForm) {
  // I[p] = 1000 + A sin(2 pi p / P), P = 16 dividing the line: differences are
  // 2 A sin(pi/P) cos(2 pi (p + 1/2) / P), whose squares average 2 A^2 sin^2(pi/P) over a period.
  // The last pixel has no right neighbour, so n - 1 differences over n = 64 pixels: the sum over
  // p = 0..62 is the full-period sum minus the p = 63 term.
  const int n = 64, period = 16;
  const double amp = 500.0;
  std::vector<std::uint16_t> line(n);
  std::vector<double> exact(n);
  for (int p = 0; p < n; ++p) {
    exact[p] = 1000.0 + amp * std::sin(2 * std::numbers::pi * p / period);
    line[p] = static_cast<std::uint16_t>(std::lround(exact[p]));
  }
  const double s = std::sin(std::numbers::pi / period);
  const double last = 2 * amp * s * std::cos(2 * std::numbers::pi * (n - 0.5) / period);
  const double expected = n * 2 * amp * amp * s * s - last * last;
  GradientEnergy g;
  // Rounding to whole DN moves each difference by < 1 DN.
  EXPECT_NEAR(g.add_line(line), expected, 2 * 2 * amp * s * (n - 1) + n);
}

TEST(GradientEnergy, AlongTrackTermIsTheLineToLineDifference) {
  GradientEnergy g;
  const std::vector<std::uint16_t> a(10, 100), b(10, 103);
  EXPECT_EQ(g.add_line(a), 0.0);       // first line: no previous line
  EXPECT_EQ(g.add_line(b), 10 * 9.0);  // 10 pixels, 3 DN each
  EXPECT_EQ(g.total(), 90.0);
}

TEST(GradientEnergy, RejectsALineOfAnotherSize) {
  GradientEnergy g;
  g.add_line(std::vector<std::uint16_t>(10, 1));
  EXPECT_THROW(g.add_line(std::vector<std::uint16_t>(11, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim
