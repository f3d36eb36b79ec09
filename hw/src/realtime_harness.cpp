#include "lf/hw/realtime_harness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

namespace lf::hw {
namespace {

// The loop wakes at least this often to look at the interrupt flag and the alarm.
constexpr auto kLoopPeriod = std::chrono::milliseconds(25);

bool finished(ControllerState s) {
  return s == ControllerState::kDone || s == ControllerState::kFault;
}

/// One run of the real-time loop: the device threads, the controller's inputs and outputs, and
/// what is known of the run so far.
class RealtimeRun {
 public:
  RealtimeRun(RealtimeDevices& devices, const RealtimeParams& params, const RealtimeClock& clock,
              Session& session)
      : devices_(devices), params_(params), clock_(clock), session_(session) {
    alarm_.on_fault([this] { inbox_.notify(); });
    for (const auto& link : devices_.stages) {
      stages_.push_back(std::make_unique<StageWorker>(link, inbox_, alarm_, clock_,
                                                      params_.stage_poll_period));
    }
    if (devices_.laser) {
      laser_.emplace(*devices_.laser, devices_.laser_name, inbox_, alarm_, clock_, params_.laser);
    }
    if (devices_.camera) devices_.camera->connect(inbox_);
  }

  RealtimeResult run(const std::atomic<bool>* interrupt) {
    t_start_ = clock_.now();
    try {
      loop(interrupt);
    } catch (...) {
      // A controller or device that throws mid-run (a broken invariant, the Session refusing a Z
      // target outside the travel) must not leave a move running: every axis stops, the camera
      // too, and the threads end before the error goes on to the caller.
      for (auto& w : stages_) w->emergency_stop();
      stop_camera();
      finish_threads();
      throw;
    }
    if (result_.end != RealtimeResult::End::kDone &&
        result_.end != RealtimeResult::End::kControllerFault) {
      // Stop every axis first, then let the controller close its log with its own stop.
      for (auto& w : stages_) w->emergency_stop();
      const std::string reason = result_.end_reason;
      if (started_ && !finished(result_.final_state)) {
        dispatch(OperatorRequest{OperatorRequest::Kind::kStop, clock_.now()});
      }
      result_.end_reason = reason;
      stop_camera();
    }
    // Drains every queue (the controller's final stops included) before the threads end.
    finish_threads();
    warn_slow_handles();
    result_.warnings = alarm_.warnings();
    result_.duration_s = to_seconds(clock_.now() - t_start_);
    return result_;
  }

 private:
  /// Until the run ends: its end and why in result_.
  void loop(const std::atomic<bool>* interrupt) {
    const Time start_deadline = t_start_ + params_.startup_timeout;
    bool seen_x = false, seen_z = false;
    for (;;) {
      if (interrupt && interrupt->load()) {
        result_.end = RealtimeResult::End::kInterrupted;
        result_.end_reason = "interrupted by the operator";
        return;
      }
      if (const auto fault = alarm_.fault()) {
        result_.end = RealtimeResult::End::kDeviceFault;
        result_.end_reason = *fault;
        return;
      }
      Time now = clock_.now();
      if (now - t_start_ > params_.max_duration) {
        result_.end = RealtimeResult::End::kTimeLimit;
        result_.end_reason = "the run took longer than its time limit";
        return;
      }
      if (!started_ && ((seen_x && seen_z) || now >= start_deadline)) {
        started_ = true;
        dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, now});
      }
      auto deadline = clock_.to_wall(now) + kLoopPeriod;
      if (wake_at_) deadline = std::min(deadline, clock_.to_wall(*wake_at_));
      if (auto in = inbox_.pop_until(deadline)) {
        if (const auto* s = std::get_if<AxisState>(&*in)) {
          (s->axis == AxisId::kX ? seen_x : seen_z) = true;
        }
        dispatch(*in);
      }
      now = clock_.now();
      if (wake_at_ && now >= *wake_at_) {
        wake_at_.reset();
        dispatch(TimerTick{now});
      }
      if (started_ && finished(result_.final_state)) {
        result_.end = result_.final_state == ControllerState::kDone
                          ? RealtimeResult::End::kDone
                          : RealtimeResult::End::kControllerFault;
        return;
      }
    }
  }

