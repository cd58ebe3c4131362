#include "harness/sim/terrain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

namespace solobench::sim {
namespace {

using core::Rng;

TerrainSpec Spec(TerrainKind kind) {
  TerrainSpec spec;
  spec.kind = kind;
  spec.border_m = 2.0;  // small fields keep the tests fast
  return spec;
}

bool IsMultipleOf(double v, double unit) {
  return std::abs(v / unit - std::round(v / unit)) < 1e-9;
}

TEST(TerrainKindTest, ParsesNamesAndListsThemOnError) {
  ASSERT_EQ(TerrainKindNames().size(), 5u);
  for (const auto& name : TerrainKindNames())
    EXPECT_EQ(TerrainKindName(ParseTerrainKind(name)), name);
  EXPECT_EQ(ParseTerrainKind("steps"), TerrainKind::kSteps);
  try {
    ParseTerrainKind("hills");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown terrain kind \"hills\"; allowed: \"flat\", \"uneven\", \"steps\", "
              "\"ramp\", \"stairs\"");
  }
}

TEST(TerrainTest, FlatIsEmptyField) {
  Rng rng(1);
  TerrainInfo info;
  const HeightField f = GenerateTerrain(Spec(TerrainKind::kFlat), rng, &info);
  EXPECT_TRUE(f.empty());
  EXPECT_EQ(f.HeightAt(3.0, -2.0), 0.0);
  EXPECT_EQ(info.spawn_z_m, 0.0);
}

TEST(TerrainTest, LayoutPutsTileCentreAtOrigin) {
  Rng rng(2);
  TerrainInfo info;
  TerrainSpec spec = Spec(TerrainKind::kUneven);
  const HeightField f = GenerateTerrain(spec, rng, &info);
  EXPECT_EQ(info.tile_samples, 80);  // int(8 / 0.1)
  EXPECT_EQ(info.tile_ix0, 20);      // int(2 / 0.1)
  EXPECT_EQ(f.nx, 120);
  EXPECT_EQ(f.ny, 120);
  EXPECT_NEAR(f.X(info.tile_ix0 + 40), 0.0, 1e-12);
  EXPECT_NEAR(f.Y(info.tile_iy0 + 40), 0.0, 1e-12);
  // the border is flat at 0
  for (int i = 0; i < f.nx; ++i) {
    EXPECT_EQ(f.at(i, 0), 0.0);
    EXPECT_EQ(f.at(i, f.ny - 1), 0.0);
    EXPECT_EQ(f.at(info.tile_ix0 - 1, i), 0.0);
  }
}

TEST(TerrainTest, UnevenHeightsAreDrawnLevels) {
  Rng rng(3);
  TerrainInfo info;
  const TerrainSpec spec = Spec(TerrainKind::kUneven);
  const HeightField f = GenerateTerrain(spec, rng, &info);
  // arange(int(-0.035/0.005), int(0.035/0.005) + 1, 1): −7..7 units
  ASSERT_EQ(info.level_choices_m.size(), 15u);
  EXPECT_NEAR(info.level_choices_m.front(), -0.035, 1e-12);
  EXPECT_NEAR(info.level_choices_m.back(), 0.035, 1e-12);
  std::set<long> allowed;
  for (double l : info.level_choices_m) allowed.insert(std::lround(l / spec.vertical_scale_m));
  for (double h : f.heights_m) {
    EXPECT_GE(h, -0.035 - 1e-12);
    EXPECT_LE(h, 0.035 + 1e-12);
    EXPECT_TRUE(IsMultipleOf(h, spec.vertical_scale_m)) << h;
    EXPECT_TRUE(allowed.count(std::lround(h / spec.vertical_scale_m))) << h;
  }
  EXPECT_GE(info.levels_used_m.size(), 8u);
  EXPECT_GE(f.min_height_m, -0.035 - 1e-12);
  EXPECT_LE(f.max_height_m, 0.035 + 1e-12);
}

TEST(TerrainTest, UnevenMatchesRandomUniformTerrainFormula) {
  // redraw the coarse grid from a copy of the generator, x-major, and interpolate in floating
  // point the way interp2d + rint does: every fine sample must agree
  const TerrainSpec spec = Spec(TerrainKind::kUneven);
  Rng rng(4), copy(4);
  TerrainInfo info;
  const HeightField f = GenerateTerrain(spec, rng, &info);
  const int nc = 40, n = 80;  // int(80 · 0.1 / 0.2), int(8 / 0.1)
  std::vector<std::vector<int>> coarse(nc, std::vector<int>(nc));
  for (int a = 0; a < nc; ++a)
    for (int b = 0; b < nc; ++b) coarse[a][b] = -7 + static_cast<int>(copy.Below(15));
  EXPECT_EQ(rng.NextU64(), copy.NextU64());  // exactly nc² draws were made
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = i * (nc - 1.0) / (n - 1), v = j * (nc - 1.0) / (n - 1);
      const int a = std::min(static_cast<int>(u), nc - 2),
                b = std::min(static_cast<int>(v), nc - 2);
      const double fu = u - a, fv = v - b;
      const double z = (1 - fu) * (1 - fv) * coarse[a][b] + fu * (1 - fv) * coarse[a + 1][b] +
                       (1 - fu) * fv * coarse[a][b + 1] + fu * fv * coarse[a + 1][b + 1];
      ASSERT_NEAR(f.at(info.tile_ix0 + i, info.tile_iy0 + j), std::nearbyint(z) * 0.005, 1e-12)
          << i << " " << j;
    }
  // corners are coarse samples themselves: pins the x-major draw order
  EXPECT_NEAR(f.at(info.tile_ix0 + n - 1, info.tile_iy0), coarse[nc - 1][0] * 0.005, 1e-12);
  EXPECT_NEAR(f.at(info.tile_ix0, info.tile_iy0 + n - 1), coarse[0][nc - 1] * 0.005, 1e-12);
}

