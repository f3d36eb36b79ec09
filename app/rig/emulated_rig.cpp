#include "emulated_rig.h"

#include <cmath>

#include "lf/core/input_error.h"
#include "lf/hw/realtime_harness.h"
#include "lf/hw/ximc_request_log.h"
#include "lf/io/ild1302.h"

namespace lf::app {
namespace {

// The world follows the wall clock in steps this long; the twin itself integrates at sim.dt_s.
constexpr auto kWorldPeriod = std::chrono::milliseconds(1);
// The ILD1302 outputs every raw sample (750 Hz, docs/rig.md), averaged by the sensor.
constexpr auto kLaserPeriod = std::chrono::nanoseconds(1'000'000'000 / 750);

/// 12-bit raw value the sensor sends for the twin's output: a reading outside 40..4055 is how
/// the ILD1401-mode output says "no measurement" (thesis 7.8.3), so every invalid status
/// becomes 0.
std::uint16_t raw_for(const DisplacementSample& s) {
  if (!s.valid()) return 0;
  const int raw = ild1302::raw_from_distance(s.distance_mm);
  return static_cast<std::uint16_t>(std::clamp(raw, 0, 4095));
}

}  // namespace

EmulatedFault parse_emulated_fault(const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  EmulatedFault f;
  if (kind == "laser-unplug") f.kind = EmulatedFault::Kind::kLaserUnplug;
  else if (kind == "laser-garbage") f.kind = EmulatedFault::Kind::kLaserGarbage;
  else if (kind == "z-silent") f.kind = EmulatedFault::Kind::kZSilent;
  else if (kind == "z-limit") f.kind = EmulatedFault::Kind::kZLimit;
  else if (kind == "x-silent") f.kind = EmulatedFault::Kind::kXSilent;
  else {
    throw InputError("--fault " + text +
                     ": kind must be laser-unplug, laser-garbage, z-silent, z-limit or x-silent");
  }
  if (colon != std::string::npos) {
    // A fault after the real-time harness's limit on a run (30 min) would never be injected.
    const double max_s = to_seconds(hw::RealtimeParams{}.max_duration);
    try {
      std::size_t used = 0;
      f.after_s = std::stod(text.substr(colon + 1), &used);
      if (used != text.size() - colon - 1) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      f.after_s = std::nan("");
    }
    if (!(f.after_s >= 0 && f.after_s <= max_s)) {
      throw InputError("--fault " + text + ": the time after ':' must be seconds from 0 to " +
                       std::to_string(static_cast<int>(max_s)) +
                       " (the longest a rig run may take)");
    }
  }
  return f;
}

/// One of the twin's stages as an XIMC emulator sees it.
class EmulatedRig::WorldStage final : public hw::StageWorld {
 public:
  WorldStage(EmulatedRig& rig, AxisId axis, double counts_per_mm)
      : rig_(rig), axis_(axis), counts_per_mm_(counts_per_mm) {}
  void command(const AxisCommand& command) override {
    AxisCommand c = command;
    c.axis = axis_;
    std::lock_guard lock(rig_.mutex_);
    rig_.world_.stage(axis_).command(c, time_from_seconds(rig_.world_.time_s()));
  }
  hw::StageReading read() override {
    std::lock_guard lock(rig_.mutex_);
    const sim::StageModel& s = rig_.world_.stage(axis_);
    hw::StageReading r;
    r.position_counts = std::llround(s.position_counts());
    r.moving = s.moving();
    r.limit_low = s.at_limit_low();
    r.limit_high = s.at_limit_high();
    r.speed_counts_per_s = std::llround(std::abs(s.velocity_mm_s()) * counts_per_mm_);
    return r;
  }

