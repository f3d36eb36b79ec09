// Scene file parsing and validation (format: scenes/README.md). Every error is one lf::InputError
// line "<file>:<line>: <key path>: <problem>" so a user can jump straight to the mistake.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/sim/scene.h"
#include "lf/sim/scene_generators.h"

namespace lf::sim {
namespace {

// Half the camera line (1600 px * 0.055 mm / 2 = 44 mm) plus 1 mm, so edge pixels never sample
// the clamped border of the grid.
constexpr double kCameraHalfWidthMm = 45.0;
// The pre-run backs off by the laser-to-FOV distance (13.65 mm) and the laser looks 13.65 mm
// ahead of the line, so the grid must reach this far beyond both ends of the scan.
constexpr double kScanMarginMm = 20.0;
// 80 MB of floats: far above any thesis scene (a 0.1 mm grid of 2000 x 900) yet bounded.
constexpr double kMaxGridSamples = 20e6;
constexpr double kMaxMmPerPx = 2.0;  // coarser would blur studs, stripes and craters away

struct Context {
  std::string file;
  std::filesystem::path dir;  // relative image paths start here
};

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

[[noreturn]] void fail(const Context& ctx, const YAML::Mark& mark, const std::string& path,
                       const std::string& problem) {
  std::string msg = ctx.file;
  if (mark.line >= 0) msg += ":" + std::to_string(mark.line + 1);
  msg += ": " + (path.empty() ? std::string() : path + ": ") + problem;
  std::replace(msg.begin(), msg.end(), '\n', ' ');  // keys and YAML text may hold newlines
  std::replace(msg.begin(), msg.end(), '\r', ' ');
  throw lf::InputError(msg);
}

std::string describe(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing";
  return "'" + n.Scalar() + "'";
}

std::string join_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string item_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

enum class Range { kAny, kPositive, kNonNegative, kFraction /* [0, 1] */, kOpenFraction };

double as_number(const Context& ctx, const YAML::Node& n, const std::string& path,
                 Range range = Range::kAny) {
  // A quoted "10" is a string in YAML; accepting it would hide a typo'd type.
  double v = 0.0;
  if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<double>::decode(n, v)) {
    fail(ctx, n.Mark(), path, "expected a number, got " + describe(n));
  }
  if (!std::isfinite(v)) fail(ctx, n.Mark(), path, "must be finite, got " + n.Scalar());
  const bool ok = range == Range::kAny || (range == Range::kPositive && v > 0.0) ||
                  (range == Range::kNonNegative && v >= 0.0) ||
                  (range == Range::kFraction && v >= 0.0 && v <= 1.0) ||
                  (range == Range::kOpenFraction && v > 0.0 && v < 1.0);
  if (!ok) {
    static constexpr const char* kWhat[] = {"", "must be > 0", "must be >= 0", "must be in [0, 1]",
                                            "must be in (0, 1)"};
    fail(ctx, n.Mark(), path,
         std::string(kWhat[static_cast<int>(range)]) + " (got " + fmt(v) + ")");
  }
  return v;
}

std::string as_string(const Context& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) fail(ctx, n.Mark(), path, "expected a string, got " + describe(n));
  return n.Scalar();
}

bool as_bool(const Context& ctx, const YAML::Node& n, const std::string& path) {
  bool v = false;
  if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<bool>::decode(n, v)) {
    fail(ctx, n.Mark(), path, "expected true or false, got " + describe(n));
  }
  return v;
}

std::uint64_t as_seed(const Context& ctx, const YAML::Node& n, const std::string& path) {
  long long v = 0;
  if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<long long>::decode(n, v) || v < 0) {
    fail(ctx, n.Mark(), path, "expected a non-negative integer, got " + describe(n));
  }
  return static_cast<std::uint64_t>(v);
}

/// [a, b] of two numbers.
std::pair<double, double> as_pair(const Context& ctx, const YAML::Node& n,
                                  const std::string& path) {
  if (!n.IsSequence() || n.size() != 2) {
    fail(ctx, n.Mark(), path, "expected a list of two numbers [a, b], got " + describe(n));
  }
  return {as_number(ctx, n[0], item_path(path, 0)), as_number(ctx, n[1], item_path(path, 1))};
}

std::pair<double, double> as_range(const Context& ctx, const YAML::Node& n,
                                   const std::string& path) {
  const auto r = as_pair(ctx, n, path);
  if (!(r.first < r.second)) {
    fail(ctx, n.Mark(), path,
         "empty range [" + fmt(r.first) + ", " + fmt(r.second) +
             "]: the second value must be larger");
  }
  return r;
}

