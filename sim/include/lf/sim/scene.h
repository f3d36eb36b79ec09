#pragma once
// A scene: the object under the rig as a height field plus what it looks like (materials,
// texture). Loaded from scenes/*.yaml (format in scenes/README.md). World frame: x along the
// scan (mm), y across the camera line (mm), z up (mm, the table is z = 0).
#include <cstdint>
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

struct Scene {
  std::string name;         ///< file stem, e.g. "lego"
  std::string description;  ///< from the YAML, says where the dimensions come from
  HeightField height;
  /// Materials used by this scene, indexed by SurfacePoint::material_*.
  std::vector<Material> materials;

  double scan_start_x_mm = 0.0;  ///< world x of the camera line when the scan starts
  double scan_length_mm = 0.0;   ///< how far the scan goes
  double track_y_mm = 0.0;       ///< world y of the laser track (the camera line's centre)

  double height_mm(double x_mm, double y_mm) const { return height.at(x_mm, y_mm); }
  SurfacePoint surface_at(double x_mm, double y_mm) const;
  /// Diffuse reflectance at the laser's wavelength (670 nm), 0..1.
  double laser_reflectance(double x_mm, double y_mm) const;
};

/// Loads and validates a scene file. Throws lf::InputError naming the file, line and key.
Scene load_scene(const std::string& path);

}  // namespace lf::sim
