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
};

Rasterizer::Rasterizer(const RasterOptions& options) : options_(options), gl_(new Gl) {
  if (options.width <= 0 || options.height <= 0 || options.width > 8192 || options.height > 8192)
    throw std::invalid_argument("Rasterizer: size must be in 1..8192, got " +
                                std::to_string(options.width) + "x" +
                                std::to_string(options.height));
  // llvmpipe reads this when the first context is made
  setenv("LP_NUM_THREADS", std::to_string(options.llvmpipe_threads).c_str(), 0);

  // core profile first; compatibility 3.3 when this OSMesa refuses core
  auto make = [](int profile) {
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
  };
  std::string asked = "OpenGL 3.3 core";
  gl_->context = make(OSMESA_CORE_PROFILE);
  if (!gl_->context) {
    asked = "OpenGL 3.3 compatibility";
    gl_->context = make(OSMESA_COMPAT_PROFILE);
  }
  if (!gl_->context)
    throw std::runtime_error(
        "Rasterizer: OSMesaCreateContextAttribs returned no context for OpenGL 3.3 core profile "
        "nor for 3.3 compatibility (RGBA, 24-bit depth); this libOSMesa cannot render GL 3.3 "
        "(MESA_DEBUG=1 prints Mesa's reason)");
  gl_->color.assign(static_cast<size_t>(options.width) * options.height * 4, 0);
  gl_->scratch.assign(static_cast<size_t>(options.width) * options.height * 3, 0);
  try {
    gl_->MakeCurrent(options.width, options.height);
  } catch (...) {
    OSMesaDestroyContext(gl_->context);
    throw;
  }
  const GLubyte* version = glGetString(GL_VERSION);
  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (!version) {
    OSMesaDestroyContext(gl_->context);
    throw std::runtime_error(
        "Rasterizer: " + asked +
        " context made, but glGetString(GL_VERSION) is NULL: the program links libGL or "
        "libOpenGL besides libOSMesa, so GL calls do not reach OSMesa");
  }
  description_ = asked + ": " + reinterpret_cast<const char*>(version) + " / " +
                 (renderer ? reinterpret_cast<const char*>(renderer) : "?");

  // shaders
  const GLuint vs = CompileShader(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = CompileShader(GL_FRAGMENT_SHADER, kFragmentShader);
  Gl& g = *gl_;
  g.program = glCreateProgram();
  glAttachShader(g.program, vs);
  glAttachShader(g.program, fs);
  glLinkProgram(g.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(g.program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048] = {0};
    glGetProgramInfoLog(g.program, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("Rasterizer: shaders do not link: ") + log);
  }
  g.u_view_proj = glGetUniformLocation(g.program, "u_view_proj");
  g.u_mode = glGetUniformLocation(g.program, "u_mode");
  g.u_height_shaded = glGetUniformLocation(g.program, "u_height_shaded");
  g.u_height_range = glGetUniformLocation(g.program, "u_height_range");
  g.u_checker = glGetUniformLocation(g.program, "u_checker");
  g.u_light = glGetUniformLocation(g.program, "u_light");
  g.u_eye = glGetUniformLocation(g.program, "u_eye");
  g.u_sky = glGetUniformLocation(g.program, "u_sky");

  // unit meshes, instanced: attributes 0–1 per vertex, 2–6 per instance
  const Mesh meshes[3] = {BoxMesh(), SphereMesh(24, 14), CylinderMesh(24)};
  glGenVertexArrays(3, g.vao);
  glGenBuffers(3, g.vbo);
  glGenBuffers(3, g.ebo);
  glGenBuffers(3, g.instances);
  for (int k = 0; k < 3; ++k) {
    glBindVertexArray(g.vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo[k]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes[k].vertices.size() * 4),
                 meshes[k].vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPos);
    glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(kNormal);
    glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo[k]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(meshes[k].indices.size() * 4),
                 meshes[k].indices.data(), GL_STATIC_DRAW);
    g.index_count[k] = static_cast<GLsizei>(meshes[k].indices.size());
    glBindBuffer(GL_ARRAY_BUFFER, g.instances[k]);
    for (GLuint a = 0; a < 5; ++a) {
      glEnableVertexAttribArray(kModel0 + a);
      glVertexAttribPointer(kModel0 + a, 4, GL_FLOAT, GL_FALSE, 80,
                            reinterpret_cast<void*>(static_cast<uintptr_t>(16 * a)));
      glVertexAttribDivisor(kModel0 + a, 1);
    }
  }

  // the ground plane: a unit quad, scaled and moved by the constant model attributes
  const float quad[] = {-1, -1, 0, 0, 0, 1, 1, -1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, -1, 1, 0, 0, 0, 1};
  glGenVertexArrays(1, &g.plane_vao);
  glGenBuffers(1, &g.plane_vbo);
  glBindVertexArray(g.plane_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.plane_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(kPos);
  glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(kNormal);
  glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));

  // terrain: positions and normals in two ranges of one buffer
  glGenVertexArrays(1, &g.terrain_vao);
  glGenBuffers(1, &g.terrain_vbo);
  glGenBuffers(1, &g.terrain_ebo);

  // lines: positions only
  glGenVertexArrays(1, &g.line_vao);
  glGenBuffers(1, &g.line_vbo);
  glBindVertexArray(g.line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.line_vbo);
  glEnableVertexAttribArray(kPos);
  glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 12, reinterpret_cast<void*>(0));
  GLfloat widths[2] = {1, 1};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, widths);
  g.max_line_width = widths[1];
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