YAML::Node as_list(const Context& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence()) fail(ctx, n.Mark(), path, "expected a list, got " + describe(n));
  return n;
}

/// A mapping whose keys are checked against the allowed set on construction.
class MapReader {
 public:
  MapReader(const Context& ctx, const YAML::Node& node, std::string path,
            std::initializer_list<std::string_view> allowed)
      : ctx_(ctx), node_(node), path_(std::move(path)) {
    std::string expected;
    for (std::string_view k : allowed) expected += (expected.empty() ? "" : ", ") + std::string(k);
    if (!node.IsMap()) {
      fail(ctx, node.Mark(), path_.empty() ? "(top level)" : path_,
           "expected a mapping (keys: " + expected + "), got " + describe(node));
    }
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : describe(kv.first);
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(ctx, kv.first.Mark(), join_path(path_, key),
             "unknown key (expected one of: " + expected + ")");
      }
      if (!seen.insert(key).second)
        fail(ctx, kv.first.Mark(), join_path(path_, key), "duplicate key");
    }
  }

  bool has(std::string_view key) const { return node_[std::string(key)].IsDefined(); }
  std::string path(std::string_view key) const { return join_path(path_, key); }
  YAML::Node get(std::string_view key) const { return node_[std::string(key)]; }
  YAML::Node require(std::string_view key) const {
    if (!has(key)) fail(ctx_, node_.Mark(), path(key), "missing required key");
    return get(key);
  }
  /// Required when def is empty.
  double number(std::string_view key, std::optional<double> def, Range range = Range::kAny) const {
    if (!has(key) && def) return *def;
    return as_number(ctx_, require(key), path(key), range);
  }
  std::uint8_t material(std::string_view key, const std::vector<Material>& listed) const;

  const Context& ctx() const { return ctx_; }
  const YAML::Node& node() const { return node_; }

 private:
  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
};

std::uint8_t MapReader::material(std::string_view key, const std::vector<Material>& listed) const {
  const YAML::Node n = require(key);
  const std::string name = as_string(ctx_, n, path(key));
  for (std::size_t i = 0; i < listed.size(); ++i) {
    if (listed[i].name == name) return static_cast<std::uint8_t>(i);
  }
  try {
    builtin_material(name);  // unknown: its message lists the known names
  } catch (const lf::InputError& e) {
    fail(ctx_, n.Mark(), path(key), e.what());
  }
  fail(ctx_, n.Mark(), path(key), "material '" + name + "' is not in the scene's materials list");
}

std::vector<Material> parse_materials(const Context& ctx, const YAML::Node& n) {
  std::vector<Material> out;
  as_list(ctx, n, "materials");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = item_path("materials", i);
    const std::string name = as_string(ctx, n[i], p);
    const Material* m = nullptr;
    try {
      m = &builtin_material(name);
    } catch (const lf::InputError& e) {
      fail(ctx, n[i].Mark(), p, e.what());
    }
    for (const Material& listed : out) {
      if (listed.name == name) fail(ctx, n[i].Mark(), p, "material '" + name + "' is listed twice");
    }
    out.push_back(*m);
  }
  if (out.empty()) fail(ctx, n.Mark(), "materials", "list at least one material");
  return out;
}

struct GridSpec {
  double mm_per_px = 0.1;
  double x_min_mm = 0.0;
  double y_min_mm = 0.0;
  int nx = 1;
  int ny = 1;
};

