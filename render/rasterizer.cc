#include "render/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "render/raster_mesh.h"
#include "render/raster_shader.h"

namespace solobench::render {

// the helpers split out of this file, internal to solobench_render
using internal::BoxMesh;
using internal::CompileShader;
using internal::CylinderMesh;
using internal::HeightRange;
using internal::kFlat;
using internal::kFragmentShader;
using internal::kGround;
using internal::kLit;
using internal::kModel0;
using internal::kNormal;
using internal::kPos;
using internal::kRgba;
using internal::kVertexShader;
using internal::Mesh;
using internal::ModelMatrix;
using internal::PackTerrain;
using internal::SphereMesh;

struct Rasterizer::Gl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> color;    // OSMesa's RGBA colour buffer, bottom-up
  std::vector<uint8_t> scratch;  // glReadPixels rows, bottom-up
  GLuint program = 0;
  GLint u_view_proj = -1, u_mode = -1, u_height_shaded = -1, u_height_range = -1, u_checker = -1,
        u_light = -1, u_eye = -1, u_sky = -1;
  // per primitive kind (box, sphere, cylinder): mesh buffers, instance buffer, array
  GLuint vao[3] = {0, 0, 0}, vbo[3] = {0, 0, 0}, ebo[3] = {0, 0, 0}, instances[3] = {0, 0, 0};
  GLsizei index_count[3] = {0, 0, 0};
  GLuint plane_vao = 0, plane_vbo = 0;
  GLuint terrain_vao = 0, terrain_vbo = 0, terrain_ebo = 0;
  GLsizei terrain_indices = 0;
  TerrainMesh uploaded;  // what terrain_vbo holds, to skip unchanged uploads
  Eigen::Vector2f height_range{-0.05f, 0.05f};
  GLuint line_vao = 0, line_vbo = 0;
  float max_line_width = 1.0f;

  void MakeCurrent(int width, int height) {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, color.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("Rasterizer: OSMesaMakeCurrent failed for " + std::to_string(width) +
                               "x" + std::to_string(height));
  }

  // --- set-up, in the order the constructor takes the steps ---
  // Makes the context and its buffers current; returns the description of what it got.
  std::string CreateContext(int width, int height);
  void LinkProgram();
  void SetUpUnitMeshes();
  void SetUpBuffers();  // plane, terrain and lines

  // --- one frame, in the order Draw takes the steps ---
  void BeginFrame(const RasterOptions& options, const Camera& camera);
  bool Holds(const TerrainMesh& t) const;  // whether t is what terrain_vbo holds
  void UploadTerrain(const TerrainMesh& t);
  void DrawTerrain(TerrainShading shading);
  void DrawPlane(double checker_m, const Eigen::Vector3d& eye_W, bool has_terrain);
  void DrawPrimitives(const std::vector<ScenePrimitive>& primitives);
  void DrawLines(const std::vector<Polyline>& lines);
  Image ReadBack(int width, int height);
};

namespace {

// core profile first; compatibility 3.3 when this OSMesa refuses core
OSMesaContext MakeContext(int profile) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         profile,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

// model and colour as constant attributes, for the draws that are not instanced
void SetConstantModel(const Eigen::Matrix4f& m, const Eigen::Vector4f& rgba) {
  for (GLuint a = 0; a < 4; ++a) glVertexAttrib4f(kModel0 + a, m(0, a), m(1, a), m(2, a), m(3, a));
  glVertexAttrib4f(kRgba, rgba.x(), rgba.y(), rgba.z(), rgba.w());
}

}  // namespace

