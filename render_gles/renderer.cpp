// The GLES 2.0 renderer (renderer.h). One lit shader for every surface and one text shader.
#include "render_gles/renderer.h"

#include <GLES2/gl2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <new>

#include "render_gles/render_font.h"
#include "render_gles/render_geometry.h"
#include "shizuku/world.h"

namespace shizuku {
namespace {

constexpr uint32_t kStaticVertices = 1u << 17;
constexpr uint32_t kStaticIndices = 1u << 19;
constexpr float kTapRadius = 0.6f;           // cm, the tap's pipe
constexpr float kTapRise = 3.0f;             // cm, the vertical pipe above the outflow point
constexpr float kTapArm = 6.0f;              // cm, the arm (pointing away from the scene's middle)
constexpr float kPuddleDepth = 0.4f;         // cm: the puddle's area is its volume / this depth
constexpr float kTableBelowGround = -0.05f;  // cm: the table top, a hair below ground_y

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

struct Material {
  float specular, shininess, fresnel;
};
constexpr Material kMatTable{0.05f, 8, 0};
constexpr Material kMatMetal{0.6f, 30, 0.1f};
constexpr Material kMatGlass{0.5f, 60, 0.55f};
constexpr Material kMatLiquid{0.45f, 50, 0.25f};
constexpr Material kMatRim{0.3f, 20, 0.2f};

// A range of the static buffers: vertices from `base`, indices [first, first + count).
struct Part {
  uint32_t base, first, count;
};

struct ContainerParts {
  ContainerGeom geom;
  Part outer, inner, rim;
};

// A lit program's locations. Both lit programs bind a_position to 0 and a_normal to 1.
struct LitProgram {
  GLuint id;
  GLint model, view_proj, color, eye, light, material, flip;
};
constexpr GLuint kAttribPosition = 0, kAttribNormal = 1;

}  // namespace

struct Renderer {
  Camera camera;
  RenderLayers layers;
  RenderStats stats;
  RenderPalette palette;
  int container_count;
  int source_count;
  float ground_y;
  ContainerParts containers[kMaxContainers];
  Part table, puddle;
  Part tap_pipe[kMaxSources], tap_knob[kMaxSources];

  LitProgram pixel_lit, vertex_lit;
  LitProgram* lit;  // the one in use
  GLuint text;
  GLint text_position, text_uv, text_screen, text_font, text_color;
  GLuint static_vbo, static_ibo, envelope_vbo, envelope_ibo, liquid_vbo, text_vbo, text_ibo;
  GLuint font_texture;
  GLuint bound_vbo;
  uint32_t envelope_vertices, envelope_indices;  // capacities of the falling liquid's buffers
  MeshVertex* envelope_cpu;
  uint16_t* envelope_cpu_indices;
  float min_tap_y;  // the lowest point of any tap
  bool time_falling_pass;

  // CPU side of the dynamic buffers and scratch, allocated once with the renderer.
  LiquidSolid solids[kMaxContainers];
  LiquidClipScratch clip_scratch;
  MeshVertex liquid[kRenderLiquidVertices];
  uint32_t liquid_first[kMaxContainers], liquid_count[kMaxContainers];
  float text_vertices[kRenderHudChars * 16];
  MeshVertex static_vertices[kStaticVertices];
  uint16_t static_indices[kStaticIndices];
};

namespace {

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

float E6(Dec d) {
  return static_cast<float>(static_cast<double>(d.e6) / 1e6);
}

// A builder over the free part of the static arrays; its indices start at 0 for `base`.
GeomBuilder StaticBuilder(Renderer* r, uint32_t* vertex_used, uint32_t* index_used) {
  return GeomBuilder{r->static_vertices + *vertex_used,
                     r->static_indices + *index_used,
                     kStaticVertices - *vertex_used,
                     kStaticIndices - *index_used,
                     0,
                     0,
                     false};
}

Part Finish(const GeomBuilder& b, uint32_t* vertex_used, uint32_t* index_used) {
  Part p{*vertex_used, *index_used, b.index_count};
  *vertex_used += b.vertex_count;
  *index_used += b.index_count;
  return p;
}

void BindMesh(Renderer* r, GLuint vbo, uint32_t base) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  r->bound_vbo = vbo;
  const uintptr_t offset = static_cast<uintptr_t>(base) * sizeof(MeshVertex);
  glVertexAttribPointer(kAttribPosition, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offset));
  glVertexAttribPointer(kAttribNormal, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offset + 12));
}