GridSpec parse_grid(const Context& ctx, const YAML::Node& root_node, const Scene& s) {
  // The default ranges are exactly what the camera and laser need around the scan.
  std::pair<double, double> xr{s.scan_start_x_mm - kScanMarginMm,
                               s.scan_start_x_mm + s.scan_length_mm + kScanMarginMm};
  std::pair<double, double> yr{s.track_y_mm - kCameraHalfWidthMm,
                               s.track_y_mm + kCameraHalfWidthMm};
  GridSpec g;
  const YAML::Node n = root_node["grid"];
  // Mark() throws on an absent node: blame the whole grid, or the file's start without one.
  const YAML::Mark grid_mark = n.IsDefined() ? n.Mark() : root_node.Mark();
  YAML::Mark x_mark = grid_mark;
  YAML::Mark y_mark = grid_mark;
  if (n.IsDefined()) {
    MapReader r(ctx, n, "grid", {"mm_per_px", "x_range_mm", "y_range_mm"});
    g.mm_per_px = r.number("mm_per_px", 0.1, Range::kPositive);
    if (g.mm_per_px > kMaxMmPerPx) {
      fail(ctx, r.get("mm_per_px").Mark(), "grid.mm_per_px",
           "must be <= " + fmt(kMaxMmPerPx) + " (got " + fmt(g.mm_per_px) + ")");
    }
    if (r.has("x_range_mm")) {
      xr = as_range(ctx, r.get("x_range_mm"), "grid.x_range_mm");
      x_mark = r.get("x_range_mm").Mark();
    }
    if (r.has("y_range_mm")) {
      yr = as_range(ctx, r.get("y_range_mm"), "grid.y_range_mm");
      y_mark = r.get("y_range_mm").Mark();
    }
  }
  const double need_x0 = s.scan_start_x_mm - kScanMarginMm;
  const double need_x1 = s.scan_start_x_mm + s.scan_length_mm + kScanMarginMm;
  if (xr.first > need_x0 || xr.second < need_x1) {
    fail(ctx, x_mark, "grid.x_range_mm",
         "[" + fmt(xr.first) + ", " + fmt(xr.second) + "] must cover the scan plus " +
             fmt(kScanMarginMm) + " mm each side: [" + fmt(need_x0) + ", " + fmt(need_x1) + "]");
  }
  if (yr.first > s.track_y_mm - kCameraHalfWidthMm ||
      yr.second < s.track_y_mm + kCameraHalfWidthMm) {
    fail(ctx, y_mark, "grid.y_range_mm",
         "[" + fmt(yr.first) + ", " + fmt(yr.second) +
             "] must cover the camera line, track_y_mm +- " + fmt(kCameraHalfWidthMm) + " = [" +
             fmt(s.track_y_mm - kCameraHalfWidthMm) + ", " +
             fmt(s.track_y_mm + kCameraHalfWidthMm) + "]");
  }
  // Round the sample count up (less a hair for float noise) so the grid never stops short.
  const double nx = std::ceil((xr.second - xr.first) / g.mm_per_px - 1e-9) + 1.0;
  const double ny = std::ceil((yr.second - yr.first) / g.mm_per_px - 1e-9) + 1.0;
  if (nx * ny > kMaxGridSamples) {
    fail(ctx, grid_mark, "grid",
         fmt(nx) + " x " + fmt(ny) + " samples is over the limit of " + fmt(kMaxGridSamples) +
             ": raise mm_per_px or shrink the ranges");
  }
  g.x_min_mm = xr.first;
  g.y_min_mm = yr.first;
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  return g;
}

