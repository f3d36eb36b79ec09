#pragma once
// The Z safe range: every stage target passes through clamp() before a byte is sent, so no
// command can drive the camera into the object or off the travel.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace lf::hw {

/// Result of clamping one target, in the axis's native counts.
struct ClampResult {
  std::int64_t requested_counts = 0;
  std::int64_t target_counts = 0;  ///< what is actually sent
  bool clamped = false;
  friend bool operator==(const ClampResult&, const ClampResult&) = default;
};

class SafeRange {
 public:
  /// Throws std::invalid_argument when min_counts > max_counts.
  SafeRange(std::int64_t min_counts, std::int64_t max_counts)
      : min_counts_(min_counts), max_counts_(max_counts) {
    if (min_counts > max_counts) {
      throw std::invalid_argument("safe range: min " + std::to_string(min_counts) +
                                  " counts is above max " + std::to_string(max_counts));
    }
  }
  ClampResult clamp(std::int64_t target_counts) const {
    const std::int64_t t = target_counts < min_counts_   ? min_counts_
                           : target_counts > max_counts_ ? max_counts_
                                                         : target_counts;
    return {target_counts, t, t != target_counts};
  }
  std::int64_t min_counts() const { return min_counts_; }
  std::int64_t max_counts() const { return max_counts_; }

 private:
  std::int64_t min_counts_;
  std::int64_t max_counts_;
};

}  // namespace lf::hw