void SetMaterial(Renderer* r, const float* rgba, float alpha, const Material& m) {
  glUniform4f(r->lit->color, rgba[0], rgba[1], rgba[2], alpha);
  glUniform3f(r->lit->material, m.specular, m.shininess, m.fresnel);
}

// Switches to a lit program (no-op if it is in use).
void UseLit(Renderer* r, LitProgram* p) {
  if (r->lit == p) return;
  r->lit = p;
  glUseProgram(p->id);
}

// Back faces of the glass are lit as seen from the camera (vertex-lit program only).
void SetFlip(Renderer* r, bool back) {
  if (r->lit->flip >= 0) glUniform1f(r->lit->flip, back ? -1.0f : 1.0f);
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
  return true;
}

void DrawPart(Renderer* r, const Part& p) {
  if (p.count == 0) return;
  BindMesh(r, r->static_vbo, p.base);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(p.count), GL_UNSIGNED_SHORT,
                 reinterpret_cast<const void*>(static_cast<uintptr_t>(p.first) * 2));
  ++r->stats.draw_calls;
}

M4 ContainerModel(const RenderContainer& c) {
  return M4_FromRotationTranslation(c.axis_x, c.axis_y, c.axis_z, c.position);
}

void SetModel(Renderer* r, const M4& m) {
  glUniformMatrix4fv(r->lit->model, 1, GL_FALSE, m.m);
}

// The lowest world height of a static part drawn with container c's pose.
float LowestY(const Renderer* r, const Part& p, const RenderContainer& c) {
  float lowest = 1e30f;
  for (uint32_t k = 0; k < p.count; ++k) {
    const float* v = r->static_vertices[p.base + r->static_indices[p.first + k]].position;
    const float y = c.position.y + c.axis_x.y * v[0] + c.axis_y.y * v[1] + c.axis_z.y * v[2];
    lowest = y < lowest ? y : lowest;
  }
  return lowest;
}

// Whether the table may be drawn as a background: from an eye above its top, a plane hides
// nothing that lies above it; so it needs the depth test only when the eye is below it or
// something reaches under its top (a container pushed into it, a scene's track, the
// falling liquid's mesh in the step it lands).
bool TableIsBackground(const Renderer* r, const RenderFrame& f, V3 eye) {
  const float top = r->ground_y + kTableBelowGround;
  if (!(eye.y > top)) return false;
  const int n = f.container_count < r->container_count ? f.container_count : r->container_count;
  for (int i = 0; i < n; ++i) {
    if (LowestY(r, r->containers[i].outer, f.containers[i]) < top) return false;
  }
  if (r->layers.envelope && f.envelope != nullptr) {
    const MeshBuffer& m = *f.envelope;
    const uint32_t nv =
        m.vertex_count < r->envelope_vertices ? m.vertex_count : r->envelope_vertices;
    for (uint32_t k = 0; k < nv; ++k) {
      if (m.vertices[k].position[1] < top) return false;
    }
  }
  return r->min_tap_y > top;
}

void BuildStatic(Renderer* r, const SceneDesc& scene) {
  uint32_t vu = 0, iu = 0;
  r->min_tap_y = 1e30f;
  V3 lo{1e30f, 0, 1e30f}, hi{-1e30f, 0, -1e30f};
  auto extend = [&](float x, float z, float m) {
    lo.x = std::fmin(lo.x, x - m), lo.z = std::fmin(lo.z, z - m);
    hi.x = std::fmax(hi.x, x + m), hi.z = std::fmax(hi.z, z + m);
  };
  for (int i = 0; i < scene.container_count; ++i) {
    ContainerParts& cp = r->containers[i];
    cp.geom = ContainerGeom_FromDesc(scene.containers[i]);
    GeomBuilder b = StaticBuilder(r, &vu, &iu);
    const GlassRanges g = Geom_Glass(cp.geom, kRenderSectors, &b);
    const Part all = Finish(b, &vu, &iu);
    cp.outer = {all.base, all.first + g.outer_first, g.outer_count};
    cp.inner = {all.base, all.first + g.inner_first, g.inner_count};
    cp.rim = {all.base, all.first + g.rim_first, g.rim_count};
    LiquidSolid_Build(cp.geom, kRenderSectors, &r->solids[i]);
    const ContainerDesc& d = scene.containers[i];
    extend(E6(d.position.x), E6(d.position.z), 25);
  }
  // The scene's middle (x): each tap's arm points away from it, out of the picture's way.
  float mid_x = 0;
  for (int i = 0; i < scene.container_count; ++i) {
    mid_x += E6(scene.containers[i].position.x) / static_cast<float>(scene.container_count);
  }
  for (int i = 0; i < scene.source_count; ++i) {
    const SourceDesc& s = scene.sources[i];
    const V3 p{E6(s.position.x), E6(s.position.y), E6(s.position.z)};
    extend(p.x, p.z, 25);
    r->min_tap_y = std::fmin(r->min_tap_y, p.y - kTapRadius);
    GeomBuilder b = StaticBuilder(r, &vu, &iu);
    const V3 elbow{p.x, p.y + kTapRise, p.z};
    const float side = p.x >= mid_x ? 1.0f : -1.0f;
    const V3 arm_end{p.x + side * kTapArm, p.y + kTapRise, p.z};
    Geom_Cylinder(p, elbow + V3{0, kTapRadius, 0}, kTapRadius, 16, &b);
    Geom_Cylinder(elbow - V3{side * kTapRadius, 0, 0}, arm_end, kTapRadius, 16, &b);
    r->tap_pipe[i] = Finish(b, &vu, &iu);
    GeomBuilder k = StaticBuilder(r, &vu, &iu);
    Geom_Cylinder(elbow + V3{0, kTapRadius, 0}, elbow + V3{0, kTapRadius + 1.2f, 0},
                  kTapRadius * 1.6f, 16, &k);
    r->tap_knob[i] = Finish(k, &vu, &iu);
  }
  if (lo.x > hi.x) lo = {-50, 0, -50}, hi = {50, 0, 50};
  GeomBuilder t = StaticBuilder(r, &vu, &iu);
  // A hair below the table top: container bottoms rest exactly on ground_y and would
  // otherwise fight the table for the same depth.
  Geom_Rect(lo.x - 150, lo.z - 100, hi.x + 150, hi.z + 40, r->ground_y + kTableBelowGround, &t);
  r->table = Finish(t, &vu, &iu);
  GeomBuilder p = StaticBuilder(r, &vu, &iu);
  Geom_UnitDisc(48, &p);
  r->puddle = Finish(p, &vu, &iu);

  glGenBuffers(1, &r->static_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->static_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vu * sizeof(MeshVertex)),
               r->static_vertices, GL_STATIC_DRAW);
  glGenBuffers(1, &r->static_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->static_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(iu * sizeof(uint16_t)),
               r->static_indices, GL_STATIC_DRAW);
}

