// Transport: a driver-side PosixSerialPort on the slave of a pseudo-terminal, the master as the
// device. Checks binary transparency, timeouts and that termios settings reach the line (on
// Linux, tcgetattr on the master reports the slave's settings: drivers/tty/tty_ioctl.c).
#include <gtest/gtest.h>
#include <termios.h>

#include <chrono>
#include <stdexcept>

#include "lf/hw/posix_serial_port.h"
#include "lf/hw/pty_pair.h"

namespace lf::hw {
namespace {

using namespace std::chrono_literals;

Bytes read_exactly(SerialPort& port, std::size_t n) {
  Bytes out;
  std::uint8_t buf[256];
  while (out.size() < n) {
    const std::size_t got = port.read(std::span(buf, std::min(sizeof buf, n - out.size())), 1s);
    if (got == 0) break;
    out.insert(out.end(), buf, buf + got);
  }
  return out;
}

TEST(SerialTransport, EveryByteValuePassesBothWaysUnchanged) {
  PtyPair pty;
  PosixSerialPort host(pty.slave_path(), SerialConfig{115200, 1});
  auto device = pty.open_master();
  Bytes all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<std::uint8_t>(i);  // incl. CR, LF, XON, XOFF
  host.write(all);
  EXPECT_EQ(read_exactly(*device, all.size()), all);
  device->write(all);
  EXPECT_EQ(read_exactly(host, all.size()), all);
}

TEST(SerialTransport, ReadReturnsZeroAfterTheTimeout) {
  PtyPair pty;
  PosixSerialPort host(pty.slave_path(), SerialConfig{});
  std::uint8_t buf[4];
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(host.read(buf, 50ms), 0u);
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, 45ms);
  EXPECT_LT(waited, 1s);
}

TEST(SerialTransport, SettingsReachTheLine8N2At115200) {
  PtyPair pty;
  PosixSerialPort host(pty.slave_path(), SerialConfig{115200, 2});
  termios tio{};
  ASSERT_EQ(tcgetattr(pty.master_fd(), &tio), 0);
  EXPECT_EQ(cfgetospeed(&tio), static_cast<speed_t>(B115200));
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_NE(tio.c_cflag & CSTOPB, 0u);
  EXPECT_EQ(tio.c_cflag & PARENB, 0u);
  EXPECT_EQ(tio.c_iflag & (IXON | IXOFF), 0u);
  EXPECT_EQ(tio.c_lflag & (ICANON | ECHO), 0u);
}

TEST(SerialTransport, SettingsReachTheLine8N1At38400) {
  PtyPair pty;
  PosixSerialPort host(pty.slave_path(), SerialConfig{38400, 1});
  termios tio{};
  ASSERT_EQ(tcgetattr(pty.master_fd(), &tio), 0);
  EXPECT_EQ(cfgetispeed(&tio), static_cast<speed_t>(B38400));
  EXPECT_EQ(tio.c_cflag & CSTOPB, 0u);
}

TEST(SerialTransport, RejectsUnsupportedSettings) {
  PtyPair pty;
  EXPECT_THROW(PosixSerialPort(pty.slave_path(), SerialConfig{12345, 1}), std::invalid_argument);
  EXPECT_THROW(PosixSerialPort(pty.slave_path(), SerialConfig{9600, 3}), std::invalid_argument);
  EXPECT_THROW(PosixSerialPort("/nonexistent/tty", SerialConfig{}), std::system_error);
}

}  // namespace
}  // namespace lf::hw
