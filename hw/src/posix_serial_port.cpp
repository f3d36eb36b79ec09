#include "lf/hw/posix_serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace lf::hw {
namespace {

[[noreturn]] void throw_errno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

speed_t speed_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      throw std::invalid_argument("serial: unsupported baud rate " + std::to_string(baud) +
                                  " (use 9600, 19200, 38400, 57600, 115200, 230400, 460800 or "
                                  "921600)");
  }
}

}  // namespace

void configure_raw_tty(int fd, const SerialConfig& config) {
  if (config.stop_bits != 1 && config.stop_bits != 2) {
    throw std::invalid_argument("serial: stop bits must be 1 or 2, not " +
                                std::to_string(config.stop_bits));
  }
  const speed_t speed = speed_constant(config.baud);
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) throw_errno("serial: tcgetattr");
  cfmakeraw(&tio);  // no echo, no CR/LF rewriting, no signals: binary transparent
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  if (config.stop_bits == 2) tio.c_cflag |= CSTOPB;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  // Timeouts are done with poll(); read() returns whatever is there.
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, speed) != 0 || cfsetospeed(&tio, speed) != 0) {
    throw_errno("serial: cfsetspeed");
  }
  if (tcsetattr(fd, TCSANOW, &tio) != 0) throw_errno("serial: tcsetattr");
}

PosixSerialPort::PosixSerialPort(const std::string& path, const SerialConfig& config) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw_errno("serial: cannot open " + path);
  try {
    configure_raw_tty(fd_, config);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

PosixSerialPort::PosixSerialPort(int owned_fd) : fd_(owned_fd) {
  if (fd_ < 0) throw std::invalid_argument("serial: invalid file descriptor");
}

PosixSerialPort::~PosixSerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t PosixSerialPort::read(std::span<std::uint8_t> buffer, Duration timeout) {
  if (buffer.empty()) return 0;
  pollfd pfd{fd_, POLLIN, 0};
  const auto timeout_ms = std::chrono::ceil<std::chrono::milliseconds>(timeout).count();
  for (;;) {
    const int ready = ::poll(&pfd, 1, static_cast<int>(timeout_ms < 0 ? 0 : timeout_ms));
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw_errno("serial: poll");
    }
    if (ready == 0) return 0;
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      // A tty whose other end went away (pty master closed, USB serial unplugged) reads EIO.
      if (errno == EIO) throw PortClosed("serial: the device hung up (input/output error)");
      throw_errno("serial: read");
    }
    // poll() said readable but there is nothing: end of file, the line has hung up. Without
    // this a dead port would look like a quiet one forever.
    if (n == 0) throw PortClosed("serial: the device hung up (end of file)");
    return static_cast<std::size_t>(n);
  }
}

void PosixSerialPort::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      if (errno == EIO) throw PortClosed("serial: the device hung up (input/output error)");
      throw_errno("serial: write");
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace lf::hw