template <typename Fn>
HeightField fill_grid(const GridSpec& g, Fn&& height_fn) {
  std::vector<float> h(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
  for (int iy = 0; iy < g.ny; ++iy) {
    // Coordinates from the index, not accumulated, so every load gives identical samples.
    const double y = g.y_min_mm + iy * g.mm_per_px;
    for (int ix = 0; ix < g.nx; ++ix) {
      const double x = g.x_min_mm + ix * g.mm_per_px;
      h[static_cast<std::size_t>(iy) * g.nx + ix] = static_cast<float>(height_fn(x, y));
    }
  }
  return HeightField(g.nx, g.ny, g.x_min_mm, g.y_min_mm, g.mm_per_px, std::move(h));
}

HeightField load_height_image(const MapReader& r, const GridSpec& grid) {
  const Context& ctx = r.ctx();
  const std::string file = as_string(ctx, r.require("image"), r.path("image"));
  const double mm_per_px = r.number("mm_per_px", std::nullopt, Range::kPositive);
  const double scale_mm = r.number("height_scale_mm", std::nullopt, Range::kPositive);
  const auto origin = r.has("origin_mm") ? as_pair(ctx, r.get("origin_mm"), r.path("origin_mm"))
                                         : std::pair<double, double>{0.0, 0.0};
  const std::filesystem::path full = ctx.dir / file;
  // Checked first so a typo'd path gives our message, not also OpenCV's log warning.
  std::error_code ec;
  const cv::Mat img = std::filesystem::is_regular_file(full, ec)
                          ? cv::imread(full.string(), cv::IMREAD_UNCHANGED)
                          : cv::Mat();
  if (img.empty())
    fail(ctx, r.get("image").Mark(), r.path("image"), "cannot read image '" + full.string() + "'");
  if (img.channels() != 1 || (img.depth() != CV_16U && img.depth() != CV_8U)) {
    fail(ctx, r.get("image").Mark(), r.path("image"),
         "expected a single-channel 8- or 16-bit image");
  }
  cv::Mat grey;
  img.convertTo(grey, CV_32F, scale_mm);
  // Columns run along +x, rows along +y; pixel (0, 0) is centred on origin_mm.
  std::vector<float> heights(grey.begin<float>(), grey.end<float>());
  const HeightField image(grey.cols, grey.rows, origin.first, origin.second, mm_per_px,
                          std::move(heights));
  return fill_grid(grid, [&](double x, double y) {
    const bool inside = x >= image.x_min_mm() && x <= image.x_max_mm() && y >= image.y_min_mm() &&
                        y <= image.y_max_mm();
    return inside ? image.at(x, y) : 0.0;  // the table around the imaged object
  });
}

/// A list of at least two [x_mm, height_mm] points, x increasing, heights >= 0.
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
  const auto none = std::nullopt;
  const double cy = s.track_y_mm;  // shapes centre on the laser track unless told otherwise
  using R = Range;
  if (name == "flat") {
    const MapReader r(ctx, n, "height", {"generator", "height_mm"});
    return FlatGenerator{r.number("height_mm", 0.0, R::kNonNegative)};
  }
  if (name == "plane") {
    const MapReader r(ctx, n, "height",
                      {"generator", "start_x_mm", "height_at_start_mm", "rise_mm", "run_mm"});
    return PlaneGenerator{r.number("start_x_mm", s.scan_start_x_mm),
                          r.number("height_at_start_mm", none, R::kNonNegative),
                          r.number("rise_mm", none), r.number("run_mm", none, R::kPositive)};
  }
  if (name == "block") {
    const MapReader r(
        ctx, n, "height",
        {"generator", "start_x_mm", "length_mm", "width_mm", "center_y_mm", "height_mm"});
    return BlockGenerator{r.number("start_x_mm", none), r.number("length_mm", none, R::kPositive),
                          r.number("width_mm", none, R::kPositive), r.number("center_y_mm", cy),
                          r.number("height_mm", none, R::kPositive)};
  }
  if (name == "lego") {
    const MapReader r(ctx, n, "height",
                      {"generator", "start_x_mm", "length_mm", "first_step_length_mm",
                       "first_step_height_mm", "second_step_height_mm", "width_mm", "center_y_mm",
                       "stud_height_mm", "stud_diameter_mm", "stud_pitch_mm"});
    LegoGenerator g;
    g.start_x_mm = r.number("start_x_mm", none);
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
    g.center_y_mm = r.number("center_y_mm", cy);
    g.stud_height_mm = r.number("stud_height_mm", g.stud_height_mm, R::kNonNegative);
    g.stud_diameter_mm = r.number("stud_diameter_mm", g.stud_diameter_mm, R::kPositive);
    g.stud_pitch_mm = r.number("stud_pitch_mm", g.stud_pitch_mm, R::kPositive);
    return g;
  }
  if (name == "arm") {
    const MapReader r(ctx, n, "height",
                      {"generator", "start_x_mm", "height_at_start_mm", "slope_deg", "radius_mm",
                       "center_y_mm", "craters", "bumps"});
    ArmGenerator g;
    g.start_x_mm = r.number("start_x_mm", s.scan_start_x_mm);
    g.height_at_start_mm = r.number("height_at_start_mm", none, R::kPositive);
    g.slope_deg = r.number("slope_deg", g.slope_deg);
    if (std::abs(g.slope_deg) >= 80.0)
      fail(ctx, r.get("slope_deg").Mark(), r.path("slope_deg"), "must be within +-80 degrees");
    g.radius_mm = r.number("radius_mm", g.radius_mm, R::kPositive);
    g.center_y_mm = r.number("center_y_mm", cy);
    // Craters and bumps are the same Gaussian feature with opposite sign.
    for (const auto& [key, amp_key, sign] :
         {std::tuple{"craters", "depth_mm", -1.0}, std::tuple{"bumps", "height_mm", 1.0}}) {
      if (!r.has(key)) continue;
      const YAML::Node list = as_list(ctx, r.get(key), r.path(key));
      for (std::size_t i = 0; i < list.size(); ++i) {
        const MapReader f(ctx, list[i], item_path(r.path(key), i),
                          {"x_mm", "y_mm", amp_key, "width_mm"});
        g.features.push_back({f.number("x_mm", none), f.number("y_mm", g.center_y_mm),
                              sign * f.number(amp_key, none, R::kPositive),
                              f.number("width_mm", none, R::kPositive)});
      }
    }
    return g;
  }
  if (name == "stone") {
    const MapReader r(ctx, n, "height",
                      {"generator", "profile_mm", "center_y_mm", "half_width_mm", "width_variation",
                       "roughness_mm", "roughness_correlation_mm", "seed"});
    StoneGenerator g;
    g.profile_x_mm_height_mm =
        parse_profile_points(ctx, r.require("profile_mm"), r.path("profile_mm"));
    g.center_y_mm = r.number("center_y_mm", cy);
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
  if (name == "profile") {
    const MapReader r(ctx, n, "height", {"generator", "profile_mm"});
    return ProfileGenerator{
        parse_profile_points(ctx, r.require("profile_mm"), r.path("profile_mm"))};
  }
  fail(ctx, gn.Mark(), "height.generator",
       "unknown generator '" + name + "' (known: flat, plane, block, lego, arm, stone, profile)");
}

SurfaceRegion parse_region(const Context& ctx, const YAML::Node& n, const std::string& path,
                           const Scene& s) {
  if (!n.IsMap()) fail(ctx, n.Mark(), path, "expected a mapping, got " + describe(n));
  if (!n["shape"].IsDefined())
    fail(ctx, n.Mark(), path + ".shape",
         "missing required key (rectangle, ellipse, stripes or veins)");
  const std::string shape = as_string(ctx, n["shape"], path + ".shape");
  SurfaceRegion g;
  auto common = [&](const MapReader& r) {
    g.material = r.material("material", s.materials);
    if (r.has("where_height_above_mm"))
      g.min_height_mm = r.number("where_height_above_mm", std::nullopt);
    if (r.has("specular"))
      g.specular = as_bool(ctx, r.get("specular"), r.path("specular")) ? 1.0 : 0.0;
  };
  auto bounds = [&](const MapReader& r) {
    if (r.has("x_range_mm"))
      std::tie(g.x_min_mm, g.x_max_mm) = as_range(ctx, r.get("x_range_mm"), r.path("x_range_mm"));
    if (r.has("y_range_mm"))
      std::tie(g.y_min_mm, g.y_max_mm) = as_range(ctx, r.get("y_range_mm"), r.path("y_range_mm"));
  };
  if (shape == "rectangle") {
    const MapReader r(
        ctx, n, path,
        {"shape", "material", "where_height_above_mm", "specular", "x_range_mm", "y_range_mm"});
    g.shape = RegionShape::kRectangle;
    common(r);
    bounds(r);
  } else if (shape == "ellipse") {
    const MapReader r(
        ctx, n, path,
        {"shape", "material", "where_height_above_mm", "specular", "center_mm", "radii_mm"});
    g.shape = RegionShape::kEllipse;
    common(r);
    const auto c = as_pair(ctx, r.require("center_mm"), r.path("center_mm"));
    const auto rad = as_pair(ctx, r.require("radii_mm"), r.path("radii_mm"));
    if (!(rad.first > 0.0 && rad.second > 0.0))
      fail(ctx, r.get("radii_mm").Mark(), r.path("radii_mm"), "both radii must be > 0");
    g.x_min_mm = c.first - rad.first;
    g.x_max_mm = c.first + rad.first;
    g.y_min_mm = c.second - rad.second;
    g.y_max_mm = c.second + rad.second;
  } else if (shape == "stripes") {
    const MapReader r(ctx, n, path,
                      {"shape", "material", "where_height_above_mm", "specular", "x_range_mm",
                       "y_range_mm", "period_mm", "duty"});
    g.shape = RegionShape::kStripes;
    common(r);
    bounds(r);
    g.period_mm = r.number("period_mm", std::nullopt, Range::kPositive);
    g.duty = r.number("duty", 0.5, Range::kOpenFraction);
  } else if (shape == "veins") {
    const MapReader r(ctx, n, path,
                      {"shape", "material", "where_height_above_mm", "specular", "x_range_mm",
                       "y_range_mm", "correlation_mm", "threshold", "seed"});
    g.shape = RegionShape::kVeins;
    common(r);
    bounds(r);
    g.vein_correlation_mm = r.number("correlation_mm", std::nullopt, Range::kPositive);
    g.vein_threshold = r.number("threshold", std::nullopt, Range::kOpenFraction);
    if (r.has("seed")) g.vein_seed = as_seed(ctx, r.get("seed"), r.path("seed"));
  } else {
    fail(ctx, n["shape"].Mark(), path + ".shape",
         "unknown shape '" + shape + "' (known: rectangle, ellipse, stripes, veins)");
  }
  return g;
}

void parse_surface(const Context& ctx, const YAML::Node& n, Scene& s) {
  const MapReader r(ctx, n, "surface", {"base", "texture", "regions"});
  s.base_material = r.material("base", s.materials);
  if (r.has("texture")) {
    const MapReader t(ctx, r.get("texture"), "surface.texture",
                      {"amplitude", "correlation_mm", "seed"});
    s.texture.amplitude = t.number("amplitude", std::nullopt, Range::kFraction);
    s.texture.correlation_mm = t.number("correlation_mm", std::nullopt, Range::kPositive);
    if (t.has("seed")) s.texture.seed = as_seed(ctx, t.get("seed"), t.path("seed"));
  }
  if (!r.has("regions")) return;
  const YAML::Node list = as_list(ctx, r.get("regions"), "surface.regions");
  for (std::size_t i = 0; i < list.size(); ++i) {
    s.regions.push_back(parse_region(ctx, list[i], item_path("surface.regions", i), s));
  }
}

void parse_lamps(const Context& ctx, const YAML::Node& n, Scene& s) {
  as_list(ctx, n, "lamps");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const MapReader r(ctx, n[i], item_path("lamps", i), {"x_mm", "y_mm", "radius_mm", "intensity"});
    s.lamps.push_back({r.number("x_mm", std::nullopt), r.number("y_mm", s.track_y_mm),
                       r.number("radius_mm", std::nullopt, Range::kPositive),
                       r.number("intensity", std::nullopt, Range::kNonNegative)});
  }
}

