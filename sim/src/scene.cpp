#include "lf/sim/scene.h"

#include <algorithm>
#include <cmath>

#include "lf/sim/scene_generators.h"

namespace lf::sim {
namespace {

// The texture uses three octaves: enough grain for the passive focus measures to see structure
// at the camera's 0.055 mm pixels when correlation_mm is a few tenths of a mm.
constexpr int kTextureOctaves = 3;

bool in_bounds(const SurfaceRegion& r, double x_mm, double y_mm) {
  return x_mm >= r.x_min_mm && x_mm < r.x_max_mm && y_mm >= r.y_min_mm && y_mm < r.y_max_mm;
}

// Fraction (0..1) of the region's material at this point, before the height condition.
double shape_coverage(const SurfaceRegion& r, double x_mm, double y_mm) {
  if (!in_bounds(r, x_mm, y_mm)) return 0.0;
  switch (r.shape) {
    case RegionShape::kRectangle:
      return 1.0;
    case RegionShape::kEllipse: {
      const double u = (x_mm - 0.5 * (r.x_min_mm + r.x_max_mm)) / (0.5 * (r.x_max_mm - r.x_min_mm));
      const double v = (y_mm - 0.5 * (r.y_min_mm + r.y_max_mm)) / (0.5 * (r.y_max_mm - r.y_min_mm));
      return u * u + v * v <= 1.0 ? 1.0 : 0.0;
    }
    case RegionShape::kStripes: {
      // Unbounded stripes are phased from x = 0 so the pattern does not depend on infinities.
      const double origin_mm = std::isfinite(r.x_min_mm) ? r.x_min_mm : 0.0;
      const double phase_mm =
          x_mm - origin_mm - r.period_mm * std::floor((x_mm - origin_mm) / r.period_mm);
      return phase_mm < r.duty * r.period_mm ? 1.0 : 0.0;
    }
    case RegionShape::kVeins: {
      const double a = std::abs(value_noise(x_mm, y_mm, r.vein_correlation_mm, r.vein_seed));
      // Full material in the inner half of the vein, fading to none at the threshold.
      return std::clamp((r.vein_threshold - a) / (0.5 * r.vein_threshold), 0.0, 1.0);
    }
  }
  return 0.0;
}

struct Painted {
  SurfacePoint point;
  double specular = 0.0;
};

Painted paint(const Scene& s, double x_mm, double y_mm) {
  Painted out;
  out.point.material_a = s.base_material;
  out.point.material_b = s.base_material;
  for (const SurfaceRegion& r : s.regions) {
    const double c = shape_coverage(r, x_mm, y_mm);
    if (c <= 0.0) continue;
    // Most regions have no height condition: skip the look-up for them.
    if (std::isfinite(r.min_height_mm) && !(s.height.at(x_mm, y_mm) > r.min_height_mm)) continue;
    SurfacePoint& p = out.point;
    if (c >= 1.0) {
      p.material_a = r.material;
      p.material_b = r.material;
      p.mix = 0.0f;
    } else {
      const std::uint8_t dominant = p.mix < 0.5f ? p.material_a : p.material_b;
      p.material_a = dominant;
      p.material_b = r.material;
      p.mix = static_cast<float>(c);
    }
    out.specular = out.specular * (1.0 - c) + r.specular * c;
  }
  return out;
}

}  // namespace

SurfacePoint Scene::surface_at(double x_mm, double y_mm) const {
  SurfacePoint p = paint(*this, x_mm, y_mm).point;
  if (texture.amplitude != 0.0) {
    const double n =
        fractal_noise(x_mm, y_mm, texture.correlation_mm, texture.seed, kTextureOctaves);
    p.texture = static_cast<float>(std::max(0.0, 1.0 + texture.amplitude * n));
  }
  return p;
}

double Scene::laser_reflectance(double x_mm, double y_mm) const {
  const SurfacePoint p = surface_at(x_mm, y_mm);
  double r = 1.0;
  if (!materials.empty()) {
    const std::size_t last = materials.size() - 1;
    const double ra =
        materials[std::min<std::size_t>(p.material_a, last)].reflectance_at(kLaserWavelengthNm);
    const double rb =
        materials[std::min<std::size_t>(p.material_b, last)].reflectance_at(kLaserWavelengthNm);
    r = ra + (rb - ra) * p.mix;
  }
  return std::clamp(r * p.texture, 0.0, 1.0);
}

double Scene::specular_at(double x_mm, double y_mm) const {
  return std::clamp(paint(*this, x_mm, y_mm).specular, 0.0, 1.0);
}

double Scene::lamp_irradiance_at(double x_mm, double y_mm) const {
  double sum = 0.0;
  for (const LampSpot& l : lamps) {
    const double r2 = (x_mm - l.x_mm) * (x_mm - l.x_mm) + (y_mm - l.y_mm) * (y_mm - l.y_mm);
    sum += l.intensity * std::exp(-2.0 * r2 / (l.radius_mm * l.radius_mm));
  }
  return sum;
}

}  // namespace lf::sim
