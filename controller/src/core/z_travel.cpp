#include "lf/core/z_travel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "lf/core/input_error.h"

namespace lf {
namespace {

/// Truncation towards zero, saturated. 2^digits is the first value past I's maximum and its
/// negative is I's minimum, both exact in a double: every x strictly between them truncates to
/// a value I holds, so the cast is defined.
template <class I>
std::optional<I> truncated_saturated(double x) {
  if (std::isnan(x)) return std::nullopt;
  const double past_max = std::ldexp(1.0, std::numeric_limits<I>::digits);
  if (x >= past_max) return std::numeric_limits<I>::max();
  if (x <= -past_max) return std::numeric_limits<I>::min();
  return static_cast<I>(x);
}

}  // namespace

std::optional<std::int64_t> saturating_llround(double x) {
  // std::round rounds halves away from zero, as std::llround does, and is exact on doubles.
  return truncated_saturated<std::int64_t>(std::round(x));
}

std::optional<int> saturating_int(double x) { return truncated_saturated<int>(x); }

std::int64_t saturating_add(std::int64_t a, std::int64_t b) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  if (b > 0 && a > kMax - b) return kMax;
  if (b < 0 && a < kMin - b) return kMin;
  return a + b;
}

ZTravel::ZTravel(std::int64_t low_counts, std::int64_t high_counts)
    : low_counts_(low_counts), high_counts_(high_counts) {
  if (low_counts > high_counts) {
    throw InputError("controller.z_low_counts " + std::to_string(low_counts) +
                     " is above controller.z_high_counts " + std::to_string(high_counts) +
                     ": the Z travel is empty");
  }
}

ZTarget ZTravel::target(std::int64_t counts) const {
  return {std::clamp(counts, low_counts_, high_counts_), counts};
}

std::optional<ZTarget> ZTravel::target(double counts) const {
  const auto c = saturating_llround(counts);
  if (!c) return std::nullopt;
  return target(*c);
}

Diagnostic z_clamped_diagnostic(Time t, const ZTarget& target, const ZTravel& travel,
                                std::string_view what) {
  char text[300];
  std::snprintf(
      text, sizeof text,
      "%.*s: Z target %lld counts is outside the travel %lld..%lld "
      "(controller.z_low_counts..z_high_counts): commanded %lld instead",
      static_cast<int>(what.size()), what.data(), static_cast<long long>(target.requested_counts),
      static_cast<long long>(travel.low_counts()), static_cast<long long>(travel.high_counts()),
      static_cast<long long>(target.counts));
  // Counts as doubles stay finite even saturated, so the log writes and reads them back exactly.
  return make_z_clamped(t,
                        {{"requested_counts", static_cast<double>(target.requested_counts)},
                         {"z_counts", static_cast<double>(target.counts)},
                         {"z_low_counts", static_cast<double>(travel.low_counts())},
                         {"z_high_counts", static_cast<double>(travel.high_counts())}},
                        text);
}

void push_z_move(const ZTarget& target, const ZTravel& travel, Time t, std::string_view what,
                 Output& out) {
  out.commands.push_back(move_absolute(AxisId::kZ, target.counts));
  if (target.clamped()) out.diagnostics.push_back(z_clamped_diagnostic(t, target, travel, what));
}

int clamp_z_moves(Output& out, const ZTravel& travel, Time t) {
  int clamped = 0;
  for (Command& c : out.commands) {
    auto* a = std::get_if<AxisCommand>(&c);
    if (!a || a->axis != AxisId::kZ || a->kind != AxisCommand::Kind::kMoveAbsolute) continue;
    const ZTarget target = travel.target(a->value);
    if (!target.clamped()) continue;
    a->value = target.counts;
    out.diagnostics.push_back(z_clamped_diagnostic(t, target, travel, "a Z move past the policy"));
    ++clamped;
  }
  return clamped;
}

}  // namespace lf
