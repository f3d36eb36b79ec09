#include "lf/hw/ild1302_sensor.h"

#include <stdexcept>

#include "lf/io/ild1302.h"

namespace lf::hw {
namespace {

constexpr int kBitsPerByte8N1 = 10;  // start + 8 data + stop

}  // namespace

Ild1302Sensor::Ild1302Sensor(SerialPort& port, const Ild1302SensorConfig& config, Clock clock)
    : port_(port), config_(config), clock_(std::move(clock)) {
  if (config.baud <= 0) throw std::invalid_argument("ILD1302: baud must be positive");
}

double Ild1302Sensor::distance_mm(std::uint16_t raw) const {
  if (config_.resolution == Ild1Resolution::k12Bit) return ild1302::distance_from_raw(raw);
  // 14-bit: x = (digital * 1.02 / 16368 - 0.01) * MR from the start of range (ILD1700 manual
  // p.58), with the ILD1302-200's 60 mm start and 200 mm range (thesis §3.2).
  return (static_cast<double>(raw) * 1.02 / 16368 - 0.01) * 200 + 60;
}

std::size_t Ild1302Sensor::pump(Duration timeout) {
  std::uint8_t buf[512];
  const std::size_t n = port_.read(buf, timeout);
  if (n == 0) return 0;
  const Time t_read = clock_();
  const Duration byte_time(1'000'000'000LL * kBitsPerByte8N1 / config_.baud);
  std::size_t decoded = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto item = parser_.feed(buf[i]);
    if (!item) continue;
    if (!item->raw) {
      ++faults_;
      continue;
    }
    // Bytes after this one in the chunk arrived later: back-date by their wire time. The value
    // was measured before its two bytes went out (the sensor's own latency is not known).
    DisplacementSample s;
    s.t_arrival = t_read - byte_time * static_cast<std::int64_t>(n - 1 - i);
    s.t_sample = s.t_arrival - 2 * byte_time;
    const Ild1Condition condition = classify_ild1_value(*item->raw, config_.resolution);
    s.status = to_distance_status(condition);
    s.distance_mm = s.valid() ? distance_mm(*item->raw) : 0.0;
    newest_ = s;
    last_condition_ = condition;
    ++values_;
    ++decoded;
  }
  return decoded;
}

std::optional<Ild1Reply> Ild1302Sensor::exchange_command(const Bytes& frame, Duration timeout) {
  // Word 2 of the frame holds the command code (bytes 8-9).
  const auto code = static_cast<std::uint16_t>((frame.at(8) << 8) | frame.at(9));
  port_.write(frame);
  Ild1ReplyParser replies;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::uint8_t buf[256];
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= Duration::zero()) return std::nullopt;
    const std::size_t n = port_.read(buf, std::chrono::duration_cast<Duration>(left));
    for (std::size_t i = 0; i < n; ++i) {
      auto item = replies.feed(buf[i]);
      if (!item) continue;
      if (auto* reply = std::get_if<Ild1Reply>(&*item); reply && reply->command == code) {
        return std::move(*reply);
      }
    }
  }
}

void Ild1302Sensor::report(Time now, Inbox& inbox) {
  if (!newest_ || now - newest_->t_arrival > config_.stale_after) {
    DisplacementSample none;
    none.status = DistanceStatus::kError;  // no data from the device
    none.t_sample = now;
    none.t_arrival = now;
    inbox.push(Input{none});
    return;
  }
  inbox.push(Input{*newest_});
}

}  // namespace lf::hw
