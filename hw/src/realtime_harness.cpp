#include "lf/hw/realtime_harness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

namespace lf::hw {
namespace {

// The loop wakes at least this often to look at the interrupt flag and the alarm.
constexpr auto kLoopPeriod = std::chrono::milliseconds(25);

bool finished(ControllerState s) {
  return s == ControllerState::kDone || s == ControllerState::kFault;
}

}  // namespace

RealtimeHarness::RealtimeHarness(RealtimeDevices devices, const RealtimeParams& params,
                                 RealtimeClock clock)
    : devices_(std::move(devices)), params_(params), clock_(clock) {}

RealtimeResult RealtimeHarness::run(Session& session, const std::atomic<bool>* interrupt) {
  RealtimeInbox inbox;
  RunAlarm alarm;
  alarm.on_fault([&inbox] { inbox.notify(); });
  std::vector<std::unique_ptr<StageWorker>> stages;
  for (const auto& link : devices_.stages) {
    stages.push_back(
        std::make_unique<StageWorker>(link, inbox, alarm, clock_, params_.stage_poll_period));
  }
  std::optional<LaserWorker> laser;
  if (devices_.laser) {
    laser.emplace(*devices_.laser, devices_.laser_name, inbox, alarm, clock_, params_.laser);
  }

  RealtimeResult result;
  std::optional<Time> wake_at;
  bool capturing = false;
  auto route = [&](const Output& out, Time now) {
    for (const auto& c : out.commands) {
      if (const auto* ac = std::get_if<AxisCommand>(&c)) {
        for (auto& w : stages) {
          if (w->axis() == ac->axis) w->enqueue(*ac);
        }
      } else if (const auto* cc = std::get_if<CameraCommand>(&c)) {
        capturing = cc->kind == CameraCommand::Kind::kStart;
        if (devices_.camera) devices_.camera->command(*cc, now);
      }
    }
    for (const auto& d : out.diagnostics) result.diagnostics.push_back(d);
    if (out.prerun) result.prerun = out.prerun;
    if (out.end) result.end_reason = out.end->reason;
    // A sample's output carries no wake-up: the one asked for by the last tick still stands
    // (samples arrive between ticks here, unlike in sim where they come just before one).
    if (out.wake_at) wake_at = out.wake_at;
    result.final_state = out.state;
  };
  // How long the controller takes with each input, on the wall clock: the one place the real-time
  // loop can see that the controller falls behind its inputs.
  auto timed_dispatch = [&](const Input& in) {
    const auto t0 = std::chrono::steady_clock::now();
    Output out = session.dispatch(in);
    const auto took = std::chrono::steady_clock::now() - t0;
    const double took_ms = std::chrono::duration<double, std::milli>(took).count();
    result.worst_handle_ms = std::max(result.worst_handle_ms, took_ms);
    if (took > params_.handle_budget && result.slow_handles++ == 0) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "the controller took %.2f ms with one input, longer than the laser's %.2f ms "
                    "between readings: inputs wait meanwhile (the end of the run counts them all)",
                    took_ms,
                    std::chrono::duration<double, std::milli>(params_.handle_budget).count());
      alarm.warn(clock_.now(), text);
    }
    return out;
  };
  auto dispatch = [&](const Input& in) { route(timed_dispatch(in), time_of(in)); };

  const Time t_start = clock_.now();
  const Time start_deadline = t_start + params_.startup_timeout;
  bool started = false, seen_x = false, seen_z = false;
  try {
    for (;;) {
      if (interrupt && interrupt->load()) {
        result.end = RealtimeResult::End::kInterrupted;
        result.end_reason = "interrupted by the operator";
        break;
      }
      if (const auto fault = alarm.fault()) {
        result.end = RealtimeResult::End::kDeviceFault;
        result.end_reason = *fault;
        break;
      }
      Time now = clock_.now();
      if (now - t_start > params_.max_duration) {
        result.end = RealtimeResult::End::kTimeLimit;
        result.end_reason = "the run took longer than its time limit";
        break;
      }
      if (!started && ((seen_x && seen_z) || now >= start_deadline)) {
        started = true;
        dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, now});
      }
      auto deadline = clock_.to_wall(now) + kLoopPeriod;
      if (wake_at) deadline = std::min(deadline, clock_.to_wall(*wake_at));
      if (auto in = inbox.pop_until(deadline)) {
        if (const auto* s = std::get_if<AxisState>(&*in)) {
          (s->axis == AxisId::kX ? seen_x : seen_z) = true;
        }
        dispatch(*in);
      }
      now = clock_.now();
      if (wake_at && now >= *wake_at) {
        wake_at.reset();
        dispatch(TimerTick{now});
      }
      if (started && finished(result.final_state)) {
        result.end = result.final_state == ControllerState::kDone
                         ? RealtimeResult::End::kDone
                         : RealtimeResult::End::kControllerFault;
        break;
      }
    }
  } catch (...) {
    // A controller or device that throws mid-run (a broken invariant, the Session refusing a Z
    // target outside the travel) must not leave a move running: every axis stops, the camera
    // too, and the threads end before the error goes on to the caller.
    for (auto& w : stages) w->emergency_stop();
    if (capturing && devices_.camera) {
      devices_.camera->command(CameraCommand{CameraCommand::Kind::kStop}, clock_.now());
    }
    for (auto& w : stages) w->finish();
    if (laser) laser->finish();
    throw;
  }

  if (result.end != RealtimeResult::End::kDone &&
      result.end != RealtimeResult::End::kControllerFault) {
    // Stop every axis first, then let the controller close its log with its own stop.
    for (auto& w : stages) w->emergency_stop();
    const std::string reason = result.end_reason;
    if (started && !finished(result.final_state)) {
      dispatch(OperatorRequest{OperatorRequest::Kind::kStop, clock_.now()});
    }
    result.end_reason = reason;
    if (capturing && devices_.camera) {
      devices_.camera->command(CameraCommand{CameraCommand::Kind::kStop}, clock_.now());
    }
  }
  // Drains every queue (the controller's final stops included) before the threads end.
  for (auto& w : stages) w->finish();
  if (laser) laser->finish();
  if (result.slow_handles > 1) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%lld controller inputs took longer than the laser's %.2f ms between readings, "
                  "the longest %.2f ms",
                  static_cast<long long>(result.slow_handles),
                  std::chrono::duration<double, std::milli>(params_.handle_budget).count(),
                  result.worst_handle_ms);
    alarm.warn(clock_.now(), text);
  }
  result.warnings = alarm.warnings();
  result.duration_s = to_seconds(clock_.now() - t_start);
  return result;
}

}  // namespace lf::hw
