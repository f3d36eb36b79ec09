#include "lf/hw/ild1_value_stream.h"

namespace lf::hw {
namespace {

constexpr std::uint8_t kFlagBit = 0x80;              // set in H bytes, clear in L bytes
constexpr std::uint16_t kLast14BitMeasured = 16368;  // end of the EMR back-up band

}  // namespace

std::optional<Ild1StreamItem> Ild1ValueParser::feed(std::uint8_t byte) {
  if (byte & kFlagBit) {
    const auto previous = high_;
    high_ = byte;
    if (previous) return Ild1StreamItem{std::nullopt, Ild1StreamFault::kHighWithoutLow};
    return std::nullopt;
  }
  if (!high_) return Ild1StreamItem{std::nullopt, Ild1StreamFault::kLowWithoutHigh};
  const auto raw = static_cast<std::uint16_t>(((*high_ & 0x7F) << 7) | (byte & 0x7F));
  high_.reset();
  return Ild1StreamItem{raw, Ild1StreamFault::kHighWithoutLow};
}

std::optional<Ild1StreamItem> Ild1ValueParser::flush() {
  if (!high_) return std::nullopt;
  high_.reset();
  return Ild1StreamItem{std::nullopt, Ild1StreamFault::kHighWithoutLow};
}

std::array<std::uint8_t, 2> encode_ild1_value(std::uint16_t raw) {
  return {static_cast<std::uint8_t>(kFlagBit | ((raw >> 7) & 0x7F)),
          static_cast<std::uint8_t>(raw & 0x7F)};
}

std::string_view to_string(Ild1Condition condition) {
  switch (condition) {
    case Ild1Condition::kMeasured:
      return "measured";
    case Ild1Condition::kOutOfRange:
      return "out of range";
    case Ild1Condition::kNoObject:
      return "no object detectable";
    case Ild1Condition::kTooClose:
      return "too close";
    case Ild1Condition::kTooFar:
      return "too far";
    case Ild1Condition::kCannotEvaluate:
      return "object cannot be evaluated";
    case Ild1Condition::kLaserOff:
      return "external laser off";
    case Ild1Condition::kMovingTowards:
      return "object moving towards sensor";
    case Ild1Condition::kMovingAway:
      return "object moving away from sensor";
    case Ild1Condition::kInternalError:
      return "internal error";
    case Ild1Condition::kUndefined:
      return "undefined value";
  }
  return "undefined value";
}

Ild1Condition classify_ild1_value(std::uint16_t raw, Ild1Resolution resolution) {
  if (resolution == Ild1Resolution::k12Bit) {
    // Thesis §7.8.3: valid raw 40..4055; D13/D12 are always 0 in this mode (ILD1402 p.35).
    if (raw > 4095) return Ild1Condition::kUndefined;
    if (raw < 40 || raw > 4055) return Ild1Condition::kOutOfRange;
    return Ild1Condition::kMeasured;
  }
  if (raw <= kLast14BitMeasured) return Ild1Condition::kMeasured;
  // Error codes in the stream (docs/protocols.md §1.2.6, from the 1302 and 1402 drivers).
  switch (raw) {
    case 16370:
      return Ild1Condition::kNoObject;
    case 16372:
      return Ild1Condition::kTooClose;
    case 16374:
      return Ild1Condition::kTooFar;
    case 16376:
      return Ild1Condition::kCannotEvaluate;
    case 16378:
      return Ild1Condition::kLaserOff;
    case 16380:
      return Ild1Condition::kMovingTowards;
    case 16382:
      return Ild1Condition::kMovingAway;
    case 16383:
      return Ild1Condition::kInternalError;
    default:
      return Ild1Condition::kUndefined;
  }
}

DistanceStatus to_distance_status(Ild1Condition condition) {
  switch (condition) {
    case Ild1Condition::kMeasured:
      return DistanceStatus::kValid;
    case Ild1Condition::kOutOfRange:
    case Ild1Condition::kNoObject:
    case Ild1Condition::kTooClose:
    case Ild1Condition::kTooFar:
      return DistanceStatus::kNoTarget;
    case Ild1Condition::kCannotEvaluate:
    case Ild1Condition::kLaserOff:
    case Ild1Condition::kMovingTowards:
    case Ild1Condition::kMovingAway:
    case Ild1Condition::kInternalError:
    case Ild1Condition::kUndefined:
      return DistanceStatus::kError;
  }
  return DistanceStatus::kError;
}

}  // namespace lf::hw
