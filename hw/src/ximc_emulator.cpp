#include "lf/hw/ximc_emulator.h"

#include <cmath>
#include <optional>
#include <span>
#include <string_view>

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

/// Requests without a payload carry no CRC either.
bool payload_crc_ok(std::span<const std::uint8_t> request) {
  if (request.size() <= 4) return true;
  const auto payload = request.subspan(4, request.size() - 6);
  return read_le<std::uint16_t>(request, request.size() - 2) == ximc_crc16(payload);
}

/// smov's speed, acceleration and deceleration; the other settings stay as they were.
void read_move_settings(std::span<const std::uint8_t> request, XimcMoveSettings& settings) {
  settings.speed_steps_s = read_le<std::uint32_t>(request, 4);
  settings.accel_steps_s2 = read_le<std::uint16_t>(request, 9);
  settings.decel_steps_s2 = read_le<std::uint16_t>(request, 11);
}

/// What the status and position replies report, taken under the lock.
struct StageStatus {
  std::int32_t position_steps = 0;
  bool moving = false;
  std::int32_t speed_steps_s = 0;
  bool limit_low = false;
  bool limit_high = false;
};

/// The world moves the stage; the emulator only translates (native counts and the host's speed
/// value pass through unchanged).
StageStatus command_world(StageWorld& world, std::string_view name,
                          std::span<const std::uint8_t> request, std::int32_t& target_steps,
                          XimcMoveSettings& settings) {
  if (name == "move") {
    target_steps = read_le<std::int32_t>(request, 4);
    world.command(move_absolute(AxisId::kZ, target_steps));
  } else if (name == "movr") {
    world.command(
        {AxisId::kZ, AxisCommand::Kind::kMoveRelative, read_le<std::int32_t>(request, 4)});
  } else if (name == "stop" || name == "sstp") {
    world.command(stop_axis(AxisId::kZ));
  } else if (name == "smov") {
    read_move_settings(request, settings);
    world.command(set_speed(AxisId::kZ, settings.speed_steps_s));
  }
  const StageReading reading = world.read();
  return {static_cast<std::int32_t>(reading.position_counts), reading.moving,
          static_cast<std::int32_t>(reading.speed_counts_per_s), reading.limit_low,
          reading.limit_high};
}

/// The built-in stepper, already advanced to now. A stop is immediate: the model has no ramps.
StageStatus command_model(std::string_view name, std::span<const std::uint8_t> request,
                          double& position_steps, std::int32_t& target_steps,
                          XimcMoveSettings& settings) {
  if (name == "move" || name == "movr") {
    const auto value = read_le<std::int32_t>(request, 4);
    target_steps =
        name == "move" ? value : static_cast<std::int32_t>(std::lround(position_steps)) + value;
  } else if (name == "stop" || name == "sstp") {
    target_steps = static_cast<std::int32_t>(std::lround(position_steps));
    position_steps = target_steps;
  } else if (name == "smov") {
    read_move_settings(request, settings);
  }
  StageStatus status;
  status.position_steps = static_cast<std::int32_t>(std::lround(position_steps));
  status.moving = status.position_steps != target_steps;
  status.speed_steps_s = status.moving ? static_cast<std::int32_t>(settings.speed_steps_s) : 0;
  return status;
}

/// get_position: position, microsteps, encoder.
Bytes position_payload(std::int32_t position_steps) {
  Bytes p;
  append_le(p, position_steps);
  append_le<std::int16_t>(p, 0);
  append_le<std::int64_t>(p, 0);
  p.resize(20, 0);
  return p;
}

/// get_status, with only what the host reads filled in.
Bytes status_payload(const StageStatus& status, std::uint32_t gpio_flags) {
  Bytes p;
  p.push_back(status.moving ? 0x01 : 0x00);                                      // MoveSts: moving
  p.push_back(static_cast<std::uint8_t>(0x01 | (status.moving ? 0x80 : 0x00)));  // move, running
  p.push_back(3);                                                                // PWRSts normal
  p.push_back(0);
  p.push_back(0);
  append_le(p, status.position_steps);
  append_le<std::int16_t>(p, 0);
  append_le<std::int64_t>(p, 0);
  append_le<std::int32_t>(p, status.speed_steps_s);
  p.resize(48, 0);
  // GPIOFlags: uint32 at payload offset 39, after Flags at 35 (protocol.xi get_status).
  for (int i = 0; i < 4; ++i) p[39 + i] = static_cast<std::uint8_t>(gpio_flags >> (8 * i));
  return p;
}

/// Empty for the commands that are only acknowledged.
Bytes reply_payload(std::string_view name, const StageStatus& status, std::uint32_t gpio_flags,
                    const XimcMoveSettings& settings, std::uint32_t serial) {
  if (name == "gpos") return position_payload(status.position_steps);
  if (name == "gets") return status_payload(status, gpio_flags);
  if (name == "gmov") return ximc_move_settings_payload(settings);
  Bytes p;
  if (name == "gser") append_le(p, serial);
  return p;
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
  if (!payload_crc_ok(all)) {
    reply("errd", {});
    return;
  }
  std::unique_lock lock(mutex_);
  StageStatus status;
  if (world_) {
    status = command_world(*world_, name, all, target_steps_, settings_);
  } else {
    advance();
    status = command_model(name, all, position_steps_, target_steps_, settings_);
  }
  const XimcMoveSettings settings = settings_;
  lock.unlock();
  // protocol.xi GPIOFlags: 0x1 right limit (high counts), 0x2 left limit (low counts).
  const std::uint32_t gpio = ((status.limit_high || forced_limit_high_) ? 0x1u : 0u) |
                             ((status.limit_low || forced_limit_low_) ? 0x2u : 0u);
  reply(name, reply_payload(name, status, gpio, settings, serial_));
}

}  // namespace lf::hw
