// The camera line renderer on hand-built line scenes (no scene file), against analytic values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "lf/sim/line_renderer.h"

namespace lf::sim {
namespace {

constexpr double kTrackYMm = 100.0;

// Material 0 and 1 with flat spectra; surface_at decides which one each point shows.
LineScene two_material_scene(const CameraParams& params, float reflectance_0, float reflectance_1,
                             std::function<SurfacePoint(double, double)> surface_at) {
  LineScene scene;
  scene.height_mm = [](double, double) { return 0.0; };
  scene.surface_at = std::move(surface_at);
  const auto bands = static_cast<std::size_t>(params.bands);
  scene.material_reflectance = {std::vector<float>(bands, reflectance_0),
                                std::vector<float>(bands, reflectance_1)};
  scene.track_y_mm = kTrackYMm;
  return scene;
}

SurfacePoint material(std::uint8_t m) { return SurfacePoint{m, m, 0.0f, 1.0f}; }

std::vector<std::uint16_t> render_flat(LineRenderer& renderer, double x_mm, double dz_mm,
                                       std::uint64_t seed) {
  const CameraParams& params = renderer.params();
  std::vector<float> surface(static_cast<std::size_t>(params.pixels), static_cast<float>(dz_mm));
  std::vector<std::uint16_t> bil(static_cast<std::size_t>(params.pixels * params.bands));
  std::mt19937_64 rng(seed);
  renderer.render(x_mm, 0.0, surface, rng, bil);
  return bil;
}

TEST(LineRenderer, WhiteFlatInFocusGivesWhiteLevelAndExpectedNoise) {
  const CameraParams params;
  LineRenderer renderer(
      two_material_scene(params, 1.0f, 1.0f, [](double, double) { return material(0); }), params);
  const auto bil = render_flat(renderer, 0.0, 0.0, 7);
  double sum = 0.0, sum_sq = 0.0;
  for (std::uint16_t v : bil) {
    sum += v;
    sum_sq += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(bil.size());
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  // 256 000 samples, sd ~201 -> standard error 0.4 DN.
  EXPECT_NEAR(mean, 40000.0, 3.0);
  // sqrt(read^2 + signal/gain) = sqrt(20^2 + 40000 / 1) = 200.998 DN.
  EXPECT_NEAR(sd, 200.998, 0.02 * 200.998);
}

// Band-averaged DN of each pixel, from a BIL line.
std::vector<double> band_mean(const std::vector<std::uint16_t>& bil, const CameraParams& params) {
  std::vector<double> out(static_cast<std::size_t>(params.pixels), 0.0);
  for (int b = 0; b < params.bands; ++b) {
    for (int p = 0; p < params.pixels; ++p) out[p] += bil[b * params.pixels + p];
  }
  for (double& v : out) v /= params.bands;
  return out;
}

double standard_deviation(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    sum += v[i];
    sum_sq += v[i] * v[i];
  }
  const double n = static_cast<double>(to - from);
  return std::sqrt(sum_sq / n - (sum / n) * (sum / n));
}

TEST(LineRenderer, DefocusLowersCheckerContrastAsTheMtfPredicts) {
  const CameraParams params;
  // Stripes across track, 2 px dark (0.1) then 2 px bright (0.9): a pure period-4 px pattern.
  auto stripes = [gsd = params.gsd_mm](double, double y_mm) {
    const auto cell = static_cast<long>(std::floor(((y_mm - kTrackYMm) / gsd + 0.25) / 2.0));
    return material(static_cast<std::uint8_t>(cell & 1));
  };
  LineRenderer renderer(two_material_scene(params, 0.1f, 0.9f, stripes), params);
  const auto sharp = band_mean(render_flat(renderer, 0.0, 0.0, 1), params);
  const auto blurred = band_mean(render_flat(renderer, 0.0, 10.0, 2), params);
  const double sd_sharp = standard_deviation(sharp, 100, 1500);
  const double sd_blurred = standard_deviation(blurred, 100, 1500);
  // Unblurred sd = 0.4 * 40000 = 16000 DN. The sampled Gaussian at sigma 0.47 px passes the
  // period-4 component with H = (1 - 2 e^(-4/(2*0.47^2))) / (1 + 2 e^(-1/(2*0.47^2)) + ...) =
  // 0.8275.
  EXPECT_NEAR(sd_sharp, 16000.0 * 0.8275, 0.03 * 16000.0 * 0.8275);
  // At dz = 10 mm sigma = sqrt(0.47^2 + 1.88^2) = 1.938 px: H ~ exp(-pi^2 sigma^2 / 8) = 0.0097,
  // i.e. ~155 DN, plus ~11 DN of band-averaged noise.
  EXPECT_LT(sd_blurred, 0.03 * sd_sharp);
  EXPECT_GT(sd_blurred, 0.005 * sd_sharp);
}

// The line response R(x) rises from 0 to 1 as the camera passes a black-to-white edge at x = 0;
// dR/dx is the along-track PSF mirrored, so its second moment is sigma_along^2.
double edge_response_second_moment(int along_track_samples, double* total) {
  CameraParams params;
  params.pixels = 16;
  params.bands = 8;
  params.read_noise_dn = 0.0;
  params.gain_e_per_dn = 1e12;  // no shot noise: DN = round(40000 * reflectance)
  params.along_track_samples = along_track_samples;
  LineRenderer renderer(
      two_material_scene(params, 0.0f, 1.0f,
                         [](double x_mm, double) { return material(x_mm >= 0.0 ? 1 : 0); }),
      params);
  constexpr double kStepMm = 0.0002;
  double previous = 0.0, second_moment = 0.0;
  *total = 0.0;
  for (double x = -0.3; x <= 0.3; x += kStepMm) {
    const auto bil = render_flat(renderer, x, 10.0, 3);
    const double r = band_mean(bil, params)[8] / 40000.0;
    const double x_mid = x - kStepMm / 2.0;
    second_moment += (r - previous) * x_mid * x_mid;
    *total += r - previous;
    previous = r;
  }
  return second_moment;
}

TEST(LineRenderer, AlongTrackEdgeSpreadHasTheAlongTrackSigma) {
  // dz = 10 mm: sigma 1.93793 px across; along = 0.5 * 1.93793 lines * 0.063 mm = 0.061045 mm.
  const double sigma_along_mm = 0.5 * std::sqrt(0.47 * 0.47 + 1.88 * 1.88) * 0.063;
  for (int samples : {5, 3}) {
    double total = 0.0;
    const double second_moment = edge_response_second_moment(samples, &total);
    EXPECT_NEAR(total, 1.0, 1e-4) << samples;
    EXPECT_NEAR(second_moment, sigma_along_mm * sigma_along_mm,
                0.03 * sigma_along_mm * sigma_along_mm)
        << samples;
  }
  double total = 0.0;
  EXPECT_NEAR(edge_response_second_moment(1, &total), 0.0, 1e-7);  // a hard edge
}

TEST(LineRenderer, PixelYMappingAndGroundTruthHeights) {
  const CameraParams params;  // 1600 px, 0.055 mm
  LineScene scene =
      two_material_scene(params, 0.5f, 0.5f, [](double, double) { return material(0); });
  scene.height_mm = [](double x_mm, double y_mm) { return 0.01 * x_mm + y_mm - kTrackYMm; };
  LineRenderer renderer(std::move(scene), params);
  EXPECT_EQ(renderer.track_pixel(), 800);
  EXPECT_DOUBLE_EQ(renderer.pixel_y_mm(800), 100.0);
  EXPECT_NEAR(renderer.pixel_y_mm(0), 100.0 - 800 * 0.055, 1e-12);     // 56.0
  EXPECT_NEAR(renderer.pixel_y_mm(1599), 100.0 + 799 * 0.055, 1e-12);  // 143.945
  std::vector<float> heights(1600);
  renderer.surface_heights(50.0, heights);
  EXPECT_NEAR(heights[800], 0.5, 1e-6);
  EXPECT_NEAR(heights[0], 0.5 - 44.0, 1e-5);
  EXPECT_NEAR(heights[1599], 0.5 + 43.945, 1e-5);
}

TEST(LineRenderer, DeterministicGivenTheSeedAndDrawsOneNumberPerLine) {
  CameraParams params;
  params.pixels = 64;
  params.bands = 16;
  auto make = [&params] {
    return LineRenderer(
        two_material_scene(params, 0.2f, 0.7f,
                           [](double, double y) {
                             return SurfacePoint{0, 1, static_cast<float>(std::fmod(y, 1.0)), 1.1f};
                           }),
        params);
  };
  LineRenderer a = make();
  LineRenderer b = make();
  std::vector<float> surface(64, 1.5f);
  std::vector<std::uint16_t> out_a(64 * 16), out_b(64 * 16), out_c(64 * 16);
  std::mt19937_64 rng_a(42), rng_b(42), rng_c(43);
  a.render(3.0, 0.0, surface, rng_a, out_a);
  b.render(3.0, 0.0, surface, rng_b, out_b);
  b.render(3.0, 0.0, surface, rng_c, out_c);
  EXPECT_EQ(out_a, out_b);
  EXPECT_NE(out_a, out_c);
  std::mt19937_64 expected(42);
  expected.discard(1);
  EXPECT_EQ(rng_a, expected);
}

TEST(LineRenderer, BilLayoutAtOddSizes) {
  // 37 px and 13 bands: not multiples of the renderer's 16-pixel blocks or 8-wide chunks.
  CameraParams params;
  params.pixels = 37;
  params.bands = 13;
  params.sigma0_px = 0.0;  // no blur at all
  params.read_noise_dn = 0.0;
  params.gain_e_per_dn = 1e12;  // no shot noise
  LineScene scene;
  scene.height_mm = [](double, double) { return 0.0; };
  scene.track_y_mm = 0.0;
  // Texture (p + 1) / 64 from the pixel's y, reflectance (b + 1) / 64 per band.
  scene.surface_at = [gsd = params.gsd_mm](double, double y_mm) {
    const double p = std::round(y_mm / gsd) + 18.0;  // pixel 18 sits on the track
    return SurfacePoint{0, 0, 0.0f, static_cast<float>((p + 1.0) / 64.0)};
  };
  std::vector<float> spectrum(13);
  for (int b = 0; b < 13; ++b) spectrum[b] = static_cast<float>((b + 1) / 64.0);
  scene.material_reflectance = {spectrum};
  LineRenderer renderer(std::move(scene), params);
  ASSERT_EQ(renderer.track_pixel(), 18);
  const auto bil = render_flat(renderer, 0.0, 3.0, 5);
  for (int b = 0; b < 13; ++b) {
    for (int p = 0; p < 37; ++p) {
      const double expected = 40000.0 * (b + 1) * (p + 1) / 4096.0;
      EXPECT_NEAR(bil[b * 37 + p], expected, 0.51) << "band " << b << " pixel " << p;
    }
  }
}

TEST(LineRenderer, SceneAdapterSamplesMaterialSpectra) {
  // A Scene built by hand: one material, a ramp from 0.2 at 400 nm to 0.8 at 1000 nm.
  Scene scene;
  scene.name = "hand";
  scene.materials = {Material{"ramp", {{400.0, 0.2}, {1000.0, 0.8}}}};
  scene.track_y_mm = 5.0;
  CameraParams params;
  params.pixels = 8;
  params.bands = 4;  // centres 400, 600, 800, 1000 nm
  const LineScene line = line_scene_from(scene, band_wavelengths_nm(params));
  ASSERT_EQ(line.material_reflectance.size(), 1u);
  const std::vector<float> expected = {0.2f, 0.4f, 0.6f, 0.8f};
  for (int b = 0; b < 4; ++b) EXPECT_NEAR(line.material_reflectance[0][b], expected[b], 1e-6);
  EXPECT_DOUBLE_EQ(line.track_y_mm, 5.0);
  LineRenderer renderer(scene, params);
  EXPECT_DOUBLE_EQ(renderer.pixel_y_mm(4), 5.0);
  Scene empty;
  EXPECT_THROW({ LineRenderer bad(empty, params); }, lf::InputError);
}

TEST(LineRenderer, RejectsBadInput) {
  CameraParams params;
  params.pixels = 8;
  params.bands = 4;
  auto scene = two_material_scene(params, 0.5f, 0.5f, [](double, double) { return material(5); });
  LineRenderer renderer(scene, params);
  std::vector<float> surface(8, 0.0f);
  std::vector<std::uint16_t> bil(32);
  std::mt19937_64 rng(1);
  EXPECT_THROW(renderer.render(0.0, 0.0, surface, rng, bil), std::out_of_range);
  std::vector<std::uint16_t> short_bil(31);
  EXPECT_THROW(renderer.render(0.0, 0.0, surface, rng, short_bil), std::invalid_argument);
  params.along_track_samples = 4;
  EXPECT_THROW({ LineRenderer bad(scene, params); }, lf::InputError);
  params.along_track_samples = 5;
  params.gsd_mm = 0.0;
  EXPECT_THROW({ LineRenderer bad(scene, params); }, lf::InputError);
}

}  // namespace
}  // namespace lf::sim
