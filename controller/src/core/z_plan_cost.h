#pragma once
// The cost the Z trajectory planner (z_trajectory_planner.cpp) minimises, and its order: lines
// out of focus first, then the sum of squared defocus; or, with a cost per missed line, their
// weighted sum. Internal to the planner, kept apart so that the search reads on its own.
#include <cstdint>
#include <limits>

namespace lf::z_plan {

// Miss counts at or above this are unreachable states, compared as counts.
constexpr std::int64_t kMaxMisses = std::numeric_limits<std::int64_t>::max() / 8;

// Misses first, then the sum of squares; or, with a cost per miss, their weighted sum.
struct Cost {
  std::int64_t misses = 0;
  double sq_mm2 = 0.0;
  Cost& operator+=(const Cost& o) {
    misses += o.misses;
    sq_mm2 += o.sq_mm2;
    return *this;
  }
};
inline Cost operator+(Cost a, const Cost& b) { return a += b; }
inline bool better(const Cost& a, const Cost& b, double miss_cost_mm2) {
  if (miss_cost_mm2 > 0.0 && a.misses != b.misses && a.misses < kMaxMisses &&
      b.misses < kMaxMisses) {
    return static_cast<double>(a.misses - b.misses) * miss_cost_mm2 < b.sq_mm2 - a.sq_mm2;
  }
  return a.misses < b.misses || (a.misses == b.misses && a.sq_mm2 < b.sq_mm2);
}
constexpr Cost kUnreachable{std::numeric_limits<std::int64_t>::max() / 4, 0.0};
inline bool reachable(const Cost& c) { return c.misses < kUnreachable.misses; }

// Where the sum of squares of a with a.misses would about stop being better than b. Only when the
// sum reaches it is better() asked again: adding lines only makes a cost worse, so a sum is cut
// short once it is no longer better, and a threshold that is off by rounding only moves that cut
// by a line or so (better() itself decides).
inline double recheck_sq_mm2(const Cost& a, const Cost& b, double miss_cost_mm2) {
  if (a.misses == b.misses) return b.sq_mm2;
  if (!(a.misses < kMaxMisses && b.misses < kMaxMisses)) {
    return a.misses < b.misses ? std::numeric_limits<double>::infinity()
                               : -std::numeric_limits<double>::infinity();
  }
  if (miss_cost_mm2 > 0.0) {
    return b.sq_mm2 - static_cast<double>(a.misses - b.misses) * miss_cost_mm2;
  }
  return a.misses < b.misses ? std::numeric_limits<double>::infinity()
                             : -std::numeric_limits<double>::infinity();
}

}  // namespace lf::z_plan
