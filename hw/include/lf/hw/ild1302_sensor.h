#pragma once
// lf::DisplacementSensor over an optoNCDT 1302 sending its binary value stream (2 bytes per
// value, ild1_value_stream.h). pump() reads and timestamps what has arrived; report() pushes the
// newest value, or a status saying why there is none.
#include <cstdint>
#include <functional>
#include <optional>

#include "lf/hw/ild1_commands.h"
#include "lf/hw/ild1_value_stream.h"
#include "lf/hw/serial_port.h"
#include "lf/io/devices.h"

namespace lf::hw {

struct Ild1302SensorConfig {
  Ild1Resolution resolution = Ild1Resolution::k12Bit;  ///< the thesis rig's ILD1401 mode
  int baud = 115200;  ///< the line rate, to back-date each value to when its bytes arrived
  /// A newest value older than this is reported as kError (the stream stopped).
  Duration stale_after = std::chrono::milliseconds(100);
};

class Ild1302Sensor final : public DisplacementSensor {
 public:
  using Clock = std::function<Time()>;
  /// `port` must outlive the sensor; `clock` gives arrival times on the harness's time base.
  Ild1302Sensor(SerialPort& port, const Ild1302SensorConfig& config, Clock clock);

  /// Reads what is available (waiting at most `timeout` for the first byte) and parses it.
  /// Returns the number of values decoded.
  std::size_t pump(Duration timeout);
  void report(Time now, Inbox& inbox) override;

  /// Sends a command frame (ild1_commands.h) and waits for its reply, skipping stream bytes.
  /// nullopt when no reply for that command arrived in time. Stop the stream (DAT_OUT_OFF) before
  /// configuring: value bytes can look like reply framing (docs/protocols.md §1.2.5).
  std::optional<Ild1Reply> exchange_command(const Bytes& frame, Duration timeout);

  std::uint64_t values_received() const { return values_; }
  std::uint64_t stream_faults() const { return faults_; }
  /// The newest value's condition (why a sample is invalid, in the device's own terms).
  std::optional<Ild1Condition> last_condition() const { return last_condition_; }

 private:
  double distance_mm(std::uint16_t raw) const;

  SerialPort& port_;
  Ild1302SensorConfig config_;
  Clock clock_;
  Ild1ValueParser parser_;
  std::optional<DisplacementSample> newest_;
  std::optional<Ild1Condition> last_condition_;
  std::uint64_t values_ = 0;
  std::uint64_t faults_ = 0;
};

}  // namespace lf::hw
