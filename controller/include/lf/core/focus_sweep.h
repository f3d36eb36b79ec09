#pragma once
// The initial focusing before a scan (thesis appendix 7.1, step 7): sweep the camera through a
// height range, measure a focus value at each height, find the peak. A pure state machine in the
// manner of libcamera's autofocus: it says where to measure next and is told what was measured;
// whoever owns the stage and the camera (sim or hardware harness) moves, captures and measures.
#include <optional>
#include <vector>

namespace lf {

/// Heights are the camera's height relative to where the sweep starts, mm, up positive.
struct FocusSweepConfig {
  double range_low_mm = -8.0;
  double range_high_mm = 8.0;
  double coarse_step_mm = 0.5;
  double fine_step_mm = 0.2;
  /// The fine sweep covers the coarse peak +- this, and the peak is the vertex of a parabola
  /// fitted to all its points. Wide on purpose: near focus the curve is flat and its noise
  /// decides the best sample; where it is located is in its flanks.
  double fine_half_span_mm = 3.0;
};

enum class SweepPhase { kCoarse, kFine, kDone };

struct FocusCurvePoint {
  SweepPhase phase = SweepPhase::kCoarse;
  double z_mm = 0.0;
  double value = 0.0;
};

struct FocusPeak {
  double z_mm = 0.0;         ///< where to focus: the fitted vertex, or the best sample
  double value = 0.0;        ///< the best sample's value
  double best_sample_z_mm = 0.0;
  bool interpolated = false;  ///< false when the fit had no maximum inside the fine points
  bool at_range_edge = false;  ///< the coarse peak was the first or last coarse point
};

class FocusSweep {
 public:
  /// Throws lf::InputError on an empty range or steps that are not > 0.
  explicit FocusSweep(const FocusSweepConfig& config);

  /// Where to measure next; nullopt once the sweep is done.
  std::optional<double> next_z_mm() const;
  SweepPhase phase() const { return phase_; }
  bool done() const { return phase_ == SweepPhase::kDone; }
  /// The focus value measured at next_z_mm(). Throws std::logic_error when done.
  void record(double value);

  const std::vector<FocusCurvePoint>& curve() const { return curve_; }
  /// Throws std::logic_error before done().
  FocusPeak peak() const;

 private:
  void start_fine();

  FocusSweepConfig config_;
  SweepPhase phase_ = SweepPhase::kCoarse;
  std::vector<double> plan_;  ///< heights of the current phase
  std::size_t next_ = 0;
  std::vector<FocusCurvePoint> curve_;
  FocusPeak peak_;
};

/// Least-squares parabola through (z, value) points; the z of its maximum, or nullopt when it
/// opens upwards, has fewer than 3 distinct z, or its vertex lies outside the points' z range.
std::optional<double> parabola_peak_z(const std::vector<FocusCurvePoint>& points);

}  // namespace lf
