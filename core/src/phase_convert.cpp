// Phase "converting" (MODEL.md §8): each key particle's envelope ring is a polygon of A
// corners; a corner that has reached a container's liquid or the ground converts a/A of the
// particle's volume into that place (eq. 3.3), exactly to the µL, and a particle whose
// corners have all converted is removed. A particle's first contact may splash first
// (phase_splash.cpp).
#include "world_phases.h"

namespace shizuku {

// A corner enters a container's liquid when it is inside the inner shape and below the
// surface, or when it left the inner shape through a wall or the bottom during this step
// (a fast corner must not pass through an empty container's bottom).
template <class R>
Place WorldPhases<R>::TargetAt(const W& w, Vec3<R> corner, Vec3<R> previous, uint8_t origin,
                               uint8_t flags) {
  for (int k = 0; k < w.container_count_; ++k) {
    const ContainerState<R>& c = w.containers_[k];
    const bool from_here = origin == Origin_OfContainer(k);
    if (from_here && (flags & kParticleLeftOrigin) == 0) continue;
    // Broad phase: the corner's box this step against the container's sphere.
    const Vec3<R> d = corner - c.pose.position;
    const Vec3<R> e = previous - c.pose.position;
    const R reach = c.sphere_radius;
    if (Min(d.x, e.x) > reach || Max(d.x, e.x) < -reach || Min(d.y, e.y) > reach ||
        Max(d.y, e.y) < -reach || Min(d.z, e.z) > reach || Max(d.z, e.z) < -reach) {
      continue;
    }
    const Vec3<R> q = ToFrame(c, d);
    if (Container_Contains(c.geometry, Container_FromCm(c.geometry, q))) {
      if (!(corner.y > c.pose.position.y + c.level)) return Place::Container(k);
      continue;
    }
    if (!(q.y < c.half_height)) continue;  // above the rim's plane: not in or through it
    const Vec3<R> q0 = ToFrame(c, e);
    // The wall rule is not for liquid leaving the container it poured from: its ring
    // straddles that container's rim when it is made.
    if (!from_here && Container_Contains(c.geometry, Container_FromCm(c.geometry, q0))) {
      return Place::Container(k);
    }
    // The swept rule: a corner that crossed the rim's plane downwards inside the opening
    // this step and is outside now went through the container (its liquid, or its bottom)
    // within the step; a fast stream must not pass through a shallow tray.
    if (q0.y > c.half_height) {
      const R t = (q0.y - c.half_height) / (q0.y - q.y);
      Vec3<R> at = q0 + (q - q0) * t;
      at.y = c.half_height;
      if (Container_Contains(c.geometry, Container_FromCm(c.geometry, at))) {
        return Place::Container(k);
      }
    }
  }
  if (!(corner.y > w.ground_y_) || !InBounds(w, corner)) return Place::Ground();
  return Place::Nowhere();
}

template <class R>
bool WorldPhases<R>::InBounds(const W& w, Vec3<R> p) {
  const Vec3<R>& lo = w.bounds_min_;
  const Vec3<R>& hi = w.bounds_max_;
  return !(p.x < lo.x || p.y < lo.y || p.z < lo.z || p.x > hi.x || p.y > hi.y || p.z > hi.z);
}

template <class R>
R WorldPhases<R>::SurfaceHeight(const W& w, Place target) {
  if (!target.IsContainer()) return w.ground_y_;
  const ContainerState<R>& c = w.containers_[target.index];
  return c.pose.position.y + c.level;
}

namespace {

// What container c can do to a ring under the corner rule (TargetAt above).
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
  /// Every corner lands in c now: kLiquidOnly with the whole ring at or below its liquid's
  /// surface, or kByHeight through the bottom from inside (was_inside) and under it.
  bool all_in = false;
  R bottom_y{};  ///< cm, c's inner bottom in its frame
};

// WithinWalls (below) for a box or a two-point profile: a few compares, inline where it is
// hot (HintFor's shortcut).
template <class R>
inline bool WithinStraightWalls(const typename WorldPhases<R>::NearGate& gate, Vec3<R> q,
                                R ring_reach) {
  if (gate.form == WorldPhases<R>::kGateBox) {
    return Abs(q.x) + ring_reach < gate.side_x && Abs(q.z) + ring_reach < gate.side_z;
  }
  // Linear in y: least at an end of the ring's height range within the profile.
  const R a = Max(q.y - ring_reach, gate.bottom_y), b = Min(q.y + ring_reach, gate.top_y);
  const R r_min = gate.r0 + gate.slope * ((gate.slope < R() ? b : a) - gate.y0);
  // rho + ring_reach < r_min, without the square root (exact in Q16.16).
  const R lim = r_min - ring_reach;
  return lim > R() && Container_WithinRadius(q.x, q.z, lim);
}

// Whether a ring about q (cm, c's frame) whose corners lie within `ring_reach` of it is
// inside c's inner walls side to side, wherever over its height range they are above the
// bottom and below the top.
template <class R>
bool WithinWalls(const typename WorldPhases<R>::NearGate& gate, const ContainerState<R>& c,
                 Vec3<R> q, R ring_reach) {
  if (gate.form != WorldPhases<R>::kGateProfile) return WithinStraightWalls(gate, q, ring_reach);
  const R lo_y = q.y - ring_reach, hi_y = q.y + ring_reach;
  const ContainerShape<R>& g = c.geometry;
  const ContainerProfile<R>& pr = g.inner;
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
      r_min = Min(r_min, r1 == r0 ? r0 : r0 + (r1 - r0) * ((y - y0) / (y1 - y0)));
    }
  }
  // rho + ring_reach < r_min, without the square root (exact in Q16.16).
  const R lim = r_min - ring_reach;
  return lim > R() && Container_WithinRadius(q.x, q.z, lim);
}

