// Parsing of the `height: {generator: ...}` map of a scene file into a HeightGenerator.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scene_yaml.h"
#include "terrain_yaml.h"

namespace lf::sim::scene_yaml {
namespace {

std::vector<std::pair<double, double>> parse_profile_points(const Context& ctx, const YAML::Node& n,
                                                            const std::string& pp) {
  const YAML::Node list = as_list(ctx, n, pp);
  if (list.size() < 2) fail(ctx, list.Mark(), pp, "needs at least two [x_mm, height_mm] points");
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto pt = as_pair(ctx, list[i], item_path(pp, i));
    if (i > 0 && !(pt.first > points.back().first)) {
      fail(ctx, list[i].Mark(), item_path(pp, i),
           "x must increase (" + fmt(pt.first) + " after " + fmt(points.back().first) + ")");
    }
    if (pt.second < 0.0)
      fail(ctx, list[i].Mark(), item_path(pp, i),
           "height must be >= 0 (got " + fmt(pt.second) + ")");
    points.push_back(pt);
  }
  return points;
}

using R = Range;
constexpr auto kRequired = std::nullopt;

// Each generator reads its own keys from the `height:` map `n`. Shapes centre on the laser track
// unless told otherwise.

FlatGenerator parse_flat(const Context& ctx, const YAML::Node& n) {
  const MapReader r(ctx, n, "height", {"generator", "height_mm"});
  return FlatGenerator{r.number("height_mm", 0.0, R::kNonNegative)};
}

PlaneGenerator parse_plane(const Context& ctx, const YAML::Node& n, const Scene& s) {
  const MapReader r(ctx, n, "height",
                    {"generator", "start_x_mm", "height_at_start_mm", "rise_mm", "run_mm"});
  return PlaneGenerator{r.number("start_x_mm", s.scan_start_x_mm),
                        r.number("height_at_start_mm", kRequired, R::kNonNegative),
                        r.number("rise_mm", kRequired),
                        r.number("run_mm", kRequired, R::kPositive)};
}

BlockGenerator parse_block(const Context& ctx, const YAML::Node& n, const Scene& s) {
  const MapReader r(
      ctx, n, "height",
      {"generator", "start_x_mm", "length_mm", "width_mm", "center_y_mm", "height_mm"});
  return BlockGenerator{
      r.number("start_x_mm", kRequired), r.number("length_mm", kRequired, R::kPositive),
      r.number("width_mm", kRequired, R::kPositive), r.number("center_y_mm", s.track_y_mm),
      r.number("height_mm", kRequired, R::kPositive)};
}

LegoGenerator parse_lego(const Context& ctx, const YAML::Node& n, const Scene& s) {
  const MapReader r(ctx, n, "height",
                    {"generator", "start_x_mm", "length_mm", "first_step_length_mm",
                     "first_step_height_mm", "second_step_height_mm", "width_mm", "center_y_mm",
                     "stud_height_mm", "stud_diameter_mm", "stud_pitch_mm"});
  LegoGenerator g;
  g.start_x_mm = r.number("start_x_mm", kRequired);
  g.length_mm = r.number("length_mm", g.length_mm, R::kPositive);
  g.first_step_length_mm = r.number("first_step_length_mm", 0.5 * g.length_mm, R::kPositive);
  if (g.first_step_length_mm >= g.length_mm) {
    fail(ctx, r.get("first_step_length_mm").Mark(), r.path("first_step_length_mm"),
         "must be < length_mm (" + fmt(g.length_mm) + ")");
  }
  g.first_step_height_mm = r.number("first_step_height_mm", g.first_step_height_mm, R::kPositive);
  g.second_step_height_mm =
      r.number("second_step_height_mm", g.second_step_height_mm, R::kPositive);
  g.width_mm = r.number("width_mm", g.width_mm, R::kPositive);
  g.center_y_mm = r.number("center_y_mm", s.track_y_mm);
  g.stud_height_mm = r.number("stud_height_mm", g.stud_height_mm, R::kNonNegative);
  g.stud_diameter_mm = r.number("stud_diameter_mm", g.stud_diameter_mm, R::kPositive);
  g.stud_pitch_mm = r.number("stud_pitch_mm", g.stud_pitch_mm, R::kPositive);
  return g;
}

// Craters and bumps are the same Gaussian feature with opposite sign.
void read_arm_features(const MapReader& r, ArmGenerator& g) {
  for (const auto& [key, amp_key, sign] :
       {std::tuple{"craters", "depth_mm", -1.0}, std::tuple{"bumps", "height_mm", 1.0}}) {
    if (!r.has(key)) continue;
    const YAML::Node list = as_list(r.ctx(), r.get(key), r.path(key));
    for (std::size_t i = 0; i < list.size(); ++i) {
      const MapReader f(r.ctx(), list[i], item_path(r.path(key), i),
                        {"x_mm", "y_mm", amp_key, "width_mm"});
      g.features.push_back({f.number("x_mm", kRequired), f.number("y_mm", g.center_y_mm),
                            sign * f.number(amp_key, kRequired, R::kPositive),
                            f.number("width_mm", kRequired, R::kPositive)});
    }
  }
}

ArmGenerator parse_arm(const Context& ctx, const YAML::Node& n, const Scene& s) {
  const MapReader r(ctx, n, "height",
                    {"generator", "start_x_mm", "height_at_start_mm", "slope_deg", "radius_mm",
                     "center_y_mm", "craters", "bumps"});
  ArmGenerator g;
  g.start_x_mm = r.number("start_x_mm", s.scan_start_x_mm);
  g.height_at_start_mm = r.number("height_at_start_mm", kRequired, R::kPositive);
  g.slope_deg = r.number("slope_deg", g.slope_deg);
  if (std::abs(g.slope_deg) >= 80.0)
    fail(ctx, r.get("slope_deg").Mark(), r.path("slope_deg"), "must be within +-80 degrees");
  g.radius_mm = r.number("radius_mm", g.radius_mm, R::kPositive);
  g.center_y_mm = r.number("center_y_mm", s.track_y_mm);
  read_arm_features(r, g);
  return g;
}

StoneGenerator parse_stone(const Context& ctx, const YAML::Node& n, const Scene& s) {
  const MapReader r(ctx, n, "height",
                    {"generator", "profile_mm", "center_y_mm", "half_width_mm", "width_variation",
                     "roughness_mm", "roughness_correlation_mm", "seed"});
  StoneGenerator g;
  g.profile_x_mm_height_mm =
      parse_profile_points(ctx, r.require("profile_mm"), r.path("profile_mm"));
  g.center_y_mm = r.number("center_y_mm", s.track_y_mm);
  g.half_width_mm = r.number("half_width_mm", g.half_width_mm, R::kPositive);
  g.width_variation = r.number("width_variation", g.width_variation, R::kFraction);
  if (g.width_variation > 0.9)
    fail(ctx, r.get("width_variation").Mark(), r.path("width_variation"), "must be <= 0.9");
  g.roughness_mm = r.number("roughness_mm", g.roughness_mm, R::kNonNegative);
  g.roughness_correlation_mm =
      r.number("roughness_correlation_mm", g.roughness_correlation_mm, R::kPositive);
  if (r.has("seed")) g.seed = as_seed(ctx, r.get("seed"), r.path("seed"));
  return g;
}

ProfileGenerator parse_profile(const Context& ctx, const YAML::Node& n) {
  const MapReader r(ctx, n, "height", {"generator", "profile_mm"});
  return ProfileGenerator{parse_profile_points(ctx, r.require("profile_mm"), r.path("profile_mm"))};
}

}  // namespace

