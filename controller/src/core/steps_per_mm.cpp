#include "lf/core/steps_per_mm.h"

#include <cmath>
#include <cstdlib>

namespace lf {

bool ThesisCompatCalibrationList::add(double distance_mm, std::int64_t z_counts) {
  if (distance_mm < 1) return false;  // "if out of range (->0mm), don't save value"
  if (!pairs_.empty() && !(distance_mm < pairs_.back().distance_mm)) return false;
  pairs_.push_back({distance_mm, z_counts});
  return true;
}

int ThesisCompatCalibrationList::steps_per_mm() const { return thesis_compat_steps_per_mm(pairs_); }

int thesis_compat_steps_per_mm(const std::vector<DistancePositionPair>& stored_pairs) {
  const auto size = static_cast<int>(stored_pairs.size());
  if (size == 0) return -1;
  double avg_diff_sum = 0;
  for (int i = 0; i + 1 < size; ++i) {
    const double mm_diff = std::abs(stored_pairs[i].distance_mm - stored_pairs[i + 1].distance_mm);
    const int steps_diff =
        static_cast<int>(std::llabs(stored_pairs[i].z_counts - stored_pairs[i + 1].z_counts));
    avg_diff_sum += steps_diff / mm_diff;
  }
  // mCalibratedStepsPerMmValue (an int) = avg_diff_sum / (size - 1); with one pair this divides
  // by zero in the thesis; we return -1 there instead of undefined behaviour.
  if (size == 1) return -1;
  const int value = static_cast<int>(avg_diff_sum / (size - 1));
  return std::abs(value);
}

double flat_counts_per_laser_mm(double z_counts_per_mm, double tilt_deg) {
  if (!(z_counts_per_mm > 0)) return kThesisFlatCountsPerLaserMm;
  return z_counts_per_mm * std::cos(tilt_deg * std::acos(-1.0) / 180.0);
}

std::optional<LinearFit> fit_counts_per_mm(const std::vector<DistancePositionPair>& pairs) {
  const std::size_t n = pairs.size();
  if (n < 3) return std::nullopt;
  // Centre the data first: z counts are around 1e6, so raw sums would lose precision.
  double mean_d = 0, mean_z = 0;
  for (const auto& p : pairs) {
    mean_d += p.distance_mm;
    mean_z += static_cast<double>(p.z_counts);
  }
  mean_d /= static_cast<double>(n);
  mean_z /= static_cast<double>(n);
  double sdd = 0, sdz = 0;
  for (const auto& p : pairs) {
    const double dd = p.distance_mm - mean_d;
    sdd += dd * dd;
    sdz += dd * (static_cast<double>(p.z_counts) - mean_z);
  }
  if (sdd <= 0) return std::nullopt;
  LinearFit fit;
  fit.n = n;
  fit.slope = sdz / sdd;
  fit.intercept = mean_z - fit.slope * mean_d;
  double ssr = 0;
  for (const auto& p : pairs) {
    const double r = static_cast<double>(p.z_counts) - (fit.intercept + fit.slope * p.distance_mm);
    ssr += r * r;
  }
  fit.residual_rms = std::sqrt(ssr / static_cast<double>(n));
  fit.slope_stderr = std::sqrt(ssr / static_cast<double>(n - 2) / sdd);
  return fit;
}

}  // namespace lf
