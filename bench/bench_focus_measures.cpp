// Speed of the focus measures on the thesis's benchmark windows (table 5: ms per call on a
// 20-line sample; 0.058 ms gradient, 0.9 ms Laplacian, 15.2 ms DWT on its 2012 machine), as a
// whole-window call and as the streaming update (one new line, then the window's value), with a
// straightforward OpenCV Laplacian energy in the same run for comparison.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "lf/core/focus_measures.h"
#include "lf/core/streaming_focus.h"
#include "lf/core/wavelet_focus.h"

namespace {

constexpr int kLines = 20;

// A normalised-looking texture: values around 1, a new row every call of next_line.
struct Texture {
  explicit Texture(int width_px) : width(width_px), rng(11), u(0.8, 1.2) {
    window.resize(static_cast<std::size_t>(kLines * width));
    for (double& x : window) x = u(rng);
    line.resize(static_cast<std::size_t>(width));
  }
  const std::vector<double>& next_line() {
    for (double& x : line) x = u(rng);
    return line;
  }
  int width;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u;
  std::vector<double> window, line;
};

void whole_window(benchmark::State& state, lf::FocusMeasure m) {
  Texture t(static_cast<int>(state.range(0)));
  const lf::GrayWindow w(t.window, kLines, t.width);
  // The DWT as a caller that measures repeatedly would use it: buffers kept between calls.
  lf::WaveletRatioWorkspace dwt;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m == lf::FocusMeasure::kWavelet ? dwt.ratio(w)
                                                             : lf::focus_measure(m, w));
  }
  state.SetLabel(std::string(lf::to_string(m)));
}

void streaming_update(benchmark::State& state, lf::FocusMeasure m) {
  Texture t(static_cast<int>(state.range(0)));
  lf::StreamingFocusMeasure s(m, kLines, t.width);
  for (int i = 0; i < kLines; ++i) s.push(t.next_line());
  const std::vector<double>& line = t.next_line();
  for (auto _ : state) {
    s.push(line);
    benchmark::DoNotOptimize(s.value());
  }
  state.SetLabel(std::string(lf::to_string(m)));
}

// Equation 6 the obvious OpenCV way: filter2D with the table 1 kernel, then the sum of squares
// over the interior (filter2D extends the borders; the measure does not use them).
void opencv_laplacian_energy(benchmark::State& state) {
  Texture t(static_cast<int>(state.range(0)));
  const cv::Mat image(kLines, t.width, CV_64F, t.window.data());
  const cv::Mat kernel = (cv::Mat_<double>(3, 3) << -1, -4, -1, -4, 20, -4, -1, -4, -1);
  cv::Mat response;
  const cv::Rect interior(1, 1, t.width - 2, kLines - 2);
  for (auto _ : state) {
    cv::filter2D(image, response, CV_64F, kernel);
    const cv::Mat r = response(interior);
    benchmark::DoNotOptimize(r.dot(r));
  }
  state.SetLabel("opencv laplacian");
}

void register_all() {
  for (lf::FocusMeasure m : lf::all_focus_measures()) {
    const std::string name(lf::to_string(m));
    benchmark::RegisterBenchmark(("window/" + name).c_str(), whole_window, m)
        ->Arg(1600)->Arg(200)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("stream/" + name).c_str(), streaming_update, m)
        ->Arg(1600)->Arg(200)->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("window/opencv-laplacian", opencv_laplacian_energy)
      ->Arg(1600)->Arg(200)->Unit(benchmark::kMicrosecond);
}

const int kRegistered = (register_all(), 0);

}  // namespace
