#pragma once
// A pseudo-terminal pair for tests and emulators: the driver opens slave_path() exactly as it
// would open /dev/ttyUSB0; the emulator reads and writes the master.
#include <memory>
#include <string>

#include "lf/hw/posix_serial_port.h"

namespace lf::hw {

class PtyPair {
 public:
  /// Creates the pair (posix_openpt, grantpt, unlockpt, ptsname); throws on failure.
  PtyPair();
  ~PtyPair();
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  int master_fd() const { return master_fd_; }
  /// The master side as a SerialPort (the pair keeps no reference; the port owns a dup).
  std::unique_ptr<PosixSerialPort> open_master() const;
  /// Closes the pair's own master descriptor: once every dup of it is closed too, the slave side
  /// hangs up (reads and writes fail) exactly as when a USB adapter is pulled.
  void close_master();

 private:
  int master_fd_ = -1;
  int slave_hold_fd_ = -1;  ///< keeps the slave open so master reads never see EIO (hang-up)
  std::string slave_path_;
};

}  // namespace lf::hw
