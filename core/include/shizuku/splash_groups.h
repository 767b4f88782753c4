// Splash groups (thesis ch. 3.5.1, MODEL.md §10; docs/model.md "Splashes"): with the scene's
// `groups` feature (ModelParams::splash_groups), a splash is one group instead of n droplets.
// Only the group's control particle (its centre, a slot of the droplet pool flagged
// kParticleGroup) flies and lands; the n droplets it stands for are drawn in the region it
// governs. Droplet k's position is a pure function of the group's record, the control
// particle and k (integer hashing and the core's own Sqrt, Cos and Sin: the same on every
// machine in Q16.16), so nothing per droplet is stored or stepped.
//
// The group lands by the exact a/A corner rule (MODEL.md §8) of a horizontal elliptic ring
// sized to its spread: a group over a rim shares its volume between the container and the
// outside exactly (the thesis's fig. 3.21, its "split"), and droplet k is drawn while its
// corner of that ring (the one nearest its angle) has not landed.
#pragma once

#include <cstdint>

#include "shizuku/world.h"

namespace shizuku {

/// a + b, saturating in Q16.16 (plain for float and double).
template <class R>
R SplashGroup_Add(R a, R b) {
  return SatAdd(a, b);
}

/// Where in the ring's radius its corners sit, as a fraction of the spread: half of a
/// splash's droplets (placed uniformly over its ellipse) lie inside 1/sqrt 2 of its radii.
template <class R>
R SplashGroup_RingFraction() {
  return Lit<R>(0.70710678118654752);
}

/// 32-bit integer mix (MurmurHash3's finaliser): droplet k's three random numbers.
constexpr uint32_t SplashGroup_Mix(uint32_t x) {
  x ^= x >> 16;
  x *= 0x85ebca6bu;
  x ^= x >> 13;
  x *= 0xc2b2ae35u;
  x ^= x >> 16;
  return x;
}
constexpr uint32_t SplashGroup_Random(uint32_t seed, int k, uint32_t which) {
  return SplashGroup_Mix(seed ^ SplashGroup_Mix(static_cast<uint32_t>(k) * 3u + which + 1u));
}

/// Droplet k's angle about the group's centre, in the ellipse's own parametrisation.
template <class R>
Angle SplashGroup_Angle(const SplashGroup<R>& g, int k) {
  return Angle{SplashGroup_Random(g.seed, k, 1)};
}

/// The corner (0..corners-1) of the group's ring nearest droplet k's angle: the droplet is
/// drawn while that corner has not landed.
inline int SplashGroup_CornerAt(Angle turn, int corners) {
  // Rounded to the nearest corner, 0..corners (the last is corner 0 again): no division.
  const uint64_t t = turn.turn;
  const int c = static_cast<int>((t * static_cast<uint64_t>(corners) + (1ull << 31)) >> 32);
  return c >= corners ? c - corners : c;
}
template <class R>
int SplashGroup_Corner(const SplashGroup<R>& g, int k, int corners) {
  return SplashGroup_CornerAt(SplashGroup_Angle(g, k), corners);
}

/// Droplet k's offset from the group's centre at launch, cm: as a per-droplet splash places
/// it (phase_splash.cpp: uniform over the ellipse, 0.1 to 1 of the height up), less the
/// mean of those places (0.55 of the height up), where the control particle starts.
template <class R>
Vec3<R> SplashGroup_Offset(const SplashGroup<R>& g, int k) {
  const R radial = Sqrt(FromRatio<R>(SplashGroup_Random(g.seed, k, 0) >> 8, 1 << 24));
  const Angle a = SplashGroup_Angle(g, k);
  const R up = FromRatio<R>(SplashGroup_Random(g.seed, k, 2) >> 8, 1 << 24);
  const R along = g.long_radius * radial * Cos<R>(a), across = g.short_radius * radial * Sin<R>(a);
  return Vec3<R>{g.axis_x * along - g.axis_z * across, g.height * Lit<R>(0.9) * (up - Lit<R>(0.5)),
                 g.axis_z * along + g.axis_x * across};
}

/// How far the group has spread since launch: every droplet moves away from the centre at
/// its offset times `rate`, so after `age` steps the offsets are (1 + rate t) times larger.
template <class R>
R SplashGroup_Spread(const SplashGroup<R>& g, uint16_t age, int step_hz) {
  const R t = FromRatio<R>(age < 600 ? age : 600, step_hz);  // at most 10 s at 60 Hz
  return SplashGroup_Add(FromInt<R>(1), SatMul(g.rate, t));
}

/// Droplet k of the group in droplet-pool slot `slot`, where it is drawn now (world, cm).
template <class R>
Vec3<R> SplashGroup_Droplet(const World<R>& w, uint16_t slot, int k) {
  const KeyParticle<R>& p = w.droplets().At(slot);
  const SplashGroup<R>& g = *w.splash_group(slot);
  const R s = SplashGroup_Spread(g, p.age, w.step_hz());
  const Vec3<R> o = SplashGroup_Offset(g, k);
  return Vec3<R>{SplashGroup_Add(p.position.x, SatMul(o.x, s)),
                 SplashGroup_Add(p.position.y, SatMul(o.y, s)),
                 SplashGroup_Add(p.position.z, SatMul(o.z, s))};
}

/// Whether droplet k of a group is still in the air (its ring corner has not landed).
template <class R>
bool SplashGroup_DropletFlies(const World<R>& w, uint16_t slot, int k) {
  const int c = SplashGroup_Corner(*w.splash_group(slot), k, w.params().corners);
  return ((w.droplets().At(slot).absorbed >> c) & 1u) == 0;
}

/// Droplets in the air now: each plain droplet, and each group's droplets still flying.
template <class R>
int SplashGroups_DropletsInFlight(const World<R>& w) {
  const Pool<KeyParticle<R>>& d = w.droplets();
  int n = 0;
  for (uint16_t s = 1; s <= d.last(); ++s) {
    if (!d.AliveAt(s)) continue;
    const SplashGroup<R>* g = w.splash_group(s);
    if (g == nullptr) {
      ++n;
      continue;
    }
    for (int k = 0; k < g->count; ++k) n += SplashGroup_DropletFlies(w, s, k) ? 1 : 0;
  }
  return n;
}

}  // namespace shizuku
