// Splashing (MODEL.md §10, eq. 3.4-3.5): a particle of volume V landing with velocity u makes
// n = ceil(V / (10 w)) droplets holding V / 10 in all (each at most w), placed at random in
// an elliptic cylinder standing on the impact point: long radius j |u_big| along u's
// horizontal direction, short radius j |u_small|, height j |u_y|, with j growing with V,
// larger for a segment's first impact and on liquid than on the ground. Thresholds: the
// first particle of a segment to land splashes above M_small, the others above M_big.
// Droplets are key particles alone; they land by the same corner rule, never splashing again.
#include "world_phases.h"

namespace shizuku {

// The farthest a splash's crown reaches from its impact point, cm (radii and height).
constexpr int kMaxCrownCm = 500;

template <class R>
bool WorldPhases<R>::SplashShapeOf(const W& w, uint16_t slot, Place target, bool first_of_segment,
                                   SplashShape* out) {
  const KeyParticle<R>& p = w.particles_.At(slot);
  const ModelParams<R>& m = w.params_;
  const int32_t threshold = first_of_segment ? m.splash_small_ul : m.splash_big_ul;
  if (p.volume_ul <= threshold || m.droplet_ul <= 0) return false;
  out->total = p.volume_ul / 10;
  out->n = (p.volume_ul + 10 * m.droplet_ul - 1) / (10 * m.droplet_ul);
  if (out->n > out->total) out->n = out->total;  // at least 1 µL a droplet
  if (out->n <= 0) return false;
  const Vec3<R> u = SatScale(p.position - p.previous, FromInt<R>(w.step_hz_));  // cm/s
  R j = m.splash_j * Cbrt(FromRatio<R>(p.volume_ul, 1000));
  if (first_of_segment) j = j * m.splash_first_factor;
  if (target.IsContainer()) j = j * m.splash_liquid_factor;
  const R ux = Abs(u.x), uz = Abs(u.z), uy = Abs(u.y);
  // A nearly vertical impact still throws a crown: radii at least a fifth of j |u|. A crown
  // reaches kMaxCrownCm at most (a litres-large particle landing at metres a second would
  // throw one tens of metres wide, past Q16.16's range with its droplets' speeds).
  const R most = FromInt<R>(kMaxCrownCm);
  const R floor_r = Min(SatMul(j, Length(u)) / FromInt<R>(5), most);
  out->long_r = Min(Max(SatMul(j, Max(ux, uz)), floor_r), most);
  out->short_r = Min(Max(SatMul(j, Min(ux, uz)), floor_r), most);
  out->height = Min(Max(SatMul(j, uy), Lit<R>(0.2)), most);
  out->e1 = Normalize(Vec3<R>{u.x, R(), u.z});
  if (out->e1 == Vec3_Zero<R>()) out->e1 = Vec3<R>{FromInt<R>(1), R(), R()};
  out->impact = Vec3<R>{p.position.x, SurfaceHeight(w, target), p.position.z};
  // Launched from the impact point towards where it was placed, fast enough that the
  // highest droplets rise about the cylinder's height again: v = offset / sqrt(H / (2 g)).
  out->rate = Max(w.sqrt_2g_, Lit<R>(1.4142135623730951)) / Sqrt(out->height);  // 1 / tau
  return true;
}

// Called by the corner rule at a particle's first contact, before its volume is shared out.
template <class R>
void WorldPhases<R>::Splash(W& w, uint16_t slot, Place target, bool first_of_segment) {
  if (w.params_.splash_groups != 0) return SplashAsGroup(w, slot, target, first_of_segment);
  SplashShape sh;
  if (!SplashShapeOf(w, slot, target, first_of_segment, &sh)) return;
  const Vec3<R> e1 = sh.e1, e2{-e1.z, R(), e1.x};
  for (int32_t i = 0; i < sh.n; ++i) {
    if (w.droplets_.Full()) {
      ++w.degrade_.droplet_pool_full;  // the rest stays in the landing particle
      break;
    }
    const int32_t share = sh.total / sh.n + (i < sh.total % sh.n ? 1 : 0);
    const R radial = Sqrt(RandomUnit(w));
    const Angle a{NextRandom(w)};
    const R up = sh.height * (Lit<R>(0.1) + Lit<R>(0.9) * RandomUnit(w));
    const Vec3<R> offset = e1 * (sh.long_r * radial * Cos<R>(a)) +
                           e2 * (sh.short_r * radial * Sin<R>(a)) + Vec3<R>{R(), up, R()};
    MakeDroplet(w, slot, sh.impact + offset, SatScale(offset, sh.rate), share, kParticleDroplet);
  }
}

template <class R>
void WorldPhases<R>::LandDroplets(W& w) {
  if (w.params_.splash_groups != 0) return LandGroups(w);
  if (w.droplets_.last() == 0) return;  // none in the air: nothing to take (gates) either
  const int corners = w.params_.corners;
  NearGates gates;
  GatesFor(w, &gates);
  for (uint16_t s = 1; s <= w.droplets_.last(); ++s) {
    if (!w.droplets_.AliveAt(s)) continue;
    KeyParticle<R>& p = w.droplets_.At(s);
    // Its ring is built only where a corner might land (HintFor, phase_convert.cpp).
    const R radius = w.DropletRadius(s) * w.ring_scale_;
    CornerHint hint;
    if (!HintFor(w, gates, &p, radius, &hint)) continue;  // no corner can land
    EnvelopeRing<R> ring{};
    ring.center = p.position;
    if (!hint.all_in) {  // else every corner lands now, wherever it is on the ring
      ring.normal = Normalize(p.position - p.previous);
      if (ring.normal == Vec3_Zero<R>()) ring.normal = Vec3<R>{R(), FromInt<R>(-1), R()};
      ring.ref = Envelope_Perpendicular(ring.normal);
      ring.side = Cross(ring.normal, ring.ref);
    }
    ring.radius = radius;
    ring.slot = s;
    AbsorbCorners(w, Place::Droplet(s), ring, false, hint);
    if (Corners_Absorbed(p.absorbed) >= corners) {
      // The exact rule leaves nothing; should anything be left, it is spilled, not lost.
      Transfer(w, Place::Droplet(s), Place::Ground(), p.volume_ul);
      w.droplets_.Destroy(w.droplets_.HandleAt(s));
    }
  }
}

#define SHIZUKU_X(R)                                                                  \
  template void WorldPhases<R>::Splash(World<R>&, uint16_t, Place, bool);             \
  template bool WorldPhases<R>::SplashShapeOf(const World<R>&, uint16_t, Place, bool, \
                                              typename WorldPhases<R>::SplashShape*); \
  template void WorldPhases<R>::LandDroplets(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
