#pragma once
// Where pause-and-adjust stops X: an edge on the track's height map, read on a fine grid of the
// map with its ramps sharpened into steps (step_sharpening.h). An edge is a step larger than the
// depth of field, placed at its largest single change, or the end of a slope steeper than Z
// follows at the scan speed, placed where the map comes within half the depth of field of the
// height after it (docs/planner.md explains why each).
#include <optional>
#include <vector>

namespace lf {

struct EdgeGrid {
  std::vector<double> height_mm;  ///< focal-plane heights of the map, steps sharpened
  std::vector<double> at_mm;      ///< their scan positions, every grid_mm
};

struct EdgeRules {
  double dof_mm = 2.5;
  double grid_mm = 0.05;  ///< EdgeGrid spacing
  double spot_mm = 2.1;   ///< changes closer than the laser spot are one step
  /// A slope ends only where the map then stays within half the DOF for this long.
  double level_after_mm = 1.5;
  /// Edges within this of the last one X stopped at are that one, done.
  double last_edge_mm = -1e9;
  double same_edge_mm = 3.0;
};

/// The largest single change on g between from_mm and to_mm, if it is larger than the DOF.
std::optional<double> largest_step(const EdgeGrid& g, double from_mm, double to_mm,
                                   const EdgeRules& rules);

/// The first step on g from from_mm on that is not the last edge (each change of more than the
/// DOF placed by largest_step over the spot's width after it).
std::optional<double> first_step(const EdgeGrid& g, double from_mm, const EdgeRules& rules);

/// The end of the first slope on g, ending between from_mm and to_mm, steeper than follow_slope
/// (Z's fastest speed over X's) and rising or falling by more than the DOF. None for a slope that
/// runs on to the grid's end.
std::optional<double> steep_slope_end(const EdgeGrid& g, double from_mm, double to_mm,
                                      double follow_slope, const EdgeRules& rules);

}  // namespace lf