  void dispatch(const Input& in) { route(timed_dispatch(in), time_of(in)); }

  // How long the controller takes with each input, on the wall clock: the one place the real-time
  // loop can see that the controller falls behind its inputs.
  Output timed_dispatch(const Input& in) {
    const auto t0 = std::chrono::steady_clock::now();
    Output out = session_.dispatch(in);
    const auto took = std::chrono::steady_clock::now() - t0;
    const double took_ms = std::chrono::duration<double, std::milli>(took).count();
    result_.worst_handle_ms = std::max(result_.worst_handle_ms, took_ms);
    if (took > params_.handle_budget && result_.slow_handles++ == 0) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "the controller took %.2f ms with one input, longer than the laser's %.2f ms "
                    "between readings: inputs wait meanwhile (the end of the run counts them all)",
                    took_ms, budget_ms());
      alarm_.warn(clock_.now(), text);
    }
    return out;
  }

  void route(const Output& out, Time now) {
    for (const auto& c : out.commands) {
      if (const auto* ac = std::get_if<AxisCommand>(&c)) {
        for (auto& w : stages_) {
          if (w->axis() == ac->axis) w->enqueue(*ac);
        }
      } else if (const auto* cc = std::get_if<CameraCommand>(&c)) {
        if (cc->kind == CameraCommand::Kind::kCaptureWindow) {
          if (!devices_.camera || !devices_.camera->captures_focus_windows()) {
            throw std::logic_error("this rig's camera cannot capture a focus window");
          }
        } else {
          capturing_ = cc->kind == CameraCommand::Kind::kStart;
        }
        if (devices_.camera) devices_.camera->command(*cc, now);
      }
    }
    for (const auto& d : out.diagnostics) result_.diagnostics.push_back(d);
    if (out.prerun) result_.prerun = out.prerun;
    if (out.end) result_.end_reason = out.end->reason;
    // A sample's output carries no wake-up: the one asked for by the last tick still stands
    // (samples arrive between ticks here, unlike in sim where they come just before one).
    if (out.wake_at) wake_at_ = out.wake_at;
    result_.final_state = out.state;
  }

  void stop_camera() {
    if (capturing_ && devices_.camera) {
      devices_.camera->command(CameraCommand{CameraCommand::Kind::kStop}, clock_.now());
    }
  }

  void finish_threads() {
    for (auto& w : stages_) w->finish();
    if (laser_) laser_->finish();
  }

  void warn_slow_handles() {
    if (result_.slow_handles <= 1) return;
    char text[200];
    std::snprintf(text, sizeof text,
                  "%lld controller inputs took longer than the laser's %.2f ms between readings, "
                  "the longest %.2f ms",
                  static_cast<long long>(result_.slow_handles), budget_ms(),
                  result_.worst_handle_ms);
    alarm_.warn(clock_.now(), text);
  }

  double budget_ms() const {
    return std::chrono::duration<double, std::milli>(params_.handle_budget).count();
  }

  RealtimeDevices& devices_;
  const RealtimeParams& params_;
  const RealtimeClock& clock_;
  Session& session_;
  RealtimeInbox inbox_;
  RunAlarm alarm_;
  std::vector<std::unique_ptr<StageWorker>> stages_;
  std::optional<LaserWorker> laser_;
  RealtimeResult result_;
  std::optional<Time> wake_at_;
  bool capturing_ = false;
  bool started_ = false;
  Time t_start_{};
};

}  // namespace

RealtimeHarness::RealtimeHarness(RealtimeDevices devices, const RealtimeParams& params,
                                 RealtimeClock clock)
    : devices_(std::move(devices)), params_(params), clock_(clock) {}

RealtimeResult RealtimeHarness::run(Session& session, const std::atomic<bool>* interrupt) {
  RealtimeRun run(devices_, params_, clock_, session);
  return run.run(interrupt);
}

}  // namespace lf::hw
