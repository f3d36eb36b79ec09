#include "lf/sim/terrain_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "lf/sim/scene_generators.h"

namespace lf::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// splitmix64's finaliser, to derive unrelated streams and noise seeds from one seed.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform draws from the engine's own bits: mt19937_64's sequence is fixed by the standard, the
// distributions' arithmetic is not.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double unit() { return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double a, double b) { return a + (b - a) * unit(); }
  int integer(int lo, int hi) {  // lo..hi inclusive
    return std::min(hi, lo + static_cast<int>(unit() * (hi - lo + 1)));
  }
  double sign() { return unit() < 0.5 ? -1.0 : 1.0; }

 private:
  std::mt19937_64 rng_;
};

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }
double clamp01(double t) { return std::clamp(t, 0.0, 1.0); }

// A ramp from 0 to 1 over width_mm centred on d_mm = 0; a unit step where the width is 0.
double ramp(double d_mm, double width_mm) {
  if (!(width_mm > 0.0)) return d_mm >= 0.0 ? 1.0 : 0.0;
  return clamp01(d_mm / width_mm + 0.5);
}

// (x, y) in the frame of a rectangle or ellipse centred on (cx, cy) and turned by angle_rad.
std::pair<double, double> to_frame(double x, double y, double cx, double cy, double angle_rad) {
  const double dx = x - cx, dy = y - cy;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

// Half the x extent of a length x width rectangle turned by angle_rad.
double rectangle_half_extent_mm(double length_mm, double width_mm, double angle_rad) {
  return 0.5 * length_mm * std::abs(std::cos(angle_rad)) +
         0.5 * width_mm * std::abs(std::sin(angle_rad));
}

double ellipse_half_extent_mm(double length_mm, double width_mm, double angle_rad) {
  const double a = 0.5 * length_mm * std::cos(angle_rad);
  const double b = 0.5 * width_mm * std::sin(angle_rad);
  return std::sqrt(a * a + b * b);
}

// Whether a tile of l x w turned by rel_rad, centred at (dx, dy) in the plinth's frame, lies on a
// plinth of L x W (all four corners inside).
bool tile_on_plinth(double l, double w, double rel_rad, double dx, double dy, double L, double W) {
  constexpr double kSlackMm = 1e-9;
  const double c = std::cos(rel_rad), s = std::sin(rel_rad);
  for (const double su : {-0.5, 0.5}) {
    for (const double sv : {-0.5, 0.5}) {
      const double px = dx + c * su * l - s * sv * w;
      const double py = dy + s * su * l + c * sv * w;
      if (std::abs(px) > 0.5 * L + kSlackMm || std::abs(py) > 0.5 * W + kSlackMm) return false;
    }
  }
  return true;
}

// Fractional Brownian value noise in [0, 1]: octaves of value noise, each at half the spacing and
// 2^-hurst the weight of the one before, down to 0.3 mm (at most 8), normalised by the weights.
double fbm01(double u, double v, double correlation_mm, double hurst, std::uint64_t seed) {
  const double gain = std::pow(2.0, -hurst);
  double sum = 0.0, weights = 0.0, weight = 1.0, scale_mm = correlation_mm;
  for (int k = 0; k < 8 && (k == 0 || scale_mm >= 0.3); ++k) {
    sum += weight * value_noise(u, v, scale_mm, mix64(seed + static_cast<std::uint64_t>(k)));
    weights += weight;
    weight *= gain;
    scale_mm *= 0.5;
  }
  // The sum rarely leaves +-0.6 of its +-1: stretched by 1.6 the relief uses the height it is
  // given, and the few points past +-1 are held there.
  return 0.5 + 0.5 * std::clamp(1.6 * sum / weights, -1.0, 1.0);
}

double trend(TerrainTrend t, double s) {
  switch (t) {
    case TerrainTrend::kClimb:
      return smoothstep(s);
    case TerrainTrend::kDescent:
      return 1.0 - smoothstep(s);
    case TerrainTrend::kRidge:
      return std::pow(std::sin(std::numbers::pi * s), 2);
    case TerrainTrend::kValley:
      return std::pow(std::cos(std::numbers::pi * s), 2);
  }
  return 0.0;
}

// The plateaus' field f, whose contours are the terraces' outlines.
double plateau_field(const TerrainGenerator& g, double u, double v) {
  const TerrainParams& p = g.p;
  const double w = u < g.peak_u_mm ? 0.5 * u / g.peak_u_mm
                                   : 0.5 + 0.5 * (u - g.peak_u_mm) / (p.length_mm - g.peak_u_mm);
  const double hill = std::sin(std::numbers::pi * clamp01(w)) *
                      std::cos(std::numbers::pi * std::clamp(v / p.width_mm, -0.5, 0.5));
  const double noise = 0.5 + 0.5 * fractal_noise(u, v, p.correlation_mm, mix64(p.seed ^ 0x91a7), 2);
  return 0.65 * hill + 0.35 * noise;
}

double fractal_height(const TerrainGenerator& g, double u, double v) {
  const TerrainParams& p = g.p;
  const double d_mm = std::min({u, p.length_mm - u, 0.5 * p.width_mm - std::abs(v)});
  const double taper = p.edge_mm > 0.0 ? smoothstep(clamp01(d_mm / p.edge_mm)) : 1.0;
  const double n = fbm01(u, v, p.correlation_mm, p.roughness, p.seed);
  return taper * (p.climb_mm * trend(p.trend, u / p.length_mm) + (p.height_mm - p.climb_mm) * n);
}

double scarps_height(const TerrainGenerator& g, double u, double v) {
  const TerrainParams& p = g.p;
  double z = g.base_mm;
  for (const TerrainGenerator::Scarp& s : g.scarps) {
    const double curve_u = s.u_mm + s.cot * v + s.bend_per_mm * v * v;
    z += s.rise_mm * ramp(u - curve_u, p.face_mm);
  }
  if (p.roughness_mm > 0.0)
    z += p.roughness_mm * fractal_noise(u, v, 6.0, mix64(p.seed ^ 0x5ca4), 2);
  return z;
}

double plateaus_height(const TerrainGenerator& g, double u, double v) {
  const TerrainParams& p = g.p;
  const double f = plateau_field(g, u, v);
  constexpr double kH = 0.01;  // mm, for the gradient by central differences
  const double fx = (plateau_field(g, u + kH, v) - plateau_field(g, u - kH, v)) / (2.0 * kH);
  const double fy = (plateau_field(g, u, v + kH) - plateau_field(g, u, v - kH)) / (2.0 * kH);
  const double grad = std::max(std::hypot(fx, fy), 1e-9);  // per mm
  const double step_mm = p.height_mm / p.levels;
  double z = 0.0;
  for (int k = 1; k <= p.levels; ++k) {
    const double t = 0.12 + 0.64 * (k - 1) / p.levels;
    z += step_mm * ramp((f - t) / grad, p.side_mm);
  }
  return z;
}

double tile_height(const TerrainGenerator& g, double x, double y) {
  const TerrainParams& p = g.p;
  constexpr double kOnGridMm = 1e-6;  // closed sides, as the block generator's
  const double a = p.angle_deg * kDegToRad;
  const auto [pu, pv] = to_frame(x, y, g.center_x_mm, p.center_y_mm, a);
  if (std::abs(pu) > 0.5 * p.length_mm + kOnGridMm || std::abs(pv) > 0.5 * p.width_mm + kOnGridMm)
    return 0.0;
  const double c = std::cos(a), s = std::sin(a);
  const double tx = g.center_x_mm + c * g.tile_dx_mm - s * g.tile_dy_mm;
  const double ty = p.center_y_mm + s * g.tile_dx_mm + c * g.tile_dy_mm;
  const auto [tu, tv] = to_frame(x, y, tx, ty, p.tile_angle_deg * kDegToRad);
  const bool on_tile = std::abs(tu) <= 0.5 * p.tile_length_mm + kOnGridMm &&
                       std::abs(tv) <= 0.5 * p.tile_width_mm + kOnGridMm;
  return p.plinth_height_mm + (on_tile ? p.tile_height_mm : 0.0);
}

double dome_height(const TerrainGenerator& g, double x, double y) {
  const TerrainParams& p = g.p;
  const auto [pu, pv] = to_frame(x, y, g.center_x_mm, p.center_y_mm, p.angle_deg * kDegToRad);
  const double a = 0.5 * p.length_mm, b = 0.5 * p.width_mm;
  const double rho2 = (pu / a) * (pu / a) + (pv / b) * (pv / b);
  if (rho2 >= 1.0) return 0.0;
  const double cap_mm = p.height_mm - p.rim_mm;
  double z = p.rim_mm;
  if (cap_mm > 0.0) {
    const double r_mm = (a * a + cap_mm * cap_mm) / (2.0 * cap_mm);
    z += std::sqrt(std::max(0.0, r_mm * r_mm - rho2 * a * a)) - (r_mm - cap_mm);
  }
  if (p.roughness_mm > 0.0) {
    const double fade = std::min(1.0, (1.0 - std::sqrt(rho2)) * std::min(a, b) / 2.0);
    z += p.roughness_mm * fade * fractal_noise(pu, pv, 6.0, mix64(p.seed ^ 0xd03e), 2);
  }
  return z;
}

}  // namespace

