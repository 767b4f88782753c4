// The containers (renderer_internal.h): every liquid body into one dynamic buffer (and the
// dye grids that changed into their textures), then the containers from the farthest to the
// nearest, each as glass back faces, the liquid (and its displaced surface, with the surface
// program), glass front faces and the rim.
#include <cmath>
#include <cstring>

#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace render_detail {
namespace {

// Per-layer opacity of a glass drawn as two surfaces (its far and its near side) whose
// overall opacity should be `a`.
float LayerAlpha(float a) {
  return 1.0f - std::sqrt(1.0f - (a < 0.95f ? a : 0.95f));
}

// Whether container i's liquid is drawn from its dye grid: the frame has one of a size the
// texture holds, and the renderer made the container's texture (the scene lists `color`).
bool HasDyeGrid(const Renderer* r, const RenderContainer& c, int i) {
  return c.dye_absorbance != nullptr && r->dye_texture[i] != 0 && c.dye_n >= 1 &&
         c.dye_n <= kRenderDyeGridMax && c.dye_layers >= 1 && c.dye_layers <= kRenderDyeLayersMax;
}

// Container i's grid into its texture when it is not what the texture holds: n x n*layers
// texels, texel = A / kRenderDyeAbsorbanceMax in 8 bits (alpha unused).
void UploadDyeGrid(Renderer* r, const RenderContainer& c, int i) {
  if (r->dye_loaded[i] && r->dye_version[i] == c.dye_version && r->dye_n[i] == c.dye_n &&
      r->dye_layers[i] == c.dye_layers) {
    return;
  }
  const int texels = c.dye_n * c.dye_n * c.dye_layers;
  for (int k = 0; k < texels; ++k) {
    for (int ch = 0; ch < 3; ++ch) {
      const float v = c.dye_absorbance[k * 3 + ch] * (255.0f / kRenderDyeAbsorbanceMax);
      r->dye_texels[k * 4 + ch] = static_cast<uint8_t>(v <= 0 ? 0 : v >= 255 ? 255 : v + 0.5f);
    }
    r->dye_texels[k * 4 + 3] = 255;
  }
  glBindTexture(GL_TEXTURE_2D, r->dye_texture[i]);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, c.dye_n, c.dye_n * c.dye_layers, GL_RGBA,
                  GL_UNSIGNED_BYTE, r->dye_texels);
  r->dye_loaded[i] = true;
  r->dye_version[i] = c.dye_version;
  r->dye_n[i] = c.dye_n;
  r->dye_layers[i] = c.dye_layers;
  ++r->stats.texture_uploads;
}

// The inner radius of a solid of revolution at local height y (its profile, linearly).
float RadiusAt(const ContainerGeom& g, float y) {
  if (g.count <= 0) return 0;
  if (y <= g.y[0]) return g.r[0];
  for (int k = 1; k < g.count; ++k) {
    if (y <= g.y[k]) {
      const float span = g.y[k] - g.y[k - 1];
      const float t = span > 0 ? (y - g.y[k - 1]) / span : 1.0f;
      return g.r[k - 1] + (g.r[k] - g.r[k - 1]) * t;
    }
  }
  return g.r[g.count - 1];
}

// The dye program's uniforms for container i (in use: r->lit): the texture, its mapping from
// local x, z and depth, and what the fragment shader's path estimate needs (the eye in the
// container's frame, world up and the level, the inner shape and the bottom).
void SetDyeUniforms(Renderer* r, const RenderContainer& c, int i, V3 eye) {
  const DyeUniforms& u = r->lit->dye;
  const ContainerGeom& g = r->containers[i].geom;
  const float w = static_cast<float>(kDyeTextureWidth), h = static_cast<float>(kDyeTextureHeight);
  const float n = static_cast<float>(c.dye_n);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, r->dye_texture[i]);
  glUniform1i(u.texture, 0);
  const float cx = c.dye_cell_x > 1e-4f ? c.dye_cell_x : 1e-4f;
  const float cz = c.dye_cell_z > 1e-4f ? c.dye_cell_z : 1e-4f;
  glUniform4f(u.map, 1.0f / (cx * w), 1.0f / (cz * h), 0.5f * n / w, 0.5f * n / h);
  glUniform4f(u.clamp, 0.5f / w, (n - 0.5f) / w, 0.5f / h, (n - 0.5f) / h);
  glUniform2f(u.layers, static_cast<float>(c.dye_layers), n / h);
  const V3 e = eye - c.position;
  glUniform3f(u.eye, V3_Dot(e, c.axis_x), V3_Dot(e, c.axis_y), V3_Dot(e, c.axis_z));
  glUniform4f(u.up, c.up_local.x, c.up_local.y, c.up_local.z, c.level);
  glUniform3f(u.extra, c.indicator_absorbance[0], c.indicator_absorbance[1],
              c.indicator_absorbance[2]);
  const float bottom = -g.half_height;
  if (g.shape == Shape::kBox) {
    glUniform4f(u.shape, 1, g.half.x, g.half.z, bottom);
  } else {
    // A round container is taken as a cylinder of its radius halfway up the liquid (on the
    // axis; the level plane meets the axis at level / up.y).
    const float up_y = c.up_local.y > 0.05f ? c.up_local.y : 0.05f;
    float top = c.level / up_y;
    top = top < bottom ? bottom : top > g.half_height ? g.half_height : top;
    glUniform4f(u.shape, 0, RadiusAt(g, 0.5f * (bottom + top)), 0, bottom);
  }
}

