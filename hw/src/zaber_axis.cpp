#include "lf/hw/zaber_axis.h"

#include <charconv>
#include <chrono>

namespace lf::hw {

ZaberAxis::ZaberAxis(SerialPort& port, const ZaberAxisConfig& config, Clock clock)
    : port_(port),
      config_(config),
      range_(config.min_counts, config.max_counts),
      clock_(std::move(clock)) {}

std::optional<ZaberReply> ZaberAxis::exchange(std::string_view command) {
  const std::string line = encode_zaber_command(config_.device, config_.device_axis, command);
  port_.write(std::span(reinterpret_cast<const std::uint8_t*>(line.data()), line.size()));
  const auto deadline = std::chrono::steady_clock::now() + config_.reply_timeout;
  std::uint8_t byte = 0;
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= Duration::zero()) break;
    if (port_.read(std::span(&byte, 1), std::chrono::duration_cast<Duration>(left)) == 0) break;
    const auto message = parser_.feed(byte);
    if (!message) continue;
    if (const auto* reply = std::get_if<ZaberReply>(&*message)) {
      if (reply->device != config_.device || reply->axis != config_.device_axis) continue;
      last_flag_ = reply->warning_flag;
      link_status_ = reply->accepted ? ZaberLinkStatus::kOk : ZaberLinkStatus::kRejected;
      return *reply;
    }
    if (std::holds_alternative<ZaberLineFault>(*message)) link_status_ = ZaberLinkStatus::kBadReply;
    // info and alert lines are not the reply; keep reading
  }
  link_status_ = ZaberLinkStatus::kNoReply;
  parser_ = ZaberLineParser{};
  return std::nullopt;
}

void ZaberAxis::move_to(std::int64_t target_counts) {
  const ClampResult c = range_.clamp(target_counts);
  if (c.clamped) clamped_.push_back(c);
  exchange("move abs " + std::to_string(c.target_counts));
}

void ZaberAxis::command(const AxisCommand& command, Time /*now*/) {
  switch (command.kind) {
    case AxisCommand::Kind::kMoveAbsolute:
      move_to(command.value);
      break;
    case AxisCommand::Kind::kMoveRelative: {
      if (!last_position_) {
        const auto reply = exchange("get pos");
        std::int64_t pos = 0;
        if (!reply || !reply->accepted ||
            std::from_chars(reply->data.data(), reply->data.data() + reply->data.size(), pos).ec !=
                std::errc{}) {
          return;  // no position, no move: never guess a target
        }
        last_position_ = pos;
      }
      move_to(*last_position_ + command.value);
      break;
    }
    case AxisCommand::Kind::kSetSpeed:
      exchange("set maxspeed " + std::to_string(command.value < 0 ? 0 : command.value));
      break;
    case AxisCommand::Kind::kStop:
      exchange("stop");
      break;
  }
}

void ZaberAxis::report(Time /*now*/, Inbox& inbox) {
  AxisState state;
  state.axis = config_.axis;
  const auto reply = exchange("get pos");
  state.t_sample = clock_();
  std::int64_t pos = 0;
  const bool parsed =
      reply && reply->accepted &&
      std::from_chars(reply->data.data(), reply->data.data() + reply->data.size(), pos).ec ==
          std::errc{};
  if (parsed) {
    last_position_ = pos;
    state.position_counts = pos;
    state.moving = reply->busy;
    // A fault flag (F*) stops the axis; "unexpected limit" (WL) is a limit we cannot place.
    state.fault = reply->severity == ZaberFlagSeverity::kFault;
  } else {
    if (reply) link_status_ = ZaberLinkStatus::kBadReply;
    state.position_counts = last_position_.value_or(0);
    state.fault = true;
  }
  inbox.push(Input{state});
}

}  // namespace lf::hw
