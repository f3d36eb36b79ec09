#pragma once
// Little-endian field packing for binary protocols (Standa XIMC is little-endian throughout:
// 8SMC5 manual, "Protocol description", p.210).
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "lf/hw/serial_port.h"

namespace lf::hw {

template <typename T>
void append_le(Bytes& out, T value) {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  auto u = static_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<std::uint8_t>(u & 0xFFu));
    u = static_cast<U>(u >> 4 >> 4);  // two shifts: no UB for 8-bit types
  }
}

/// Reads a T at `offset`; the caller guarantees the span is long enough.
template <typename T>
T read_le(std::span<const std::uint8_t> bytes, std::size_t offset) {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  U u = 0;
  for (std::size_t i = sizeof(T); i-- > 0;) {
    u = static_cast<U>((u << 4 << 4) | bytes[offset + i]);
  }
  return static_cast<T>(u);
}

}  // namespace lf::hw
