// Speed of the camera model: one line must render far inside the 30 ms frame period so a scan
// simulates faster than real time with the other models running. Items are lines.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "lf/sim/defocus_blur.h"
#include "lf/sim/line_renderer.h"

namespace {

using lf::sim::CameraParams;
using lf::sim::LineRenderer;
using lf::sim::LineScene;
using lf::sim::SurfacePoint;

// Four materials with smooth spectra and a texture that changes every few pixels, so every pixel
// blends two materials and the blur has structure to work on.
LineScene textured_scene(const CameraParams& params) {
  LineScene scene;
  scene.height_mm = [](double, double) { return 0.0; };
  scene.surface_at = [](double x_mm, double y_mm) {
    const double u = 7.3 * y_mm + 3.1 * x_mm;
    const auto cell = static_cast<long>(std::floor(u));
    SurfacePoint sp;
    sp.material_a = static_cast<std::uint8_t>(cell & 3);
    sp.material_b = static_cast<std::uint8_t>((cell + 1) & 3);
    sp.mix = static_cast<float>(u - std::floor(u));
    sp.texture = static_cast<float>(1.0 + 0.2 * std::sin(41.0 * y_mm));
    return sp;
  };
  const auto wavelengths = lf::sim::band_wavelengths_nm(params);
  for (int m = 0; m < 4; ++m) {
    std::vector<float> spectrum;
    for (double nm : wavelengths) {
      spectrum.push_back(static_cast<float>(0.2 + 0.15 * m + 0.1 * std::sin(nm / (50.0 + 20 * m))));
    }
    scene.material_reflectance.push_back(std::move(spectrum));
  }
  return scene;
}

void render_line(benchmark::State& state, int bands) {
  CameraParams params;
  params.bands = bands;
  params.dark_offset_dn = 500;  // every noise term on
  LineRenderer renderer(textured_scene(params), params);
  // Every effect on: magnification change and motion smear over one line pitch.
  renderer.set_line_geometry(1.01, params.line_pitch_mm);
  const auto pixels = static_cast<std::size_t>(params.pixels);
  // Defocus ramps from 0 at the first pixel to 10 mm at the last.
  std::vector<float> surface(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    surface[p] =
        static_cast<float>(10.0 * static_cast<double>(p) / static_cast<double>(pixels - 1));
  }
  std::vector<std::uint16_t> bil(pixels * static_cast<std::size_t>(bands));
  std::mt19937_64 rng(1);
  double x_mm = 0.0;
  for (auto _ : state) {
    renderer.render(x_mm, 0.0, surface, rng, bil);
    benchmark::DoNotOptimize(bil.data());
    benchmark::ClobberMemory();
    x_mm += params.line_pitch_mm;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bil.size() * 2));
}

void BM_RenderLine_1600x160(benchmark::State& state) { render_line(state, 160); }
void BM_RenderLine_1600x40(benchmark::State& state) { render_line(state, 40); }

// The across-track blur alone, to see its share of a line.
void BM_BlurAcrossTrack_1600x160(benchmark::State& state) {
  const CameraParams params;
  const auto pixels = static_cast<std::size_t>(params.pixels);
  const auto bands = static_cast<std::size_t>(params.bands);
  std::vector<float> sigma(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    sigma[p] = static_cast<float>(lf::sim::blur_sigma_px(
        10.0 * static_cast<double>(p) / static_cast<double>(pixels - 1), params));
  }
  std::vector<float> in(pixels * bands), out(pixels * bands);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<float>((i * 7919) % 1000) / 1e3f;
  for (auto _ : state) {
    lf::sim::blur_across_track(sigma, in, params.bands, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_RenderLine_1600x160)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderLine_1600x40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BlurAcrossTrack_1600x160)->Unit(benchmark::kMicrosecond);

}  // namespace
