#include "harness/sim/terrain_collision.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <stdexcept>

namespace solobench::sim {

struct TerrainCollision::Impl {
  // kept alive for Bullet, which stores pointers into them
  std::vector<float> heights_f;    // heightfield samples, row-major like HeightField
  std::vector<btScalar> vertices;  // mesh vertices, x y z
  std::vector<int> indices;        // mesh triangles, 3 per triangle
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btCollisionObject> object;
};

namespace {

// Appends the vertices (x y z) and triangles (3 indices each) of the legged_gym-style trimesh.
void BuildMesh(const HeightField& f, double slope_threshold, std::vector<btScalar>& v,
               std::vector<int>& idx) {
  // cells whose samples are not all 0, grown by two rings: the outer ring's neighbours are all
  // 0, so its vertices never move and it joins the flat border triangles without gaps
  int i0 = f.nx, i1 = -1, j0 = f.ny, j1 = -1;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i)
      if (f.at(i, j) != 0)
        i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
  auto add_vertex = [&](double x, double y, double z) {
    v.insert(v.end(), {btScalar(x), btScalar(y), btScalar(z)});
    return static_cast<int>(v.size() / 3 - 1);
  };
  // a triangle, skipped when degenerate (a collapsed corner cell; walls have area and stay)
  auto add_triangle = [&](int a, int b, int c) {
    const btVector3 pa(v[3 * a], v[3 * a + 1], v[3 * a + 2]);
    const btVector3 pb(v[3 * b], v[3 * b + 1], v[3 * b + 2]);
    const btVector3 pc(v[3 * c], v[3 * c + 1], v[3 * c + 2]);
    if ((pb - pa).cross(pc - pa).length2() < 1e-20) return;
    idx.insert(idx.end(), {a, b, c});
  };
  // an axis-aligned flat rectangle at z = 0, counter-clockwise seen from above
  auto add_flat_quad = [&](double xa, double ya, double xb, double yb) {
    if (!(xb > xa && yb > ya)) return;
    const int a = add_vertex(xa, ya, 0), b = add_vertex(xb, ya, 0);
    const int c = add_vertex(xb, yb, 0), d = add_vertex(xa, yb, 0);
    add_triangle(a, b, c);
    add_triangle(a, c, d);
  };
  const double x_lo = f.X(0), x_hi = f.X(f.nx - 1), y_lo = f.Y(0), y_hi = f.Y(f.ny - 1);
  if (i1 < 0) {  // all flat
    add_flat_quad(x_lo, y_lo, x_hi, y_hi);
    return;
  }
  i0 = std::max(i0 - 2, 0), j0 = std::max(j0 - 2, 0);
  i1 = std::min(i1 + 2, f.nx - 1), j1 = std::min(j1 + 2, f.ny - 1);

  // vertices of the meshed box, moved as convert_heightfield_to_trimesh moves them: +1 cell
  // toward a neighbour higher by more than the threshold, −1 if the one behind is; the
  // diagonal (+1, +1) neighbour moves the vertex along an axis that has no move of its own
  const double t = slope_threshold * f.cell_m;
  auto higher = [&](int i, int j, int di, int dj) {
    const int a = i + di, b = j + dj;
    if (a < 0 || b < 0 || a >= f.nx || b >= f.ny) return 0;
    return f.at(a, b) - f.at(i, j) > t ? 1 : 0;
  };
  const int bw = i1 - i0 + 1;
  const int first = static_cast<int>(v.size() / 3);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int mx = higher(i, j, 1, 0) - higher(i, j, -1, 0);
      const int my = higher(i, j, 0, 1) - higher(i, j, 0, -1);
      const int mc = higher(i, j, 1, 1) - higher(i, j, -1, -1);
      add_vertex(f.X(i) + (mx != 0 ? mx : mc) * f.cell_m, f.Y(j) + (my != 0 ? my : mc) * f.cell_m,
                 f.at(i, j));
    }
  auto vid = [&](int i, int j) { return first + (j - j0) * bw + (i - i0); };
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      // legged_gym's split: (00, 11, 01) and (00, 10, 11), the same diagonal as HeightAt
      add_triangle(vid(i, j), vid(i + 1, j + 1), vid(i, j + 1));
      add_triangle(vid(i, j), vid(i + 1, j), vid(i + 1, j + 1));
    }
  // the flat border around the box: south and north strips full width, west and east between
  add_flat_quad(x_lo, y_lo, x_hi, f.Y(j0));
  add_flat_quad(x_lo, f.Y(j1), x_hi, y_hi);
  add_flat_quad(x_lo, f.Y(j0), f.X(i0), f.Y(j1));
  add_flat_quad(f.X(i1), f.Y(j0), x_hi, f.Y(j1));
}

}  // namespace

