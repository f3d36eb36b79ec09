#pragma once
// The byte transport every device driver talks through: a real tty, or one end of a
// pseudo-terminal pair in tests.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "lf/io/time.h"

namespace lf::hw {

using Bytes = std::vector<std::uint8_t>;

/// The other end is gone (USB adapter unplugged, pseudo-terminal master closed): no later read
/// or write can succeed, so callers stop instead of retrying.
class PortClosed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A bidirectional byte stream. Implementations throw std::system_error on I/O failure.
class SerialPort {
 public:
  virtual ~SerialPort() = default;
  /// Reads what is available into `buffer`, waiting at most `timeout` for the first byte.
  /// Returns the number of bytes read; 0 means the timeout passed with nothing received.
  /// Throws PortClosed when the other end has hung up.
  virtual std::size_t read(std::span<std::uint8_t> buffer, Duration timeout) = 0;
  /// Writes all of `bytes` (blocking until the kernel has taken them).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
};

}  // namespace lf::hw
