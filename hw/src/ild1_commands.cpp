#include "lf/hw/ild1_commands.h"

#include <array>
#include <stdexcept>
#include <string>

namespace lf::hw {
namespace {

constexpr std::array<std::uint8_t, 4> kStartWord = {0x2B, 0x2B, 0x2B, 0x0D};   // "+++\r"
constexpr std::array<std::uint8_t, 4> kSensorId = {0x49, 0x4C, 0x44, 0x31};    // "ILD1"
constexpr std::array<std::uint8_t, 4> kConclusion = {0x20, 0x20, 0x0D, 0x0A};  // "  \r\n"
constexpr std::uint32_t kReplyBit = 0x80000000u;
constexpr std::uint32_t kErrorBit = 0x40000000u;

void append_word(Bytes& out, std::uint32_t word) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>(word >> shift));
  }
}

Bytes with_one_param(Ild1Command command, std::uint32_t value) {
  const std::uint32_t params[] = {value};
  return encode_ild1_command(command, params);
}

}  // namespace

Bytes encode_ild1_command(Ild1Command command, std::span<const std::uint32_t> params) {
  Bytes out;
  out.reserve(12 + 4 * params.size());
  for (const auto b : kStartWord) out.push_back(b);
  for (const auto b : kSensorId) out.push_back(b);
  const auto length = static_cast<std::uint32_t>(params.size() + 2);
  append_word(out, (static_cast<std::uint32_t>(command) << 16) | length);
  for (const std::uint32_t p : params) append_word(out, p);
  return out;
}

Bytes encode_ild1_set_averaging(Ild1AveragingType type, int count) {
  const bool ok = type == Ild1AveragingType::kMoving
                      ? (count >= 1 && count <= 128)
                      : (count == 3 || count == 5 || count == 7 || count == 9);
  if (!ok) {
    throw std::invalid_argument("optoNCDT: averaging count " + std::to_string(count) +
                                " not allowed (moving: 1..128, median: 3, 5, 7 or 9)");
  }
  const std::uint32_t params[] = {static_cast<std::uint32_t>(type),
                                  static_cast<std::uint32_t>(count)};
  return encode_ild1_command(Ild1Command::kSetAveraging, params);
}

Bytes encode_ild1_set_baudrate(Ild1Baud baud) {
  return with_one_param(Ild1Command::kSetBaudrate, static_cast<std::uint32_t>(baud));
}
Bytes encode_ild1_set_output_channel(Ild1OutputChannel channel) {
  return with_one_param(Ild1Command::kSetOutputChannel, static_cast<std::uint32_t>(channel));
}
Bytes encode_ild1_set_output_mode(Ild1OutputMode mode) {
  return with_one_param(Ild1Command::kSetOutputMode, static_cast<std::uint32_t>(mode));
}
Bytes encode_ild1_ascii_output(bool ascii) {
  return with_one_param(Ild1Command::kAsciiOutput, ascii ? 1u : 0u);
}

std::string_view to_string(Ild1ErrorCode code) {
  switch (code) {
    case Ild1ErrorCode::kCommandUnknown:
      return "command unknown";
    case Ild1ErrorCode::kIncorrectParameterValue:
      return "incorrect parameter value";
    case Ild1ErrorCode::kInvalidParameter:
      return "invalid parameter";
    case Ild1ErrorCode::kTimeout:
      return "timeout";
    case Ild1ErrorCode::kCommandFailed:
      return "command failed";
    case Ild1ErrorCode::kAveragingWarning:
      return "warning: averaging type/number";
    case Ild1ErrorCode::kUnrecognised:
      return "unrecognised error code";
  }
  return "unrecognised error code";
}

std::string_view to_string(Ild1ReplyFault fault) {
  switch (fault) {
    case Ild1ReplyFault::kNotAReply:
      return "command word without reply bit";
    case Ild1ReplyFault::kBadLength:
      return "package length out of range";
    case Ild1ReplyFault::kBadErrorLength:
      return "error reply with length other than 3";
    case Ild1ReplyFault::kBadConclusion:
      return "missing conclusion word";
  }
  return "unknown fault";
}

void Ild1ReplyParser::sync(std::uint8_t byte) {
  if (byte == kSensorId[matched_]) {
    if (++matched_ == kSensorId.size()) {
      state_ = State::kHeader;
      matched_ = 0;
      word_ = 0;
    }
    return;
  }
  skipped_bytes_ += matched_;  // a partial "ILD1" that did not continue
  if (byte == kSensorId[0]) {
    matched_ = 1;
  } else {
    matched_ = 0;
    ++skipped_bytes_;
  }
}

std::optional<Ild1ReplyItem> Ild1ReplyParser::fail(Ild1ReplyFault fault) {
  state_ = State::kSync;
  matched_ = 0;
  return fault;
}

std::optional<Ild1ReplyItem> Ild1ReplyParser::feed(std::uint8_t byte) {
  switch (state_) {
    case State::kSync:
      sync(byte);
      return std::nullopt;
    case State::kHeader: {
      word_ = (word_ << 8) | byte;
      if (++matched_ < 4) return std::nullopt;
      if (!(word_ & kReplyBit)) return fail(Ild1ReplyFault::kNotAReply);
      const auto length = static_cast<std::uint16_t>(word_ & 0xFFFFu);
      if (length < 2 || length > kMaxReplyWords) return fail(Ild1ReplyFault::kBadLength);
      const bool is_error = (word_ & kErrorBit) != 0;
      if (is_error && length != 3) return fail(Ild1ReplyFault::kBadErrorLength);
      reply_ = Ild1Reply{};
      reply_.command = static_cast<std::uint16_t>((word_ >> 16) & 0x3FFFu);
      if (is_error) reply_.error = Ild1ErrorCode::kUnrecognised;  // set from the data word
      data_words_ = static_cast<std::uint16_t>(length - 2);
      state_ = data_words_ > 0 ? State::kData : State::kConclusion;
      matched_ = 0;
      word_ = 0;
      return std::nullopt;
    }
    case State::kData:
      word_ = (word_ << 8) | byte;
      if (++matched_ % 4 == 0) {
        reply_.data.push_back(word_);
        word_ = 0;
        if (reply_.data.size() == data_words_) {
          state_ = State::kConclusion;
          matched_ = 0;
        }
      }
      return std::nullopt;
    case State::kConclusion:
      if (byte != kConclusion[matched_]) {
        auto fault = fail(Ild1ReplyFault::kBadConclusion);
        sync(byte);  // the offending byte may start the next frame
        return fault;
      }
      if (++matched_ < kConclusion.size()) return std::nullopt;
      state_ = State::kSync;
      matched_ = 0;
      if (reply_.error) {
        const std::uint32_t code = reply_.data.front();
        reply_.error = (code >= 1 && code <= 6) ? static_cast<Ild1ErrorCode>(code)
                                                : Ild1ErrorCode::kUnrecognised;
      }
      return std::move(reply_);
  }
  return std::nullopt;
}

}  // namespace lf::hw