// Whether a ring about q (cm, c's frame) whose corners lie within `ring_reach` of it is
// wholly outside c's inner shape: Container_Contains is false for every corner. Below its
// bottom, above its top, or beyond its walls side to side over the ring's height range.
template <class R>
bool OutsideInner(const typename WorldPhases<R>::NearGate& gate, Vec3<R> q, R ring_reach) {
  using P = WorldPhases<R>;
  if (q.y + ring_reach < gate.bottom_y || q.y - ring_reach > gate.top_y) return true;
  if (gate.form == P::kGateBox) {
    return Abs(q.x) - ring_reach > gate.side_x || Abs(q.z) - ring_reach > gate.side_z;
  }
  R r_max = gate.side_x;  // a profile's widest radius
  if (gate.form == P::kGateTwoPoint) {
    // Linear in y: greatest at an end of the ring's height range within the profile.
    const R a = Max(q.y - ring_reach, gate.bottom_y), b = Min(q.y + ring_reach, gate.top_y);
    r_max = gate.r0 + gate.slope * ((gate.slope < R() ? a : b) - gate.y0);
  }
  // rho - ring_reach > r_max, without the square root.
  return !Container_WithinRadius(q.x, q.z, r_max + ring_reach);
}

// What TargetAt does with one corner at `q` (cm, in the frame of c, upright, whose gate is
// quiet: a box or two-point profile, no scale) that was at q0 a step ago: kIn, inside c's
// inner shape (it lands if at or below the liquid's surface); kOut, c takes it not (neither
// now, nor by the wall rule, nor by the swept one); kUnsure, within rounding of a wall: the
// rule decides. A box's test is Container_Contains's own; a profile's keeps a margin.
enum class OneWall : uint8_t { kIn, kOut, kUnsure };
// Whether CornerAgainst may stand for TargetAt with c: quiet, and its sphere's box holds the
// inner shape with room on every axis, so that TargetAt's broad phase passes every corner
// inside it (a flat box with no wall may have its sphere round to its half width).
template <class R>
bool OneWallGate(const typename WorldPhases<R>::NearGate& g) {
  const R room = g.sphere - Lit<R>(0.01);
  return g.quiet && g.side_x < room && g.side_z < room && Abs(g.top_y) < room &&
         Abs(g.bottom_y) < room;
}
template <class R>
OneWall CornerAgainst(const typename WorldPhases<R>::NearGate& gate, Vec3<R> q, Vec3<R> q0,
                      bool may_wall) {
  using P = WorldPhases<R>;
  const R m = Lit<R>(0.01);
  auto inside = [&](Vec3<R> v) -> OneWall {
    if (gate.form == P::kGateBox) {
      return Abs(v.x) > gate.side_x || Abs(v.y) > gate.top_y || Abs(v.z) > gate.side_z
                 ? OneWall::kOut
                 : OneWall::kIn;
    }
    if (v.y < gate.bottom_y - m || v.y > gate.top_y + m) return OneWall::kOut;
    const R r = gate.r0 + gate.slope * (Clamp(v.y, gate.bottom_y, gate.top_y) - gate.y0);
    if (!Container_WithinRadius(v.x, v.z, r + m)) return OneWall::kOut;
    const bool in =
        v.y > gate.bottom_y + m && v.y < gate.top_y - m && Container_WithinRadius(v.x, v.z, r - m);
    return in ? OneWall::kIn : OneWall::kUnsure;
  };
  const OneWall now = inside(q);
  if (now != OneWall::kOut) return now;
  if (!(q.y < gate.rim)) return OneWall::kOut;  // above the rim's plane: not in or through it
  if (may_wall && inside(q0) != OneWall::kOut) return OneWall::kUnsure;  // the wall rule's
  return q0.y > gate.rim ? OneWall::kUnsure : OneWall::kOut;             // the swept rule's
}