// A concave container's liquid (render_parts.h): each part's solid below its own level, then
// the flows between them as tubes, into `out`; all of it the body (no displaced surface).
// False when `room` was too small (nothing is drawn then).
bool UploadParts(Renderer* r, const RenderContainer& c, int i, MeshVertex* out, uint32_t room,
                 uint32_t* written) {
  uint32_t used = 0;
  for (int k = 0; k < c.part_count; ++k) {
    if (!(c.parts[k].volume_ml > 0)) continue;
    const LiquidClipInfo info = Liquid_Clip(*r->part_solid[i][k], c.up_local, c.parts[k].level,
                                            &r->clip_scratch, out + used, room - used);
    if (info.overflow) return false;
    // Below where its liquid meets a neighbour's through an opening, the opening's disc is
    // inside the liquid: not drawn (from either side).
    uint32_t n = info.vertices;
    for (int side = 0; side < 2; ++side) {
      const int other = side == 0 ? k - 1 : k + 1;
      if (other < 0 || other >= c.part_count || !(c.parts[other].volume_ml > 0)) continue;
      const float meet = std::fmin(c.parts[k].level, c.parts[other].level);
      n = Liquid_DropOpening(out + used, n, room - used, r->part_y[i][side == 0 ? k : k + 1],
                             c.up_local, meet);
    }
    used += n;
  }
  for (int j = 0; j + 1 < c.part_count; ++j) {
    const RenderFlow& flow = c.flows[j];
    if (!(flow.reach > 0)) continue;
    const uint32_t v = Geom_FlowTube(flow, kRenderFlowSectors, out + used, room - used);
    if (v == 0) return false;
    used += v;
  }
  *written = used;
  return true;
}

}  // namespace

