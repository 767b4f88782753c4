// The containers (renderer_internal.h): every liquid body into one dynamic buffer, then the
// containers from the farthest to the nearest, each as glass back faces, the liquid (and its
// displaced surface, with the surface program), glass front faces and the rim.
#include <cmath>

#include "render_gles/renderer_internal.h"

namespace shizuku {
namespace render_detail {
namespace {

// Per-layer opacity of a glass drawn as two surfaces (its far and its near side) whose
// overall opacity should be `a`.
float LayerAlpha(float a) {
  return 1.0f - std::sqrt(1.0f - (a < 0.95f ? a : 0.95f));
}

}  // namespace

// Liquid bodies of every container, into one dynamic buffer (container frames).
void Containers_Upload(Renderer* r, const RenderFrame& f) {
  const RenderLayers& L = r->layers;
  uint32_t used = 0;
  for (int i = 0; i < f.container_count && i < r->container_count; ++i) {
    const RenderContainer& c = f.containers[i];
    r->liquid_first[i] = used;
    r->liquid_count[i] = r->surface_count[i] = 0;
    if (!L.liquid || !(c.volume_ml > 0)) continue;
    MeshVertex* out = r->liquid + used;
    const uint32_t room = kRenderLiquidVertices - used;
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
  }
  r->stats.liquid_vertices = used;
  if (used > 0) {
    glBindBuffer(GL_ARRAY_BUFFER, r->liquid_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(used * sizeof(MeshVertex)),
                    r->liquid);
  }
}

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
      // The body (walls and bottom; the flat top too without a surface), then the surface,
      // in the palette's colour or, with dyes, the colour of the container's mean mixture.
      const uint32_t body = r->liquid_count[i] - r->surface_count[i];
      float dyed[4];
      const float* liquid = r->palette.liquid[i];
      if (c.dyed) {
        const float mix[4] = {c.mix[0], c.mix[1], c.mix[2], r->palette.liquid[i][3]};
        Render_LiquidColour(mix, dyed);
        dyed[3] = r->palette.liquid[i][3];
        liquid = dyed;
      }
      UseLit(r, &r->pixel_lit);
      SetModel(r, model);
      BindMesh(r, r->liquid_vbo, r->liquid_first[i]);
      SetMaterial(r, liquid, liquid[3], kMatLiquid);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(body));
      ++r->stats.draw_calls;
      if (r->surface_count[i] > 0) {
        UseLit(r, &r->surface_lit);
        SetModel(r, model);
        // The sky this surface mirrors: where its level self would reflect the eye's ray
        // through its centre (that ray reflected about world up).
        const V3 ray = V3_Normalize(c.position + V3{0, c.level, 0} - eye);
        const V3 sky = V3_Normalize({ray.x, -ray.y, ray.z});
        glUniform4f(r->lit->sky, sky.x, sky.y, sky.z, kSurfaceSkyStrength);
        BindMesh(r, r->liquid_vbo, r->liquid_first[i]);
        SetMaterial(r, liquid, liquid[3], kMatSurface);
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(body),
                     static_cast<GLsizei>(r->surface_count[i]));
        ++r->stats.draw_calls;
      }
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
}

}  // namespace render_detail
}  // namespace shizuku