// `previous`: the droplet's centre a step ago; `may_wall`: the wall rule applies (c is not
// the container the droplet poured from).
template <class R>
NearResult<R> NearOf(const typename WorldPhases<R>::NearGate& gate, const ContainerState<R>& c,
                     Vec3<R> p, Vec3<R> previous, R reach, R ring_reach, bool may_wall) {
  using P = WorldPhases<R>;
  NearResult<R> out;
  const Vec3<R> d = p - gate.centre;
  const R sr = gate.sphere + reach;
  if (Abs(d.x) > sr || Abs(d.y) > sr || Abs(d.z) > sr) return out;
  const Vec3<R> q = gate.upright ? d : c.rotation.TransposeMul(d);  // cm, the container's frame
  // Above the rim's plane: not in it, not through it.
  if (q.y - ring_reach > gate.rim) return out;
  if (q.y + reach < gate.bottom_y) return out;  // below the bottom, beside nothing
  if (gate.form == P::kGateBox) {
    if (Abs(q.x) - reach > gate.side_x || Abs(q.z) - reach > gate.side_z) return out;
  } else if (!Container_WithinRadius(q.x, q.z, gate.side_x + reach)) {
    return out;  // beside it
  }
  if (!WithinWalls(gate, c, q, ring_reach)) {
    // Outside it now, and a step ago outside and below its rim's plane (a droplet falling
    // past a glass): no corner is inside, none was inside a step ago for the wall rule, and
    // none came down through the rim's plane for the swept rule.
    if (OutsideInner(gate, q, ring_reach)) {
      const Vec3<R> e = previous - gate.centre;
      const Vec3<R> q0 = gate.upright ? e : c.rotation.TransposeMul(e);
      if (q0.y + ring_reach < gate.rim && (!may_wall || OutsideInner(gate, q0, ring_reach))) {
        return out;  // kClear
      }
    }
    out.kind = Near::kTest;
    return out;
  }
  const R rim_y = gate.form == P::kGateBox ? gate.top_y : gate.rim;
  out.bottom = !(q.y - ring_reach > gate.bottom_y);
  out.rim = !(q.y + ring_reach < rim_y);
  out.bottom_y = gate.bottom_y;
  // Above its liquid and clear of its bottom, a ring that reaches past the rim's plane takes
  // nothing either: a corner below the plane is inside, above the liquid; one at or above it
  // is not in the container nor through it (when the inner top is the rim's plane).
  const bool above = p.y - ring_reach > gate.liquid_top;
  if (!out.bottom && (!out.rim || (above && gate.rim_at_top))) {
    out.kind = above ? Near::kClear : Near::kLiquidOnly;
    out.all_in = !(p.y + ring_reach > gate.liquid_top);
    return out;
  }
  out.kind = Near::kByHeight;
  if (out.bottom && may_wall) {
    // Each corner a step ago is its ring's corner less this step's motion: that ring about
    // `previous`, wholly inside the inner shape, is the wall rule's.
    const Vec3<R> e = previous - gate.centre;
    const Vec3<R> q0 = gate.upright ? e : c.rotation.TransposeMul(e);
    out.was_inside = q0.y - ring_reach > gate.bottom_y && q0.y + ring_reach < gate.top_y &&
                     WithinWalls(gate, c, q0, ring_reach);
    // Through the bottom from inside, the rest of it under the liquid: every corner lands
    // (below the bottom by the wall rule, above it inside and under the surface).
    out.all_in = out.was_inside && !out.rim && !(p.y + ring_reach > gate.liquid_top);
  }
  return out;
}

}  // namespace

