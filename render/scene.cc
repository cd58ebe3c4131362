#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace solobench::render {
namespace {

// a marker colour that stands out against the grey robot and ground
const Eigen::Vector4d kMarkerRgba{0.9, 0.1, 0.1, 1.0};

// sample index range [lo, hi] of the samples at origin + i·cell inside [min, max], clamped to
// [0, n-1]; the slack keeps a sample that lies on the window edge up to rounding
void SampleRange(double origin, double cell, int n, double min, double max, int* lo, int* hi) {
  const double slack = 1e-9;
  *lo = std::max(0, static_cast<int>(std::ceil((min - origin) / cell - slack)));
  *hi = std::min(n - 1, static_cast<int>(std::floor((max - origin) / cell + slack)));
}

}  // namespace

void AddRobot(const sim::RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL,
              Scene* scene) {
  if (X_WL.size() != model.links.size()) {
    throw std::invalid_argument("AddRobot: expected " + std::to_string(model.links.size()) +
                                " link poses, got " + std::to_string(X_WL.size()));
  }
  for (size_t l = 0; l < model.links.size(); ++l) {
    for (const sim::Primitive& visual : model.links[l].visuals) {
      ScenePrimitive p;
      p.kind = visual.kind;
      p.X_WS = X_WL[l] * visual.X_LS;
      p.size = visual.size;
      p.rgba = visual.rgba;
      p.link = static_cast<int>(l);
      scene->primitives.push_back(p);
    }
  }
}

TerrainMesh MeshHeightField(const sim::HeightField& field, double x_min, double x_max, double y_min,
                            double y_max) {
  TerrainMesh mesh;
  if (field.empty()) return mesh;
  int ix0, ix1, iy0, iy1;
  SampleRange(field.origin_x_m, field.cell_m, field.nx, x_min, x_max, &ix0, &ix1);
  SampleRange(field.origin_y_m, field.cell_m, field.ny, y_min, y_max, &iy0, &iy1);
  if (ix1 - ix0 < 1 || iy1 - iy0 < 1) return mesh;
  const int wx = ix1 - ix0 + 1, wy = iy1 - iy0 + 1;

  // vertices and normals, x fastest; slopes use the field's neighbours beyond the window (the
  // window holds ≥ 2 samples per axis, so nx, ny ≥ 2 and no difference divides by zero)
  mesh.vertices.reserve(static_cast<size_t>(wx) * wy);
  mesh.normals.reserve(static_cast<size_t>(wx) * wy);
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int xl = std::max(ix - 1, 0), xr = std::min(ix + 1, field.nx - 1);
      const int yl = std::max(iy - 1, 0), yr = std::min(iy + 1, field.ny - 1);
      const double dhdx = (field.at(xr, iy) - field.at(xl, iy)) / ((xr - xl) * field.cell_m);
      const double dhdy = (field.at(ix, yr) - field.at(ix, yl)) / ((yr - yl) * field.cell_m);
      const Eigen::Vector3d n = Eigen::Vector3d(-dhdx, -dhdy, 1.0).normalized();
      mesh.vertices.emplace_back(static_cast<float>(field.X(ix)), static_cast<float>(field.Y(iy)),
                                 static_cast<float>(field.at(ix, iy)));
      mesh.normals.push_back(n.cast<float>());
    }
  }

  // two triangles per cell, split like HeightAt: (00, 10, 11) and (00, 11, 01)
  mesh.indices.reserve(static_cast<size_t>(wx - 1) * (wy - 1) * 6);
  for (int j = 0; j + 1 < wy; ++j) {
    for (int i = 0; i + 1 < wx; ++i) {
      const uint32_t v00 = static_cast<uint32_t>(j * wx + i), v10 = v00 + 1;
      const uint32_t v01 = v00 + static_cast<uint32_t>(wx), v11 = v01 + 1;
      mesh.indices.insert(mesh.indices.end(), {v00, v10, v11, v00, v11, v01});
    }
  }
  return mesh;
}

void AddContactMarkers(const std::vector<Eigen::Vector3d>& p_W, double radius_m, Scene* scene) {
  for (const Eigen::Vector3d& p : p_W) {
    ScenePrimitive s;
    s.kind = sim::Primitive::Kind::kSphere;
    s.X_WS = Eigen::Isometry3d::Identity();
    s.X_WS.translation() = p;
    s.size = Eigen::Vector3d(radius_m, 0, 0);
    s.rgba = kMarkerRgba;
    s.link = -1;
    scene->primitives.push_back(s);
  }
}

}  // namespace solobench::render
