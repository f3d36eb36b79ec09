// The log records of the scan's typed events (lf/io/scan_events.h), both ways.
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "lf/io/events.h"

namespace lf {
namespace {

constexpr const char* kRefocusName = "refocus";
constexpr const char* kPauseName = "pause";
constexpr const char* kWarningName = "warning";
constexpr const char* kZClampedName = "z_clamped";

/// The typed event a record's name stands for in the log.
enum class LoggedEvent { kRefocus, kPause, kWarning, kZClamped, kOther };

LoggedEvent logged_event(std::string_view record_name) {
  static constexpr std::pair<std::string_view, LoggedEvent> kNames[] = {
      {kRefocusName, LoggedEvent::kRefocus},
      {kPauseName, LoggedEvent::kPause},
      {kWarningName, LoggedEvent::kWarning},
      {kZClampedName, LoggedEvent::kZClamped},
  };
  for (const auto& [name, event] : kNames) {
    if (name == record_name) return event;
  }
  return LoggedEvent::kOther;
}

bool same_record(const Diagnostic& a, const Diagnostic& b) {
  if (a.name != b.name || a.text != b.text || a.values.size() != b.values.size()) return false;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (a.values[i].first != b.values[i].first) return false;
    if (std::bit_cast<std::uint64_t>(a.values[i].second) !=
        std::bit_cast<std::uint64_t>(b.values[i].second)) {
      return false;
    }
  }
  return true;
}

/// A whole number well inside std::int64_t (as the counts and settings logged are), else nullopt.
std::optional<std::int64_t> whole(double v) {
  if (!(std::abs(v) < 0x1p62) || std::trunc(v) != v) return std::nullopt;
  return static_cast<std::int64_t>(v);
}

std::optional<RefocusEvent> as_refocus(const Diagnostic& logged) {
  const auto& v = logged.values;
  if (v.size() != 5 && v.size() != 6) return std::nullopt;
  const auto setting = whole(v[3].second), target = whole(v.back().second);
  if (!setting || !target) return std::nullopt;
  RefocusEvent e{v[0].second, v[1].second, v[2].second, *setting, *target, std::nullopt};
  if (v.size() == 6) {
    e.velocity_printed = whole(v[4].second);
    if (!e.velocity_printed) return std::nullopt;
  }
  return e;
}

std::optional<PauseEvent> as_pause(const Diagnostic& logged) {
  const auto& v = logged.values;
  if (v.size() != 4) return std::nullopt;
  return PauseEvent{v[0].second, v[1].second, v[2].second, v[3].second};
}

}  // namespace

Diagnostic make_refocus(const RefocusEvent& e, std::string text) {
  Diagnostic d;
  d.name = kRefocusName;
  d.values = {{"t_s", e.t_s},
              {"x_mm", e.x_mm},
              {"adjust_mm", e.adjust_mm},
              {"speed_setting", static_cast<double>(e.speed_setting)}};
  if (e.velocity_printed) {
    d.values.emplace_back("velocity_printed", static_cast<double>(*e.velocity_printed));
  }
  d.values.emplace_back("target_counts", static_cast<double>(e.target_counts));
  d.text = std::move(text);
  d.event = e;
  return d;
}

Diagnostic make_pause(const PauseEvent& e, std::string text) {
  Diagnostic d;
  d.name = kPauseName;
  d.values = {
      {"t_s", e.t_s}, {"x_mm", e.x_mm}, {"edge_mm", e.edge_mm}, {"duration_s", e.duration_s}};
  d.text = std::move(text);
  d.event = e;
  return d;
}

Diagnostic make_warning(Time t, DiagnosticValues values, std::string text) {
  Diagnostic d = make_diagnostic(kWarningName, t, std::move(values), std::move(text));
  d.event = WarningEvent{d.values.front().second};
  return d;
}

Diagnostic make_z_clamped(Time t, DiagnosticValues values, std::string text) {
  Diagnostic d = make_diagnostic(kZClampedName, t, std::move(values), std::move(text));
  d.event = ZClampEvent{d.values.front().second};
  return d;
}

void attach_scan_event(Diagnostic& logged) {
  logged.event = {};
  // Each candidate is written again and kept only if that gives the record back bit for bit.
  Diagnostic written;
  const LoggedEvent kind = logged_event(logged.name);
  switch (kind) {
    case LoggedEvent::kRefocus:
      if (const auto e = as_refocus(logged)) written = make_refocus(*e, logged.text);
      break;
    case LoggedEvent::kPause:
      if (const auto e = as_pause(logged)) written = make_pause(*e, logged.text);
      break;
    case LoggedEvent::kWarning:
    case LoggedEvent::kZClamped:
      if (!logged.values.empty() && logged.values.front().first == "t_s") {
        written = logged;
        const double t_s = logged.values.front().second;
        written.event =
            kind == LoggedEvent::kWarning ? ScanEvent{WarningEvent{t_s}} : ZClampEvent{t_s};
      }
      break;
    case LoggedEvent::kOther:
      break;
  }
  if (same_record(written, logged)) logged.event = written.event;
}

}  // namespace lf
