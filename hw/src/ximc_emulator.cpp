#include "lf/hw/ximc_emulator.h"

#include <cmath>
#include <optional>

#include "lf/hw/byte_order.h"

namespace lf::hw {
namespace {

/// Request payload sizes (protocol.xi request sizes minus the 4-letter name and the CRC).
std::optional<std::size_t> request_payload_size(std::string_view name) {
  if (name == "move" || name == "movr") return 12;
  if (name == "smov") return 24;
  for (const std::string_view s : {"stop", "sstp", "gpos", "gets", "gmov", "gser", "zero"}) {
    if (s == name) return 0;
  }
  return std::nullopt;
}

}  // namespace

XimcEmulator::XimcEmulator(std::unique_ptr<SerialPort> port, std::int32_t start_position_steps,
                           std::uint32_t serial)
    : port_(std::move(port)),
      serial_(serial),
      position_steps_(start_position_steps),
      target_steps_(start_position_steps),
      last_update_(std::chrono::steady_clock::now()) {
  settings_.speed_steps_s = 1000;
  thread_ = std::thread([this] { serve(); });
}

XimcEmulator::XimcEmulator(std::unique_ptr<SerialPort> port, StageWorld& world,
                           std::uint32_t serial)
    : port_(std::move(port)),
      world_(&world),
      serial_(serial),
      position_steps_(0),
      target_steps_(0),
      last_update_(std::chrono::steady_clock::now()) {
  settings_.speed_steps_s = 1000;
  thread_ = std::thread([this] { serve(); });
}

XimcEmulator::~XimcEmulator() {
  stop_ = true;
  thread_.join();
}

Bytes XimcEmulator::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}
std::int32_t XimcEmulator::target_steps() const {
  std::lock_guard lock(mutex_);
  return target_steps_;
}
std::int32_t XimcEmulator::position_steps() const {
  if (world_) return static_cast<std::int32_t>(world_->read().position_counts);
  std::lock_guard lock(mutex_);
  return static_cast<std::int32_t>(std::lround(position_steps_));
}
bool XimcEmulator::moving() const {
  if (world_) return world_->read().moving;
  std::lock_guard lock(mutex_);
  return std::lround(position_steps_) != target_steps_;
}

void XimcEmulator::advance() {
  const auto now = std::chrono::steady_clock::now();
  const double dt_s = std::chrono::duration<double>(now - last_update_).count();
  last_update_ = now;
  const double step = static_cast<double>(settings_.speed_steps_s) * dt_s;
  const double gap = target_steps_ - position_steps_;
  position_steps_ =
      std::abs(gap) <= step ? target_steps_ : position_steps_ + std::copysign(step, gap);
}

void XimcEmulator::reply(std::string_view name, const Bytes& payload) {
  Bytes out(name.begin(), name.end());
  if (!payload.empty()) {
    for (const auto b : payload) out.push_back(b);
    append_le<std::uint16_t>(out, ximc_crc16(payload));
  }
  if (replying_) port_->write(out);
}

void XimcEmulator::serve() {
  Bytes pending;
  std::uint8_t buf[256];
  while (!stop_) {
    const std::size_t n = port_->read(buf, std::chrono::milliseconds(10));
    {
      std::lock_guard lock(mutex_);
      received_.insert(received_.end(), buf, buf + n);
    }
    pending.insert(pending.end(), buf, buf + n);
    // Zero bytes between requests are the host's resync padding.
    while (!pending.empty() && pending.front() == 0) pending.erase(pending.begin());
    while (pending.size() >= 4) {
      const std::string_view name(reinterpret_cast<const char*>(pending.data()), 4);
      const auto size = request_payload_size(name);
      if (!size) {
        reply("errc", {});
        pending.erase(pending.begin(), pending.begin() + 4);
        continue;
      }
      const std::size_t total = *size == 0 ? 4 : 4 + *size + 2;
      if (pending.size() < total) break;
      const Bytes request(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(total));
      pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(total));
      handle(request);
    }
  }
}

