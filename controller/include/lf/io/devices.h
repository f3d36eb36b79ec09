#pragma once
// Device interfaces. Simulated models and real drivers implement these; only harnesses hold
// them. Devices push typed samples into the harness's inbox and take commands.
#include <vector>

#include "lf/io/events.h"

namespace lf {

/// Receives what devices produce; the harness decides when it reaches the controller.
class Inbox {
 public:
  virtual ~Inbox() = default;
  virtual void push(const Input& input) = 0;
};

class Axis {
 public:
  virtual ~Axis() = default;
  virtual AxisId id() const = 0;
  virtual void command(const AxisCommand& command, Time now) = 0;
  /// Pushes the current AxisState into the inbox (a status poll).
  virtual void report(Time now, Inbox& inbox) = 0;
};

class DisplacementSensor {
 public:
  virtual ~DisplacementSensor() = default;
  /// Pushes the newest averaged reading (the application polls the latest value).
  virtual void report(Time now, Inbox& inbox) = 0;
};

class LineCamera {
 public:
  virtual ~LineCamera() = default;
  virtual void command(const CameraCommand& command, Time now) = 0;
  /// Where the camera delivers what it is asked for (CameraCommand::kCaptureWindow's
  /// CameraWindow); a camera that cannot capture a focus window says so.
  virtual void connect(Inbox& /*inbox*/) {}
  virtual bool captures_focus_windows() const { return false; }
};

}  // namespace lf