HeightGenerator parse_generator(const Context& ctx, const YAML::Node& n, const Scene& s) {
  if (!n.IsMap()) {
    fail(ctx, n.Mark(), "height",
         "expected a mapping with 'generator' or 'image', got " + describe(n));
  }
  if (n["image"].IsDefined())
    fail(ctx, n["image"].Mark(), "height.image", "give generator or image, not both");
  const YAML::Node gn = n["generator"];
  if (!gn.IsDefined())
    fail(ctx, n.Mark(), "height.generator", "missing required key (or give image)");
  const std::string name = as_string(ctx, gn, "height.generator");
  if (name == "flat") return parse_flat(ctx, n);
  if (name == "plane") return parse_plane(ctx, n, s);
  if (name == "block") return parse_block(ctx, n, s);
  if (name == "lego") return parse_lego(ctx, n, s);
  if (name == "arm") return parse_arm(ctx, n, s);
  if (name == "stone") return parse_stone(ctx, n, s);
  if (name == "profile") return parse_profile(ctx, n);
  if (name == "terrain") return parse_terrain(ctx, n, s);
  fail(ctx, gn.Mark(), "height.generator",
       "unknown generator '" + name +
           "' (known: flat, plane, block, lego, arm, stone, profile, terrain)");
}

}  // namespace lf::sim::scene_yaml
