// Splashes along the stream (issue 16, item 4; the thesis's test subjects asked for them):
// with `splash` and a scene's `stream_shed` fraction f > 0, a key particle throws f of its
// volume off as droplets, once, where its stream breaks up or thins:
//
// - breaking up: where Split cuts a segment this step (the younger neighbour's age past S
//   capillary times: BreakupTime, the same test), both particles shed from the pinch
//   between them: a Rayleigh-Plateau pinch leaves one or two small satellite drops between
//   the main drops;
// - thinning: where the tube between two neighbours has stretched longer than shed_stretch
//   tube radii (2 pi by default: a liquid cylinder longer than its circumference is unstable
//   and necks, Plateau-Rayleigh; MODEL.md §6's measure s = spacing / radius), both shed from
//   the neck between them. A falling stream stretches as it accelerates (r = sqrt(V / (pi
//   l))); with particles made key_distance apart this passes 2 pi a few centimetres below
//   the spout (docs/model.md), so the droplets come from along the whole stream.
//
// Each droplet leaves the tube's surface with the stream's own velocity plus a sideways
// speed of the order of the capillary speed sqrt(sigma / (rho r)), the speed at which a
// pinching neck of radius r recoils (water: sigma / rho = 72 cm^3/s^2; r = 1 mm gives
// 27 cm/s), in a random direction across the stream (the world's generator). Every µL goes
// through Transfer (MakeDroplet), so the ledger stays exact; droplets land like a landing's
// splash droplets (LandDroplets) and never splash again. Without the knob nothing here runs.
#include "world_phases.h"

namespace shizuku {

namespace {

// sigma / rho of water, cm^3/s^2 (72 dyn/cm over 1 g/cm^3).
constexpr int kSigmaOverRho = 72;
// The most droplets one particle sheds: a pinch leaves one or two satellites.
constexpr int32_t kShedDropletsMax = 2;

// Whether a particle may still shed: not yet, not landing, and out of the container it left.
template <class R>
bool MayShed(const KeyParticle<R>& p) {
  return (p.flags & kParticleShed) == 0 && p.absorbed == 0 &&
         (p.origin == kOriginTap || (p.flags & kParticleLeftOrigin) != 0);
}

}  // namespace

template <class R>
void WorldPhases<R>::ShedParticle(W& w, uint16_t slot, Vec3<R> at, R radius) {
  KeyParticle<R>& p = w.particles_.At(slot);
  p.flags |= kParticleShed;  // once: what is left falls on as it was
  const int64_t per_10k = ToIndex(w.params_.stream_shed * FromInt<R>(10000));
  const int64_t total = int64_t{p.volume_ul} * per_10k / 10000;
  const int32_t w_ul = w.params_.droplet_ul > 0 ? w.params_.droplet_ul : 1;
  int64_t n = (total + w_ul - 1) / w_ul;
  if (n > kShedDropletsMax) n = kShedDropletsMax;
  if (n > total) n = total;  // at least 1 µL a droplet
  if (n <= 0) return;
  const Vec3<R> step = p.position - p.previous;
  const Vec3<R> u = SatScale(step, FromInt<R>(w.step_hz_));  // cm/s, the stream's own
  Vec3<R> along = Normalize(step);
  if (along == Vec3_Zero<R>()) along = Vec3<R>{R(), FromInt<R>(-1), R()};
  const Vec3<R> e1 = Envelope_Perpendicular(along);
  const Vec3<R> e2 = Cross(along, e1);
  const R r = Max(radius, Max(w.params_.min_radius, Lit<R>(0.01)));  // cm: 72 / r stays finite
  const R capillary = Sqrt(FromInt<R>(kSigmaOverRho) / r);           // cm/s
  for (int64_t i = 0; i < n; ++i) {
    const int32_t share = static_cast<int32_t>(total / n + (i < total % n ? 1 : 0));
    const Angle a{NextRandom(w)};
    const Vec3<R> side = e1 * Cos<R>(a) + e2 * Sin<R>(a);
    const R speed = capillary * (Lit<R>(0.5) + Lit<R>(0.5) * RandomUnit(w));
    const Vec3<R> v = LimitSpeed(u + side * speed);
    if (!MakeDroplet(w, slot, at + side * r, v, share, kParticleFromStream)) return;
  }
}

template <class R>
void WorldPhases<R>::Shed(W& w) {
  // Landings' splashes keep a quarter of the droplet pool: the stream sheds into the rest.
  const int reserve = w.droplets_.capacity() / 4;
  for (uint16_t ss = 1; ss <= w.segments_.last(); ++ss) {
    if (!w.segments_.AliveAt(ss)) continue;
    for (uint16_t s = w.segments_.At(ss).front; s != kNoSlot;) {
      if (w.droplets_.capacity() - w.droplets_.count() <= reserve) return;
      const KeyParticle<R>& p = w.particles_.At(s);
      const uint16_t next = p.newer;
      if (next == kNoSlot) break;
      const KeyParticle<R>& q = w.particles_.At(next);
      if (MayShed(p) || MayShed(q)) {
        const R radius = (w.TubeRadius(s) + w.TubeRadius(next)) / 2;
        // The tube between them has stretched past shed_stretch radii, or Split cuts it now.
        if (Length(q.position - p.position) > w.params_.shed_stretch * radius ||
            w.dt_ * FromInt<R>(q.age) > BreakupTime(w, s, next)) {
          const Vec3<R> neck = (p.position + q.position) * Lit<R>(0.5);
          if (MayShed(p)) ShedParticle(w, s, neck, radius);
          if (MayShed(q)) ShedParticle(w, next, neck, radius);
        }
      }
      s = next;
    }
  }
}

#define SHIZUKU_X(R)                                                           \
  template void WorldPhases<R>::ShedParticle(World<R>&, uint16_t, Vec3<R>, R); \
  template void WorldPhases<R>::Shed(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
