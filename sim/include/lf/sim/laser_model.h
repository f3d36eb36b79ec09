#pragma once
// The tilted laser triangulation sensor (optoNCDT 1302-200 as the thesis used it): the beam is
// tilted tilt_deg from vertical in the scan plane and crosses the focal plane offset_mm ahead of
// the camera line; the reading is the distance along the beam to the first surface hit, sampled
// at 750 Hz with white noise, averaged over N raw samples, and output as a 12-bit count.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "lf/io/samples.h"
#include "lf/sim/scene.h"

namespace lf::sim {

struct LaserParams {
  double tilt_deg = 15.0;  ///< from vertical, in the scan plane; the beam leans towards the FOV
  double offset_mm =
      13.65;  ///< spot ahead of the camera line where the beam crosses the focal plane
  double standoff_mm = 170.0;    ///< reading when the surface under the spot is at the focal plane
  double range_start_mm = 60.0;  ///< SMR
  double range_mm = 200.0;       ///< measuring range
  double raw_rate_hz = 750.0;
  int average_count = 75;    ///< sensor's moving average (SA_MovingCount)
  double noise_mm = 0.05;    ///< white noise per raw sample (1 sigma)
  double latency_s = 0.002;  ///< from the sensor to the application
};

/// 12-bit output of the ILD1302 as the thesis reads it (DisplacementSensor::getDisplacement):
/// distance_mm = (raw * 1.02 / 4096 - 0.01) * 200 + 60, valid only for raw 40..4055.
namespace ild1302 {
inline constexpr int kRawMin = 40;
inline constexpr int kRawMax = 4055;
double distance_from_raw(int raw);
/// Nearest raw count for a distance (may fall outside the valid range).
int raw_from_distance(double distance_mm);
}  // namespace ild1302

class LaserModel {
 public:
  LaserModel(const Scene& scene, const LaserParams& params);

  /// Noise-free distance along the beam for the camera line at world x_fov_mm and the focal plane
  /// at z_focal_mm; nullopt when nothing is hit within the measuring range.
  std::optional<double> true_distance_mm(double x_fov_mm, double z_focal_mm) const;
  /// World x where the beam meets the surface (the spot), if it does.
  std::optional<double> spot_x_mm(double x_fov_mm, double z_focal_mm) const;

  /// Takes every raw sample due up to now with the rig at the given pose.
  void advance_to(Time now, double x_fov_mm, double z_focal_mm, std::mt19937_64& rng);
  /// The newest averaged output, as the application's poll returns it.
  DisplacementSample latest() const { return latest_; }

 private:
  struct Hit {
    double t_mm;
    double x_mm;
  };
  std::optional<Hit> cast(double x_fov_mm, double z_focal_mm) const;
  double profile_at(double x_mm) const;

  LaserParams params_;
  double sin_tilt_, cos_tilt_;
  // The spot always lies on the track (y fixed), so the beam is cast against a 1-D profile,
  // with per-block maxima to skip quickly over ground the beam passes high above.
  double profile_x0_mm_ = 0.0, profile_step_mm_ = 0.02;
  std::vector<float> profile_mm_;
  static constexpr int kBlock = 32;
  std::vector<float> block_max_mm_;
  double period_s_;
  std::int64_t next_raw_index_ = 0;
  std::vector<double> window_;  ///< ring buffer of raw distances, NaN for no return
  std::size_t window_pos_ = 0;
  std::size_t window_fill_ = 0;
  double window_sum_ = 0.0;
  int window_invalid_ = 0;
  std::normal_distribution<double> noise_{0.0, 1.0};
  DisplacementSample latest_;
};

}  // namespace lf::sim
