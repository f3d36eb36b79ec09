#pragma once
// The one place the controller is called. Every harness (sim, hw, replay) dispatches inputs
// through a Session, which records each input and the output it produced.
#include "lf/core/scan_controller.h"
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
  Session(ScanController& controller, EventSink* sink) : controller_(controller), sink_(sink) {}
  Output dispatch(const Input& input) {
    Output out = controller_.handle(input);
    if (sink_) sink_->record(input, out);
    ++dispatched_;
    return out;
  }
  std::size_t dispatched() const { return dispatched_; }
  ScanController& controller() { return controller_; }

 private:
  ScanController& controller_;
  EventSink* sink_;
  std::size_t dispatched_ = 0;
};

}  // namespace lf
