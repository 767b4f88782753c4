// The renderer's GLSL ES 1.00 programs (renderer_internal.h): their sources and building.
#include <cstdio>

#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace render_detail {
namespace {

// With DYE defined (the liquid of a container with a dye grid, docs/rendering.md "Dye
// textures") it also passes the vertex's container-local position (the liquid's mesh is in
// the container's frame, placed by u_model); with VERTEX_RGB (the falling liquid in its
// particles' colours) the vertex's colour.
const char* const kLitVertex = R"(
attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
varying vec3 v_normal;
varying vec3 v_world;
#ifdef DYE
varying vec3 v_local;
#endif
#ifdef VERTEX_RGB
attribute vec3 a_rgb;
varying vec3 v_rgb;
#endif
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(u_model[0].xyz, u_model[1].xyz, u_model[2].xyz) * a_normal;
#ifdef DYE
  v_local = a_position;
#endif
#ifdef VERTEX_RGB
  v_rgb = a_rgb;
#endif
  gl_Position = u_view_proj * w;
}
)";

// The liquid's colour from its dye texture (prepended to a lit fragment shader with DYE), at
// the fragment's container-local position p:
//  - the path: the eye's ray (in the container's frame, from u_dye_eye through p, where it
//    enters the liquid) to where it first leaves the liquid: through the side wall (a
//    cylinder of radius u_dye_shape.y about the axis, or the box's half extents y, z), the
//    level plane dot(q, up) = level above, or the bottom (local y = u_dye_shape.w) below;
//    drawn as D (1 - e^(-path / D)), D = DYE_PATH_MAX: the path itself while it is short,
//    never more than D (a soft clamp: a longer path is still a little darker);
//  - the layers' 1-cm absorbances at p's column (bilinear within a layer) and depth (lerped
//    between the two nearest layers by hand: GLES2 has no 3D textures);
//  - the indicators' absorbance (u_dye_extra, -ln T per cm, with `chemistry`: uniform over
//    the container, at its mean pH; 0 otherwise) added to the grid's;
//  - Beer-Lambert over the path, and Render_LiquidColour's mapping of a transmittance to the
//    colour liquid is drawn in.
// u_dye_map: texture coordinate per cm and at the axis (s from local x, t from local z);
// u_dye_clamp: the s and t of the outermost columns' centres in layer 0's rows (s min, s max,
// t min, t max); u_dye_layers: layers, and t from one layer's rows to the next; u_dye_up:
// world up in the container's frame and the level.
const char* const kDyeFragment = R"(
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
uniform sampler2D u_dye;
uniform vec4 u_dye_map;
uniform vec4 u_dye_clamp;
uniform vec2 u_dye_layers;
uniform vec3 u_dye_eye;
uniform vec4 u_dye_up;
uniform vec4 u_dye_shape;
uniform vec3 u_dye_extra;
varying vec3 v_local;
float DyePath(vec3 p) {
  vec3 d = normalize(p - u_dye_eye);
  vec2 q = p.xz, w = d.xz;
  float side;
  if (u_dye_shape.x < 0.5) {
    float r = max(u_dye_shape.y, length(q));
    float a = max(dot(w, w), 1e-6);
    float b = dot(q, w);
    side = (-b + sqrt(max(b * b - a * (dot(q, q) - r * r), 0.0))) / a;
  } else {
    vec2 t = (u_dye_shape.yz - q * sign(w)) / max(abs(w), vec2(1e-5));
    side = min(t.x, t.y);
  }
  float rise = dot(d, u_dye_up.xyz);
  float top = rise > 1e-4 ? max(u_dye_up.w - dot(p, u_dye_up.xyz), 0.0) / rise : 1e4;
  float bottom = d.y < -1e-4 ? max(p.y - u_dye_shape.w, 0.0) / -d.y : 1e4;
  float path = max(min(side, min(top, bottom)), 0.0);
  return DYE_PATH_MAX * (1.0 - exp(-path / DYE_PATH_MAX));
}
vec3 DyeColour() {
  vec3 p = v_local;
  vec2 st = clamp(p.xz * u_dye_map.xy + u_dye_map.zw, u_dye_clamp.xz, u_dye_clamp.yw);
  vec3 up = u_dye_up.xyz;
  float surface = (u_dye_up.w - up.x * p.x - up.z * p.z) / max(up.y, 0.05);
  float f = clamp((surface - p.y) / max(surface - u_dye_shape.w, 0.01), 0.0, 1.0);
  float top = u_dye_layers.x - 1.0;
  float layer = clamp(f * u_dye_layers.x - 0.5, 0.0, top);
  float l0 = floor(layer);
  float l1 = min(l0 + 1.0, top);
  vec3 a0 = texture2D(u_dye, vec2(st.x, st.y + l0 * u_dye_layers.y)).rgb;
  vec3 a1 = texture2D(u_dye, vec2(st.x, st.y + l1 * u_dye_layers.y)).rgb;
  float path = DyePath(p);
  vec3 t = exp(-(mix(a0, a1, layer - l0) * (DYE_ABSORBANCE_MAX * path) + u_dye_extra * path));
  float luma = dot(t, vec3(0.3, 0.59, 0.11));
  return clamp((vec3(luma) + (t - vec3(luma)) * 2.5) * 0.85, 0.0, 1.0);
}
#define LIQUID_RGB DyeColour()
)";

