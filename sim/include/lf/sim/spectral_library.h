#pragma once
// Diffuse reflectance spectra of the materials in the thesis scenes, for the camera (all bands)
// and the laser (670 nm).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lf::sim {

/// A named material: diffuse reflectance (0..1) as control points (wavelength nm, reflectance),
/// sorted by wavelength, joined by straight lines and held flat beyond the first and last point.
struct Material {
  std::string name;
  std::vector<std::pair<double, double>> spectrum_nm_reflectance;

  /// Reflectance at each wavelength (nm): linear interpolation, clamped to the end values.
  std::vector<float> sample(const std::vector<double>& wavelengths_nm) const;
  /// The same interpolation at one wavelength; 0 for an empty spectrum.
  double reflectance_at(double wavelength_nm) const;
};

/// The built-in material of that name. Throws lf::InputError listing the known names otherwise.
const Material& builtin_material(std::string_view name);
/// All built-in materials, in a fixed order.
const std::vector<Material>& builtin_materials();
/// Comma-separated names of the built-in materials, for error messages.
std::string builtin_material_names();

}  // namespace lf::sim
