#pragma once
// A one-axis Zaber device speaking ASCII on the master side of a pseudo-terminal, for tests.
// Model: the axis moves towards its target at `maxspeed` microsteps/s (no acceleration). It
// answers move abs, move rel, get pos, set maxspeed and stop; anything else is rejected with
// BADCOMMAND and a wrong checksum with BADDATA. Replies carry a checksum.
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "lf/hw/serial_port.h"

namespace lf::hw {

class ZaberEmulator {
 public:
  ZaberEmulator(std::unique_ptr<SerialPort> port, std::int64_t start_position, int device = 1);
  ~ZaberEmulator();
  ZaberEmulator(const ZaberEmulator&) = delete;
  ZaberEmulator& operator=(const ZaberEmulator&) = delete;

  /// Every byte received so far, for inspecting what the driver sent.
  std::string received() const;
  std::int64_t target() const;
  /// Sets the warning flag shown in every reply (e.g. "FS" stalled).
  void set_warning_flag(const std::string& flag);

 private:
  void serve();
  std::string handle(std::string_view line);
  void advance();

  std::unique_ptr<SerialPort> port_;
  int device_;
  mutable std::mutex mutex_;
  std::string received_;
  std::string flag_ = "--";
  double position_;
  std::int64_t target_;
  double max_speed_ = 100000.0;
  std::chrono::steady_clock::time_point last_update_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lf::hw
