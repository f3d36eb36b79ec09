#pragma once
// The one place a controller (the scan controller or a calibration procedure) is called. Every
// harness (sim, hw, replay) dispatches inputs through a Session, which records each input and
// the output it produced.
#include <cstddef>

#include "lf/core/controller.h"
#include "lf/io/events.h"

namespace lf {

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
  Output dispatch(const Input& input) {
    Output out = controller_.handle(input);
    if (sink_) sink_->record(input, out);
    ++dispatched_;
    return out;
  }
  std::size_t dispatched() const { return dispatched_; }
  Controller& controller() { return controller_; }

 private:
  Controller& controller_;
  EventSink* sink_;
  std::size_t dispatched_ = 0;
};

}  // namespace lf