TEST(TerrainTest, SameSeedSameFieldOtherSeedDiffers) {
  for (TerrainKind kind : {TerrainKind::kUneven, TerrainKind::kSteps}) {
    Rng a(77), b(77), c(78);
    const HeightField fa = GenerateTerrain(Spec(kind), a, nullptr);
    const HeightField fb = GenerateTerrain(Spec(kind), b, nullptr);
    const HeightField fc = GenerateTerrain(Spec(kind), c, nullptr);
    ASSERT_EQ(fa.heights_m.size(), fb.heights_m.size());
    EXPECT_EQ(0, std::memcmp(fa.heights_m.data(), fb.heights_m.data(),
                             fa.heights_m.size() * sizeof(double)));
    EXPECT_NE(fa.heights_m, fc.heights_m);
  }
}

// The height the field must have at tile sample (i, j): the last rectangle covering it, or 0
// (uncovered or on the platform).
double LastWriter(const TerrainInfo& info, int i, int j) {
  const int p0 = info.platform_ix0, p1 = p0 + info.platform_samples;
  if (i >= p0 && i < p1 && j >= info.platform_iy0 && j < info.platform_iy0 + info.platform_samples)
    return 0;
  double h = 0;
  for (const TerrainRect& r : info.rects)
    if (i >= r.ix0 && i < r.ix0 + r.nx && j >= r.iy0 && j < r.iy0 + r.ny) h = r.height_m;
  return h;
}

void CheckStepsField(const HeightField& f, const TerrainInfo& info) {
  ASSERT_EQ(info.rects.size(), 20u);
  int visible = 0;
  for (const TerrainRect& r : info.rects) {
    EXPECT_TRUE(r.nx == 10 || r.nx == 14 || r.nx == 18) << r.nx;  // range(10, 20, 4)
    EXPECT_TRUE(r.ny == 10 || r.ny == 14 || r.ny == 18) << r.ny;
    EXPECT_EQ((r.ix0 - info.tile_ix0) % 4, 0);
    EXPECT_EQ((r.iy0 - info.tile_iy0) % 4, 0);
    EXPECT_LE(r.ix0 + r.nx, info.tile_ix0 + info.tile_samples);
    EXPECT_NEAR(r.x_max_m - r.x_min_m, (r.nx - 1) * f.cell_m, 1e-9);
    const int ci = r.ix0 + r.nx / 2, cj = r.iy0 + r.ny / 2;
    EXPECT_EQ(f.at(ci, cj), LastWriter(info, ci, cj));
    visible += r.visible_samples;
  }
  // every sample is its last writer's height; visible counts add up
  int covered = 0;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      ASSERT_EQ(f.at(i, j), LastWriter(info, i, j)) << i << " " << j;
      const int p0 = info.platform_ix0, p1 = p0 + info.platform_samples;
      const bool on_platform = i >= p0 && i < p1 && j >= p0 && j < p1;
      bool in_rect = false;
      for (const TerrainRect& r : info.rects)
        in_rect |= i >= r.ix0 && i < r.ix0 + r.nx && j >= r.iy0 && j < r.iy0 + r.ny;
      covered += in_rect && !on_platform;
    }
  EXPECT_EQ(visible, covered);
  // the 3 m platform: samples [25, 55) of the tile
  EXPECT_EQ(info.platform_ix0, info.tile_ix0 + 25);
  EXPECT_EQ(info.platform_samples, 30);
  for (int j = info.platform_iy0; j < info.platform_iy0 + 30; ++j)
    for (int i = info.platform_ix0; i < info.platform_ix0 + 30; ++i) EXPECT_EQ(f.at(i, j), 0.0);
  EXPECT_EQ(info.spawn_z_m, 0.0);
}

