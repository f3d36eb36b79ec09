#pragma once
// An optoNCDT 1302 streaming its binary values on the master side of a pseudo-terminal, for
// tests: a constant raw value (the "constant distance" model) sent every period, with optional
// injected bytes (garbage, error codes) in between. Like the real sensor it never waits for the
// host: bytes that do not fit the pty buffer are dropped (the master is non-blocking).
// Command frames (ild1_commands.h) are acknowledged; DAT_OUT_OFF/ON stop and restart the stream,
// an unknown command gets error 1 and a SET_AV count outside 1..128 error 2.
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "lf/hw/pty_pair.h"

namespace lf::hw {

class Ild1302Emulator {
 public:
  /// Streams on `pty`'s master; `pty` must outlive the emulator.
  Ild1302Emulator(const PtyPair& pty, std::uint16_t raw, Duration period);
  ~Ild1302Emulator();
  Ild1302Emulator(const Ild1302Emulator&) = delete;
  Ild1302Emulator& operator=(const Ild1302Emulator&) = delete;

  void set_raw(std::uint16_t raw) { raw_ = raw; }
  /// Sent once, before the next value.
  void inject(const Bytes& bytes);
  /// From now on the line carries random bytes instead of values (a broken cable, a wrong baud
  /// rate): many of them still decode as plausible values.
  void set_garbage(bool garbage) { garbage_ = garbage; }
  /// Pulls the plug: stops sending and closes the emulator's master descriptor. Together with
  /// PtyPair::close_master() the driver's side hangs up.
  void unplug();
  std::uint64_t values_sent() const { return sent_; }
  bool streaming() const { return streaming_; }
  std::uint32_t averaging_count() const { return averaging_count_; }

 private:
  void run();
  void take_commands(Bytes& out);

  int fd_ = -1;  ///< non-blocking dup of the master
  Duration period_;
  std::atomic<std::uint16_t> raw_;
  std::atomic<std::uint64_t> sent_{0};
  std::mutex mutex_;
  Bytes injected_;
  Bytes commands_;  ///< received bytes not yet forming a whole command
  std::atomic<bool> streaming_{true};
  std::atomic<std::uint32_t> averaging_count_{1};
  std::atomic<bool> garbage_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace lf::hw
