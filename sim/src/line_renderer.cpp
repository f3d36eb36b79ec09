#include "lf/sim/line_renderer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "lf/core/input_error.h"
#include "lf/sim/defocus_blur.h"

namespace lf::sim {
namespace {

// Noise draws: 12 bits index a table of Gaussian quantiles, four draws per 64-bit random word.
// A table lookup is ~10x cheaper than std::normal_distribution, which matters at 256 000 samples
// per line. The table is exact to 1/4096 in probability and cuts the tails at 3.66 sigma, which
// no focus measure or quicklook can tell apart from a true Gaussian.
constexpr int kQuantileBits = 12;
constexpr std::size_t kQuantiles = std::size_t{1} << kQuantileBits;
// Width of the fixed chunks the DN passes work in.
constexpr std::size_t kLanes = 8;

double standard_normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Newton on Phi(z) = p for p >= 0.5, starting at 0: Phi is concave there, so the iterates rise
// monotonically to the root without overshooting.
double standard_normal_quantile(double p) {
  if (p < 0.5) return -standard_normal_quantile(1.0 - p);
  const double inv_sqrt_2pi = 1.0 / std::sqrt(2.0 * 3.14159265358979323846);
  double z = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double step = (standard_normal_cdf(z) - p) / (inv_sqrt_2pi * std::exp(-0.5 * z * z));
    z -= step;
    if (std::abs(step) < 1e-13) break;
  }
  return z;
}

std::vector<float> make_normal_quantiles() {
  std::vector<double> z(kQuantiles);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < kQuantiles; ++i) {
    z[i] = standard_normal_quantile((static_cast<double>(i) + 0.5) / kQuantiles);
    sum_sq += z[i] * z[i];
  }
  // Midpoint quantiles are symmetric (mean exactly 0) but their variance is a little below 1;
  // rescale so the noise level is the configured one.
  const double scale = 1.0 / std::sqrt(sum_sq / kQuantiles);
  std::vector<float> out(kQuantiles);
  for (std::size_t i = 0; i < kQuantiles; ++i) out[i] = static_cast<float>(z[i] * scale);
  return out;
}

// The noise of one line comes from a splitmix64 stream seeded by a single draw of the shared rng,
// so the harness's random sequence advances by one number per line whatever the line size is:
// other models' draws do not shift when the camera geometry changes.
class NormalStream {
 public:
  NormalStream(std::uint64_t seed, const float* quantiles) : state_(seed), quantiles_(quantiles) {}
  /// Fills out[0, n) with unit Gaussian draws, four per 64-bit word.
  void fill(float* out, std::size_t n) {
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      const std::uint64_t bits = splitmix64();
      out[i] = quantiles_[bits >> (64 - kQuantileBits)];
      out[i + 1] = quantiles_[(bits >> (48 - kQuantileBits)) & (kQuantiles - 1)];
      out[i + 2] = quantiles_[(bits >> (32 - kQuantileBits)) & (kQuantiles - 1)];
      out[i + 3] = quantiles_[(bits >> (16 - kQuantileBits)) & (kQuantiles - 1)];
    }
    if (i < n) {
      std::uint64_t bits = splitmix64();
      for (; i < n; ++i, bits <<= 16) out[i] = quantiles_[bits >> (64 - kQuantileBits)];
    }
  }

 private:
  std::uint64_t splitmix64() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
  const float* quantiles_;
};

// sqrt for x >= 0 that the compiler can vectorise: std::sqrt may set errno on a negative
// argument, and that branch keeps the per-sample noise loop scalar (the build does not use
// -fno-math-errno). x * rsqrt(x), the reciprocal root from the exponent-halving bit trick and two
// Newton steps (multiplies only, no divide): relative error < 5e-6, far below what a noise sigma
// needs. x = 0 gives 0.
float sqrt_non_negative(float x) {
  float y = std::bit_cast<float>(0x5F375A86u - (std::bit_cast<std::uint32_t>(x) >> 1));
  const float half_x = 0.5f * x;
  y = y * (1.5f - half_x * y * y);
  y = y * (1.5f - half_x * y * y);
  return x * y;
}

// y = w * x (or y += w * x) over n floats, in fixed chunks so it vectorises even at -O2.
template <bool kAccumulate>
void scaled(float w, const float* x, float* y, std::size_t n) {
  constexpr std::size_t kChunk = 8;
  const std::size_t end = n - n % kChunk;
  for (std::size_t i = 0; i < end; i += kChunk) {
#pragma GCC unroll 8
    for (std::size_t j = 0; j < kChunk; ++j) {
      y[i + j] = kAccumulate ? y[i + j] + w * x[i + j] : w * x[i + j];
    }
  }
  for (std::size_t i = end; i < n; ++i) y[i] = kAccumulate ? y[i] + w * x[i] : w * x[i];
}

}  // namespace

