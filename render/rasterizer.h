// Rasterizer: draws a Scene off screen with OSMesa (Mesa's llvmpipe on the CPU), no display and
// no GPU needed. One OpenGL 3.3 core context per Rasterizer, its shaders compiled and its unit
// meshes (box, sphere, cylinder) built once; each frame draws every primitive instanced by its
// model matrix, the terrain mesh (uploaded again only when it changes) or, without terrain, a
// large checker plane, then overlay lines, and reads the picture back top-down.
//
// Shading: Lambert with one directional light plus a sky/ground hemisphere ambient; colours are
// taken as display values (no gamma), so a lit face shows k · rgba with k in about [0.35, 1.1].
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image_io.h"
#include "render/scene.h"

namespace solobench::render {

enum class TerrainShading { kHeight, kChecker };

struct RasterOptions {
  int width = 640;
  int height = 480;
  TerrainShading terrain_shading = TerrainShading::kHeight;
  double checker_m = 0.5;  // side of a checker square (ground plane, checker terrain)
  Eigen::Vector3d light_dir_W = Eigen::Vector3d(0.4, 0.3, 1.0).normalized();  // towards light
  Eigen::Vector3d sky_rgb{0.62, 0.72, 0.82};                                  // background
  // LP_NUM_THREADS for llvmpipe when the environment does not set it: 0 (render on the calling
  // thread) was the fastest on a 2-core machine and spawns no threads.
  int llvmpipe_threads = 0;
};

// A polyline drawn unlit over the scene (depth tested): a base path, a fitted circle.
struct Polyline {
  std::vector<Eigen::Vector3d> points_W;
  Eigen::Vector4d rgba{1.0, 0.85, 0.1, 1.0};
  bool loop = false;      // close it (line loop)
  double width_px = 2.0;  // clamped to what the context supports
};

class Rasterizer {
 public:
  // Makes the context: OpenGL 3.3 core first, 3.3 compatibility when core is refused. Throws
  // std::runtime_error naming the version asked and what OSMesa answered.
  explicit Rasterizer(const RasterOptions& options = {});
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  // Draws one frame and returns it, rows top-down.
  Image Draw(const Scene& scene, const Camera& camera, const std::vector<Polyline>& lines = {});

  const RasterOptions& options() const { return options_; }
  double aspect() const { return static_cast<double>(options_.width) / options_.height; }
  // "OpenGL 3.3 core: 4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& context_description() const { return description_; }

 private:
  struct Gl;  // GL objects; keeps GL headers out of this header
  RasterOptions options_;
  std::string description_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace solobench::render