// The per-frame buffers, the text's index list and the font. False: out of memory.
bool BuildDynamic(Renderer* r) {
  glGenBuffers(1, &r->envelope_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->envelope_vbo);
  glBufferData(GL_ARRAY_BUFFER, r->envelope_vertices * sizeof(MeshVertex), nullptr,
               GL_DYNAMIC_DRAW);
  glGenBuffers(1, &r->envelope_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->envelope_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, r->envelope_indices * sizeof(uint16_t), nullptr,
               GL_DYNAMIC_DRAW);
  glGenBuffers(1, &r->liquid_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->liquid_vbo);
  glBufferData(GL_ARRAY_BUFFER, kRenderLiquidVertices * sizeof(MeshVertex), nullptr,
               GL_DYNAMIC_DRAW);
  glGenBuffers(1, &r->text_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->text_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof r->text_vertices, nullptr, GL_DYNAMIC_DRAW);
  // Text quads share one static index list: 0 1 2, 0 2 3 for every quad.
  uint16_t* quad_indices = new (std::nothrow) uint16_t[kRenderHudChars * 6];
  uint8_t* atlas = new (std::nothrow) uint8_t[kFontAtlasWidth * kFontAtlasHeight];
  if (quad_indices == nullptr || atlas == nullptr) {
    delete[] quad_indices;
    delete[] atlas;
    return false;
  }
  for (int q = 0; q < kRenderHudChars; ++q) {
    const uint16_t b = static_cast<uint16_t>(q * 4);
    const uint16_t list[6] = {b, static_cast<uint16_t>(b + 1), static_cast<uint16_t>(b + 2),
                              b, static_cast<uint16_t>(b + 2), static_cast<uint16_t>(b + 3)};
    for (int k = 0; k < 6; ++k) quad_indices[q * 6 + k] = list[k];
  }
  glGenBuffers(1, &r->text_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->text_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, kRenderHudChars * 6 * sizeof(uint16_t), quad_indices,
               GL_STATIC_DRAW);
  delete[] quad_indices;

  Font_BuildAtlas(atlas);
  glGenTextures(1, &r->font_texture);
  glBindTexture(GL_TEXTURE_2D, r->font_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, kFontAtlasWidth, kFontAtlasHeight, 0, GL_LUMINANCE,
               GL_UNSIGNED_BYTE, atlas);
  delete[] atlas;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return true;
}

// Per-layer opacity of a glass drawn as two surfaces (its far and its near side) whose
// overall opacity should be `a`.
float LayerAlpha(float a) {
  return 1.0f - std::sqrt(1.0f - (a < 0.95f ? a : 0.95f));
}

int AddTextQuad(Renderer* r, int q, float x, float y, float size, int cell) {
  if (q >= kRenderHudChars) return q;
  const float u0 = static_cast<float>((cell % 16) * kFontCell) / kFontAtlasWidth;
  const float v0 = static_cast<float>((cell / 16) * kFontCell) / kFontAtlasHeight;
  const float du = static_cast<float>(kFontCell) / kFontAtlasWidth;
  const float dv = static_cast<float>(kFontCell) / kFontAtlasHeight;
  float* v = r->text_vertices + q * 16;
  const float quad[16] = {x,        y,       u0,      v0, x + size, y,  u0 + du, v0, x + size,
                          y + size, u0 + du, v0 + dv, x,  y + size, u0, v0 + dv};
  memcpy(v, quad, sizeof quad);
  return q + 1;
}

