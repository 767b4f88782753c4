// The renderer's GLSL ES 1.00 programs (renderer_internal.h): their sources and building.
#include <cstdio>

#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace render_detail {
namespace {

const char* const kLitVertex = R"(
attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
varying vec3 v_normal;
varying vec3 v_world;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(u_model[0].xyz, u_model[1].xyz, u_model[2].xyz) * a_normal;
  gl_Position = u_view_proj * w;
}
)";

// Blinn-Phong with a Fresnel-like edge term: glass seen at a grazing angle is brighter and
// more opaque, which outlines the containers. Back faces are lit as seen (normal flipped).
const char* const kLitFragment = R"(
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
varying vec3 v_normal;
varying vec3 v_world;
uniform vec4 u_color;
uniform vec3 u_eye;
uniform vec3 u_light;
uniform vec3 u_material;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_world);
  float diffuse = max(dot(n, u_light), 0.0);
  vec3 h = normalize(u_light + v);
  float spec = u_material.x * pow(max(dot(n, h), 0.0), u_material.y);
  float edge = 1.0 - abs(dot(n, v));
  float fresnel = u_material.z * edge * edge * edge;
  vec3 rgb = u_color.rgb * (0.42 + 0.58 * diffuse) + vec3(spec + fresnel);
  gl_FragColor = vec4(rgb, clamp(u_color.a + spec + fresnel, 0.0, 1.0));
}
)";

// The liquid's displaced surface: the liquid's lighting (diffuse, the key light's highlight,
// the edge term) and a sky mirrored in it: a broad light placed where a level surface
// reflects the eye's ray through its middle back to the eye (u_sky: its direction, w its
// strength). A level surface shows it as a soft sheen; a tilt moves it and ripples break it
// into bands, which shows slopes that the diffuse term barely shows. The two highlights'
// powers (64 and 128) are taken by repeated squaring: pow() is most of this shader's cost on
// a software rasteriser.
const char* const kSurfaceFragment = R"(
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
varying vec3 v_normal;
varying vec3 v_world;
uniform vec4 u_color;
uniform vec3 u_eye;
uniform vec3 u_light;
uniform vec3 u_material;
uniform vec4 u_sky;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_world);
  float diffuse = max(dot(n, u_light), 0.0);
  float s = max(dot(n, normalize(u_light + v)), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s; s *= s;
  float m = max(dot(reflect(-v, n), u_sky.xyz), 0.0);
  m *= m; m *= m; m *= m; m *= m; m *= m; m *= m; m *= m;
  float edge = 1.0 - abs(dot(n, v));
  float glow = u_material.x * s + u_sky.w * m + u_material.z * edge * edge * edge;
  vec3 rgb = u_color.rgb * (0.42 + 0.58 * diffuse) + vec3(glow);
  gl_FragColor = vec4(rgb, clamp(u_color.a + glow, 0.0, 1.0));
}
)";

// Lit per vertex (Gouraud) for the large, plain surfaces (table, taps, glass): on a
// software rasteriser the fragment shader's cost is most of a frame. u_flip = -1 lights back
// faces as seen (the back-face pass of the glass).
const char* const kVertexLitVertex = R"(
attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform vec4 u_color;
uniform vec3 u_eye;
uniform vec3 u_light;
uniform vec3 u_material;
uniform float u_flip;
varying vec4 v_color;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  vec3 n = normalize(mat3(u_model[0].xyz, u_model[1].xyz, u_model[2].xyz) * a_normal) * u_flip;
  vec3 v = normalize(u_eye - w.xyz);
  float diffuse = max(dot(n, u_light), 0.0);
  vec3 h = normalize(u_light + v);
  float spec = u_material.x * pow(max(dot(n, h), 0.0), u_material.y);
  float edge = 1.0 - abs(dot(n, v));
  float fresnel = u_material.z * edge * edge * edge;
  v_color = vec4(u_color.rgb * (0.42 + 0.58 * diffuse) + vec3(spec + fresnel),
                 clamp(u_color.a + spec + fresnel, 0.0, 1.0));
  gl_Position = u_view_proj * w;
}
)";

