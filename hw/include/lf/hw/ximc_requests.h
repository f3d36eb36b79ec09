#pragma once
// Standa 8SMC4/8SMC5 XIMC binary protocol, host -> controller (8SMC5 manual p.209-210; field
// layouts from libximc protocol.xi, restated in docs/protocols.md §2.2). A request is a 4-letter
// ASCII command, then the little-endian payload and a CRC-16/MODBUS of the payload only;
// requests without payload are the 4 letters alone. Line: 115200 baud, 8N2.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "lf/hw/serial_port.h"

namespace lf::hw {

/// CRC-16/MODBUS: init 0xFFFF, reflected polynomial 0xA001, no final xor.
std::uint16_t ximc_crc16(std::span<const std::uint8_t> bytes);

using XimcCommandName = std::array<char, 4>;
constexpr XimcCommandName ximc_name(std::string_view s) { return {s[0], s[1], s[2], s[3]}; }

/// Speed profile (`smov`/`gmov` payload). Steps/s and steps/s^2 in full steps.
struct XimcMoveSettings {
  std::uint32_t speed_steps_s = 0;  ///< 0..100000
  std::uint8_t speed_microsteps_s = 0;
  std::uint16_t accel_steps_s2 = 0;
  std::uint16_t decel_steps_s2 = 0;
  std::uint32_t antiplay_speed_steps_s = 0;
  std::uint8_t antiplay_speed_microsteps_s = 0;
  std::uint8_t move_flags = 0;
  friend bool operator==(const XimcMoveSettings&, const XimcMoveSettings&) = default;
};

/// A payload-free command: stop, sstp (soft stop), home, zero, gpos, gets, gmov, gser, gfwv.
/// Throws std::invalid_argument for a name that needs a payload or is unknown.
Bytes encode_ximc_simple(std::string_view name);
/// Absolute move to `position_steps` + `microsteps` (18 bytes).
Bytes encode_ximc_move(std::int32_t position_steps, std::int16_t microsteps = 0);
/// Relative move by `delta_steps` + `delta_microsteps` (18 bytes).
Bytes encode_ximc_movr(std::int32_t delta_steps, std::int16_t delta_microsteps = 0);
/// Sets the speed profile (30 bytes); throws when speed_steps_s exceeds 100000.
Bytes encode_ximc_smov(const XimcMoveSettings& settings);
/// The 24-byte payload of `smov`/`gmov`.
Bytes ximc_move_settings_payload(const XimcMoveSettings& settings);

}  // namespace lf::hw
