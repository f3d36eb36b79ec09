#include "lf/sim/sim_harness.h"

#include <algorithm>
#include <deque>
#include <random>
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

/// The commands whose latency is over by now reach the stages and the camera; the camera's start
/// starts the Z driver too.
void apply_due_commands(std::deque<PendingCommand>& pending, Time now, TwinWorld& world,
                        ZDriver* z_driver) {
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

}  // namespace

SimHarness::SimHarness(const Scene& scene, const RigConfig& rig, const SimParams& sim)
    : scene_(scene), rig_(rig), sim_(sim) {}

RunResult SimHarness::run(Session& session, LineSink* lines, const ProgressFn& progress) {
  TwinWorld world(scene_, rig_, sim_, lines);
  std::mt19937_64 timing_rng = random_stream(sim_.seed, RandomStream::kTiming);
  std::uniform_real_distribution<double> jitter(0.0, rig_.timing.tick_jitter_s);

  RunResult result;
  std::deque<PendingCommand> pending;
  std::optional<Time> wake_at;

  auto handle_output = [&](const Output& out, Time now) {
    for (const auto& c : out.commands) {
      pending.push_back({now + duration_from_seconds(rig_.timing.command_latency_s), c});
    }
    for (const auto& d : out.diagnostics) result.diagnostics.push_back(d);
    // An output without a wake-up leaves the one asked for before (the tick that fires it
    // clears it), as in the real-time harness.
    if (out.wake_at) wake_at = *out.wake_at + duration_from_seconds(jitter(timing_rng));
    result.final_state = out.state;
    if (out.prerun) result.prerun = out.prerun;
    if (out.end) result.end_reason = out.end->reason;
  };
  auto dispatch = [&](const Input& in, Time now) { handle_output(session.dispatch(in), now); };
  auto poll_devices = [&](Time now) {
    VectorInbox inbox;
    world.stage(AxisId::kX).report(now, inbox);
    world.stage(AxisId::kZ).report(now, inbox);
    DisplacementSample s = world.laser_latest();
    // The poll returns the newest reading that has reached the application.
    if (s.t_arrival > now) s.t_arrival = now;
    inbox.push(s);
    for (const auto& in : inbox.items) dispatch(in, now);
  };

  Time now{};
  poll_devices(now);
  dispatch(OperatorRequest{OperatorRequest::Kind::kStartScan, now}, now);

  const auto steps_max = static_cast<std::int64_t>(sim_.max_time_s / sim_.dt_s);
  int progress_counter = 0;
  for (std::int64_t step = 1; step <= steps_max; ++step) {
    now = time_from_seconds(static_cast<double>(step) * sim_.dt_s);
    apply_due_commands(pending, now, world, z_driver_);
    if (world.capturing() && z_driver_) {
      for (const ZRequest& r : z_requests(*z_driver_, now, result)) dispatch(r, now);
    }
    world.step();

    if (wake_at && *wake_at <= now) {
      wake_at.reset();
      poll_devices(now);
      dispatch(TimerTick{now}, now);
    }
    if (result.final_state == ControllerState::kDone || result.final_state == ControllerState::kFault) {
      break;
    }
    if (progress && ++progress_counter >= 2000) {
      progress_counter = 0;
      const double done_mm = world.capturing() ? world.scanned_mm() : 0.0;
      progress(result.final_state, std::clamp(done_mm / std::max(scene_.scan_length_mm, 1e-9), 0.0, 1.0));
    }
  }
  result.sim_time_s = to_seconds(now);
  result.lines = world.lines();
  result.max_z_speed_mm_s = world.max_z_speed_mm_s();
  if (result.final_state != ControllerState::kDone && result.final_state != ControllerState::kFault) {
    result.end_reason = "simulation time limit reached before the scan ended";
  }
  return result;
}

}  // namespace lf::sim
