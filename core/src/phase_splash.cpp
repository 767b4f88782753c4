// Splashing (MODEL.md §10, eq. 3.4-3.5): a particle of volume V landing with velocity u makes
// n = ceil(V / (10 w)) droplets holding V / 10 in all (each at most w), placed at random in
// an elliptic cylinder standing on the impact point: long radius j |u_big| along u's
// horizontal direction, short radius j |u_small|, height j |u_y|, with j growing with V,
// larger for a segment's first impact and on liquid than on the ground. Thresholds: the
// first particle of a segment to land splashes above M_small, the others above M_big.
// Droplets are key particles alone; they land by the same corner rule, never splashing again.
#include "world_phases.h"

namespace shizuku {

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
  // A nearly vertical impact still throws a crown: radii at least a fifth of j |u|.
  const R floor_r = j * Length(u) / FromInt<R>(5);
  out->long_r = Max(j * Max(ux, uz), floor_r);
  out->short_r = Max(j * Min(ux, uz), floor_r);
  out->height = Max(j * uy, Lit<R>(0.2));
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
    MakeDroplet(w, slot, sh.impact + offset, offset * sh.rate, share, kParticleDroplet);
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
//  * kByHeight: so for the corners between the plane of its rim and its inner bottom, the
//    ring being inside its walls but reaching past either (`rim`, `bottom`): a corner above
//    the rim's plane is not inside nor through it; one below the bottom has gone through it
//    when the whole ring was inside it a step ago (`was_inside`: the wall rule);
//  * kTest: it cannot tell; the corners are tested. Conservative: the results are the
//    corner rule's exactly.
enum class Near : uint8_t { kClear, kLiquidOnly, kByHeight, kTest };

template <class R>
struct NearResult {
  Near kind = Near::kClear;
  bool rim = false, bottom = false, was_inside = false;
  R bottom_y{};  ///< cm, c's inner bottom in its frame
};

// Whether a ring about q (cm, c's frame) whose corners lie within `ring_reach` of it is
// inside c's inner walls side to side, wherever over its height range they are above the
// bottom and below the top; the inner bottom and top in *bottom_y, *top_y.
template <class R>
bool WithinWalls(const ContainerState<R>& c, Vec3<R> q, R ring_reach, R* bottom_y, R* top_y) {
  const ContainerShape<R>& g = c.geometry;
  if (g.shape == Shape::kBox) {
    const R hx = Container_ToCm(g, g.half.x), hy = Container_ToCm(g, g.half.y),
            hz = Container_ToCm(g, g.half.z);
    *bottom_y = -hy, *top_y = hy;
    return Abs(q.x) + ring_reach < hx && Abs(q.z) + ring_reach < hz;
  }
  const ContainerProfile<R>& pr = g.inner;
  *bottom_y = Container_ToCm(g, pr.y[0]), *top_y = Container_ToCm(g, pr.y[pr.count - 1]);
  const R lo_y = q.y - ring_reach, hi_y = q.y + ring_reach;
  R r_min = Huge<R>();
  for (int i = 0; i < pr.count; ++i) {
    const R y = Container_ToCm(g, pr.y[i]);
    if (!(y < lo_y) && !(y > hi_y)) r_min = Min(r_min, Container_ToCm(g, pr.r[i]));
  }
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
  return Length(Vec3<R>{q.x, R(), q.z}) + ring_reach < r_min;
}

// `previous`: the droplet's centre a step ago; `may_wall`: the wall rule applies (c is not
// the container the droplet poured from).
template <class R>
NearResult<R> NearOf(const ContainerState<R>& c, Vec3<R> p, Vec3<R> previous, R reach, R ring_reach,
                     bool may_wall) {
  NearResult<R> out;
  const Vec3<R> d = p - c.pose.position;
  const R sr = c.sphere_radius + reach;
  if (Abs(d.x) > sr || Abs(d.y) > sr || Abs(d.z) > sr) return out;
  const Vec3<R> q = WorldPhases<R>::ToFrame(c, d);  // cm, the container's frame
  // Above the rim's plane: not in it, not through it.
  if (q.y - ring_reach > c.half_height) return out;
  const ContainerShape<R>& g = c.geometry;
  if (g.shape == Shape::kBox) {
    const R hx = Container_ToCm(g, g.half.x), hy = Container_ToCm(g, g.half.y),
            hz = Container_ToCm(g, g.half.z);
    if (Abs(q.x) - reach > hx || Abs(q.z) - reach > hz || q.y + reach < -hy) return out;
  } else {
    const ContainerProfile<R>& pr = g.inner;
    if (q.y + reach < Container_ToCm(g, pr.y[0])) return out;  // below the bottom, beside nothing
    R r_max = R();
    for (int i = 0; i < pr.count; ++i) r_max = Max(r_max, Container_ToCm(g, pr.r[i]));
    if (Length(Vec3<R>{q.x, R(), q.z}) - reach > r_max) return out;  // beside it
  }
  R bottom_y, top_y;
  if (!WithinWalls(c, q, ring_reach, &bottom_y, &top_y)) {
    out.kind = Near::kTest;
    return out;
  }
  const R rim_y = g.shape == Shape::kBox ? top_y : c.half_height;
  out.bottom = !(q.y - ring_reach > bottom_y);
  out.rim = !(q.y + ring_reach < rim_y);
  out.bottom_y = bottom_y;
  if (!out.bottom && !out.rim) {
    out.kind = p.y - ring_reach > c.pose.position.y + c.level ? Near::kClear : Near::kLiquidOnly;
    return out;
  }
  out.kind = Near::kByHeight;
  if (out.bottom && may_wall) {
    // Each corner a step ago is its ring's corner less this step's motion: that ring about
    // `previous`, wholly inside the inner shape, is the wall rule's.
    const Vec3<R> q0 = WorldPhases<R>::ToFrame(c, previous - c.pose.position);
    R b0, t0;
    out.was_inside = q0.y - ring_reach > bottom_y && q0.y + ring_reach < top_y &&
                     WithinWalls(c, q0, ring_reach, &b0, &t0);
  }
  return out;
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
    CornerHint hint;
    hint.container = kNoContainer;
    const R radius = w.DropletRadius(s) * w.ring_scale_;
    {
      const Vec3<R> m = p.position - p.previous;
      const R ring_reach = radius + radius * Lit<R>(1.0 / 64) + margin;
      const R reach = ring_reach + Abs(m.x) + Abs(m.y) + Abs(m.z);
      if (p.origin != kOriginTap && (p.flags & kParticleLeftOrigin) == 0) {
        // As AbsorbCorners does: it has left its container's sphere once its ring has.
        const ContainerState<R>& o = w.containers_[Origin_Container(p.origin)];
        if (Length(p.position - o.pose.position) > o.sphere_radius + radius) {
          p.flags |= kParticleLeftOrigin;
        }
      }
      for (int k = 0; k < w.container_count_; ++k) {
        // TargetAt passes over the container it came from until it has left it.
        const bool from_here = p.origin == Origin_OfContainer(k);
        if (from_here && (p.flags & kParticleLeftOrigin) == 0) continue;
        const NearResult<R> n =
            NearOf(w.containers_[k], p.position, p.previous, reach, ring_reach, !from_here);
        if (n.kind == Near::kClear) continue;
        if (n.kind == Near::kTest || hint.container >= 0) {
          hint = CornerHint{};  // kTestCorners
          break;
        }
        hint.container = k;
        if (n.kind == Near::kByHeight) {
          hint.rim = n.rim, hint.bottom = n.bottom, hint.was_inside = n.was_inside;
          hint.bottom_y = n.bottom_y;
        }
      }
      const Vec3<R> lo = w.bounds_min_, hi = w.bounds_max_;
      if (hint.container == kNoContainer && p.position.y - reach > w.ground_y_ &&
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