std::string_view terrain_kind_name(TerrainKind kind) {
  switch (kind) {
    case TerrainKind::kFractal:
      return "fractal";
    case TerrainKind::kScarps:
      return "scarps";
    case TerrainKind::kPlateaus:
      return "plateaus";
    case TerrainKind::kTile:
      return "tile";
    case TerrainKind::kDome:
      return "dome";
  }
  return "?";
}

TerrainKind terrain_kind_of_seed(std::uint64_t seed) { return kTerrainKinds[(seed % 5 + 4) % 5]; }

TerrainParams terrain_defaults(TerrainKind kind, std::uint64_t seed, double start_x_mm,
                               double center_y_mm) {
  TerrainParams p;
  p.kind = kind;
  p.seed = seed;
  p.start_x_mm = start_x_mm;
  p.center_y_mm = center_y_mm;
  // One stream; every kind draws its keys in a fixed order, so a file that sets one key leaves
  // the others as the seed alone gives them.
  Draw d(mix64(seed) ^ 0x7e5a1dULL);
  p.length_mm = d.uniform(35.0, 45.0);
  p.width_mm = d.uniform(30.0, 45.0);
  switch (kind) {
    case TerrainKind::kFractal:
      p.height_mm = d.uniform(16.0, 25.0);
      p.climb_mm = p.height_mm * d.uniform(0.6, 0.8);
      p.trend = static_cast<TerrainTrend>(d.integer(0, 3));
      p.roughness = d.uniform(0.3, 0.8);
      p.correlation_mm = d.uniform(8.0, 16.0);
      p.edge_mm = 1.0;
      break;
    case TerrainKind::kScarps:
      p.count = d.integer(1, 3);
      for (double& h : p.scarp_heights_mm) h = d.uniform(3.0, 15.0);
      for (double& a : p.scarp_angles_deg) a = d.uniform(50.0, 130.0);
      p.face_mm = 0.2;
      p.roughness_mm = 0.3;
      break;
    case TerrainKind::kPlateaus:
      p.levels = d.integer(2, 4);
      p.height_mm = d.uniform(12.0, 25.0);
      p.side_mm = 0.3;
      p.correlation_mm = d.uniform(8.0, 15.0);
      break;
    case TerrainKind::kTile: {
      p.width_mm = d.uniform(20.0, 30.0);
      p.plinth_height_mm = d.uniform(3.0, 8.0);
      p.tile_height_mm = d.uniform(4.0, std::min(12.0, kTerrainMaxHeightMm - p.plinth_height_mm));
      p.angle_deg = d.sign() * d.uniform(10.0, 35.0);
      p.tile_angle_deg = p.angle_deg + d.sign() * d.uniform(5.0, 25.0);
      p.tile_length_mm = p.length_mm * d.uniform(0.45, 0.7);
      p.tile_width_mm = p.width_mm * d.uniform(0.5, 0.8);
      while (!terrain_tile_fits(p)) {  // a turned tile may need to be smaller to fit
        p.tile_length_mm *= 0.95;
        p.tile_width_mm *= 0.95;
      }
      break;
    }
    case TerrainKind::kDome:
      p.width_mm = d.uniform(28.0, 40.0);
      p.height_mm = d.uniform(12.0, 25.0 - 0.15);
      p.rim_mm = p.height_mm * d.uniform(0.2, 0.45);
      p.angle_deg = d.uniform(-30.0, 30.0);
      p.roughness_mm = 0.15;
      break;
  }
  return p;
}

