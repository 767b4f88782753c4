// Splashing (MODEL.md §10, eq. 3.4-3.5): a particle of volume V landing with velocity u makes
// n = ceil(V / (10 w)) droplets holding V / 10 in all (each at most w), placed at random in
// an elliptic cylinder standing on the impact point: long radius j |u_big| along u's
// horizontal direction, short radius j |u_small|, height j |u_y|, with j growing with V,
// larger for a segment's first impact and on liquid than on the ground. Thresholds: the
// first particle of a segment to land splashes above M_small, the others above M_big.
// Droplets are key particles alone; they land by the same corner rule, never splashing again.
#include "world_phases.h"

namespace shizuku {

// Called by the corner rule at a particle's first contact, before its volume is shared out.
template <class R>
void WorldPhases<R>::Splash(W& w, uint16_t slot, Place target, bool first_of_segment) {
  KeyParticle<R>& p = w.particles_.At(slot);
  const ModelParams<R>& m = w.params_;
  const int32_t threshold = first_of_segment ? m.splash_small_ul : m.splash_big_ul;
  if (p.volume_ul <= threshold || m.droplet_ul <= 0) return;
  const int32_t total = p.volume_ul / 10;
  int32_t n = (p.volume_ul + 10 * m.droplet_ul - 1) / (10 * m.droplet_ul);
  if (n > total) n = total;  // at least 1 µL a droplet
  if (n <= 0) return;
  const Vec3<R> u = SatScale(p.position - p.previous, FromInt<R>(w.step_hz_));  // cm/s
  R j = m.splash_j * Cbrt(FromRatio<R>(p.volume_ul, 1000));
  if (first_of_segment) j = j * m.splash_first_factor;
  if (target.IsContainer()) j = j * m.splash_liquid_factor;
  const R ux = Abs(u.x), uz = Abs(u.z), uy = Abs(u.y);
  // A nearly vertical impact still throws a crown: radii at least a fifth of j |u|.
  const R floor_r = j * Length(u) / FromInt<R>(5);
  const R long_r = Max(j * Max(ux, uz), floor_r), short_r = Max(j * Min(ux, uz), floor_r);
  const R height = Max(j * uy, Lit<R>(0.2));
  Vec3<R> e1 = Normalize(Vec3<R>{u.x, R(), u.z});
  if (e1 == Vec3_Zero<R>()) e1 = Vec3<R>{FromInt<R>(1), R(), R()};
  const Vec3<R> e2{-e1.z, R(), e1.x};
  const Vec3<R> impact{p.position.x, SurfaceHeight(w, target), p.position.z};
  // Launched from the impact point towards where it was placed, fast enough that the
  // highest droplets rise about the cylinder's height again: v = offset / sqrt(H / (2 g)).
  const R rate = Max(w.sqrt_2g_, Lit<R>(1.4142135623730951)) / Sqrt(height);  // 1 / tau
  for (int32_t i = 0; i < n; ++i) {
    const Handle h = w.droplets_.Create();
    if (h.IsNull()) {
      ++w.degrade_.droplet_pool_full;  // the rest stays in the landing particle
      break;
    }
    const int32_t share = total / n + (i < total % n ? 1 : 0);
    const R radial = Sqrt(RandomUnit(w));
    const Angle a{NextRandom(w)};
    const R up = height * (Lit<R>(0.1) + Lit<R>(0.9) * RandomUnit(w));
    const Vec3<R> offset = e1 * (long_r * radial * Cos<R>(a)) +
                           e2 * (short_r * radial * Sin<R>(a)) + Vec3<R>{R(), up, R()};
    KeyParticle<R>& d = *w.droplets_.Get(h);
    d.position = impact + offset;
    const Vec3<R> v = offset * rate;
    d.previous = d.position - v * w.dt_ + w.gdt2_ * Lit<R>(0.5);
    d.flags = kParticleDroplet;
    Transfer(w, Place::Particle(slot), Place::Droplet(h.slot()), share);
    ++w.droplets_created_;
  }
}

template <class R>
void WorldPhases<R>::LandDroplets(W& w) {
  const int corners = w.params_.corners;
  for (uint16_t s = 1; s <= w.droplets_.capacity(); ++s) {
    if (!w.droplets_.AliveAt(s)) continue;
    KeyParticle<R>& p = w.droplets_.At(s);
    EnvelopeRing<R> ring{};
    ring.center = p.position;
    ring.normal = Normalize(p.position - p.previous);
    if (ring.normal == Vec3_Zero<R>()) ring.normal = Vec3<R>{R(), FromInt<R>(-1), R()};
    ring.ref = Envelope_Perpendicular(ring.normal);
    ring.side = Cross(ring.normal, ring.ref);
    ring.radius = w.DropletRadius(s) * w.ring_scale_;
    ring.slot = s;
    AbsorbCorners(w, Place::Droplet(s), ring, false);
    if (__builtin_popcount(p.absorbed) >= corners) {
      // The exact rule leaves nothing; should anything be left, it is spilled, not lost.
      Transfer(w, Place::Droplet(s), Place::Ground(), p.volume_ul);
      w.droplets_.Destroy(w.droplets_.HandleAt(s));
    }
  }
}

#define SHIZUKU_X(R)                                                      \
  template void WorldPhases<R>::Splash(World<R>&, uint16_t, Place, bool); \
  template void WorldPhases<R>::LandDroplets(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
