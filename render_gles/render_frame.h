// From a World<R> to a RenderFrame: reads the core's state after a step (poses, levels,
// volumes, surfaces, dye grids, solutes and pH, rods, the envelope mesh) and converts it to
// float for drawing; every colour comes from render_dyes.h.
// Header-only because the world is a template over its scalar type; computes no physics.
#pragma once

#include <cmath>
#include <cstdint>

#include "render_gles/render_dyes.h"
#include "render_gles/renderer.h"
#include "shizuku/envelope.h"
#include "shizuku/metaballs.h"
#include "shizuku/world.h"

namespace shizuku {

/// Where the spilled puddle is drawn. The core only counts the spilled volume
/// (World::ground_ul); the puddle is centred on where falling liquid was seen reaching the
/// table: each increase of the spilled volume is credited to the lowest falling particle.
struct PuddleState {
  float ground_y;              ///< cm, the table top
  double x_sum, z_sum;         ///< cm x µL
  double weight;               ///< µL credited so far
  int64_t last_ground_ul;      ///< World::ground_ul at the last frame
  float default_x, default_z;  ///< cm, before any liquid was seen landing
};

inline void PuddleState_Init(PuddleState* p, const SceneDesc& scene) {
  *p = PuddleState{};
  p->ground_y = static_cast<float>(static_cast<double>(scene.ground_y.e6) / 1e6);
  if (scene.source_count > 0) {
    p->default_x = static_cast<float>(static_cast<double>(scene.sources[0].position.x.e6) / 1e6);
    p->default_z = static_cast<float>(static_cast<double>(scene.sources[0].position.z.e6) / 1e6);
  }
}

template <class R>
inline V3 Render_ToV3(Vec3<R> v) {
  return {static_cast<float>(ToDouble(v.x)), static_cast<float>(ToDouble(v.y)),
          static_cast<float>(ToDouble(v.z))};
}

/// SurfaceField::height_at for the core's WaveField<R>: WaveField_HeightAt, in float.
template <class R>
float Render_WaveHeightAt(const void* field, float x, float z) {
  const WaveField<R>& f = *static_cast<const WaveField<R>*>(field);
  return static_cast<float>(ToDouble(WaveField_HeightAt(f, Lit<R>(x), Lit<R>(z))));
}

/// Container i's surface as the renderer reads it: null field without `waves` or `vortex`;
/// no height function while the field is exactly level (asleep, or not built on any wet
/// cell), which then costs no samples.
template <class R>
SurfaceField Render_SurfaceOf(const World<R>& w, int i) {
  const WaveField<R>* f = w.surface(i);
  if (f == nullptr) return SurfaceField{nullptr, nullptr, 0};
  const bool level = f->asleep || f->wet_count == 0 || !(f->cell > R());
  return SurfaceField{f, level ? nullptr : &Render_WaveHeightAt<R>,
                      static_cast<float>(ToDouble(f->cell))};
}

/// Where RenderFrame_FromWorld keeps each container's dye grid as the renderer draws it
/// (RenderContainer::dye_absorbance points here), and the falling liquid's colours
/// (RenderFrame::falling_rgba points here): fixed size, owned by the caller and kept from
/// frame to frame, so that a grid is converted again only when its version changes.
/// About 580 KiB: keep it static or in a long-lived struct, not on a small stack.
struct RenderDyeGrids {
  float absorbance[kMaxContainers][kRenderDyeGridFloats];  ///< 1/cm, RenderContainer's layout
  const void* field[kMaxContainers];  ///< the core's DyeField<R> converted last (null: none)
  uint32_t version[kMaxContainers];   ///< its version then
  /// The falling liquid's mesh (at most kRenderEnvelopeMaxVertices vertices; a larger one
  /// is drawn in the mean mixture): each vertex's particle (MeshSources::slot), and the
  /// colour it is drawn in, RGBA8 (Render_FallingColours).
  uint16_t falling_slot[kRenderEnvelopeMaxVertices];
  uint8_t falling_rgba[kRenderEnvelopeMaxVertices * 4];
};

/// Each vertex's colour, RGBA8 into `rgba` (4 bytes a vertex, A = 255): its particle's 1-cm
/// transmittance from its own dye and solute amounts, volume and pH (World_PlaceTransmittance),
/// mapped as Render_LiquidColour maps the mean mixture. Vertices [0, droplet_first) of
/// `sources` are those of the pool `body` names (key particles or grains), the rest splash
/// droplets'. A particle's consecutive vertices take the colour computed for its first.
template <class R>
void Render_FallingColours(const World<R>& w, WorldPlace body, const MeshBuffer& mesh,
                           const MeshSources& sources, uint8_t* rgba) {
  uint32_t last_key = 0xffffffffu;  // the particle (pool bit 16, slot) coloured last
  uint8_t colour[4] = {255, 255, 255, 255};
  for (uint32_t k = 0; k < mesh.vertex_count; ++k) {
    const bool droplet = k >= sources.droplet_first;
    const uint16_t slot = sources.slot[k];
    const uint32_t key = (droplet ? 0x10000u : 0u) | slot;
    if (key != last_key) {
      last_key = key;
      double t[3];
      World_PlaceTransmittance(w, droplet ? WorldPlace::kDroplet : body, slot, t);
      const float mix[4] = {static_cast<float>(t[0]), static_cast<float>(t[1]),
                            static_cast<float>(t[2]), 1.0f};
      float out[4];
      Render_LiquidColour(mix, out);
      for (int c = 0; c < 3; ++c) colour[c] = static_cast<uint8_t>(out[c] * 255.0f + 0.5f);
    }
    for (int c = 0; c < 4; ++c) rgba[k * 4 + c] = colour[c];
  }
}

/// Container i's parts and flows (World::parts) into `rc`: none (part_count 0) for a convex
/// container. A flow is passed while it runs and its front has left the opening.
template <class R>
void Render_PartsOf(const World<R>& w, int i, RenderContainer* rc) {
  const ContainerParts<R>* ps = w.parts(i);
  rc->part_count = 0;
  if (ps == nullptr || ps->count < 2 || ps->count > kMaxParts) return;
  rc->part_count = ps->count;
  for (int k = 0; k < ps->count; ++k) {
    rc->parts[k].level = static_cast<float>(ToDouble(ps->part[k].level));
    rc->parts[k].volume_ml =
        static_cast<float>(static_cast<double>(ps->part[k].volume_ul) / 1000.0);
  }
  for (int j = 0; j + 1 < ps->count; ++j) {
    const PartFlow<R>& pf = ps->flow[j];
    RenderFlow& rf = rc->flows[j];
    rf = RenderFlow{};
    if (pf.kind == FlowKind::kNone || !(pf.reach > R()) || !(pf.radius > R())) continue;
    rf.wall = pf.kind == FlowKind::kWall;
    rf.start = Render_ToV3(pf.start);
    rf.direction = Render_ToV3(pf.direction);
    rf.reach = static_cast<float>(ToDouble(pf.reach));
    rf.radius = static_cast<float>(ToDouble(pf.radius));
  }
}

#ifdef SHIZUKU_HAVE_DYE_FIELD
static_assert(kRenderDyeGridMax == kDyeGridMax && kRenderDyeLayersMax == kDyeLayersMax,
              "the renderer's dye grids hold the core's largest");

/// Container i's dye grid (World::dye_field) into `rc`, converted into `grids` when its
/// version changed; none (rc->dye_absorbance null) without a field or with a size the
/// renderer does not hold.
template <class R>
void Render_DyeGridOf(const World<R>& w, int i, RenderDyeGrids* grids, RenderContainer* rc) {
  const DyeField<R>* f = w.dye_field(i);
  const DyeState* dyes = w.dyes();
  if (f == nullptr || dyes == nullptr || f->n < 1 || f->n > kRenderDyeGridMax || f->layers < 1 ||
      f->layers > kRenderDyeLayersMax || f->count != dyes->count) {
    grids->field[i] = nullptr;
    return;
  }
  if (grids->field[i] != f || grids->version[i] != f->version) {
    Dyes_GridAbsorbance(*dyes, f->c, f->wet, f->n, f->layers, grids->absorbance[i]);
    grids->field[i] = f;
    grids->version[i] = f->version;
  }
  rc->dye_absorbance = grids->absorbance[i];
  rc->dye_n = f->n;
  rc->dye_layers = f->layers;
  rc->dye_cell_x = static_cast<float>(ToDouble(f->cell_x));
  rc->dye_cell_z = static_cast<float>(ToDouble(f->cell_z));
  rc->dye_version = f->version;
}
#endif

/// The third way to draw falling liquid (docs/rendering.md "Marching cubes"): its knobs and
/// the scratch memory Metaballs_BuildMesh takes (Metaballs_ScratchBytes), kept by the caller;
/// the last mesh's figures are written back.
struct RenderMetaballs {
  MetaballDesc desc;
  void* scratch;
  size_t scratch_bytes;
  MetaballStats stats;  ///< filled by RenderFrame_FromWorld
};

/// Fills `f` from the world; builds the falling liquid's mesh into `envelope` (may be null:
/// none drawn): the envelope tubes of the key-particle model, or, for the conventional
/// model, a quad per particle facing `camera` (needed then). With `dye_grids` (kept by the
/// caller from frame to frame) each container's dye grid is passed too, so that its liquid
/// is drawn from it, and each falling particle's colour (its dyes and, with `chemistry`, its
/// indicators at its own pH), so that every stream and drop is drawn in its own mixture;
/// without, both in their mean mixtures. With `metaballs`, the falling liquid is instead the
/// metaballs' surface (of the balls metaballs->desc.sources names), in the mean mixture.
/// `hud` and `selected` are left as they were.
template <class R>
void RenderFrame_FromWorld(const World<R>& w, MeshBuffer* envelope, PuddleState* puddle,
                           RenderFrame* f, const Camera* camera = nullptr,
                           RenderDyeGrids* dye_grids = nullptr,
                           RenderMetaballs* metaballs = nullptr) {
  // With dyes or solutes every liquid is drawn in its own mixture's colour.
  const bool coloured = w.dyes() != nullptr || w.solutes() != nullptr;
  f->container_count = w.container_count();
  for (int i = 0; i < w.container_count(); ++i) {
    const ContainerState<R>& c = w.container(i);
    RenderContainer& rc = f->containers[i];
    rc.position = Render_ToV3(c.pose.position);
    rc.axis_x = Render_ToV3(c.rotation.c0);
    rc.axis_y = Render_ToV3(c.rotation.c1);
    rc.axis_z = Render_ToV3(c.rotation.c2);
    rc.up_local = Render_ToV3(c.up_local);
    rc.level = static_cast<float>(ToDouble(c.level));
    rc.volume_ml = static_cast<float>(static_cast<double>(c.volume_ul) / 1000.0);
    rc.surface = Render_SurfaceOf(w, i);
    rc.dyed = coloured;
    rc.mix[0] = rc.mix[1] = rc.mix[2] = 1.0f;
    rc.indicator_absorbance[0] = rc.indicator_absorbance[1] = rc.indicator_absorbance[2] = 0;
    if (coloured) {
      double rgb[3], a[3];
      World_PlaceTransmittance(w, WorldPlace::kContainer, i, rgb);
      World_IndicatorAbsorbance(w, WorldPlace::kContainer, i, a);
      for (int k = 0; k < 3; ++k) {
        rc.mix[k] = static_cast<float>(rgb[k]);
        rc.indicator_absorbance[k] = static_cast<float>(a[k]);
      }
    }
    rc.dye_absorbance = nullptr;
    rc.dye_n = rc.dye_layers = 0;
    rc.dye_cell_x = rc.dye_cell_z = 0;
    rc.dye_version = 0;
    Render_PartsOf(w, i, &rc);
#ifdef SHIZUKU_HAVE_DYE_FIELD
    if (dye_grids != nullptr) Render_DyeGridOf(w, i, dye_grids, &rc);
#else
    (void)dye_grids;
#endif
  }
  // With dyes or solutes, the colour of all that is in the air: the falling liquid's colour
  // when the frame has no colour per particle (below). Each place's absorbance (its dyes, its
  // indicators at its own pH) weighted by its volume: for the dyes that is the mixture's
  // (absorbance is linear in the amounts), and no pH is solved here.
  f->falling_dyed = false;
  if (coloured) {
    double sum[3] = {0, 0, 0};
    int64_t volume = 0;
    auto add = [&](WorldPlace place, const auto& pool) {
      for (uint16_t s = 1; s <= pool.capacity(); ++s) {
        if (!pool.AliveAt(s)) continue;
        const double v = static_cast<double>(pool.At(s).volume_ul);
        double a[3] = {0, 0, 0};
        World_AddPlaceAbsorbance(w, place, s, a);
        for (int k = 0; k < 3; ++k) sum[k] += v * a[k];
        volume += pool.At(s).volume_ul;
      }
    };
    add(WorldPlace::kParticle, w.particles());
    add(WorldPlace::kDroplet, w.droplets());
    add(WorldPlace::kGrain, w.grains());
    if (volume > 0) {
      double a[3], rgb[3];
      for (int k = 0; k < 3; ++k) a[k] = sum[k] / static_cast<double>(volume);
      Absorbance_Transmittance(a, rgb);
      f->falling_dyed = true;
      for (int k = 0; k < 3; ++k) f->falling_mix[k] = static_cast<float>(rgb[k]);
    }
  }
  f->rod_count = w.rod_count();
  for (int i = 0; i < w.rod_count(); ++i) {
    const RodState<R>& rod = w.rod(i);
    f->rods[i] = {Render_ToV3(rod.pose.position), Render_ToV3(rod.rotation.c0),
                  Render_ToV3(rod.rotation.c1), Render_ToV3(rod.rotation.c2)};
  }
  f->source_count = w.source_count();
  for (int i = 0; i < w.source_count(); ++i) f->source_open[i] = w.source(i).is_open;
  const int64_t ground = w.ground_ul();
  // With dyes or solutes, the spilled liquid's own mixture (the ground holds its dye and
  // solute amounts, and the core its pH).
  f->puddle_dyed = false;
  if (coloured && ground > 0) {
    double rgb[3];
    World_GroundTransmittance(w, rgb);
    f->puddle_dyed = true;
    for (int k = 0; k < 3; ++k) f->puddle_mix[k] = static_cast<float>(rgb[k]);
  }
  if (puddle != nullptr) {
    if (ground > puddle->last_ground_ul) {
      const Pool<KeyParticle<R>>& pool = w.particles();
      float best = 1e30f, bx = 0, bz = 0;
      for (uint16_t s = 1; s <= pool.capacity(); ++s) {
        if (!pool.AliveAt(s)) continue;
        const V3 p = Render_ToV3(pool.At(s).position);
        if (p.y < best) best = p.y, bx = p.x, bz = p.z;
      }
      if (best < puddle->ground_y + 3.0f) {
        const double dv = static_cast<double>(ground - puddle->last_ground_ul);
        puddle->x_sum += bx * dv;
        puddle->z_sum += bz * dv;
        puddle->weight += dv;
      }
    }
    puddle->last_ground_ul = ground;
    f->puddle_x =
        puddle->weight > 0 ? static_cast<float>(puddle->x_sum / puddle->weight) : puddle->default_x;
    f->puddle_z =
        puddle->weight > 0 ? static_cast<float>(puddle->z_sum / puddle->weight) : puddle->default_z;
  }
  f->ground_ml = static_cast<float>(static_cast<double>(ground) / 1000.0);
  f->conventional = w.model() == ModelKind::kConventional;
  // With dyes or solutes and a store for them, which particle each vertex is, then its colour.
  f->falling_rgba = nullptr;
  MeshSources sources{dye_grids != nullptr ? dye_grids->falling_slot : nullptr, 0};
  MeshSources* per_particle = coloured && dye_grids != nullptr && envelope != nullptr &&
                                      envelope->vertex_capacity <= kRenderEnvelopeMaxVertices
                                  ? &sources
                                  : nullptr;
  if (envelope != nullptr && metaballs != nullptr) {
    metaballs->stats = Metaballs_BuildMesh(w, metaballs->desc, metaballs->scratch,
                                           metaballs->scratch_bytes, envelope);
    f->conventional = false;  // a closed, lit surface like the envelope's
    per_particle = nullptr;   // drawn in the mean mixture
  } else if (envelope != nullptr && !f->conventional) {
    Envelope_BuildMesh(w, envelope, true, per_particle);
  } else if (envelope != nullptr && f->conventional) {
    envelope->vertex_count = envelope->index_count = 0;
    if (camera != nullptr) {
      // Each particle as a quad of its own sphere's size (volume 1000 / N µL), a little larger
      // so that neighbours overlap into a stream.
      const Pool<Grain<R>>& grains = w.grains();
      float half = 0.1f;
      for (uint16_t s = 1; s <= grains.capacity(); ++s) {
        if (!grains.AliveAt(s)) continue;
        const double cm3 = static_cast<double>(grains.At(s).volume_ul) / 1000.0;
        half = static_cast<float>(1.3 * std::cbrt(3.0 * cm3 / (4.0 * 3.14159265358979)));
        break;
      }
      const V3 fwd = V3_Normalize(camera->target - camera->eye);
      const V3 right = V3_Normalize(V3_Cross(fwd, camera->up));
      const V3 up = V3_Cross(right, fwd);
      const float r3[3] = {right.x, right.y, right.z}, u3[3] = {up.x, up.y, up.z};
      Conventional_BuildQuads(w, r3, u3, half, envelope, per_particle);
    } else {
      per_particle = nullptr;  // no quads, no sources
    }
  }
  if (per_particle != nullptr && envelope->vertex_count > 0) {
    Render_FallingColours(w, f->conventional ? WorldPlace::kGrain : WorldPlace::kParticle,
                          *envelope, sources, dye_grids->falling_rgba);
    f->falling_rgba = dye_grids->falling_rgba;
  }
  f->envelope = envelope;
}

}  // namespace shizuku
