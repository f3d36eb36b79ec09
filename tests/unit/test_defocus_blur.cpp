// Defocus PSF width and the per-pixel across-track blur, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "lf/sim/defocus_blur.h"

namespace lf::sim {
namespace {

TEST(BlurSigma, MatchesTheSqrt2RuleByHand) {
  const CameraParams params;  // sigma0 0.47 px, dof 2.5 mm -> beta 0.188 px/mm
  EXPECT_NEAR(params.beta_px_per_mm(), 0.188, 1e-12);
  EXPECT_NEAR(blur_sigma_px(0.0, params), 0.47, 1e-12);
  // At the DOF limit the defocus term equals sigma0: 0.47 * sqrt(2) = 0.664680...
  EXPECT_NEAR(blur_sigma_px(2.5, params), 0.6646803743, 1e-9);
  EXPECT_NEAR(blur_sigma_px(-2.5, params), 0.6646803743, 1e-9);
  // sqrt(0.47^2 + 0.94^2) = 0.47 * sqrt(5) = 1.050952...
  EXPECT_NEAR(blur_sigma_px(5.0, params), 1.0509519494, 1e-9);
}

std::vector<float> uniform_sigma(std::size_t pixels, float sigma) {
  return std::vector<float>(pixels, sigma);
}

TEST(BlurAcrossTrack, ImpulseHasTheRequestedVariance) {
  constexpr std::size_t kPixels = 101;
  constexpr std::size_t kCentre = 50;
  for (float sigma : {1.0f, 1.5f, 2.0f, 3.0f}) {
    std::vector<float> in(kPixels, 0.0f);
    in[kCentre] = 1.0f;
    std::vector<float> out(kPixels);
    blur_across_track(uniform_sigma(kPixels, sigma), in, 1, out);
    double sum = 0.0, mean = 0.0, second = 0.0;
    for (std::size_t p = 0; p < kPixels; ++p) {
      const double d = static_cast<double>(p) - static_cast<double>(kCentre);
      sum += out[p];
      mean += d * out[p];
      second += d * d * out[p];
    }
    EXPECT_NEAR(sum, 1.0, 1e-5) << sigma;
    EXPECT_NEAR(mean, 0.0, 1e-5) << sigma;
    // Cutting the Gaussian at 3 sigma loses ~2.7 % of the variance at most.
    EXPECT_NEAR(second, static_cast<double>(sigma) * sigma, 0.03 * sigma * sigma) << sigma;
  }
}

TEST(BlurAcrossTrack, ConstantLineStaysConstantIncludingEdges) {
  constexpr std::size_t kPixels = 40;
  constexpr int kBands = 19;  // not a multiple of the 8-wide chunk: exercises the remainder
  std::vector<float> sigma(kPixels);
  for (std::size_t p = 0; p < kPixels; ++p) sigma[p] = 0.3f + 0.2f * static_cast<float>(p);
  std::vector<float> in(kPixels * kBands);
  for (std::size_t p = 0; p < kPixels; ++p) {
    for (int b = 0; b < kBands; ++b) in[p * kBands + b] = 0.25f + 0.01f * static_cast<float>(b);
  }
  std::vector<float> out(in.size());
  blur_across_track(sigma, in, kBands, out);
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_NEAR(out[i], in[i], 1e-5f) << i;
}

TEST(BlurAcrossTrack, StepEdgeFollowsTheErfProfile) {
  // Edge through the centre of pixel 32 (value 0.5 there): by symmetry the blurred value at the
  // edge is exactly 0.5, and at +-sigma it is Phi(+-1) = 0.5 (1 +- erf(1/sqrt 2)).
  constexpr std::size_t kPixels = 64;
  constexpr std::size_t kEdge = 32;
  constexpr float kSigma = 2.0f;
  std::vector<float> in(kPixels);
  for (std::size_t p = 0; p < kPixels; ++p) in[p] = p < kEdge ? 0.0f : 1.0f;
  in[kEdge] = 0.5f;
  std::vector<float> out(kPixels);
  blur_across_track(uniform_sigma(kPixels, kSigma), in, 1, out);
  const double phi_plus_1 = 0.5 * (1.0 + std::erf(1.0 / std::sqrt(2.0)));  // 0.841345
  EXPECT_NEAR(out[kEdge], 0.5, 1e-6);
  EXPECT_NEAR(out[kEdge + 2], phi_plus_1, 0.01);
  EXPECT_NEAR(out[kEdge - 2], 1.0 - phi_plus_1, 0.01);
  // Far from the edge the step levels are untouched.
  EXPECT_NEAR(out[5], 0.0, 1e-6);
  EXPECT_NEAR(out[kPixels - 5], 1.0, 1e-6);
}

TEST(BlurAcrossTrack, WidthFollowsEachOutputPixel) {
  // Two impulses, one under a sharp pixel and one under a wide one: gather form means pixel p's
  // value uses sigma[p], so the sharp pixel passes its impulse through untouched.
  constexpr std::size_t kPixels = 60;
  std::vector<float> sigma(kPixels, 2.0f);
  sigma[10] = 0.0f;
  std::vector<float> in(kPixels, 0.0f);
  in[10] = 1.0f;
  std::vector<float> out(kPixels);
  blur_across_track(sigma, in, 1, out);
  EXPECT_FLOAT_EQ(out[10], 1.0f);
  // Pixel 11 (sigma 2) sees the impulse at distance 1: weight exp(-1/8) / sum_k exp(-k^2/8).
  double sum = 0.0;
  for (int k = -6; k <= 6; ++k) sum += std::exp(-k * k / 8.0);
  EXPECT_NEAR(out[11], std::exp(-1.0 / 8.0) / sum, 1e-6);
}

TEST(BlurAcrossTrack, RejectsMismatchedSizes) {
  std::vector<float> sigma(4, 1.0f), in(8), out(8);
  EXPECT_THROW(blur_across_track(sigma, in, 3, out), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim
