#include "lf/sim/spectral_library.h"

#include "lf/core/input_error.h"

namespace lf::sim {

double Material::reflectance_at(double wavelength_nm) const {
  const auto& pts = spectrum_nm_reflectance;
  if (pts.empty()) return 0.0;
  if (wavelength_nm <= pts.front().first) return pts.front().second;
  if (wavelength_nm >= pts.back().first) return pts.back().second;
  // A dozen points at most: a linear scan beats a binary search's bookkeeping.
  std::size_t i = 1;
  while (pts[i].first < wavelength_nm) ++i;
  const auto& [x0, y0] = pts[i - 1];
  const auto& [x1, y1] = pts[i];
  const double t = (wavelength_nm - x0) / (x1 - x0);
  return y0 + (y1 - y0) * t;
}

std::vector<float> Material::sample(const std::vector<double>& wavelengths_nm) const {
  std::vector<float> out;
  out.reserve(wavelengths_nm.size());
  for (double w : wavelengths_nm) out.push_back(static_cast<float>(reflectance_at(w)));
  return out;
}

// Shapes are qualitative: typical curves of each material class over the VNIR range, not
// measurements of the thesis samples. What matters for the twin is contrast between materials,
// the value at the 670 nm laser line, and smooth band-to-band structure for the camera.
const std::vector<Material>& builtin_materials() {
  static const std::vector<Material> kMaterials = {
      // Fair skin: haemoglobin dips near 540/575 nm, steep rise after 600, NIR plateau, water dip
      // near 970 nm.
      {"skin",
       {{400, 0.22},
        {450, 0.28},
        {500, 0.33},
        {540, 0.30},
        {560, 0.33},
        {575, 0.31},
        {600, 0.45},
        {650, 0.56},
        {700, 0.61},
        {800, 0.63},
        {970, 0.52},
        {1000, 0.54}}},
      // Open wound / granulation tissue: blood-rich, dark below 600 nm, lower NIR than skin.
      {"wound",
       {{400, 0.08},
        {500, 0.07},
        {540, 0.05},
        {575, 0.05},
        {600, 0.12},
        {650, 0.25},
        {700, 0.32},
        {800, 0.38},
        {900, 0.36},
        {1000, 0.34}}},
      // Ketchup: lycopene red, very low below 580 nm, edge at 600-620, moderate NIR.
      {"ketchup",
       {{400, 0.04},
        {500, 0.04},
        {570, 0.05},
        {600, 0.20},
        {620, 0.35},
        {650, 0.42},
        {700, 0.45},
        {800, 0.45},
        {1000, 0.40}}},
      // Mayonnaise: scattering emulsion, off-white with a yellowish blue deficit, water dip ~970.
      {"mayonnaise",
       {{400, 0.55},
        {450, 0.68},
        {500, 0.78},
        {600, 0.82},
        {700, 0.82},
        {800, 0.80},
        {970, 0.72},
        {1000, 0.74}}},
      // Light wood (pine-like): lignin absorbs blue, reflectance climbs through red to NIR.
      {"wood",
       {{400, 0.15},
        {450, 0.22},
        {500, 0.30},
        {550, 0.38},
        {600, 0.45},
        {650, 0.52},
        {700, 0.57},
        {800, 0.62},
        {900, 0.64},
        {1000, 0.65}}},
      // Red ABS: red pigment edge near 600 nm, organic pigments are bright in the NIR.
      {"lego_red",
       {{400, 0.06},
        {500, 0.05},
        {580, 0.06},
        {600, 0.35},
        {620, 0.60},
        {650, 0.70},
        {700, 0.72},
        {800, 0.74},
        {1000, 0.75}}},
      // Yellow ABS: absorbs blue, edge near 500-530 nm, bright from green on.
      {"lego_yellow",
       {{400, 0.07},
        {450, 0.08},
        {500, 0.25},
        {530, 0.60},
        {560, 0.75},
        {600, 0.80},
        {700, 0.82},
        {1000, 0.82}}},
      // Blue ABS: blue peak near 450 nm, dark red (low at 670 nm), NIR rise of the pigment.
      {"lego_blue",
       {{400, 0.25},
        {450, 0.40},
        {480, 0.38},
        {520, 0.20},
        {560, 0.08},
        {600, 0.05},
        {650, 0.05},
        {700, 0.15},
        {750, 0.50},
        {800, 0.70},
        {1000, 0.75}}},
      // White ABS: TiO2 filler, absorption edge below ~420 nm, flat and bright above.
      {"lego_white",
       {{400, 0.45}, {420, 0.80}, {450, 0.88}, {600, 0.90}, {800, 0.88}, {1000, 0.85}}},
      // Grey stone (granite-like): dull, nearly flat with a slight rise to the NIR.
      {"stone",
       {{400, 0.18},
        {500, 0.22},
        {600, 0.26},
        {700, 0.28},
        {800, 0.30},
        {900, 0.31},
        {1000, 0.31}}},
      // Yellow (iron-oxide stained) vein: low blue, rise to 650-750, broad Fe3+ dip near 900 nm.
      {"stone_yellow",
       {{400, 0.08},
        {450, 0.10},
        {500, 0.15},
        {550, 0.28},
        {600, 0.40},
        {650, 0.45},
        {750, 0.50},
        {900, 0.42},
        {1000, 0.46}}},
      // White office paper: optical brighteners lift 430-450 nm, high and flat elsewhere.
      {"paper_white",
       {{400, 0.75}, {430, 0.88}, {450, 0.90}, {600, 0.88}, {800, 0.87}, {1000, 0.85}}},
      // Red paper: dye edge near 600 nm, white paper base shows through in the NIR.
      {"paper_red",
       {{400, 0.10},
        {500, 0.07},
        {580, 0.10},
        {610, 0.50},
        {650, 0.75},
        {700, 0.80},
        {850, 0.82},
        {1000, 0.82}}},
      // Black print (carbon black): uniformly dark across the whole range.
      {"black_ink",
       {{400, 0.04}, {500, 0.04}, {600, 0.04}, {700, 0.042}, {800, 0.045}, {1000, 0.05}}},
      // Grey laminate lab table: neutral mid grey, slightly brighter towards the NIR.
      {"table", {{400, 0.30}, {500, 0.34}, {600, 0.36}, {700, 0.37}, {800, 0.38}, {1000, 0.38}}},
  };
  return kMaterials;
}

std::string builtin_material_names() {
  std::string names;
  for (const Material& m : builtin_materials()) {
    if (!names.empty()) names += ", ";
    names += m.name;
  }
  return names;
}

const Material& builtin_material(std::string_view name) {
  for (const Material& m : builtin_materials()) {
    if (m.name == name) return m;
  }
  throw lf::InputError("unknown material '" + std::string(name) +
                       "' (known: " + builtin_material_names() + ")");
}

}  // namespace lf::sim