void XimcEmulator::handle(const Bytes& request) {
  const std::string name(request.begin(), request.begin() + 4);
  const std::span<const std::uint8_t> all(request);
  if (request.size() > 4) {
    const auto payload = all.subspan(4, request.size() - 6);
    if (read_le<std::uint16_t>(all, request.size() - 2) != ximc_crc16(payload)) {
      reply("errd", {});
      return;
    }
  }
  std::unique_lock lock(mutex_);
  std::int32_t position = 0;
  bool moving = false;
  std::int32_t speed_steps_s = 0;
  StageReading reading;
  if (world_) {
    // The world moves the stage; the emulator only translates (native counts and the host's
    // speed value pass through unchanged).
    if (name == "move") {
      target_steps_ = read_le<std::int32_t>(all, 4);
      world_->command(move_absolute(AxisId::kZ, target_steps_));
    } else if (name == "movr") {
      world_->command({AxisId::kZ, AxisCommand::Kind::kMoveRelative, read_le<std::int32_t>(all, 4)});
    } else if (name == "stop" || name == "sstp") {
      world_->command(stop_axis(AxisId::kZ));
    } else if (name == "smov") {
      settings_.speed_steps_s = read_le<std::uint32_t>(all, 4);
      settings_.accel_steps_s2 = read_le<std::uint16_t>(all, 9);
      settings_.decel_steps_s2 = read_le<std::uint16_t>(all, 11);
      world_->command(set_speed(AxisId::kZ, settings_.speed_steps_s));
    }
    reading = world_->read();
    position = static_cast<std::int32_t>(reading.position_counts);
    moving = reading.moving;
    speed_steps_s = static_cast<std::int32_t>(reading.speed_counts_per_s);
  } else {
    advance();
    if (name == "move" || name == "movr") {
      const auto value = read_le<std::int32_t>(all, 4);
      target_steps_ =
          name == "move" ? value : static_cast<std::int32_t>(std::lround(position_steps_)) + value;
    } else if (name == "stop" || name == "sstp") {
      target_steps_ = static_cast<std::int32_t>(std::lround(position_steps_));
      position_steps_ = target_steps_;
    } else if (name == "smov") {
      settings_.speed_steps_s = read_le<std::uint32_t>(all, 4);
      settings_.accel_steps_s2 = read_le<std::uint16_t>(all, 9);
      settings_.decel_steps_s2 = read_le<std::uint16_t>(all, 11);
    }
    position = static_cast<std::int32_t>(std::lround(position_steps_));
    moving = position != target_steps_;
    speed_steps_s = moving ? static_cast<std::int32_t>(settings_.speed_steps_s) : 0;
  }
  const XimcMoveSettings settings = settings_;
  lock.unlock();
  // protocol.xi GPIOFlags: 0x1 right limit (high counts), 0x2 left limit (low counts).
  const std::uint32_t gpio = ((reading.limit_high || forced_limit_high_) ? 0x1u : 0u) |
                             ((reading.limit_low || forced_limit_low_) ? 0x2u : 0u);

  Bytes p;
  if (name == "gpos") {
    append_le(p, position);
    append_le<std::int16_t>(p, 0);
    append_le<std::int64_t>(p, 0);
    p.resize(20, 0);
  } else if (name == "gets") {
    p.push_back(moving ? 0x01 : 0x00);                                      // MoveSts: moving
    p.push_back(static_cast<std::uint8_t>(0x01 | (moving ? 0x80 : 0x00)));  // move, running
    p.push_back(3);                                                         // PWRSts normal
    p.push_back(0);
    p.push_back(0);
    append_le(p, position);
    append_le<std::int16_t>(p, 0);
    append_le<std::int64_t>(p, 0);
    append_le<std::int32_t>(p, speed_steps_s);
    p.resize(48, 0);
    // GPIOFlags: uint32 at payload offset 39, after Flags at 35 (protocol.xi get_status).
    for (int i = 0; i < 4; ++i) p[39 + i] = static_cast<std::uint8_t>(gpio >> (8 * i));
  } else if (name == "gmov") {
    p = ximc_move_settings_payload(settings);
  } else if (name == "gser") {
    append_le(p, serial_);
  }
  reply(name, p);
}

}  // namespace lf::hw
