#include "lf/hw/realtime_inbox.h"

#include <algorithm>

namespace lf::hw {
namespace {

/// True when `newer` makes `older` obsolete (same device, a later reading).
bool supersedes(const Input& newer, const Input& older) {
  if (const auto* a = std::get_if<AxisState>(&newer)) {
    const auto* b = std::get_if<AxisState>(&older);
    return b && b->axis == a->axis;
  }
  return std::holds_alternative<DisplacementSample>(newer) &&
         std::holds_alternative<DisplacementSample>(older);
}

}  // namespace

void RealtimeInbox::push(const Input& input) {
  {
    std::lock_guard lock(mutex_);
    std::erase_if(queue_, [&](const Input& old) { return supersedes(input, old); });
    queue_.push_back(input);
  }
  cv_.notify_one();
}

std::optional<Input> RealtimeInbox::pop_until(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  cv_.wait_until(lock, deadline, [&] { return !queue_.empty() || notified_; });
  notified_ = false;
  if (queue_.empty()) return std::nullopt;
  Input in = std::move(queue_.front());
  queue_.pop_front();
  return in;
}

void RealtimeInbox::notify() {
  {
    std::lock_guard lock(mutex_);
    notified_ = true;
  }
  cv_.notify_one();
}

std::size_t RealtimeInbox::size() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

}  // namespace lf::hw
