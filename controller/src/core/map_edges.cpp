#include "lf/core/map_edges.h"

#include <cmath>
#include <cstddef>

namespace lf {

std::optional<double> largest_step(const EdgeGrid& g, double from_mm, double to_mm,
                                   const EdgeRules& rules) {
  // The edge is the largest single change: a step the sharpening left as two cells is placed at
  // its larger part.
  double best_jump = 0.0, best_s = from_mm;
  for (std::size_t i = 0; i + 1 < g.height_mm.size(); ++i) {
    const double jump = std::abs(g.height_mm[i + 1] - g.height_mm[i]);
    if (g.at_mm[i] >= from_mm - 1e-9 && g.at_mm[i] <= to_mm + 1e-9 && jump > best_jump) {
      best_jump = jump;
      best_s = g.at_mm[i];
    }
  }
  if (best_jump < rules.dof_mm) return std::nullopt;
  return best_s;
}

std::optional<double> first_step(const EdgeGrid& g, double from_mm, const EdgeRules& rules) {
  double next_mm = from_mm;
  for (std::size_t i = 0; i + 1 < g.height_mm.size(); ++i) {
    if (g.at_mm[i] < next_mm - 1e-9 ||
        std::abs(g.height_mm[i + 1] - g.height_mm[i]) < rules.dof_mm) {
      continue;
    }
    const auto edge = largest_step(g, g.at_mm[i], g.at_mm[i] + rules.spot_mm, rules);
    if (edge && std::abs(*edge - rules.last_edge_mm) >= rules.same_edge_mm) return edge;
    next_mm = g.at_mm[i] + rules.spot_mm;
  }
  return std::nullopt;
}

std::optional<double> steep_slope_end(const EdgeGrid& g, double from_mm, double to_mm,
                                      double follow_slope, const EdgeRules& rules) {
  // Over the spot's width: at high speed the readings lie 0.6 mm apart and the narrow map between
  // them is a staircase.
  const auto base = static_cast<std::size_t>(std::lround(rules.spot_mm / rules.grid_mm));
  const double base_mm = static_cast<double>(base) * rules.grid_mm;
  const double half_dof_mm = 0.5 * rules.dof_mm;
  const std::vector<double>& f = g.height_mm;
  std::optional<std::size_t> start;
  int sign = 0;
  for (std::size_t i = 0; i + base < f.size(); ++i) {
    const double slope = (f[i + base] - f[i]) / base_mm;
    const int dir = slope > follow_slope ? 1 : (slope < -follow_slope ? -1 : 0);
    if (start && dir == sign) continue;
    if (start) {
      // The steep run's last base ends at i - 1 + base; the slope ends where the map comes
      // within half the DOF of the height there, so that the lines after it are in focus at once.
      const std::size_t last = i - 1 + base;
      std::size_t end = *start;
      while (end < last && std::abs(f[end] - f[last]) > half_dof_mm) ++end;
      // It ends only where the map stays within half the DOF of it for level_after_mm: a slope
      // that only eases for a while (noise about the threshold) goes on, and at the map's end
      // the median window is one-sided and may flatten a slope that goes on.
      std::size_t level = last;
      while (level + 1 < f.size() && g.at_mm[level + 1] <= g.at_mm[last] + rules.level_after_mm &&
             std::abs(f[level + 1] - f[last]) <= half_dof_mm) {
        ++level;
      }
      const bool ends = g.at_mm[level] >= g.at_mm[last] + rules.level_after_mm - 1e-9;
      if (ends && std::abs(f[last] - f[*start]) > rules.dof_mm &&
          g.at_mm[end] >= from_mm - 1e-9 && g.at_mm[end] <= to_mm + 1e-9 &&
          std::abs(g.at_mm[end] - rules.last_edge_mm) >= rules.same_edge_mm) {
        return g.at_mm[end];
      }
      start.reset();
    }
    if (dir != 0) {
      start = i;
      sign = dir;
    }
  }
  return std::nullopt;
}

}  // namespace lf