TerrainRepresentation RepresentationFor(TerrainKind kind) {
  switch (kind) {
    case TerrainKind::kFlat:
      return TerrainRepresentation::kPlane;
    case TerrainKind::kUneven:
    case TerrainKind::kRamp:
      return TerrainRepresentation::kHeightfield;
    case TerrainKind::kSteps:
    case TerrainKind::kStairs:
      return TerrainRepresentation::kTriangleMesh;
  }
  throw std::invalid_argument("RepresentationFor: unknown TerrainKind");
}

TerrainCollision::TerrainCollision(const HeightField& field, const TerrainSpec& spec)
    : representation_(RepresentationFor(spec.kind)), impl_(std::make_unique<Impl>()) {
  if ((spec.kind == TerrainKind::kFlat) != field.empty())
    throw std::invalid_argument("TerrainCollision: terrain kind \"" + TerrainKindName(spec.kind) +
                                "\" with a " + (field.empty() ? "empty" : "non-empty") +
                                " height field");
  if (!field.empty() && (field.nx < 2 || field.ny < 2))
    throw std::invalid_argument("TerrainCollision: height field needs at least 2 x 2 samples");
  Impl& m = *impl_;
  btTransform X_WS = btTransform::getIdentity();  // shape frame in world
  switch (representation_) {
    case TerrainRepresentation::kPlane:
      m.shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
      break;
    case TerrainRepresentation::kHeightfield: {
      // the const float* constructor behaves the same in both precisions
      m.heights_f.assign(field.heights_m.begin(), field.heights_m.end());
      const auto [lo, hi] = std::minmax_element(m.heights_f.begin(), m.heights_f.end());
      const double min_h = *lo, max_h = *hi;
      auto hf = std::make_unique<btHeightfieldTerrainShape>(field.nx, field.ny, m.heights_f.data(),
                                                            min_h, max_h, /*upAxis=*/2,
                                                            /*flipQuadEdges=*/true);
      hf->setLocalScaling(btVector3(field.cell_m, field.cell_m, 1));
      // Bullet centres the shape on its AABB: grid centre in x/y, (min + max)/2 in z
      X_WS.setOrigin(btVector3(0.5 * (field.X(0) + field.X(field.nx - 1)),
                               0.5 * (field.Y(0) + field.Y(field.ny - 1)), 0.5 * (min_h + max_h)));
      m.shape = std::move(hf);
      break;
    }
    case TerrainRepresentation::kTriangleMesh: {
      BuildMesh(field, spec.wall_slope_threshold, m.vertices, m.indices);
      m.mesh = std::make_unique<btTriangleIndexVertexArray>(
          static_cast<int>(m.indices.size() / 3), m.indices.data(), 3 * sizeof(int),
          static_cast<int>(m.vertices.size() / 3), m.vertices.data(), 3 * sizeof(btScalar));
      // vertices are in world coordinates: identity transform
      m.shape = std::make_unique<btBvhTriangleMeshShape>(m.mesh.get(),
                                                         /*useQuantizedAabbCompression=*/true);
      break;
    }
  }
  m.object = std::make_unique<btCollisionObject>();
  m.object->setCollisionShape(m.shape.get());
  m.object->setWorldTransform(X_WS);
  m.object->setCollisionFlags(m.object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  SetContact(1.0, 0.0);
}

TerrainCollision::~TerrainCollision() = default;

std::vector<btCollisionObject*> TerrainCollision::objects() const { return {impl_->object.get()}; }

void TerrainCollision::SetContact(double friction, double restitution) {
  impl_->object->setFriction(friction);
  impl_->object->setRestitution(restitution);
}

int TerrainCollision::num_triangles() const { return static_cast<int>(impl_->indices.size() / 3); }

}  // namespace solobench::sim