// A particle or droplet far from every surface has no corner to test: tell it from its
// centre and its ring's reach first (the ring's radius, a margin for rounding, and this
// step's motion); inside a container clear of its walls, only the liquid's level decides.
template <class R>
void WorldPhases<R>::GatesFor(const W& w, NearGates* gates) {
  for (int k = 0; k < w.container_count_; ++k) {
    const ContainerState<R>& c = w.containers_[k];
    const ContainerShape<R>& g = c.geometry;
    NearGate& n = gates->at[k];
    n = NearGate{};
    n.centre = c.pose.position;
    n.sphere = c.sphere_radius;
    n.rim = c.half_height;
    n.liquid_top = c.pose.position.y + c.level;
    n.upright = c.upright;
    if (g.shape == Shape::kBox) {
      n.form = kGateBox;
      n.side_x = Container_ToCm(g, g.half.x), n.side_z = Container_ToCm(g, g.half.z);
      n.top_y = Container_ToCm(g, g.half.y), n.bottom_y = -n.top_y;
    } else {
      const ContainerProfile<R>& pr = g.inner;
      n.bottom_y = Container_ToCm(g, pr.y[0]), n.top_y = Container_ToCm(g, pr.y[pr.count - 1]);
      for (int i = 0; i < pr.count; ++i) n.side_x = Max(n.side_x, Container_ToCm(g, pr.r[i]));
      n.form = pr.count == 2 && n.top_y > n.bottom_y ? kGateTwoPoint : kGateProfile;
      if (n.form == kGateTwoPoint) {
        n.y0 = n.bottom_y, n.r0 = Container_ToCm(g, pr.r[0]);
        n.slope = (Container_ToCm(g, pr.r[1]) - n.r0) / (n.top_y - n.bottom_y);
      }
    }
    // No gap between the inner shape's top and the rim's plane (in cm as Contains sees it).
    n.rim_at_top = g.scale == 0 && !(n.top_y < n.rim);
    // Upright, a box or two-point profile: HintFor's few compares find a ring above the
    // liquid and within the walls (then NearOf's kClear).
    n.quiet = n.upright && n.rim_at_top && n.form != kGateProfile;
  }
}

template <class R>
bool WorldPhases<R>::HintFor(W& w, const NearGates& gates, KeyParticle<R>* particle, R radius,
                             CornerHint* hint) {
  KeyParticle<R>& p = *particle;
  *hint = CornerHint{};
  if (w.params_.corner_hints == 0) return true;  // every corner through the whole rule
  hint->container = kNoContainer;
  const Vec3<R> m = p.position - p.previous;
  const R ring_reach = radius + radius * Lit<R>(1.0 / 64) + Lit<R>(0.01);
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
    const NearGate& g = gates.at[k];
    // NearOf's first answer, before anything else: beside its sphere, nothing to take.
    const Vec3<R> d = p.position - g.centre;
    const R sr = g.sphere + reach;
    if (Abs(d.x) > sr || Abs(d.y) > sr || Abs(d.z) > sr) continue;
    if (g.quiet && p.position.y - ring_reach > g.liquid_top) {
      // NearOf's answer in a few compares: above the liquid and its bottom, within the walls
      // (at any height: the inner top is the rim's plane), a ring takes nothing from it
      // (d is in its frame: it is upright).
      if (d.y - ring_reach > g.bottom_y && WithinStraightWalls(g, d, ring_reach)) continue;
    }
    const NearResult<R> n = NearOf(gates.at[k], w.containers_[k], p.position, p.previous, reach,
                                   ring_reach, !from_here);
    if (n.kind == Near::kClear) continue;
    if (hint->container >= 0 || (n.kind == Near::kTest && !OneWallGate<R>(g))) {
      *hint = CornerHint{};  // kTestCorners
      return true;
    }
    hint->container = k;
    if (n.kind == Near::kTest) {  // near its walls, the only one near so far
      hint->test_one = true, hint->may_wall = !from_here, hint->gate = &g;
      continue;
    }
    hint->all_in = n.all_in;
    if (n.kind == Near::kByHeight) {
      hint->rim = n.rim, hint->bottom = n.bottom, hint->was_inside = n.was_inside;
      hint->bottom_y = n.bottom_y;
    }
  }
  const Vec3<R> lo = w.bounds_min_, hi = w.bounds_max_;
  return !(hint->container == kNoContainer && p.position.y - reach > w.ground_y_ &&
           p.position.x - reach > lo.x && p.position.y - reach > lo.y &&
           p.position.z - reach > lo.z && p.position.x + reach < hi.x &&
           p.position.y + reach < hi.y && p.position.z + reach < hi.z);
}

