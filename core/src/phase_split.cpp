// Phase "splitting": a falling stream breaks up into segments (3.2.3), and the topology of
// segments as particles leave them: removing a converted particle, cutting a segment in two.
#include "world_phases.h"

namespace shizuku {

// Breaking up (3.2.3): the measure s grows with the time the stream between two neighbours
// has been falling (and so with their distance) and shrinks with their volume: s = age / T,
// T = capillary_constant * r^1.5 the Rayleigh breakup time of a jet of their tube radius r.
// Where s > S the segment is cut, so a thin trickle breaks up sooner than a thick stream.
template <class R>
void WorldPhases<R>::Split(W& w) {
  for (uint16_t ss = 1; ss <= w.segments_.last(); ++ss) {
    if (!w.segments_.AliveAt(ss)) continue;
    uint16_t s = w.segments_.At(ss).front;
    R radius = s != kNoSlot ? w.TubeRadius(s) : R();  // s's, carried along the walk
    while (s != kNoSlot) {
      const KeyParticle<R>& p = w.particles_.At(s);
      const uint16_t next = p.newer;
      if (next == kNoSlot) break;
      const R next_radius = w.TubeRadius(next);
      const R breakup = BreakupTimeOf(w, radius, next_radius);
      const R age = w.dt_ * FromInt<R>(w.particles_.At(next).age);  // the younger one's
      if (age > breakup) {
        CutAfter(w, ss, s);
        break;  // the rest is a segment of its own now, visited later or next step
      }
      s = next, radius = next_radius;
    }
  }
}

// Removes a particle whose volume is all gone; splits its segment if it was in the middle.
template <class R>
void WorldPhases<R>::RemoveParticle(W& w, uint16_t slot) {
  KeyParticle<R>& p = w.particles_.At(slot);
  const uint16_t ss = p.segment;
  Segment<R>& seg = w.segments_.At(ss);
  // The exact rule leaves nothing; should anything be left, it is spilled, not lost.
  Transfer(w, Place::Particle(slot), Place::Ground(), p.volume_ul);
  const uint16_t older = p.older, newer = p.newer;
  if (older != kNoSlot && newer != kNoSlot) {
    if (CutAfter(w, ss, slot)) {  // slot is now the rear of the front part: drop it
      seg.rear = older;
      w.particles_.At(older).newer = kNoSlot;
    } else {  // no segment to split into: join its neighbours, the stream stays whole
      w.particles_.At(older).newer = newer;
      w.particles_.At(newer).older = older;
    }
    --seg.count;
  } else {
    if (older != kNoSlot) w.particles_.At(older).newer = kNoSlot;
    if (newer != kNoSlot) w.particles_.At(newer).older = kNoSlot;
    if (seg.front == slot) seg.front = newer;
    if (seg.rear == slot) seg.rear = older;
    --seg.count;
    if (seg.count == 0) {
      if (seg.emitter != kSegmentDetached) {
        w.emitters_[Segment_Emitter(seg.emitter)].segment = kNullHandle;
        w.emitters_[Segment_Emitter(seg.emitter)].flowed = false;
      }
      w.segments_.Destroy(w.segments_.HandleAt(ss));
    }
  }
  w.particles_.Destroy(w.particles_.HandleAt(slot));
}

// Cuts segment `ss` between particle `slot` and its newer neighbour: the newer part becomes
// a new segment that keeps the emitter (it is the part still joined to the spout).
template <class R>
bool WorldPhases<R>::CutAfter(W& w, uint16_t ss, uint16_t slot) {
  KeyParticle<R>& p = w.particles_.At(slot);
  const uint16_t first_new = p.newer;
  if (first_new == kNoSlot) return false;
  const Handle h = w.segments_.Create();
  if (h.IsNull()) {
    ++w.degrade_.segment_pool_full;  // stays one segment: drawn joined, no liquid lost
    return false;
  }
  Segment<R>& seg = w.segments_.At(ss);
  Segment<R>& tail = *w.segments_.Get(h);
  tail.front = first_new;
  tail.rear = seg.rear;
  tail.emitter = seg.emitter;
  if (seg.emitter != kSegmentDetached) w.emitters_[Segment_Emitter(seg.emitter)].segment = h;
  seg.emitter = kSegmentDetached;
  seg.rear = slot;
  p.newer = kNoSlot;
  w.particles_.At(first_new).older = kNoSlot;
  uint16_t n = 0;
  for (uint16_t s = first_new; s != kNoSlot; s = w.particles_.At(s).newer) {
    w.particles_.At(s).segment = h.slot();
    ++n;
  }
  tail.count = n;
  seg.count = static_cast<uint16_t>(seg.count - n);
  return true;
}

#define SHIZUKU_X(R)                                                 \
  template void WorldPhases<R>::Split(World<R>&);                    \
  template void WorldPhases<R>::RemoveParticle(World<R>&, uint16_t); \
  template bool WorldPhases<R>::CutAfter(World<R>&, uint16_t, uint16_t);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