bool terrain_tile_fits(const TerrainParams& p) {
  return tile_on_plinth(p.tile_length_mm, p.tile_width_mm,
                        (p.tile_angle_deg - p.angle_deg) * kDegToRad, 0.0, 0.0, p.length_mm,
                        p.width_mm);
}

TerrainGenerator make_terrain(const TerrainParams& p) {
  TerrainGenerator g;
  g.p = p;
  Draw d(mix64(p.seed) ^ 0x1a40e7ULL);  // the layout's own stream
  switch (p.kind) {
    case TerrainKind::kFractal:
      break;
    case TerrainKind::kScarps: {
      // One scarp per stretch of the length, 4 mm clear of the ends, in the middle half of it.
      const int n = std::clamp(p.count, 1, kTerrainMaxScarps);
      const double span_mm = p.length_mm - 8.0;
      std::vector<double> sign(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const double a = 4.0 + span_mm * i / n, b = 4.0 + span_mm * (i + 1) / n;
        const double angle = p.scarp_angles_deg[static_cast<std::size_t>(i)] * kDegToRad;
        g.scarps.push_back({a + (b - a) * d.uniform(0.25, 0.75), std::cos(angle) / std::sin(angle),
                            d.uniform(-0.02, 0.02), 0.0});
        sign[static_cast<std::size_t>(i)] = d.sign();
      }
      // Levels above 1 mm plus the roughness (the slab stands clear of the table) and below the
      // cap by as much; drawn directions where they fit, else alternating (each scarp <= 15 mm).
      const double margin_mm = 1.0 + p.roughness_mm;
      const auto span = [&](const std::vector<double>& s, double& lo, double& hi) {
        double c = 0.0;
        lo = hi = 0.0;
        for (int i = 0; i < n; ++i) {
          c += s[static_cast<std::size_t>(i)] * p.scarp_heights_mm[static_cast<std::size_t>(i)];
          lo = std::min(lo, c);
          hi = std::max(hi, c);
        }
      };
      double lo = 0.0, hi = 0.0;
      span(sign, lo, hi);
      if (hi - lo > kTerrainMaxHeightMm - 2.0 * margin_mm) {
        for (int i = 0; i < n; ++i) sign[static_cast<std::size_t>(i)] = i % 2 == 0 ? 1.0 : -1.0;
        span(sign, lo, hi);
      }
      for (int i = 0; i < n; ++i) {
        g.scarps[static_cast<std::size_t>(i)].rise_mm =
            sign[static_cast<std::size_t>(i)] * p.scarp_heights_mm[static_cast<std::size_t>(i)];
      }
      const double base_lo = margin_mm - lo, base_hi = kTerrainMaxHeightMm - margin_mm - hi;
      g.base_mm = base_hi > base_lo ? d.uniform(base_lo, base_hi) : std::max(base_lo, 0.0);
      break;
    }
    case TerrainKind::kPlateaus:
      g.peak_u_mm = p.length_mm * d.uniform(0.3, 0.7);
      break;
    case TerrainKind::kTile: {
      const double a = p.angle_deg * kDegToRad;
      g.center_x_mm = p.start_x_mm + rectangle_half_extent_mm(p.length_mm, p.width_mm, a);
      double dx = d.uniform(-0.5, 0.5) * (p.length_mm - p.tile_length_mm);
      double dy = d.uniform(-0.5, 0.5) * (p.width_mm - p.tile_width_mm);
      const double rel = (p.tile_angle_deg - p.angle_deg) * kDegToRad;
      for (int i = 0; i < 200 && !tile_on_plinth(p.tile_length_mm, p.tile_width_mm, rel, dx, dy,
                                                 p.length_mm, p.width_mm);
           ++i) {
        dx *= 0.9;
        dy *= 0.9;
      }
      if (!tile_on_plinth(p.tile_length_mm, p.tile_width_mm, rel, dx, dy, p.length_mm, p.width_mm))
        dx = dy = 0.0;  // centred it fits (the parser checks terrain_tile_fits)
      g.tile_dx_mm = dx;
      g.tile_dy_mm = dy;
      break;
    }
    case TerrainKind::kDome:
      g.center_x_mm =
          p.start_x_mm + ellipse_half_extent_mm(p.length_mm, p.width_mm, p.angle_deg * kDegToRad);
      break;
  }
  return g;
}

