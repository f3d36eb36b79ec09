#pragma once
// lf::Axis over a Standa 8SMC4/5 controller speaking XIMC (ximc_requests.h / ximc_replies.h).
// Every target passes through the SafeRange; relative moves become absolute moves so the clamp
// is exact. Positions are full steps (the axis's native counts).
#include <functional>
#include <vector>

#include "lf/hw/safe_range.h"
#include "lf/hw/serial_port.h"
#include "lf/hw/ximc_replies.h"
#include "lf/io/devices.h"

namespace lf::hw {

struct XimcAxisConfig {
  AxisId axis = AxisId::kZ;
  std::int64_t min_counts = 0;  ///< safe range, full steps
  std::int64_t max_counts = 100000;
  std::uint16_t accel_steps_s2 = 1000;  ///< used with every speed setting
  std::uint16_t decel_steps_s2 = 1000;
  Duration reply_timeout = std::chrono::milliseconds(500);  // libximc port timeout
};

/// What went wrong on the last exchange (reported as AxisState::fault).
enum class XimcLinkStatus : std::uint8_t {
  kOk = 0,
  kNoReply = 1,
  kBadReply = 2,     ///< CRC error, unknown or unexpected reply
  kDeviceError = 3,  ///< errc / errd / errv
};

class XimcAxis final : public Axis {
 public:
  using Clock = std::function<Time()>;
  /// `port` must outlive the axis; `clock` stamps received states (t_sample).
  XimcAxis(SerialPort& port, const XimcAxisConfig& config, Clock clock);

  AxisId id() const override { return config_.axis; }
  void command(const AxisCommand& command, Time now) override;
  void report(Time now, Inbox& inbox) override;

  XimcLinkStatus link_status() const { return link_status_; }
  /// Every target that was outside the safe range, in order.
  const std::vector<ClampResult>& clamped_targets() const { return clamped_; }

 private:
  std::optional<XimcReply> exchange(const Bytes& request);
  bool expect_ack(const Bytes& request, std::string_view name);
  void move_to(std::int64_t target_counts);

  SerialPort& port_;
  XimcAxisConfig config_;
  SafeRange range_;
  Clock clock_;
  XimcReplyParser parser_;
  XimcLinkStatus link_status_ = XimcLinkStatus::kOk;
  std::optional<std::int64_t> last_position_;
  std::vector<ClampResult> clamped_;
};

}  // namespace lf::hw