std::string Rasterizer::Gl::CreateContext(int width, int height) {
  std::string asked = "OpenGL 3.3 core";
  context = MakeContext(OSMESA_CORE_PROFILE);
  if (!context) {
    asked = "OpenGL 3.3 compatibility";
    context = MakeContext(OSMESA_COMPAT_PROFILE);
  }
  if (!context)
    throw std::runtime_error(
        "Rasterizer: OSMesaCreateContextAttribs returned no context for OpenGL 3.3 core profile "
        "nor for 3.3 compatibility (RGBA, 24-bit depth); this libOSMesa cannot render GL 3.3 "
        "(MESA_DEBUG=1 prints Mesa's reason)");
  color.assign(static_cast<size_t>(width) * height * 4, 0);
  scratch.assign(static_cast<size_t>(width) * height * 3, 0);
  try {
    MakeCurrent(width, height);
  } catch (...) {
    OSMesaDestroyContext(context);
    throw;
  }
  const GLubyte* version = glGetString(GL_VERSION);
  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (!version) {
    OSMesaDestroyContext(context);
    throw std::runtime_error(
        "Rasterizer: " + asked +
        " context made, but glGetString(GL_VERSION) is NULL: the program links libGL or "
        "libOpenGL besides libOSMesa, so GL calls do not reach OSMesa");
  }
  return asked + ": " + reinterpret_cast<const char*>(version) + " / " +
         (renderer ? reinterpret_cast<const char*>(renderer) : "?");
}

void Rasterizer::Gl::LinkProgram() {
  const GLuint vs = CompileShader(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = CompileShader(GL_FRAGMENT_SHADER, kFragmentShader);
  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048] = {0};
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("Rasterizer: shaders do not link: ") + log);
  }
  u_view_proj = glGetUniformLocation(program, "u_view_proj");
  u_mode = glGetUniformLocation(program, "u_mode");
  u_height_shaded = glGetUniformLocation(program, "u_height_shaded");
  u_height_range = glGetUniformLocation(program, "u_height_range");
  u_checker = glGetUniformLocation(program, "u_checker");
  u_light = glGetUniformLocation(program, "u_light");
  u_eye = glGetUniformLocation(program, "u_eye");
  u_sky = glGetUniformLocation(program, "u_sky");
}

void Rasterizer::Gl::SetUpUnitMeshes() {
  // instanced: attributes 0–1 per vertex, 2–6 per instance
  const Mesh meshes[3] = {BoxMesh(), SphereMesh(24, 14), CylinderMesh(24)};
  glGenVertexArrays(3, vao);
  glGenBuffers(3, vbo);
  glGenBuffers(3, ebo);
  glGenBuffers(3, instances);
  for (int k = 0; k < 3; ++k) {
    glBindVertexArray(vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[k]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes[k].vertices.size() * 4),
                 meshes[k].vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPos);
    glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(kNormal);
    glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo[k]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes[k].indices.size() * 4),
                 meshes[k].indices.data(), GL_STATIC_DRAW);
    index_count[k] = static_cast<GLsizei>(meshes[k].indices.size());
    glBindBuffer(GL_ARRAY_BUFFER, instances[k]);
    for (GLuint a = 0; a < 5; ++a) {
      glEnableVertexAttribArray(kModel0 + a);
      glVertexAttribPointer(kModel0 + a, 4, GL_FLOAT, GL_FALSE, 80,
                            reinterpret_cast<void*>(static_cast<uintptr_t>(16 * a)));
      glVertexAttribDivisor(kModel0 + a, 1);
    }
  }
}

void Rasterizer::Gl::SetUpBuffers() {
  // the ground plane: a unit quad, scaled and moved by the constant model attributes
  const float quad[] = {-1, -1, 0, 0, 0, 1, 1, -1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, -1, 1, 0, 0, 0, 1};
  glGenVertexArrays(1, &plane_vao);
  glGenBuffers(1, &plane_vbo);
  glBindVertexArray(plane_vao);
  glBindBuffer(GL_ARRAY_BUFFER, plane_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(kPos);
  glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(kNormal);
  glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));

  // terrain: positions and normals in two ranges of one buffer
  glGenVertexArrays(1, &terrain_vao);
  glGenBuffers(1, &terrain_vbo);
  glGenBuffers(1, &terrain_ebo);

  // lines: positions only
  glGenVertexArrays(1, &line_vao);
  glGenBuffers(1, &line_vbo);
  glBindVertexArray(line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glEnableVertexAttribArray(kPos);
  glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 12, reinterpret_cast<void*>(0));
  GLfloat widths[2] = {1, 1};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, widths);
  max_line_width = widths[1];
}

