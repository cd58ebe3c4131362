#include "harness/sim/terrain_collision.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

namespace solobench::sim {
namespace {

using core::Rng;

// A bare collision world holding only the terrain, for ray casts.
class RayWorld {
 public:
  explicit RayWorld(const TerrainCollision& terrain) : terrain_(terrain) {
    dispatcher_ = std::make_unique<btCollisionDispatcher>(&config_);
    world_ = std::make_unique<btCollisionWorld>(dispatcher_.get(), &broadphase_, &config_);
    for (btCollisionObject* o : terrain_.objects()) world_->addCollisionObject(o);
    world_->updateAabbs();
  }
  ~RayWorld() {
    for (btCollisionObject* o : terrain_.objects()) world_->removeCollisionObject(o);
  }
  // z of the first hit of a ray straight down through (x, y); NaN when nothing is hit
  double HitZ(double x, double y) const {
    const btVector3 from(x, y, 5.0), to(x, y, -5.0);
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    world_->rayTest(from, to, cb);
    return cb.hasHit() ? cb.m_hitPointWorld.z() : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  const TerrainCollision& terrain_;
  btDefaultCollisionConfiguration config_;
  btDbvtBroadphase broadphase_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btCollisionWorld> world_;
};

constexpr double kTol = 1e-4;

TerrainSpec CollisionSpec(TerrainKind kind) {
  TerrainSpec spec;
  spec.kind = kind;
  spec.border_m = 2.0;
  return spec;
}

TEST(TerrainCollisionTest, FlatIsPlaneAtZero) {
  const TerrainSpec spec = CollisionSpec(TerrainKind::kFlat);
  Rng rng(1);
  const HeightField f = GenerateTerrain(spec, rng, nullptr);
  TerrainCollision terrain(f, spec);
  EXPECT_EQ(terrain.representation(), TerrainRepresentation::kPlane);
  ASSERT_EQ(terrain.objects().size(), 1u);
  RayWorld world(terrain);
  Rng points(2);
  for (int k = 0; k < 50; ++k) {
    const double x = points.Uniform(-50, 50), y = points.Uniform(-50, 50);
    EXPECT_NEAR(world.HitZ(x, y), 0.0, kTol) << x << " " << y;
  }
}

TEST(TerrainCollisionTest, SetContactReachesTheObjects) {
  const TerrainSpec spec = CollisionSpec(TerrainKind::kRamp);
  Rng rng(1);
  TerrainCollision terrain(GenerateTerrain(spec, rng, nullptr), spec);
  terrain.SetContact(0.7, 0.2);
  for (btCollisionObject* o : terrain.objects()) {
    EXPECT_DOUBLE_EQ(o->getFriction(), 0.7);
    EXPECT_DOUBLE_EQ(o->getRestitution(), 0.2);
    EXPECT_TRUE(o->isStaticObject());
  }
  EXPECT_THROW(TerrainCollision(HeightField{}, spec), std::invalid_argument);
}

// Smooth kinds: the ground is exactly HeightAt everywhere, border included.
void CheckSmooth(const TerrainSpec& spec, uint64_t seed) {
  Rng rng(seed);
  TerrainInfo info;
  const HeightField f = GenerateTerrain(spec, rng, &info);
  TerrainCollision terrain(f, spec);
  EXPECT_EQ(terrain.representation(), TerrainRepresentation::kHeightfield);
  RayWorld world(terrain);
  Rng points(seed + 100);
  const double lo = f.X(0), hi = f.X(f.nx - 1);
  for (int k = 0; k < 500; ++k) {
    const double x = points.Uniform(lo, hi), y = points.Uniform(lo, hi);
    ASSERT_NEAR(world.HitZ(x, y), f.HeightAt(x, y), kTol) << x << " " << y;
  }
  // every sample of the tile and its first border ring
  for (int j = info.tile_iy0 - 1; j <= info.tile_iy0 + info.tile_samples; ++j)
    for (int i = info.tile_ix0 - 1; i <= info.tile_ix0 + info.tile_samples; ++i)
      ASSERT_NEAR(world.HitZ(f.X(i), f.Y(j)), f.at(i, j), kTol) << i << " " << j;
}

TEST(TerrainCollisionTest, UnevenGroundIsWhereHeightAtSays) {
  CheckSmooth(CollisionSpec(TerrainKind::kUneven), 3);
  // an asymmetric range moves the height AABB's centre (where Bullet puts the shape) off 0
  TerrainSpec spec = CollisionSpec(TerrainKind::kUneven);
  spec.uneven.min_height_m = -0.01;
  spec.uneven.max_height_m = 0.06;
  CheckSmooth(spec, 4);
}

TEST(TerrainCollisionTest, RampGroundIsWhereHeightAtSays) {
  CheckSmooth(CollisionSpec(TerrainKind::kRamp), 5);
  TerrainSpec spec = CollisionSpec(TerrainKind::kRamp);
  spec.ramp.down = false;  // ends in a cliff down to the border at the tile's +x edge
  spec.ramp.slope_deg = 10;
  CheckSmooth(spec, 6);
}

// Whether samples [i−r, i+1+r] × [j−r, j+1+r] all have the height of (i, j): then cell (i, j)
// of a step mesh is flat and no moved vertex reaches into it.
bool FlatAround(const HeightField& f, int i, int j, int r) {
  for (int b = j - r; b <= j + 1 + r; ++b)
    for (int a = i - r; a <= i + 1 + r; ++a) {
      if (a < 0 || b < 0 || a >= f.nx || b >= f.ny) return false;
      if (f.at(a, b) != f.at(i, j)) return false;
    }
  return true;
}

// Where a wall between samples lo_i and hi_i = lo_i ± 1 (x direction when along_x) stands:
// at the higher sample's x. Checks the hits 1 cm either side. Returns whether it checked
// (only walls with two clean samples on each side and clean neighbouring rows qualify).
bool CheckWall(const RayWorld& world, const HeightField& f, int i_a, int i_b, int j, bool along_x) {
  auto h = [&](int i, int jj) { return along_x ? f.at(i, jj) : f.at(jj, i); };
  const int dir = i_b - i_a;  // ±1
  const int n = along_x ? f.nx : f.ny, m = along_x ? f.ny : f.nx;
  if (i_a - dir < 0 || i_a - dir >= n || i_b + dir < 0 || i_b + dir >= n || j < 1 || j + 1 >= m)
    return false;
  const double ha = h(i_a, j), hb = h(i_b, j);
  if (ha == hb) return false;
  for (int jj = j - 1; jj <= j + 1; ++jj)
    if (h(i_a - dir, jj) != ha || h(i_a, jj) != ha || h(i_b, jj) != hb || h(i_b + dir, jj) != hb)
      return false;
  const int i_high = hb > ha ? i_b : i_a;
  const double wall = along_x ? f.X(i_high) : f.Y(i_high);
  const double across = (along_x ? f.Y(j) : f.X(j)) + 0.03;  // off the cell edge
  // the side of i_a is at wall − 1 cm·dir
  auto hit = [&](double s) { return along_x ? world.HitZ(s, across) : world.HitZ(across, s); };
  EXPECT_NEAR(hit(wall - 0.01 * dir), ha, kTol) << "wall at " << wall;
  EXPECT_NEAR(hit(wall + 0.01 * dir), hb, kTol) << "wall at " << wall;
  return true;
}

TEST(TerrainCollisionTest, StepsAreFlatTopsWithVerticalWalls) {
  int flat_points = 0, centres = 0, walls = 0;
  for (uint64_t seed : {11, 12, 13}) {
    for (bool quantize : {true, false}) {
      TerrainSpec spec = CollisionSpec(TerrainKind::kSteps);
      spec.steps.quantize = quantize;
      spec.steps.max_height_m = 0.029;
      Rng rng(seed);
      TerrainInfo info;
      const HeightField f = GenerateTerrain(spec, rng, &info);
      TerrainCollision terrain(f, spec);
      EXPECT_EQ(terrain.representation(), TerrainRepresentation::kTriangleMesh);
      // the tile plus two rings is meshed per cell, the rest of the border is 8 triangles
      EXPECT_LE(terrain.num_triangles(), 2 * 83 * 83 + 8);
      RayWorld world(terrain);

      // random points in flat cells hit the sample height (tile and border)
      Rng points(seed + 200);
      for (int k = 0; k < 400; ++k) {
        const double x = points.Uniform(f.X(0), f.X(f.nx - 1));
        const double y = points.Uniform(f.Y(0), f.Y(f.ny - 1));
        const int i = static_cast<int>((x - f.origin_x_m) / f.cell_m);
        const int j = static_cast<int>((y - f.origin_y_m) / f.cell_m);
        if (!FlatAround(f, i, j, 1)) continue;
        ++flat_points;
        ASSERT_NEAR(world.HitZ(x, y), f.at(i, j), kTol) << x << " " << y;
      }
      // sample points away from walls hit the sample exactly
      for (int j = info.tile_iy0; j < info.tile_iy0 + info.tile_samples; ++j)
        for (int i = info.tile_ix0; i < info.tile_ix0 + info.tile_samples; ++i)
          if (FlatAround(f, i - 1, j - 1, 2)) {
            ASSERT_NEAR(world.HitZ(f.X(i), f.Y(j)), f.at(i, j), kTol) << i << " " << j;
          }
      // rectangle centres, where still visible, hit the rectangle's height
      for (const TerrainRect& r : info.rects) {
        const int ci = r.ix0 + r.nx / 2, cj = r.iy0 + r.ny / 2;
        if (f.at(ci, cj) != r.height_m || !FlatAround(f, ci, cj, 1)) continue;
        ++centres;
        EXPECT_NEAR(world.HitZ(f.X(ci) + 0.03, f.Y(cj) + 0.04), r.height_m, kTol);
        EXPECT_NEAR(world.HitZ(f.X(ci), f.Y(cj)), r.height_m, kTol);
      }
      // walls on each rectangle's four edges, through its middle row and column
      for (const TerrainRect& r : info.rects) {
        const int ci = r.ix0 + r.nx / 2, cj = r.iy0 + r.ny / 2;
        walls += CheckWall(world, f, r.ix0 - 1, r.ix0, cj, true);
        walls += CheckWall(world, f, r.ix0 + r.nx, r.ix0 + r.nx - 1, cj, true);
        walls += CheckWall(world, f, r.iy0 - 1, r.iy0, ci, false);
        walls += CheckWall(world, f, r.iy0 + r.ny, r.iy0 + r.ny - 1, ci, false);
      }
    }
  }
  RecordProperty("flat_points", flat_points);
  RecordProperty("centres", centres);
  RecordProperty("walls", walls);
  EXPECT_GE(flat_points, 50 * 6);
  EXPECT_GE(centres, 20);
  EXPECT_GE(walls, 40);
}

TEST(TerrainCollisionTest, StairRisersAreVertical) {
  for (bool down : {false, true}) {
    TerrainSpec spec = CollisionSpec(TerrainKind::kStairs);
    spec.stairs.down = down;
    Rng rng(9);
    TerrainInfo info;
    const HeightField f = GenerateTerrain(spec, rng, &info);
    TerrainCollision terrain(f, spec);
    RayWorld world(terrain);
    int risers = 0;
    for (int jj : {info.tile_iy0 + 5, info.tile_iy0 + 40, info.tile_iy0 + 70}) {
      for (int i = info.tile_ix0 - 1; i < info.tile_ix0 + info.tile_samples; ++i)
        risers += CheckWall(world, f, i, i + 1, jj, true);
    }
    EXPECT_EQ(risers, 3 * 8);
    // tread middles: the tread's level
    Rng points(10);
    int checked = 0;
    for (int k = 0; k < 200; ++k) {
      const double x = points.Uniform(f.X(0), f.X(f.nx - 1));
      const double y = points.Uniform(f.Y(0), f.Y(f.ny - 1));
      const int i = static_cast<int>((x - f.origin_x_m) / f.cell_m);
      const int j = static_cast<int>((y - f.origin_y_m) / f.cell_m);
      if (!FlatAround(f, i, j, 1)) continue;
      ++checked;
      EXPECT_NEAR(world.HitZ(x, y), f.at(i, j), kTol) << x << " " << y;
    }
    EXPECT_GE(checked, 50);
  }
}

}  // namespace
}  // namespace solobench::sim
