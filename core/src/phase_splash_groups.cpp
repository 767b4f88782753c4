// Splash groups (thesis ch. 3.5.1; splash_groups.h): with ModelParams::splash_groups, a
// landing particle that splashes (the same thresholds, the same n and volume as
// phase_splash.cpp, eq. 3.4-3.5) makes one group: a control particle in the droplet pool
// holding the splash's whole volume, at the centre of where its n droplets would be placed,
// with the same launch speed, and a record of the elliptic cylinder they are drawn in. The
// group flies as one droplet (Move) and lands by the exact a/A corner rule (AbsorbCorners)
// of a horizontal elliptic ring sized to its spread, never splashing again: a group over a
// rim shares its volume between the container and the outside, every µL through Transfer.
#include "shizuku/splash_groups.h"
#include "world_phases.h"

namespace shizuku {

template <class R>
size_t WorldPhases<R>::GroupBytes(const WorldCapacity& cap) {
  if (cap.groups == 0 || cap.droplets == 0) return 0;
  return Arena::BytesFor<SplashGroup<R>>(cap.droplets + 1u);
}

template <class R>
bool WorldPhases<R>::InitGroups(W& w) {
  if (w.capacity_.groups == 0 || w.droplets_.capacity() == 0) return true;
  w.groups_ = w.arena_.template TakeArray<SplashGroup<R>>(w.droplets_.capacity() + 1u);
  if (w.groups_ == nullptr) return false;
  for (uint32_t s = 0; s <= w.droplets_.capacity(); ++s) w.groups_[s] = SplashGroup<R>{};
  w.params_.splash_groups = 1;
  return true;
}

template <class R>
void WorldPhases<R>::SplashAsGroup(W& w, uint16_t slot, Place target, bool first_of_segment) {
  // The splash as phase_splash.cpp's Splash makes it: when, how many, how large, how fast.
  SplashShape sh;
  if (!SplashShapeOf(w, slot, target, first_of_segment, &sh)) return;
  const int32_t total = sh.total, n = sh.n < 0xffff ? sh.n : 0xffff;
  // At least 0.1 mm: the ring's short axis is its long one scaled by short / long.
  const R long_r = Max(sh.long_r, Lit<R>(0.01)), short_r = Max(sh.short_r, Lit<R>(0.01));
  const R height = sh.height, rate = sh.rate;
  const Vec3<R> e1 = sh.e1, impact = sh.impact;

  const Handle h = w.droplets_.Create();
  if (h.IsNull()) {
    ++w.degrade_.droplet_pool_full;  // it all stays in the landing particle
    return;
  }
  SplashGroup<R>& g = w.groups_[h.slot()];
  g = SplashGroup<R>{};
  g.launch = impact;
  g.long_radius = long_r;
  g.short_radius = short_r;
  g.height = height;
  g.rate = rate;
  g.axis_x = e1.x;
  g.axis_z = e1.z;
  g.launch_ul = total;
  g.seed = NextRandom(w);
  g.count = static_cast<uint16_t>(n);
  // The control particle: the centre of the droplets' places (0.55 of the height up, the
  // ellipse's centre across), launched as each droplet is, at its offset times `rate`.
  KeyParticle<R>& d = *w.droplets_.Get(h);
  const Vec3<R> centre{R(), height * Lit<R>(0.55), R()};
  d.position = impact + centre;
  d.previous = d.position - centre * rate * w.dt_ + w.gdt2_ * Lit<R>(0.5);
  d.flags = kParticleDroplet | kParticleGroup;
  Transfer(w, Place::Particle(slot), Place::Droplet(h.slot()), total);
  w.droplets_created_ += n;
}

namespace {

// A group's ring now and at the last step: a horizontal ellipse about its centre, its radii
// the spread's at the ring fraction; corner k stands for the droplets nearest its angle.
template <class R>
struct GroupRing {
  Vec3<R> center, previous_center;
  Vec3<R> along, across;  ///< cm: corner k is at center + along cos + across sin
  Vec3<R> previous_along, previous_across;
};

template <class R>
GroupRing<R> GroupRingOf(const SplashGroup<R>& g, const KeyParticle<R>& p, int step_hz) {
  const R f = SplashGroup_RingFraction<R>();
  const Vec3<R> e1{g.axis_x, R(), g.axis_z}, e2{-g.axis_z, R(), g.axis_x};
  auto radii = [&](uint16_t age, Vec3<R>* along, Vec3<R>* across) {
    const R s = SatMul(SplashGroup_Spread(g, age, step_hz), f);
    *along = e1 * SatMul(g.long_radius, s);
    *across = e2 * SatMul(g.short_radius, s);
  };
  GroupRing<R> r;
  r.center = p.position;
  r.previous_center = p.previous;
  radii(p.age, &r.along, &r.across);
  radii(p.age > 0 ? static_cast<uint16_t>(p.age - 1) : p.age, &r.previous_along,
        &r.previous_across);
  return r;
}

}  // namespace

// The corner rule (AbsorbCorners, phase_convert.cpp) for a group's ring, which grows as it
// flies: a corner is tested along its own path from its place at the last step (a corner
// carried through a wall by the spread is the container's, as a droplet flying into the
// wall is), and a/A of the group's volume at its first contact goes wherever it landed.
template <class R>
void WorldPhases<R>::LandGroups(W& w) {
  const int corners = w.params_.corners;
  for (uint16_t s = 1; s <= w.droplets_.last(); ++s) {
    if (!w.droplets_.AliveAt(s)) continue;
    KeyParticle<R>& p = w.droplets_.At(s);
    if ((p.flags & kParticleGroup) == 0) {
      // A plain droplet (the knob turned on with droplets in flight): its own ring.
      EnvelopeRing<R> ring{};
      ring.center = p.position;
      ring.slot = s;
      ring.normal = Normalize(p.position - p.previous);
      if (ring.normal == Vec3_Zero<R>()) ring.normal = Vec3<R>{R(), FromInt<R>(-1), R()};
      ring.ref = Envelope_Perpendicular(ring.normal);
      ring.side = Cross(ring.normal, ring.ref);
      ring.radius = w.DropletRadius(s) * w.ring_scale_;
      AbsorbCorners(w, Place::Droplet(s), ring, false);
    } else if (!InBounds(w, p.position)) {
      Transfer(w, Place::Droplet(s), Place::Ground(), p.volume_ul);  // runaway: spilled
      p.absorbed = static_cast<uint16_t>((1u << corners) - 1u);
    } else {
      const GroupRing<R> r = GroupRingOf(w.groups_[s], p, w.step_hz_);
      // Broad phase: clear of the ground and of every container's sphere, nothing to test.
      const Vec3<R> m = p.position - p.previous;
      const R reach = Abs(r.along.x) + Abs(r.along.z) + Abs(r.across.x) + Abs(r.across.z) +
                      Max(Abs(m.x), Max(Abs(m.y), Abs(m.z)));
      bool near = !(p.position.y - reach > w.ground_y_);
      for (int k = 0; k < w.container_count_ && !near; ++k) {
        const ContainerState<R>& c = w.containers_[k];
        const R cr = c.sphere_radius + reach;
        near = !(Abs(p.position.x - c.pose.position.x) > cr ||
                 Abs(p.position.y - c.pose.position.y) > cr ||
                 Abs(p.position.z - c.pose.position.z) > cr);
      }
      StepImpact impact;  // as AbsorbCorners: one impact a step into each container
      const Vec3<R> velocity = m * FromInt<R>(w.step_hz_);
      for (int k = 0; k < corners && near; ++k) {
        if ((p.absorbed >> k) & 1u) continue;
        const R cs = w.ring_cos_[k], sn = w.ring_sin_[k];
        const Vec3<R> corner = r.center + r.along * cs + r.across * sn;
        const Vec3<R> before = r.previous_center + r.previous_along * cs + r.previous_across * sn;
        const Place target = TargetAt(w, corner, before, p.origin, p.flags);
        if (target.IsNowhere()) continue;
        if (p.absorbed == 0) p.entry_volume_ul = p.volume_ul;
        LandCorners(w, Place::Droplet(s), &p, static_cast<uint16_t>(1u << k), target,
                    Crossing<R>{corner, (corner - before) * FromInt<R>(w.step_hz_)}, velocity,
                    &impact);
      }
      impact.Flush(w, p.position, velocity);
    }
    if (Corners_Absorbed(p.absorbed) >= corners) {
      // The exact rule leaves nothing; should anything be left, it is spilled, not lost.
      Transfer(w, Place::Droplet(s), Place::Ground(), p.volume_ul);
      w.droplets_.Destroy(w.droplets_.HandleAt(s));
    }
  }
}

template <class R>
void WorldPhases<R>::HashGroups(const W& w, Hasher* h) {
  for (uint16_t s = 1; s <= w.droplets_.last(); ++s) {
    if (!w.droplets_.AliveAt(s) || (w.droplets_.At(s).flags & kParticleGroup) == 0) continue;
    const SplashGroup<R>& g = w.groups_[s];
    h->Add(g.launch.x);
    h->Add(g.launch.y);
    h->Add(g.launch.z);
    h->Add(g.long_radius);
    h->Add(g.short_radius);
    h->Add(g.height);
    h->Add(g.rate);
    h->Add(g.axis_x);
    h->Add(g.axis_z);
    h->AddU32(static_cast<uint32_t>(g.launch_ul));
    h->AddU32(g.seed);
    h->AddU32(g.count);
    h->AddU32(w.droplets_.At(s).age);
  }
}

#define SHIZUKU_X(R)                                                             \
  template size_t WorldPhases<R>::GroupBytes(const WorldCapacity&);              \
  template bool WorldPhases<R>::InitGroups(World<R>&);                           \
  template void WorldPhases<R>::SplashAsGroup(World<R>&, uint16_t, Place, bool); \
  template void WorldPhases<R>::LandGroups(World<R>&);                           \
  template void WorldPhases<R>::HashGroups(const World<R>&, Hasher*);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
