// Phase "emitting": taps emit an exact share of their rate each step, and over-full
// containers pour their excess at the outflow point F (eq. 2.12-2.14). In the key-particle
// model the outflow joins the newest particle while it is within D of F (creation rule,
// eq. 3.1), else it starts a new one at the rear of the emitter's segment (MODEL.md §6).
#include "world_phases.h"

namespace shizuku {

template <class R>
void WorldPhases<R>::EmitSources(W& w, int64_t t) {
  for (int i = 0; i < w.source_count_; ++i) {
    SourceState<R>& s = w.sources_[i];
    bool open = s.input_open;
    if (s.has_open) {
      open = false;
      for (int k = 0; k < s.open_count; ++k) {
        if (ToMicros(s.open[k].from) <= t && t < ToMicros(s.open[k].to)) open = true;
      }
    }
    s.is_open = open;
    // What is due: what the pools refused before, and this step's share of the rate (the
    // remainder of rate / step_hz is carried, so the rate is kept exactly).
    typename W::Emitter& em = w.emitters_[i];
    int64_t amount = em.backlog_ul;
    em.backlog_ul = 0;
    if (open) {
      em.accum += s.rate_ul_s;
      amount += em.accum / w.step_hz_;
      em.accum %= w.step_hz_;
    }
    if (w.model_ == ModelKind::kConventional) {
      EmitGrains(w, i, amount, s.position, s.velocity, kOriginTap);
    } else {
      Emit(w, i, amount, s.position, s.velocity, kOriginTap);
    }
  }
}

template <class R>
void WorldPhases<R>::EmitOverflow(W& w) {
  for (int i = 0; i < w.container_count_; ++i) {
    ContainerState<R>& c = w.containers_[i];
    int64_t excess = c.volume_ul + c.displaced_ul - c.max_volume_ul;
    if (excess > c.volume_ul) excess = c.volume_ul;
    Vec3<R> velocity = c.velocity;
    if (excess > 0) {
      // Initial velocity (MODEL.md §4): the rim point's own motion plus a small spill
      // speed along the rim's downhill direction.
      // Within the speed limit: a container tilted fast while moving fast must not wrap.
      const Vec3<R> moved = c.rotation * c.outflow_local - c.previous_rotation * c.outflow_local;
      velocity = SatAdd(velocity, SatDiv(moved, w.dt_));
      const Vec3<R> rim_centre = c.pose.position + c.rotation * Vec3<R>{R(), c.half_height, R()};
      Vec3<R> out = c.outflow_world - rim_centre;
      out.y = R();
      velocity = LimitSpeed(SatAdd(velocity, Normalize(out) * w.params_.spill_speed));
    } else {
      excess = 0;
    }
    const int e = w.source_count_ + i;
    // A crest that rose above the rim (phase_waves.cpp) spills there, by the same path.
    int64_t crest = c.surface != nullptr ? c.surface->spill_ul : 0;
    if (crest > c.volume_ul - excess) crest = c.volume_ul - excess;
    if (crest > 0) {
      const WaveField<R>& f = *c.surface;
      if (w.model_ == ModelKind::kConventional) {
        EmitGrains(w, e, crest, f.spill_point, f.spill_velocity, Origin_OfContainer(i));
      } else {
        Emit(w, e, crest, f.spill_point, f.spill_velocity, Origin_OfContainer(i));
      }
      if (excess == 0) continue;  // the crest's particle stays its emitter's newest
    }
    if (w.model_ == ModelKind::kConventional) {
      EmitGrains(w, e, excess, c.outflow_world, velocity, Origin_OfContainer(i));
    } else {
      Emit(w, e, excess, c.outflow_world, velocity, Origin_OfContainer(i));
    }
  }
}

// What the pools cannot take is not emitted: a tap keeps it as backlog for the next step, a
// container keeps it inside (nothing is transferred). Either way no liquid is lost, and the
// degrade counters say it happened.
template <class R>
void WorldPhases<R>::Emit(W& w, int e, int64_t volume_ul, Vec3<R> point, Vec3<R> velocity,
                          uint8_t origin) {
  typename W::Emitter& em = w.emitters_[e];
  const Place from = Place::OfOrigin(e, origin);
  const Crossing<R> at{point, velocity};
  if (volume_ul <= 0) {
    // Nothing left this step: the next outflow starts a new segment (MODEL.md §6).
    if (Segment<R>* s = w.segments_.Get(em.segment)) s->emitter = kSegmentDetached;
    em.segment = kNullHandle;
    em.flowed = false;
    return;
  }
  if (volume_ul > kMaxParticleUl) {  // one particle holds at most this; the rest waits
    if (origin == kOriginTap) em.backlog_ul += volume_ul - kMaxParticleUl;
    volume_ul = kMaxParticleUl;
  }
  Segment<R>* seg = em.flowed ? w.segments_.Get(em.segment) : nullptr;
  if (seg == nullptr && em.flowed) em.segment = kNullHandle;  // its segment was consumed
  const uint16_t rear = seg != nullptr ? seg->rear : kNoSlot;
  // Whether the newest particle can take this much more (kMaxParticleUl).
  const bool rear_has_room =
      rear != kNoSlot && w.particles_.At(rear).volume_ul <= kMaxParticleUl - volume_ul;
  em.flowed = true;
  // Creation rule (eq. 3.1): the newest particle takes the outflow while within D of F.
  if (rear_has_room && !(Length(w.particles_.At(rear).position - point) > w.params_.key_distance)) {
    Transfer(w, from, Place::Particle(rear), volume_ul, &at);
    return;
  }
  if (seg == nullptr) {
    const Handle h = w.segments_.Create();
    if (h.IsNull()) {
      ++w.degrade_.segment_pool_full;
      if (origin == kOriginTap) em.backlog_ul += volume_ul;  // the tap holds it back
      return;
    }
    em.segment = h;
    seg = w.segments_.Get(h);
    seg->emitter = Segment_EmitterCode(e);
  }
  const Handle ph = w.particles_.Create();
  if (ph.IsNull()) {
    ++w.degrade_.particle_pool_full;
    if (rear_has_room) {  // the newest particle takes it, wherever it is
      Transfer(w, from, Place::Particle(rear), volume_ul, &at);
      return;
    }
    if (seg->count == 0) {
      w.segments_.Destroy(em.segment);
      em.segment = kNullHandle;
      em.flowed = false;
    }
    if (origin == kOriginTap) em.backlog_ul += volume_ul;
    return;
  }
  KeyParticle<R>& p = *w.particles_.Get(ph);
  p.position = point;
  // Verlet starts exact for constant acceleration when P(-dt) = P(0) - v dt + g dt^2 / 2:
  // then P(n dt) = P(0) + v n dt + g (n dt)^2 / 2 at every step.
  p.previous = point - velocity * w.dt_ + w.gdt2_ * Lit<R>(0.5);
  p.origin = origin;
  p.segment = em.segment.slot();
  p.older = seg->count > 0 ? seg->rear : kNoSlot;
  if (seg->count > 0)
    w.particles_.At(seg->rear).newer = ph.slot();
  else
    seg->front = ph.slot();
  seg->rear = ph.slot();
  ++seg->count;
  Transfer(w, from, Place::Particle(ph.slot()), volume_ul, &at);
}

#define SHIZUKU_X(R)                                             \
  template void WorldPhases<R>::EmitSources(World<R>&, int64_t); \
  template void WorldPhases<R>::EmitOverflow(World<R>&);         \
  template void WorldPhases<R>::Emit(World<R>&, int, int64_t, Vec3<R>, Vec3<R>, uint8_t);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
