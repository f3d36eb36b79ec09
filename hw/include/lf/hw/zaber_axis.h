#pragma once
// lf::Axis over one Zaber axis speaking the ASCII protocol (zaber_ascii.h). Every target passes
// through the SafeRange; relative moves become absolute moves so the clamp is exact. Positions
// and speeds are the device's native units (microsteps, microsteps per tick of `maxspeed`).
#include <functional>
#include <vector>

#include "lf/hw/safe_range.h"
#include "lf/hw/serial_port.h"
#include "lf/hw/zaber_ascii.h"
#include "lf/io/devices.h"

namespace lf::hw {

struct ZaberAxisConfig {
  AxisId axis = AxisId::kZ;
  int device = 1;
  int device_axis = 1;
  std::int64_t min_counts = 0;  ///< safe range, microsteps
  std::int64_t max_counts = 100000;
  Duration reply_timeout = std::chrono::milliseconds(500);
};

/// What went wrong on the last exchange (reported as AxisState::fault).
enum class ZaberLinkStatus : std::uint8_t { kOk = 0, kNoReply = 1, kBadReply = 2, kRejected = 3 };

class ZaberAxis final : public Axis {
 public:
  using Clock = std::function<Time()>;
  ZaberAxis(SerialPort& port, const ZaberAxisConfig& config, Clock clock);

  AxisId id() const override { return config_.axis; }
  void command(const AxisCommand& command, Time now) override;
  void report(Time now, Inbox& inbox) override;

  ZaberLinkStatus link_status() const { return link_status_; }
  const std::vector<ClampResult>& clamped_targets() const { return clamped_; }
  /// The warning flag of the newest reply ("--" when none).
  const std::string& last_warning_flag() const { return last_flag_; }

 private:
  std::optional<ZaberReply> exchange(std::string_view command);
  void move_to(std::int64_t target_counts);

  SerialPort& port_;
  ZaberAxisConfig config_;
  SafeRange range_;
  Clock clock_;
  ZaberLineParser parser_;
  ZaberLinkStatus link_status_ = ZaberLinkStatus::kOk;
  std::optional<std::int64_t> last_position_;
  std::vector<ClampResult> clamped_;
  std::string last_flag_ = "--";
};

}  // namespace lf::hw
