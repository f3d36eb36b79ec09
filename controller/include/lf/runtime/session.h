#pragma once
// The one place a controller (the scan controller or a calibration procedure) is called. Every
// harness (sim, hw, replay) dispatches inputs through a Session, which records each input and
// the output it produced, and checks every Z move against the range the controller reports, so
// that a controller that would send a stage past its travel stops the run in every mode.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "lf/core/controller.h"
#include "lf/io/events.h"

namespace lf {

/// The first Z move_absolute target in out outside range (low, high counts, inclusive), if any.
inline std::optional<std::int64_t> z_move_outside(
    const Output& out, const std::optional<std::pair<std::int64_t, std::int64_t>>& range) {
  if (!range) return std::nullopt;
  for (const Command& c : out.commands) {
    const auto* a = std::get_if<AxisCommand>(&c);
    if (!a || a->axis != AxisId::kZ || a->kind != AxisCommand::Kind::kMoveAbsolute) continue;
    if (a->value < range->first || a->value > range->second) return a->value;
  }
  return std::nullopt;
}

/// Receives every (input, output) pair in dispatch order.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void record(const Input& input, const Output& output) = 0;
};

class Session {
 public:
  /// sink may be null (nothing recorded).
  Session(Controller& controller, EventSink* sink) : controller_(controller), sink_(sink) {}
  /// Throws std::logic_error (a defect in the controller, never the operator's doing) for a Z
  /// move_absolute outside the controller's z_command_range(); the output is recorded first, so
  /// the log shows it, and the harness never applies it.
  Output dispatch(const Input& input) {
    Output out = controller_.handle(input);
    if (sink_) sink_->record(input, out);
    ++dispatched_;
    check_z_moves(input, out);
    return out;
  }
  std::size_t dispatched() const { return dispatched_; }
  Controller& controller() { return controller_; }

 private:
  void check_z_moves(const Input& input, const Output& out) const {
    const auto range = controller_.z_command_range();
    const auto outside = z_move_outside(out, range);
    if (!outside) return;
    throw std::logic_error(
        "the controller commanded Z move_absolute " + std::to_string(*outside) +
        " counts, outside its Z range " + std::to_string(range->first) + ".." +
        std::to_string(range->second) + " (input " + std::to_string(dispatched_ - 1) +
        ", t = " + std::to_string(to_seconds(time_of(input))) + " s); the command was not sent");
  }

  Controller& controller_;
  EventSink* sink_;
  std::size_t dispatched_ = 0;
};

}  // namespace lf
