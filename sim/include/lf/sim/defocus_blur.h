#pragma once
// Defocus blur of a push-broom line: the Gaussian PSF width as a function of the height error, and
// the across-track blur whose width changes from pixel to pixel (the surface height, and so the
// defocus, varies along the line).
#include <span>

#include "lf/sim/camera_params.h"

namespace lf::sim {

/// Taps are cut at ceil(3 sigma); this bounds the kernel so the weights live on the stack.
inline constexpr int kMaxBlurRadiusPx = 192;
/// Larger sigmas are clamped to this. With the default beta it is |dz| ~ 340 mm, far beyond the
/// 100 mm stage travel, so the clamp never changes a physical run.
inline constexpr double kMaxBlurSigmaPx = kMaxBlurRadiusPx / 3.0;

/// Across-track Gaussian PSF sigma in px for a surface dz_mm away from the focal plane:
/// sqrt(sigma0^2 + (beta*|dz|)^2), the in-focus PSF and the defocus term adding in variance.
double blur_sigma_px(double dz_mm, const CameraParams& params);

/// Blurs one line across track with a different Gaussian per output pixel (gather form):
/// out[p] = sum_k w_k(sigma_px[p]) * in[clamp(p + k)], weights normalised and cut at
/// |k| <= ceil(3 sigma), indices clamped to the line (the edge pixel repeats). Layout is
/// pixel-major with bands contiguous, in[p * bands + b]; pixels = sigma_px.size(). A sigma that is
/// <= 0 or not finite leaves that pixel unblurred. in and out must not overlap.
/// Throws std::invalid_argument on mismatched sizes.
void blur_across_track(std::span<const float> sigma_px, std::span<const float> in, int bands,
                       std::span<float> out);

/// The same blur for output pixels [first_pixel, first_pixel + out_block.size() / bands) only,
/// written to out_block (pixel-major). Rendering blurs a line in small blocks so each block is
/// turned into DN while it is still in L1 cache instead of making another pass over the line.
void blur_across_track_block(std::span<const float> sigma_px, std::span<const float> in, int bands,
                             std::size_t first_pixel, std::span<float> out_block);

}  // namespace lf::sim
