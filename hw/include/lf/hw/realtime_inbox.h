#pragma once
// The thread-safe inbox of hardware mode: driver threads push, the controller thread pops.
// Samples conflate: a newer AxisState of the same axis, or a newer DisplacementSample, replaces
// one still waiting, because the controller only ever wants the newest reading of a device.
// That bounds the queue (a slow controller never works through a backlog of stale positions)
// and keeps the event log at the rate the controller consumes, not the 750 Hz of the laser.
// Other inputs (operator requests) are kept in order.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "lf/io/devices.h"

namespace lf::hw {

class RealtimeInbox final : public Inbox {
 public:
  void push(const Input& input) override;
  /// The oldest waiting input, waiting until `deadline` at most; nullopt when none came.
  std::optional<Input> pop_until(std::chrono::steady_clock::time_point deadline);
  /// Wakes a waiting pop_until early (e.g. a fault was raised).
  void notify();
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Input> queue_;
  bool notified_ = false;
};

}  // namespace lf::hw
