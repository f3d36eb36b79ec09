// Parsing of the `height: {generator: terrain, ...}` map: every key a file leaves out comes from
// terrain_defaults() for the seed, every key it gives is checked against its range.
#include <algorithm>
#include <cmath>
#include <string>

#include "terrain_yaml.h"

namespace lf::sim::scene_yaml {
namespace {

// A number in [lo, hi] ((lo, hi] when lo_open), the default when the key is absent.
double bounded(const MapReader& r, std::string_view key, double def, double lo, double hi,
               bool lo_open = false) {
  const double v = r.number(key, def);
  if (!r.has(key)) return v;
  if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi)) {
    fail(r.ctx(), r.get(key).Mark(), r.path(key),
         std::string("must be in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "] (got " +
             fmt(v) + ")");
  }
  return v;
}

int whole(const MapReader& r, std::string_view key, int def, int lo, int hi) {
  const double v = bounded(r, key, def, lo, hi);
  if (v != std::floor(v))
    fail(r.ctx(), r.get(key).Mark(), r.path(key), "must be a whole number (got " + fmt(v) + ")");
  return static_cast<int>(v);
}

// The keys every kind has.
void read_common(const MapReader& r, const Scene& s, TerrainParams& p) {
  const double earliest_mm = s.scan_start_x_mm + kTerrainMinLeadMm;
  p.start_x_mm = r.number("start_x_mm", p.start_x_mm);
  if (p.start_x_mm < earliest_mm - 1e-9) {
    fail(r.ctx(), r.get("start_x_mm").Mark(), r.path("start_x_mm"),
         "must be >= scan.start_x_mm + " + fmt(kTerrainMinLeadMm) + " = " + fmt(earliest_mm) +
             " (got " + fmt(p.start_x_mm) + "): the pre-run must see only the table");
  }
  p.length_mm = bounded(r, "length_mm", p.length_mm, 20.0, 100.0);
  p.width_mm = bounded(r, "width_mm", p.width_mm, 10.0, 90.0);
  p.center_y_mm = r.number("center_y_mm", p.center_y_mm);
}

TerrainKind kind_named(const Context& ctx, const YAML::Node& n, const std::string& path) {
  const std::string name = as_string(ctx, n, path);
  for (const TerrainKind k : kTerrainKinds) {
    if (terrain_kind_name(k) == name) return k;
  }
  fail(ctx, n.Mark(), path,
       "unknown kind '" + name + "' (known: fractal, scarps, plateaus, tile, dome)");
}

TerrainTrend trend_named(const MapReader& r, TerrainTrend def) {
  if (!r.has("trend")) return def;
  const std::string name = as_string(r.ctx(), r.get("trend"), r.path("trend"));
  if (name == "climb") return TerrainTrend::kClimb;
  if (name == "descent") return TerrainTrend::kDescent;
  if (name == "ridge") return TerrainTrend::kRidge;
  if (name == "valley") return TerrainTrend::kValley;
  fail(r.ctx(), r.get("trend").Mark(), r.path("trend"),
       "unknown trend '" + name + "' (known: climb, descent, ridge, valley)");
}

// A default that scales with a key the file gave: what the seed drew, as a share of what the
// seed drew for the key it depends on.
double scaled(double drawn, double drawn_base, double base) {
  return drawn_base > 0.0 ? drawn * base / drawn_base : drawn;
}

// The highest point any kind may reach.
constexpr double kTopMm = kTerrainMaxHeightMm;

// Each kind reads its own keys over `d`, what the seed drew.
TerrainParams fractal_params(const Context& ctx, const YAML::Node& n, const Scene& s,
                             const TerrainParams& d) {
  const MapReader r(
      ctx, n, "height",
      {"generator", "kind", "seed", "start_x_mm", "length_mm", "width_mm", "center_y_mm",
       "height_mm", "climb_mm", "trend", "roughness", "correlation_mm", "edge_mm"});
  TerrainParams p = d;
  read_common(r, s, p);
  p.height_mm = bounded(r, "height_mm", d.height_mm, 0.0, kTopMm, true);
  p.climb_mm =
      bounded(r, "climb_mm", scaled(d.climb_mm, d.height_mm, p.height_mm), 0.0, p.height_mm);
  p.trend = trend_named(r, d.trend);
  p.roughness = bounded(r, "roughness", d.roughness, 0.1, 1.0);
  p.correlation_mm = bounded(r, "correlation_mm", d.correlation_mm, 2.0, 50.0);
  p.edge_mm = bounded(r, "edge_mm", d.edge_mm, 0.0, 10.0);
  return p;
}

TerrainParams scarps_params(const Context& ctx, const YAML::Node& n, const Scene& s,
                            const TerrainParams& d) {
  const MapReader r(
      ctx, n, "height",
      {"generator", "kind", "seed", "start_x_mm", "length_mm", "width_mm", "center_y_mm", "count",
       "scarp_height_mm", "scarp_angle_deg", "face_mm", "roughness_mm"});
  TerrainParams p = d;
  read_common(r, s, p);
  p.count = whole(r, "count", d.count, 1, kTerrainMaxScarps);
  // One height or angle in the file is every scarp's; the seed draws each one otherwise.
  if (r.has("scarp_height_mm")) {
    const double h = bounded(r, "scarp_height_mm", 0.0, 0.0, 15.0, true);
    std::fill(p.scarp_heights_mm.begin(), p.scarp_heights_mm.end(), h);
  }
  if (r.has("scarp_angle_deg")) {
    const double a = bounded(r, "scarp_angle_deg", 90.0, 20.0, 160.0);
    std::fill(p.scarp_angles_deg.begin(), p.scarp_angles_deg.end(), a);
  }
  p.face_mm = bounded(r, "face_mm", d.face_mm, 0.0, 3.0);
  p.roughness_mm = bounded(r, "roughness_mm", d.roughness_mm, 0.0, 2.0);
  return p;
}

TerrainParams plateaus_params(const Context& ctx, const YAML::Node& n, const Scene& s,
                              const TerrainParams& d) {
  const MapReader r(ctx, n, "height",
                    {"generator", "kind", "seed", "start_x_mm", "length_mm", "width_mm",
                     "center_y_mm", "height_mm", "levels", "side_mm", "correlation_mm"});
  TerrainParams p = d;
  read_common(r, s, p);
  p.height_mm = bounded(r, "height_mm", d.height_mm, 0.0, kTopMm, true);
  p.levels = whole(r, "levels", d.levels, 1, 5);
  p.side_mm = bounded(r, "side_mm", d.side_mm, 0.0, 5.0);
  p.correlation_mm = bounded(r, "correlation_mm", d.correlation_mm, 2.0, 50.0);
  return p;
}

// A size the seed drew shrinks until the turned tile fits on the plinth; a size the file gave
// must fit as it is.
void fit_tile(const MapReader& r, TerrainParams& p) {
  const bool sized = r.has("tile_length_mm") || r.has("tile_width_mm");
  for (int i = 0; i < 200 && !sized && !terrain_tile_fits(p); ++i) {
    p.tile_length_mm *= 0.95;
    p.tile_width_mm *= 0.95;
  }
  if (!terrain_tile_fits(p)) {
    const std::string key = r.has("tile_length_mm") ? "tile_length_mm" : "tile_width_mm";
    fail(r.ctx(), r.has(key) ? r.get(key).Mark() : r.node().Mark(), r.path(key),
         "the tile (" + fmt(p.tile_length_mm) + " x " + fmt(p.tile_width_mm) + " mm, turned " +
             fmt(p.tile_angle_deg - p.angle_deg) + " deg on the plinth) does not fit on the " +
             fmt(p.length_mm) + " x " + fmt(p.width_mm) + " mm plinth");
  }
}

TerrainParams tile_params(const Context& ctx, const YAML::Node& n, const Scene& s,
                          const TerrainParams& d) {
  const MapReader r(ctx, n, "height",
                    {"generator", "kind", "seed", "start_x_mm", "length_mm", "width_mm",
                     "center_y_mm", "plinth_height_mm", "tile_height_mm", "angle_deg",
                     "tile_angle_deg", "tile_length_mm", "tile_width_mm"});
  TerrainParams p = d;
  read_common(r, s, p);
  p.plinth_height_mm = bounded(r, "plinth_height_mm", d.plinth_height_mm, 0.0, kTopMm - 1.0, true);
  p.tile_height_mm =
      bounded(r, "tile_height_mm", std::min(d.tile_height_mm, kTopMm - p.plinth_height_mm), 0.0,
              kTopMm, true);
  if (p.plinth_height_mm + p.tile_height_mm > kTopMm + 1e-9) {
    fail(ctx, r.get("tile_height_mm").Mark(), r.path("tile_height_mm"),
         "plinth_height_mm + tile_height_mm must be <= " + fmt(kTopMm) + " (got " +
             fmt(p.plinth_height_mm + p.tile_height_mm) + ")");
  }
  p.angle_deg = bounded(r, "angle_deg", d.angle_deg, -60.0, 60.0);
  // The tile's turn follows the plinth's unless given.
  p.tile_angle_deg =
      bounded(r, "tile_angle_deg", p.angle_deg + (d.tile_angle_deg - d.angle_deg), -90.0, 90.0);
  p.tile_length_mm =
      bounded(r, "tile_length_mm", scaled(d.tile_length_mm, d.length_mm, p.length_mm), 0.0,
              p.length_mm, true);
  p.tile_width_mm = bounded(r, "tile_width_mm", scaled(d.tile_width_mm, d.width_mm, p.width_mm),
                            0.0, p.width_mm, true);
  fit_tile(r, p);
  return p;
}

TerrainParams dome_params(const Context& ctx, const YAML::Node& n, const Scene& s,
                          const TerrainParams& d) {
  const MapReader r(ctx, n, "height",
                    {"generator", "kind", "seed", "start_x_mm", "length_mm", "width_mm",
                     "center_y_mm", "height_mm", "rim_mm", "angle_deg", "roughness_mm"});
  TerrainParams p = d;
  read_common(r, s, p);
  p.height_mm = bounded(r, "height_mm", d.height_mm, 0.0, kTopMm, true);
  p.rim_mm = bounded(r, "rim_mm", scaled(d.rim_mm, d.height_mm, p.height_mm), 0.0, p.height_mm);
  p.angle_deg = bounded(r, "angle_deg", d.angle_deg, -90.0, 90.0);
  p.roughness_mm =
      bounded(r, "roughness_mm", std::min(d.roughness_mm, kTopMm - p.height_mm), 0.0, 2.0);
  if (p.height_mm + p.roughness_mm > kTopMm + 1e-9) {
    fail(ctx, r.get("roughness_mm").Mark(), r.path("roughness_mm"),
         "height_mm + roughness_mm must be <= " + fmt(kTopMm) + " (got " +
             fmt(p.height_mm + p.roughness_mm) + ")");
  }
  return p;
}

}  // namespace

HeightGenerator parse_terrain(const Context& ctx, const YAML::Node& n, const Scene& s) {
  // The seed and the kind first: the kind decides which other keys belong.
  std::uint64_t seed = 1;
  if (n["seed"].IsDefined()) seed = as_seed(ctx, n["seed"], "height.seed");
  const TerrainKind kind = n["kind"].IsDefined() ? kind_named(ctx, n["kind"], "height.kind")
                                                 : terrain_kind_of_seed(seed);
  const TerrainParams d =
      terrain_defaults(kind, seed, s.scan_start_x_mm + kTerrainMinLeadMm, s.track_y_mm);
  switch (kind) {
    case TerrainKind::kFractal:
      return make_terrain(fractal_params(ctx, n, s, d));
    case TerrainKind::kScarps:
      return make_terrain(scarps_params(ctx, n, s, d));
    case TerrainKind::kPlateaus:
      return make_terrain(plateaus_params(ctx, n, s, d));
    case TerrainKind::kTile:
      return make_terrain(tile_params(ctx, n, s, d));
    case TerrainKind::kDome:
      return make_terrain(dome_params(ctx, n, s, d));
  }
  return make_terrain(d);
}

}  // namespace lf::sim::scene_yaml
