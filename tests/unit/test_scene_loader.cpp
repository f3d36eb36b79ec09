#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/sim/scene.h"
#include "scratch_dir.h"

namespace lf::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(LF_SOURCE_DIR) / "scenes";

// A minimal valid scene; each error test breaks one line of it. Line numbers matter below.
const std::string kValid =
    "description: test scene\n"                  // 1
    "scan: {start_x_mm: 0, length_mm: 10}\n"     // 2
    "grid: {mm_per_px: 0.5}\n"                   // 3
    "height: {generator: flat, height_mm: 2}\n"  // 4
    "materials: [table, ketchup]\n"              // 5
    "surface:\n"                                 // 6
    "  base: table\n";                           // 7

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  lines[static_cast<std::size_t>(line - 1)] = with;
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// Loads text that must fail and returns the message, checking the one-line rule on the way.
std::string error_of(const std::string& text, const std::string& name = "t.yaml") {
  try {
    load_scene_from_string(text, name);
  } catch (const lf::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(name + ":", 0), 0u) << msg;
    return msg;
  }
  ADD_FAILURE() << "no lf::InputError for:\n" << text;
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(SceneLoader, EveryShippedSceneLoadsAndCoversTheRig) {
  const std::set<std::string> expected = {"flat",     "tilted_wood", "lego",       "arm",
                                          "stone",    "wood_flat",   "wood_patch", "stripes",
                                          "specular", "gauge_block"};
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = load_scene(entry.path().string());
    found.insert(s.name);
    EXPECT_EQ(s.name, entry.path().stem().string());
    EXPECT_FALSE(s.description.empty());
    EXPECT_FALSE(s.materials.empty());
    EXPECT_GT(s.scan_length_mm, 0.0);
    // Camera line 1600 px x 0.055 mm = 88 mm centred on the track; laser and pre-run 13.65 mm.
    EXPECT_LE(s.height.y_min_mm(), s.track_y_mm - 44.0);
    EXPECT_GE(s.height.y_max_mm(), s.track_y_mm + 44.0);
    EXPECT_LE(s.height.x_min_mm(), s.scan_start_x_mm - 13.65 - 1.0);
    EXPECT_GE(s.height.x_max_mm(), s.scan_start_x_mm + s.scan_length_mm + 13.65 + 1.0);
  }
  for (const auto& name : expected) EXPECT_TRUE(found.count(name)) << name;
}

TEST(SceneLoader, ReadmeExampleLoads) {
  std::ifstream in(kScenes / "README.md");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const std::size_t start = readme.find("```yaml\n");
  ASSERT_NE(start, std::string::npos);
  const std::size_t body = start + 8;
  const std::size_t end = readme.find("```", body);
  const Scene s = load_scene_from_string(readme.substr(body, end - body), "README.md:example");
  EXPECT_EQ(s.height_mm(23.0, 0.0), 9.0);  // first step, between studs
  EXPECT_EQ(s.height_mm(5.0, 0.0), 0.0);
}

TEST(SceneLoader, MissingFile) {
  const std::string path = (kScenes / "no_such_scene.yaml").string();
  try {
    load_scene(path);
    FAIL() << "expected lf::InputError";
  } catch (const lf::InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open scene file");
  }
}

TEST(SceneLoader, MalformedYaml) {
  const std::string msg = error_of(replace_line(kValid, 5, "materials: [table, ketchup"));
  EXPECT_TRUE(contains(msg, ": malformed YAML: ")) << msg;
}

TEST(SceneLoader, UnknownKeyNamesKeyAndLine) {
  const std::string msg = error_of(replace_line(kValid, 3, "gird: {mm_per_px: 0.5}"));
  EXPECT_TRUE(contains(msg, "t.yaml:3: gird: unknown key")) << msg;
  const std::string nested = error_of(replace_line(kValid, 7, "  bsae: table"));
  EXPECT_TRUE(contains(nested, "t.yaml:7: surface.bsae: unknown key")) << nested;
  const std::string gen =
      error_of(replace_line(kValid, 4, "height: {generator: flat, hight_mm: 2}"));
  EXPECT_TRUE(contains(gen, "t.yaml:4: height.hight_mm: unknown key")) << gen;
}