// Blinn-Phong with a Fresnel-like edge term: glass seen at a grazing angle is brighter and
// more opaque, which outlines the containers. Back faces are lit as seen (normal flipped).
// The base colour is u_color's, or, built after kDyeFragment, the dye texture's, or, with
// VERTEX_RGB, the vertex's (u_color's alpha stays).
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
#ifdef VERTEX_RGB
varying vec3 v_rgb;
#define LIQUID_RGB v_rgb
#endif
#ifndef LIQUID_RGB
#define LIQUID_RGB u_color.rgb
#endif
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_world);
  float diffuse = max(dot(n, u_light), 0.0);
  vec3 h = normalize(u_light + v);
  float spec = u_material.x * pow(max(dot(n, h), 0.0), u_material.y);
  float edge = 1.0 - abs(dot(n, v));
  float fresnel = u_material.z * edge * edge * edge;
  vec3 rgb = LIQUID_RGB * (0.42 + 0.58 * diffuse) + vec3(spec + fresnel);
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
#ifndef LIQUID_RGB
#define LIQUID_RGB u_color.rgb
#endif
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
  vec3 rgb = LIQUID_RGB * (0.42 + 0.58 * diffuse) + vec3(glow);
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

// A shader's source: its parts, concatenated (glShaderSource).
struct Source {
  const char* parts[3];
  GLsizei count;
};

GLuint Compile(GLenum type, const Source& source, char* error, size_t n) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, source.count, source.parts, nullptr);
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

GLuint Link(const Source& vs, const Source& fs, char* error, size_t n, bool lit = false) {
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
    glBindAttribLocation(p, kAttribRgb, "a_rgb");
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

bool MakeLit(LitProgram* p, const Source& vs, const Source& fs, char* error, size_t n) {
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
  DyeUniforms& d = p->dye;
  d.texture = glGetUniformLocation(p->id, "u_dye");
  d.map = glGetUniformLocation(p->id, "u_dye_map");
  d.clamp = glGetUniformLocation(p->id, "u_dye_clamp");
  d.layers = glGetUniformLocation(p->id, "u_dye_layers");
  d.eye = glGetUniformLocation(p->id, "u_dye_eye");
  d.up = glGetUniformLocation(p->id, "u_dye_up");
  d.shape = glGetUniformLocation(p->id, "u_dye_shape");
  d.extra = glGetUniformLocation(p->id, "u_dye_extra");
  return true;
}

}  // namespace

bool Programs_Build(Renderer* r, char* error, size_t n) {
  // The dyed liquid's programs are the liquid's and the surface's sources with DYE defined
  // and the dye texture's colour before them; the plain ones are built from the sources alone.
  char dye_defines[160];
  snprintf(dye_defines, sizeof dye_defines,
           "#define DYE 1\n#define DYE_PATH_MAX %.3f\n#define DYE_ABSORBANCE_MAX %.3f\n",
           static_cast<double>(kDyePathMax), static_cast<double>(kRenderDyeAbsorbanceMax));
  const Source lit_vs{{kLitVertex}, 1}, dye_vs{{dye_defines, kLitVertex}, 2};
  const char* const rgb_define = "#define VERTEX_RGB 1\n";
  const Source rgb_vs{{rgb_define, kLitVertex}, 2}, rgb_fs{{rgb_define, kLitFragment}, 2};
  if (!MakeLit(&r->pixel_lit, lit_vs, Source{{kLitFragment}, 1}, error, n) ||
      !MakeLit(&r->vertex_lit, Source{{kVertexLitVertex}, 1}, Source{{kVertexLitFragment}, 1},
               error, n) ||
      !MakeLit(&r->surface_lit, lit_vs, Source{{kSurfaceFragment}, 1}, error, n) ||
      !MakeLit(&r->pixel_dyed, dye_vs, Source{{dye_defines, kDyeFragment, kLitFragment}, 3}, error,
               n) ||
      !MakeLit(&r->surface_dyed, dye_vs, Source{{dye_defines, kDyeFragment, kSurfaceFragment}, 3},
               error, n) ||
      !MakeLit(&r->falling_rgb, rgb_vs, rgb_fs, error, n)) {
    return false;
  }
  TextProgram& t = r->text;
  t.id = Link(Source{{kTextVertex}, 1}, Source{{kTextFragment}, 1}, error, n);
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
  if (r->pixel_dyed.id != 0) glDeleteProgram(r->pixel_dyed.id);
  if (r->surface_dyed.id != 0) glDeleteProgram(r->surface_dyed.id);
  if (r->falling_rgb.id != 0) glDeleteProgram(r->falling_rgb.id);
  if (r->text.id != 0) glDeleteProgram(r->text.id);
}

}  // namespace render_detail
}  // namespace shizuku
