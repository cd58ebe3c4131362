// Scene extraction: a RobotModel, its link poses and the terrain in, a flat list of world-posed,
// coloured primitives out (MuJoCo's mjv_updateScene). A rasterizer only draws a Scene; keeping
// every pose and colour decision here lets tests check what would be drawn without GL.
//
// Frames (monogram notation): W = world, L = a URDF link frame, S = a shape's own frame (box
// centred on its extents, sphere at its centre, cylinder centred with its axis along z). Units:
// metres; colours are linear RGBA in [0, 1].
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "harness/sim/robot_model.h"
#include "harness/sim/terrain.h"

namespace solobench::render {

// One shape to draw, already in the world.
struct ScenePrimitive {
  sim::Primitive::Kind kind = sim::Primitive::Kind::kBox;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  // shape pose in the world
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // as sim::Primitive::size: box full extents;
                                                   // sphere (r,·,·); cylinder (r, length, ·), m
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};        // colour
  int link = -1;  // index into RobotModel::links; -1 for terrain and markers
};

// A triangulated height field in world coordinates. Floats: what a GL vertex buffer takes, and
// ample for a field a few tens of metres across (float spacing there is ~2 µm).
struct TerrainMesh {
  std::vector<Eigen::Vector3f> vertices;  // (nv) world positions of the samples, m
  std::vector<Eigen::Vector3f> normals;   // (nv) unit surface normals, z > 0
  std::vector<uint32_t> indices;  // (3·ntri) vertex indices, counter-clockwise seen from +z
};

// Everything a frame draws. terrain empty means the plane z = 0 (flat ground, or no field).
struct Scene {
  std::vector<ScenePrimitive> primitives;  // robot visuals, then markers, in the order added
  std::optional<TerrainMesh> terrain;      // ground, when a height field is drawn
};

// Appends one primitive per visual of every link, X_WS = X_WL · X_LS, colour from the visual.
// X_WL: the pose of each link frame in the world, one per model link (RobotModel::LinkPoses or
// World::LinkPoses). Throws std::invalid_argument when X_WL.size() != model.links.size().
void AddRobot(const sim::RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL,
              Scene* scene);

// Triangulates the samples whose world (x, y) lies inside the closed window [x_min, x_max] ×
// [y_min, y_max], m. Each cell is split along the diagonal (ix, iy)–(ix+1, iy+1), the surface
// HeightField::HeightAt and the collision shape use, so the drawn ground is the touched ground.
// Normals come from central differences over the whole field (one-sided at its edges), so a
// window edge shades like the interior. A window holding fewer than 2×2 samples, or an empty
// field, gives an empty mesh: there is no cell to draw.
TerrainMesh MeshHeightField(const sim::HeightField& field, double x_min, double x_max, double y_min,
                            double y_max);

// Appends a sphere of radius_m at each world point p_W (contacts, targets), link -1.
void AddContactMarkers(const std::vector<Eigen::Vector3d>& p_W, double radius_m, Scene* scene);

}  // namespace solobench::render
