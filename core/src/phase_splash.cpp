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
  if (w.params_.splash_groups != 0) return SplashAsGroup(w, slot, target, first_of_segment);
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

namespace {

// What container c can do to a droplet under the corner rule (phase_convert.cpp's TargetAt).
// Its ring's corners lie within `ring_reach` of p, and within `reach` of p the step before
// (the ring's reach and this step's motion):
//  * kClear: take none of them: the droplet is above the plane of c's rim, or beside c
//    altogether, or inside c's inner space clear of its walls and bottom and above its liquid;
//  * kLiquidOnly: take exactly the corners at or below its liquid's surface: every corner is
//    inside c's inner shape, where the rule looks at the level alone (and not at where the
//    corner was the step before);
//  * kBelowRim: so for the corners below the plane of its rim, the ring straddling that
//    plane inside the opening: a corner above it is not inside nor through it;
//  * kTest: it cannot tell; the corners are tested. Conservative: the results are the
//    corner rule's exactly.
enum class Near : uint8_t { kClear, kLiquidOnly, kBelowRim, kTest };

template <class R>
Near NearOf(const ContainerState<R>& c, Vec3<R> p, R reach, R ring_reach) {
  const Vec3<R> d = p - c.pose.position;
  const R sr = c.sphere_radius + reach;
  if (Abs(d.x) > sr || Abs(d.y) > sr || Abs(d.z) > sr) return Near::kClear;
  const Vec3<R> q = c.rotation.TransposeMul(d);  // cm, the container's frame
  // Above the rim's plane: not in it, not through it.
  if (q.y - ring_reach > c.half_height) return Near::kClear;
  const ContainerShape<R>& g = c.geometry;
  const Near inside =
      p.y - ring_reach > c.pose.position.y + c.level ? Near::kClear : Near::kLiquidOnly;
  const R lo_y = q.y - ring_reach, hi_y = q.y + ring_reach;
  if (g.shape == Shape::kBox) {
    const R hx = Container_ToCm(g, g.half.x), hy = Container_ToCm(g, g.half.y),
            hz = Container_ToCm(g, g.half.z);
    if (Abs(q.x) - reach > hx || Abs(q.z) - reach > hz || q.y + reach < -hy) return Near::kClear;
    if (!(Abs(q.x) + ring_reach < hx && Abs(q.z) + ring_reach < hz && lo_y > -hy)) {
      return Near::kTest;
    }
    return hi_y < hy ? inside : Near::kBelowRim;
  }
  const ContainerProfile<R>& pr = g.inner;
  const R bottom = Container_ToCm(g, pr.y[0]);
  if (q.y + reach < bottom) return Near::kClear;  // below the bottom, beside nothing
  const R rho = Length(Vec3<R>{q.x, R(), q.z});
  R r_max = R(), r_min = Huge<R>();
  for (int i = 0; i < pr.count; ++i) {
    const R y = Container_ToCm(g, pr.y[i]), r = Container_ToCm(g, pr.r[i]);
    r_max = Max(r_max, r);
    if (!(y < lo_y) && !(y > hi_y)) r_min = Min(r_min, r);
  }
  if (rho - reach > r_max) return Near::kClear;  // beside it
  if (!(lo_y > bottom)) return Near::kTest;
  // The radius at both ends of the ring's height range (the profile is linear between
  // points, so its least over the range is at an end or at a point inside it).
  for (int i = 0; i + 1 < pr.count; ++i) {
    const R y0 = Container_ToCm(g, pr.y[i]), y1 = Container_ToCm(g, pr.y[i + 1]);
    const R r0 = Container_ToCm(g, pr.r[i]), r1 = Container_ToCm(g, pr.r[i + 1]);
    const R ends[2] = {lo_y, hi_y};
    for (R y : ends) {
      if (y < y0 || y > y1 || !(y1 > y0)) continue;
      r_min = Min(r_min, r0 + (r1 - r0) * ((y - y0) / (y1 - y0)));
    }
  }
  if (!(rho + ring_reach < r_min)) return Near::kTest;
  return hi_y < c.half_height ? inside : Near::kBelowRim;
}

}  // namespace

template <class R>
void WorldPhases<R>::LandDroplets(W& w) {
  if (w.params_.splash_groups != 0) return LandGroups(w);
  const int corners = w.params_.corners;
  const R margin = Lit<R>(0.01);
  for (uint16_t s = 1; s <= w.droplets_.last(); ++s) {
    if (!w.droplets_.AliveAt(s)) continue;
    KeyParticle<R>& p = w.droplets_.At(s);
    // A droplet far from every surface has no corner to test: tell it from its centre and
    // its ring's reach first (the ring's radius, a margin for rounding, and this step's
    // motion), and build its ring only where it might land; inside a container clear of its
    // walls, only the liquid's level decides.
    int decide = kNoContainer;
    const R radius = w.DropletRadius(s) * w.ring_scale_;
    {
      const Vec3<R> m = p.position - p.previous;
      const R ring_reach = radius + radius / 64 + margin;
      const R reach = ring_reach + Abs(m.x) + Abs(m.y) + Abs(m.z);
      if (p.origin != kOriginTap && (p.flags & kParticleLeftOrigin) == 0) {
        // As AbsorbCorners does: it has left its container's sphere once its ring has.
        const ContainerState<R>& o = w.containers_[Origin_Container(p.origin)];
        if (Length(p.position - o.pose.position) > o.sphere_radius + radius) {
          p.flags |= kParticleLeftOrigin;
        }
      }
      for (int k = 0; k < w.container_count_ && decide != kTestCorners; ++k) {
        // TargetAt passes over the container it came from until it has left it.
        if (p.origin == Origin_OfContainer(k) && (p.flags & kParticleLeftOrigin) == 0) continue;
        const Near n = NearOf(w.containers_[k], p.position, reach, ring_reach);
        if (n == Near::kTest || (n != Near::kClear && decide >= 0)) {
          decide = kTestCorners;
        } else if (n != Near::kClear) {
          decide = n == Near::kBelowRim ? k + kRimCheck : k;
        }
      }
      const Vec3<R> lo = w.bounds_min_, hi = w.bounds_max_;
      if (decide == kNoContainer && p.position.y - reach > w.ground_y_ &&
          p.position.x - reach > lo.x && p.position.y - reach > lo.y &&
          p.position.z - reach > lo.z && p.position.x + reach < hi.x &&
          p.position.y + reach < hi.y && p.position.z + reach < hi.z) {
        continue;  // no corner can land
      }
    }
    EnvelopeRing<R> ring{};
    ring.center = p.position;
    ring.normal = Normalize(p.position - p.previous);
    if (ring.normal == Vec3_Zero<R>()) ring.normal = Vec3<R>{R(), FromInt<R>(-1), R()};
    ring.ref = Envelope_Perpendicular(ring.normal);
    ring.side = Cross(ring.normal, ring.ref);
    ring.radius = radius;
    ring.slot = s;
    AbsorbCorners(w, Place::Droplet(s), ring, false, decide);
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
