#include "lf/core/step_sharpening.h"

#include <algorithm>
#include <cmath>

namespace lf {
namespace {

constexpr double kSteepSlope = 1.0;  // mm of height per mm of scan (45 deg)
constexpr double kFootprintMm = 6.0;
constexpr double kMinStepMm = 1.0;
constexpr double kFlatMm = 0.05;
// Where in the ramp the step is, as a fraction of its height (see the header).
constexpr double kRiseFraction = 0.9;
constexpr double kFallFraction = 0.5;  // changes this small (sensor noise) do not break a stretch

}  // namespace

void sharpen_steps(std::vector<double>& f, double ds_mm, SharpenRamps which) {
  std::size_t i = 0;
  while (i + 1 < f.size()) {
    const double d0 = f[i + 1] - f[i];
    if (std::abs(d0) < kFlatMm) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;  // the monotonic stretch runs from i to j
    while (j + 1 < f.size() && (f[j + 1] - f[j]) * (d0 > 0 ? 1 : -1) > -kFlatMm) ++j;
    while (j > i + 1 && std::abs(f[j] - f[j - 1]) < kFlatMm) --j;  // without its flat end
    const double low = f[i], high = f[j];
    const double width_mm = static_cast<double>(j - i) * ds_mm;
    const bool wanted = high > low || which == SharpenRamps::kRisesAndFalls;
    if (wanted && std::abs(high - low) >= kMinStepMm && width_mm <= kFootprintMm &&
        std::abs(high - low) / width_mm > kSteepSlope) {
      const double lower = std::min(low, high), upper = std::max(low, high);
      const double fraction = high > low ? kRiseFraction : kFallFraction;
      const double at = lower + fraction * (upper - lower);
      for (std::size_t k = i + 1; k < j; ++k) f[k] = f[k] >= at ? upper : lower;
    }
    i = j;
  }
}

}  // namespace lf
