#pragma once
// A Standa 8SMC4/5 controller speaking XIMC on the master side of a pseudo-terminal, for tests.
// Model: one stepper that moves towards its target at the set speed (no acceleration), full
// steps only. It answers move, movr, stop, sstp, smov, gmov, gpos, gets, gser; unknown commands
// get errc and payload CRC errors get errd (8SMC5 manual p.209).
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "lf/hw/posix_serial_port.h"
#include "lf/hw/stage_world.h"
#include "lf/hw/ximc_requests.h"

namespace lf::hw {

class XimcEmulator {
 public:
  /// Serves `port` on a thread until destruction.
  XimcEmulator(std::unique_ptr<SerialPort> port, std::int32_t start_position_steps,
               std::uint32_t serial = 4027);
  /// Serves `port` with `world` as the stage (moves, stops and speeds go to it, gets/gpos read
  /// it); `world` must outlive the emulator.
  XimcEmulator(std::unique_ptr<SerialPort> port, StageWorld& world, std::uint32_t serial = 4027);
  ~XimcEmulator();
  XimcEmulator(const XimcEmulator&) = delete;
  XimcEmulator& operator=(const XimcEmulator&) = delete;

  /// Every byte received so far, for inspecting what the driver sent.
  Bytes received() const;
  std::int32_t target_steps() const;
  std::int32_t position_steps() const;
  /// True while the stage is moving (the built-in model or the world).
  bool moving() const;
  /// false: requests are still carried out but no reply goes back (a controller whose USB link
  /// stalls, as the host sees it: timeouts).
  void set_replying(bool replying) { replying_ = replying; }
  /// Closes a limit switch in every status reply from now on (gets GPIO flags).
  void set_limit_switch(bool low, bool high) {
    forced_limit_low_ = low;
    forced_limit_high_ = high;
  }

 private:
  void serve();
  void handle(const Bytes& request);
  void advance();  // moves the model to now (caller holds mutex_)
  void reply(std::string_view name, const Bytes& payload);

  std::unique_ptr<SerialPort> port_;
  StageWorld* world_ = nullptr;  ///< null: the built-in stepper below
  std::uint32_t serial_;
  std::atomic<bool> replying_{true};
  std::atomic<bool> forced_limit_low_{false}, forced_limit_high_{false};
  mutable std::mutex mutex_;
  Bytes received_;
  double position_steps_;
  std::int32_t target_steps_;
  XimcMoveSettings settings_;
  std::chrono::steady_clock::time_point last_update_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lf::hw
