#pragma once
// SerialPort over a POSIX file descriptor: a tty configured raw with termios, or an already
// open descriptor (the master side of a pseudo-terminal).
#include <string>

#include "lf/hw/serial_port.h"

namespace lf::hw {

/// Line settings. Always 8 data bits, no parity, no flow control: every protocol here is
/// binary-transparent (XON/XOFF would eat 0x11/0x13 bytes of a value stream).
struct SerialConfig {
  int baud = 115200;  ///< one of the standard rates 9600..921600
  int stop_bits = 1;  ///< 1 (8N1: optoNCDT, Zaber) or 2 (8N2: Standa XIMC)
};

class PosixSerialPort final : public SerialPort {
 public:
  /// Opens `path` (e.g. /dev/ttyUSB0) and sets it raw with `config`. Throws on failure or on
  /// an unsupported baud rate / stop-bit count.
  PosixSerialPort(const std::string& path, const SerialConfig& config);
  /// Takes ownership of an open descriptor without touching its termios settings.
  explicit PosixSerialPort(int owned_fd);
  ~PosixSerialPort() override;
  PosixSerialPort(const PosixSerialPort&) = delete;
  PosixSerialPort& operator=(const PosixSerialPort&) = delete;

  std::size_t read(std::span<std::uint8_t> buffer, Duration timeout) override;
  void write(std::span<const std::uint8_t> bytes) override;
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// Applies raw mode with `config` to an open tty descriptor (throws on failure).
void configure_raw_tty(int fd, const SerialConfig& config);

}  // namespace lf::hw
