#include "lf/sim/sim_harness.h"

#include <cmath>
#include <deque>
#include <random>
#include <vector>

#include "lf/sim/laser_model.h"
#include "lf/sim/line_defocus.h"
#include "lf/sim/line_renderer.h"
#include "lf/sim/stage_model.h"
#include "lf/sim/vibration_model.h"

namespace lf::sim {
namespace {

/// Collects what devices push until the harness dispatches it.
class VectorInbox final : public Inbox {
 public:
  void push(const Input& input) override { items.push_back(input); }
  std::vector<Input> items;
};

struct PendingCommand {
  Time apply_at;
  Command command;
};

// Independent random streams per model, so that rendering a cube or not does not change the
// laser noise a run sees.
std::mt19937_64 stream(std::uint64_t seed, std::uint64_t id) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(id)};
  return std::mt19937_64(seq);
}

}  // namespace

SimHarness::SimHarness(const Scene& scene, const RigConfig& rig, const SimParams& sim)
    : scene_(scene), rig_(rig), sim_(sim) {}

RunResult SimHarness::run(Session& session, LineSink* lines, const ProgressFn& progress) {
  StageModel x_stage(AxisId::kX, rig_.x);
  StageModel z_stage(AxisId::kZ, rig_.z);
  LaserModel laser(scene_, rig_.laser);
  VibrationModel vibration(rig_.vibration);
  LineRenderer renderer(scene_, rig_.camera);
  std::mt19937_64 laser_rng = stream(sim_.seed, 1);
  std::mt19937_64 camera_rng = stream(sim_.seed, 2);
  std::mt19937_64 timing_rng = stream(sim_.seed, 3);
  std::uniform_real_distribution<double> jitter(0.0, rig_.timing.tick_jitter_s);

  const double z_focal_start_mm =
      scene_.height_mm(scene_.scan_start_x_mm, scene_.track_y_mm) + rig_.focus_offset_mm;
  // Stage counts to world: the scan runs towards lower X counts; higher Z counts move the camera
  // down (the thesis's conventions).
  auto x_fov_mm = [&] {
    return scene_.scan_start_x_mm - x_stage.travel_mm();
  };
  auto z_focal_mm = [&] { return z_focal_start_mm - z_stage.travel_mm(); };

  const auto pixels = static_cast<std::size_t>(rig_.camera.pixels);
  const auto bands = static_cast<std::size_t>(rig_.camera.bands);
  std::vector<float> surface(pixels);
  std::vector<std::uint16_t> bil(sim_.render_cube ? pixels * bands : 0);
  const int track = renderer.track_pixel();

  RunResult result;
  std::deque<PendingCommand> pending;
  std::optional<Time> wake_at;
  bool capturing = false;
  std::int64_t next_frame = 0;
  double capture_start_s = 0.0;
  double scan_start_x_mm = 0.0;

  auto handle_output = [&](const Output& out, Time now) {
    for (const auto& c : out.commands) {
      pending.push_back({now + duration_from_seconds(rig_.timing.command_latency_s), c});
    }
    for (const auto& d : out.diagnostics) result.diagnostics.push_back(d);
    if (out.wake_at) {
      wake_at = *out.wake_at + duration_from_seconds(jitter(timing_rng));
    } else {
      wake_at.reset();
    }
    result.final_state = out.state;
    for (const auto& d : out.diagnostics) {
      if (d.name == "done" || d.name == "fault") result.end_reason = d.text;
    }
  };
  auto dispatch = [&](const Input& in, Time now) { handle_output(session.dispatch(in), now); };
  auto poll_devices = [&](Time now) {
    VectorInbox inbox;
    x_stage.report(now, inbox);
    z_stage.report(now, inbox);
    DisplacementSample s = laser.latest();
    // The poll returns the newest reading that has reached the application.
    if (s.t_arrival > now) s.t_arrival = now;
    inbox.push(s);
    for (const auto& in : inbox.items) dispatch(in, now);
  };

  Time now{};
  laser.advance_to(now, x_fov_mm(), z_focal_mm(), laser_rng);
  poll_devices(now);
  dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, now}, now);

  const auto steps_max = static_cast<std::int64_t>(sim_.max_time_s / sim_.dt_s);
  const double dof_mm = rig_.camera.dof_mm;
  int progress_counter = 0;
  for (std::int64_t step = 1; step <= steps_max; ++step) {
    now = time_from_seconds(static_cast<double>(step) * sim_.dt_s);
    while (!pending.empty() && pending.front().apply_at <= now) {
      const Command c = pending.front().command;
      pending.pop_front();
      if (const auto* ac = std::get_if<AxisCommand>(&c)) {
        (ac->axis == AxisId::kX ? x_stage : z_stage).command(*ac, now);
      } else if (const auto* cc = std::get_if<CameraCommand>(&c)) {
        if (cc->kind == CameraCommand::Kind::kStart && !capturing) {
          capturing = true;
          capture_start_s = to_seconds(now);
          scan_start_x_mm = x_fov_mm();
          next_frame = 0;
          if (z_driver_) z_driver_->start(to_seconds(now), x_stage, z_stage, z_focal_mm());
        } else if (cc->kind == CameraCommand::Kind::kStop) {
          capturing = false;
        }
      }
    }
    if (capturing && z_driver_) {
      Output driven;
      z_driver_->step(to_seconds(now), driven);
      for (const auto& c : driven.commands) {
        pending.push_back({now + duration_from_seconds(rig_.timing.command_latency_s), c});
      }
      for (auto& d : driven.diagnostics) result.diagnostics.push_back(std::move(d));
    }
    x_stage.advance(sim_.dt_s);
    z_stage.advance(sim_.dt_s);
    laser.advance_to(now, x_fov_mm(), z_focal_mm(), laser_rng);
    vibration.advance(sim_.dt_s, z_stage.acceleration_mm_s2(), z_stage.velocity_mm_s(),
                      z_stage.moving() && z_stage.full_step_mode());

    if (capturing) {
      result.max_z_speed_mm_s = std::max(result.max_z_speed_mm_s, std::abs(z_stage.velocity_mm_s()));
      const double t_s = to_seconds(now);
      while (capture_start_s + static_cast<double>(next_frame) * rig_.camera.frame_period_s <= t_s) {
        // The camera looks where its line of sight points: shifted along the scan by vibration.
        const double x_world = x_fov_mm() + vibration.offset_mm();
        const double z_focal = z_focal_mm();
        // The camera sits focus_distance above its focal plane: an object nearer than that is
        // seen with a smaller footprint; the X motion during the exposure smears the line.
        const double track_height = scene_.height_mm(x_world, scene_.track_y_mm);
        renderer.set_line_geometry(
            (rig_.camera.focus_distance_mm + z_focal - track_height) / rig_.camera.focus_distance_mm,
            std::abs(x_stage.velocity_mm_s()) * rig_.camera.frame_period_s);
        renderer.surface_heights(x_world, surface);
        LineRecord rec;
        rec.line = next_frame++;
        rec.t_s = t_s;
        rec.x_mm = x_fov_mm() - scene_.scan_start_x_mm;
        rec.z_focal_mm = z_focal;
        rec.surface_mm = surface[static_cast<std::size_t>(track)];
        rec.defocus_mm = std::abs(rec.surface_mm - z_focal);
        rec.in_dof = rec.defocus_mm <= dof_mm;
        rec.line_of_sight_offset_px = vibration.offset_mm() / rig_.camera.gsd_mm;
        const LineDefocus across = measure_line_defocus(surface, z_focal, rig_.camera,
                                                        rec.line_of_sight_offset_px);
        rec.in_dof_line = across.in_dof_fraction;
        rec.max_defocus_line_mm = across.max_defocus_mm;
        rec.rms_defocus_line_mm = across.rms_defocus_mm;
        rec.rms_distortion_px = across.rms_distortion_px;
        rec.max_distortion_px = across.max_distortion_px;
        const DisplacementSample laser_now = laser.latest();
        rec.laser_mm = laser_now.valid() ? laser_now.distance_mm : std::nan("");
        rec.laser_true_mm = laser.centre_distance_mm(x_fov_mm(), z_focal).value_or(std::nan(""));
        rec.z_stage_mm = z_focal - z_focal_start_mm;
        rec.paused = !x_stage.moving() && x_fov_mm() != scan_start_x_mm;
        if (sim_.render_cube) renderer.render(x_world, z_focal, surface, camera_rng, bil);
        if (lines) lines->on_line(rec, bil);
        ++result.lines;
      }
    }

    if (wake_at && *wake_at <= now) {
      poll_devices(now);
      dispatch(TimerTick{now}, now);
    }
    if (result.final_state == ControllerState::kDone || result.final_state == ControllerState::kFault) {
      result.sim_time_s = to_seconds(now);
      break;
    }
    if (progress && ++progress_counter >= 2000) {
      progress_counter = 0;
      const double done_mm = capturing ? x_fov_mm() - (scan_start_x_mm) : 0.0;
      progress(result.final_state, std::clamp(done_mm / std::max(scene_.scan_length_mm, 1e-9), 0.0, 1.0));
    }
  }
  if (result.final_state != ControllerState::kDone && result.final_state != ControllerState::kFault) {
    result.sim_time_s = to_seconds(now);
    result.end_reason = "simulation time limit reached before the scan ended";
  }
  return result;
}

}  // namespace lf::sim
