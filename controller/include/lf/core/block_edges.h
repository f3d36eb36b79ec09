#pragma once
// Edges of a flat block found in a laser sweep along X, each located to a fraction of the sample
// spacing (not the first sample past a threshold, as the thesis did).
//
// The beam leans back towards the camera line as it goes down (docs/rig.md: tilted in the scan
// plane, the spot ahead of the camera). So of a block's two end walls, the one facing the camera is
// in the beam's shadow and the one facing away is lit:
// - shadowed edge: the spot steps from the top straight to the table some height * tan(tilt)
//   away; in between the reading is a mix of the two, half-way when half the spot is on the top
//   and both reflect alike. The edge is where the reading crosses half the step, or where a fit
//   of the climb that also finds the two sides' reflectance ratio puts it (ShadowedEdge).
// - lit edge: the beam runs down the wall, so the reading ramps over height * tan(tilt) of travel.
//   The ramp's straight middle, extended back to the top's level, meets it at the edge (a blur
//   that is symmetric does not move that intersection); the half-step point would be
//   height * tan(tilt) / 2 off.
// Either way the edge is reported as the X position at which the beam, at the height of the top,
// passes the block's end, so lags of the sensor's averaging shift both kinds alike.
//
// Sweep positions are X counts; the scan runs towards lower counts (world +x), so the shadowed
// wall is the block's end at higher counts.
#include <optional>
#include <vector>

#include "lf/core/tagged_reading.h"

namespace lf {

/// The two heights a sweep over a block saw, as laser distances.
struct SweepLevels {
  double near_mm = 0.0;  ///< the block's top
  double far_mm = 0.0;   ///< the table around it
};

/// Two-cluster split of the valid distances; nullopt when they differ by less than min_step_mm.
std::optional<SweepLevels> sweep_levels(const Sweep& sweep, double min_step_mm);

enum class EdgeKind { kShadowed, kLit };

struct EdgeCrossing {
  Estimate x_counts;  ///< where the beam at the top's height passes the edge
  EdgeKind kind = EdgeKind::kShadowed;
  double t_s = 0.0;        ///< when the sweep crossed it
  double direction = 0.0;  ///< +1: the sweep ran towards higher counts, -1 lower
  double near_mm = 0.0;    ///< the top's reading beside this edge
  double far_mm = 0.0;     ///< the table's reading beside it
  /// Shadowed edges: where the reading passes half the step; x_counts is the same unless the
  /// reflectance fit placed it (then reflectance_ratio is the fitted top's over the table's).
  Estimate half_way_counts;
  bool reflectance_fitted = false;
  double reflectance_ratio = 1.0;
  /// Lit edges: the ramp's slope in reading mm per X count (0 for shadowed edges).
  double ramp_mm_per_count = 0.0;
  /// Lit edges whose wall the receiver could not see (readings failed on it; the beam's tilt is
  /// below the sensor's triangulation angle): x_counts is then half-way between where the
  /// reading left the top (onset_counts) and where it failed (gap_counts), a coarser estimate.
  bool wall_hidden = false;
  double onset_counts = 0.0;
  double gap_counts = 0.0;
};

/// How a shadowed edge is placed.
/// - kHalfWay: where the reading passes half the step. Right where the top and the table reflect
///   the laser alike, and where only the difference of two such edges counts (the same end seen
///   from two heights); off by up to a few tenths of a mm otherwise, towards the darker side.
/// - kReflectanceFitted: the climb's shape fitted for the two sides' reflectance ratio as well
///   (mixed_rise_fit.h), for an end whose absolute position counts on a block of any material:
///   wood on the grey table reads half-way 0.16 mm off the edge. Its uncertainty includes the
///   ratio's trade-off with the edge, some ten times half-way's. Where the fit fails (too few
///   readings on the climb, or not a climb of that shape) half-way stands.
enum class ShadowedEdge { kHalfWay, kReflectanceFitted };

/// Every block edge one sweep crossed, in time order. The sweep must run one way (one pass).
/// Throws CalibrationError when the sweep saw no step of at least min_step_mm.
std::vector<EdgeCrossing> locate_edges(const Sweep& sweep, double min_step_mm,
                                       ShadowedEdge shadowed = ShadowedEdge::kHalfWay);

/// The stage's signed speed in a sweep around t_s (a fit over 0.3 s either side).
double sweep_speed_counts_per_s(const Sweep& sweep, double t_s);

/// One edge crossed in both directions: a reading measured `delay` before its tagged time puts
/// each crossing delay * speed past the edge, so the two give the edge free of it, and the delay.
struct DelayFreeEdge {
  Estimate x_counts;
  Estimate delay_s;
};
DelayFreeEdge delay_free_edge(const EdgeCrossing& a, double speed_a_counts_per_s,
                              const EdgeCrossing& b, double speed_b_counts_per_s);

}  // namespace lf
