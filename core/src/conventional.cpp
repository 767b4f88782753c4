// The conventional model (MODEL.md §9), the thesis's baseline: outflow becomes N equal
// particles per mL that fly with a small random spread and convert whole when they reach a
// surface (the same place test as a key particle's corner). Its phases run only in a world
// whose scene names `model = conventional`.
#include "world_phases.h"

namespace shizuku {

// Outflow becomes ceil(V / q) equal particles (q = 1000 / N µL), the volume shared out to
// the µL, spread a little around F. What finds no particle waits: in the tap (backlog), or
// in the container it would have left (nothing is transferred).
template <class R>
void WorldPhases<R>::EmitGrains(W& w, int e, int64_t volume_ul, Vec3<R> point, Vec3<R> velocity,
                                uint8_t origin) {
  if (volume_ul <= 0) return;
  const Place from = Place::OfOrigin(e, origin);
  const Crossing<R> at{point, velocity};
  const int64_t n = (volume_ul + w.grain_ul_ - 1) / w.grain_ul_;
  int64_t left = volume_ul;
  for (int64_t i = 0; i < n; ++i) {
    const Handle h = w.grains_.Create();
    if (h.IsNull()) {
      ++w.degrade_.particle_pool_full;
      if (origin == kOriginTap) w.emitters_[e].backlog_ul += left;
      return;
    }
    const int64_t share = volume_ul / n + (i < volume_ul % n ? 1 : 0);
    Grain<R>& g = *w.grains_.Get(h);
    const Vec3<R> jitter{RandomSigned(w) * w.params_.spread, RandomSigned(w) * w.params_.spread,
                         RandomSigned(w) * w.params_.spread};
    g.position = point + jitter;
    g.previous = g.position - velocity * w.dt_ + w.gdt2_ * Lit<R>(0.5);
    g.origin = origin;
    Transfer(w, from, Place::Grain(h.slot()), share, &at);
    left -= share;
  }
}

template <class R>
void WorldPhases<R>::MoveGrains(W& w) {
  for (uint16_t s = 1; s <= w.grains_.last(); ++s) {
    if (!w.grains_.AliveAt(s)) continue;
    Grain<R>& g = w.grains_.At(s);
    // eq. 2.1 with the random spread R(t).
    const Vec3<R> jitter{RandomSigned(w) * w.params_.spread, RandomSigned(w) * w.params_.spread,
                         RandomSigned(w) * w.params_.spread};
    const Vec3<R> next =
        g.position + LimitStep((g.position - g.previous) + w.gdt2_ + jitter, w.max_step_);
    g.previous = g.position;
    g.position = next;
  }
}

template <class R>
void WorldPhases<R>::ConvertGrains(W& w) {
  for (uint16_t s = 1; s <= w.grains_.last(); ++s) {
    if (!w.grains_.AliveAt(s)) continue;
    Grain<R>& g = w.grains_.At(s);
    if (g.origin != kOriginTap && (g.flags & kParticleLeftOrigin) == 0) {
      const ContainerState<R>& o = w.containers_[Origin_Container(g.origin)];
      if (Length(g.position - o.pose.position) > o.sphere_radius) g.flags |= kParticleLeftOrigin;
    }
    const Place target = TargetAt(w, g.position, g.previous, g.origin, g.flags);
    if (target.IsNowhere()) continue;
    const Crossing<R> at{g.position, (g.position - g.previous) * FromInt<R>(w.step_hz_)};
    Transfer(w, Place::Grain(s), target, g.volume_ul, &at);
    if (target.IsContainer()) {
      Impact(w, target.index, g.position, (g.position - g.previous) * FromInt<R>(w.step_hz_),
             g.volume_ul);
    }
    w.grains_.Destroy(w.grains_.HandleAt(s));
  }
}

#define SHIZUKU_X(R)                                                                            \
  template void WorldPhases<R>::EmitGrains(World<R>&, int, int64_t, Vec3<R>, Vec3<R>, uint8_t); \
  template void WorldPhases<R>::MoveGrains(World<R>&);                                          \
  template void WorldPhases<R>::ConvertGrains(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
