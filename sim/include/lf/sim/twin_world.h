#pragma once
// The digital twin as a world that something else drives: the stages, laser, vibration and
// camera, without a controller loop. SimHarness drives it step by step in simulated time; the
// app's emulated rig advances it in wall-clock time and serves its stages and laser through the
// hardware protocol emulators, so the real drivers and the real-time harness run against the same
// physics. Pure and single-threaded like the rest of sim/: the caller advances it and guards it.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "lf/sim/laser_model.h"
#include "lf/sim/line_record.h"
#include "lf/sim/line_renderer.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/scene.h"
#include "lf/sim/stage_model.h"
#include "lf/core/vibration_model.h"

namespace lf::sim {

class TwinWorld {
 public:
  /// The scene must outlive the world; lines may be null (no ground truth is kept).
  TwinWorld(const Scene& scene, const RigConfig& rig, const SimParams& sim, LineSink* lines);

  /// One step of sim.dt_s: stages, laser, vibration, then the camera lines that fall due.
  void step();
  /// Steps until the next step would pass t_s.
  void advance_to(double t_s);
  /// steps * dt on the integer-nanosecond clock the controller sees (no accumulated rounding).
  Time now() const { return time_from_seconds(static_cast<double>(steps_) * sim_.dt_s); }
  double time_s() const { return to_seconds(now()); }

  StageModel& stage(AxisId axis) { return axis == AxisId::kX ? x_ : z_; }
  const StageModel& stage(AxisId axis) const { return axis == AxisId::kX ? x_ : z_; }
  /// Camera line position (world x) and focal plane height (world z). Stage counts to world: the
  /// scan runs towards lower X counts; higher Z counts move the camera down (the thesis's
  /// conventions).
  double x_fov_mm() const { return scene_.scan_start_x_mm - x_.travel_mm(); }
  double z_focal_mm() const { return z_focal_start_mm_ - z_.travel_mm(); }
  /// The laser's newest averaged output.
  DisplacementSample laser_latest() const { return laser_.latest(); }

  /// The camera's first line is due at t_s: now, or the step about to be taken (SimHarness
  /// applies a start command before it steps the world).
  void start_capture(double t_s);
  void stop_capture();
  bool capturing() const { return capturing_; }
  double capture_start_s() const { return capture_start_s_; }
  std::int64_t lines() const { return lines_; }
  double max_z_speed_mm_s() const { return max_z_speed_mm_s_; }
  /// Camera line travel since the capture started, in mm.
  double scanned_mm() const;

 private:
  void capture_line();

  const Scene& scene_;
  RigConfig rig_;
  SimParams sim_;
  LineSink* lines_sink_;
  StageModel x_, z_;
  LaserModel laser_;
  VibrationModel vibration_;
  LineRenderer renderer_;
  std::mt19937_64 laser_rng_, camera_rng_;
  double z_focal_start_mm_;
  std::int64_t steps_ = 0;
  bool capturing_ = false;
  double capture_start_s_ = 0.0;
  double capture_start_x_mm_ = 0.0;
  double furthest_line_x_mm_ = 0.0;  ///< the furthest any line has been taken so far
  std::int64_t next_frame_ = 0;
  std::int64_t lines_ = 0;
  double max_z_speed_mm_s_ = 0.0;
  std::vector<float> surface_;
  std::vector<std::uint16_t> bil_;
};

}  // namespace lf::sim
