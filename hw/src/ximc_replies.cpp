#include "lf/hw/ximc_replies.h"

#include <span>

#include "lf/hw/byte_order.h"

namespace lf::hw {
namespace {

struct ReplyKind {
  std::string_view name;
  std::size_t payload_size;  // bytes between the name and the CRC (protocol.xi sizes - 6)
};

constexpr ReplyKind kReplies[] = {
    {"move", 0},  {"movr", 0},  {"stop", 0},  {"sstp", 0}, {"home", 0},
    {"zero", 0},  {"smov", 0},  {"errc", 0},  {"errd", 0}, {"errv", 0},
    {"gpos", 20}, {"gets", 48}, {"gmov", 24}, {"gser", 4}, {"gfwv", 4},
};

bool is(const XimcCommandName& name, std::string_view s) {
  return std::string_view(name.data(), 4) == s;
}

XimcReply decode(const XimcCommandName& name, std::span<const std::uint8_t> p) {
  if (is(name, "errc")) return XimcError{XimcDeviceError::kUnknownCommand};
  if (is(name, "errd")) return XimcError{XimcDeviceError::kBadData};
  if (is(name, "errv")) return XimcError{XimcDeviceError::kValueOutOfRange};
  if (is(name, "gpos")) {
    return XimcPosition{read_le<std::int32_t>(p, 0), read_le<std::int16_t>(p, 4),
                        read_le<std::int64_t>(p, 6)};
  }
  if (is(name, "gets")) {
    XimcStatus s;
    s.move_sts = p[0];
    s.mv_cmd_sts = p[1];
    s.pwr_sts = p[2];
    s.enc_sts = p[3];
    s.wind_sts = p[4];
    s.position_steps = read_le<std::int32_t>(p, 5);
    s.microsteps = read_le<std::int16_t>(p, 9);
    s.encoder_counts = read_le<std::int64_t>(p, 11);
    s.speed_steps_s = read_le<std::int32_t>(p, 19);
    s.speed_microsteps_s = read_le<std::int16_t>(p, 23);
    s.ipwr_ma = read_le<std::int16_t>(p, 25);
    s.upwr_10mv = read_le<std::int16_t>(p, 27);
    s.iusb_ma = read_le<std::int16_t>(p, 29);
    s.uusb_10mv = read_le<std::int16_t>(p, 31);
    s.temperature_0_1c = read_le<std::int16_t>(p, 33);
    s.flags = read_le<std::uint32_t>(p, 35);
    s.gpio_flags = read_le<std::uint32_t>(p, 39);
    s.cmd_buffer_free = p[43];
    return s;
  }
  if (is(name, "gmov")) {
    XimcMoveSettings m;
    m.speed_steps_s = read_le<std::uint32_t>(p, 0);
    m.speed_microsteps_s = p[4];
    m.accel_steps_s2 = read_le<std::uint16_t>(p, 5);
    m.decel_steps_s2 = read_le<std::uint16_t>(p, 7);
    m.antiplay_speed_steps_s = read_le<std::uint32_t>(p, 9);
    m.antiplay_speed_microsteps_s = p[13];
    m.move_flags = p[14];
    return m;
  }
  if (is(name, "gser")) return XimcSerial{read_le<std::uint32_t>(p, 0)};
  if (is(name, "gfwv")) return XimcFirmware{p[0], p[1], read_le<std::uint16_t>(p, 2)};
  return XimcAck{name};
}

}  // namespace

std::string_view to_string(XimcDeviceError error) {
  switch (error) {
    case XimcDeviceError::kUnknownCommand:
      return "controller: unknown command (errc)";
    case XimcDeviceError::kBadData:
      return "controller: data or CRC error (errd)";
    case XimcDeviceError::kValueOutOfRange:
      return "controller: value out of range (errv)";
  }
  return "controller: unknown error";
}

std::string_view to_string(XimcReplyFault fault) {
  switch (fault) {
    case XimcReplyFault::kUnknownReply:
      return "unknown reply";
    case XimcReplyFault::kCrcMismatch:
      return "reply CRC mismatch";
  }
  return "unknown fault";
}

std::optional<std::size_t> ximc_reply_payload_size(const XimcCommandName& name) {
  for (const auto& kind : kReplies) {
    if (is(name, kind.name)) return kind.payload_size;
  }
  return std::nullopt;
}

std::optional<XimcReply> XimcReplyParser::feed(std::uint8_t byte) {
  if (frame_.empty() && byte == 0x00) return std::nullopt;  // zero padding between replies
  frame_.push_back(byte);
  if (frame_.size() == 4) {
    const XimcCommandName name{static_cast<char>(frame_[0]), static_cast<char>(frame_[1]),
                               static_cast<char>(frame_[2]), static_cast<char>(frame_[3])};
    const auto payload = ximc_reply_payload_size(name);
    if (!payload) {
      frame_.clear();
      return XimcReplyFault::kUnknownReply;
    }
    expected_size_ = *payload == 0 ? 4 : 4 + *payload + 2;
  }
  if (frame_.size() < 4 || frame_.size() < expected_size_) return std::nullopt;
  const XimcCommandName name{static_cast<char>(frame_[0]), static_cast<char>(frame_[1]),
                             static_cast<char>(frame_[2]), static_cast<char>(frame_[3])};
  const std::span<const std::uint8_t> all(frame_);
  std::optional<XimcReply> out;
  if (expected_size_ == 4) {
    out = decode(name, {});
  } else {
    const auto payload = all.subspan(4, expected_size_ - 6);
    const auto crc = read_le<std::uint16_t>(all, expected_size_ - 2);
    out = crc == ximc_crc16(payload) ? decode(name, payload)
                                     : XimcReply{XimcReplyFault::kCrcMismatch};
  }
  frame_.clear();
  expected_size_ = 0;
  return out;
}

}  // namespace lf::hw
