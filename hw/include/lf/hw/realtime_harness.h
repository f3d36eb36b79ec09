#pragma once
// The loop owner of hardware mode. Driver threads (device_workers.h) parse and timestamp what
// the devices send into a RealtimeInbox; this harness's thread (the caller's) pops from it and
// dispatches every input through the Session, waiting no longer than the Output's wake_at, when
// it dispatches a TimerTick. Commands go to the stage workers (which clamp every target to the
// safe range before a byte is sent) and to the camera. The wall clock lives here and in the
// drivers, never in the controller, and the Session records the same event log as in sim, so a
// hardware run replays with `linefocus replay`.
//
// Anything that makes the run unsafe ends it: a lost connection, a stage that stops answering or
// reports a fault or a limit switch, a laser silent or invalid for too long, the operator's
// interrupt. Then every axis gets a stop (queued commands are dropped), the controller is told
// to stop, and run() returns with the reason.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lf/hw/device_workers.h"
#include "lf/runtime/session.h"

namespace lf::hw {

struct RealtimeParams {
  Duration stage_poll_period = std::chrono::milliseconds(20);
  LaserWatch laser;
  /// Both stages must have reported by then, or the start request goes out without them (and
  /// the controller faults for want of a position).
  Duration startup_timeout = std::chrono::seconds(3);
  Duration max_duration = std::chrono::minutes(30);
  /// A controller input handled slower than this keeps the next ones waiting: the ILD1302 sends a
  /// reading every 1/750 s (its scan rate, thesis Table 3). The run warns the first time and
  /// counts the rest (RealtimeResult::slow_handles).
  Duration handle_budget = std::chrono::nanoseconds(1'000'000'000 / 750);
};

/// The devices of one run. Everything must outlive the harness.
struct RealtimeDevices {
  std::vector<StageLink> stages;  ///< X and Z
  Ild1302Sensor* laser = nullptr;
  std::string laser_name = "laser";
  LineCamera* camera = nullptr;  ///< null: camera commands are logged but go nowhere
};

struct RealtimeResult {
  enum class End : std::uint8_t {
    kDone = 0,             ///< the controller finished
    kControllerFault = 1,  ///< the controller stopped itself with a fault
    kDeviceFault = 2,      ///< the harness stopped the run (RunAlarm)
    kInterrupted = 3,      ///< the operator's interrupt
    kTimeLimit = 4,
  };
  End end = End::kDone;
  ControllerState final_state = ControllerState::kIdle;
  std::string end_reason;
  std::optional<PreRunSummary> prerun;  ///< once the pre-run is over
  double duration_s = 0.0;
  /// The controller's records, in order (its pre-run and end are above).
  std::vector<Diagnostic> diagnostics;
  std::vector<RunWarning> warnings;     ///< safe-range clamps and the like
  std::int64_t slow_handles = 0;  ///< handle() calls longer than RealtimeParams::handle_budget
  double worst_handle_ms = 0.0;   ///< the longest handle() call, wall clock
  bool ok() const { return end == End::kDone; }
};

class RealtimeHarness {
 public:
  RealtimeHarness(RealtimeDevices devices, const RealtimeParams& params, RealtimeClock clock);
  /// Runs one procedure: sends the start request once the stages have reported, then loops
  /// until the controller is done or faulted, a device fault, `interrupt` (may be null; set
  /// from a signal handler) or the time limit.
  RealtimeResult run(Session& session, const std::atomic<bool>* interrupt);

 private:
  RealtimeDevices devices_;
  RealtimeParams params_;
  RealtimeClock clock_;
};

}  // namespace lf::hw
