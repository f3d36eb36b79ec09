#pragma once
// Laser sweeps over a block computed from first principles for the calibration estimators' tests:
// a profile of the reading against the spot's position (in X counts), blurred by a moving average
// over the spot's width, read with a delay while the stage moves at constant speed, optionally
// with Gaussian noise and the sensor's 12-bit quantum. Independent of lf/core's code.
#include <cmath>
#include <functional>
#include <random>

#include "lf/core/tagged_reading.h"

namespace lf::test {

struct SweepSpec {
  std::function<double(double)> reading_mm;  ///< unblurred reading at spot position x (counts)
  double start_counts = 0.0;
  double speed_counts_per_s = -2000.0;  ///< signed
  double duration_s = 10.0;
  double poll_s = 0.02;
  double t0_s = 0.0;
  double blur_counts = 0.0;  ///< full width of the box blur
  double delay_s = 0.0;      ///< the reading reflects the spot this long before its tag
  double noise_mm = 0.0;
  double quantum_mm = 0.0;
  unsigned seed = 1;
};

inline Sweep make_sweep(const SweepSpec& s) {
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Sweep out;
  for (double t = 0; t <= s.duration_s + 1e-12; t += s.poll_s) {
    const double x_tag = s.start_counts + s.speed_counts_per_s * t;
    const double x_seen = x_tag - s.speed_counts_per_s * s.delay_s;
    double d = 0;
    // Midpoints of n equal slices of the blur: symmetric about the spot, none on its centre.
    const int n = s.blur_counts > 0 ? 1000 : 1;
    for (int i = 0; i < n; ++i) {
      const double off = n > 1 ? s.blur_counts * ((i + 0.5) / n - 0.5) : 0.0;
      d += s.reading_mm(x_seen + off);
    }
    d /= n;
    if (s.noise_mm > 0) d += s.noise_mm * noise(rng);
    if (s.quantum_mm > 0) d = s.quantum_mm * std::round(d / s.quantum_mm);
    TaggedReading r;
    r.t_s = s.t0_s + t;
    r.x_counts = x_tag;
    r.distance_mm = d;
    r.valid = true;
    out.push_back(r);
  }
  return out;
}

/// A block on the table seen by a beam tilted back towards the camera: its top between
/// lit_counts (the end facing away from the camera, at lower counts) and shadowed_counts; at the
/// shadowed end the reading steps to the table, at the lit end it ramps over ramp_counts (the
/// wall) to the table.
inline std::function<double(double)> block_profile(double lit_counts, double shadowed_counts,
                                                   double top_mm, double table_mm,
                                                   double ramp_counts) {
  return [=](double x) {
    if (x > shadowed_counts) return table_mm;
    if (x >= lit_counts) return top_mm;
    const double into_wall = lit_counts - x;
    if (into_wall >= ramp_counts) return table_mm;
    return top_mm + (table_mm - top_mm) * into_wall / ramp_counts;
  };
}

}  // namespace lf::test
