#include "lf/sim/focus_sweep_run.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lf/sim/stage_model.h"

namespace lf::sim {
namespace {

// A move of the 16 mm range takes a few seconds at setting 400; far more means a stuck stage.
constexpr double kSettleTimeoutS = 60.0;

class SweepRig {
 public:
  SweepRig(const Scene& scene, const RigConfig& rig, const SimParams& sim,
           const FocusSweepRunConfig& config)
      : config_(config),
        dt_s_(sim.dt_s),
        frame_period_s_(rig.camera.frame_period_s),
        z_(AxisId::kZ, rig.z),
        camera_(scene, rig.camera, config.image, sim.seed),
        x_world_mm_(scene.scan_start_x_mm),
        z_focal_start_mm_(scene.height_mm(scene.scan_start_x_mm, scene.track_y_mm) +
                          rig.focus_offset_mm),
        start_counts_(rig.z.start_counts) {
    z_.command(set_speed(AxisId::kZ, config.z_speed_setting), now());
  }

  // Higher Z counts move the camera down (the thesis's convention), so up is fewer counts.
  void move_to(double z_mm) {
    const auto target =
        start_counts_ - static_cast<std::int64_t>(std::llround(z_mm * config_.z_counts_per_mm));
    z_.command(move_absolute(AxisId::kZ, target), now());
    const double deadline_s = t_s_ + kSettleTimeoutS;
    do {
      advance(dt_s_);
      if (t_s_ > deadline_s) {
        throw std::runtime_error("focus sweep: Z stage did not settle at " +
                                 std::to_string(z_mm) + " mm");
      }
    } while (z_.moving());
    if (z_.at_limit_low() || z_.at_limit_high()) {
      throw std::runtime_error("focus sweep: Z stage at its travel end at " +
                               std::to_string(z_mm) + " mm; narrow --range-mm");
    }
  }

  // A still camera sees the same ground line in every frame: averaging the frames cuts the noise
  // by sqrt(frames) without losing any of the line's detail, which the noise otherwise swamps on
  // low-contrast ground (the table's texture is a few per cent). The window is that mean line,
  // repeated for the 3 x 3 stencils: along track a still camera has no structure to measure.
  double measure_here() {
    const auto width = static_cast<std::size_t>(config_.image.window.width());
    mean_line_.assign(width, 0.0);
    for (int f = 0; f < config_.lines_per_step; ++f) {
      advance(frame_period_s_);
      const std::span<const double> line = camera_.capture(x_world_mm_, z_focal_mm());
      for (std::size_t p = 0; p < width; ++p) mean_line_[p] += line[p];
    }
    const int rows = min_rows(config_.measure);
    window_.clear();
    for (int r = 0; r < rows; ++r) {
      for (double v : mean_line_) window_.push_back(v / config_.lines_per_step);
    }
    return focus_measure(config_.measure, GrayWindow(window_, rows, static_cast<int>(width)));
  }

  double z_focal_mm() const { return z_focal_start_mm_ - z_.travel_mm(); }
  double z_focal_start_mm() const { return z_focal_start_mm_; }
  double true_focus_mm() const { return camera_.window_centre_height_mm(x_world_mm_); }
  double t_s() const { return t_s_; }

 private:
  Time now() const { return time_from_seconds(t_s_); }
  void advance(double dt_s) {
    z_.advance(dt_s);
    t_s_ += dt_s;
  }

  const FocusSweepRunConfig& config_;
  double dt_s_, frame_period_s_;
  StageModel z_;
  FocusCamera camera_;
  double x_world_mm_, z_focal_start_mm_;
  std::int64_t start_counts_;
  double t_s_ = 0.0;
  std::vector<double> mean_line_, window_;
};

}  // namespace

FocusSweepRunResult run_focus_sweep(const Scene& scene, const RigConfig& rig, const SimParams& sim,
                                    const FocusSweepRunConfig& config) {
  FocusSweep sweep(config.sweep);
  SweepRig r(scene, rig, sim, config);
  FocusSweepRunResult out;
  out.z_focal_start_mm = r.z_focal_start_mm();
  while (const std::optional<double> z_mm = sweep.next_z_mm()) {
    r.move_to(*z_mm);
    out.curve_z_focal_mm.push_back(r.z_focal_mm());
    sweep.record(r.measure_here());
  }
  out.curve = sweep.curve();
  out.peak = sweep.peak();
  out.chosen_z_mm = config.pick_z_mm.value_or(out.peak.z_mm);
  r.move_to(out.chosen_z_mm);
  out.z_focal_final_mm = r.z_focal_mm();
  out.true_focus_mm = r.true_focus_mm();
  out.sim_time_s = r.t_s();
  return out;
}

}  // namespace lf::sim
