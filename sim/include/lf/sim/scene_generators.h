#pragma once
// Built-in height generators: analytic shapes of the thesis samples, evaluated once per grid point
// when a scene loads (scenes/README.md lists their YAML keys). All lengths are world mm: x along
// the scan, y across it, z up with the table at 0. Every generator is deterministic; the ones
// with irregularity take an explicit seed.
#include <cstdint>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "lf/sim/terrain_generator.h"

namespace lf::sim {

/// Smooth deterministic value noise in [-1, 1]: a hashed random value on a square lattice of
/// spacing correlation_mm, blended with a C1 smoothstep. Same inputs -> same output, no RNG state.
double value_noise(double x_mm, double y_mm, double correlation_mm, std::uint64_t seed);
/// Sum of `octaves` value-noise layers, each at half the spacing and half the weight of the one
/// before, scaled back to [-1, 1]: more small-scale detail than a single layer.
double fractal_noise(double x_mm, double y_mm, double correlation_mm, std::uint64_t seed,
                     int octaves);

/// `flat`: the same height everywhere.
struct FlatGenerator {
  double height_mm = 0.0;
};

/// `plane`: a board tilted along x, z = height_at_start_mm + (x - start_x_mm) * rise_mm / run_mm,
/// never below the table (clamped at 0) and constant across y.
struct PlaneGenerator {
  double start_x_mm = 0.0;
  double height_at_start_mm = 0.0;
  double rise_mm = 0.0;
  double run_mm = 1.0;  ///< > 0
};

/// `block`: a flat-topped rectangular block on the table, x in [start_x_mm, start_x_mm +
/// length_mm], |y - center_y_mm| <= width_mm / 2, with vertical sides (on the height grid: the
/// top spans exactly that, and the sides fall to the table over the pixel outside it).
struct BlockGenerator {
  double start_x_mm = 0.0;
  double length_mm = 50.0;
  double width_mm = 30.0;
  double center_y_mm = 0.0;
  double height_mm = 10.0;
};

/// `lego`: a two-step brick structure on the table. The first step covers x in [start_x_mm,
/// start_x_mm + first_step_length_mm), the second the rest of length_mm; both span width_mm
/// across y centred on center_y_mm. Studs (cylinders) sit on each step's top on a stud_pitch_mm
/// grid whose first centre is half a pitch in from the step's corner, as on real bricks; only
/// whole pitch cells carry a stud.
struct LegoGenerator {
  double start_x_mm = 0.0;
  double length_mm = 48.0;
  double first_step_length_mm = 24.0;
  double first_step_height_mm = 9.0;
  double second_step_height_mm = 18.0;
  double width_mm = 32.0;
  double center_y_mm = 0.0;
  double stud_height_mm = 1.8;
  double stud_diameter_mm = 4.8;
  double stud_pitch_mm = 8.0;
};

/// A Gaussian dent or lump on a surface: peak height_mm (negative for a crater) at (x_mm, y_mm),
/// width_mm is the full width at half maximum.
struct SurfaceFeature {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double height_mm = 0.0;
  double width_mm = 1.0;
};

/// `arm`: a forearm lying along x, a cylinder of radius_mm whose top line (at center_y_mm) is
/// height_at_start_mm at start_x_mm and falls by tan(slope_deg) per mm of +x (positive slope_deg:
/// the scan runs from the raised elbow down towards the wrist). Features (wound craters, bumps)
/// are added on top; the result is never below the table.
struct ArmGenerator {
  double start_x_mm = 0.0;
  double height_at_start_mm = 80.0;
  double slope_deg = 17.0;
  double radius_mm = 35.0;
  double center_y_mm = 0.0;
  std::vector<SurfaceFeature> features;
};

/// `stone`: an irregular stone. Along the track (y = center_y_mm) its height follows `profile`
/// (x mm, height mm) control points joined by a shape-preserving cubic (no overshoot, so a
/// control point at a local maximum is the maximum), held at the end values outside them. Across
/// y it falls off as a half ellipse whose half-width (half_width_mm) wanders by up to
/// width_variation (a fraction) along x, and seeded smooth roughness of roughness_mm amplitude
/// rides on top where the stone stands above the table. The exact profile is reproduced at the
/// track only up to that roughness.
struct StoneGenerator {
  std::vector<std::pair<double, double>> profile_x_mm_height_mm;  ///< >= 2, x increasing
  double center_y_mm = 0.0;
  double half_width_mm = 25.0;
  double width_variation = 0.15;
  double roughness_mm = 0.2;
  double roughness_correlation_mm = 5.0;
  std::uint64_t seed = 1;
};

/// `profile`: a measured height profile along x (for example rebuilt from a run's laser samples
/// by `linefocus replay --to-scene`): (x mm, height mm) points joined by straight lines, held at
/// the end values outside them, the same for every y.
struct ProfileGenerator {
  std::vector<std::pair<double, double>> points_x_mm_height_mm;  ///< >= 2, x increasing
};

/// `terrain`: seeded relief of an object on the table (fractal, scarps, plateaus, tile, dome),
/// for evaluation sets no one on the project shaped; formulas in lf/sim/terrain_generator.h.
using HeightGenerator =
    std::variant<FlatGenerator, PlaneGenerator, BlockGenerator, LegoGenerator, ArmGenerator,
                 StoneGenerator, ProfileGenerator, TerrainGenerator>;

double flat_height_mm(const FlatGenerator& g, double x_mm, double y_mm);
double plane_height_mm(const PlaneGenerator& g, double x_mm, double y_mm);
double block_height_mm(const BlockGenerator& g, double x_mm, double y_mm);
double lego_height_mm(const LegoGenerator& g, double x_mm, double y_mm);
double arm_height_mm(const ArmGenerator& g, double x_mm, double y_mm);
double stone_height_mm(const StoneGenerator& g, double x_mm, double y_mm);
double profile_height_mm(const ProfileGenerator& g, double x_mm, double y_mm);
/// Dispatches to the generator held by the variant.
double generator_height_mm(const HeightGenerator& g, double x_mm, double y_mm);

/// The shape-preserving (Fritsch-Butland) cubic through control points (x increasing), held at
/// the end values outside them. Exposed for the stone and its tests.
double monotone_cubic(const std::vector<std::pair<double, double>>& points, double x);

}  // namespace lf::sim