LineScene line_scene_from(const Scene& scene, const std::vector<double>& wavelengths_nm) {
  if (scene.materials.empty()) {
    throw lf::InputError("scene '" + scene.name + "': no materials");
  }
  LineScene out;
  out.height_mm = [&scene](double x_mm, double y_mm) { return scene.height_mm(x_mm, y_mm); };
  out.surface_at = [&scene](double x_mm, double y_mm) { return scene.surface_at(x_mm, y_mm); };
  out.track_y_mm = scene.track_y_mm;
  out.height_field = &scene.height;
  out.material_reflectance.reserve(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    out.material_reflectance.push_back(scene.materials[m].sample(wavelengths_nm));
    if (out.material_reflectance.back().size() != wavelengths_nm.size()) {
      throw lf::InputError("scene '" + scene.name + "': material " + std::to_string(m) + " gave " +
                           std::to_string(out.material_reflectance.back().size()) +
                           " bands, the camera has " + std::to_string(wavelengths_nm.size()));
    }
  }
  return out;
}

LineRenderer::LineRenderer(const Scene& scene, const CameraParams& params)
    : LineRenderer(line_scene_from(scene, band_wavelengths_nm(params)), params) {}

LineRenderer::LineRenderer(LineScene scene, const CameraParams& params)
    : params_(params), scene_(std::move(scene)) {
  validate(params_);
  if (!scene_.height_mm || !scene_.surface_at) {
    throw lf::InputError("camera: the line scene needs height_mm and surface_at");
  }
  if (scene_.material_reflectance.empty()) throw lf::InputError("camera: scene has no materials");
  const auto bands = static_cast<std::size_t>(params_.bands);
  const auto pixels = static_cast<std::size_t>(params_.pixels);
  material_reflectance_.reserve(scene_.material_reflectance.size() * bands);
  for (std::size_t m = 0; m < scene_.material_reflectance.size(); ++m) {
    const auto& spectrum = scene_.material_reflectance[m];
    if (spectrum.size() != bands) {
      throw lf::InputError("camera: material " + std::to_string(m) + " has " +
                           std::to_string(spectrum.size()) + " bands, the camera " +
                           std::to_string(bands));
    }
    material_reflectance_.insert(material_reflectance_.end(), spectrum.begin(), spectrum.end());
  }
  normal_quantiles_ = make_normal_quantiles();

  // Gauss-Hermite rules (probabilists'): an n-point rule integrates a function against the
  // Gaussian exactly up to degree 2n - 1, so both reproduce the along-track PSF's variance.
  // 5 points: nodes 0, +-sqrt(5 -+ sqrt(10)) sigma, weights 4! / (5 He4(x)^2).
  // 3 points: nodes 0, +-sqrt(3) sigma, weights 2/3, 1/6, 1/6.
  if (params_.along_track_samples == 5) {
    const double inner = std::sqrt(5.0 - std::sqrt(10.0));
    const double outer = std::sqrt(5.0 + std::sqrt(10.0));
    auto weight = [](double x) {
      const double he4 = x * x * x * x - 6.0 * x * x + 3.0;
      return 24.0 / (5.0 * he4 * he4);
    };
    along_nodes_ = {-outer, -inner, 0.0, inner, outer};
    for (double x : along_nodes_) along_weights_.push_back(weight(x));
  } else if (params_.along_track_samples == 3) {
    along_nodes_ = {-std::sqrt(3.0), 0.0, std::sqrt(3.0)};
    along_weights_ = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
  } else {
    along_nodes_ = {0.0};
    along_weights_ = {1.0};
  }
  double weight_sum = 0.0;
  for (double w : along_weights_) weight_sum += w;
  // The weights sum to 1 analytically; renormalise so rounding cannot dim a white target.
  for (double& w : along_weights_) w /= weight_sum;

  dz_mm_.resize(pixels);
  sigma_px_.resize(pixels);
  reflectance_.resize(pixels * bands);
  // Padded to whole kLanes chunks for the vectorised DN passes.
  const std::size_t block = (kBlockPixels * bands + kLanes - 1) / kLanes * kLanes;
  blurred_.resize(block);
  noise_.resize(block);
  noise_sigma_.resize(block);
  dn_block_.resize(block);
}

double LineRenderer::pixel_y_mm(int pixel) const {
  return scene_.track_y_mm +
         static_cast<double>(pixel - track_pixel()) * params_.gsd_mm * magnification_;
}

