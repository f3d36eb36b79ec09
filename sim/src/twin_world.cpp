#include "lf/sim/twin_world.h"

#include <algorithm>
#include <cmath>

#include "lf/sim/line_defocus.h"
#include "lf/sim/random_stream.h"

namespace lf::sim {
namespace {

}  // namespace

TwinWorld::TwinWorld(const Scene& scene, const RigConfig& rig, const SimParams& sim,
                     LineSink* lines)
    : scene_(scene),
      rig_(rig),
      sim_(sim),
      lines_sink_(lines),
      x_(AxisId::kX, rig.x),
      z_(AxisId::kZ, rig.z),
      laser_(scene, rig.laser),
      vibration_(rig.vibration),
      renderer_(scene, rig.camera),
      laser_rng_(random_stream(sim.seed, RandomStream::kLaser)),
      camera_rng_(random_stream(sim.seed, RandomStream::kCamera)),
      z_focal_start_mm_(scene.height_mm(scene.scan_start_x_mm, scene.track_y_mm) +
                        rig.focus_offset_mm),
      surface_(static_cast<std::size_t>(rig.camera.pixels)),
      bil_(sim.render_cube ? static_cast<std::size_t>(rig.camera.pixels) *
                                 static_cast<std::size_t>(rig.camera.bands)
                           : 0) {
  laser_.advance_to(Time{}, x_fov_mm(), z_focal_mm(), laser_rng_);
}

void TwinWorld::advance_to(double t_s) {
  while (static_cast<double>(steps_ + 1) * sim_.dt_s <= t_s) step();
}

void TwinWorld::start_capture(double t_s) {
  if (capturing_) return;
  capturing_ = true;
  capture_start_s_ = t_s;
  capture_start_x_mm_ = x_fov_mm();
  furthest_line_x_mm_ = capture_start_x_mm_;
  next_frame_ = 0;
}

void TwinWorld::stop_capture() { capturing_ = false; }

double TwinWorld::scanned_mm() const {
  return capturing_ || lines_ > 0 ? x_fov_mm() - capture_start_x_mm_ : 0.0;
}

void TwinWorld::step() {
  ++steps_;
  const double t_s = time_s();
  x_.advance(sim_.dt_s);
  z_.advance(sim_.dt_s);
  laser_.advance_to(now(), x_fov_mm(), z_focal_mm(), laser_rng_);
  vibration_.advance(sim_.dt_s, z_.acceleration_mm_s2(), z_.velocity_mm_s(),
                     z_.moving() && z_.full_step_mode());
  if (!capturing_) return;
  max_z_speed_mm_s_ = std::max(max_z_speed_mm_s_, std::abs(z_.velocity_mm_s()));
  while (capture_start_s_ + static_cast<double>(next_frame_) * rig_.camera.frame_period_s <= t_s) {
    capture_line();
  }
}

void TwinWorld::capture_line() {
  // The camera looks where its line of sight points: shifted along the scan by vibration. It sits
  // focus_distance above its focal plane: an object nearer than that is seen with a smaller
  // footprint; the X motion during the exposure smears the line.
  const double x_world = x_fov_mm() + vibration_.offset_mm();
  const double z_focal = z_focal_mm();
  const double track_height = scene_.height_mm(x_world, scene_.track_y_mm);
  renderer_.set_line_geometry(
      (rig_.camera.focus_distance_mm + z_focal - track_height) / rig_.camera.focus_distance_mm,
      std::abs(x_.velocity_mm_s()) * rig_.camera.frame_period_s);
  renderer_.surface_heights(x_world, surface_);
  LineRecord rec;
  rec.line = next_frame_++;
  rec.t_s = time_s();
  rec.x_mm = x_fov_mm() - scene_.scan_start_x_mm;
  rec.z_focal_mm = z_focal;
  rec.surface_mm = surface_[static_cast<std::size_t>(renderer_.track_pixel())];
  rec.defocus_mm = std::abs(rec.surface_mm - z_focal);
  rec.in_dof = rec.defocus_mm <= rig_.camera.dof_mm;
  rec.line_of_sight_offset_px = vibration_.offset_mm() / rig_.camera.gsd_mm;
  const LineDefocus across =
      measure_line_defocus(surface_, z_focal, rig_.camera, rec.line_of_sight_offset_px);
  rec.in_dof_line = across.in_dof_fraction;
  rec.max_defocus_line_mm = across.max_defocus_mm;
  rec.rms_defocus_line_mm = across.rms_defocus_mm;
  rec.rms_distortion_px = across.rms_distortion_px;
  rec.max_distortion_px = across.max_distortion_px;
  const DisplacementSample laser_now = laser_.latest();
  rec.laser_mm = laser_now.valid() ? laser_now.distance_mm : std::nan("");
  rec.laser_true_mm = laser_.centre_distance_mm(x_fov_mm(), z_focal).value_or(std::nan(""));
  rec.z_stage_mm = z_focal - z_focal_start_mm_;
  // A line over ground already scanned (X standing for a Z adjustment, or backing up and running
  // up again over it: behind the furthest line so far, stood ones included) repeats one before
  // it.
  const double x_now_mm = x_fov_mm();
  rec.paused = (!x_.moving() && x_now_mm != capture_start_x_mm_) || x_now_mm < furthest_line_x_mm_;
  furthest_line_x_mm_ = std::max(furthest_line_x_mm_, x_now_mm);
  if (sim_.render_cube) renderer_.render(x_world, z_focal, surface_, camera_rng_, bil_);
  if (lines_sink_) lines_sink_->on_line(rec, bil_);
  ++lines_;
}

}  // namespace lf::sim
