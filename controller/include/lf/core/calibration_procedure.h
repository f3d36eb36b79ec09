#pragma once
// The frame every calibration procedure runs in: a pure state machine started by the operator's
// start request (OperatorRequest::kStartScan, the "start" button of the calibration dialog),
// woken every tick_s, that commands the stages, records laser readings tagged with the stage
// positions at their measurement time, and ends with a result (state kDone) or a reason (kFault).
// A procedure never reads a clock or touches a device: the same one runs on the twin, on
// hardware and in replay through a Session.
#include <cstdint>
#include <optional>
#include <string>

#include "lf/core/controller.h"
#include "lf/core/position_track.h"
#include "lf/core/tagged_reading.h"

namespace lf {

class CalibrationProcedure : public Controller {
 public:
  Output handle(const Input& input) final;
  ControllerState state() const final;
  /// Why the procedure failed; empty unless state() is kFault.
  const std::string& failure() const { return failure_; }

 protected:
  /// tick_s: control period (the thesis dialog used 30-50 ms). laser_delay_s: how long before
  /// its t_sample a reading was effectively measured (the sensor's averaging), 0 if unknown.
  CalibrationProcedure(double tick_s, double laser_delay_s);

  /// Called on the first tick after the start request, with both stages known.
  virtual void begin(Time t, Output& out) = 0;
  /// Called on every later tick while running.
  virtual void step(Time t, Output& out) = 0;
  /// The camera's answer to a CameraCommand::kCaptureWindow, while running.
  virtual void on_camera_window(const CameraWindow& /*window*/, Output& /*out*/) {}

  /// Sets the speed and sends a move; move_done() tells when it is over.
  void move_axis(AxisId axis, std::int64_t target_counts, std::int64_t speed_setting, Output& out);
  void stop_axis_now(AxisId axis, Output& out);
  /// The last move or stop sent to that axis has ended (the stage reports it still).
  bool move_done(AxisId axis) const;

  /// While recording, every new valid or invalid laser reading is appended to the recording.
  void start_recording();
  Sweep take_recording();
  const Sweep& recording() const { return recording_; }

  void finish(Output& out, Diagnostic result, std::string why = "calibration finished");
  void fail(Output& out, const std::string& why);

  const AxisState& axis_state(AxisId axis) const;
  const PositionTrack& track(AxisId axis) const;
  double laser_delay_s() const { return laser_delay_s_; }

 private:
  enum class Phase { kIdle, kRunning, kDone, kFault };
  struct MoveWatch {
    bool active = false;
    bool seen_moving = false;
    std::int64_t target_counts = 0;
    bool is_stop = false;
  };
  void on_axis(const AxisState& s);
  void on_laser(const DisplacementSample& s);
  MoveWatch& watch(AxisId axis) { return axis == AxisId::kX ? x_watch_ : z_watch_; }
  const MoveWatch& watch(AxisId axis) const { return axis == AxisId::kX ? x_watch_ : z_watch_; }

  double tick_s_;
  double laser_delay_s_;
  Phase phase_ = Phase::kIdle;
  std::optional<AxisState> x_state_, z_state_;
  PositionTrack x_track_, z_track_;
  MoveWatch x_watch_, z_watch_;
  bool recording_on_ = false;
  std::optional<Time> last_laser_t_;
  Sweep recording_;
  std::string failure_;
};

}  // namespace lf
