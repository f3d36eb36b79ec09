#include "lf/core/thesis_log_replay.h"

#include <algorithm>
#include <cmath>

#include "lf/io/ild1302.h"

namespace lf {

double thesis_sensor_distance_mm(int raw_count) {
  return ild1302::distance_from_raw(raw_count);
}

std::int64_t adjustment_steps(double adjust_mm, int z_steps_per_mm) {
  return std::llround(std::abs(adjust_mm) * z_steps_per_mm);
}

std::optional<int> whole_step_steps_per_mm(const std::vector<double>& adjust_mm, int min_z,
                                           int max_z) {
  if (adjust_mm.empty()) return std::nullopt;
  for (int z = std::max(min_z, 1); z <= max_z; ++z) {
    bool all_whole = true;
    for (double a : adjust_mm) {
      const double abs_a = std::abs(a);
      if (abs_a == 0) continue;
      // Half a unit in the 6th significant digit of the printed A, in steps; a hair more for
      // the binary representation of the transcribed decimal.
      const double half_unit_mm = 0.5 * std::pow(10.0, std::floor(std::log10(abs_a)) - 5);
      const double steps = abs_a * z;
      if (std::abs(steps - std::round(steps)) > half_unit_mm * z * (1 + 1e-9) + 1e-9) {
        all_whole = false;
        break;
      }
    }
    if (all_whole) return z;
  }
  return std::nullopt;
}

namespace {
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

std::optional<RefocusSpacing> refocus_spacing(const std::vector<std::optional<double>>& x_mm) {
  std::vector<double> gaps;
  for (std::size_t i = 1; i < x_mm.size(); ++i) {
    if (x_mm[i] && x_mm[i - 1]) gaps.push_back(*x_mm[i] - *x_mm[i - 1]);
  }
  if (gaps.empty()) return std::nullopt;
  const double all_median_mm = median_of(gaps);
  RefocusSpacing s;
  std::vector<double> single;
  for (double g : gaps) {
    if (g >= 1.5 * all_median_mm) {
      ++s.skipped;
    } else {
      single.push_back(g);
    }
  }
  if (single.empty()) return std::nullopt;  // only possible for non-increasing positions
  s.intervals = static_cast<int>(single.size());
  s.min_mm = *std::min_element(single.begin(), single.end());
  s.max_mm = *std::max_element(single.begin(), single.end());
  // The median of the single intervals: skipped events would otherwise pull it up.
  s.median_mm = median_of(single);
  return s;
}

}  // namespace lf