HeightField parse_height(const Context& ctx, const YAML::Node& n, const GridSpec& grid,
                         const Scene& s) {
  if (n.IsMap() && n["image"].IsDefined() && !n["generator"].IsDefined()) {
    const MapReader r(ctx, n, "height", {"image", "mm_per_px", "height_scale_mm", "origin_mm"});
    return load_height_image(r, grid);
  }
  const HeightGenerator gen = parse_generator(ctx, n, s);
  return fill_grid(grid, [&](double x, double y) { return generator_height_mm(gen, x, y); });
}

Scene parse_scene(const Context& ctx, const YAML::Node& root, const std::string& default_name) {
  const MapReader top(
      ctx, root, "",
      {"name", "description", "grid", "height", "materials", "surface", "lamps", "scan"});
  Scene s;
  s.name = top.has("name") ? as_string(ctx, top.get("name"), "name") : default_name;
  s.description = as_string(ctx, top.require("description"), "description");
  if (s.description.empty())
    fail(ctx, top.get("description").Mark(), "description", "say where the dimensions come from");

  const MapReader scan(ctx, top.require("scan"), "scan", {"start_x_mm", "length_mm", "track_y_mm"});
  s.scan_start_x_mm = scan.number("start_x_mm", std::nullopt);
  s.scan_length_mm = scan.number("length_mm", std::nullopt, Range::kPositive);
  s.track_y_mm = scan.number("track_y_mm", 0.0);

  s.materials = parse_materials(ctx, top.require("materials"));
  const GridSpec grid = parse_grid(ctx, root, s);
  s.height = parse_height(ctx, top.require("height"), grid, s);
  parse_surface(ctx, top.require("surface"), s);
  if (top.has("lamps")) parse_lamps(ctx, top.get("lamps"), s);
  return s;
}

Scene load_from_text(const std::string& text, const std::string& name_for_errors) {
  const std::filesystem::path file(name_for_errors);
  const Context ctx{name_for_errors, file.parent_path()};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(ctx, e.mark, "", "malformed YAML: " + e.msg);  // no key path: the parser stopped
  }
  if (root.IsNull()) fail(ctx, YAML::Mark(), "(top level)", "the scene file is empty");
  try {
    return parse_scene(ctx, root, file.stem().string());
  } catch (const YAML::Exception& e) {  // a conversion this loader did not foresee
    fail(ctx, e.mark, "", e.msg);
  }
}

}  // namespace

Scene load_scene_from_string(const std::string& yaml_text, const std::string& name_for_errors) {
  return load_from_text(yaml_text, name_for_errors);
}

Scene load_scene(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path, ec) || !in) {
    throw lf::InputError(path + ": cannot open scene file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_from_text(text.str(), path);
}

}  // namespace lf::sim
