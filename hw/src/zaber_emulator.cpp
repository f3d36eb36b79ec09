#include "lf/hw/zaber_emulator.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lf/hw/zaber_ascii.h"

namespace lf::hw {
namespace {

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::optional<std::int64_t> number(std::string_view s) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

ZaberEmulator::ZaberEmulator(std::unique_ptr<SerialPort> port, std::int64_t start_position,
                             int device)
    : port_(std::move(port)),
      device_(device),
      position_(static_cast<double>(start_position)),
      target_(start_position),
      last_update_(std::chrono::steady_clock::now()) {
  thread_ = std::thread([this] { serve(); });
}

ZaberEmulator::~ZaberEmulator() {
  stop_ = true;
  thread_.join();
}

std::string ZaberEmulator::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}
std::int64_t ZaberEmulator::target() const {
  std::lock_guard lock(mutex_);
  return target_;
}
void ZaberEmulator::set_warning_flag(const std::string& flag) {
  std::lock_guard lock(mutex_);
  flag_ = flag;
}

void ZaberEmulator::advance() {
  const auto now = std::chrono::steady_clock::now();
  const double step = max_speed_ * std::chrono::duration<double>(now - last_update_).count();
  last_update_ = now;
  const double gap = static_cast<double>(target_) - position_;
  position_ =
      std::abs(gap) <= step ? static_cast<double>(target_) : position_ + std::copysign(step, gap);
}

void ZaberEmulator::serve() {
  std::string line;
  std::uint8_t buf[256];
  while (!stop_) {
    const std::size_t n = port_->read(buf, std::chrono::milliseconds(10));
    for (std::size_t i = 0; i < n; ++i) {
      const char c = static_cast<char>(buf[i]);
      {
        std::lock_guard lock(mutex_);
        received_.push_back(c);
      }
      if (c != '\n' && c != '\r') {
        line.push_back(c);
        continue;
      }
      if (line.empty()) continue;
      const std::string out = handle(line);
      line.clear();
      if (!out.empty()) {
        port_->write(std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()));
      }
    }
  }
}

std::string ZaberEmulator::handle(std::string_view line) {
  if (line.empty() || line[0] != '/') return {};
  std::string_view body = line.substr(1);
  bool bad_checksum = false;
  if (const auto colon = body.find(':'); colon != std::string_view::npos) {
    unsigned cc = 0;
    const auto hex = body.substr(colon + 1);
    const auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), cc, 16);
    bad_checksum =
        ec != std::errc{} || hex.size() != 2 || cc != zaber_checksum(body.substr(0, colon));
    body = body.substr(0, colon);
  }
  const auto w = words(body);
  if (w.size() < 2 || number(w[0]) != device_) return {};  // addressed to another device
  const std::int64_t axis = number(w[1]).value_or(0);
  std::unique_lock lock(mutex_);
  advance();
  bool ok = true;
  std::string data = "0";
  if (bad_checksum) {
    ok = false;
    data = "BADDATA";
  } else if (w.size() == 5 && w[2] == "move" && (w[3] == "abs" || w[3] == "rel") && number(w[4])) {
    target_ = w[3] == "abs" ? *number(w[4]) : std::llround(position_) + *number(w[4]);
  } else if (w.size() == 4 && w[2] == "get" && w[3] == "pos") {
    data = std::to_string(std::llround(position_));
  } else if (w.size() == 5 && w[2] == "set" && w[3] == "maxspeed" && number(w[4])) {
    max_speed_ = static_cast<double>(*number(w[4]));
  } else if (w.size() == 3 && w[2] == "stop") {
    target_ = std::llround(position_);
    position_ = static_cast<double>(target_);
  } else {
    ok = false;
    data = "BADCOMMAND";
  }
  const bool busy = std::llround(position_) != target_;
  char head[16];
  std::snprintf(head, sizeof head, "%02d %lld ", device_, static_cast<long long>(axis));
  const std::string reply_body =
      std::string(head) + (ok ? "OK " : "RJ ") + (busy ? "BUSY " : "IDLE ") + flag_ + " " + data;
  lock.unlock();
  char cc[4];
  std::snprintf(cc, sizeof cc, ":%02X", zaber_checksum(reply_body));
  return "@" + reply_body + cc + "\r\n";
}

}  // namespace lf::hw
