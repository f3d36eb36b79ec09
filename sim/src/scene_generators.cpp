#include "lf/sim/scene_generators.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace lf::sim {
namespace {

// splitmix64 finaliser: a full-avalanche 64-bit mix, so neighbouring lattice points and seeds give
// unrelated values without any generator state.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1] for one lattice point.
double lattice_value(std::int64_t ix, std::int64_t iy, std::uint64_t seed) {
  const std::uint64_t h =
      mix64(seed ^ mix64(static_cast<std::uint64_t>(ix) ^ mix64(static_cast<std::uint64_t>(iy))));
  constexpr double kInv53 = 1.0 / 9007199254740992.0;  // 2^-53
  return static_cast<double>(h >> 11) * kInv53 * 2.0 - 1.0;
}

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

// Gaussian with unit peak whose full width at half maximum is fwhm: exp(-4 ln2 r^2 / fwhm^2).
double gaussian_fwhm(double r2_mm2, double fwhm_mm) {
  return std::exp(-4.0 * std::numbers::ln2 * r2_mm2 / (fwhm_mm * fwhm_mm));
}

}  // namespace

double value_noise(double x_mm, double y_mm, double correlation_mm, std::uint64_t seed) {
  if (!(correlation_mm > 0.0) || !std::isfinite(x_mm) || !std::isfinite(y_mm)) return 0.0;
  const double gx = x_mm / correlation_mm;
  const double gy = y_mm / correlation_mm;
  const double fx = std::floor(gx);
  const double fy = std::floor(gy);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double sx = smoothstep(gx - fx);
  const double sy = smoothstep(gy - fy);
  const double v00 = lattice_value(ix, iy, seed);
  const double v10 = lattice_value(ix + 1, iy, seed);
  const double v01 = lattice_value(ix, iy + 1, seed);
  const double v11 = lattice_value(ix + 1, iy + 1, seed);
  const double low = v00 + (v10 - v00) * sx;
  const double high = v01 + (v11 - v01) * sx;
  return low + (high - low) * sy;
}

double fractal_noise(double x_mm, double y_mm, double correlation_mm, std::uint64_t seed,
                     int octaves) {
  double sum = 0.0;
  double weight_sum = 0.0;
  double weight = 1.0;
  double scale_mm = correlation_mm;
  for (int k = 0; k < std::max(octaves, 1); ++k) {
    sum += weight * value_noise(x_mm, y_mm, scale_mm, seed + static_cast<std::uint64_t>(k));
    weight_sum += weight;
    weight *= 0.5;
    scale_mm *= 0.5;
  }
  return sum / weight_sum;
}

double flat_height_mm(const FlatGenerator& g, double, double) { return g.height_mm; }

double plane_height_mm(const PlaneGenerator& g, double x_mm, double) {
  return std::max(0.0, g.height_at_start_mm + (x_mm - g.start_x_mm) * g.rise_mm / g.run_mm);
}

double block_height_mm(const BlockGenerator& g, double x_mm, double y_mm) {
  // Closed on every side, to a rounding error of the grid's coordinates: the bilinear height
  // field ramps a wall down over the pixel outside its last sample, so samples on both ends keep
  // the top as long and wide as given (a half-open range made it a pixel shorter, which the
  // calibrations, measuring the top's ends, read as a 0.2 % shorter block at 0.1 mm per pixel).
  constexpr double kOnGridMm = 1e-6;
  const bool inside = x_mm >= g.start_x_mm - kOnGridMm &&
                      x_mm <= g.start_x_mm + g.length_mm + kOnGridMm &&
                      std::abs(y_mm - g.center_y_mm) <= 0.5 * g.width_mm + kOnGridMm;
  return inside ? g.height_mm : 0.0;
}

double lego_height_mm(const LegoGenerator& g, double x_mm, double y_mm) {
  const double u = x_mm - g.start_x_mm;                      // along the structure
  const double v = y_mm - g.center_y_mm + 0.5 * g.width_mm;  // from the structure's -y side
  if (u < 0.0 || u >= g.length_mm || v <= 0.0 || v >= g.width_mm) return 0.0;
  const bool first = u < g.first_step_length_mm;
  const double step_start_mm = first ? 0.0 : g.first_step_length_mm;
  const double step_length_mm = first ? g.first_step_length_mm : g.length_mm - step_start_mm;
  const double top_mm = first ? g.first_step_height_mm : g.second_step_height_mm;
  if (!(g.stud_pitch_mm > 0.0)) return top_mm;

  // Local stud cell; the tiny epsilon keeps a step of exactly k pitches at k studs despite
  // rounding in the division.
  const double lu = u - step_start_mm;
  const double cell_u = std::floor(lu / g.stud_pitch_mm);
  const double cell_v = std::floor(v / g.stud_pitch_mm);
  const double cells_u = std::floor(step_length_mm / g.stud_pitch_mm + 1e-9);
  const double cells_v = std::floor(g.width_mm / g.stud_pitch_mm + 1e-9);
  if (cell_u >= cells_u || cell_v >= cells_v) return top_mm;
  const double du = lu - (cell_u + 0.5) * g.stud_pitch_mm;
  const double dv = v - (cell_v + 0.5) * g.stud_pitch_mm;
  const double r_mm = 0.5 * g.stud_diameter_mm;
  return du * du + dv * dv <= r_mm * r_mm ? top_mm + g.stud_height_mm : top_mm;
}

