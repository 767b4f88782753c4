// A splash group drawn as its droplets (splash_groups.h): each droplet still in the air is an
// octahedron about its place, a pure function of the group's record, its control particle
// and the droplet's index. The cheapest closed shape with a face on every side: no
// normalising, six vertices and eight triangles, against a plain droplet's A + 2 and 2 A.
#include "shizuku/envelope.h"
#include "shizuku/splash_groups.h"

namespace shizuku {
namespace {

inline float AsFloat(Fixed v) {
  return v.ToFloat();
}
inline float AsFloat(float v) {
  return v;
}
inline float AsFloat(double v) {
  return static_cast<float>(v);
}

}  // namespace

template <class R>
bool Envelope_AddSplashGroup(const World<R>& w, uint16_t slot, MeshBuffer* mesh,
                             MeshSources* sources) {
  const SplashGroup<R>* g = w.splash_group(slot);
  if (g == nullptr) return false;
  const int corners = w.params().corners;
  const uint16_t absorbed = w.droplets().At(slot).absorbed;
  // Droplet k flies while its ring corner (from its angle) has not landed.
  auto corner_of = [corners](Angle turn) { return SplashGroup_CornerAt(turn, corners); };
  // Room for every droplet of the group (the common case: one pass), else for those flying.
  uint32_t room = static_cast<uint32_t>(g->count);
  const uint32_t base = mesh->vertex_count;
  auto fits = [&](uint32_t n) {
    return base + 6u * n <= mesh->vertex_capacity && base + 6u * n <= 65536 &&
           mesh->index_count + 24u * n <= mesh->index_capacity;
  };
  if (!fits(room)) {
    room = 0;
    for (int k = 0; k < g->count; ++k) {
      room += ((absorbed >> corner_of(SplashGroup_Angle(*g, k))) & 1u) == 0 ? 1u : 0u;
    }
    if (!fits(room)) {
      ++mesh->segments_dropped;
      return true;
    }
  }
  // The octahedron holds a droplet's share: (4/3) a^3 = V.
  const int32_t share = g->launch_ul / (g->count > 0 ? g->count : 1);
  const float a = AsFloat(Cbrt(FromRatio<R>(3 * static_cast<int64_t>(share), 4000)));
  static constexpr float kAxes[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  // Where SplashGroup_Droplet places each droplet, in float (the mesh's own floats): the
  // group's spread and record once, then per droplet its offset from its seeds.
  const KeyParticle<R>& p = w.droplets().At(slot);
  const float spread = AsFloat(SplashGroup_Spread(*g, p.age, w.step_hz()));
  const float px = AsFloat(p.position.x), py = AsFloat(p.position.y), pz = AsFloat(p.position.z);
  const float long_r = AsFloat(g->long_radius) * spread,
              short_r = AsFloat(g->short_radius) * spread;
  const float ax = AsFloat(g->axis_x), az = AsFloat(g->axis_z);
  const float rise = AsFloat(g->height) * 0.9f * spread;
  const float unit = 1.0f / 16777216.0f;  // 2^-24
  MeshVertex* v = mesh->vertices + base;
  uint16_t* idx = mesh->indices + mesh->index_count;
  uint32_t at = base;
  for (int k = 0; k < g->count; ++k) {
    const Angle turn = SplashGroup_Angle(*g, k);
    if (((absorbed >> corner_of(turn)) & 1u) != 0) continue;
    const float radial =
        __builtin_sqrtf(static_cast<float>(SplashGroup_Random(g->seed, k, 0) >> 8) * unit);
    const float up = static_cast<float>(SplashGroup_Random(g->seed, k, 2) >> 8) * unit;
    const float along = long_r * radial * Cos<float>(turn),
                across = short_r * radial * Sin<float>(turn);
    const float cx = px + ax * along - az * across, cy = py + rise * (up - 0.5f),
                cz = pz + az * along + ax * across;
    for (int e = 0; e < 6; ++e, ++v) {
      v->position[0] = cx + a * kAxes[e][0];
      v->position[1] = cy + a * kAxes[e][1];
      v->position[2] = cz + a * kAxes[e][2];
      for (int q = 0; q < 3; ++q) v->normal[q] = kAxes[e][q];
    }
    // One face an octant: (x, y, z) counter-clockwise from outside when the octant's signs
    // multiply to +1, (x, z, y) otherwise.
    for (int o = 0; o < 8; ++o) {
      const uint32_t x = at + ((o & 1) != 0 ? 1u : 0u), y = at + 2u + ((o & 2) != 0 ? 1u : 0u),
                     z = at + 4u + ((o & 4) != 0 ? 1u : 0u);
      const bool even = (((o & 1) + ((o >> 1) & 1) + ((o >> 2) & 1)) & 1) == 0;
      *idx++ = static_cast<uint16_t>(x);
      *idx++ = static_cast<uint16_t>(even ? y : z);
      *idx++ = static_cast<uint16_t>(even ? z : y);
    }
    at += 6;
  }
  const uint32_t nv = at - base, flying = nv / 6u;
  if (sources != nullptr && sources->slot != nullptr) {
    for (uint32_t k = base; k < base + nv; ++k) sources->slot[k] = slot;
  }
  mesh->vertex_count = base + nv;
  mesh->index_count += 24u * flying;
  mesh->droplets_drawn += flying;
  return true;
}

#define SHIZUKU_X(R) \
  template bool Envelope_AddSplashGroup(const World<R>&, uint16_t, MeshBuffer*, MeshSources*);
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

}  // namespace shizuku
