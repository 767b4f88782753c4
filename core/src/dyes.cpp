// Dyes (dyes.h): which colours of a scene are dyes, each place's amounts at the start, and
// the ledgers. Amounts change only in Transfer (transfer.cpp).
#include "shizuku/dyes.h"

#include "dye_field_internal.h"

namespace shizuku {

bool Dyes_IsClear(const Rgba& c) {
  return c.r.e6 == 1000000 && c.g.e6 == 1000000 && c.b.e6 == 1000000;
}

int Dyes_Find(const Rgba* colors, int count, const Rgba& c) {
  for (int d = 0; d < count; ++d) {
    if (colors[d].r.e6 == c.r.e6 && colors[d].g.e6 == c.g.e6 && colors[d].b.e6 == c.b.e6) return d;
  }
  return -1;
}

int Dyes_Collect(const SceneDesc& desc, Rgba* colors) {
  Rgba seen[kMaxDyes + 1];
  int count = 0;
  auto add = [&](const Rgba& c) {
    if (Dyes_IsClear(c) || Dyes_Find(seen, count < kMaxDyes ? count : kMaxDyes, c) >= 0) return;
    if (count < kMaxDyes) {
      seen[count] = c;
      if (colors != nullptr) colors[count] = c;
    }
    ++count;
  };
  for (int i = 0; i < desc.source_count; ++i) add(desc.sources[i].color);
  for (int i = 0; i < desc.container_count; ++i) {
    if (desc.containers[i].volume_ul > 0) add(desc.containers[i].color);
  }
  return count;
}

namespace {
// A pool's slots are 1..capacity: its amounts are indexed by slot (slot 0 unused).
size_t Slots(uint16_t capacity) {
  return capacity > 0 ? static_cast<size_t>(capacity) + 1 : 0;
}
}  // namespace

template <class R>
size_t WorldPhases<R>::DyeBytes(const SceneDesc& desc, const WorldCapacity& cap) {
  if ((desc.features & kFeatureColor) == 0) return 0;
  const int n = Dyes_Collect(desc, nullptr);
  if (n == 0) return 0;  // clear water only: nothing to carry
  const size_t count = static_cast<size_t>(n > kMaxDyes ? kMaxDyes : n);
  return Arena::BytesFor<DyeState>(1) +
         Arena::BytesFor<int8_t>(static_cast<size_t>(desc.source_count)) +
         Arena::BytesFor<int64_t>(count * static_cast<size_t>(desc.container_count)) +
         Arena::BytesFor<int32_t>(count * Slots(cap.particles)) +
         Arena::BytesFor<int32_t>(count * Slots(cap.droplets)) +
         Arena::BytesFor<int32_t>(count * Slots(cap.grains)) +
         static_cast<size_t>(desc.container_count) *
             DyeField_Bytes<R>(desc, static_cast<int>(count)) +
         DyeField_ScratchBytes<R>(desc, static_cast<int>(count));
}

template <class R>
bool WorldPhases<R>::InitDyes(W& w, const SceneDesc& desc) {
  w.dyes_ = nullptr;
  if ((desc.features & kFeatureColor) == 0) return true;
  Rgba colors[kMaxDyes];
  const int n = Dyes_Collect(desc, colors);
  if (n > kMaxDyes) return false;
  if (n == 0) return true;  // clear water only: no dye, no cost
  const int count = n;
  DyeState* s = w.arena_.template TakeArray<DyeState>(1);
  if (s == nullptr) return false;
  *s = DyeState{};
  s->count = count;
  for (int d = 0; d < n; ++d) s->color[d] = colors[d];
  const size_t k = static_cast<size_t>(count);
  s->source_dye = w.arena_.template TakeArray<int8_t>(static_cast<size_t>(w.source_count_));
  s->container = w.arena_.template TakeArray<int64_t>(k * static_cast<size_t>(w.container_count_));
  const size_t particles = k * Slots(w.capacity_.particles);
  const size_t droplets = k * Slots(w.capacity_.droplets);
  const size_t grains = k * Slots(w.capacity_.grains);
  s->particle = w.arena_.template TakeArray<int32_t>(particles);
  s->droplet = w.arena_.template TakeArray<int32_t>(droplets);
  s->grain = w.arena_.template TakeArray<int32_t>(grains);
  if (!w.arena_.Ok()) return false;
  for (int i = 0; i < w.source_count_; ++i) {
    const Rgba& c = desc.sources[i].color;
    s->source_dye[i] = static_cast<int8_t>(Dyes_IsClear(c) ? -1 : Dyes_Find(s->color, n, c));
  }
  for (size_t i = 0; i < k * static_cast<size_t>(w.container_count_); ++i) s->container[i] = 0;
  for (size_t i = 0; i < particles; ++i) s->particle[i] = 0;
  for (size_t i = 0; i < droplets; ++i) s->droplet[i] = 0;
  for (size_t i = 0; i < grains; ++i) s->grain[i] = 0;
  for (int i = 0; i < w.container_count_; ++i) {
    const ContainerDesc& c = desc.containers[i];
    if (c.volume_ul <= 0 || Dyes_IsClear(c.color)) continue;
    const int d = Dyes_Find(s->color, n, c.color);
    s->container[static_cast<size_t>(i) * k + static_cast<size_t>(d)] = c.volume_ul;
    s->initial[d] += c.volume_ul;
  }
  w.dyes_ = s;
  return InitDyeFields(w, desc);
}

template <class R>
DyeLedger World<R>::DyeLedgerOf(int d) const {
  DyeLedger l{};
  if (dyes_ == nullptr || d < 0 || d >= dyes_->count) return l;
  const int k = dyes_->count;
  l.initial = dyes_->initial[d];
  l.emitted = dyes_->emitted[d];
  for (int i = 0; i < container_count_; ++i) l.containers += dyes_->container[i * k + d];
  for (uint16_t s = 1; s <= particles_.last(); ++s) {
    if (particles_.AliveAt(s)) l.falling += dyes_->particle[s * k + d];
  }
  for (uint16_t s = 1; s <= grains_.last(); ++s) {
    if (grains_.AliveAt(s)) l.falling += dyes_->grain[s * k + d];
  }
  for (uint16_t s = 1; s <= droplets_.last(); ++s) {
    if (droplets_.AliveAt(s)) l.droplets += dyes_->droplet[s * k + d];
  }
  l.ground = dyes_->ground[d];
  l.error = l.initial + l.emitted - (l.containers + l.falling + l.droplets + l.ground);
  return l;
}

#define SHIZUKU_X(R)                                                                \
  template size_t WorldPhases<R>::DyeBytes(const SceneDesc&, const WorldCapacity&); \
  template bool WorldPhases<R>::InitDyes(World<R>&, const SceneDesc&);              \
  template DyeLedger World<R>::DyeLedgerOf(int) const;
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