void LineRenderer::set_line_geometry(double magnification, double smear_mm) {
  magnification_ = magnification;
  smear_mm_ = smear_mm;
}

void LineRenderer::check_line_sizes(std::span<const float> per_pixel, std::size_t per_band_size,
                                    const char* what) const {
  const auto pixels = static_cast<std::size_t>(params_.pixels);
  const std::size_t samples = pixels * static_cast<std::size_t>(params_.bands);
  if (per_pixel.size() != pixels || per_band_size != samples) {
    throw std::invalid_argument(
        std::string("LineRenderer::") + what + ": need " + std::to_string(pixels) +
        " per-pixel values and " + std::to_string(samples) + " samples, got " +
        std::to_string(per_pixel.size()) + " and " + std::to_string(per_band_size));
  }
}

void LineRenderer::surface_heights(double x_fov_mm, std::span<float> out_mm) const {
  if (out_mm.size() != static_cast<std::size_t>(params_.pixels)) {
    throw std::invalid_argument("LineRenderer::surface_heights: need " +
                                std::to_string(params_.pixels) + " values, got " +
                                std::to_string(out_mm.size()));
  }
  if (scene_.height_field) {
    for (int p = 0; p < params_.pixels; ++p) {
      out_mm[p] = static_cast<float>(scene_.height_field->at(x_fov_mm, pixel_y_mm(p)));
    }
    return;
  }
  for (int p = 0; p < params_.pixels; ++p) {
    out_mm[p] = static_cast<float>(scene_.height_mm(x_fov_mm, pixel_y_mm(p)));
  }
}

void LineRenderer::render(double x_fov_mm, double z_focal_mm, std::span<const float> surface_mm,
                          std::mt19937_64& rng, std::span<std::uint16_t> out_bil) {
  check_line_sizes(surface_mm, out_bil.size(), "render");
  for (std::size_t p = 0; p < dz_mm_.size(); ++p) {
    dz_mm_[p] = static_cast<float>(surface_mm[p] - z_focal_mm);
  }
  sample_reflectance(x_fov_mm, dz_mm_, reflectance_);
  expose(dz_mm_, reflectance_, rng, out_bil);
}

void LineRenderer::sample_reflectance(double x_fov_mm, std::span<const float> dz_mm,
                                      std::span<float> out) const {
  check_line_sizes(dz_mm, out.size(), "sample_reflectance");
  const auto bands = static_cast<std::size_t>(params_.bands);
  const std::size_t materials = scene_.material_reflectance.size();

  // Each along-track sample blends two materials; the weights of a pixel are merged per material
  // first so a pixel costs one spectrum pass per distinct material (usually 1-2), not ten.
  constexpr std::size_t kMaxTerms = 10;
  std::array<std::uint8_t, kMaxTerms> term_material;
  std::array<double, kMaxTerms> term_weight;
  const double mm_per_sigma_px = params_.along_track_factor * params_.line_pitch_mm;

  for (int p = 0; p < params_.pixels; ++p) {
    const double y_mm = pixel_y_mm(p);
    // Along-track sigma in lines is along_track_factor * the across-track sigma in px.
    // Motion during the exposure smears a box of smear_mm along the scan: variance w^2 / 12.
    const double sigma_defocus_mm = blur_sigma_px(dz_mm[p], params_) * mm_per_sigma_px;
    const double sigma_along_mm =
        std::sqrt(sigma_defocus_mm * sigma_defocus_mm + smear_mm_ * smear_mm_ / 12.0);
    std::size_t terms = 0;
    auto add_term = [&](std::uint8_t material, double w) {
      if (material >= materials) {
        throw std::out_of_range("LineRenderer: surface_at returned material " +
                                std::to_string(material) + ", the scene has " +
                                std::to_string(materials));
      }
      for (std::size_t t = 0; t < terms; ++t) {
        if (term_material[t] == material) {
          term_weight[t] += w;
          return;
        }
      }
      term_material[terms] = material;
      term_weight[terms] = w;
      ++terms;
    };
    for (std::size_t k = 0; k < along_nodes_.size(); ++k) {
      const SurfacePoint sp = scene_.surface_at(x_fov_mm + along_nodes_[k] * sigma_along_mm, y_mm);
      const double w = along_weights_[k] * static_cast<double>(sp.texture);
      add_term(sp.material_a, w * (1.0 - static_cast<double>(sp.mix)));
      add_term(sp.material_b, w * static_cast<double>(sp.mix));
    }
    // The first term always exists (material_a of the first sample), so it assigns and the
    // output needs no clearing.
    float* const dst = out.data() + static_cast<std::size_t>(p) * bands;
    scaled<false>(static_cast<float>(term_weight[0]),
                  material_reflectance_.data() + term_material[0] * bands, dst, bands);
    for (std::size_t t = 1; t < terms; ++t) {
      if (term_weight[t] == 0.0) continue;
      scaled<true>(static_cast<float>(term_weight[t]),
                   material_reflectance_.data() + term_material[t] * bands, dst, bands);
    }
  }
}