Rasterizer::Rasterizer(const RasterOptions& options) : options_(options), gl_(new Gl) {
  if (options.width <= 0 || options.height <= 0 || options.width > 8192 || options.height > 8192)
    throw std::invalid_argument("Rasterizer: size must be in 1..8192, got " +
                                std::to_string(options.width) + "x" +
                                std::to_string(options.height));
  // llvmpipe reads this when the first context is made
  setenv("LP_NUM_THREADS", std::to_string(options.llvmpipe_threads).c_str(), 0);
  description_ = gl_->CreateContext(options.width, options.height);
  gl_->LinkProgram();
  gl_->SetUpUnitMeshes();
  gl_->SetUpBuffers();
  glBindVertexArray(0);

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("Rasterizer: GL error " + std::to_string(err) + " while setting up");
}

Rasterizer::~Rasterizer() {
  if (!gl_ || !gl_->context) return;
  // GL objects go with the context
  OSMesaDestroyContext(gl_->context);
}

void Rasterizer::Gl::BeginFrame(const RasterOptions& options, const Camera& camera) {
  MakeCurrent(options.width, options.height);
  glViewport(0, 0, options.width, options.height);
  const Eigen::Vector3f sky = options.sky_rgb.cast<float>();
  glClearColor(sky.x(), sky.y(), sky.z(), 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glUseProgram(program);
  const Eigen::Matrix4f view_proj = (camera.projection * camera.view).cast<float>();
  glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, view_proj.data());
  const Eigen::Vector3f light = options.light_dir_W.normalized().cast<float>();
  glUniform3f(u_light, light.x(), light.y(), light.z());
  const Eigen::Vector3f eye = camera.eye_W.cast<float>();
  glUniform3f(u_eye, eye.x(), eye.y(), eye.z());
  glUniform3f(u_sky, sky.x(), sky.y(), sky.z());
  glUniform1f(u_checker, static_cast<float>(options.checker_m));
}

bool Rasterizer::Gl::Holds(const TerrainMesh& t) const {
  return t.vertices.size() == uploaded.vertices.size() &&
         t.indices.size() == uploaded.indices.size() &&
         std::equal(t.indices.begin(), t.indices.end(), uploaded.indices.begin()) &&
         std::equal(t.vertices.begin(), t.vertices.end(), uploaded.vertices.begin()) &&
         std::equal(t.normals.begin(), t.normals.end(), uploaded.normals.begin());
}

void Rasterizer::Gl::UploadTerrain(const TerrainMesh& t) {
  if (t.normals.size() != t.vertices.size())
    throw std::invalid_argument("Rasterizer: terrain has " + std::to_string(t.vertices.size()) +
                                " vertices and " + std::to_string(t.normals.size()) + " normals");
  uploaded = t;
  glBindVertexArray(terrain_vao);
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(t.vertices.size() * sizeof(float) * 3);
  glBindBuffer(GL_ARRAY_BUFFER, terrain_vbo);
  glBufferData(GL_ARRAY_BUFFER, 2 * bytes, nullptr, GL_STATIC_DRAW);
  const std::vector<float> packed = PackTerrain(t);
  glBufferSubData(GL_ARRAY_BUFFER, 0, 2 * bytes, packed.data());
  glEnableVertexAttribArray(kPos);
  glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 12, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(kNormal);
  glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 12,
                        reinterpret_cast<void*>(static_cast<uintptr_t>(bytes)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, terrain_ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(t.indices.size() * 4),
               t.indices.data(), GL_STATIC_DRAW);
  terrain_indices = static_cast<GLsizei>(t.indices.size());
  height_range = HeightRange(t);
}

void Rasterizer::Gl::DrawTerrain(TerrainShading shading) {
  glUniform1i(u_mode, kGround);
  glUniform1i(u_height_shaded, shading == TerrainShading::kHeight ? 1 : 0);
  glUniform2f(u_height_range, height_range.x(), height_range.y());
  glBindVertexArray(terrain_vao);
  SetConstantModel(Eigen::Matrix4f::Identity(), Eigen::Vector4f(0.6f, 0.6f, 0.6f, 1));
  glDrawElements(GL_TRIANGLES, terrain_indices, GL_UNSIGNED_INT, nullptr);
}

