// The `terrain` scene generator: each kind's geometry against hand computations, determinism from
// the seed, the table before and around the object, and the checks on its keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/sim/scene.h"
#include "lf/sim/terrain_generator.h"

namespace lf::sim {
namespace {

// A scene with the terrain on line 4; the grid is the default one, x -20..105, y -45..45 mm.
std::string terrain_yaml(const std::string& keys, double mm_per_px = 0.1) {
  std::string yaml = "description: terrain test\n";
  yaml += "scan: {start_x_mm: 0, length_mm: 85}\n";
  yaml += "grid: {mm_per_px: " + std::to_string(mm_per_px) + "}\n";
  yaml += "height: {generator: terrain" + (keys.empty() ? "" : ", " + keys) + "}\n";  // line 4
  yaml += "materials: [table]\n";
  return yaml + "surface: {base: table}\n";
}

Scene terrain(const std::string& keys, double mm_per_px = 0.1) {
  return load_scene_from_string(terrain_yaml(keys, mm_per_px), "t.yaml");
}

std::string error_of(const std::string& keys) {
  try {
    terrain(keys, 1.0);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no lf::InputError for " << keys;
  return "";
}

// Grid samples along the track (y = 0 is a grid row: -45 + 450 x 0.1).
struct Row {
  std::vector<double> x_mm, z_mm;
};
Row track_row(const Scene& s) {
  const HeightField& h = s.height;
  const int iy = static_cast<int>(std::lround((0.0 - h.y_min_mm()) / h.mm_per_px()));
  Row r;
  for (int ix = 0; ix < h.nx(); ++ix) {
    r.x_mm.push_back(h.x_min_mm() + ix * h.mm_per_px());
    r.z_mm.push_back(h.sample_mm(ix, iy));
  }
  return r;
}

// Where along the track the height jumps by more than min_jump_mm from one sample to the next:
// the x between the two samples and the signed jump.
std::vector<std::pair<double, double>> jumps(const Row& r, double min_jump_mm) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 1; i < r.z_mm.size(); ++i) {
    const double dz = r.z_mm[i] - r.z_mm[i - 1];
    if (std::abs(dz) > min_jump_mm) out.emplace_back(0.5 * (r.x_mm[i] + r.x_mm[i - 1]), dz);
  }
  return out;
}

double mean_height(const Scene& s, double x0, double x1, double y_mm = 0.0) {
  double sum = 0.0;
  int n = 0;
  for (double x = x0; x <= x1; x += 0.1, ++n) sum += s.height_mm(x, y_mm);
  return sum / n;
}

TEST(TerrainGenerator, KindsTakeTurnsBySeed) {
  EXPECT_EQ(terrain_kind_of_seed(1), TerrainKind::kFractal);
  EXPECT_EQ(terrain_kind_of_seed(2), TerrainKind::kScarps);
  EXPECT_EQ(terrain_kind_of_seed(3), TerrainKind::kPlateaus);
  EXPECT_EQ(terrain_kind_of_seed(4), TerrainKind::kTile);
  EXPECT_EQ(terrain_kind_of_seed(5), TerrainKind::kDome);
  EXPECT_EQ(terrain_kind_of_seed(6), TerrainKind::kFractal);
  EXPECT_EQ(terrain_kind_of_seed(1001), TerrainKind::kFractal);
  EXPECT_EQ(terrain_kind_of_seed(1050), TerrainKind::kDome);
  EXPECT_EQ(terrain_kind_of_seed(0), TerrainKind::kDome);
  // A file without `kind` gets the seed's: seed 4 is a tile, every sample on a level.
  const Scene s = terrain("seed: 4", 0.5);
  std::set<float> levels(s.height.heights_mm().begin(), s.height.heights_mm().end());
  EXPECT_EQ(levels.size(), 3u);  // table, plinth, plinth + tile
}

TEST(TerrainGenerator, ScarpStepsByItsHeightAcrossItsCurve) {
  // One vertical scarp of 7 mm at 60 deg to the track, no roughness: the slab's two levels
  // differ by 7 mm, and the jump is one grid cell.
  const Scene s = terrain(
      "kind: scarps, seed: 5, count: 1, scarp_height_mm: 7, scarp_angle_deg: 60, face_mm: 0, "
      "roughness_mm: 0, start_x_mm: 25, length_mm: 40, width_mm: 40");
  const Row r = track_row(s);
  const auto j = jumps(r, 0.5);
  // Up onto the slab at 25, the scarp, off the slab at 65; the samples at 25.0 and 65.0 are on it.
  ASSERT_EQ(j.size(), 3u);
  EXPECT_NEAR(j[0].first, 24.95, 1e-6);
  EXPECT_NEAR(j[2].first, 65.05, 1e-6);
  EXPECT_NEAR(std::abs(j[1].second), 7.0, 1e-4);
  // The slab is flat on both sides: 1 mm either side of the scarp the levels differ by 7 mm.
  const double x0 = j[1].first;
  EXPECT_NEAR(std::abs(s.height_mm(x0 + 1.0, 0.0) - s.height_mm(x0 - 1.0, 0.0)), 7.0, 1e-4);
  EXPECT_NEAR(s.height_mm(x0 - 1.0, 0.0), s.height_mm(26.0, 0.0), 1e-4);
  // The scarp lies in the middle half of u in [4, L - 4] = [4, 36]: u 12..28, x 37..53.
  EXPECT_GE(x0, 37.0 - 0.1);
  EXPECT_LE(x0, 53.0 + 0.1);
  // At 60 deg to the track the curve crosses y = 10 mm cot(60) x 10 = 5.77 mm further along x,
  // give or take the bend (at most 0.02 x 10^2 = 2 mm).
  const HeightField& h = s.height;
  const int iy = static_cast<int>(std::lround((10.0 - h.y_min_mm()) / h.mm_per_px()));
  Row off;
  for (int ix = 0; ix < h.nx(); ++ix) {
    off.x_mm.push_back(h.x_min_mm() + ix * h.mm_per_px());
    off.z_mm.push_back(h.sample_mm(ix, iy));
  }
  const auto j10 = jumps(off, 0.5);
  ASSERT_EQ(j10.size(), 3u);
  EXPECT_NEAR(j10[1].first - x0, 10.0 / std::tan(60.0 * std::numbers::pi / 180.0), 2.0 + 0.1);
  EXPECT_NEAR(std::abs(j10[1].second), 7.0, 1e-4);
}

TEST(TerrainGenerator, ScarpsStayInRangeAndEachStepsByItsHeight) {
  // Three scarps of 12 mm: all up or all down would leave 0..25 mm, so they alternate.
  const Scene s =
      terrain("kind: scarps, seed: 9, count: 3, scarp_height_mm: 12, face_mm: 0, roughness_mm: 0");
  const auto j = jumps(track_row(s), 0.5);
  ASSERT_EQ(j.size(), 5u);
  for (std::size_t i = 1; i <= 3; ++i) EXPECT_NEAR(std::abs(j[i].second), 12.0, 1e-4) << i;
  EXPECT_LT(j[1].second * j[2].second, 0.0);  // they alternate
  EXPECT_GE(s.height.min_height_mm(), 0.0);
  EXPECT_LE(s.height.max_height_mm(), 24.0 + 1e-4);  // 1 mm clear of the cap
}

TEST(TerrainGenerator, TileTopIsFlatWithVerticalEdges) {
  // Plinth 40 x 25 mm, 5 mm tall, turned 20 deg; tile 16 x 10 mm, 8 mm on top, turned 35 deg.
  const Scene s = terrain(
      "kind: tile, seed: 3, start_x_mm: 22, length_mm: 40, width_mm: 25, plinth_height_mm: 5, "
      "tile_height_mm: 8, angle_deg: 20, tile_angle_deg: 35, tile_length_mm: 16, "
      "tile_width_mm: 10");
  // Every grid sample is the table, the plinth's top or the tile's: each edge falls within one
  // grid cell.
  int plinth = 0, tile = 0;
  for (const float z : s.height.heights_mm()) {
    ASSERT_TRUE(z == 0.0f || z == 5.0f || z == 13.0f) << z;
    plinth += z == 5.0f;
    tile += z == 13.0f;
  }
  // Areas: the tile 16 x 10 = 160 mm^2, the plinth 1000 mm^2 less the tile (0.01 mm^2 a sample;
  // the perimeters' samples make up to ~1.3 %).
  EXPECT_NEAR(tile * 0.01, 160.0, 160.0 * 0.03);
  EXPECT_NEAR(plinth * 0.01, 1000.0 - 160.0, 840.0 * 0.02);
  EXPECT_EQ(s.height.max_height_mm(), 13.0);
  // The turned plinth's x extent: 40 cos 20 + 25 sin 20 = 46.14 mm from x = 22.
  double first = 1e9, last = -1e9;
  const HeightField& h = s.height;
  for (int iy = 0; iy < h.ny(); ++iy) {
    for (int ix = 0; ix < h.nx(); ++ix) {
      if (h.sample_mm(ix, iy) == 0.0) continue;
      first = std::min(first, h.x_min_mm() + ix * h.mm_per_px());
      last = std::max(last, h.x_min_mm() + ix * h.mm_per_px());
    }
  }
  // The extremes are corners, which fall between grid samples: the nearest sample inside a
  // corner of 70 deg (90 - 20) is within 0.1 mm across and 0.1 / tan(20 deg) = 0.27 mm along.
  EXPECT_GE(first, 22.0 - 1e-6);
  EXPECT_LE(first, 22.0 + 0.28);
  EXPECT_LE(last, 22.0 + 46.138 + 1e-6);
  EXPECT_GE(last, 22.0 + 46.138 - 0.28);
}

TEST(TerrainGenerator, DomeIsASphericalCapOnAVerticalRim) {
  // Ellipse 40 x 36 mm from x = 25.05 (between grid samples), centre x = 45.05; cap 14 mm over
  // a = 20 mm: sphere radius R = (20^2 + 14^2) / 28 = 21.2857 mm; rim 6 mm.
  const Scene s = terrain(
      "kind: dome, seed: 2, start_x_mm: 25.05, length_mm: 40, width_mm: 36, height_mm: 20, "
      "rim_mm: 6, angle_deg: 0, roughness_mm: 0");
  // The samples at 45.0 and 45.1, 0.05 mm from the centre: 6 + sqrt(R^2 - 0.05^2) - (R - 14).
  EXPECT_NEAR(s.height_mm(45.05, 0.0), 19.99994, 1e-4);
  // 19.95 mm from the centre (the samples at 25.1 and 65.0): 6.13582 mm.
  EXPECT_NEAR(s.height_mm(25.1, 0.0), 6.13582, 1e-4);
  EXPECT_NEAR(s.height_mm(65.0, 0.0), 6.13582, 1e-4);
  // The rim drops to the table within one grid cell: the samples at 25.0 and 65.1 are outside.
  EXPECT_EQ(s.height_mm(25.0, 0.0), 0.0);
  EXPECT_NEAR(s.height_mm(25.05, 0.0), 0.5 * 6.13582, 1e-4);
  EXPECT_EQ(s.height_mm(65.1, 0.0), 0.0);
  // 10 mm across: rho^2 = (0.05 / 20)^2 + (10 / 18)^2, the cap at rho a = 11.11 mm: 16.86979 mm.
  EXPECT_NEAR(s.height_mm(45.05, 10.0), 16.86979, 1e-4);
  EXPECT_EQ(s.height_mm(45.0, 18.1), 0.0);
}

TEST(TerrainGenerator, FractalStaysInItsRangeAndClimbs) {
  for (const std::uint64_t seed : {3u, 8u, 21u}) {
    SCOPED_TRACE(seed);
    const std::string common = "kind: fractal, seed: " + std::to_string(seed) +
                               ", start_x_mm: 20, length_mm: 40, height_mm: 20, climb_mm: 15";
    const Scene up = terrain(common + ", trend: climb");
    const Scene down = terrain(common + ", trend: descent");
    EXPECT_GE(up.height.min_height_mm(), 0.0);
    EXPECT_LE(up.height.max_height_mm(), 20.0);
    EXPECT_GT(up.height.max_height_mm(), 15.0);  // it uses its range
    // The long climb: between the means over x 21-24 and 56-59 (clear of the 1 mm taper) the
    // smooth part rises by 15 x (0.98746 - 0.01254) = 14.62 mm (s(t) averaged by hand); the
    // noise's part, (20 - 15) x n with n in [0, 1], takes at most 5 mm off that.
    const double climb = mean_height(up, 56.0, 59.0) - mean_height(up, 21.0, 24.0);
    EXPECT_GT(climb, 14.62 - 5.0);
    EXPECT_LT(climb, 14.62 + 5.0);
    const double descent = mean_height(down, 56.0, 59.0) - mean_height(down, 21.0, 24.0);
    EXPECT_LT(descent, -(14.62 - 5.0));
  }
}

TEST(TerrainGenerator, FractalRoughnessIsTheHurstExponent) {
  // A lower Hurst exponent keeps more of the small scales: the mean squared second difference
  // along the track at 0.1 mm (curvature, dominated by the finest octaves) is larger.
  const auto curvature = [](const Scene& s) {
    double sum = 0.0;
    for (double x = 25.0; x < 55.0; x += 0.1) {
      const double d2 =
          s.height_mm(x + 0.1, 0.0) - 2.0 * s.height_mm(x, 0.0) + s.height_mm(x - 0.1, 0.0);
      sum += d2 * d2;
    }
    return sum;
  };
  const std::string common = "kind: fractal, seed: 4, height_mm: 15, climb_mm: 5, trend: ridge";
  EXPECT_GT(curvature(terrain(common + ", roughness: 0.2")),
            4.0 * curvature(terrain(common + ", roughness: 1.0")));
}

TEST(TerrainGenerator, PlateausAreFlatTerracesWithSteepSides) {
  // Three levels to 18 mm: terraces at 6, 12 and 18 mm, sides 0.3 mm wide.
  const Scene s =
      terrain("kind: plateaus, seed: 6, levels: 3, height_mm: 18, side_mm: 0.3, width_mm: 40");
  const Row r = track_row(s);
  int on_level = 0, between = 0;
  std::set<int> seen;
  for (const double z : r.z_mm) {
    if (z == 0.0) continue;
    const double k = z / 6.0;
    if (std::abs(k - std::round(k)) < 1e-5) {
      ++on_level;
      seen.insert(static_cast<int>(std::round(k)));
    } else {
      ++between;
    }
  }
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3}));  // every terrace on the track, the top included
  // Sides 0.3 mm wide across their contour; along the track a side takes longer where the
  // contour runs at a slant, yet the track is overwhelmingly on the terraces.
  EXPECT_LT(between, on_level / 10) << between << " of " << between + on_level;
  EXPECT_EQ(s.height.max_height_mm(), 18.0);
  for (const float z : s.height.heights_mm()) ASSERT_LE(z, 18.0f);
}