void DrawHud(Renderer* r, const char* text, int width, int height) {
  const int scale = height >= 700 ? 2 : 1;
  const float cell = static_cast<float>(kFontCell * scale);
  const float adv = static_cast<float>(kFontAdvance * scale);
  const float line = static_cast<float>(kFontLineHeight * scale);
  const float x0 = 6.0f * static_cast<float>(scale), y0 = 6.0f * static_cast<float>(scale);
  // Background: one stretched full-block cell behind the text.
  int columns = 0, lines = 0, col = 0;
  for (const char* c = text; *c != 0; ++c) {
    if (*c == '\n') {
      ++lines, col = 0;
    } else if (++col > columns) {
      columns = col;
    }
  }
  if (col > 0) ++lines;
  if (lines == 0) return;
  int q = 0;
  float x = x0, y = y0;
  for (const char* c = text; *c != 0 && q < kRenderHudChars - 1; ++c) {
    if (*c == '\n') {
      x = x0, y += line;
      continue;
    }
    const int ch = static_cast<unsigned char>(*c);
    if (ch > kFontFirst && ch < kFontFirst + kFontCount) q = AddTextQuad(r, q, x, y, cell, ch);
    x += adv;
  }
  const int glyphs = q;
  // The background quad goes last in the buffer but is drawn first.
  {
    const float pad = 3.0f * static_cast<float>(scale);
    const float bw = static_cast<float>(columns) * adv + 2 * pad;
    const float bh = static_cast<float>(lines) * line + 2 * pad;
    const float u = (static_cast<float>((kFontBlock % 16) * kFontCell) + 4) / kFontAtlasWidth;
    const float v = (static_cast<float>((kFontBlock / 16) * kFontCell) + 4) / kFontAtlasHeight;
    float* b = r->text_vertices + q * 16;
    const float quad[16] = {x0 - pad,      y0 - pad,      u, v, x0 - pad + bw, y0 - pad,      u, v,
                            x0 - pad + bw, y0 - pad + bh, u, v, x0 - pad,      y0 - pad + bh, u, v};
    memcpy(b, quad, sizeof quad);
  }
  glUseProgram(r->text);
  glBindBuffer(GL_ARRAY_BUFFER, r->text_vbo);
  r->bound_vbo = r->text_vbo;
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>((glyphs + 1) * 16 * sizeof(float)),
                  r->text_vertices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->text_ibo);
  glDisableVertexAttribArray(kAttribPosition);
  glDisableVertexAttribArray(kAttribNormal);
  glEnableVertexAttribArray(static_cast<GLuint>(r->text_position));
  glEnableVertexAttribArray(static_cast<GLuint>(r->text_uv));
  glVertexAttribPointer(static_cast<GLuint>(r->text_position), 2, GL_FLOAT, GL_FALSE,
                        4 * sizeof(float), nullptr);
  glVertexAttribPointer(static_cast<GLuint>(r->text_uv), 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                        reinterpret_cast<const void*>(2 * sizeof(float)));
  glUniform2f(r->text_screen, static_cast<float>(width), static_cast<float>(height));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, r->font_texture);
  glUniform1i(r->text_font, 0);
  glUniform4f(r->text_color, 0.0f, 0.0f, 0.0f, 0.45f);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT,
                 reinterpret_cast<const void*>(static_cast<uintptr_t>(glyphs) * 12));
  glUniform4f(r->text_color, 1.0f, 1.0f, 0.92f, 1.0f);
  glDrawElements(GL_TRIANGLES, glyphs * 6, GL_UNSIGNED_SHORT, nullptr);
  r->stats.draw_calls += 2;
  glDisableVertexAttribArray(static_cast<GLuint>(r->text_position));
  glDisableVertexAttribArray(static_cast<GLuint>(r->text_uv));
}

}  // namespace

Renderer* Renderer_Create(const SceneDesc& scene, const RenderConfig& config, char* error,
                          size_t error_size) {
  if (config.falling_vertices == 0 || config.falling_vertices > kRenderEnvelopeMaxVertices ||
      config.falling_indices == 0) {
    snprintf(error, error_size,
             "render: a falling-liquid buffer of %u vertices and %u indices (1..%u vertices)",
             config.falling_vertices, config.falling_indices, kRenderEnvelopeMaxVertices);
    return nullptr;
  }
  Renderer* r = new (std::nothrow) Renderer;
  if (r == nullptr) {
    snprintf(error, error_size, "render: out of memory");
    return nullptr;
  }
  memset(static_cast<void*>(r), 0, sizeof *r);
  r->envelope_vertices = config.falling_vertices;
  r->envelope_indices = config.falling_indices;
  r->envelope_cpu = new (std::nothrow) MeshVertex[r->envelope_vertices];
  r->envelope_cpu_indices = new (std::nothrow) uint16_t[r->envelope_indices];
  if (r->envelope_cpu == nullptr || r->envelope_cpu_indices == nullptr) {
    snprintf(error, error_size, "render: out of memory");
    Renderer_Destroy(r);
    return nullptr;
  }
  r->layers = RenderLayers{};
  r->container_count = scene.container_count;
  r->source_count = scene.source_count;
  r->ground_y = E6(scene.ground_y);
  r->palette = Render_Palette(scene);
  r->camera = Render_DefaultCamera(scene, 640, 480);
  if (!MakeLit(&r->pixel_lit, kLitVertex, kLitFragment, error, error_size) ||
      !MakeLit(&r->vertex_lit, kVertexLitVertex, kVertexLitFragment, error, error_size)) {
    Renderer_Destroy(r);
    return nullptr;
  }
  r->text = Link(kTextVertex, kTextFragment, error, error_size);
  if (r->text == 0) {
    Renderer_Destroy(r);
    return nullptr;
  }
  r->text_position = glGetAttribLocation(r->text, "a_position");
  r->text_uv = glGetAttribLocation(r->text, "a_uv");
  r->text_screen = glGetUniformLocation(r->text, "u_screen");
  r->text_font = glGetUniformLocation(r->text, "u_font");
  r->text_color = glGetUniformLocation(r->text, "u_color");
  BuildStatic(r, scene);
  if (!BuildDynamic(r)) {
    snprintf(error, error_size, "render: out of memory");
    Renderer_Destroy(r);
    return nullptr;
  }
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    snprintf(error, error_size, "render: GL error 0x%04x while creating buffers", e);
    Renderer_Destroy(r);
    return nullptr;
  }
  return r;
}

