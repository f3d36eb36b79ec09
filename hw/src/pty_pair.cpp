#include "lf/hw/pty_pair.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace lf::hw {
namespace {

[[noreturn]] void throw_errno(const char* what) {
  throw std::system_error(errno, std::generic_category(), what);
}

}  // namespace

PtyPair::PtyPair() {
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_fd_ < 0) throw_errno("pty: posix_openpt");
  try {
    if (::grantpt(master_fd_) != 0) throw_errno("pty: grantpt");
    if (::unlockpt(master_fd_) != 0) throw_errno("pty: unlockpt");
    char name[128];
    if (::ptsname_r(master_fd_, name, sizeof name) != 0) throw_errno("pty: ptsname");
    slave_path_ = name;
    slave_hold_fd_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (slave_hold_fd_ < 0) throw_errno("pty: open slave");
    // Raw from the start, so bytes the emulator writes before the driver opens are not
    // line-edited; the driver sets its own baud/stop bits on open.
    configure_raw_tty(slave_hold_fd_, SerialConfig{});
  } catch (...) {
    if (slave_hold_fd_ >= 0) ::close(slave_hold_fd_);
    ::close(master_fd_);
    throw;
  }
}

PtyPair::~PtyPair() {
  if (slave_hold_fd_ >= 0) ::close(slave_hold_fd_);
  if (master_fd_ >= 0) ::close(master_fd_);
}

void PtyPair::close_master() {
  if (master_fd_ >= 0) ::close(master_fd_);
  master_fd_ = -1;
}

std::unique_ptr<PosixSerialPort> PtyPair::open_master() const {
  const int fd = ::fcntl(master_fd_, F_DUPFD_CLOEXEC, 0);
  if (fd < 0) throw_errno("pty: dup master");
  return std::make_unique<PosixSerialPort>(fd);
}

}  // namespace lf::hw
