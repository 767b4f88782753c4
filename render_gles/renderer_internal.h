// The renderer's private parts, shared by its files (not installed, not for callers):
//   renderer.cpp            Renderer_Draw: the draw order, the opaque and translucent passes
//   renderer_create.cpp     Renderer_Create/Destroy, the static and dynamic buffers
//   renderer_programs.cpp   the GLSL ES 1.00 sources and program building
//   renderer_containers.cpp the containers back to front: glass, liquid, surface, rim
//   renderer_hud.cpp        the heads-up text
#pragma once

#include <GLES2/gl2.h>

#include <cstddef>
#include <cstdint>

#include "render_gles/render_geometry.h"
#include "render_gles/render_parts.h"
#include "render_gles/render_surface.h"
#include "render_gles/renderer.h"

namespace shizuku {
namespace render_detail {

constexpr uint32_t kStaticVertices = 1u << 17;
constexpr uint32_t kStaticIndices = 1u << 19;
constexpr float kTapRadius = 0.6f;           // cm, the tap's pipe
constexpr float kTapRise = 3.0f;             // cm, the vertical pipe above the outflow point
constexpr float kTapArm = 6.0f;              // cm, the arm (pointing away from the scene's middle)
constexpr float kPuddleDepth = 0.4f;         // cm: the puddle's area is its volume / this depth
constexpr float kTableBelowGround = -0.05f;  // cm: the table top, a hair below ground_y
constexpr int kRodSectors = 20;              // corners of a rod's cylinder

struct Material {
  float specular, shininess, fresnel;
};
constexpr Material kMatTable{0.05f, 8, 0};
constexpr Material kMatMetal{0.6f, 30, 0.1f};
constexpr Material kMatGlass{0.5f, 60, 0.55f};
constexpr Material kMatLiquid{0.45f, 50, 0.25f};
constexpr Material kMatRim{0.3f, 20, 0.2f};
constexpr Material kMatRod{0.5f, 40, 0.05f};
// The displaced surface: the key light's highlight (power 64 in the shader) and the edge
// term, and a mirrored sky (power 128) of this strength (renderer_programs.cpp).
constexpr Material kMatSurface{0.6f, 64, 0.2f};
constexpr float kSurfaceSkyStrength = 0.3f;
constexpr float kRodColor[4] = {0.86f, 0.50f, 0.22f, 1};  // an opaque amber rod

// A range of the static buffers: vertices from `base`, indices [first, first + count).
struct Part {
  uint32_t base, first, count;
};

struct ContainerParts {
  ContainerGeom geom;
  Part outer, inner, rim;
};

// Dye textures (docs/rendering.md "Dye textures"): each container's grid in one RGBA8
// texture of this fixed size (powers of two, so nothing depends on GLES2's limits on other
// sizes): column i at s texel i, layer L's row j at t texel L * n + j; n x n * layers used.
constexpr int kDyeTextureWidth = kRenderDyeGridMax;
constexpr int kDyeTextureHeight = kRenderDyeGridMax * kRenderDyeLayersMax;
// cm: the eye ray's path d through the liquid (kDyeFragment's estimate) is drawn as
// D (1 - e^(-d / D)) with D this: d itself for thin liquid, never more than D. The scenes'
// dyes are strong (a blue tap of 0.1 0.2 1 per cm): through a whole glass's 7 cm they would
// be drawn black.
constexpr float kDyePathMax = 2.0f;

// The dye programs' locations (-1 in the programs without DYE).
struct DyeUniforms {
  GLint texture, map, clamp, layers, eye, up, shape, extra;
};

// A lit program's locations. Every lit program binds a_position to 0, a_normal to 1 and
// a_rgb (the falling liquid's vertex colour: only the program with VERTEX_RGB has it) to 2.
// `sky` (the mirrored sky's direction and strength) is the surface program's; -1 elsewhere.
struct LitProgram {
  GLuint id;
  GLint model, view_proj, color, eye, light, material, flip, sky;
  DyeUniforms dye;
};
constexpr GLuint kAttribPosition = 0, kAttribNormal = 1, kAttribRgb = 2;

// The text program's locations.
struct TextProgram {
  GLuint id;
  GLint position, uv, screen, font, color;
};

}  // namespace render_detail

struct Renderer {
  Camera camera;
  RenderLayers layers;
  RenderStats stats;
  RenderPalette palette;
  int container_count;
  int source_count;
  int rod_count;
  float ground_y;
  render_detail::ContainerParts containers[kMaxContainers];
  render_detail::Part table, puddle;
  render_detail::Part tap_pipe[kMaxSources], tap_knob[kMaxSources];
  render_detail::Part rods[kMaxRods];  // each in its own frame: the axis along +y about C
  float rod_half[kMaxRods], rod_radius[kMaxRods];  // cm: half its length, its radius