const char* const kVertexLitFragment = R"(
precision mediump float;
varying vec4 v_color;
void main() {
  gl_FragColor = v_color;
}
)";

const char* const kTextVertex = R"(
attribute vec2 a_position;
attribute vec2 a_uv;
uniform vec2 u_screen;
varying vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_position.x / u_screen.x * 2.0 - 1.0, 1.0 - a_position.y / u_screen.y * 2.0,
                     0.0, 1.0);
}
)";

const char* const kTextFragment = R"(
precision mediump float;
varying vec2 v_uv;
uniform sampler2D u_font;
uniform vec4 u_color;
void main() {
  gl_FragColor = vec4(u_color.rgb, u_color.a * texture2D(u_font, v_uv).r);
}
)";

GLuint Compile(GLenum type, const char* source, char* error, size_t n) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[512] = {0};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    for (char* c = log; *c != 0; ++c) {
      if (*c == '\n') *c = ' ';
    }
    snprintf(error, n, "render: shader does not compile: %s", log);
    glDeleteShader(s);
    return 0;
  }
  return s;
}

GLuint Link(const char* vs, const char* fs, char* error, size_t n, bool lit = false) {
  const GLuint v = Compile(GL_VERTEX_SHADER, vs, error, n);
  if (v == 0) return 0;
  const GLuint f = Compile(GL_FRAGMENT_SHADER, fs, error, n);
  if (f == 0) {
    glDeleteShader(v);
    return 0;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  if (lit) {
    glBindAttribLocation(p, kAttribPosition, "a_position");
    glBindAttribLocation(p, kAttribNormal, "a_normal");
  }
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[512] = {0};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    snprintf(error, n, "render: shaders do not link: %s", log);
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

bool MakeLit(LitProgram* p, const char* vs, const char* fs, char* error, size_t n) {
  p->id = Link(vs, fs, error, n, true);
  if (p->id == 0) return false;
  p->model = glGetUniformLocation(p->id, "u_model");
  p->view_proj = glGetUniformLocation(p->id, "u_view_proj");
  p->color = glGetUniformLocation(p->id, "u_color");
  p->eye = glGetUniformLocation(p->id, "u_eye");
  p->light = glGetUniformLocation(p->id, "u_light");
  p->material = glGetUniformLocation(p->id, "u_material");
  p->flip = glGetUniformLocation(p->id, "u_flip");
  p->sky = glGetUniformLocation(p->id, "u_sky");
  return true;
}

}  // namespace

bool Programs_Build(Renderer* r, char* error, size_t n) {
  if (!MakeLit(&r->pixel_lit, kLitVertex, kLitFragment, error, n) ||
      !MakeLit(&r->vertex_lit, kVertexLitVertex, kVertexLitFragment, error, n) ||
      !MakeLit(&r->surface_lit, kLitVertex, kSurfaceFragment, error, n)) {
    return false;
  }
  TextProgram& t = r->text;
  t.id = Link(kTextVertex, kTextFragment, error, n);
  if (t.id == 0) return false;
  t.position = glGetAttribLocation(t.id, "a_position");
  t.uv = glGetAttribLocation(t.id, "a_uv");
  t.screen = glGetUniformLocation(t.id, "u_screen");
  t.font = glGetUniformLocation(t.id, "u_font");
  t.color = glGetUniformLocation(t.id, "u_color");
  return true;
}

void Programs_Destroy(Renderer* r) {
  if (r->pixel_lit.id != 0) glDeleteProgram(r->pixel_lit.id);
  if (r->vertex_lit.id != 0) glDeleteProgram(r->vertex_lit.id);
  if (r->surface_lit.id != 0) glDeleteProgram(r->surface_lit.id);
  if (r->text.id != 0) glDeleteProgram(r->text.id);
}

}  // namespace render_detail
}  // namespace shizuku
