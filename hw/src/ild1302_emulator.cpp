#include "lf/hw/ild1302_emulator.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <random>
#include <system_error>

#include "lf/hw/ild1_commands.h"
#include "lf/hw/ild1_value_stream.h"

namespace lf::hw {

Ild1302Emulator::Ild1302Emulator(const PtyPair& pty, std::uint16_t raw, Duration period)
    : period_(period), raw_(raw) {
  fd_ = ::fcntl(pty.master_fd(), F_DUPFD_CLOEXEC, 0);
  if (fd_ < 0 || ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK) != 0) {
    throw std::system_error(errno, std::generic_category(), "ILD1302 emulator: master fd");
  }
  thread_ = std::thread([this] { run(); });
}

Ild1302Emulator::~Ild1302Emulator() { unplug(); }

void Ild1302Emulator::unplug() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Ild1302Emulator::inject(const Bytes& bytes) {
  std::lock_guard lock(mutex_);
  injected_.insert(injected_.end(), bytes.begin(), bytes.end());
}

void Ild1302Emulator::take_commands(Bytes& out) {
  std::uint8_t buf[256];
  const ssize_t n = ::read(fd_, buf, sizeof buf);
  if (n > 0) commands_.insert(commands_.end(), buf, buf + n);
  static constexpr std::uint8_t kStart[] = {0x2B, 0x2B, 0x2B, 0x0D, 0x49, 0x4C, 0x44, 0x31};
  for (;;) {
    // Drop bytes until a start word + "ILD1" (ILD1402 p.43), then wait for a whole frame.
    std::size_t at = 0;
    while (at + 8 <= commands_.size() && !std::equal(kStart, kStart + 8, commands_.begin() + at)) {
      ++at;
    }
    commands_.erase(commands_.begin(), commands_.begin() + static_cast<std::ptrdiff_t>(at));
    if (commands_.size() < 12) return;
    const auto code = static_cast<std::uint16_t>((commands_[8] << 8) | commands_[9]);
    const std::size_t words = static_cast<std::size_t>((commands_[10] << 8) | commands_[11]);
    const std::size_t size = 12 + 4 * (words >= 2 ? words - 2 : 0);
    if (commands_.size() < size) return;
    auto param = [&](std::size_t k) {
      const std::size_t o = 12 + 4 * k;
      return static_cast<std::uint32_t>(commands_[o] << 24 | commands_[o + 1] << 16 |
                                        commands_[o + 2] << 8 | commands_[o + 3]);
    };
    std::uint32_t error = 0;
    switch (static_cast<Ild1Command>(code)) {
      case Ild1Command::kDataOutputOff:
        streaming_ = false;
        break;
      case Ild1Command::kDataOutputOn:
        streaming_ = true;
        break;
      case Ild1Command::kSetAveraging:
        if (words != 4 || param(1) < 1 || param(1) > 128) {
          error = 2;
        } else {
          averaging_count_ = param(1);
        }
        break;
      case Ild1Command::kGetInfo:
      case Ild1Command::kSetOutputChannel:
      case Ild1Command::kSetOutputMode:
      case Ild1Command::kSetBaudrate:
      case Ild1Command::kLaserOff:
      case Ild1Command::kLaserOn:
      case Ild1Command::kAsciiOutput:
        break;
      default:
        error = 1;
        break;
    }
    commands_.erase(commands_.begin(), commands_.begin() + static_cast<std::ptrdiff_t>(size));
    // Reply: "ILD1", cmd | 0x8000 (| 0x4000 on error), length, [code], "  \r\n" (§1.2.3).
    const std::uint16_t flags = error ? 0xC000 : 0x8000;
    const std::uint16_t length = error ? 3 : 2;
    const std::uint8_t reply[] = {0x49,
                                  0x4C,
                                  0x44,
                                  0x31,
                                  static_cast<std::uint8_t>((code | flags) >> 8),
                                  static_cast<std::uint8_t>(code & 0xFF),
                                  0x00,
                                  static_cast<std::uint8_t>(length)};
    out.insert(out.end(), reply, reply + 8);
    if (error) out.insert(out.end(), {0x00, 0x00, 0x00, static_cast<std::uint8_t>(error)});
    out.insert(out.end(), {0x20, 0x20, 0x0D, 0x0A});
  }
}

void Ild1302Emulator::run() {
  auto next = std::chrono::steady_clock::now();
  std::mt19937 noise(1302);  // fixed seed: a test sees the same garbage every run
  while (!stop_) {
    Bytes out;
    {
      std::lock_guard lock(mutex_);
      out.swap(injected_);
    }
    take_commands(out);
    if (garbage_) {
      out.push_back(static_cast<std::uint8_t>(noise()));
      out.push_back(static_cast<std::uint8_t>(noise()));
    } else if (streaming_) {
      const auto pair = encode_ild1_value(raw_);
      out.push_back(pair[0]);
      out.push_back(pair[1]);
    }
    if (!out.empty())
      (void)!::write(fd_, out.data(), out.size());  // a full buffer drops bytes, as on a real line
    if (streaming_) ++sent_;
    next += period_;
    std::this_thread::sleep_until(next);
  }
}

}  // namespace lf::hw