TEST(TerrainTest, StepsExactModeUsesExactHeights) {
  for (double h : {0.025, 0.0275, 0.029}) {
    TerrainSpec spec = Spec(TerrainKind::kSteps);
    spec.steps.max_height_m = h;
    spec.steps.quantize = false;
    std::set<double> seen;
    for (uint64_t seed = 10; seed < 15; ++seed) {
      Rng rng(seed);
      TerrainInfo info;
      const HeightField f = GenerateTerrain(spec, rng, &info);
      CheckStepsField(f, info);
      for (const TerrainRect& r : info.rects) {
        const std::set<double> allowed = {-h, -h / 2, h / 2, h};
        EXPECT_TRUE(allowed.count(r.height_m)) << h << ": " << r.height_m;
        seen.insert(r.height_m);
      }
    }
    EXPECT_EQ(seen.size(), 4u) << h;
  }
}

TEST(TerrainTest, StepsQuantizedModeTruncatesLikeLeggedGym) {
  // int(h / 0.005) = 5 for all three; heights (−5, −5 // 2, 5 // 2, 5) = (−5, −3, 2, 5) units
  const std::vector<double> expected = {-0.025, -0.015, 0.010, 0.025};
  for (double h : {0.025, 0.0275, 0.029}) {
    TerrainSpec spec = Spec(TerrainKind::kSteps);
    spec.steps.max_height_m = h;
    spec.steps.quantize = true;
    std::set<long> seen;
    for (uint64_t seed = 20; seed < 25; ++seed) {
      Rng rng(seed);
      TerrainInfo info;
      const HeightField f = GenerateTerrain(spec, rng, &info);
      CheckStepsField(f, info);
      ASSERT_EQ(info.level_choices_m.size(), 4u);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(info.level_choices_m[k], expected[k], 1e-12);
      for (const TerrainRect& r : info.rects) {
        const bool ok = std::any_of(expected.begin(), expected.end(),
                                    [&](double e) { return std::abs(e - r.height_m) < 1e-12; });
        EXPECT_TRUE(ok) << h << ": " << r.height_m;
        seen.insert(std::lround(r.height_m / 0.005));
      }
    }
    EXPECT_EQ(seen, (std::set<long>{-5, -3, 2, 5})) << h;
  }
}

TEST(TerrainTest, RampRisesAtSlope) {
  TerrainSpec spec = Spec(TerrainKind::kRamp);
  Rng rng(5);
  TerrainInfo info;
  const HeightField f = GenerateTerrain(spec, rng, &info);
  const double grade = std::tan(25.0 * M_PI / 180.0);
  EXPECT_NEAR(info.ramp_rise_m, grade * 1.0, 1e-12);
  EXPECT_NEAR(info.ramp_foot_x_m, -4.0 + 2.0, 1e-12);
  EXPECT_NEAR(info.spawn_x_m, -3.0, 1e-12);
  EXPECT_EQ(info.spawn_z_m, 0.0);
  for (double y : {-3.0, 0.0, 2.5}) {
    for (double x = info.ramp_foot_x_m + 0.05; x + 0.3 < info.ramp_top_x_m; x += 0.1)
      EXPECT_NEAR((f.HeightAt(x + 0.3, y) - f.HeightAt(x, y)) / 0.3, grade, 1e-9) << x;
    for (double x = info.ramp_top_end_x_m + 0.05; x + 0.3 < info.ramp_end_x_m; x += 0.1)
      EXPECT_NEAR((f.HeightAt(x + 0.3, y) - f.HeightAt(x, y)) / 0.3, -grade, 1e-9) << x;
    EXPECT_NEAR(f.HeightAt(info.ramp_foot_x_m - 0.5, y), 0.0, 1e-12);
    EXPECT_NEAR(f.HeightAt(0.5 * (info.ramp_top_x_m + info.ramp_top_end_x_m), y), info.ramp_rise_m,
                1e-9);
    EXPECT_NEAR(f.HeightAt(info.ramp_end_x_m + 0.5, y), 0.0, 1e-12);
  }
  EXPECT_NEAR(f.max_height_m, info.ramp_rise_m, 1e-9);
}

