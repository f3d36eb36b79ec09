#include "lf/hw/ximc_requests.h"

#include <stdexcept>
#include <string>

#include "lf/hw/byte_order.h"

namespace lf::hw {
namespace {

constexpr std::uint32_t kMaxSpeedStepsS = 100000;  // protocol.xi range of Speed

Bytes frame(std::string_view name, const Bytes& payload) {
  Bytes out;
  out.reserve(4 + payload.size() + 2);
  for (const char c : name.substr(0, 4)) out.push_back(static_cast<std::uint8_t>(c));
  if (payload.empty()) return out;
  for (const auto b : payload) out.push_back(b);
  append_le<std::uint16_t>(out, ximc_crc16(payload));
  return out;
}

Bytes position_payload(std::int32_t steps, std::int16_t microsteps) {
  Bytes p;
  append_le(p, steps);
  append_le(p, microsteps);
  p.resize(p.size() + 6, 0);  // reserved
  return p;
}

}  // namespace

std::uint16_t ximc_crc16(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (const auto b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ b);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 1u) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001u)
                       : static_cast<std::uint16_t>(crc >> 1);
    }
  }
  return crc;
}

Bytes encode_ximc_simple(std::string_view name) {
  static constexpr std::string_view kSimple[] = {"stop", "sstp", "home", "zero", "gpos",
                                                 "gets", "gmov", "gser", "gfwv"};
  for (const auto s : kSimple) {
    if (s == name) return frame(name, {});
  }
  throw std::invalid_argument("XIMC: '" + std::string(name) +
                              "' is not a payload-free command this driver knows");
}

Bytes encode_ximc_move(std::int32_t position_steps, std::int16_t microsteps) {
  return frame("move", position_payload(position_steps, microsteps));
}

Bytes encode_ximc_movr(std::int32_t delta_steps, std::int16_t delta_microsteps) {
  return frame("movr", position_payload(delta_steps, delta_microsteps));
}

Bytes ximc_move_settings_payload(const XimcMoveSettings& s) {
  Bytes p;
  append_le(p, s.speed_steps_s);
  append_le(p, s.speed_microsteps_s);
  append_le(p, s.accel_steps_s2);
  append_le(p, s.decel_steps_s2);
  append_le(p, s.antiplay_speed_steps_s);
  append_le(p, s.antiplay_speed_microsteps_s);
  append_le(p, s.move_flags);
  p.resize(p.size() + 9, 0);  // reserved
  return p;
}

Bytes encode_ximc_smov(const XimcMoveSettings& settings) {
  if (settings.speed_steps_s > kMaxSpeedStepsS) {
    throw std::invalid_argument("XIMC: speed " + std::to_string(settings.speed_steps_s) +
                                " steps/s is above the controller maximum of 100000");
  }
  return frame("smov", ximc_move_settings_payload(settings));
}

}  // namespace lf::hw
