// Bullet collision objects for a generated terrain.
//
// Which representation each kind uses, and why:
//   flat          btStaticPlaneShape at z = 0: exact, infinite, and the cheapest contact.
//   uneven, ramp  btHeightfieldTerrainShape over the field's samples (float heights): smooth
//                 ground whose samples are the ground, the cheapest non-plane shape. Its cells
//                 are split along the diagonal (ix, iy)–(ix+1, iy+1) (flipQuadEdges), which
//                 HeightField::HeightAt follows, so the ground is exactly where HeightAt says.
//   steps, stairs btBvhTriangleMeshShape built like legged_gym's convert_heightfield_to_trimesh
//                 with a slope threshold: where a neighbouring sample is higher by more than
//                 wall_slope_threshold · cell, the lower vertex moves onto the higher sample's
//                 x/y, so the step is a vertical wall, not a 14° ramp over one 0.1 m cell. The
//                 wall therefore stands at the outermost sample of the higher side: a raised
//                 rectangle's top spans exactly its samples, a sunken one's floor reaches one
//                 cell past its samples (legged_gym's geometry). Only the part of the field
//                 that is not flat, plus two rings of samples, is meshed cell by cell; the flat
//                 rest of the border is a few large triangles at z = 0, which keeps the BVH small.
// Bullet keeps pointers into the height and vertex arrays, so this object owns them with the
// shapes and must outlive any collision world the objects are added to (remove them first).
#pragma once

#include <memory>
#include <vector>

#include "harness/sim/terrain.h"

class btCollisionObject;

namespace solobench::sim {

enum class TerrainRepresentation { kPlane, kHeightfield, kTriangleMesh };

// The representation GenerateTerrain's output of this kind gets (see above).
TerrainRepresentation RepresentationFor(TerrainKind kind);

class TerrainCollision {
 public:
  // field as GenerateTerrain made it for spec (flat: the empty field). Throws
  // std::invalid_argument if a non-flat kind comes with an empty field or vice versa.
  TerrainCollision(const HeightField& field, const TerrainSpec& spec);
  ~TerrainCollision();
  TerrainCollision(const TerrainCollision&) = delete;
  TerrainCollision& operator=(const TerrainCollision&) = delete;

  // The static collision objects to add to a world (owned here).
  std::vector<btCollisionObject*> objects() const;

  // Coulomb friction coefficient and restitution of the ground (Bullet combines them with the
  // other body's by multiplication).
  void SetContact(double friction, double restitution);

  TerrainRepresentation representation() const { return representation_; }
  // Triangles in the mesh (kTriangleMesh only; 0 otherwise).
  int num_triangles() const;

 private:
  struct Impl;
  TerrainRepresentation representation_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace solobench::sim
