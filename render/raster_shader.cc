#include "render/raster_shader.h"

#include <stdexcept>
#include <string>

namespace solobench::render::internal {

const char* const kVertexShader = R"(#version 330 core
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

const char* const kFragmentShader = R"(#version 330 core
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

}  // namespace solobench::render::internal