TEST(TerrainTest, StairsAreMultiplesOfStepHeight) {
  for (bool down : {false, true}) {
    TerrainSpec spec = Spec(TerrainKind::kStairs);
    spec.stairs.down = down;
    Rng rng(6);
    TerrainInfo info;
    const HeightField f = GenerateTerrain(spec, rng, &info);
    const double step = spec.stairs.step_height_m;
    for (double h : f.heights_m) {
      EXPECT_TRUE(IsMultipleOf(h, step)) << h;
      EXPECT_LE(std::abs(h), 4 * step + 1e-12);
    }
    EXPECT_EQ(info.levels_used_m.size(), 5u);  // 0..4 steps
    EXPECT_NEAR(info.stair_tread_m, 0.3, 1e-12);
    EXPECT_NEAR(down ? f.min_height_m : f.max_height_m, (down ? -4 : 4) * step, 1e-12);
    // along x: 0 on the run-up, one riser per tread up to the landing, then back down
    const int j = info.tile_iy0 + 40;
    int risers = 0;
    for (int i = 1; i < f.nx; ++i) {
      const double d = (f.at(i, j) - f.at(i - 1, j)) * (down ? -1 : 1);
      if (d != 0) {
        EXPECT_NEAR(std::abs(d), step, 1e-12);
        ++risers;
      }
    }
    EXPECT_EQ(risers, 8);
    EXPECT_EQ(f.HeightAt(info.spawn_x_m, 0), 0.0);
  }
}

TEST(TerrainTest, HeightAtFollowsTheCellDiagonal) {
  HeightField f;
  f.nx = f.ny = 2;
  f.cell_m = 0.5;
  f.origin_x_m = 1.0;
  f.origin_y_m = -1.0;
  f.heights_m = {0.0, 1.0, 2.0, 4.0};  // (0,0) (1,0) (0,1) (1,1)
  EXPECT_DOUBLE_EQ(f.HeightAt(1.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(f.HeightAt(1.5, -0.5), 4.0);
  EXPECT_DOUBLE_EQ(f.HeightAt(1.25, -1.0), 0.5);  // along an edge: linear
  // below the diagonal (fx > fy): plane through 00, 10, 11
  EXPECT_DOUBLE_EQ(f.HeightAt(1.0 + 0.5 * 0.75, -1.0 + 0.5 * 0.25), 0.75 * 1 + 0.25 * 3);
  // above it: plane through 00, 11, 01
  EXPECT_DOUBLE_EQ(f.HeightAt(1.0 + 0.5 * 0.25, -1.0 + 0.5 * 0.75), 0.75 * 2 + 0.25 * 2);
  // clamped outside
  EXPECT_DOUBLE_EQ(f.HeightAt(-10.0, -10.0), 0.0);
  EXPECT_DOUBLE_EQ(f.HeightAt(10.0, 10.0), 4.0);
}

TEST(TerrainTest, InvalidSpecsNameTheField) {
  TerrainSpec spec = Spec(TerrainKind::kSteps);
  spec.steps.min_size_m = 2.0;  // range(20, 20, 4) is empty
  Rng rng(7);
  try {
    GenerateTerrain(spec, rng, nullptr);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("TerrainSpec.steps.min_size_m = 2"), std::string::npos)
        << e.what();
  }
  spec = Spec(TerrainKind::kRamp);
  spec.ramp.run_up_m = 7.0;
  EXPECT_THROW(ValidateTerrainSpec(spec), std::invalid_argument);
  spec = Spec(TerrainKind::kUneven);
  spec.uneven.step_m = 0.001;
  EXPECT_THROW(ValidateTerrainSpec(spec), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::sim
