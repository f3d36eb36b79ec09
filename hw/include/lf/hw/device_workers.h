#pragma once
// The driver threads of hardware mode. A StageWorker owns one stage's serial line: it carries
// out the controller's commands in order and polls the stage's state between them. A
// LaserWorker reads the laser's value stream as it arrives and publishes the newest reading.
// Both push what they produce into the RealtimeInbox and raise a RunAlarm for anything that
// must stop the run (a lost connection, a stage that stops answering or reports a fault or a
// closed limit switch, a laser that goes silent or reads nothing valid for too long).
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "lf/hw/ild1302_sensor.h"
#include "lf/hw/realtime_clock.h"
#include "lf/hw/realtime_inbox.h"
#include "lf/hw/run_alarm.h"
#include "lf/hw/stage_link.h"

namespace lf::hw {

class StageWorker {
 public:
  /// Everything passed in must outlive the worker. Polls every `poll_period`.
  StageWorker(StageLink link, RealtimeInbox& inbox, RunAlarm& alarm, RealtimeClock clock,
              Duration poll_period);
  ~StageWorker();
  StageWorker(const StageWorker&) = delete;
  StageWorker& operator=(const StageWorker&) = delete;

  AxisId axis() const { return link_.axis->id(); }
  const std::string& name() const { return link_.name; }
  void enqueue(const AxisCommand& command);
  /// Drops every command not yet sent and sends a stop next.
  void emergency_stop();
  /// Sends what is queued, then ends the thread.
  void finish();

 private:
  void run();
  void execute(const AxisCommand& command);
  void poll();
  void check_link();

  StageLink link_;
  RealtimeInbox& inbox_;
  RunAlarm& alarm_;
  RealtimeClock clock_;
  Duration poll_period_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<AxisCommand> queue_;
  bool finishing_ = false;
  bool dead_ = false;  ///< the port is gone: no more I/O (worker thread only)
  std::size_t clamps_seen_ = 0;
  std::thread thread_;
};

/// Laser watchdog limits and the publishing rate.
struct LaserWatch {
  Duration publish_period = std::chrono::milliseconds(20);
  /// No value at all for this long: the stream stopped (cable, power, data output off).
  Duration silence_limit = std::chrono::milliseconds(500);
  /// Values, but none valid for this long: the laser cannot see the object (or the line is
  /// corrupted); following it blind is not safe.
  Duration invalid_limit = std::chrono::seconds(5);
  /// After a framing error in the byte stream, values are not trusted for this long: random
  /// bytes decode as plausible distances a quarter of the time.
  Duration distrust_after_framing_error = std::chrono::milliseconds(250);
};

class LaserWorker {
 public:
  LaserWorker(Ild1302Sensor& sensor, std::string name, RealtimeInbox& inbox, RunAlarm& alarm,
              RealtimeClock clock, const LaserWatch& watch);
  ~LaserWorker();
  LaserWorker(const LaserWorker&) = delete;
  LaserWorker& operator=(const LaserWorker&) = delete;
  void finish();

 private:
  void run();

  Ild1302Sensor& sensor_;
  std::string name_;
  RealtimeInbox& inbox_;
  RunAlarm& alarm_;
  RealtimeClock clock_;
  LaserWatch watch_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lf::hw