void Renderer_Destroy(Renderer* r) {
  if (r == nullptr) return;
  const GLuint buffers[7] = {r->static_vbo, r->static_ibo, r->envelope_vbo, r->envelope_ibo,
                             r->liquid_vbo, r->text_vbo,   r->text_ibo};
  for (GLuint b : buffers) {
    if (b != 0) glDeleteBuffers(1, &b);
  }
  if (r->font_texture != 0) glDeleteTextures(1, &r->font_texture);
  if (r->pixel_lit.id != 0) glDeleteProgram(r->pixel_lit.id);
  if (r->vertex_lit.id != 0) glDeleteProgram(r->vertex_lit.id);
  if (r->text != 0) glDeleteProgram(r->text);
  delete[] r->envelope_cpu;
  delete[] r->envelope_cpu_indices;
  delete r;
}

RenderConfig RenderConfig_ForRun(const SceneDesc& scene, const RenderRun& run) {
  uint64_t quads = 0;
  if (run.conventional_pools != nullptr) {
    quads = run.conventional_pools->grains;
  } else if (!run.key_only) {
    // The conventional model's default pool at the run's N. A SceneDesc is large (tens of
    // KiB): the copy goes on the heap, once per renderer, not on a small stack.
    SceneDesc* conventional = new (std::nothrow) SceneDesc(scene);
    if (conventional != nullptr) {
      conventional->model = ModelKind::kConventional;
      if (run.particles_per_ml > 0) conventional->particles_per_ml = run.particles_per_ml;
      quads = World_DefaultCapacity(*conventional).grains;
      delete conventional;
    } else {
      quads = kRenderEnvelopeMaxVertices / 4;  // out of memory: the largest buffer
    }
  }
  uint64_t v = 4 * quads;
  if (v < kRenderEnvelopeVertices) v = kRenderEnvelopeVertices;
  if (v > kRenderEnvelopeMaxVertices) v = kRenderEnvelopeMaxVertices;
  RenderConfig c{};
  c.falling_vertices = static_cast<uint32_t>(v);
  c.falling_indices = c.falling_vertices / 4 * 6;  // quads: 6 indices per 4 vertices
  if (c.falling_indices < 6 * kRenderEnvelopeVertices)
    c.falling_indices = 6 * kRenderEnvelopeVertices;
  return c;
}

MeshBuffer Renderer_EnvelopeBuffer(Renderer* r) {
  MeshBuffer m{};
  m.vertices = r->envelope_cpu;
  m.indices = r->envelope_cpu_indices;
  m.vertex_capacity = r->envelope_vertices;
  m.index_capacity = r->envelope_indices;
  return m;
}

Camera* Renderer_Camera(Renderer* r) {
  return &r->camera;
}
RenderLayers* Renderer_Layers(Renderer* r) {
  return &r->layers;
}
RenderStats Renderer_Stats(const Renderer* r) {
  return r->stats;
}
void Renderer_TimeFallingPass(Renderer* r, bool on) {
  r->time_falling_pass = on;
}
unsigned Renderer_GlError() {
  return glGetError();
}

