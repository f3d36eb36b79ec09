#pragma once
// The surface ahead of the camera line, as the laser has mapped it, made robust against the
// readings the thesis trusted and should not have (docs/fidelity.md F6, F7): print edges that shift
// the spot's centroid, specular patches and lamp light that blind the sensor, occluded valleys.
//
// Readings are kept as (scan position of the spot, Z counts that focus there). An estimate at s is
// the median of the valid readings within half_window_mm of s after a Hampel test (readings
// more than kHampelSigmas robust standard deviations from the median are dropped): a centroid
// shifted by black/white print swings both ways as the spot crosses it, so the median over a
// period of the print ignores it where a single reading would be followed.
//
// Where the window holds enough readings, it is the median over the window's length, each reading
// standing for the part of the window nearest to it. The tilted beam spaces its readings by the
// slope: on a flank falling 4 mm per mm they lie twice as close as on the table below it, so at
// the flank's foot most of a window's readings are on the flank, and the median of the readings
// is one from the flank's side: the stone's foot (x 49-50 mm) read 0.3-0.5 mm high, which cost up
// to 24 lines there. Weighted by length, a monotonic stretch gives the reading nearest s.
//
// A stretch without valid readings is bridged by a straight line between its two sides when it is
// at most bridge_mm long; a longer one is a gap: estimates there hold the last height before it,
// and the gap is reported.
//
// Within a half window of the map's end the window is one-sided, and its median lags the surface
// on a slope. There, when the last half window's readings lie on a line (within
// end_line_tolerance_counts: no edge, no print swing), the line gives the heights up to the last
// reading; otherwise the map ends a half window short of it. On the stone's 17 mm descent at normal
// speed that half window holds up to 3 mm of height, which the plan would see half a second later.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "lf/core/line_fit.h"

namespace lf {

struct TrackMapParams {
  /// Readings within this of s support the estimate at s: half the 2.1-2.3 mm spot, which holds
  /// two periods of print finer than the spot (whose centroid error then has a median near zero).
  double half_window_mm = 1.1;
  /// The narrower window edges are located with (z_counts_at's `edge` form): the many readings a
  /// tilted beam takes along a step's face, all tagged at the face's x, move a wide median's
  /// edge by up to the window.
  double edge_half_window_mm = 0.6;
  double bridge_mm = 3.0;
  /// Lower bound of the Hampel test's robust deviation, in Z counts: readings this close to the
  /// median always count (the sensor's noise is far below the depth of field).
  double min_deviation_counts = 150.0;
  /// The map's end is a line through its last half window's readings when there are at least this
  /// many (5 at normal speed's 0.2 mm per reading; high speed's 0.6 mm leaves two, and a median
  /// short of the end) and none is further from it than the tolerance (0.5 mm of Z).
  int end_line_min_readings = 5;
  double end_line_tolerance_counts = 800.0;
  /// The window's median is weighted by length from this many readings (normal speed leaves
  /// about 11 in the 2.2 mm window). High speed leaves 3-4, and there the plain median's pull
  /// towards the many readings a vertical fall's face gives, all tagged at its x, shows a fall a
  /// half window early, which at 2.2 s of lead the plan needs: weighted by length, random
  /// surfaces with falls at high speed lost 0.01-0.03 of their lines in focus.
  int length_weighted_min_readings = 8;
};

/// One valid reading as the map keeps it.
struct MapReading {
  double s_mm = 0.0;
  double z_counts = 0.0;
  /// Taken while X stood (Z moving the spot, if at all) or backed up for a run-up: it swept no
  /// edge along the scan's way.
  bool x_stood = false;
};

/// A stretch of the track without valid readings longer than bridge_mm.
struct MapGap {
  double from_mm = 0.0;
  double to_mm = 0.0;
};

class TrackHeightMap {
 public:
  explicit TrackHeightMap(const TrackMapParams& params) : params_(params) {}
  const TrackMapParams& params() const { return params_; }

  void add_valid(double s_mm, double z_counts, bool x_stood = false);
  /// A reading that gave no distance; s_mm is where the spot would be on the reference surface.
  void add_invalid(double s_mm);

  /// Furthest scan position with readings on both sides within the window (or past a gap), or the
  /// last reading's where the map ends on a line.
  std::optional<double> mapped_until_mm() const;
  /// Robust Z counts at s_mm; nullopt before the first reading or beyond mapped_until_mm. Readings
  /// taken while X stood count only where the window holds no other: in a pause Z moves the
  /// tilted beam's spot while the sensor averages, so a stood reading near a step mixes its sides
  /// (a pause leaves some thirty of them on a few millimetres, outnumbering the scan's).
  std::optional<double> z_counts_at(double s_mm) const { return at(s_mm, params_.half_window_mm); }
  /// The same over the narrower edge window, for placing steps.
  std::optional<double> z_counts_at_edge(double s_mm) const {
    return at(s_mm, params_.edge_half_window_mm);
  }
  /// The valid readings with from_mm <= s <= to_mm, by position, as they came (no filtering).
  std::vector<MapReading> readings_between(double from_mm, double to_mm) const;
  /// Whether s_mm lies in a stretch without valid readings longer than bridge_mm.
  bool in_gap(double s_mm) const;
  /// The gaps so far, in order of position.
  std::vector<MapGap> gaps() const;

  std::int64_t valid_readings() const { return static_cast<std::int64_t>(valid_.size()); }
  std::int64_t invalid_readings() const { return static_cast<std::int64_t>(invalid_s_.size()); }

 private:
  using Reading = MapReading;
  std::optional<double> at(double s_mm, double half_window_mm) const;
  /// The line through the last half window's readings, when they lie on one (see the top).
  std::optional<CentredLine> fit_end_line() const;
  std::optional<double> robust_median(double s_mm, double half_window_mm) const;
  /// The first valid reading at or past s_mm.
  std::vector<Reading>::const_iterator first_from(double s_mm) const;
  /// Valid readings around s_mm: the last at or before it and the first after it (or null).
  std::pair<const Reading*, const Reading*> neighbours(double s_mm) const;

  TrackMapParams params_;
  std::vector<Reading> valid_;     ///< sorted by s_mm
  std::vector<double> invalid_s_;  ///< in arrival order
  double max_s_mm_ = 0.0;          ///< furthest reading, valid or not
  std::optional<CentredLine> end_line_;  ///< fit_end_line() as of the last reading added
  bool any_ = false;
};

}  // namespace lf
