// A splash group drawn as its droplets (splash_groups.h): each droplet still in the air is an
// octahedron about its place, a pure function of the group's record, its control particle
// and the droplet's index. The cheapest closed shape with a face on every side: no
// normalising, six vertices and eight triangles, against a plain droplet's A + 2 and 2 A.
#include "shizuku/envelope.h"
#include "shizuku/splash_groups.h"

namespace shizuku {
namespace {

// The octahedron's faces over its vertices +x, -x, +y, -y, +z, -z: one face an octant o (bit 0:
// -x, bit 1: -y, bit 2: -z), (x, y, z) counter-clockwise from outside when the octant's signs
// multiply to +1, (x, z, y) otherwise.
struct OctahedronFaces {
  uint8_t index[24];
};
constexpr OctahedronFaces MakeOctahedronFaces() {
  OctahedronFaces f{};
  for (int o = 0; o < 8; ++o) {
    const int x = (o & 1) != 0 ? 1 : 0, y = 2 + ((o & 2) != 0 ? 1 : 0),
              z = 4 + ((o & 4) != 0 ? 1 : 0);
    const bool even = (((o & 1) + ((o >> 1) & 1) + ((o >> 2) & 1)) & 1) == 0;
    f.index[3 * o] = static_cast<uint8_t>(x);
    f.index[3 * o + 1] = static_cast<uint8_t>(even ? y : z);
    f.index[3 * o + 2] = static_cast<uint8_t>(even ? z : y);
  }
  return f;
}
constexpr OctahedronFaces kOctahedronFaces = MakeOctahedronFaces();

// cos and sin of a binary angle in float, for drawing (the core's Sin and Cos are double
// polynomials of degree 15, for the model): the nearest quarter turn exactly in integers,
// then Taylor polynomials on [-pi/4, pi/4] to float's precision (|error| < 2e-7).
inline void CosSinTurn(uint32_t turn, float* c, float* s) {
  const uint32_t q = ((turn + (1u << 29)) >> 30) & 3u;
  const float x = static_cast<float>(static_cast<int32_t>(turn - (q << 30))) *
                  (6.28318530717958647692f / 4294967296.0f);
  const float x2 = x * x;
  const float sn = x * (1.0f + x2 * (-1.0f / 6 + x2 * (1.0f / 120 + x2 * (-1.0f / 5040))));
  const float cs =
      1.0f + x2 * (-0.5f + x2 * (1.0f / 24 + x2 * (-1.0f / 720 + x2 * (1.0f / 40320))));
  switch (q) {
    case 0:
      *c = cs, *s = sn;
      break;
    case 1:
      *c = -sn, *s = cs;
      break;
    case 2:
      *c = -cs, *s = -sn;
      break;
    default:
      *c = sn, *s = -cs;
      break;
  }
}
constexpr const uint8_t* kOctahedron = kOctahedronFaces.index;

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
  const float a = ToFloat(Cbrt(FromRatio<R>(3 * static_cast<int64_t>(share), 4000)));
  static constexpr float kAxes[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  // Where SplashGroup_Droplet places each droplet, in float (the mesh's own floats): the
  // group's spread and record once, then per droplet its offset from its seeds.
  const KeyParticle<R>& p = w.droplets().At(slot);
  const float spread = ToFloat(SplashGroup_Spread(*g, p.age, w.step_hz()));
  const float px = ToFloat(p.position.x), py = ToFloat(p.position.y), pz = ToFloat(p.position.z);
  const float long_r = ToFloat(g->long_radius) * spread,
              short_r = ToFloat(g->short_radius) * spread;
  const float ax = ToFloat(g->axis_x), az = ToFloat(g->axis_z);
  const float rise = ToFloat(g->height) * 0.9f * spread;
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
    float cos_t, sin_t;
    CosSinTurn(turn.turn, &cos_t, &sin_t);
    const float along = long_r * radial * cos_t, across = short_r * radial * sin_t;
    const float cx = px + ax * along - az * across, cy = py + rise * (up - 0.5f),
                cz = pz + az * along + ax * across;
    for (int e = 0; e < 6; ++e, ++v) {
      v->position[0] = cx + a * kAxes[e][0];
      v->position[1] = cy + a * kAxes[e][1];
      v->position[2] = cz + a * kAxes[e][2];
      v->normal[0] = kAxes[e][0], v->normal[1] = kAxes[e][1], v->normal[2] = kAxes[e][2];
    }
    for (int i = 0; i < 24; ++i) *idx++ = static_cast<uint16_t>(at + kOctahedron[i]);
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
