#include "lf/hw/device_workers.h"

#include <vector>

namespace lf::hw {
namespace {

/// Catches what a driver's report() pushes, so the worker can look at it before the controller.
class CaptureInbox final : public Inbox {
 public:
  void push(const Input& input) override { items.push_back(input); }
  std::vector<Input> items;
};

std::string seconds_text(Duration d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", to_seconds(d));
  return buf;
}

}  // namespace

StageWorker::StageWorker(StageLink link, RealtimeInbox& inbox, RunAlarm& alarm,
                         RealtimeClock clock, Duration poll_period)
    : link_(std::move(link)),
      inbox_(inbox),
      alarm_(alarm),
      clock_(clock),
      poll_period_(poll_period) {
  thread_ = std::thread([this] { run(); });
}

StageWorker::~StageWorker() { finish(); }

void StageWorker::enqueue(const AxisCommand& command) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(command);
  }
  cv_.notify_one();
}

void StageWorker::emergency_stop() {
  {
    std::lock_guard lock(mutex_);
    queue_.clear();
    queue_.push_back(stop_axis(link_.axis->id()));
  }
  cv_.notify_one();
}

void StageWorker::finish() {
  {
    std::lock_guard lock(mutex_);
    finishing_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void StageWorker::check_link() {
  if (const auto problem = link_.link_problem()) alarm_.raise(link_.name + ": " + *problem);
  const auto& clamped = link_.clamped();
  for (; clamps_seen_ < clamped.size(); ++clamps_seen_) {
    const ClampResult& c = clamped[clamps_seen_];
    alarm_.warn(clock_.now(), link_.name + ": target " + std::to_string(c.requested_counts) +
                                  " counts is outside the safe range; sent " +
                                  std::to_string(c.target_counts) + " instead");
  }
}

void StageWorker::execute(const AxisCommand& command) {
  if (dead_) return;
  try {
    link_.axis->command(command, clock_.now());
    check_link();
  } catch (const std::exception& e) {
    dead_ = true;
    alarm_.raise(link_.name + ": connection lost (" + e.what() + ")");
  }
}

void StageWorker::poll() {
  if (dead_) return;
  try {
    CaptureInbox got;
    link_.axis->report(clock_.now(), got);
    check_link();
    for (const auto& in : got.items) {
      if (const auto* s = std::get_if<AxisState>(&in)) {
        if (s->limit_low || s->limit_high) {
          alarm_.raise(link_.name + ": limit switch closed at the " +
                       (s->limit_low ? "low" : "high") + "-count end of travel");
        } else if (s->fault) {
          alarm_.raise(link_.name + ": the controller reports a fault");
        }
      }
      inbox_.push(in);
    }
  } catch (const std::exception& e) {
    dead_ = true;
    alarm_.raise(link_.name + ": connection lost (" + e.what() + ")");
  }
}

void StageWorker::run() {
  auto next_poll = std::chrono::steady_clock::now();
  for (;;) {
    std::deque<AxisCommand> batch;
    bool finishing = false;
    {
      std::unique_lock lock(mutex_);
      cv_.wait_until(lock, next_poll, [&] { return !queue_.empty() || finishing_; });
      batch.swap(queue_);
      finishing = finishing_;
    }
    // Commands first: a stop must not wait behind a status poll.
    for (const auto& c : batch) execute(c);
    if (finishing) {
      std::lock_guard lock(mutex_);
      if (queue_.empty()) return;
      continue;
    }
    if (std::chrono::steady_clock::now() >= next_poll) {
      poll();
      next_poll = std::chrono::steady_clock::now() + poll_period_;
    }
  }
}

LaserWorker::LaserWorker(Ild1302Sensor& sensor, std::string name, RealtimeInbox& inbox,
                         RunAlarm& alarm, RealtimeClock clock, const LaserWatch& watch)
    : sensor_(sensor),
      name_(std::move(name)),
      inbox_(inbox),
      alarm_(alarm),
      clock_(clock),
      watch_(watch) {
  thread_ = std::thread([this] { run(); });
}

LaserWorker::~LaserWorker() { finish(); }

void LaserWorker::finish() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void LaserWorker::run() {
  const Time start = clock_.now();
  Time last_value = start, last_valid = start, next_publish = start;
  Time distrust_until = start;
  std::uint64_t faults_seen = sensor_.stream_faults();
  while (!stop_) {
    std::size_t decoded = 0;
    try {
      decoded = sensor_.pump(std::chrono::milliseconds(10));
    } catch (const std::exception& e) {
      alarm_.raise(name_ + ": connection lost (" + e.what() + ")");
      return;
    }
    const Time now = clock_.now();
    if (decoded > 0) last_value = now;
    if (sensor_.stream_faults() != faults_seen) {
      faults_seen = sensor_.stream_faults();
      distrust_until = now + watch_.distrust_after_framing_error;
    }
    if (now >= next_publish) {
      next_publish = now + watch_.publish_period;
      CaptureInbox got;
      sensor_.report(now, got);
      for (auto& in : got.items) {
        if (auto* s = std::get_if<DisplacementSample>(&in)) {
          if (now < distrust_until) {
            s->status = DistanceStatus::kError;
            s->distance_mm = 0.0;
          }
          if (s->valid()) last_valid = now;
        }
        inbox_.push(in);
      }
    }
    if (now - last_value > watch_.silence_limit) {
      alarm_.raise(name_ + ": no data for " + seconds_text(now - last_value) +
                   " (stream stopped: cable, power or data output)");
      return;
    }
    if (now - last_valid > watch_.invalid_limit) {
      alarm_.raise(name_ + ": no valid distance for " + seconds_text(now - last_valid) +
                   (now < distrust_until
                        ? " (the byte stream is corrupted: " + std::to_string(faults_seen) +
                              " framing errors)"
                        : " (nothing in range, or the spot is blocked)"));
      return;
    }
  }
}

}  // namespace lf::hw
