#pragma once
// The tilted laser triangulation sensor (optoNCDT 1302-200 as the thesis used it).
//
// Geometry (scan plane x-z): the beam is tilted tilt_deg from vertical, leaning back towards the
// camera line as it goes down, and crosses the focal plane offset_mm ahead of the camera line; its
// reading is the distance along the beam. The receiver sits beside the emitter on the camera's
// side, perpendicular to the beam, and sees the spot at the triangulation angle.
//
// Per raw sample (750 Hz), docs/physics.md section 2.4:
// 1. the Gaussian spot (1/e^2 diameter 2.1 mm at the start of range to 2.3 mm at the end) is cast
//    as a bundle of parallel sub-rays onto the height field;
// 2. each hit is weighted by the spot profile, the surface's laser reflectance and whether the
//    receiver can see it (occlusion);
// 3. each hit reads as the distance at which the receiver's line of sight through it crosses the
//    beam axis (exact triangulation), and the reading is their weighted mean: reflectance edges
//    finer than the spot shift it (the thesis's ripples on printed bars);
// 4. too weak a return (dark, occluded) -> no target; too much light (specular patch, lamp) ->
//    saturated;
// 5. white plus correlated noise, a fixed linearity error, 12-bit quantisation of the output,
//    moving average over average_count raw samples; the application polls the newest output.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "lf/io/ild1302.h"
#include "lf/io/samples.h"
#include "lf/sim/scene.h"

namespace lf::sim {

struct LaserParams {
  double tilt_deg = 15.0;       ///< from vertical, in the scan plane
  double offset_mm = 13.65;     ///< spot ahead of the camera line at the focal plane
  double standoff_mm = 170.0;   ///< reading when the surface under the spot is at the focal plane
  double range_start_mm = 60.0;  ///< SMR
  double range_mm = 200.0;       ///< measuring range
  double raw_rate_hz = 750.0;
  int average_count = 75;       ///< sensor's moving average (SA_MovingCount)
  double spot_diameter_start_mm = 2.1;  ///< 1/e^2 diameter at the start of the range
  double spot_diameter_end_mm = 2.3;
  /// Angle between beam and receiver line of sight at the standoff. Not in the ILD1302 data we
  /// have; a long-range head (200 mm range from 60 mm) has a small one: a ~40 mm baseline at the
  /// 160 mm mid-range is ~14 deg. With it 1 mm bars ripple the reading by ~0.55 mm (fig. 26).
  double triangulation_deg = 14.0;
  /// White noise per raw sample plus a correlated part (AR(1), correlation time below): the data
  /// sheet's 100 um unaveraged falls only to 40 um with 64 averages, so part of it is correlated.
  /// With these values the 75-sample output scatters by ~0.02 mm plus the 0.05 mm quantum.
  double noise_mm = 0.09;
  double correlated_noise_mm = 0.025;
  double correlated_noise_time_s = 0.03;
  double linearity_mm = 0.1;  ///< amplitude of the fixed linearity error (spec +-0.2 % FSO = 0.4)
  double min_return = 0.05;   ///< weakest relative return (reflectance x visible spot) that reads
  double saturation = 1.0;    ///< specular + lamp light at the spot above this saturates
  double specular_gain = 3.0;  ///< how much light a fully specular patch sends to the receiver
  double footprint_rate_hz = 75.0;  ///< spot evaluations per second, interpolated in between
  double latency_s = 0.002;   ///< from the sensor to the application
};

/// 12-bit output of the ILD1302 as the thesis reads it: the device fact lives in the contract.
namespace ild1302 {
using lf::ild1302::distance_from_raw;
using lf::ild1302::kRawMax;
using lf::ild1302::kRawMin;
using lf::ild1302::raw_from_distance;
}  // namespace ild1302

/// What the spot sees at one instant, before noise and averaging.
struct SpotReading {
  DistanceStatus status = DistanceStatus::kNoTarget;
  double distance_mm = 0.0;  ///< centroid reading along the beam (valid only)
  double spot_x_mm = 0.0;    ///< world x of the beam's centre hit
};

class LaserModel {
 public:
  LaserModel(const Scene& scene, const LaserParams& params);

  /// The noise-free reading for the camera line at world x_fov_mm and the focal plane at
  /// z_focal_mm.
  SpotReading read_spot(double x_fov_mm, double z_focal_mm) const;
  /// Distance along the centre ray to the first surface it meets; nullopt outside the range.
  std::optional<double> centre_distance_mm(double x_fov_mm, double z_focal_mm) const;

  /// Takes every raw sample due up to now with the rig at the given pose.
  void advance_to(Time now, double x_fov_mm, double z_focal_mm, std::mt19937_64& rng);
  /// The newest averaged output, as the application's poll returns it.
  DisplacementSample latest() const { return latest_; }

 private:
  struct Row {  ///< the scene along x at one y of the spot's footprint
    std::vector<float> height_mm, reflectance, specular, lamp, block_max_mm;
    double max_height_mm = 0.0;
  };
  struct Hit {
    double t_mm;
    double x_mm;
    double z_mm;
  };
  /// First hit of the ray (ox - t sin, oz - t cos) for t in [t_min, t_max]; the ray cannot meet
  /// anything above start_height_mm, so the search starts there.
  std::optional<Hit> cast(const Row& row, double ox, double oz, double t_min, double t_max,
                          double start_height_mm) const;
  /// A height nothing on the way to a hit near x_mm rises above.
  double max_height_near(const Row& row, double x_mm) const;
  bool visible(const Row& row, double x, double z, double rx, double rz) const;
  double sample(const std::vector<float>& v, double x_mm) const;
  double linearity_error_mm(double distance_mm) const;

  LaserParams params_;
  double sin_tilt_, cos_tilt_;
  double x0_mm_ = 0.0;
  static constexpr double kStepMm = 0.02;
  static constexpr int kBlock = 32;
  std::vector<Row> rows_;               ///< one per across-track sub-ray
  std::vector<double> across_offsets_;  ///< in units of the spot's 1/e^2 radius
  std::vector<double> along_offsets_;

  double raw_period_s_;
  std::int64_t next_raw_index_ = 0;
  double footprint_period_s_;
  double prev_eval_s_ = -1.0, next_eval_s_ = -1.0;
  SpotReading prev_spot_, next_spot_;
  double correlated_noise_mm_ = 0.0;
  std::vector<double> window_;  ///< ring buffer of raw distances, NaN for no return
  std::size_t window_pos_ = 0;
  std::size_t window_fill_ = 0;
  double window_sum_ = 0.0;
  int window_invalid_ = 0;
  DistanceStatus window_failure_ = DistanceStatus::kNoTarget;
  std::normal_distribution<double> noise_{0.0, 1.0};
  DisplacementSample latest_;
};

}  // namespace lf::sim
