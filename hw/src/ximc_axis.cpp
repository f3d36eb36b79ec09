#include "lf/hw/ximc_axis.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace lf::hw {

XimcAxis::XimcAxis(SerialPort& port, const XimcAxisConfig& config, Clock clock)
    : port_(port),
      config_(config),
      range_(config.min_counts, config.max_counts),
      clock_(std::move(clock)) {
  if (config.min_counts < std::numeric_limits<std::int32_t>::min() ||
      config.max_counts > std::numeric_limits<std::int32_t>::max()) {
    throw std::invalid_argument("XIMC axis: safe range must fit the controller's int32 position");
  }
}

std::optional<XimcReply> XimcAxis::exchange(const Bytes& request) {
  port_.write(request);
  const auto deadline = std::chrono::steady_clock::now() + config_.reply_timeout;
  std::uint8_t buf[64];
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= Duration::zero()) break;
    // One byte at a time: never swallow bytes of a later reply.
    const std::size_t n = port_.read(std::span(buf, 1), std::chrono::duration_cast<Duration>(left));
    if (n == 0) break;
    if (auto reply = parser_.feed(buf[0])) return reply;
  }
  link_status_ = XimcLinkStatus::kNoReply;
  parser_ = XimcReplyParser{};
  return std::nullopt;
}

bool XimcAxis::expect_ack(const Bytes& request, std::string_view name) {
  const auto reply = exchange(request);
  if (!reply) return false;
  if (const auto* ack = std::get_if<XimcAck>(&*reply); ack && ack->command == ximc_name(name)) {
    link_status_ = XimcLinkStatus::kOk;
    return true;
  }
  link_status_ = std::holds_alternative<XimcError>(*reply) ? XimcLinkStatus::kDeviceError
                                                           : XimcLinkStatus::kBadReply;
  return false;
}

void XimcAxis::move_to(std::int64_t target_counts) {
  const ClampResult c = range_.clamp(target_counts);
  if (c.clamped) clamped_.push_back(c);
  expect_ack(encode_ximc_move(static_cast<std::int32_t>(c.target_counts)), "move");
}

void XimcAxis::command(const AxisCommand& command, Time /*now*/) {
  switch (command.kind) {
    case AxisCommand::Kind::kMoveAbsolute:
      move_to(command.value);
      break;
    case AxisCommand::Kind::kMoveRelative: {
      if (!last_position_) {
        const auto reply = exchange(encode_ximc_simple("gpos"));
        const auto* pos = reply ? std::get_if<XimcPosition>(&*reply) : nullptr;
        if (!pos) {
          if (reply) link_status_ = XimcLinkStatus::kBadReply;
          return;  // no position, no move: never guess a target
        }
        last_position_ = pos->position_steps;
      }
      move_to(*last_position_ + command.value);
      break;
    }
    case AxisCommand::Kind::kSetSpeed: {
      XimcMoveSettings s;
      s.speed_steps_s =
          static_cast<std::uint32_t>(std::clamp<std::int64_t>(command.value, 0, 100000));
      s.accel_steps_s2 = config_.accel_steps_s2;
      s.decel_steps_s2 = config_.decel_steps_s2;
      expect_ack(encode_ximc_smov(s), "smov");
      break;
    }
    case AxisCommand::Kind::kStop:
      // The soft stop, at the deceleration set with smov: the controller places a pause's stop
      // and measures the Z deceleration (z-velocity calibration) from the run-on of a stop, as
      // the twin's stages stop. XIMC `stop` would halt the motor at once (libximc API:
      // command_stop "immediately stop the engine", command_sstp "soft stop engine, the motor
      // stops with deceleration speed"): no run-on, a kick to the 25 kg camera on Z.
      expect_ack(encode_ximc_simple("sstp"), "sstp");
      break;
  }
}

void XimcAxis::report(Time /*now*/, Inbox& inbox) {
  AxisState state;
  state.axis = config_.axis;
  const auto reply = exchange(encode_ximc_simple("gets"));
  state.t_sample = clock_();
  const auto* s = reply ? std::get_if<XimcStatus>(&*reply) : nullptr;
  if (s) {
    link_status_ = XimcLinkStatus::kOk;
    last_position_ = s->position_steps;
    state.position_counts = s->position_steps;
    state.moving = s->busy();
    // protocol.xi GPIOFlags: right limit 0x1 (high counts), left limit 0x2 (low counts).
    state.limit_high = s->right_limit();
    state.limit_low = s->left_limit();
    state.fault = s->alarm() || s->last_command_failed();
  } else {
    if (reply) {
      link_status_ = std::holds_alternative<XimcError>(*reply) ? XimcLinkStatus::kDeviceError
                                                               : XimcLinkStatus::kBadReply;
    }
    state.position_counts = last_position_.value_or(0);
    state.fault = true;
  }
  inbox.push(Input{state});
}

}  // namespace lf::hw
