// Focus measures (lf/core/focus_measures.h, thesis_compat_focus.h) against values worked out by
// hand on small arrays, and every measure against blur on a textured image.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "lf/core/focus_measures.h"
#include "lf/core/thesis_compat_focus.h"
#include "lf/core/wavelet_focus.h"

namespace lf {
namespace {

// A rows x cols window that owns its samples.
struct Image {
  int rows, cols;
  std::vector<double> v;
  Image(int r, int c, std::vector<double> values) : rows(r), cols(c), v(std::move(values)) {}
  Image(int r, int c) : rows(r), cols(c), v(static_cast<std::size_t>(r * c), 0.0) {}
  double& at(int r, int c) { return v[static_cast<std::size_t>(r * cols + c)]; }
  GrayWindow window() const { return GrayWindow(v, rows, cols); }
};

Image delta(int rows, int cols, int r, int c) {
  Image im(rows, cols);
  im.at(r, c) = 1.0;
  return im;
}

TEST(GradientEnergy, IsTheSquaredDifferencesAlongEachLineAveragedOverLines) {
  // Line 1: differences 1, 2, 3 -> 14. Line 2: 0, 3, 0 -> 9. Mean of the two lines: 11.5.
  const Image im(2, 4, {1, 2, 4, 7, 0, 0, 3, 3});
  EXPECT_DOUBLE_EQ(gradient_energy_line(im.window().row(0)), 14.0);
  EXPECT_DOUBLE_EQ(gradient_energy(im.window()), 11.5);
  // Not the thesis's (sum of differences)^2 = (7 - 1)^2 = 36 for line 1.
  EXPECT_NE(gradient_energy_line(im.window().row(0)), 36.0);
}

TEST(GradientEnergy, LineToLineTermIsTheSquaredDifferenceAlongTrack) {
  const std::vector<double> a = {1, 2}, b = {4, 0};
  EXPECT_DOUBLE_EQ(line_difference_energy(a, b), 9.0 + 4.0);
}

TEST(Brenner, IsTheMeanSquaredTwoPixelDifference) {
  // Line 1: (4 - 1)^2 + (7 - 2)^2 = 34; line 2: 9 + 9 = 18; 4 terms in all: 52 / 4.
  const Image im(2, 4, {1, 2, 4, 7, 0, 0, 3, 3});
  EXPECT_DOUBLE_EQ(brenner(im.window()), 13.0);
}

TEST(LaplacianEnergy, UsesTheTableOneKernelAndSumsSquares) {
  // A unit impulse at (1, 1) of a 3 x 4 window: the two interior pixels see 20 (centre) and -4
  // (its right neighbour): 400 + 16.
  EXPECT_DOUBLE_EQ(laplacian_energy(delta(3, 4, 1, 1).window()), 416.0);
  // A plane has no Laplacian.
  Image plane(4, 5);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 5; ++c) plane.at(r, c) = 3.0 + 2.0 * r - 1.5 * c;
  EXPECT_NEAR(laplacian_energy(plane.window()), 0.0, 1e-18);
  // Summing the squares, not squaring the sum: the sum of responses here is 20 - 4 = 16.
  EXPECT_NE(laplacian_energy(delta(3, 4, 1, 1).window()), 256.0);
}

TEST(Tenengrad, IsTheMeanSobelGradientEnergy) {
  // A vertical edge: gx = (1 - 0) + 2 (1 - 0) + (1 - 0) = 4 at both interior pixels, gy = 0.
  const Image edge(3, 4, {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1});
  EXPECT_DOUBLE_EQ(tenengrad(edge.window()), 16.0);
  // A horizontal edge below the centre of a 3 x 3: gy = 1 + 2 + 1 = 4.
  const Image below(3, 3, {0, 0, 0, 0, 0, 0, 1, 1, 1});
  EXPECT_DOUBLE_EQ(tenengrad(below.window()), 16.0);
}

TEST(LaplacianVariance, IsThePopulationVarianceOfTheFourNeighbourLaplacian) {
  // Impulse at (1, 1) of 3 x 4: responses -4 and 1, mean -1.5, variance (2.5^2 + 2.5^2) / 2.
  EXPECT_DOUBLE_EQ(laplacian_variance(delta(3, 4, 1, 1).window()), 6.25);
}

TEST(NormalizedVariance, IsVarianceOverMean) {
  // 2 4 4 4 5 5 7 9: mean 5, population variance 4.
  const Image im(2, 4, {2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(normalized_variance(im.window()), 0.8);
  // Merging moments keeps the variance exact far from zero.
  const Image far(2, 4, {1e9 + 2, 1e9 + 4, 1e9 + 4, 1e9 + 4, 1e9 + 5, 1e9 + 5, 1e9 + 7, 1e9 + 9});
  EXPECT_NEAR(normalized_variance(far.window()) * (1e9 + 5), 4.0, 1e-6);
}

TEST(FocusMeasure, RejectsWindowsTooSmall) {
  const Image two(2, 5);
  EXPECT_THROW(focus_measure(FocusMeasure::kLaplacian, two.window()), std::invalid_argument);
  EXPECT_NO_THROW(focus_measure(FocusMeasure::kGradient, two.window()));
  EXPECT_THROW(GrayWindow(two.v, 3, 5), std::invalid_argument);
}

TEST(FocusMeasure, NamesRoundTrip) {
  for (FocusMeasure m : all_focus_measures()) {
    EXPECT_EQ(parse_focus_measure(std::string(to_string(m))), m);
  }
  EXPECT_THROW(parse_focus_measure("sharpness"), std::runtime_error);
}

TEST(ThesisCompat, GradientSquaresATelescopingSumDownEachColumn) {
  // Columns (1, 3, 2) and (5, 5, 9): (1 - 2)^2 + (5 - 9)^2 = 17, whatever lies between.
  const Image im(3, 2, {1, 5, 3, 5, 2, 9});
  EXPECT_DOUBLE_EQ(thesis_compat_gradient(im.window()), 17.0);
}

TEST(ThesisCompat, LaplacianSkipsTheLastInteriorRowAndColumn) {
  // 4 x 4 impulse at (1, 1): the MATLAB loops visit (1, 1) only: 400. All four interior pixels
  // give 400 + 16 + 16 + 1.
  EXPECT_DOUBLE_EQ(thesis_compat_laplacian(delta(4, 4, 1, 1).window()), 400.0);
  EXPECT_DOUBLE_EQ(laplacian_energy(delta(4, 4, 1, 1).window()), 433.0);
}

TEST(ThesisCompat, WaveletUsesNormsAndCountsOneApproximationCoefficient) {
  // A constant 8 x 8 of ones: no detail, so only the level-2 approximation coefficient the
  // MATLAB index wrongly includes, 1 * (sqrt 2)^4 = 4; image norm 8: 4 / (8 - 4) = 1.
  const Image ones(8, 8, std::vector<double>(64, 1.0));
  EXPECT_NEAR(thesis_compat_wavelet(ones.window()), 1.0, 1e-12);
  EXPECT_NEAR(wavelet_ratio(ones.window()), 0.0, 1e-20);  // rounding leaves ~1e-31
}

// Separable Gaussian blur with clamped borders, sigma in px: the test's own defocus.
Image blurred(const Image& in, double sigma) {
  const int radius = static_cast<int>(std::ceil(4 * sigma));
  std::vector<double> k;
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    k.push_back(std::exp(-0.5 * i * i / (sigma * sigma)));
    sum += k.back();
  }
  for (double& w : k) w /= sum;
  auto clamp = [](int i, int n) { return i < 0 ? 0 : i >= n ? n - 1 : i; };
  Image tmp(in.rows, in.cols), out(in.rows, in.cols);
  Image src = in;
  for (int r = 0; r < in.rows; ++r)
    for (int c = 0; c < in.cols; ++c) {
      double a = 0;
      for (int i = -radius; i <= radius; ++i) a += k[i + radius] * src.at(r, clamp(c + i, in.cols));
      tmp.at(r, c) = a;
    }
  for (int r = 0; r < in.rows; ++r)
    for (int c = 0; c < in.cols; ++c) {
      double a = 0;
      for (int i = -radius; i <= radius; ++i) a += k[i + radius] * tmp.at(clamp(r + i, in.rows), c);
      out.at(r, c) = a;
    }
  return out;
}

TEST(FocusMeasures, AllFallMonotonicallyWithBlurOnATexturedImage) {
  // Uniform random texture around a mean brightness of 1 (like a normalised line): content at
  // every frequency, so every measure has something to lose.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.7, 1.3);
  Image sharp(24, 160);
  for (double& x : sharp.v) x = u(rng);
  const double sigmas[] = {0.4, 0.7, 1.0, 1.5, 2.0, 3.0};
  for (FocusMeasure m : all_focus_measures()) {
    double previous = focus_measure(m, sharp.window());
    for (double s : sigmas) {
      const double v = focus_measure(m, blurred(sharp, s).window());
      EXPECT_LT(v, previous) << to_string(m) << " at sigma " << s;
      previous = v;
    }
  }
}

}  // namespace
}  // namespace lf