void LineRenderer::expose(std::span<const float> dz_mm, std::span<const float> reflectance,
                          std::mt19937_64& rng, std::span<std::uint16_t> out_bil) {
  check_line_sizes(dz_mm, reflectance.size(), "expose");
  check_line_sizes(dz_mm, out_bil.size(), "expose");
  for (std::size_t p = 0; p < sigma_px_.size(); ++p) {
    sigma_px_[p] = static_cast<float>(blur_sigma_px(dz_mm[p], params_));
  }

  // Mean DN = dark + white_dn * reflectance. Noise variance in DN^2 = read^2 + (signal + dark) /
  // gain (shot noise: Poisson in electrons, Gaussian at these counts).
  const auto white_dn = static_cast<float>(params_.signal_dn_at_white);
  const auto dark_dn = static_cast<float>(params_.dark_offset_dn);
  const auto read_var = static_cast<float>(params_.read_noise_dn * params_.read_noise_dn);
  const auto inv_gain = static_cast<float>(1.0 / params_.gain_e_per_dn);
  const auto full_scale = static_cast<float>(params_.full_scale_dn);
  const auto pixels = static_cast<std::size_t>(params_.pixels);
  const auto bands = static_cast<std::size_t>(params_.bands);
  NormalStream noise(rng(), normal_quantiles_.data());
  float* const z = noise_.data();
  std::uint16_t* const dn = dn_block_.data();

  // A block of pixels at a time: blur, add noise, quantise, all in L1, then transpose into the
  // band-major line with runs of kBlockPixels contiguous samples per band.
  for (std::size_t p0 = 0; p0 < pixels; p0 += kBlockPixels) {
    const std::size_t n_pixels = std::min(kBlockPixels, pixels - p0);
    const std::size_t n = n_pixels * bands;
    blur_across_track_block(sigma_px_, reflectance, params_.bands, p0,
                            std::span<float>(blurred_.data(), n));
    noise.fill(z, n);
    // Three simple passes over the L1-resident block rather than one: GCC's if-conversion gives
    // up on the fused loop (clamps around the sqrt) and leaves it scalar with branches that the
    // random noise mispredicts, about 3x slower. Fixed 8-wide chunks (the buffers are padded to
    // a multiple of 8) let even -O2 vectorise them.
    const std::size_t n_padded = (n + kLanes - 1) / kLanes * kLanes;
    float* const signal = blurred_.data();
    float* const sigma = noise_sigma_.data();
    std::fill(signal + n, signal + n_padded, 0.0f);
    std::fill(z + n, z + n_padded, 0.0f);
    for (std::size_t i = 0; i < n_padded; i += kLanes) {
#pragma GCC unroll 8
      for (std::size_t k = 0; k < kLanes; ++k)
        signal[i + k] = std::max(white_dn * signal[i + k], 0.0f);
    }
    for (std::size_t i = 0; i < n_padded; i += kLanes) {
#pragma GCC unroll 8
      for (std::size_t k = 0; k < kLanes; ++k) {
        // Shot noise of the photo-electrons and of the dark current (thesis equation 10).
        sigma[i + k] = sqrt_non_negative(read_var + (signal[i + k] + dark_dn) * inv_gain);
      }
    }
    for (std::size_t i = 0; i < n_padded; i += kLanes) {
#pragma GCC unroll 8
      for (std::size_t k = 0; k < kLanes; ++k) {
        const std::size_t j = i + k;
        const float value =
            std::min(std::max(dark_dn + signal[j] + sigma[j] * z[j], 0.0f), full_scale);
        // value >= 0, so adding 0.5 and truncating rounds to nearest.
        dn[j] = static_cast<std::uint16_t>(static_cast<std::int32_t>(value + 0.5f));
      }
    }
    for (std::size_t b = 0; b < bands; ++b) {
      std::uint16_t* const dst = out_bil.data() + b * pixels + p0;
      for (std::size_t i = 0; i < n_pixels; ++i) dst[i] = dn[i * bands + b];
    }
  }
}

}  // namespace lf::sim
