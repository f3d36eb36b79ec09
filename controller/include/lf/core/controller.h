#pragma once
// What a Session drives: anything that turns inputs into outputs with no clock, thread or device
// of its own. The scan controller and every calibration procedure are controllers, so one harness
// per mode (sim, hw, replay) runs them all the same way.
#include <cstdint>
#include <optional>
#include <utility>

#include "lf/io/events.h"

namespace lf {

/// A pure state machine: handle() is deterministic in the sequence of inputs it has been given.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual Output handle(const Input& input) = 0;
  virtual ControllerState state() const = 0;
  /// The Z positions (low, high counts, inclusive) this controller promises to keep every Z
  /// move_absolute inside; the Session holds it to that. Empty: it was told no range.
  virtual std::optional<std::pair<std::int64_t, std::int64_t>> z_command_range() const {
    return std::nullopt;
  }
};

}  // namespace lf