TEST(SceneLoader, WrongTypes) {
  const std::string msg =
      error_of(replace_line(kValid, 2, "scan: {start_x_mm: 0, length_mm: ten}"));
  EXPECT_TRUE(contains(msg, "t.yaml:2: scan.length_mm: expected a number")) << msg;
  // A quoted number is a string in YAML.
  const std::string quoted = error_of(replace_line(kValid, 3, "grid: {mm_per_px: \"0.5\"}"));
  EXPECT_TRUE(contains(quoted, "grid.mm_per_px: expected a number")) << quoted;
  const std::string list = error_of(replace_line(kValid, 5, "materials: table"));
  EXPECT_TRUE(contains(list, "t.yaml:5: materials: expected a list")) << list;
}

TEST(SceneLoader, OutOfRangeValues) {
  const std::string neg = error_of(replace_line(kValid, 3, "grid: {mm_per_px: -0.1}"));
  EXPECT_TRUE(contains(neg, "t.yaml:3: grid.mm_per_px: must be > 0")) << neg;
  const std::string empty =
      error_of(replace_line(kValid, 3, "grid: {mm_per_px: 0.5, x_range_mm: [50, -30]}"));
  EXPECT_TRUE(contains(empty, "grid.x_range_mm: empty range")) << empty;
  const std::string narrow =
      error_of(replace_line(kValid, 3, "grid: {mm_per_px: 0.5, y_range_mm: [-30, 30]}"));
  EXPECT_TRUE(contains(narrow, "grid.y_range_mm:")) << narrow;
  const std::string len = error_of(replace_line(kValid, 2, "scan: {start_x_mm: 0, length_mm: 0}"));
  EXPECT_TRUE(contains(len, "scan.length_mm: must be > 0")) << len;
}

TEST(SceneLoader, UnknownMaterialAndGenerator) {
  const std::string mat = error_of(replace_line(kValid, 5, "materials: [table, plutonium]"));
  EXPECT_TRUE(contains(mat, "t.yaml:5: materials[1]: unknown material 'plutonium'")) << mat;
  EXPECT_TRUE(contains(mat, "skin")) << mat;  // lists the known ones
  const std::string unlisted = error_of(replace_line(kValid, 7, "  base: wood"));
  EXPECT_TRUE(contains(unlisted, "t.yaml:7: surface.base: material 'wood' is not in")) << unlisted;
  const std::string gen = error_of(replace_line(kValid, 4, "height: {generator: volcano}"));
  EXPECT_TRUE(contains(gen, "t.yaml:4: height.generator: unknown generator 'volcano'")) << gen;
}

TEST(SceneLoader, MissingRequiredAndDuplicateKeys) {
  const std::string msg = error_of(replace_line(kValid, 1, "name: nameless"));
  EXPECT_TRUE(contains(msg, "description: missing required key")) << msg;
  const std::string dup = error_of(kValid + "materials: [table]\n");
  EXPECT_TRUE(contains(dup, "t.yaml:8: materials: duplicate key")) << dup;
}

TEST(SceneLoader, RegionValidation) {
  const std::string duty =
      error_of(kValid +
               "  regions:\n"
               "    - {shape: stripes, material: ketchup, period_mm: 1, duty: 1.5}\n");
  EXPECT_TRUE(contains(duty, "t.yaml:9: surface.regions[0].duty: must be in (0, 1)")) << duty;
  const std::string shape =
      error_of(kValid + "  regions:\n    - {shape: star, material: ketchup}\n");
  EXPECT_TRUE(contains(shape, "surface.regions[0].shape: unknown shape 'star'")) << shape;
}

TEST(SceneLoader, LaserReflectanceIsMaterialAt670) {
  const Scene s = load_scene_from_string(kValid, "scenes/mini.yaml");
  EXPECT_EQ(s.name, "mini");
  EXPECT_DOUBLE_EQ(s.height_mm(3.0, 1.0), 2.0);
  // table: 0.36 at 600 nm, 0.37 at 700 nm -> 0.36 + 0.7 * 0.01 = 0.367 at 670 nm; no texture.
  EXPECT_NEAR(s.laser_reflectance(3.0, 1.0), 0.367, 1e-9);
}