void Renderer_Draw(Renderer* r, const RenderFrame& f, int width, int height) {
  r->stats = RenderStats{};
  const RenderLayers& L = r->layers;
  r->camera.aspect = height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f;
  const M4 view_proj = Camera_ViewProjection(r->camera);
  const V3 eye = r->camera.eye;
  const V3 forward = V3_Normalize(r->camera.target - eye);
  const V3 light = V3_Normalize({-0.35f, 0.85f, 0.45f});

  glViewport(0, 0, width, height);
  glClearColor(0.17f, 0.19f, 0.23f, 1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  glEnableVertexAttribArray(kAttribPosition);
  glEnableVertexAttribArray(kAttribNormal);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->static_ibo);
  for (LitProgram* p : {&r->pixel_lit, &r->vertex_lit}) {
    glUseProgram(p->id);
    glUniformMatrix4fv(p->view_proj, 1, GL_FALSE, view_proj.m);
    glUniform3f(p->eye, eye.x, eye.y, eye.z);
    glUniform3f(p->light, light.x, light.y, light.z);
    if (p->flip >= 0) glUniform1f(p->flip, 1.0f);
  }
  r->lit = &r->vertex_lit;
  const M4 identity = M4_Identity();
  SetModel(r, identity);

  // Opaque: the table and the taps.
  if (L.table) {
    const float wood[4] = {0.50f, 0.43f, 0.36f, 1};
    SetMaterial(r, wood, 1, kMatTable);
    r->stats.table_as_background = L.table_background && TableIsBackground(r, f, eye);
    if (r->stats.table_as_background) glDisable(GL_DEPTH_TEST);
    DrawPart(r, r->table);
    glEnable(GL_DEPTH_TEST);
  }
  if (L.taps) {
    const float metal[4] = {0.62f, 0.64f, 0.68f, 1};
    const float open[4] = {0.15f, 0.75f, 0.25f, 1}, closed[4] = {0.8f, 0.18f, 0.15f, 1};
    for (int i = 0; i < r->source_count; ++i) {
      SetMaterial(r, metal, 1, kMatMetal);
      DrawPart(r, r->tap_pipe[i]);
      const bool is_open = i < f.source_count && f.source_open[i];
      SetMaterial(r, is_open ? open : closed, 1, kMatMetal);
      DrawPart(r, r->tap_knob[i]);
    }
  }

  glEnable(GL_BLEND);
  UseLit(r, &r->pixel_lit);
  SetModel(r, identity);
  // The puddle: a disc on the table whose area is the spilled volume over a fixed depth.
  if (L.puddle && f.ground_ml > 0.05f) {
    const float radius = std::sqrt(f.ground_ml / (kPuddleDepth * 3.14159265f));
    SetModel(r,
             M4_TranslateScale({f.puddle_x, r->ground_y + 0.03f, f.puddle_z}, {radius, 1, radius}));
    SetMaterial(r, r->palette.stream, 0.8f, kMatLiquid);
    DrawPart(r, r->puddle);
    SetModel(r, identity);
  }

  // Falling liquid: the envelope meshes, world coordinates. Drawn before the containers,
  // with depth, so that glass in front of a stream tints it.
  if (L.envelope && f.envelope != nullptr && f.envelope->index_count > 0) {
    std::chrono::steady_clock::time_point pass_start;
    if (r->time_falling_pass) {
      glFinish();
      pass_start = std::chrono::steady_clock::now();
    }
    const MeshBuffer& m = *f.envelope;
    const uint32_t nv =
        m.vertex_count < r->envelope_vertices ? m.vertex_count : r->envelope_vertices;
    const uint32_t ni = m.index_count < r->envelope_indices ? m.index_count : r->envelope_indices;
    glBindBuffer(GL_ARRAY_BUFFER, r->envelope_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(nv * sizeof(MeshVertex)),
                    m.vertices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->envelope_ibo);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(ni * sizeof(uint16_t)),
                    m.indices);
    BindMesh(r, r->envelope_vbo, 0);
    SetMaterial(r, r->palette.stream, r->palette.stream[3] > 0.7f ? r->palette.stream[3] : 0.7f,
                f.conventional ? kMatRim : kMatLiquid);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(ni), GL_UNSIGNED_SHORT, nullptr);
    ++r->stats.draw_calls;
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->static_ibo);
    r->stats.envelope_vertices = nv;
    r->stats.envelope_segments_dropped = m.segments_dropped;
    if (r->time_falling_pass) {
      glFinish();
      r->stats.falling_pass_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                     std::chrono::steady_clock::now() - pass_start)
                                     .count();
    }
  }

  // Liquid bodies of every container, into one dynamic buffer (container frames).
  uint32_t used = 0;
  for (int i = 0; i < f.container_count && i < r->container_count; ++i) {
    const RenderContainer& c = f.containers[i];
    r->liquid_first[i] = used;
    r->liquid_count[i] = 0;
    if (!L.liquid || !(c.volume_ml > 0)) continue;
    const LiquidClipInfo info = Liquid_Clip(r->solids[i], c.up_local, c.level, &r->clip_scratch,
                                            r->liquid + used, kRenderLiquidVertices - used);
    if (info.overflow) {
      ++r->stats.liquid_overflow;
      continue;
    }
    r->liquid_count[i] = info.vertices;
    used += info.vertices;
  }
  r->stats.liquid_vertices = used;
  if (used > 0) {
    glBindBuffer(GL_ARRAY_BUFFER, r->liquid_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(used * sizeof(MeshVertex)),
                    r->liquid);
  }

  // Containers from the farthest to the nearest.
  int order[kMaxContainers];
  float depth[kMaxContainers];
  const int n = f.container_count < r->container_count ? f.container_count : r->container_count;
  for (int i = 0; i < n; ++i) {
    order[i] = i;
    depth[i] = V3_Dot(f.containers[i].position - eye, forward);
  }
  for (int i = 1; i < n; ++i) {
    const int k = order[i];
    int j = i - 1;
    while (j >= 0 && depth[order[j]] < depth[k]) {
      order[j + 1] = order[j];
      --j;
    }
    order[j + 1] = k;
  }
  const float highlight[4] = {1.0f, 0.85f, 0.25f, 1};
  const float white[4] = {0.95f, 0.97f, 1.0f, 1};
  // Each container: glass back faces (its far side), the liquid, glass front faces (its near
  // side) and the rim. Only the glass's outer surface is drawn: the wall's thickness shows at
  // the rim, and half the layers keep a software rasteriser fast.
  for (int oi = 0; oi < n; ++oi) {
    const int i = order[oi];
    const RenderContainer& c = f.containers[i];
    const M4 model = ContainerModel(c);
    // Glass is drawn paler and thinner than its colour, so that it never looks like liquid.
    const float* tint = r->palette.glass[i];
    const float glass[4] = {0.55f + 0.45f * tint[0], 0.55f + 0.45f * tint[1],
                            0.55f + 0.45f * tint[2], 1};
    const float layer = LayerAlpha(tint[3] * 0.6f);
    if (L.glass) {
      UseLit(r, &r->vertex_lit);
      SetModel(r, model);
      glDepthMask(GL_FALSE);
      glCullFace(GL_FRONT);
      SetFlip(r, true);
      SetMaterial(r, glass, layer, kMatGlass);
      DrawPart(r, r->containers[i].outer);
      SetFlip(r, false);
      glCullFace(GL_BACK);
      glDepthMask(GL_TRUE);
    }
    if (r->liquid_count[i] > 0) {
      UseLit(r, &r->pixel_lit);
      SetModel(r, model);
      BindMesh(r, r->liquid_vbo, r->liquid_first[i]);
      SetMaterial(r, r->palette.liquid[i], r->palette.liquid[i][3], kMatLiquid);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(r->liquid_count[i]));
      ++r->stats.draw_calls;
    }
    if (L.glass) {
      UseLit(r, &r->vertex_lit);
      SetModel(r, model);
      glDepthMask(GL_FALSE);
      SetMaterial(r, glass, layer, kMatGlass);
      DrawPart(r, r->containers[i].outer);
      SetMaterial(r, i == f.selected ? highlight : white, i == f.selected ? 0.9f : 0.55f, kMatRim);
      DrawPart(r, r->containers[i].rim);
      glDepthMask(GL_TRUE);
    }
  }
  UseLit(r, &r->vertex_lit);
  SetModel(r, identity);

  if (L.hud && f.hud != nullptr && f.hud[0] != 0) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    DrawHud(r, f.hud, width, height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
  }
  glDisableVertexAttribArray(kAttribPosition);
  glDisableVertexAttribArray(kAttribNormal);
  glDisable(GL_BLEND);
}

}  // namespace shizuku
