#include "render/raster_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace solobench::render::internal {
namespace {

// every index names a vertex, every normal is unit length, triangles are whole
void ExpectWellFormed(const Mesh& m) {
  ASSERT_EQ(m.vertices.size() % 6, 0u);
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (uint32_t i : m.indices) EXPECT_LT(i, m.count());
  for (uint32_t v = 0; v < m.count(); ++v) {
    const Eigen::Vector3f n(m.vertices[6 * v + 3], m.vertices[6 * v + 4], m.vertices[6 * v + 5]);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-5f) << "vertex " << v;
  }
}

TEST(RasterMeshTest, BoxIsAUnitCubeWithAQuadPerFace) {
  const Mesh m = BoxMesh();
  ExpectWellFormed(m);
  EXPECT_EQ(m.count(), 24u);  // 4 corners per face, each with its face's normal
  EXPECT_EQ(m.indices.size(), 36u);
  for (uint32_t v = 0; v < m.count(); ++v)
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(std::abs(m.vertices[6 * v + c]), 0.5f);
}

TEST(RasterMeshTest, SphereHasUnitRadiusAndOutwardNormals) {
  const Mesh m = SphereMesh(8, 4);
  ExpectWellFormed(m);
  EXPECT_EQ(m.count(), 9u * 5u);
  EXPECT_EQ(m.indices.size(), 8u * 4u * 6u);
  for (uint32_t v = 0; v < m.count(); ++v) {
    const Eigen::Vector3f p(m.vertices[6 * v], m.vertices[6 * v + 1], m.vertices[6 * v + 2]);
    const Eigen::Vector3f n(m.vertices[6 * v + 3], m.vertices[6 * v + 4], m.vertices[6 * v + 5]);
    EXPECT_NEAR(p.norm(), 1.0f, 1e-5f);
    EXPECT_NEAR((p - n).norm(), 0.0f, 1e-6f);
  }
}

TEST(RasterMeshTest, CylinderHasASideAndTwoCaps) {
  const int slices = 6;
  const Mesh m = CylinderMesh(slices);
  ExpectWellFormed(m);
  // side: 2 per slice edge; each cap: a centre and its rim
  EXPECT_EQ(m.count(), static_cast<uint32_t>(2 * (slices + 1) + 2 * (1 + slices + 1)));
  EXPECT_EQ(m.indices.size(), static_cast<size_t>(6 * slices + 2 * 3 * slices));
  for (uint32_t v = 0; v < m.count(); ++v)
    EXPECT_FLOAT_EQ(std::abs(m.vertices[6 * v + 2]), 0.5f) << "vertex " << v;
}

TEST(RasterMeshTest, ModelMatrixScalesTheUnitMeshToThePrimitive) {
  ScenePrimitive p;
  p.X_WS = Eigen::Isometry3d::Identity();
  p.X_WS.translation() = Eigen::Vector3d(1, 2, 3);
  p.X_WS.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  p.size = Eigen::Vector3d(0.2, 0.4, 0.6);

  p.kind = sim::Primitive::Kind::kBox;  // full extents: the unit box's +x corner goes to 0.1
  Eigen::Vector4f corner = ModelMatrix(p) * Eigen::Vector4f(0.5f, 0, 0, 1);
  EXPECT_TRUE(corner.isApprox(Eigen::Vector4f(1, 2.1f, 3, 1), 1e-5f)) << corner.transpose();

  p.kind = sim::Primitive::Kind::kSphere;  // radius size.x on every axis
  corner = ModelMatrix(p) * Eigen::Vector4f(0, 0, 1, 1);
  EXPECT_TRUE(corner.isApprox(Eigen::Vector4f(1, 2, 3.2f, 1), 1e-5f)) << corner.transpose();

  p.kind = sim::Primitive::Kind::kCylinder;  // radius size.x, length size.y along z
  corner = ModelMatrix(p) * Eigen::Vector4f(1, 0, 0.5f, 1);
  EXPECT_TRUE(corner.isApprox(Eigen::Vector4f(1, 2.2f, 3.2f, 1), 1e-5f)) << corner.transpose();
}

}  // namespace
}  // namespace solobench::render::internal