TEST(SceneLoader, RegionsPaintMaterials) {
  const Scene stripes = load_scene((kScenes / "stripes.yaml").string());
  auto name_at = [](const Scene& s, double x, double y) {
    return s.materials[s.surface_at(x, y).material_a].name;
  };
  // 1 mm period from x = 10, first half black.
  EXPECT_EQ(name_at(stripes, 10.25, 0.0), "black_ink");
  EXPECT_EQ(name_at(stripes, 10.75, 0.0), "paper_white");
  EXPECT_EQ(name_at(stripes, 29.25, 0.0), "black_ink");
  EXPECT_EQ(name_at(stripes, 35.0, 0.0), "paper_white");
  EXPECT_EQ(stripes.height_mm(20.0, 0.0), 0.0);

  const Scene lego = load_scene((kScenes / "lego.yaml").string());
  EXPECT_EQ(name_at(lego, 5.0, 0.0), "table");
  EXPECT_EQ(name_at(lego, 23.0, 0.0), "lego_red");
  EXPECT_EQ(name_at(lego, 23.0, 20.0), "table");  // beside the bricks, below the height test

  // Ellipses painted in order: wound (88, 0) r (23, 12), ketchup (93, -1) r (13, 8) on top.
  const Scene arm = load_scene((kScenes / "arm.yaml").string());
  EXPECT_EQ(name_at(arm, 40.0, 0.0), "skin");
  EXPECT_EQ(name_at(arm, 70.0, 0.0), "wound");  // u = -18/23: inside the wound only
  EXPECT_EQ(name_at(arm, 93.0, -1.0), "ketchup");
  EXPECT_EQ(name_at(arm, 76.0, 3.0), "mayonnaise");
}

TEST(SceneLoader, VeinsCoverPartOfTheStoneWithSoftEdges) {
  const Scene s = load_scene((kScenes / "stone.yaml").string());
  int yellow = 0, blended = 0, total = 0;
  for (double x = 0.0; x < 40.0; x += 0.25) {
    for (double y = -10.0; y <= 10.0; y += 0.25) {
      const SurfacePoint p = s.surface_at(x, y);
      const bool b_yellow = s.materials[p.material_b].name == "stone_yellow";
      yellow += b_yellow && p.mix >= 0.5f ? 1 : 0;
      yellow += s.materials[p.material_a].name == "stone_yellow" && p.mix < 0.5f ? 1 : 0;
      blended += p.mix > 0.0f && p.mix < 1.0f ? 1 : 0;
      ++total;
    }
  }
  EXPECT_GT(yellow, total / 50);  // veins, not speckles and not the whole stone
  EXPECT_LT(yellow, total / 2);
  EXPECT_GT(blended, 0);
  EXPECT_EQ(s.materials[s.surface_at(60.0, 0.0).material_a].name, "table");
}

TEST(SceneLoader, SpecularPatchAndLamp) {
  const Scene s = load_scene((kScenes / "specular.yaml").string());
  EXPECT_EQ(s.specular_at(28.0, 0.0), 1.0);
  EXPECT_EQ(s.specular_at(5.0, 0.0), 0.0);
  EXPECT_NEAR(s.lamp_irradiance_at(44.0, 0.0), 5.0, 1e-9);
  EXPECT_NEAR(s.lamp_irradiance_at(48.0, 0.0), 5.0 * std::exp(-2.0), 1e-9);  // at the 1/e^2 radius
  EXPECT_NEAR(s.lamp_irradiance_at(0.0, 0.0), 0.0, 1e-9);
}

TEST(SceneLoader, HeightFromSixteenBitImage) {
  const test::ScratchDir dir("scene_loader");
  cv::Mat img(2, 3, CV_16UC1);
  const std::uint16_t values[2][3] = {{0, 1000, 2000}, {500, 1500, 2500}};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) img.at<std::uint16_t>(r, c) = values[r][c];
  }
  ASSERT_TRUE(cv::imwrite((dir / "h.png").string(), img));
  const std::string text = replace_line(
      kValid, 4,
      "height: {image: h.png, mm_per_px: 1.0, height_scale_mm: 0.01, origin_mm: [0, 0]}");
  const Scene s = load_scene_from_string(text, (dir / "img.yaml").string());
  EXPECT_NEAR(s.height_mm(1.0, 0.0), 10.0, 1e-5);  // 1000 grey levels * 0.01 mm
  EXPECT_NEAR(s.height_mm(2.0, 1.0), 25.0, 1e-5);
  EXPECT_NEAR(s.height_mm(0.5, 0.5), 7.5, 1e-5);  // mean of 0, 10, 5, 15
  EXPECT_EQ(s.height_mm(-5.0, 0.0), 0.0);         // table around the image
  const std::string missing = error_of(
      replace_line(kValid, 4, "height: {image: nope.png, mm_per_px: 1.0, height_scale_mm: 0.01}"));
  EXPECT_TRUE(contains(missing, "t.yaml:4: height.image: cannot read image")) << missing;
}

