#pragma once
// Where a rise's edge is when its two sides reflect the laser differently.
//
// While the spot straddles a shadowed rise (step_sharpening.h), the share a of its Gaussian
// cross-section beyond the edge lights the top and the rest the floor; with the beam at the top's
// height at u, a = Phi((u - edge) / sigma). The sensor reads the centroid of the light it gets
// back, so the top counts rho times as much as the floor (rho: the top's reflectance at the laser
// line over the floor's) and the reading climbs through the fraction
//     f = rho a / (rho a + 1 - a)
// of the step. f reaches one half where a = 1 / (1 + rho), not at the edge: red ABS on a grey
// table (rho about 1.9 at 670 nm) reads half the step some 0.25 mm before the edge. The shape of
// the whole climb tells rho from the edge: a bright top makes it steep at its foot and slow near
// the top, a dark one the other way round.
#include <cstddef>
#include <optional>
#include <vector>

namespace lf {

struct MixedRise {
  double edge_mm = 0.0;
  double reflectance_ratio = 1.0;  ///< rho: top over floor
  double sigma_mm = 0.0;           ///< the spot's Gaussian sigma along u
  double floor_mm = 0.0;           ///< the two sides' heights as the readings have them
  double top_mm = 0.0;
  /// The edge's standard error (1 sigma) from the fit: the readings' scatter about the fitted
  /// curve through the fit's curvature, rho's trade-off with the edge included.
  double edge_stderr_mm = 0.0;
};

/// Where the fit starts: the edge where the readings pass half the step, the sides' heights as
/// the map has them (its median next to the edge takes in some of the climb: a little off), and
/// the spot's sigma along u. Rho starts at 1.
struct MixedRiseGuess {
  double edge_mm = 0.0;
  double floor_mm = 0.0;
  double top_mm = 0.0;
  double sigma_mm = 0.0;
  /// The least scatter of the readings the edge's standard error assumes (the sensor's
  /// quantisation, which a few noise-free readings on a curve would otherwise hide).
  double reading_floor_mm = 0.0;
};

/// Least-squares fit of the model above, with the sides' heights, to readings of height_mm with
/// the beam at the top's height at u_mm. nullopt when the readings do not pin it down or are not
/// a climb like this: fewer than kMinMixedRiseReadings part-way up (sparse readings at high
/// speed), fewer than two on either side, no convergence, readings off the fitted curve by more
/// than the sensor's noise allows (a stud, the map's far end), or a sigma, rho or side height the
/// spot, the surfaces and the map cannot have.
std::optional<MixedRise> fit_mixed_rise(const std::vector<double>& u_mm,
                                        const std::vector<double>& height_mm,
                                        const MixedRiseGuess& guess);

/// Readings between 3 % and 97 % of the step needed for the fit. Rho and the edge trade off
/// against each other in the middle of the climb; only its foot and its top tell them apart,
/// and those need readings close together. Readings are polled every 0.1 s and each averages
/// the last 0.1 s, so their spacing is also the length each one is averaged over: 8 readings on
/// the climb from 3 % to 97 % (some 2 mm) mean at most 0.25 mm (normal speed: 0.21), short
/// against the spot, as the model assumes. At high speed (0.62 mm) the fit would take the
/// averaging for a ratio.
inline constexpr std::size_t kMinMixedRiseReadings = 8;

}  // namespace lf
