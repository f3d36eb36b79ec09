#pragma once
// optoNCDT 1302/1402 binary measurement stream (ILD1402 manual p.34-35; ILD1700 manual p.58,61):
// every value is two bytes, H then L, told apart by bit 7 (H = 1 D13..D7, L = 0 D6..D0). In the
// ILD1401-compatible 12-bit mode the thesis used, D13/D12 are 0 (ILD1402 manual p.35).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "lf/io/samples.h"

namespace lf::hw {

/// Why bytes of the value stream did not form a value.
enum class Ild1StreamFault : std::uint8_t {
  kHighWithoutLow = 0,  ///< an H byte followed by another H byte (the first H is dropped)
  kLowWithoutHigh = 1,  ///< an L byte with no H byte before it
};

/// One parser output: a raw value, or one dropped byte.
struct Ild1StreamItem {
  std::optional<std::uint16_t> raw;                          ///< set for a value
  Ild1StreamFault fault = Ild1StreamFault::kHighWithoutLow;  ///< meaningful when !raw
};

/// Splits the byte stream into values; resynchronises on the flag bit and never throws.
/// Invariant: 2 * values + faults == bytes fed, once flush() has been called.
class Ild1ValueParser {
 public:
  std::optional<Ild1StreamItem> feed(std::uint8_t byte);
  /// Reports a pending H byte at the end of the stream.
  std::optional<Ild1StreamItem> flush();

 private:
  std::optional<std::uint8_t> high_;
};

/// The two H/L bytes of a raw value (what the sensor, or an emulator, sends).
std::array<std::uint8_t, 2> encode_ild1_value(std::uint16_t raw);

enum class Ild1Resolution : std::uint8_t {
  k12Bit = 0,  ///< ILD1401 protocol (thesis): distance valid for raw 40..4055 (thesis §7.8.3)
  k14Bit = 1,  ///< native ILD1 protocol: 0..16368 measured, 16370.. error codes (ILD1402 p.31)
};

/// What a raw value means.
enum class Ild1Condition : std::uint8_t {
  kMeasured = 0,
  kOutOfRange = 1,      ///< 12-bit raw outside 40..4055
  kNoObject = 2,        ///< 16370
  kTooClose = 3,        ///< 16372: before the start of the measuring range
  kTooFar = 4,          ///< 16374: after the end of the measuring range
  kCannotEvaluate = 5,  ///< 16376
  kLaserOff = 6,        ///< 16378: external laser off
  kMovingTowards = 7,   ///< 16380
  kMovingAway = 8,      ///< 16382
  kInternalError = 9,   ///< 16383
  kUndefined = 10,      ///< a value no table defines (e.g. > 4095 in 12-bit mode): garbage
};

std::string_view to_string(Ild1Condition condition);
Ild1Condition classify_ild1_value(std::uint16_t raw, Ild1Resolution resolution);
/// The controller's view: no target for out-of-range returns, error for everything else.
DistanceStatus to_distance_status(Ild1Condition condition);

}  // namespace lf::hw
