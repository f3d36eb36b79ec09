// Scene file parsing and validation (format: scenes/README.md). Every error is one lf::InputError
// line "<file>:<line>: <key path>: <problem>" so a user can jump straight to the mistake.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/sim/png_file.h"
#include "lf/sim/scene.h"
#include "lf/sim/scene_generators.h"
#include "scene_yaml.h"

namespace lf::sim {
namespace {

using namespace scene_yaml;

// Half the camera line (1600 px * 0.055 mm / 2 = 44 mm) plus 1 mm, so edge pixels never sample
// the clamped border of the grid.
constexpr double kCameraHalfWidthMm = 45.0;
// The pre-run backs off by the laser-to-FOV distance (13.65 mm) and the laser looks 13.65 mm
// ahead of the line, so the grid must reach this far beyond both ends of the scan.
constexpr double kScanMarginMm = 20.0;
// 80 MB of floats: far above any thesis scene (a 0.1 mm grid of 2000 x 900) yet bounded.
constexpr double kMaxGridSamples = 20e6;
constexpr double kMaxMmPerPx = 2.0;  // coarser would blur studs, stripes and craters away
// The largest height image, per side: 8192 px at the camera's 0.055 mm pixel span 450 mm, about
// the longest scan (480 mm) and five times the 88 mm camera line, and the grid the image is
// sampled onto holds at most 20 million samples anyway. Decoded, such an image is 128 MiB of
// 16-bit grey levels and 256 MiB of heights.
constexpr std::uint32_t kMaxImageSidePx = 8192;

struct PngSize {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

/// Width and height from a PNG's IHDR chunk (which the format puts first), read before anything
/// is decoded, so that a small file whose header claims a huge image never reaches the decoder.
/// nullopt: not a PNG.
std::optional<PngSize> png_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  if (!in.read(reinterpret_cast<char*>(b), sizeof b)) return std::nullopt;
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(b, kSignature, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) {
    return std::nullopt;
  }
  auto big_endian = [&](int at) {
    return static_cast<std::uint32_t>(b[at]) << 24 | static_cast<std::uint32_t>(b[at + 1]) << 16 |
           static_cast<std::uint32_t>(b[at + 2]) << 8 | static_cast<std::uint32_t>(b[at + 3]);
  };
  return PngSize{big_endian(16), big_endian(20)};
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
    const auto same_name = [&](const Material& earlier) { return earlier.name == name; };
    if (std::any_of(out.begin(), out.end(), same_name)) {
      fail(ctx, n[i].Mark(), p, "material '" + name + "' is listed twice");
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
  const YAML::Mark mark = r.get("image").Mark();
  // Checked first so that a typo'd path gives this message rather than the decoder's.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(full, ec)) {
    fail(ctx, mark, r.path("image"), "cannot read image '" + full.string() + "'");
  }
  const auto size = png_size(full);
  if (!size) fail(ctx, mark, r.path("image"), "'" + full.string() + "' is not a PNG image");
  if (size->width == 0 || size->height == 0 || size->width > kMaxImageSidePx ||
      size->height > kMaxImageSidePx) {
    fail(ctx, mark, r.path("image"),
         "'" + full.string() + "' is " + std::to_string(size->width) + " x " +
             std::to_string(size->height) + " px: at most " + std::to_string(kMaxImageSidePx) +
             " x " + std::to_string(kMaxImageSidePx));
  }
  GrayPng img;
  try {
    img = read_gray_png(full.string());
  } catch (const std::runtime_error& e) {
    fail(ctx, mark, r.path("image"), e.what());
  }
  // Columns run along +x, rows along +y; pixel (0, 0) is centred on origin_mm.
  std::vector<float> heights(img.samples.size());
  for (std::size_t i = 0; i < heights.size(); ++i) {
    heights[i] = static_cast<float>(img.samples[i] * scale_mm);
  }
  const HeightField image(static_cast<int>(img.width), static_cast<int>(img.height), origin.first,
                          origin.second, mm_per_px,
                          std::move(heights));
  return fill_grid(grid, [&](double x, double y) {
    const bool inside = x >= image.x_min_mm() && x <= image.x_max_mm() && y >= image.y_min_mm() &&
                        y <= image.y_max_mm();
    return inside ? image.at(x, y) : 0.0;  // the table around the imaged object
  });
}

/// A list of at least two [x_mm, height_mm] points, x increasing, heights >= 0.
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
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    fail(ctx, e.mark, "", "malformed YAML: " + e.msg);  // no key path: the parser stopped
  }
  // A second document would be ignored: refuse it rather than scan half of what was meant.
  if (documents.size() > 1) {
    fail(ctx, documents[1].Mark(), "",
         "a second YAML document: a scene is one document (no '---' after its start)");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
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