void Rasterizer::Gl::DrawPlane(double checker_m, const Eigen::Vector3d& eye_W, bool has_terrain) {
  glUniform1i(u_mode, kGround);
  glUniform1i(u_height_shaded, 0);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  const float half = static_cast<float>(checker_m * std::ceil(60.0 / checker_m));
  m(0, 0) = m(1, 1) = half;
  // snap the centre to the checker so the squares do not slide with the eye
  const double c = 2 * checker_m;
  m(0, 3) = static_cast<float>(std::round(eye_W.x() / c) * c);
  m(1, 3) = static_cast<float>(std::round(eye_W.y() / c) * c);
  if (has_terrain) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 8.0f);
    m(2, 3) = -0.002f;
  }
  glBindVertexArray(plane_vao);
  SetConstantModel(m, Eigen::Vector4f(0.6f, 0.6f, 0.6f, 1));
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Rasterizer::Gl::DrawPrimitives(const std::vector<ScenePrimitive>& primitives) {
  glUniform1i(u_mode, kLit);
  std::vector<float> instance_data[3];
  for (const ScenePrimitive& p : primitives) {
    const int k = static_cast<int>(p.kind);
    const Eigen::Matrix4f m = ModelMatrix(p);
    instance_data[k].insert(instance_data[k].end(), m.data(), m.data() + 16);
    for (int c = 0; c < 4; ++c) instance_data[k].push_back(static_cast<float>(p.rgba[c]));
  }
  for (int k = 0; k < 3; ++k) {
    if (instance_data[k].empty()) continue;
    glBindVertexArray(vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, instances[k]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instance_data[k].size() * 4),
                 instance_data[k].data(), GL_STREAM_DRAW);
    glDrawElementsInstanced(GL_TRIANGLES, index_count[k], GL_UNSIGNED_INT, nullptr,
                            static_cast<GLsizei>(instance_data[k].size() / 20));
  }
}

void Rasterizer::Gl::DrawLines(const std::vector<Polyline>& lines) {
  // unlit, in one buffer
  glUniform1i(u_mode, kFlat);
  glBindVertexArray(line_vao);
  std::vector<float> points;
  std::vector<std::pair<GLint, GLsizei>> ranges;
  for (const Polyline& l : lines) {
    ranges.emplace_back(static_cast<GLint>(points.size() / 3),
                        static_cast<GLsizei>(l.points_W.size()));
    for (const Eigen::Vector3d& p : l.points_W)
      points.insert(points.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())});
  }
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * 4), points.data(),
               GL_STREAM_DRAW);
  glVertexAttrib3f(kNormal, 0, 0, 1);
  for (size_t i = 0; i < lines.size(); ++i) {
    if (ranges[i].second < 2) continue;
    SetConstantModel(Eigen::Matrix4f::Identity(), lines[i].rgba.cast<float>());
    glLineWidth(std::clamp(static_cast<float>(lines[i].width_px), 1.0f, max_line_width));
    glDrawArrays(lines[i].loop ? GL_LINE_LOOP : GL_LINE_STRIP, ranges[i].first, ranges[i].second);
  }
}

Image Rasterizer::Gl::ReadBack(int width, int height) {
  // flip: GL rows go bottom-up, Image rows top-down
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, scratch.data());
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("Rasterizer: GL error " + std::to_string(err) + " while drawing");
  Image image(width, height);
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(image.pixel(0, y), &scratch[static_cast<size_t>(height - 1 - y) * row], row);
  return image;
}

Image Rasterizer::Draw(const Scene& scene, const Camera& camera,
                       const std::vector<Polyline>& lines) {
  Gl& g = *gl_;
  g.BeginFrame(options_, camera);
  // terrain, uploaded when it differs from the last one drawn; then the plane z = 0 around the
  // eye, behind the terrain where both are drawn
  const bool has_terrain = scene.terrain && !scene.terrain->indices.empty();
  if (has_terrain) {
    if (!g.Holds(*scene.terrain)) g.UploadTerrain(*scene.terrain);
    g.DrawTerrain(options_.terrain_shading);
  }
  g.DrawPlane(options_.checker_m, camera.eye_W, has_terrain);
  g.DrawPrimitives(scene.primitives);  // instanced per kind
  if (!lines.empty()) g.DrawLines(lines);
  glBindVertexArray(0);
  return g.ReadBack(options_.width, options_.height);
}

}  // namespace solobench::render