  render_detail::LitProgram pixel_lit, vertex_lit, surface_lit;
  // The liquid and its surface coloured by a dye texture (DYE defined).
  render_detail::LitProgram pixel_dyed, surface_dyed;
  // The falling liquid in each vertex's colour (the liquid's program with VERTEX_RGB).
  render_detail::LitProgram falling_rgb;
  render_detail::LitProgram* lit;  // the one in use
  render_detail::TextProgram text;
  GLuint static_vbo, static_ibo, envelope_vbo, envelope_ibo, liquid_vbo, text_vbo, text_ibo;
  // With `color`: the falling liquid's vertex colours, RGBA8, as many as envelope_vbo's
  // vertices (0 without).
  GLuint envelope_rgb_vbo;
  GLuint font_texture;
  // With `color`: a dye texture per container (0 without), and what it holds: uploaded yet,
  // and the version, columns and layers of the grid uploaded last.
  GLuint dye_texture[kMaxContainers];
  bool dye_loaded[kMaxContainers];
  uint32_t dye_version[kMaxContainers];
  int dye_n[kMaxContainers], dye_layers[kMaxContainers];
  bool dye_drawn[kMaxContainers];  // this frame: the liquid takes its colour from the texture
  GLuint bound_vbo;
  uint32_t envelope_vertices, envelope_indices;  // capacities of the falling liquid's buffers
  MeshVertex* envelope_cpu;
  uint16_t* envelope_cpu_indices;
  float min_tap_y;  // the lowest point of any tap
  bool time_falling_pass;
  RenderPassHook pass_hook;  // Renderer_SetPassHook; null: none
  void* pass_user;

  // CPU side of the dynamic buffers and scratch, allocated once with the renderer.
  LiquidSolid solids[kMaxContainers];
  // A concave container's convex parts (render_parts.h): part_count[i] > 1, each part's inner
  // solid part_solid[i][k] (in the container's frame), all of them in `part_solids`,
  // allocated with the renderer (null when the scene has no concave container).
  int part_count[kMaxContainers];
  LiquidSolid* part_solid[kMaxContainers][kMaxParts];
  LiquidSolid* part_solids;
  float part_y[kMaxContainers][kMaxParts + 1];  // cm, container frame: part k spans y[k]..y[k+1]
  LiquidClipScratch clip_scratch;
  SurfaceScratch surface_scratch;
  MeshVertex liquid[kRenderLiquidVertices];
  // Container i's liquid: vertices [first, first + count) of `liquid`; the last
  // `surface_count` of them are its displaced surface (drawn with the surface program).
  uint32_t liquid_first[kMaxContainers], liquid_count[kMaxContainers];
  uint32_t surface_count[kMaxContainers];
  float text_vertices[kRenderHudChars * 16];
  uint8_t dye_texels[render_detail::kDyeTextureWidth * render_detail::kDyeTextureHeight * 4];
  MeshVertex static_vertices[render_detail::kStaticVertices];
  uint16_t static_indices[render_detail::kStaticIndices];
};

namespace render_detail {

inline float E6(Dec d) {
  return static_cast<float>(static_cast<double>(d.e6) / 1e6);
}

// renderer_programs.cpp: the programs. False, with a one-line reason in `error`, when a
// shader does not compile or link.
bool Programs_Build(Renderer* r, char* error, size_t n);
void Programs_Destroy(Renderer* r);

// renderer.cpp: shared drawing helpers.
void BindMesh(Renderer* r, GLuint vbo, uint32_t base);
void SetMaterial(Renderer* r, const float* rgba, float alpha, const Material& m);
void UseLit(Renderer* r, LitProgram* p);  // switches programs (no-op if in use)
void SetFlip(Renderer* r, bool back);     // back faces lit as seen (vertex-lit program)
void SetModel(Renderer* r, const M4& m);
void DrawPart(Renderer* r, const Part& p);
// The hook's call as pass p begins (nothing without a hook).
inline void BeginPass(Renderer* r, RenderPass p) {
  if (r->pass_hook != nullptr) r->pass_hook(r->pass_user, p);
}
M4 ContainerModel(const RenderContainer& c);

// renderer_containers.cpp: every container's liquid into the dynamic buffer (below its
// displaced surface when the frame has one), then the containers from the farthest to the
// nearest.
void Containers_Upload(Renderer* r, const RenderFrame& f);
void Containers_Draw(Renderer* r, const RenderFrame& f, V3 eye, V3 forward);

// renderer_containers.cpp: the dye textures, one per container, when the scene lists
// `color` (GL errors are Renderer_Create's check), and their deletion.
void Dyes_Build(Renderer* r, const SceneDesc& scene);
void Dyes_Destroy(Renderer* r);

// renderer_hud.cpp: the text's buffers and font (false: out of memory), and its pass.
bool Hud_Build(Renderer* r);
void Hud_Draw(Renderer* r, const char* text, int width, int height);

}  // namespace render_detail
}  // namespace shizuku