std::pair<double, double> terrain_x_extent_mm(const TerrainParams& p) {
  const double a = p.angle_deg * kDegToRad;
  switch (p.kind) {
    case TerrainKind::kTile:
      return {p.start_x_mm,
              p.start_x_mm + 2.0 * rectangle_half_extent_mm(p.length_mm, p.width_mm, a)};
    case TerrainKind::kDome:
      return {p.start_x_mm,
              p.start_x_mm + 2.0 * ellipse_half_extent_mm(p.length_mm, p.width_mm, a)};
    default:
      return {p.start_x_mm, p.start_x_mm + p.length_mm};
  }
}

double terrain_height_mm(const TerrainGenerator& g, double x_mm, double y_mm) {
  const TerrainParams& p = g.p;
  const double u = x_mm - p.start_x_mm, v = y_mm - p.center_y_mm;
  double z = 0.0;
  switch (p.kind) {
    case TerrainKind::kTile:
      z = tile_height(g, x_mm, y_mm);
      break;
    case TerrainKind::kDome:
      z = dome_height(g, x_mm, y_mm);
      break;
    default: {
      // Closed, to a rounding error of the grid's coordinates, as the block generator's.
      constexpr double kOnGridMm = 1e-6;
      if (u < -kOnGridMm || u > p.length_mm + kOnGridMm ||
          std::abs(v) > 0.5 * p.width_mm + kOnGridMm)
        return 0.0;
      if (p.kind == TerrainKind::kFractal) z = fractal_height(g, u, v);
      if (p.kind == TerrainKind::kScarps) z = scarps_height(g, u, v);
      if (p.kind == TerrainKind::kPlateaus) z = plateaus_height(g, u, v);
    }
  }
  return std::clamp(z, 0.0, kTerrainMaxHeightMm);
}

}  // namespace lf::sim
