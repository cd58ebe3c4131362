// Internal to solobench_render (not for other targets): the Rasterizer's unit meshes, built on
// the CPU and uploaded once per context, and the model matrix that scales one to a primitive.
// Also the terrain mesh's buffer layout and height range. Kept apart from the GL code so the
// geometry can be checked without a context.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace solobench::render::internal {

struct Mesh {
  std::vector<float> vertices;  // (x, y, z, nx, ny, nz) per vertex
  std::vector<uint32_t> indices;
  void Add(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  uint32_t count() const { return static_cast<uint32_t>(vertices.size() / 6); }
};

// unit box: ±0.5 on each axis, a normal per face
Mesh BoxMesh();

// unit sphere: radius 1, latitude-longitude grid
Mesh SphereMesh(int slices, int stacks);

// unit cylinder: radius 1 about z, z in [−0.5, 0.5], with caps
Mesh CylinderMesh(int slices);

// the model matrix of a primitive: its pose times the scale of the unit mesh
Eigen::Matrix4f ModelMatrix(const ScenePrimitive& p);

// the terrain's vertex buffer: every position (x, y, z), then every normal, in two ranges of
// 3·nv floats; t.normals must be as many as t.vertices
std::vector<float> PackTerrain(const TerrainMesh& t);

// the lowest and highest vertex z, m, for height shading; widened by 5 mm each way when they
// lie closer than 1 cm, so a flat field does not divide by zero. t.vertices must not be empty.
Eigen::Vector2f HeightRange(const TerrainMesh& t);

}  // namespace solobench::render::internal