TEST(TerrainGenerator, SameSeedSameGridOtherSeedOtherGrid) {
  for (const char* kind : {"fractal", "scarps", "plateaus", "tile", "dome"}) {
    SCOPED_TRACE(kind);
    const std::string k = std::string("kind: ") + kind;
    const Scene a = terrain(k + ", seed: 11", 0.25);
    const Scene b = terrain(k + ", seed: 11", 0.25);
    const Scene c = terrain(k + ", seed: 12", 0.25);
    EXPECT_TRUE(a.height.heights_mm() == b.height.heights_mm());
    EXPECT_FALSE(a.height.heights_mm() == c.height.heights_mm());
  }
}

// Every member of both sets, as scripts/terrain_set.sh writes them from the template (its seed
// and kind lines replaced), loads; the table is at 0 before start + 20 mm and after the object,
// and the object stays within 0..25 mm and stands on the track.
TEST(TerrainGenerator, EverySetMemberLoadsOnTheTable) {
  std::ifstream in(std::string(LF_SOURCE_DIR) + "/scenes/terrain/template.yaml");
  ASSERT_TRUE(in);
  const std::string tmpl((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const char* kKinds[] = {"fractal", "scarps", "plateaus", "tile", "dome"};
  for (const int first : {1, 1001}) {
    for (int seed = first; seed < first + 50; ++seed) {
      SCOPED_TRACE(seed);
      std::string yaml = tmpl;
      const auto set = [&](const std::string& key, const std::string& value) {
        const std::size_t at = yaml.find("\n  " + key + ": ");
        ASSERT_NE(at, std::string::npos) << key;
        const std::size_t end = yaml.find('\n', at + 1);
        yaml.replace(at, end - at, "\n  " + key + ": " + value);
      };
      set("kind", kKinds[(seed - 1) % 5]);
      set("seed", std::to_string(seed));
      // A coarser grid than the file's keeps 100 loads quick; the shapes are the same.
      const std::size_t grid = yaml.find("grid: {mm_per_px: 0.1}");
      ASSERT_NE(grid, std::string::npos);
      yaml.replace(grid, 22, "grid: {mm_per_px: 0.5}");
      const Scene s = load_scene_from_string(yaml, "template.yaml");
      const HeightField& h = s.height;
      EXPECT_GE(h.min_height_mm(), 0.0);
      EXPECT_LE(h.max_height_mm(), 25.0);
      double track_max = 0.0;
      for (int iy = 0; iy < h.ny(); ++iy) {
        for (int ix = 0; ix < h.nx(); ++ix) {
          const double x = h.x_min_mm() + ix * h.mm_per_px();
          const double z = h.sample_mm(ix, iy);
          if (x < s.scan_start_x_mm + 20.0 || x > 76.0) {
            ASSERT_EQ(z, 0.0) << x;
          }
        }
      }
      for (double x = 20.0; x < 76.0; x += 0.5) track_max = std::max(track_max, s.height_mm(x, 0));
      EXPECT_GT(track_max, 3.0);
      // The camera ends on the table: the object ends before the scan does, 13.65 mm and more.
      EXPECT_LE(76.0 + 5.0, s.scan_start_x_mm + s.scan_length_mm);
    }
  }
}

TEST(TerrainGenerator, BadKeysNameFileLineAndKey) {
  const auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string m = error_of("kind: fractal, rim_mm: 3");
  EXPECT_TRUE(has(m, "t.yaml:4: height.rim_mm: unknown key")) << m;
  m = error_of("kind: volcano");
  EXPECT_TRUE(has(m, "t.yaml:4: height.kind: unknown kind 'volcano'")) << m;
  m = error_of("kind: fractal, height_mm: 30");
  EXPECT_TRUE(has(m, "t.yaml:4: height.height_mm: must be in (0, 25] (got 30)")) << m;
  m = error_of("kind: fractal, height_mm: 10, climb_mm: 12");
  EXPECT_TRUE(has(m, "t.yaml:4: height.climb_mm: must be in [0, 10] (got 12)")) << m;
  m = error_of("kind: fractal, trend: sideways");
  EXPECT_TRUE(has(m, "t.yaml:4: height.trend: unknown trend 'sideways'")) << m;
  m = error_of("kind: dome, start_x_mm: 15");
  EXPECT_TRUE(has(m, "t.yaml:4: height.start_x_mm: must be >= scan.start_x_mm + 20 = 20")) << m;
  m = error_of("kind: scarps, count: 2.5");
  EXPECT_TRUE(has(m, "t.yaml:4: height.count: must be a whole number")) << m;
  m = error_of("kind: scarps, count: 6");
  EXPECT_TRUE(has(m, "t.yaml:4: height.count: must be in [1, 5] (got 6)")) << m;
  m = error_of("kind: scarps, scarp_height_mm: 16");
  EXPECT_TRUE(has(m, "t.yaml:4: height.scarp_height_mm: must be in (0, 15]")) << m;
  m = error_of("kind: tile, plinth_height_mm: 10, tile_height_mm: 16");
  EXPECT_TRUE(has(m,
                  "t.yaml:4: height.tile_height_mm: plinth_height_mm + tile_height_mm must "
                  "be <= 25 (got 26)"))
      << m;
  m = error_of(
      "kind: tile, length_mm: 30, width_mm: 20, angle_deg: 0, tile_angle_deg: 45, "
      "tile_length_mm: 25, tile_width_mm: 15");
  EXPECT_TRUE(has(m, "t.yaml:4: height.tile_length_mm: the tile")) << m;
  EXPECT_TRUE(has(m, "does not fit")) << m;
  m = error_of("kind: dome, height_mm: 10, rim_mm: 11");
  EXPECT_TRUE(has(m, "t.yaml:4: height.rim_mm: must be in [0, 10] (got 11)")) << m;
  m = error_of("kind: plateaus, seed: -1");
  EXPECT_TRUE(has(m, "t.yaml:4: height.seed: expected a non-negative integer")) << m;
  m = error_of("kind: plateaus, levels: \"3\"");
  EXPECT_TRUE(has(m, "t.yaml:4: height.levels: expected a number")) << m;
  m = error_of("kind: plateaus, length_mm: 5");
  EXPECT_TRUE(has(m, "t.yaml:4: height.length_mm: must be in [20, 100] (got 5)")) << m;
}

}  // namespace
}  // namespace lf::sim
