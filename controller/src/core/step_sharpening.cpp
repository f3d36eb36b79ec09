#include "lf/core/step_sharpening.h"

#include <algorithm>
#include <cmath>

namespace lf {
namespace {

constexpr double kSteepSlope = 1.0;  // mm of height per mm of scan (45 deg)
constexpr double kFootprintMm = 4.0;
constexpr double kMinStepMm = 1.0;
constexpr double kFlatMm = 0.05;  // changes this small (sensor noise) do not break a stretch

}  // namespace

void sharpen_steps(std::vector<double>& f, double ds_mm) {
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
    if (std::abs(high - low) >= kMinStepMm && width_mm <= kFootprintMm &&
        std::abs(high - low) / width_mm > kSteepSlope) {
      const double lower = std::min(low, high);
      for (std::size_t k = i + 1; k < j; ++k) f[k] = lower;
    }
    i = j;
  }
}

}  // namespace lf
