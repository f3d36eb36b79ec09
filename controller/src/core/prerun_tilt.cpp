#include "lf/core/prerun_tilt.h"

#include <cmath>
#include <numbers>

#include "lf/core/line_fit.h"
#include "lf/core/spot_target.h"

namespace lf {
namespace {

constexpr std::size_t kMinReadings = 4;

}  // namespace

std::optional<TiltCorrectedFit> tilt_corrected_counts_per_mm(
    const std::vector<DistancePositionPair>& pairs, const std::vector<BackMoveReading>& back_move,
    double reference_distance_mm, double laser_offset_mm, double tilt_deg, double window_mm) {
  if (pairs.size() < 3 || back_move.empty()) return std::nullopt;
  const double tilt = tilt_deg * std::numbers::pi / 180.0;
  const double sin_t = std::sin(tilt), cos_t = std::cos(tilt);
  // Where a reading's spot was, for the camera line at scan_mm: a longer reading than the
  // reference saw the surface lower, nearer the camera line.
  auto spot_mm = [&](double scan_mm, double distance_mm) {
    return spot_scan_mm(scan_mm, distance_mm - reference_distance_mm, laser_offset_mm, sin_t);
  };
  double centre_mm = 0;
  for (const auto& p : pairs) centre_mm += spot_mm(0.0, p.distance_mm);
  centre_mm /= static_cast<double>(pairs.size());

  // The surface just behind where the move back started, relative to the focal plane with Z at
  // its start: below it by (d - d_ref) cos(tilt). The pairs' spots lie just ahead of it (going
  // down the camera pushes the spot forward), so a straight line over a few mm follows a curved
  // target better than a curvature extrapolated from noisy readings would.
  const double start_mm = spot_mm(back_move.front().scan_mm, back_move.front().distance_mm);
  std::vector<double> us, zs;
  for (const auto& r : back_move) {
    const double u = spot_mm(r.scan_mm, r.distance_mm);
    if (start_mm - u > window_mm) continue;
    us.push_back(u);
    zs.push_back(-(r.distance_mm - reference_distance_mm) * cos_t);
  }
  if (us.size() < kMinReadings) return std::nullopt;
  const auto surface = fit_line(us, zs);
  if (!surface) return std::nullopt;

  // Each pair's reading as a flat surface at the height under the pairs' mean spot would have
  // given it.
  std::vector<DistancePositionPair> corrected = pairs;
  for (auto& p : corrected) {
    const double du = spot_mm(0.0, p.distance_mm) - centre_mm;
    p.distance_mm += surface->slope * du / cos_t;
  }
  const auto fit = fit_counts_per_mm(corrected);
  if (!fit) return std::nullopt;
  TiltCorrectedFit out;
  out.spot_mm = centre_mm;
  out.surface_readings = us.size();
  out.surface_slope = {surface->slope, surface->slope_stderr()};
  // The slope's uncertainty scales the readings by tan(tilt) * sigma_slope.
  out.counts_per_mm = {std::abs(fit->slope),
                       std::hypot(fit->slope_stderr, std::abs(fit->slope) * std::tan(tilt) *
                                                         out.surface_slope.uncertainty)};
  return out;
}

}  // namespace lf
