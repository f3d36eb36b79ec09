#include "lf/core/step_sharpening.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lf/core/line_fit.h"

namespace lf {
namespace {

constexpr double kSteepSlope = 1.0;  // mm of height per mm of scan (45 deg)
constexpr double kFootprintMm = 6.0;
constexpr double kMinStepMm = 1.0;
constexpr double kFlatMm = 0.05;
// Where in the ramp the step is, as a fraction of its height (see the header).
constexpr double kRiseFraction = 0.9;
constexpr double kFallFraction = 0.5;  // changes this small (sensor noise) do not break a stretch
// place_rises: readings whose beam crossed the top's height this close to the sharpened edge,
// between this fraction of the step and 1 minus it, place the edge; a line through them is
// trusted with at least kMinRiseReadings of them.
constexpr double kRiseSearchMm = 2.5;
constexpr double kRiseFitFrom = 0.2;
constexpr std::size_t kMinRiseReadings = 2;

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

namespace {

std::optional<double> shadowed_edge_mm(double near_mm, double low_mm, double top_mm,
                                       const std::vector<HeightReading>& readings,
                                       double tan_tilt) {
  const double span_mm = kRiseSearchMm + (top_mm - low_mm) * tan_tilt;
  const auto first = std::lower_bound(readings.begin(), readings.end(), near_mm - span_mm,
                                      [](const HeightReading& r, double s) { return r.s_mm < s; });
  std::vector<double> u_mm, fraction;
  for (auto r = first; r != readings.end() && r->s_mm <= near_mm + span_mm; ++r) {
    const double f = (r->height_mm - low_mm) / (top_mm - low_mm);
    const double u = r->s_mm + (top_mm - r->height_mm) * tan_tilt;
    if (f < kRiseFitFrom || f > 1.0 - kRiseFitFrom || std::abs(u - near_mm) > kRiseSearchMm) {
      continue;
    }
    u_mm.push_back(u);
    fraction.push_back(f);
  }
  if (u_mm.size() < kMinRiseReadings) return std::nullopt;
  const auto line = fit_line(u_mm, fraction);
  if (!line || !(line->slope > 0.0)) return std::nullopt;
  return line->x_at(0.5);
}

}  // namespace

void place_rises(std::vector<double>& f, double from_mm, double ds_mm,
                 const std::vector<HeightReading>& readings, double tan_tilt) {
  for (std::size_t k = 0; k + 1 < f.size(); ++k) {
    const double low = f[k], high = f[k + 1];
    if (!(high - low >= kMinStepMm)) continue;
    // The flat sides sharpen_steps made: the edge may move only within them.
    std::size_t lo = k, hi = k + 1;
    while (lo > 0 && f[lo - 1] == low) --lo;
    while (hi + 1 < f.size() && f[hi + 1] == high) ++hi;
    const double edge_s = from_mm + (static_cast<double>(k) + 0.5) * ds_mm;
    const auto placed = shadowed_edge_mm(edge_s, low, high, readings, tan_tilt);
    if (!placed) continue;
    // The first cell on the top: the first whose centre lies past the edge.
    const double cell = std::ceil((*placed - from_mm) / ds_mm - 1e-9);
    const auto first_top = static_cast<std::size_t>(
        std::clamp(cell, static_cast<double>(lo + 1), static_cast<double>(hi)));
    for (std::size_t i = lo; i <= hi; ++i) f[i] = i < first_top ? low : high;
    k = hi - 1;
  }
}

}  // namespace lf
