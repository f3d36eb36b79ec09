#include "lf/core/focus_sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lf/core/input_error.h"

namespace lf {
namespace {

// Heights from low to high in steps, the last one exactly high.
std::vector<double> grid(double low_mm, double high_mm, double step_mm) {
  std::vector<double> out;
  const auto n = static_cast<int>(std::floor((high_mm - low_mm) / step_mm + 1e-9));
  for (int i = 0; i <= n; ++i) out.push_back(low_mm + i * step_mm);
  if (high_mm - out.back() > 1e-9) out.push_back(high_mm);
  return out;
}

std::vector<FocusCurvePoint> points_near(const std::vector<FocusCurvePoint>& points, double z_mm,
                                        double half_span_mm) {
  std::vector<FocusCurvePoint> out;
  for (const auto& p : points) {
    if (std::abs(p.z_mm - z_mm) <= half_span_mm + 1e-9) out.push_back(p);
  }
  return out;
}

}  // namespace

FocusSweep::FocusSweep(const FocusSweepConfig& config) : config_(config) {
  if (!(config.range_high_mm > config.range_low_mm)) {
    throw InputError("focus sweep: range must have low < high (got " +
                     std::to_string(config.range_low_mm) + ":" +
                     std::to_string(config.range_high_mm) + " mm)");
  }
  if (!(config.coarse_step_mm > 0.0) || !(config.fine_step_mm > 0.0) ||
      !(config.fine_half_span_mm > 0.0)) {
    throw InputError("focus sweep: coarse step, fine step and fine span must be > 0 mm");
  }
  plan_ = grid(config.range_low_mm, config.range_high_mm, config.coarse_step_mm);
}

std::optional<double> FocusSweep::next_z_mm() const {
  if (done()) return std::nullopt;
  return plan_[next_];
}

void FocusSweep::record(double value) {
  if (done()) throw std::logic_error("FocusSweep::record after the sweep is done");
  curve_.push_back({phase_, plan_[next_], value});
  if (++next_ < plan_.size()) return;
  if (phase_ == SweepPhase::kCoarse) {
    start_fine();
    return;
  }
  // Fine phase over: fit the fine points.
  std::vector<FocusCurvePoint> fine;
  for (const auto& p : curve_) {
    if (p.phase == SweepPhase::kFine) fine.push_back(p);
  }
  const auto best = std::max_element(fine.begin(), fine.end(),
                                     [](const auto& a, const auto& b) { return a.value < b.value; });
  peak_.value = best->value;
  peak_.best_sample_z_mm = best->z_mm;
  std::optional<double> vertex = parabola_peak_z(fine);
  peak_.interpolated = vertex.has_value();
  if (vertex) {
    // A parabola is not the curve's shape, so the vertex is unbiased only for points placed
    // symmetrically about the peak: refit on the points within the largest span symmetric about
    // the last vertex (the fine sweep is off centre by the coarse fit's error, or clipped by the
    // range).
    const double z_lo = fine.front().z_mm, z_hi = fine.back().z_mm;
    for (int i = 0; i < 4 && vertex; ++i) {
      const double half = std::min({config_.fine_half_span_mm, *vertex - z_lo, z_hi - *vertex});
      if (half < 2.0 * config_.fine_step_mm) break;
      const std::optional<double> refit = parabola_peak_z(points_near(fine, *vertex, half));
      if (!refit) break;
      vertex = refit;
    }
  }
  peak_.z_mm = vertex.value_or(best->z_mm);
  phase_ = SweepPhase::kDone;
}

void FocusSweep::start_fine() {
  std::size_t best = 0;
  for (std::size_t i = 1; i < curve_.size(); ++i) {
    if (curve_[i].value > curve_[best].value) best = i;
  }
  peak_.at_range_edge = best == 0 || best + 1 == curve_.size();
  // Centre the fine sweep on the parabola through the coarse points near the best one: a sweep
  // centred on the peak makes the final fit unbiased for a symmetric curve, whatever its shape.
  const double best_z = curve_[best].z_mm;
  const double centre =
      parabola_peak_z(points_near(curve_, best_z, config_.fine_half_span_mm)).value_or(best_z);
  const double low = std::max(config_.range_low_mm, centre - config_.fine_half_span_mm);
  const double high = std::min(config_.range_high_mm, centre + config_.fine_half_span_mm);
  plan_ = grid(low, high, config_.fine_step_mm);
  next_ = 0;
  phase_ = SweepPhase::kFine;
}

FocusPeak FocusSweep::peak() const {
  if (!done()) throw std::logic_error("FocusSweep::peak before the sweep is done");
  return peak_;
}

std::optional<double> parabola_peak_z(const std::vector<FocusCurvePoint>& points) {
  if (points.size() < 3) return std::nullopt;
  double z_min = points.front().z_mm, z_max = z_min, z_mean = 0.0;
  for (const auto& p : points) {
    z_min = std::min(z_min, p.z_mm);
    z_max = std::max(z_max, p.z_mm);
    z_mean += p.z_mm;
  }
  z_mean /= static_cast<double>(points.size());
  if (z_max - z_min <= 0.0) return std::nullopt;
  // Normal equations of value = a + b u + c u^2 in u = z - mean (well conditioned), by Cramer.
  double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0};
  for (const auto& p : points) {
    const double u = p.z_mm - z_mean;
    double uk = 1.0;
    for (int k = 0; k < 5; ++k) {
      s[k] += uk;
      if (k < 3) t[k] += uk * p.value;
      uk *= u;
    }
  }
  auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double h,
                 double i) { return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g); };
  const double d = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  if (d == 0.0) return std::nullopt;
  const double b = det3(s[0], t[0], s[2], s[1], t[1], s[3], s[2], t[2], s[4]) / d;
  const double c = det3(s[0], s[1], t[0], s[1], s[2], t[1], s[2], s[3], t[2]) / d;
  if (!(c < 0.0)) return std::nullopt;
  const double z = z_mean - b / (2.0 * c);
  if (z < z_min || z > z_max) return std::nullopt;
  return z;
}

}  // namespace lf