template <class R>
void WorldPhases<R>::LandCorners(W& w, Place self, KeyParticle<R>* particle, uint16_t mask,
                                 Place target, const Crossing<R>& at, Vec3<R> velocity,
                                 StepImpact* impact) {
  KeyParticle<R>& p = *particle;
  const int before = Corners_Absorbed(p.absorbed);
  const int landing = Corners_Absorbed(mask);
  p.absorbed = static_cast<uint16_t>(p.absorbed | mask);
  // Exact a/A rule (eq. 3.3): after a of A corners, a/A of the entry volume has gone
  // (floor), so the last corner takes exactly what is left. The shares of corners landing
  // together add up to the difference of the floors at either end.
  const int corners = w.params_.corners;
  const int64_t v0 = p.entry_volume_ul;
  const int64_t moved = v0 * (before + landing) / corners - v0 * before / corners;
  Transfer(w, self, target, moved, &at);
  // The landing excites the surface at the particle's centre (its landing point), the
  // ring's corners only share its volume out: one impact a step of all it moved into that
  // container this step.
  if (target.IsContainer()) {
    if (target.index != impact->container) impact->Flush(w, p.position, velocity);
    impact->container = target.index;
    impact->ul += moved;
  }
}

// `self` is the particle's place (a key particle or a droplet).
template <class R>
Place WorldPhases<R>::AbsorbCorners(W& w, Place self, const EnvelopeRing<R>& ring,
                                    bool first_of_segment, const CornerHint& hint) {
  KeyParticle<R>& p =
      self.kind == PlaceKind::kDroplet ? w.droplets_.At(self.index) : w.particles_.At(self.index);
  const int corners = w.params_.corners;
  if (!InBounds(w, p.position)) {
    // Runaway: it left the world's bounds, away from everything. All of it is spilled, in
    // every scalar type alike (in Q16.16 it would soon wrap round the world).
    if (p.absorbed == 0) p.entry_volume_ul = p.volume_ul;
    p.absorbed = static_cast<uint16_t>((1u << corners) - 1u);
    Transfer(w, self, Place::Ground(), p.volume_ul);
    return Place::Ground();
  }
  const Vec3<R> motion = p.position - p.previous;
  if (p.origin != kOriginTap && (p.flags & kParticleLeftOrigin) == 0) {
    // Liquid poured from a container may enter it again only once its whole ring has been
    // outside the container's sphere: new outflow sits on the rim at the surface's height,
    // and its ring reaches back inside and below that surface.
    const ContainerState<R>& o = w.containers_[Origin_Container(p.origin)];
    if (Length(p.position - o.pose.position) > o.sphere_radius + ring.radius) {
      p.flags |= kParticleLeftOrigin;
    }
  }
  // Broad phase: a particle whose ring, over this step's motion, is clear of the ground and
  // of every container's sphere has no corner to test.
  const R reach = ring.radius + Max(Abs(motion.x), Max(Abs(motion.y), Abs(motion.z)));
  bool near = !(p.position.y - reach > w.ground_y_);
  for (int k = 0; k < w.container_count_ && !near; ++k) {
    const ContainerState<R>& c = w.containers_[k];
    const R r = c.sphere_radius + reach;
    near =
        !(Abs(p.position.x - c.pose.position.x) > r || Abs(p.position.y - c.pose.position.y) > r ||
          Abs(p.position.z - c.pose.position.z) > r);
  }
  if (!near) return Place::Nowhere();
  Place first_contact = Place::Nowhere();
  StepImpact impact;
  if (hint.all_in) {
    // Every corner is inside the container's inner shape and at or below its liquid's
    // surface (HintFor): they all land there now, as the rule takes them one by one.
    const Place target = Place::Container(hint.container);
    if (p.absorbed == 0) {
      first_contact = target;
      if ((p.flags & kParticleDroplet) == 0 && w.droplets_.capacity() > 0) {
        Splash(w, self.index, target, first_of_segment);
      }
      p.entry_volume_ul = p.volume_ul;
    }
    const Vec3<R> velocity = motion * FromInt<R>(w.step_hz_);
    const uint16_t all = static_cast<uint16_t>((1u << corners) - 1u);
    LandCorners(w, self, &p, static_cast<uint16_t>(all & ~p.absorbed), target,
                Crossing<R>{p.position, velocity}, velocity, &impact);
    impact.Flush(w, p.position, velocity);
    return first_contact;
  }
  // With a container to decide by: its index, and whether a corner may lie above its rim's
  // plane or below its bottom (then that corner's height in the container's frame is looked
  // at first).
  const int by = hint.container;
  const bool by_height = by >= 0 && (hint.rim || hint.bottom || hint.test_one);
  const R liquid_top = by >= 0 ? SurfaceHeight(w, Place::Container(by)) : R();
  // A ring wholly inside the world's bounds: the ground's rule needs a corner's height alone.
  const R bound = ring.radius + ring.radius * Lit<R>(1.0 / 64) + Lit<R>(0.01);
  const bool ring_in_bounds = InBounds(w, ring.center - Vec3<R>{bound, bound, bound}) &&
                              InBounds(w, ring.center + Vec3<R>{bound, bound, bound});
  Vec3<R> velocity{};  // cm/s, this step's motion: once a corner has landed
  bool have_velocity = false;
  // Corners landing in the same place one after another move their shares in one transfer.
  Place pending = Place::Nowhere();
  uint16_t pending_mask = 0;
  auto land_pending = [&]() {
    if (pending_mask == 0) return;
    LandCorners(w, self, &p, pending_mask, pending, Crossing<R>{p.position, velocity}, velocity,
                &impact);
    pending_mask = 0;
  };
  for (int k = 0; k < corners; ++k) {
    if ((p.absorbed >> k) & 1u) continue;
    // The corner's height first (the same operations as the whole corner's y): where a
    // container's level or the ground decides, it is all that is needed.
    const R cos_k = w.ring_cos_[k], sin_k = w.ring_sin_[k];
    const R corner_y = ring.center.y + (ring.ref.y * cos_k + ring.side.y * sin_k) * ring.radius;
    int mode = by;
    bool through = false;
    Vec3<R> corner{};
    bool have_corner = false;
    auto whole = [&]() {
      if (!have_corner) {
        corner = ring.center + (ring.ref * cos_k + ring.side * sin_k) * ring.radius;
        have_corner = true;
      }
      return corner;
    };
    if (by_height && hint.test_one) {
      // The one container near, by its gate; the rule where that cannot tell.
      const ContainerState<R>& c = w.containers_[by];
      const Vec3<R> at = whole();
      const OneWall o = CornerAgainst(*hint.gate, at - c.pose.position,
                                      (at - motion) - c.pose.position, hint.may_wall);
      mode = o == OneWall::kIn ? by : o == OneWall::kOut ? kNoContainer : kTestCorners;
    } else if (by_height) {
      // Well below the rim's plane and above the bottom it is inside; well above the plane,
      // outside and not through it (the rule looks no further); well below the bottom, it
      // went through it if the ring was inside a step ago; within the margin of rounding of
      // either, the whole rule decides.
      const ContainerState<R>& c = w.containers_[by];
      const R qy = ToFrame(c, whole() - c.pose.position).y;
      const R margin = Lit<R>(0.01);
      if (hint.rim && !(qy < c.half_height - margin)) {
        mode = qy > c.half_height + margin ? kNoContainer : kTestCorners;
      } else if (hint.bottom && !(qy > hint.bottom_y + margin)) {
        through = hint.was_inside && qy < hint.bottom_y - margin;
        mode = kTestCorners;
      }
    }
    Place target;
    if (through) {
      target = Place::Container(by);  // the wall rule (TargetAt)
    } else if (mode == kTestCorners) {
      const Vec3<R> at = whole();
      target = TargetAt(w, at, at - motion, p.origin, p.flags);
    } else if (mode >= 0 && !(corner_y > liquid_top)) {
      target = Place::Container(mode);
    } else {  // as TargetAt ends when no container takes the corner
      target = !(corner_y > w.ground_y_) || (!ring_in_bounds && !InBounds(w, whole()))
                   ? Place::Ground()
                   : Place::Nowhere();
    }
    if (target.IsNowhere()) continue;
    if (p.absorbed == 0 && pending_mask == 0) {
      first_contact = target;
      if ((p.flags & kParticleDroplet) == 0 && w.droplets_.capacity() > 0) {
        Splash(w, self.index, target, first_of_segment);
      }
      p.entry_volume_ul = p.volume_ul;
    }
    if (!have_velocity) velocity = motion * FromInt<R>(w.step_hz_), have_velocity = true;
    if (pending_mask != 0 && (target.kind != pending.kind || target.index != pending.index)) {
      land_pending();
    }
    pending = target;
    pending_mask = static_cast<uint16_t>(pending_mask | (1u << k));
  }
  land_pending();
  impact.Flush(w, p.position, velocity);
  return first_contact;
}

