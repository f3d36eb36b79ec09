#pragma once
// A scene: the object under the rig as a height field plus what it looks like (materials,
// texture). Loaded from scenes/*.yaml (format in scenes/README.md). World frame: x along the
// scan (mm), y across the camera line (mm), z up (mm, the table is z = 0).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "lf/sim/height_field.h"
#include "lf/sim/spectral_library.h"

namespace lf::sim {

/// What the surface is made of at one point: a blend of two materials scaled by a texture gain.
struct SurfacePoint {
  std::uint8_t material_a = 0;
  std::uint8_t material_b = 0;
  float mix = 0.0f;      ///< 0 = all material_a, 1 = all material_b
  float texture = 1.0f;  ///< multiplicative brightness texture, around 1
};

/// Brightness texture over the whole surface: gain = max(0, 1 + amplitude * n), n a 3-octave
/// fractal value noise in [-1, 1] with lattice spacing correlation_mm. amplitude 0 = uniform.
struct SurfaceTexture {
  double amplitude = 0.0;
  double correlation_mm = 1.0;
  std::uint64_t seed = 0;
};

/// How a region decides which points it covers.
enum class RegionShape {
  kRectangle,  ///< the bounds
  kEllipse,    ///< the ellipse inscribed in the bounds
  kStripes,    ///< bars across y inside the bounds, repeating along x (period_mm, duty)
  kVeins,      ///< inside the bounds where |value noise| < vein_threshold, with soft edges
};

/// A patch of one material painted over the base. Regions are painted in order, later on top.
struct SurfaceRegion {
  RegionShape shape = RegionShape::kRectangle;
  std::uint8_t material = 0;  ///< index into Scene::materials
  double x_min_mm = -std::numeric_limits<double>::infinity();
  double x_max_mm = std::numeric_limits<double>::infinity();
  double y_min_mm = -std::numeric_limits<double>::infinity();
  double y_max_mm = std::numeric_limits<double>::infinity();
  /// Stripes: bars start at x_min_mm; each period_mm the first duty fraction is this material.
  double period_mm = 1.0;
  double duty = 0.5;
  /// Veins: noise lattice spacing, the |noise| threshold (0..1, wider veins when larger), seed.
  double vein_correlation_mm = 5.0;
  double vein_threshold = 0.1;
  std::uint64_t vein_seed = 0;
  /// Only where the surface stands higher than this (e.g. brick tops, not the table between).
  double min_height_mm = -std::numeric_limits<double>::infinity();
  /// 0..1: how mirror-like the region is; the laser model turns this into glare / dropouts.
  double specular = 0.0;
};

/// A hot spot of lamp light on the surface: intensity * exp(-2 r^2 / radius_mm^2), i.e. radius_mm
/// is the 1/e^2 radius. intensity is relative (0 = no extra light); the laser model decides how
/// much light blinds it.
struct LampSpot {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double radius_mm = 1.0;
  double intensity = 0.0;
};

struct Scene {
  std::string name;         ///< file stem, e.g. "lego" (or the file's `name` key)
  std::string description;  ///< from the YAML, says where the dimensions come from
  HeightField height;
  /// Materials used by this scene, indexed by SurfacePoint::material_*.
  std::vector<Material> materials;

  double scan_start_x_mm = 0.0;  ///< world x of the camera line when the scan starts
  double scan_length_mm = 0.0;   ///< how far the scan goes
  double track_y_mm = 0.0;       ///< world y of the laser track (the camera line's centre)

  /// The surface layout: base material everywhere, texture, then regions painted in order.
  std::uint8_t base_material = 0;
  SurfaceTexture texture;
  std::vector<SurfaceRegion> regions;
  std::vector<LampSpot> lamps;

  double height_mm(double x_mm, double y_mm) const { return height.at(x_mm, y_mm); }
  /// Evaluated from the layout on each call (no raster), so stripe and region edges stay sharp at
  /// any camera resolution. Where a soft edge blends into a point already blended, the weaker of
  /// the two earlier materials is dropped (a SurfacePoint holds two).
  SurfacePoint surface_at(double x_mm, double y_mm) const;
  /// Diffuse reflectance at the laser's wavelength (670 nm), 0..1: the blend of the two
  /// materials' reflectance times the texture, clamped. With no materials, a white (1.0) target.
  double laser_reflectance(double x_mm, double y_mm) const;
  /// 0..1: how specular the surface is here (regions' `specular`, blended like materials).
  double specular_at(double x_mm, double y_mm) const;
  /// Sum of the lamp hot spots at this point (relative units, 0 when there are none).
  double lamp_irradiance_at(double x_mm, double y_mm) const;
};

/// The laser's wavelength, at which laser_reflectance samples the spectra.
inline constexpr double kLaserWavelengthNm = 670.0;

/// Loads and validates a scene file. Throws lf::InputError naming the file, line and key.
Scene load_scene(const std::string& path);
/// The same from YAML text; name_for_errors prefixes error messages, gives the default scene
/// name (its stem) and the directory that relative image paths are resolved against.
Scene load_scene_from_string(const std::string& yaml_text, const std::string& name_for_errors);

}  // namespace lf::sim
