#include "lf/sim/defocus_blur.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace lf::sim {
namespace {

constexpr int kMaxTaps = 2 * kMaxBlurRadiusPx + 1;
// Bands are processed in fixed-width chunks so the accumulators stay in registers and the
// compiler vectorises the chunk even at -O2 (a runtime trip count alone would not be). 16 floats
// are 4 SSE registers: 4 independent add chains hide most of the add latency across taps, which
// an 8-float chunk (2 chains) is bound by; 32 floats spill to the stack and run 4x slower.
constexpr int kWideChunk = 16;
constexpr int kNarrowChunk = 8;

// Fills weights[0 .. 2r] with the normalised sampled Gaussian and returns the radius r.
// exp is evaluated once per pixel: w_k = g^(k^2) with g = exp(-1/(2 sigma^2)), built by the
// recurrence w_(k+1) = w_k * g^(2k+1), so a wide kernel costs no more exps than a narrow one.
int gaussian_weights(float sigma_px, std::array<float, kMaxTaps>& weights) {
  if (!(sigma_px > 0.0f) || !std::isfinite(sigma_px)) {
    weights[0] = 1.0f;
    return 0;
  }
  const double sigma = std::min(static_cast<double>(sigma_px), kMaxBlurSigmaPx);
  const int radius = std::min(static_cast<int>(std::ceil(3.0 * sigma)), kMaxBlurRadiusPx);
  const double g = std::exp(-0.5 / (sigma * sigma));
  const double g_squared = g * g;
  double w = 1.0;
  double ratio = g;
  double sum = 1.0;
  std::array<double, kMaxBlurRadiusPx + 1> half;  // only [0, radius] is written and read
  half[0] = 1.0;
  for (int k = 1; k <= radius; ++k) {
    w *= ratio;
    ratio *= g_squared;
    half[k] = w;
    sum += 2.0 * w;
  }
  const double inv_sum = 1.0 / sum;
  for (int k = 0; k <= radius; ++k) {
    const auto wk = static_cast<float>(half[k] * inv_sum);
    weights[radius + k] = wk;
    weights[radius - k] = wk;
  }
  return radius;
}

// dst[0, W) = sum over taps of weights[t] * rows[t][c + (0, W)].
template <int W>
void blur_chunk(const float* const* rows, const float* weights, int taps, std::size_t c,
                float* dst) {
  float acc[W] = {};
  for (int t = 0; t < taps; ++t) {
    const float w = weights[t];
    const float* const row = rows[t] + c;
    // Fully unrolled so acc lives in registers; -O2 would otherwise keep it in memory.
#pragma GCC unroll 16
    for (int j = 0; j < W; ++j) acc[j] += w * row[j];
  }
#pragma GCC unroll 16
  for (int j = 0; j < W; ++j) dst[c + j] = acc[j];
}

}  // namespace

double blur_sigma_px(double dz_mm, const CameraParams& params) {
  const double defocus_px = params.beta_px_per_mm() * std::abs(dz_mm);
  return std::sqrt(params.sigma0_px * params.sigma0_px + defocus_px * defocus_px);
}

void blur_across_track(std::span<const float> sigma_px, std::span<const float> in, int bands,
                       std::span<float> out) {
  if (out.size() != in.size()) {
    throw std::invalid_argument("blur_across_track: in has " + std::to_string(in.size()) +
                                " values, out " + std::to_string(out.size()));
  }
  blur_across_track_block(sigma_px, in, bands, 0, out);
}

void blur_across_track_block(std::span<const float> sigma_px, std::span<const float> in, int bands,
                             std::size_t first_pixel, std::span<float> out_block) {
  const std::size_t pixels = sigma_px.size();
  const auto stride = static_cast<std::size_t>(bands > 0 ? bands : 1);
  const std::size_t block_pixels = out_block.size() / stride;
  if (bands <= 0 || in.size() != pixels * stride || out_block.size() % stride != 0 ||
      first_pixel + block_pixels > pixels) {
    throw std::invalid_argument(
        "blur_across_track: need in.size() == pixels * bands and the "
        "output block inside the line (pixels " +
        std::to_string(pixels) + ", bands " + std::to_string(bands) + ", in " +
        std::to_string(in.size()) + ", block of " + std::to_string(out_block.size()) +
        " values at pixel " + std::to_string(first_pixel) + ")");
  }
  if (block_pixels == 0) return;

  const float* const src = in.data();
  const int last_pixel = static_cast<int>(pixels) - 1;
  std::array<float, kMaxTaps> weights;
  std::array<const float*, kMaxTaps> rows;

  for (std::size_t i = 0; i < block_pixels; ++i) {
    const std::size_t p = first_pixel + i;
    const int radius = gaussian_weights(sigma_px[p], weights);
    const int taps = 2 * radius + 1;
    for (int t = 0; t < taps; ++t) {
      const int q = std::clamp(static_cast<int>(p) - radius + t, 0, last_pixel);
      rows[t] = src + static_cast<std::size_t>(q) * stride;
    }
    float* const dst = out_block.data() + i * stride;

    std::size_t c = 0;
    for (; c + kWideChunk <= stride; c += kWideChunk) {
      blur_chunk<kWideChunk>(rows.data(), weights.data(), taps, c, dst);
    }
    for (; c + kNarrowChunk <= stride; c += kNarrowChunk) {
      blur_chunk<kNarrowChunk>(rows.data(), weights.data(), taps, c, dst);
    }
    for (std::size_t b = c; b < stride; ++b) {
      float acc = 0.0f;
      for (int t = 0; t < taps; ++t) acc += weights[t] * rows[t][b];
      dst[b] = acc;
    }
  }
}

}  // namespace lf::sim