Image Rasterizer::Draw(const Scene& scene, const Camera& camera,
                       const std::vector<Polyline>& lines) {
  Gl& g = *gl_;
  const int w = options_.width, h = options_.height;
  g.MakeCurrent(w, h);
  glViewport(0, 0, w, h);
  const Eigen::Vector3f sky = options_.sky_rgb.cast<float>();
  glClearColor(sky.x(), sky.y(), sky.z(), 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glUseProgram(g.program);
  const Eigen::Matrix4f view_proj = (camera.projection * camera.view).cast<float>();
  glUniformMatrix4fv(g.u_view_proj, 1, GL_FALSE, view_proj.data());
  const Eigen::Vector3f light = options_.light_dir_W.normalized().cast<float>();
  glUniform3f(g.u_light, light.x(), light.y(), light.z());
  const Eigen::Vector3f eye = camera.eye_W.cast<float>();
  glUniform3f(g.u_eye, eye.x(), eye.y(), eye.z());
  glUniform3f(g.u_sky, sky.x(), sky.y(), sky.z());
  glUniform1f(g.u_checker, static_cast<float>(options_.checker_m));

  // model and colour as constant attributes, for the draws that are not instanced
  auto constant_model = [](const Eigen::Matrix4f& m, const Eigen::Vector4f& rgba) {
    for (GLuint a = 0; a < 4; ++a)
      glVertexAttrib4f(kModel0 + a, m(0, a), m(1, a), m(2, a), m(3, a));
    glVertexAttrib4f(kRgba, rgba.x(), rgba.y(), rgba.z(), rgba.w());
  };

  // terrain, uploaded when it differs from the last one drawn
  const bool has_terrain = scene.terrain && !scene.terrain->indices.empty();
  if (has_terrain) {
    const TerrainMesh& t = *scene.terrain;
    const bool same =
        t.vertices.size() == g.uploaded.vertices.size() &&
        t.indices.size() == g.uploaded.indices.size() &&
        std::equal(t.indices.begin(), t.indices.end(), g.uploaded.indices.begin()) &&
        std::equal(t.vertices.begin(), t.vertices.end(), g.uploaded.vertices.begin()) &&
        std::equal(t.normals.begin(), t.normals.end(), g.uploaded.normals.begin());
    if (!same) {
      if (t.normals.size() != t.vertices.size())
        throw std::invalid_argument("Rasterizer: terrain has " + std::to_string(t.vertices.size()) +
                                    " vertices and " + std::to_string(t.normals.size()) +
                                    " normals");
      g.uploaded = t;
      glBindVertexArray(g.terrain_vao);
      const GLsizeiptr bytes = static_cast<GLsizeiptr>(t.vertices.size() * sizeof(float) * 3);
      glBindBuffer(GL_ARRAY_BUFFER, g.terrain_vbo);
      glBufferData(GL_ARRAY_BUFFER, 2 * bytes, nullptr, GL_STATIC_DRAW);
      std::vector<float> packed(t.vertices.size() * 6);
      for (size_t i = 0; i < t.vertices.size(); ++i) {
        std::memcpy(&packed[3 * i], t.vertices[i].data(), 12);
        std::memcpy(&packed[3 * (t.vertices.size() + i)], t.normals[i].data(), 12);
      }
      glBufferSubData(GL_ARRAY_BUFFER, 0, 2 * bytes, packed.data());
      glEnableVertexAttribArray(kPos);
      glVertexAttribPointer(kPos, 3, GL_FLOAT, GL_FALSE, 12, reinterpret_cast<void*>(0));
      glEnableVertexAttribArray(kNormal);
      glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 12,
                            reinterpret_cast<void*>(static_cast<uintptr_t>(bytes)));
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.terrain_ebo);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(t.indices.size() * 4),
                   t.indices.data(), GL_STATIC_DRAW);
      g.terrain_indices = static_cast<GLsizei>(t.indices.size());
      float lo = t.vertices.front().z(), hi = lo;
      for (const auto& v : t.vertices) {
        lo = std::min(lo, v.z());
        hi = std::max(hi, v.z());
      }
      if (hi - lo < 0.01f) {
        lo -= 0.005f;
        hi += 0.005f;
      }
      g.height_range = Eigen::Vector2f(lo, hi);
    }
    glUniform1i(g.u_mode, kGround);
    glUniform1i(g.u_height_shaded, options_.terrain_shading == TerrainShading::kHeight ? 1 : 0);
    glUniform2f(g.u_height_range, g.height_range.x(), g.height_range.y());
    glBindVertexArray(g.terrain_vao);
    constant_model(Eigen::Matrix4f::Identity(), Eigen::Vector4f(0.6f, 0.6f, 0.6f, 1));
    glDrawElements(GL_TRIANGLES, g.terrain_indices, GL_UNSIGNED_INT, nullptr);
  }

  // the plane z = 0 around the eye, behind the terrain where both are drawn
  {
    glUniform1i(g.u_mode, kGround);
    glUniform1i(g.u_height_shaded, 0);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    const float half =
        static_cast<float>(options_.checker_m * std::ceil(60.0 / options_.checker_m));
    m(0, 0) = m(1, 1) = half;
    // snap the centre to the checker so the squares do not slide with the eye
    const double c = 2 * options_.checker_m;
    m(0, 3) = static_cast<float>(std::round(camera.eye_W.x() / c) * c);
    m(1, 3) = static_cast<float>(std::round(camera.eye_W.y() / c) * c);
    if (has_terrain) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(2.0f, 8.0f);
      m(2, 3) = -0.002f;
    }
    glBindVertexArray(g.plane_vao);
    constant_model(m, Eigen::Vector4f(0.6f, 0.6f, 0.6f, 1));
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // primitives, instanced per kind
  glUniform1i(g.u_mode, kLit);
  std::vector<float> instance_data[3];
  for (const ScenePrimitive& p : scene.primitives) {
    const int k = static_cast<int>(p.kind);
    const Eigen::Matrix4f m = ModelMatrix(p);
    instance_data[k].insert(instance_data[k].end(), m.data(), m.data() + 16);
    for (int c = 0; c < 4; ++c) instance_data[k].push_back(static_cast<float>(p.rgba[c]));
  }
  for (int k = 0; k < 3; ++k) {
    if (instance_data[k].empty()) continue;
    glBindVertexArray(g.vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, g.instances[k]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instance_data[k].size() * 4),
                 instance_data[k].data(), GL_STREAM_DRAW);
    glDrawElementsInstanced(GL_TRIANGLES, g.index_count[k], GL_UNSIGNED_INT, nullptr,
                            static_cast<GLsizei>(instance_data[k].size() / 20));
  }

  // lines, unlit, in one buffer
  if (!lines.empty()) {
    glUniform1i(g.u_mode, kFlat);
    glBindVertexArray(g.line_vao);
    std::vector<float> points;
    std::vector<std::pair<GLint, GLsizei>> ranges;
    for (const Polyline& l : lines) {
      ranges.emplace_back(static_cast<GLint>(points.size() / 3),
                          static_cast<GLsizei>(l.points_W.size()));
      for (const Eigen::Vector3d& p : l.points_W)
        points.insert(points.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                     static_cast<float>(p.z())});
    }
    glBindBuffer(GL_ARRAY_BUFFER, g.line_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * 4), points.data(),
                 GL_STREAM_DRAW);
    glVertexAttrib3f(kNormal, 0, 0, 1);
    for (size_t i = 0; i < lines.size(); ++i) {
      if (ranges[i].second < 2) continue;
      constant_model(Eigen::Matrix4f::Identity(), lines[i].rgba.cast<float>());
      glLineWidth(std::clamp(static_cast<float>(lines[i].width_px), 1.0f, g.max_line_width));
      glDrawArrays(lines[i].loop ? GL_LINE_LOOP : GL_LINE_STRIP, ranges[i].first, ranges[i].second);
    }
  }
  glBindVertexArray(0);

  // read back and flip: GL rows go bottom-up, Image rows top-down
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, g.scratch.data());
  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    throw std::runtime_error("Rasterizer: GL error " + std::to_string(err) + " while drawing");
  Image image(w, h);
  const size_t row = static_cast<size_t>(w) * 3;
  for (int y = 0; y < h; ++y)
    std::memcpy(image.pixel(0, y), &g.scratch[static_cast<size_t>(h - 1 - y) * row], row);
  return image;
}

}  // namespace solobench::render