TEST(SceneLoader, ASecondDocumentIsRefused) {
  // yaml-cpp's Load reads the first document and drops the rest without a word.
  const std::string msg = error_of(kValid + "---\nscan: {start_x_mm: 0, length_mm: 99}\n");
  EXPECT_TRUE(contains(msg, "t.yaml:9: a second YAML document")) << msg;
}

TEST(SceneLoader, NumbersBeyondAnyRigAreRefused) {
  // 1e308 is finite, but the grid around it degenerates to one sample and the scan to nothing.
  const std::string start =
      error_of(replace_line(kValid, 2, "scan: {start_x_mm: 1e308, length_mm: 10}"));
  EXPECT_TRUE(contains(start, "t.yaml:2: scan.start_x_mm: must be within +-100000")) << start;
  const std::string height =
      error_of(replace_line(kValid, 4, "height: {generator: flat, height_mm: 1e39}"));
  EXPECT_TRUE(contains(height, "t.yaml:4: height.height_mm:")) << height;
}

// A PNG's first 33 bytes: signature and IHDR chunk (CRC not checked by the size test).
std::string png_header(std::uint32_t width, std::uint32_t height) {
  std::string b = "\x89PNG\r\n\x1a\n";
  b += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (std::uint32_t v : {width, height}) {
    for (int shift : {24, 16, 8, 0}) b += static_cast<char>((v >> shift) & 0xff);
  }
  b += std::string("\x10\0\0\0", 4);  // 16-bit grey, no interlace
  b += std::string(4, '\0');          // CRC
  return b;
}

TEST(SceneLoader, AnImageIsSizedFromItsHeaderBeforeItIsDecoded) {
  const test::ScratchDir dir("scene_loader_png");
  const std::string scene = (dir / "img.yaml").string();
  const std::string height = "height: {image: h.png, mm_per_px: 0.1, height_scale_mm: 0.01}";
  // A header that claims 60000 x 60000 (7.2 GB of 16-bit pixels) and no pixel data: OpenCV
  // would fail an internal assertion; the loader refuses it from the header.
  std::ofstream(dir / "h.png", std::ios::binary) << png_header(60000, 60000);
  std::string msg = error_of(replace_line(kValid, 4, height), scene);
  EXPECT_TRUE(contains(msg, "img.yaml:4: height.image:")) << msg;
  EXPECT_TRUE(contains(msg, "60000 x 60000 px: at most 8192 x 8192")) << msg;
  // A real image one pixel too wide, which OpenCV would decode, is refused as well.
  ASSERT_TRUE(cv::imwrite((dir / "h.png").string(), cv::Mat(1, 8193, CV_8UC1, cv::Scalar(7))));
  msg = error_of(replace_line(kValid, 4, height), scene);
  EXPECT_TRUE(contains(msg, "8193 x 1 px: at most 8192 x 8192")) << msg;
  // At the cap it loads.
  ASSERT_TRUE(cv::imwrite((dir / "h.png").string(), cv::Mat(1, 8192, CV_8UC1, cv::Scalar(7))));
  const Scene s = load_scene_from_string(replace_line(kValid, 4, height), scene);
  EXPECT_NEAR(s.height_mm(1.0, 0.0), 0.07, 1e-6);
  // Not a PNG (a BMP under a .png name).
  ASSERT_TRUE(cv::imwrite((dir / "h.bmp").string(), cv::Mat(2, 2, CV_8UC1, cv::Scalar(7))));
  std::filesystem::rename(dir / "h.bmp", dir / "h.png");
  msg = error_of(replace_line(kValid, 4, height), scene);
  EXPECT_TRUE(contains(msg, "h.png' is not a PNG image")) << msg;
}

}  // namespace
}  // namespace lf::sim
