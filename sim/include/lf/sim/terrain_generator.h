#pragma once
// `terrain`: seeded relief of an object 35-45 mm long resting on the table, for evaluation sets
// written by no one on the project (scenes/README.md: the tuning and held-out sets). Everything
// random is drawn once, when the scene loads, from the seed: the parameters a file leaves out
// from one std::mt19937_64 stream, the layout (scarp curves, terrace hill, tile offset) from a
// second one, and the fine relief is seeded hash noise. Uniforms are taken from the engine's bits
// directly (53 bits -> [0, 1)), not through std::uniform_real_distribution, whose output the
// standard leaves to each library: the same file gives a bit-identical grid everywhere.
//
// Object frame: u = x - start_x_mm along the track, v = y - center_y_mm across it. Every kind's
// height is 0 (the table) outside its footprint and clamped to 0..kTerrainMaxHeightMm.
//
// fractal   footprint u in [0, L], |v| <= W/2. z = taper * (C T(u / L) + (H - C) n(u, v)), H =
//           height_mm, C = climb_mm; T the long climb: climb s(t), descent 1 - s(t), ridge
//           sin^2(pi t) or valley cos^2(pi t), s(t) = 3t^2 - 2t^3; n in [0, 1] fractional Brownian
//           value noise, 0.5 + 0.5 clamp(1.6 sum_k g^k N_k / sum_k g^k, -1, 1), N_k value noise on
//           a lattice of spacing correlation_mm / 2^k, octaves down to 0.3 mm (at most 8), gain
//           g = 2^-roughness (roughness the Hurst exponent: 1 smooth, 0.1 rough; the 1.6 because
//           the sum rarely leaves +-0.6); taper = s(min(1, d / edge_mm)), d the distance to the
//           footprint's border (edge_mm 0: vertical sides). So z lies in [0, H] and climbs or falls
//           by C over the length, give or take (H - C) / 2.
// scarps    a slab at level b on the footprint u in [0, L], |v| <= W/2, cut by `count` scarps:
//           scarp i follows the curve u_i(v) = x_i + v cot(a_i) + k_i v^2 (a_i its angle to the
//           track where it crosses it, k_i a drawn bend, |k_i| <= 0.02 / mm; x_i drawn in the
//           middle half of the i-th of `count` equal stretches of [4, L - 4] mm) and raises (or
//           lowers) everything past it along +x by h_i:
//           z = b + sum_i +-h_i S(u - u_i(v)) + roughness_mm N2(u, v), S a linear ramp from 0 to 1
//           over face_mm centred on the curve (face_mm 0: a vertical step), N2 two-octave value
//           noise in [-1, 1] of spacing 6 mm. Up or down is drawn per scarp; where that would not
//           fit into 0..25 mm the scarps alternate up, down, ...; b is drawn where every level
//           stays 1 mm + roughness_mm clear of 0 and 25 mm (where two curves cross inside the
//           footprint both steps add, clamped to 0..25).
// plateaus  terraces: f = 0.65 P(u) Q(v) + 0.35 n2(u, v) with P = sin(pi w(u)) peaking at a
//           drawn u_p (w piecewise linear, 0.5 at u_p), Q = cos(pi v / W), n2 two-octave value
//           noise in [0, 1] of spacing correlation_mm; thresholds t_k = 0.12 + 0.64 (k - 1) / n,
//           k = 1..n (n = levels); terrace k stands at k H / n: z = sum_k (H / n) R(d_k), d_k =
//           (f - t_k) / |grad f| the distance in mm to the contour f = t_k, R a ramp from 0 to 1
//           over side_mm centred on it (side_mm 0: a vertical step). Tops are exactly flat away
//           from the sides; the top terrace always includes the hill's peak (u_p, 0), where
//           f >= 0.65 > t_n (<= 0.632).
// tile      a plinth (length_mm x width_mm, plinth_height_mm) turned by angle_deg about its
//           centre, its x extent starting at start_x_mm, and on it a tile (tile_length_mm x
//           tile_width_mm, tile_height_mm) turned by tile_angle_deg, its centre offset from the
//           plinth's by a drawn vector shrunk until the tile lies on the plinth. Vertical edges: z
//           is plinth_height_mm inside the plinth, plus tile_height_mm inside the tile, else 0.
// dome      an ellipse of axes length_mm x width_mm turned by angle_deg, its x extent starting at
//           start_x_mm; inside it (rho < 1, rho the ellipse's normalised radius) a spherical cap of
//           height c = height_mm - rim_mm over radius a = length_mm / 2, stretched across the axis,
//           stands on a vertical rim rim_mm tall: z = rim_mm + sqrt(R^2 - rho^2 a^2) - (R - c),
//           R = (a^2 + c^2) / (2 c), plus roughness_mm N2 faded in over 2 mm from the rim.
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace lf::sim {

/// Highest terrain anywhere: the Z stage reaches +-45 mm around focus; 25 mm keeps clear of it.
inline constexpr double kTerrainMaxHeightMm = 25.0;
/// The object starts at least this far after the scan start, so that the pre-run (the laser
/// 13.65 mm ahead of the camera line, X backed up 3 mm further) sees only the table.
inline constexpr double kTerrainMinLeadMm = 20.0;

inline constexpr int kTerrainMaxScarps = 5;

enum class TerrainKind { kFractal, kScarps, kPlateaus, kTile, kDome };
inline constexpr TerrainKind kTerrainKinds[] = {TerrainKind::kFractal, TerrainKind::kScarps,
                                                TerrainKind::kPlateaus, TerrainKind::kTile,
                                                TerrainKind::kDome};
std::string_view terrain_kind_name(TerrainKind kind);
/// The kind a file without `kind` gets: the five in turn, seed 1 fractal, 2 scarps, ..., 5 dome,
/// 6 fractal again (seed 0 dome).
TerrainKind terrain_kind_of_seed(std::uint64_t seed);

enum class TerrainTrend { kClimb, kDescent, kRidge, kValley };

/// The `terrain` keys. terrain_defaults() fills every one from the seed; a file overrides some.
struct TerrainParams {
  TerrainKind kind = TerrainKind::kFractal;
  std::uint64_t seed = 1;
  double start_x_mm = 20.0;  ///< first x of the object (>= scan start + kTerrainMinLeadMm)
  double length_mm = 40.0;   ///< along its own axis (fractal, scarps, plateaus: along x)
  double width_mm = 40.0;
  double center_y_mm = 0.0;
  double height_mm = 20.0;  ///< fractal: relief's top; plateaus: the top terrace; dome: the apex
  // fractal
  double climb_mm = 14.0;  ///< the long climb C, 0..height_mm
  TerrainTrend trend = TerrainTrend::kClimb;
  double roughness = 0.7;        ///< Hurst exponent, 0.1..1
  double correlation_mm = 12.0;  ///< fractal: largest noise scale; plateaus: outline wiggle
  double edge_mm = 1.0;          ///< fractal: taper width at the footprint's border
  // scarps
  int count = 2;  ///< 1..kTerrainMaxScarps
  /// Per scarp (the first `count` are used): its height and its angle to the track at the track
  /// (90: straight across). A file's scarp_height_mm / scarp_angle_deg sets every one.
  std::vector<double> scarp_heights_mm{8.0, 8.0, 8.0, 8.0, 8.0};
  std::vector<double> scarp_angles_deg{90.0, 90.0, 90.0, 90.0, 90.0};
  double face_mm = 0.2;
  double roughness_mm = 0.3;  ///< scarps and dome: fine relief amplitude
  // plateaus
  int levels = 3;
  double side_mm = 0.3;
  // tile (angle_deg also turns the dome)
  double plinth_height_mm = 5.0;
  double tile_height_mm = 8.0;
  double angle_deg = 20.0;
  double tile_angle_deg = 35.0;
  double tile_length_mm = 22.0;
  double tile_width_mm = 16.0;
  // dome
  double rim_mm = 6.0;
};

/// Every key drawn from `seed` for `kind`, the object starting at start_x_mm on center_y_mm.
TerrainParams terrain_defaults(TerrainKind kind, std::uint64_t seed, double start_x_mm,
                               double center_y_mm);
/// Whether a tile of the given size and turn relative to the plinth fits on it when centred.
bool terrain_tile_fits(const TerrainParams& p);

/// `terrain`: the parameters plus the layout drawn from them and the seed (make_terrain).
struct TerrainGenerator {
  TerrainParams p;
  struct Scarp {
    double u_mm;  ///< where the curve crosses the track
    double cot;   ///< du/dv at the track
    double bend_per_mm;
    double rise_mm;  ///< signed: positive steps up along +x
  };
  std::vector<Scarp> scarps;
  double base_mm = 0.0;       ///< scarps: the slab's level before the first
  double peak_u_mm = 20.0;    ///< plateaus: where the hill peaks
  double center_x_mm = 40.0;  ///< tile and dome: the plinth's / ellipse's centre
  double tile_dx_mm = 0.0;    ///< tile: its centre relative to the plinth's
  double tile_dy_mm = 0.0;
};

/// The layout of validated parameters (p as terrain_defaults() or a file gives them).
TerrainGenerator make_terrain(const TerrainParams& p);
double terrain_height_mm(const TerrainGenerator& g, double x_mm, double y_mm);
/// The first and last x the object covers (its footprint's extent along the track).
std::pair<double, double> terrain_x_extent_mm(const TerrainParams& p);

}  // namespace lf::sim