double arm_height_mm(const ArmGenerator& g, double x_mm, double y_mm) {
  const double dy = y_mm - g.center_y_mm;
  if (std::abs(dy) >= g.radius_mm) return 0.0;
  const double slope = std::tan(g.slope_deg * std::numbers::pi / 180.0);
  const double top_mm = g.height_at_start_mm - slope * (x_mm - g.start_x_mm);
  double z_mm = top_mm - g.radius_mm + std::sqrt(g.radius_mm * g.radius_mm - dy * dy);
  for (const SurfaceFeature& f : g.features) {
    const double r2 = (x_mm - f.x_mm) * (x_mm - f.x_mm) + (y_mm - f.y_mm) * (y_mm - f.y_mm);
    z_mm += f.height_mm * gaussian_fwhm(r2, f.width_mm);
  }
  return std::max(0.0, z_mm);
}

double monotone_cubic(const std::vector<std::pair<double, double>>& points, double x) {
  const std::size_t n = points.size();
  if (n == 0) return 0.0;
  if (x <= points.front().first) return points.front().second;
  if (x >= points.back().first) return points.back().second;
  const auto it = std::upper_bound(points.begin(), points.end(), x,
                                   [](double value, const auto& p) { return value < p.first; });
  const std::size_t i = static_cast<std::size_t>(it - points.begin()) - 1;  // x in [x_i, x_i+1)

  auto width = [&](std::size_t k) { return points[k + 1].first - points[k].first; };
  auto secant = [&](std::size_t k) { return (points[k + 1].second - points[k].second) / width(k); };
  // Fritsch-Butland tangent: zero at a local extremum (no overshoot past a peak), otherwise a
  // weighted harmonic mean of the neighbouring secants, which keeps each piece monotone.
  auto tangent = [&](std::size_t k) {
    if (k == 0) return secant(0);
    if (k == n - 1) return secant(n - 2);
    const double d0 = secant(k - 1);
    const double d1 = secant(k);
    if (d0 * d1 <= 0.0) return 0.0;
    const double h0 = width(k - 1);
    const double h1 = width(k);
    return 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
  };

  const double h = width(i);
  const double t = (x - points[i].first) / h;
  const double t2 = t * t;
  const double t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * points[i].second + (t3 - 2.0 * t2 + t) * h * tangent(i) +
         (-2.0 * t3 + 3.0 * t2) * points[i + 1].second + (t3 - t2) * h * tangent(i + 1);
}

double stone_height_mm(const StoneGenerator& g, double x_mm, double y_mm) {
  const double profile_mm = monotone_cubic(g.profile_x_mm_height_mm, x_mm);
  if (!(profile_mm > 0.0)) return 0.0;
  // The outline wanders slowly (15 mm lattice) so the stone is not a perfect extrusion.
  const double half_width_mm =
      g.half_width_mm *
      (1.0 + g.width_variation * value_noise(x_mm, 0.0, 15.0, g.seed ^ 0x5eedULL));
  const double q = (y_mm - g.center_y_mm) / half_width_mm;
  if (!(std::abs(q) < 1.0)) return 0.0;
  const double z_mm = profile_mm * std::sqrt(1.0 - q * q);
  // Roughness fades out over the last 2 mm above the table so the table itself stays flat.
  const double fade = std::min(1.0, z_mm / 2.0);
  const double rough_mm =
      g.roughness_mm * fade * fractal_noise(x_mm, y_mm, g.roughness_correlation_mm, g.seed, 2);
  return std::max(0.0, z_mm + rough_mm);
}

double profile_height_mm(const ProfileGenerator& g, double x_mm, double) {
  const auto& pts = g.points_x_mm_height_mm;
  if (pts.empty()) return 0.0;
  if (x_mm <= pts.front().first) return pts.front().second;
  if (x_mm >= pts.back().first) return pts.back().second;
  const auto hi = std::upper_bound(pts.begin(), pts.end(), x_mm,
                                   [](double value, const auto& p) { return value < p.first; });
  const auto lo = hi - 1;
  const double f = (x_mm - lo->first) / (hi->first - lo->first);
  return lo->second + f * (hi->second - lo->second);
}

namespace {
struct GeneratorEval {
  double x_mm;
  double y_mm;
  double operator()(const FlatGenerator& g) const { return flat_height_mm(g, x_mm, y_mm); }
  double operator()(const PlaneGenerator& g) const { return plane_height_mm(g, x_mm, y_mm); }
  double operator()(const BlockGenerator& g) const { return block_height_mm(g, x_mm, y_mm); }
  double operator()(const LegoGenerator& g) const { return lego_height_mm(g, x_mm, y_mm); }
  double operator()(const ArmGenerator& g) const { return arm_height_mm(g, x_mm, y_mm); }
  double operator()(const StoneGenerator& g) const { return stone_height_mm(g, x_mm, y_mm); }
  double operator()(const ProfileGenerator& g) const { return profile_height_mm(g, x_mm, y_mm); }
  double operator()(const TerrainGenerator& g) const { return terrain_height_mm(g, x_mm, y_mm); }
};
}  // namespace

double generator_height_mm(const HeightGenerator& g, double x_mm, double y_mm) {
  return std::visit(GeneratorEval{x_mm, y_mm}, g);
}

}  // namespace lf::sim
