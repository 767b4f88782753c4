// Making and freeing a renderer (renderer.h): the programs, the scene's fixed geometry in
// one static buffer pair, and the per-frame buffers, all sized once.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>

#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace {

using render_detail::ContainerParts;
using render_detail::Dyes_Build;
using render_detail::Dyes_Destroy;
using render_detail::E6;
using render_detail::Hud_Build;
using render_detail::kRodSectors;
using render_detail::kStaticIndices;
using render_detail::kStaticVertices;
using render_detail::kTableBelowGround;
using render_detail::kTapArm;
using render_detail::kTapRadius;
using render_detail::kTapRise;
using render_detail::Part;
using render_detail::Programs_Build;
using render_detail::Programs_Destroy;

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

// With surface waves, a box's walls are drawn in columns about 1.5 wave cells wide (the
// core's grid spans the box's larger half side twice; each column's diagonal is cut too,
// so the surface meets the wall about every 3/4 cell); 0 (six faces, as without waves)
// otherwise.
float BoxColumn(const SceneDesc& scene, const ContainerGeom& g) {
  if (g.shape != Shape::kBox || (scene.features & (kFeatureWaves | kFeatureVortex)) == 0) return 0;
  const int n = scene.wave_grid > 0 ? scene.wave_grid : kWaveGridDefault;
  const float reach = std::fmax(g.half.x, g.half.z);
  return std::fmax(1.5f * 2 * reach / static_cast<float>(n), 0.1f);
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
    LiquidSolid_Build(cp.geom, kRenderSectors, &r->solids[i], BoxColumn(scene, cp.geom));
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
  // Rods: a cylinder each, in the rod's frame (its axis along +y about its centre).
  r->rod_count = scene.rod_count;
  for (int i = 0; i < scene.rod_count; ++i) {
    const RodDesc& d = scene.rods[i];
    r->rod_half[i] = E6(d.length) * 0.5f;
    r->rod_radius[i] = E6(d.radius);
    GeomBuilder b = StaticBuilder(r, &vu, &iu);
    Geom_Cylinder({0, -r->rod_half[i], 0}, {0, r->rod_half[i], 0}, r->rod_radius[i], kRodSectors,
                  &b);
    r->rods[i] = Finish(b, &vu, &iu);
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

// Each concave container's parts, a solid each (render_parts.h). False: out of memory.
bool BuildParts(Renderer* r, const SceneDesc& scene) {
  ContainerGeom parts[kMaxParts];
  int total = 0;
  for (int i = 0; i < scene.container_count; ++i) {
    r->part_count[i] = ContainerGeom_Parts(scene.containers[i], r->containers[i].geom, parts);
    if (r->part_count[i] > 1) total += r->part_count[i];
  }
  if (total == 0) return true;
  r->part_solids = new (std::nothrow) LiquidSolid[total];
  if (r->part_solids == nullptr) return false;
  int used = 0;
  for (int i = 0; i < scene.container_count; ++i) {
    if (r->part_count[i] <= 1) continue;
    ContainerGeom_Parts(scene.containers[i], r->containers[i].geom, parts);
    for (int k = 0; k < r->part_count[i]; ++k) {
      r->part_solid[i][k] = &r->part_solids[used++];
      LiquidSolid_Build(parts[k], kRenderSectors, r->part_solid[i][k]);
      r->part_y[i][k] = parts[k].y[0];
      r->part_y[i][k + 1] = parts[k].y[parts[k].count - 1];
    }
  }
  return true;
}

// The per-frame buffers (the falling liquid, with `color` its vertex colours too, the liquid
// bodies) and the text's. False: out of memory.
bool BuildDynamic(Renderer* r, const SceneDesc& scene) {
  glGenBuffers(1, &r->envelope_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->envelope_vbo);
  glBufferData(GL_ARRAY_BUFFER, r->envelope_vertices * sizeof(MeshVertex), nullptr,
               GL_DYNAMIC_DRAW);
  if ((scene.features & kFeatureColor) != 0) {
    glGenBuffers(1, &r->envelope_rgb_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->envelope_rgb_vbo);
    glBufferData(GL_ARRAY_BUFFER, r->envelope_vertices * 4, nullptr, GL_DYNAMIC_DRAW);
  }
  glGenBuffers(1, &r->envelope_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->envelope_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, r->envelope_indices * sizeof(uint16_t), nullptr,
               GL_DYNAMIC_DRAW);
  glGenBuffers(1, &r->liquid_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, r->liquid_vbo);
  glBufferData(GL_ARRAY_BUFFER, kRenderLiquidVertices * sizeof(MeshVertex), nullptr,
               GL_DYNAMIC_DRAW);
  return Hud_Build(r);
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
  if (!Programs_Build(r, error, error_size)) {
    Renderer_Destroy(r);
    return nullptr;
  }
  BuildStatic(r, scene);
  Dyes_Build(r, scene);
  if (!BuildParts(r, scene) || !BuildDynamic(r, scene)) {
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
  const GLuint buffers[8] = {r->static_vbo,       r->static_ibo, r->envelope_vbo, r->envelope_ibo,
                             r->envelope_rgb_vbo, r->liquid_vbo, r->text_vbo,     r->text_ibo};
  for (GLuint b : buffers) {
    if (b != 0) glDeleteBuffers(1, &b);
  }
  if (r->font_texture != 0) glDeleteTextures(1, &r->font_texture);
  Dyes_Destroy(r);
  Programs_Destroy(r);
  delete[] r->envelope_cpu;
  delete[] r->envelope_cpu_indices;
  delete[] r->part_solids;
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
void Renderer_SetPassHook(Renderer* r, RenderPassHook hook, void* user) {
  r->pass_hook = hook;
  r->pass_user = user;
}

const char* RenderPass_Name(RenderPass p) {
  static const char* const kNames[] = {"clear",  "table",       "taps",   "rods",
                                       "puddle", "falling",     "upload", "glass back",
                                       "liquid", "glass front", "hud",    "end"};
  const int i = static_cast<int>(p);
  return i >= 0 && i <= kRenderPassCount ? kNames[i] : "?";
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

}  // namespace shizuku
