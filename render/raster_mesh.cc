#include "render/raster_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace solobench::render::internal {

// unit box: ±0.5 on each axis, a normal per face
Mesh BoxMesh() {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3);
      const Eigen::Vector3f v = n.cross(u);
      const uint32_t base = m.count();
      for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        m.Add(0.5f * (n + static_cast<float>(a) * u + static_cast<float>(b) * v), n);
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return m;
}

// unit sphere: radius 1, latitude-longitude grid
Mesh SphereMesh(int slices, int stacks) {
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * M_PI * j / slices;
      const Eigen::Vector3f p(static_cast<float>(std::sin(theta) * std::cos(phi)),
                              static_cast<float>(std::sin(theta) * std::sin(phi)),
                              static_cast<float>(std::cos(theta)));
      m.Add(p, p);
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = static_cast<uint32_t>(i * (slices + 1) + j), b = a + slices + 1;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

// unit cylinder: radius 1 about z, z in [−0.5, 0.5], with caps
Mesh CylinderMesh(int slices) {
  Mesh m;
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2 * M_PI * j / slices;
    const Eigen::Vector3f n(static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)),
                            0.0f);
    m.Add(n + Eigen::Vector3f(0, 0, -0.5f), n);
    m.Add(n + Eigen::Vector3f(0, 0, 0.5f), n);
  }
  for (int j = 0; j < slices; ++j) {
    const uint32_t a = static_cast<uint32_t>(2 * j);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (int sign = -1; sign <= 1; sign += 2) {
    const Eigen::Vector3f n(0, 0, static_cast<float>(sign));
    const uint32_t centre = m.count();
    m.Add(0.5f * n, n);
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * M_PI * j / slices;
      m.Add(Eigen::Vector3f(static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)),
                            0.5f * static_cast<float>(sign)),
            n);
    }
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = centre + 1 + static_cast<uint32_t>(j);
      if (sign > 0)
        m.indices.insert(m.indices.end(), {centre, a, a + 1});
      else
        m.indices.insert(m.indices.end(), {centre, a + 1, a});
    }
  }
  return m;
}

// the model matrix of a primitive: its pose times the scale of the unit mesh
Eigen::Matrix4f ModelMatrix(const ScenePrimitive& p) {
  Eigen::Vector3d scale = p.size;  // box: the full extents
  switch (p.kind) {
    case sim::Primitive::Kind::kBox:
      break;
    case sim::Primitive::Kind::kSphere:
      scale = Eigen::Vector3d::Constant(p.size.x());
      break;
    case sim::Primitive::Kind::kCylinder:
      scale = Eigen::Vector3d(p.size.x(), p.size.x(), p.size.y());
      break;
  }
  Eigen::Matrix4d m = p.X_WS.matrix();
  m.block<3, 3>(0, 0) = p.X_WS.linear() * scale.asDiagonal();
  return m.cast<float>();
}

std::vector<float> PackTerrain(const TerrainMesh& t) {
  std::vector<float> packed(t.vertices.size() * 6);
  for (size_t i = 0; i < t.vertices.size(); ++i) {
    std::memcpy(&packed[3 * i], t.vertices[i].data(), 12);
    std::memcpy(&packed[3 * (t.vertices.size() + i)], t.normals[i].data(), 12);
  }
  return packed;
}

Eigen::Vector2f HeightRange(const TerrainMesh& t) {
  float lo = t.vertices.front().z(), hi = lo;
  for (const auto& v : t.vertices) {
    lo = std::min(lo, v.z());
    hi = std::max(hi, v.z());
  }
  if (hi - lo < 0.01f) {
    lo -= 0.005f;
    hi += 0.005f;
  }
  return Eigen::Vector2f(lo, hi);
}

}  // namespace solobench::render::internal
