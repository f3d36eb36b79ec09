#pragma once
// The Z positions the controller may command (ControllerConfig::z_low_counts..z_high_counts) and
// the one way a Z target computed in double becomes counts: rounded, saturated at the integer's
// range (a double beyond it has no defined conversion: the thesis policy once sent INT64_MIN
// for a reading of 1e308), then clamped to the travel. Every policy and the pre-run convert
// through here; ScanController::handle clamps whatever Z move still escapes (clamp_z_moves).
#include <cstdint>
#include <optional>
#include <string_view>

#include "lf/core/controller_config.h"
#include "lf/io/events.h"

namespace lf {

/// x rounded to the nearest integer, halves away from zero (std::llround's rule), saturated at
/// the int64 range; nullopt for NaN, which names no position.
std::optional<std::int64_t> saturating_llround(double x);
/// x truncated towards zero (static_cast<int>'s rule, as the thesis code converts), saturated at
/// int's range; nullopt for NaN.
std::optional<int> saturating_int(double x);
/// a + b, saturated at the int64 range.
std::int64_t saturating_add(std::int64_t a, std::int64_t b);

/// A Z target inside the travel, and what was asked for.
struct ZTarget {
  std::int64_t counts = 0;            ///< what may be commanded: inside the travel
  std::int64_t requested_counts = 0;  ///< as computed (saturated)
  bool clamped() const { return counts != requested_counts; }
};

/// The Z travel the controller may command, low_counts <= high_counts.
class ZTravel {
 public:
  /// Throws InputError when low_counts > high_counts.
  ZTravel(std::int64_t low_counts, std::int64_t high_counts);
  explicit ZTravel(const ControllerConfig& config)
      : ZTravel(config.z_low_counts, config.z_high_counts) {}

  std::int64_t low_counts() const { return low_counts_; }
  std::int64_t high_counts() const { return high_counts_; }
  bool contains(std::int64_t counts) const {
    return counts >= low_counts_ && counts <= high_counts_;
  }
  ZTarget target(std::int64_t counts) const;
  /// counts rounded as std::llround does; nullopt for NaN.
  std::optional<ZTarget> target(double counts) const;

 private:
  std::int64_t low_counts_;
  std::int64_t high_counts_;
};

/// The z_clamped diagnostic: the requested and the commanded counts, the travel, and a text that
/// says which move (what) was clamped.
Diagnostic z_clamped_diagnostic(Time t, const ZTarget& target, const ZTravel& travel,
                                std::string_view what);

/// Appends the move to target.counts, and a z_clamped diagnostic when target was clamped.
void push_z_move(const ZTarget& target, const ZTravel& travel, Time t, std::string_view what,
                 Output& out);

/// The last line of defence: clamps every Z move_absolute in out to the travel, with a z_clamped
/// diagnostic for each one clamped. Returns how many were.
int clamp_z_moves(Output& out, const ZTravel& travel, Time t);

}  // namespace lf