void Dyes_Build(Renderer* r, const SceneDesc& scene) {
  if ((scene.features & kFeatureColor) == 0) return;
  memset(r->dye_texels, 0, sizeof r->dye_texels);
  for (int i = 0; i < scene.container_count; ++i) {
    glGenTextures(1, &r->dye_texture[i]);
    glBindTexture(GL_TEXTURE_2D, r->dye_texture[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kDyeTextureWidth, kDyeTextureHeight, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, r->dye_texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
}

void Dyes_Destroy(Renderer* r) {
  for (GLuint& t : r->dye_texture) {
    if (t != 0) glDeleteTextures(1, &t);
    t = 0;
  }
}

// Liquid bodies of every container, into one dynamic buffer (container frames).
void Containers_Upload(Renderer* r, const RenderFrame& f) {
  const RenderLayers& L = r->layers;
  uint32_t used = 0;
  for (int i = 0; i < f.container_count && i < r->container_count; ++i) {
    const RenderContainer& c = f.containers[i];
    r->liquid_first[i] = used;
    r->liquid_count[i] = r->surface_count[i] = 0;
    r->dye_drawn[i] = false;
    if (!L.liquid) continue;
    MeshVertex* out = r->liquid + used;
    const uint32_t room = kRenderLiquidVertices - used;
    if (c.part_count > 1 && c.part_count == r->part_count[i]) {
      // Each part's liquid and the flows, in the mixture's colour (a dye grid's path
      // estimate assumes one pool under one level: not used here).
      uint32_t written = 0;
      if (!UploadParts(r, c, i, out, room, &written)) {
        ++r->stats.liquid_overflow;
        continue;
      }
      r->liquid_count[i] = written;
      used += written;
      continue;
    }
    if (!(c.volume_ml > 0)) continue;
    LiquidClipInfo info;
    if (c.surface.field != nullptr) {
      const SurfaceParams p =
          SurfaceParams_For(c.surface, c.position, c.axis_x, c.axis_y, c.axis_z);
      info = Liquid_ClipSurface(r->solids[i], c.up_local, c.level, p, &r->clip_scratch,
                                &r->surface_scratch, out, room);
      r->surface_count[i] = info.vertices - info.cap_first;
    } else {
      info = Liquid_Clip(r->solids[i], c.up_local, c.level, &r->clip_scratch, out, room);
    }
    if (info.overflow) {
      ++r->stats.liquid_overflow;
      r->surface_count[i] = 0;
      continue;
    }
    r->liquid_count[i] = info.vertices;
    r->stats.surface_vertices += r->surface_count[i];
    used += info.vertices;
    if (HasDyeGrid(r, c, i)) {
      UploadDyeGrid(r, c, i);
      r->dye_drawn[i] = true;
      ++r->stats.dye_grids_drawn;
    }
  }
  r->stats.liquid_vertices = used;
  if (used > 0) {
    glBindBuffer(GL_ARRAY_BUFFER, r->liquid_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(used * sizeof(MeshVertex)),
                    r->liquid);
  }
}

namespace {

// Container i's glass seen from inside: its back faces (the far side), not writing depth.
void DrawGlassBack(Renderer* r, int i, const M4& model, const float* glass, float layer) {
  BeginPass(r, RenderPass::kGlassBack);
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

// Container i's glass front faces (its near side) and the rim, not writing depth.
void DrawGlassFront(Renderer* r, const RenderFrame& f, int i, const M4& model, const float* glass,
                    float layer) {
  const float highlight[4] = {1.0f, 0.85f, 0.25f, 1};
  const float white[4] = {0.95f, 0.97f, 1.0f, 1};
  BeginPass(r, RenderPass::kGlassFront);
  UseLit(r, &r->vertex_lit);
  SetModel(r, model);
  glDepthMask(GL_FALSE);
  SetMaterial(r, glass, layer, kMatGlass);
  DrawPart(r, r->containers[i].outer);
  SetMaterial(r, i == f.selected ? highlight : white, i == f.selected ? 0.9f : 0.55f, kMatRim);
  DrawPart(r, r->containers[i].rim);
  glDepthMask(GL_TRUE);
}

// Container i's liquid: the body (walls and bottom; the flat top too without a surface), then
// the displaced surface, in the palette's colour or, with dyes, the colour of the container's
// mean mixture (with a dye grid the texture's; the alpha stays the palette's). Depth written.
void DrawLiquid(Renderer* r, const RenderContainer& c, int i, const M4& model, V3 eye) {
  BeginPass(r, RenderPass::kLiquid);
  const uint32_t body = r->liquid_count[i] - r->surface_count[i];
  float dyed[4];
  const float* liquid = r->palette.liquid[i];
  if (c.dyed) {
    const float mix[4] = {c.mix[0], c.mix[1], c.mix[2], r->palette.liquid[i][3]};
    Render_LiquidColour(mix, dyed);
    dyed[3] = r->palette.liquid[i][3];
    liquid = dyed;
  }
  const bool grid = r->dye_drawn[i];
  UseLit(r, grid ? &r->pixel_dyed : &r->pixel_lit);
  SetModel(r, model);
  if (grid) SetDyeUniforms(r, c, i, eye);
  BindMesh(r, r->liquid_vbo, r->liquid_first[i]);
  SetMaterial(r, liquid, liquid[3], kMatLiquid);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(body));
  ++r->stats.draw_calls;
  if (r->surface_count[i] == 0) return;
  UseLit(r, grid ? &r->surface_dyed : &r->surface_lit);
  SetModel(r, model);
  if (grid) SetDyeUniforms(r, c, i, eye);
  // The sky this surface mirrors: where its level self would reflect the eye's ray through
  // its centre (that ray reflected about world up).
  const V3 ray = V3_Normalize(c.position + V3{0, c.level, 0} - eye);
  const V3 sky = V3_Normalize({ray.x, -ray.y, ray.z});
  glUniform4f(r->lit->sky, sky.x, sky.y, sky.z, kSurfaceSkyStrength);
  BindMesh(r, r->liquid_vbo, r->liquid_first[i]);
  SetMaterial(r, liquid, liquid[3], kMatSurface);
  glDrawArrays(GL_TRIANGLES, static_cast<GLint>(body), static_cast<GLsizei>(r->surface_count[i]));
  ++r->stats.draw_calls;
}

}  // namespace

void Containers_Draw(Renderer* r, const RenderFrame& f, V3 eye, V3 forward) {
  const RenderLayers& L = r->layers;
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
  // Each container: glass back faces (its far side), the liquid, glass front faces (its near
  // side) and the rim. Only the glass's outer surface is drawn: the wall's thickness shows at
  // the rim, and half the layers keep a software rasteriser fast. With glass_after_liquid (the
  // default) the liquid comes first: its depth then hides the back faces behind it, which are
  // then not shaded.
  for (int oi = 0; oi < n; ++oi) {
    const int i = order[oi];
    const RenderContainer& c = f.containers[i];
    const M4 model = ContainerModel(c);
    // Glass is drawn paler and thinner than its colour, so that it never looks like liquid.
    const float* tint = r->palette.glass[i];
    const float glass[4] = {0.55f + 0.45f * tint[0], 0.55f + 0.45f * tint[1],
                            0.55f + 0.45f * tint[2], 1};
    const float layer = LayerAlpha(tint[3] * 0.6f);
    const bool liquid = r->liquid_count[i] > 0;
    if (L.glass_after_liquid) {
      if (liquid) DrawLiquid(r, c, i, model, eye);
      if (L.glass) DrawGlassBack(r, i, model, glass, layer);
    } else {
      if (L.glass) DrawGlassBack(r, i, model, glass, layer);
      if (liquid) DrawLiquid(r, c, i, model, eye);
    }
    if (L.glass) DrawGlassFront(r, f, i, model, glass, layer);
  }
}

}  // namespace render_detail
}  // namespace shizuku