 private:
  EmulatedRig& rig_;
  AxisId axis_;
  double counts_per_mm_;
};

void EmulatedRig::WorldCamera::command(const CameraCommand& command, Time /*now*/) {
  std::lock_guard lock(rig_.mutex_);
  if (command.kind == CameraCommand::Kind::kStart) {
    rig_.world_.start_capture(rig_.world_.time_s());
  } else if (command.kind == CameraCommand::Kind::kStop) {
    rig_.world_.stop_capture();
  } else if (rig_.focus_camera_) {
    rig_.window_ = WindowCapture{
        command.frames, 0, rig_.world_.time_s() + rig_.camera_params_.frame_period_s, {}};
  }
}

void EmulatedRig::set_focus_window(const sim::FocusImageConfig& image) {
  std::lock_guard lock(mutex_);
  focus_camera_.emplace(scene_, camera_params_, image, seed_);
}

double EmulatedRig::z_focal_mm() const {
  std::lock_guard lock(mutex_);
  return world_.z_focal_mm();
}

double EmulatedRig::focus_window_surface_mm() const {
  std::lock_guard lock(mutex_);
  return focus_camera_ ? focus_camera_->window_centre_height_mm(world_.x_fov_mm()) : 0.0;
}

std::optional<CameraWindow> EmulatedRig::capture_window_frames() {
  WindowCapture& w = window_;
  while (w.frames > 0 && world_.time_s() >= w.next_frame_s) {
    const std::span<const double> frame =
        focus_camera_->capture(world_.x_fov_mm(), world_.z_focal_mm());
    w.sum.resize(frame.size(), 0.0);
    for (std::size_t i = 0; i < frame.size(); ++i) w.sum[i] += frame[i];
    w.next_frame_s += camera_params_.frame_period_s;
    if (++w.taken < w.frames) continue;
    CameraWindow done{std::move(w.sum), w.frames, clock_.now()};
    for (double& v : done.samples) v /= w.frames;
    w = WindowCapture{};
    return done;
  }
  return std::nullopt;
}

EmulatedRig::EmulatedRig(const sim::Scene& scene, const sim::RigConfig& rig,
                         const sim::SimParams& sim, sim::LineSink* lines, hw::RealtimeClock clock,
                         EmulatedFault fault)
    : clock_(clock),
      fault_(fault),
      world_(scene, rig, sim, lines),
      scene_(scene),
      camera_params_(rig.camera),
      seed_(sim.seed) {
  x_world_ = std::make_unique<WorldStage>(*this, AxisId::kX, rig.x.counts_per_mm);
  z_world_ = std::make_unique<WorldStage>(*this, AxisId::kZ, rig.z.counts_per_mm);
  // Serials as the thesis's USMC enumeration found them: 1750 horizontal, 4027 vertical (7.8.4).
  x_emu_ = std::make_unique<hw::XimcEmulator>(x_pty_.open_master(), *x_world_, 1750);
  z_emu_ = std::make_unique<hw::XimcEmulator>(z_pty_.open_master(), *z_world_, 4027);
  laser_ = std::make_unique<hw::Ild1302Emulator>(laser_pty_, raw_for(world_.laser_latest()),
                                                 kLaserPeriod);
  thread_ = std::thread([this] { run(); });
}

EmulatedRig::~EmulatedRig() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

RigPorts EmulatedRig::ports() const {
  return {laser_pty_.slave_path(), x_pty_.slave_path(), z_pty_.slave_path()};
}

std::int64_t EmulatedRig::lines() const {
  std::lock_guard lock(mutex_);
  return world_.lines();
}
double EmulatedRig::max_z_speed_mm_s() const {
  std::lock_guard lock(mutex_);
  return world_.max_z_speed_mm_s();
}

void EmulatedRig::inject_fault() {
  switch (fault_.kind) {
    case EmulatedFault::Kind::kNone:
      break;
    case EmulatedFault::Kind::kLaserUnplug:
      laser_->unplug();
      laser_pty_.close_master();
      break;
    case EmulatedFault::Kind::kLaserGarbage:
      laser_->set_garbage(true);
      break;
    case EmulatedFault::Kind::kZSilent:
      z_emu_->set_replying(false);
      break;
    case EmulatedFault::Kind::kZLimit:
      z_emu_->set_limit_switch(false, true);
      break;
    case EmulatedFault::Kind::kXSilent:
      x_emu_->set_replying(false);
      break;
  }
}

void EmulatedRig::run() {
  auto next = std::chrono::steady_clock::now();
  while (!stop_) {
    next += kWorldPeriod;
    std::this_thread::sleep_until(next);
    const double t_s = to_seconds(clock_.now());
    DisplacementSample laser;
    bool fault_due = false;
    std::optional<CameraWindow> window;
    {
      std::lock_guard lock(mutex_);
      world_.advance_to(t_s);
      laser = world_.laser_latest();
      window = capture_window_frames();
      fault_due = !fault_done_ && fault_.kind != EmulatedFault::Kind::kNone &&
                  world_.capturing() &&
                  world_.time_s() - world_.capture_start_s() >= fault_.after_s;
    }
    laser_->set_raw(raw_for(laser));  // harmless once unplugged: nothing is sent any more
    if (window && inbox_) inbox_->push(*window);
    if (fault_due) {
      fault_done_ = true;
      inject_fault();
    }
  }
}

EmulatorReport EmulatedRig::finish(std::int64_t z_safe_min_counts,
                                   std::int64_t z_safe_max_counts) {
  // Let decelerating stages come to rest so the report says whether they stopped.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline &&
         (x_world_->read().moving || z_world_->read().moving)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  EmulatorReport r;
  for (const auto& req : hw::split_ximc_requests(z_emu_->received())) {
    if (req.name == "move") {
      ++r.z_moves;
      if (*req.position < z_safe_min_counts || *req.position > z_safe_max_counts) {
        ++r.z_moves_outside_safe_range;
      }
    }
    if (req.name == "stop" || req.name == "sstp") ++r.z_stops;
  }
  for (const auto& req : hw::split_ximc_requests(x_emu_->received())) {
    if (req.name == "stop" || req.name == "sstp") ++r.x_stops;
  }
  r.z_moving_at_end = z_world_->read().moving;
  r.x_moving_at_end = x_world_->read().moving;
  if (fault_done_) r.fault_injected = "yes";
  return r;
}

}  // namespace lf::app
