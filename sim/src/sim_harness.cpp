#include "lf/sim/sim_harness.h"

#include <algorithm>
#include <deque>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "lf/sim/random_stream.h"
#include "lf/sim/twin_world.h"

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

/// A CameraCommand::kCaptureWindow under way: the still camera's frames, one per frame period
/// from the command on, summed until the last, then their mean is the CameraWindow input.
class WindowCapture {
 public:
  WindowCapture(const Scene& scene, const RigConfig& rig, const SimParams& sim,
                const std::optional<FocusImageConfig>& image)
      : frame_period_(duration_from_seconds(rig.camera.frame_period_s)) {
    if (image) camera_.emplace(scene, rig.camera, *image, sim.seed);
  }
  void start(Time now, std::int32_t frames) {
    if (!camera_) throw std::logic_error("a focus window was asked of a twin set up without one");
    frames_ = frames;
    taken_ = 0;
    next_frame_ = now + frame_period_;
    sum_.clear();
  }
  /// The window once its last frame is read out at now, else nothing.
  std::optional<CameraWindow> step(Time now, const TwinWorld& world) {
    if (frames_ == 0 || now < next_frame_) return std::nullopt;
    const std::span<const double> frame = camera_->capture(world.x_fov_mm(), world.z_focal_mm());
    sum_.resize(frame.size(), 0.0);
    for (std::size_t i = 0; i < frame.size(); ++i) sum_[i] += frame[i];
    next_frame_ += frame_period_;
    if (++taken_ < frames_) return std::nullopt;
    CameraWindow w{std::move(sum_), frames_, now};
    for (double& v : w.samples) v /= frames_;
    frames_ = 0;
    sum_ = {};
    return w;
  }

 private:
  Duration frame_period_;
  std::optional<FocusCamera> camera_;
  std::int32_t frames_ = 0, taken_ = 0;
  Time next_frame_{};
  std::vector<double> sum_;
};

/// The commands whose latency is over by now reach the stages and the camera; the camera's start
/// starts the Z driver too.
void apply_due_commands(std::deque<PendingCommand>& pending, Time now, TwinWorld& world,
                        ZDriver* z_driver, WindowCapture& window) {
  while (!pending.empty() && pending.front().apply_at <= now) {
    const Command c = pending.front().command;
    pending.pop_front();
    if (const auto* ac = std::get_if<AxisCommand>(&c)) {
      world.stage(ac->axis).command(*ac, now);
    } else if (const auto* cc = std::get_if<CameraCommand>(&c)) {
      if (cc->kind == CameraCommand::Kind::kStart && !world.capturing()) {
        world.start_capture(to_seconds(now));
        if (z_driver) {
          z_driver->start(to_seconds(now), world.stage(AxisId::kX), world.stage(AxisId::kZ),
                          world.z_focal_mm());
        }
      } else if (cc->kind == CameraCommand::Kind::kStop) {
        world.stop_capture();
      } else if (cc->kind == CameraCommand::Kind::kCaptureWindow) {
        window.start(now, cc->frames);
      }
    }
  }
}

/// The Z driver's commands of one step as the requests the controller carries out (and logs);
/// its diagnostics join the run's.
std::vector<ZRequest> z_requests(ZDriver& z_driver, Time now, RunResult& result) {
  Output driven;
  z_driver.step(to_seconds(now), driven);
  std::vector<ZRequest> requests;
  for (const Command& c : driven.commands) {
    const auto* a = std::get_if<AxisCommand>(&c);
    if (!a || a->axis != AxisId::kZ ||
        (a->kind != AxisCommand::Kind::kMoveAbsolute && a->kind != AxisCommand::Kind::kSetSpeed)) {
      throw std::logic_error("a Z driver may only set Z's speed and move it to a position");
    }
    requests.push_back({a->kind == AxisCommand::Kind::kMoveAbsolute ? ZRequest::Kind::kMoveAbsolute
                                                                    : ZRequest::Kind::kSetSpeed,
                        a->value, now});
  }
  for (auto& d : driven.diagnostics) result.diagnostics.push_back(std::move(d));
  return requests;
}

/// One twin and its clock, on which sessions run one after the other: commands in flight when a
/// session ends still reach the stages, and time goes on.
class TwinRun {
 public:
  TwinRun(const Scene& scene, const RigConfig& rig, const SimParams& sim, LineSink* lines,
          ZDriver* z_driver, const std::optional<FocusImageConfig>& focus_window)
      : scene_(scene),
        rig_(rig),
        sim_(sim),
        z_driver_(z_driver),
        world_(scene, rig, sim, lines),
        window_(scene, rig, sim, focus_window),
        timing_rng_(random_stream(sim.seed, RandomStream::kTiming)),
        jitter_(0.0, rig.timing.tick_jitter_s),
        steps_max_(static_cast<std::int64_t>(sim.max_time_s / sim.dt_s)) {}

