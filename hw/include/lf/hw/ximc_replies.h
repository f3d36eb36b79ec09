#pragma once
// Standa XIMC replies, controller -> host (8SMC5 manual p.209-210; layouts from libximc
// protocol.xi, docs/protocols.md §2.2). A reply echoes the 4-letter command, then payload + CRC;
// `errc` (unknown command), `errd` (bad data/CRC) and `errv` (value out of range) are 4-byte
// error replies. Zero bytes between replies are padding (the zero-resync of libximc).
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include "lf/hw/ximc_requests.h"

namespace lf::hw {

/// A write command was accepted (move, movr, stop, sstp, home, zero, smov).
struct XimcAck {
  XimcCommandName command{};
  friend bool operator==(const XimcAck&, const XimcAck&) = default;
};

enum class XimcDeviceError : std::uint8_t {
  kUnknownCommand = 0,   ///< errc
  kBadData = 1,          ///< errd: data or CRC error in the request
  kValueOutOfRange = 2,  ///< errv: value out of range (the controller corrected it)
};
std::string_view to_string(XimcDeviceError error);

struct XimcError {
  XimcDeviceError error = XimcDeviceError::kUnknownCommand;
  friend bool operator==(const XimcError&, const XimcError&) = default;
};

/// `gpos` reply.
struct XimcPosition {
  std::int32_t position_steps = 0;
  std::int16_t microsteps = 0;
  std::int64_t encoder_counts = 0;
  friend bool operator==(const XimcPosition&, const XimcPosition&) = default;
};

/// `gets` reply. Currents in mA, voltages in 10 mV, temperature in 0.1 degC.
struct XimcStatus {
  std::uint8_t move_sts = 0;    ///< bit0 moving, bit1 at target speed, bit2 antiplay
  std::uint8_t mv_cmd_sts = 0;  ///< low 6 bits last command, 0x40 error, 0x80 running
  std::uint8_t pwr_sts = 0;     ///< 1 off, 3 normal, 4 reduced, 5 max
  std::uint8_t enc_sts = 0;
  std::uint8_t wind_sts = 0;
  std::int32_t position_steps = 0;
  std::int16_t microsteps = 0;
  std::int64_t encoder_counts = 0;
  std::int32_t speed_steps_s = 0;
  std::int16_t speed_microsteps_s = 0;
  std::int16_t ipwr_ma = 0;
  std::int16_t upwr_10mv = 0;
  std::int16_t iusb_ma = 0;
  std::int16_t uusb_10mv = 0;
  std::int16_t temperature_0_1c = 0;
  std::uint32_t flags = 0;       ///< 0x1 ERRC, 0x2 ERRD, 0x4 ERRV, 0x20 homed, 0x40 alarm
  std::uint32_t gpio_flags = 0;  ///< 0x1 right limit, 0x2 left limit
  std::uint8_t cmd_buffer_free = 0;

  /// protocol.xi: use the "command running" bit, not MOVE_STATE_MOVING, for busy.
  bool busy() const { return (mv_cmd_sts & 0x80) != 0; }
  bool last_command_failed() const { return (mv_cmd_sts & 0x40) != 0; }
  bool right_limit() const { return (gpio_flags & 0x1) != 0; }
  bool left_limit() const { return (gpio_flags & 0x2) != 0; }
  bool alarm() const { return (flags & 0x40) != 0; }
  bool command_error() const { return (flags & 0x7) != 0; }
  friend bool operator==(const XimcStatus&, const XimcStatus&) = default;
};

struct XimcSerial {
  std::uint32_t serial = 0;
  friend bool operator==(const XimcSerial&, const XimcSerial&) = default;
};
struct XimcFirmware {
  std::uint8_t major = 0;
  std::uint8_t minor = 0;
  std::uint16_t release = 0;
  friend bool operator==(const XimcFirmware&, const XimcFirmware&) = default;
};

/// Why received bytes were dropped.
enum class XimcReplyFault : std::uint8_t {
  kUnknownReply = 0,  ///< four bytes that name no reply (dropped together)
  kCrcMismatch = 1,   ///< a known reply whose payload CRC is wrong
};
std::string_view to_string(XimcReplyFault fault);

using XimcReply = std::variant<XimcAck, XimcError, XimcPosition, XimcStatus, XimcMoveSettings,
                               XimcSerial, XimcFirmware, XimcReplyFault>;

/// Streaming reply parser; never throws, reports each bad frame once.
class XimcReplyParser {
 public:
  std::optional<XimcReply> feed(std::uint8_t byte);

 private:
  Bytes frame_;
  std::size_t expected_size_ = 0;  ///< whole reply incl. CRC, once the name is known
};

/// Payload size of a reply (0 for an ack or error), or nullopt for a name with no reply.
std::optional<std::size_t> ximc_reply_payload_size(const XimcCommandName& name);

}  // namespace lf::hw
