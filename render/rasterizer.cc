#include "render/rasterizer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h brings GL/gl.h, which brings GL/glext.h with the 3.3 entry points libOSMesa exports

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace solobench::render {
namespace {

// location of each vertex attribute; 2–5 the instance's model matrix columns, 6 its colour
enum Attrib : GLuint { kPos = 0, kNormal = 1, kModel0 = 2, kRgba = 6 };

// modes of the one shader program
enum Mode : GLint { kLit = 0, kGround = 1, kFlat = 2 };

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_m0;
layout(location = 3) in vec4 a_m1;
layout(location = 4) in vec4 a_m2;
layout(location = 5) in vec4 a_m3;
layout(location = 6) in vec4 a_rgba;
uniform mat4 u_view_proj;
out vec3 v_pos;
out vec3 v_normal;
out vec4 v_rgba;
void main() {
  mat4 m = mat4(a_m0, a_m1, a_m2, a_m3);
  vec4 p = m * vec4(a_pos, 1.0);
  // m = R·S: the normal transform R·S⁻¹ is m·S⁻², S² the squared column lengths
  mat3 l = mat3(m);
  vec3 inv_s2 = 1.0 / max(vec3(dot(l[0], l[0]), dot(l[1], l[1]), dot(l[2], l[2])), vec3(1e-12));
  v_normal = l * (a_normal * inv_s2);
  v_pos = p.xyz;
  v_rgba = a_rgba;
  gl_Position = u_view_proj * p;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_pos;
in vec3 v_normal;
in vec4 v_rgba;
uniform int u_mode;          // 0 lit primitive, 1 ground (plane or terrain), 2 flat colour
uniform int u_height_shaded; // ground: colour by height instead of checker
uniform vec2 u_height_range; // ground: z of the lowest and highest terrain sample
uniform float u_checker;
uniform vec3 u_light;
uniform vec3 u_eye;
uniform vec3 u_sky;
out vec4 o_color;
void main() {
  if (u_mode == 2) {
    o_color = vec4(v_rgba.rgb, 1.0);
    return;
  }
  vec3 albedo = v_rgba.rgb;
  if (u_mode == 1) {
    float c = mod(floor(v_pos.x / u_checker) + floor(v_pos.y / u_checker), 2.0);
    if (u_height_shaded == 1) {
      float h = clamp((v_pos.z - u_height_range.x) / (u_height_range.y - u_height_range.x), 0.0, 1.0);
      albedo = mix(vec3(0.28, 0.42, 0.30), vec3(0.80, 0.70, 0.52), h) * (0.92 + 0.08 * c);
    } else {
      albedo = mix(vec3(0.50, 0.52, 0.55), vec3(0.72, 0.73, 0.75), c);
    }
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, u_light), 0.0);
  float hemi = 0.5 + 0.5 * n.z;
  vec3 color = albedo * (0.25 + 0.15 * hemi + 0.7 * diffuse);
  // distance haze hides the checker's aliasing near the horizon
  float haze = smoothstep(12.0, 45.0, distance(v_pos, u_eye));
  o_color = vec4(mix(color, u_sky, haze), 1.0);
}
)";

struct Mesh {
  std::vector<float> vertices;  // (x, y, z, nx, ny, nz) per vertex
  std::vector<uint32_t> indices;
  void Add(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  uint32_t count() const { return static_cast<uint32_t>(vertices.size() / 6); }
};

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

GLuint CompileShader(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(std::string("Rasterizer: ") +
                             (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader does not compile: " + log);
  }
  return s;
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

}  // namespace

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