  /// The session from its start request until it ends or the simulated time runs out.
  RunResult run(Session& session, const ProgressFn& progress) {
    session_ = &session;
    result_ = RunResult{};
    wake_at_.reset();
    poll_devices();
    dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, now_});
    int progress_counter = 0;
    while (!ended() && step_ < steps_max_) {
      advance();
      if (ended()) break;
      if (progress && ++progress_counter >= 2000) {
        progress_counter = 0;
        const double done_mm = world_.capturing() ? world_.scanned_mm() : 0.0;
        progress(result_.final_state,
                 std::clamp(done_mm / std::max(scene_.scan_length_mm, 1e-9), 0.0, 1.0));
      }
    }
    result_.sim_time_s = to_seconds(now_);
    result_.lines = world_.lines();
    result_.max_z_speed_mm_s = world_.max_z_speed_mm_s();
    result_.z_focal_final_mm = world_.z_focal_mm();
    if (!ended()) result_.end_reason = "simulation time limit reached before the scan ended";
    return std::move(result_);
  }

 private:
  bool ended() const {
    return result_.final_state == ControllerState::kDone ||
           result_.final_state == ControllerState::kFault;
  }

  /// One step: due commands applied, the oracle's requests, the plant, a finished focus window,
  /// the tick the controller asked for.
  void advance() {
    now_ = time_from_seconds(static_cast<double>(++step_) * sim_.dt_s);
    apply_due_commands(pending_, now_, world_, z_driver_, window_);
    if (world_.capturing() && z_driver_) {
      for (const ZRequest& r : z_requests(*z_driver_, now_, result_)) dispatch(r);
    }
    world_.step();
    if (auto w = window_.step(now_, world_)) {
      result_.window_z_focal_mm.push_back(world_.z_focal_mm());
      dispatch(std::move(*w));
    }
    if (wake_at_ && *wake_at_ <= now_) {
      wake_at_.reset();
      poll_devices();
      dispatch(TimerTick{now_});
    }
  }

  void dispatch(const Input& in) {
    const Output out = session_->dispatch(in);
    for (const auto& c : out.commands) {
      pending_.push_back({now_ + duration_from_seconds(rig_.timing.command_latency_s), c});
    }
    for (const auto& d : out.diagnostics) result_.diagnostics.push_back(d);
    // An output without a wake-up leaves the one asked for before (the tick that fires it clears
    // it), as in the real-time harness.
    if (out.wake_at) wake_at_ = *out.wake_at + duration_from_seconds(jitter_(timing_rng_));
    result_.final_state = out.state;
    if (out.prerun) result_.prerun = out.prerun;
    if (out.end) result_.end_reason = out.end->reason;
  }

  void poll_devices() {
    VectorInbox inbox;
    world_.stage(AxisId::kX).report(now_, inbox);
    world_.stage(AxisId::kZ).report(now_, inbox);
    DisplacementSample s = world_.laser_latest();
    // The poll returns the newest reading that has reached the application.
    if (s.t_arrival > now_) s.t_arrival = now_;
    inbox.push(s);
    for (const auto& in : inbox.items) dispatch(in);
  }

  const Scene& scene_;
  const RigConfig& rig_;
  const SimParams& sim_;
  ZDriver* z_driver_;
  TwinWorld world_;
  WindowCapture window_;
  std::mt19937_64 timing_rng_;
  std::uniform_real_distribution<double> jitter_;
  std::int64_t steps_max_;
  std::deque<PendingCommand> pending_;
  std::int64_t step_ = 0;
  Time now_{};
  Session* session_ = nullptr;
  RunResult result_;
  std::optional<Time> wake_at_;
};

}  // namespace

SimHarness::SimHarness(const Scene& scene, const RigConfig& rig, const SimParams& sim)
    : scene_(scene), rig_(rig), sim_(sim) {}

RunResult SimHarness::run(Session& session, LineSink* lines, const ProgressFn& progress) {
  Session* const sessions[] = {&session};
  return run_in_turn(sessions, lines, progress).back();
}

std::vector<RunResult> SimHarness::run_in_turn(std::span<Session* const> sessions, LineSink* lines,
                                               const ProgressFn& progress) {
  TwinRun twin(scene_, rig_, sim_, lines, z_driver_, focus_window_);
  std::vector<RunResult> results;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    // Progress is the last session's: the scan after what prepares it.
    results.push_back(twin.run(*sessions[i], i + 1 == sessions.size() ? progress : ProgressFn{}));
    if (results.back().final_state != ControllerState::kDone) break;
  }
  return results;
}

}  // namespace lf::sim