template <class R>
void WorldPhases<R>::Convert(W& w) {
  if (w.segments_.last() == 0) return;  // nothing falling
  const int corners = w.params_.corners;
  NearGates gates;
  GatesFor(w, &gates);
  for (uint16_t ss = 1; ss <= w.segments_.last(); ++ss) {
    if (!w.segments_.AliveAt(ss)) continue;
    Segment<R>* seg = &w.segments_.At(ss);
    // Collect this step's absorptions first, then apply them: removing particles while
    // walking the rings would change the rings.
    uint16_t emptied[kMaxRingCorners * 4];
    int emptied_count = 0;
    Envelope_ForEachRing(w, *seg, [&](const EnvelopeRing<R>& ring) {
      KeyParticle<R>& p = w.particles_.At(ring.slot);
      const bool first = (seg->flags & kSegmentFirstSplashDone) == 0;
      CornerHint hint;
      const Place contact = HintFor(w, gates, &p, ring.radius, &hint)
                                ? AbsorbCorners(w, Place::Particle(ring.slot), ring, first, hint)
                                : Place::Nowhere();
      if (!contact.IsNowhere()) {
        seg->flags |= kSegmentFirstSplashDone;  // the segment's first landing is past
        if (ring.slot == seg->front) {
          seg->flags |= kSegmentFrontLanded;
          seg->land_y = SurfaceHeight(w, contact);
        }
      }
      if (Corners_Absorbed(p.absorbed) >= corners && emptied_count < kMaxRingCorners * 4) {
        emptied[emptied_count++] = ring.slot;
      }
    });
    for (int i = 0; i < emptied_count; ++i) RemoveParticle(w, emptied[i]);
  }
}

#define SHIZUKU_X(R)                                                                               \
  template void WorldPhases<R>::LandCorners(World<R>&, Place, KeyParticle<R>*, uint16_t, Place,    \
                                            const Crossing<R>&, Vec3<R>,                           \
                                            typename WorldPhases<R>::StepImpact*);                 \
  template void WorldPhases<R>::GatesFor(const World<R>&, typename WorldPhases<R>::NearGates*);    \
  template bool WorldPhases<R>::HintFor(World<R>&, const typename WorldPhases<R>::NearGates&,      \
                                        KeyParticle<R>*, R, typename WorldPhases<R>::CornerHint*); \
  template Place WorldPhases<R>::TargetAt(const World<R>&, Vec3<R>, Vec3<R>, uint8_t, uint8_t);    \
  template R WorldPhases<R>::SurfaceHeight(const World<R>&, Place);                                \
  template bool WorldPhases<R>::InBounds(const World<R>&, Vec3<R>);                                \
  template Place WorldPhases<R>::AbsorbCorners(World<R>&, Place, const EnvelopeRing<R>&, bool,     \
                                               const typename WorldPhases<R>::CornerHint&);        \
  template void WorldPhases<R>::Convert(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
