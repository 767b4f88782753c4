// The state hash: FNV-1a over every state value of a world, in a fixed byte order, so that
// determinism is tested (tests/test_world.cpp pins it on every architecture), not claimed.
#include "shizuku/hash.h"
#include "shizuku/world.h"
#include "world_phases.h"

namespace shizuku {

namespace {
void AddConcentration(Hasher* h, DyeQ30 c) {
  h->AddU32(static_cast<uint32_t>(c.raw));
}
template <class T>
void AddConcentration(Hasher* h, T c) {
  h->Add(c);
}
}  // namespace

template <class R>
uint64_t World<R>::StateHash() const {
  Hasher h;
  h.AddI64(steps_);
  h.AddU32(rng_state_);
  h.AddI64(emitted_ul_);
  h.AddI64(ground_ul_);
  h.AddI64(falling_ul_);
  h.AddI64(droplets_ul_);
  h.AddI64(droplets_created_);
  auto add_pose = [&h](const Pose<R>& p) {
    h.Add(p.position.x);
    h.Add(p.position.y);
    h.Add(p.position.z);
    h.AddU32(p.theta.turn);
    h.AddU32(p.phi.turn);
    h.AddU32(p.psi.turn);
  };
  for (int i = 0; i < container_count_; ++i) {
    const ContainerState<R>& c = containers_[i];
    add_pose(c.pose);
    h.Add(c.velocity.x);
    h.Add(c.velocity.y);
    h.Add(c.velocity.z);
    h.AddI64(c.volume_ul);
    h.AddI64(c.displaced_ul);
    h.Add(c.level);
    h.AddU8(static_cast<uint8_t>((c.input_driven ? 1 : 0) | (c.pose_pending ? 2 : 0)));
  }
  // Concave containers' parts and flows (parts.h): only scenes that have one hash them.
  for (int i = 0; i < container_count_; ++i) {
    const ContainerParts<R>* ps = containers_[i].parts;
    if (ps == nullptr) continue;
    h.AddI64(containers_[i].flow_ul);
    for (int k = 0; k < ps->count; ++k) {
      h.AddI64(ps->part[k].volume_ul);
      h.Add(ps->part[k].level);
    }
    for (int j = 0; j + 1 < ps->count; ++j) {
      const PartFlow<R>& f = ps->flow[j];
      h.AddI64(f.transit_ul);
      h.AddI64(f.glug_ul);
      h.Add(f.glug_wait);
      h.AddU32(f.glugs);
      const FlowPackets* q = ps->packets != nullptr ? ps->packets + j : nullptr;
      for (int m = 0; q != nullptr && m < q->count; ++m) {
        const int slot = (q->head + m) % kFlowPackets;
        h.AddU32(static_cast<uint32_t>(q->ul[slot]));
        h.AddI64(q->due[slot]);
      }
    }
  }
  // The surfaces and rods exist only in scenes that name them: other scenes hash as before.
  for (int i = 0; i < container_count_; ++i) {
    const WaveField<R>* f = containers_[i].surface;
    if (f == nullptr) continue;
    const int cells = f->n * f->n;
    for (int k = 0; k < cells; ++k) {
      h.AddU32(static_cast<uint32_t>(f->u[k]));
      h.AddU32(static_cast<uint32_t>(f->qx[k]));
      h.AddU32(static_cast<uint32_t>(f->qz[k]));
    }
    h.Add(f->omega);
    h.Add(f->core);
    h.AddI64(f->spilled_ul);
  }
  for (int i = 0; i < rod_count_; ++i) add_pose(rods_[i].pose);
  // The dyes (with `color`): every place's amounts, live slots only.
  if (solutes_ != nullptr) {
    const SoluteState<R>& s = *solutes_;
    const int k = s.count;
    for (int i = 0; i < container_count_ * k; ++i) h.AddI64(s.container[i]);
    for (int i = 0; i < container_count_; ++i) h.Add(s.container_ph[i]);
    auto add_rows = [&h, k](const int64_t* rows, const auto& pool) {
      for (uint16_t t = 1; t <= pool.last(); ++t) {
        if (!pool.AliveAt(t)) continue;
        for (int j = 0; j < k; ++j) h.AddI64(rows[t * k + j]);
      }
    };
    add_rows(s.particle, particles_);
    add_rows(s.droplet, droplets_);
    add_rows(s.grain, grains_);
    for (int j = 0; j < k; ++j) h.AddI64(s.ground[j]), h.AddI64(s.emitted[j]);
    for (int i = 0; i < source_count_ * k; ++i) h.AddI64(s.source_carry[i]);
  }
  if (dyes_ != nullptr) {
    const int k = dyes_->count;
    for (int i = 0; i < container_count_ * k; ++i) h.AddI64(dyes_->container[i]);
    auto add_rows = [&](const int32_t* a, auto& pool) {
      for (uint16_t s = 1; s <= pool.last(); ++s) {
        if (!pool.AliveAt(s)) continue;
        for (int d = 0; d < k; ++d) h.AddU32(static_cast<uint32_t>(a[s * k + d]));
      }
    };
    add_rows(dyes_->particle, particles_);
    add_rows(dyes_->droplet, droplets_);
    add_rows(dyes_->grain, grains_);
    for (int d = 0; d < k; ++d) h.AddI64(dyes_->ground[d]), h.AddI64(dyes_->emitted[d]);
    // Where the dye is in each container: every concentration of its grid.
    for (int i = 0; i < container_count_; ++i) {
      const DyeField<R>* f = containers_[i].dye_field;
      if (f == nullptr) continue;
      h.AddU8(f->asleep ? 1 : 0);
      h.AddU8(f->any_pending ? 1 : 0);
      h.AddI64(f->since_update);
      for (int q = 0; q < f->n * f->n * (2 + k) && f->any_pending; ++q) h.AddI64(f->pending[q]);
      for (int q = 0; q < f->n * f->n * f->layers * k; ++q) AddConcentration(&h, f->c[q]);
    }
  }
  for (int i = 0; i < source_count_; ++i) {
    h.AddU8(sources_[i].is_open ? 1 : 0);
    h.AddU8(sources_[i].input_open ? 1 : 0);
  }
  for (int i = 0; i < source_count_ + container_count_; ++i) {
    h.AddU32(emitters_[i].segment.bits);
    h.AddI64(emitters_[i].backlog_ul);
    h.AddI64(emitters_[i].accum);
    h.AddU8(emitters_[i].flowed ? 1 : 0);
  }
  auto add_particle = [&h](uint16_t slot, const KeyParticle<R>& p) {
    h.AddU32(slot);
    h.Add(p.position.x);
    h.Add(p.position.y);
    h.Add(p.position.z);
    h.Add(p.previous.x);
    h.Add(p.previous.y);
    h.Add(p.previous.z);
    h.AddU32(static_cast<uint32_t>(p.volume_ul));
    h.AddU32(p.absorbed);
  };
  for (uint16_t s = 1; s <= particles_.last(); ++s) {
    if (!particles_.AliveAt(s)) continue;
    const KeyParticle<R>& p = particles_.At(s);
    add_particle(s, p);
    h.AddU32(p.age);
    h.AddU32(static_cast<uint32_t>(p.older) << 16 | p.newer);
  }
  for (uint16_t s = 1; s <= droplets_.last(); ++s) {
    if (droplets_.AliveAt(s)) add_particle(s, droplets_.At(s));
  }
  if (groups_ != nullptr) WorldPhases<R>::HashGroups(*this, &h);  // with `groups`
  for (uint16_t s = 1; s <= grains_.last(); ++s) {
    if (!grains_.AliveAt(s)) continue;
    const Grain<R>& g = grains_.At(s);
    h.AddU32(s);
    h.Add(g.position.x);
    h.Add(g.position.y);
    h.Add(g.position.z);
    h.AddU32(static_cast<uint32_t>(g.volume_ul));
  }
  for (uint16_t s = 1; s <= segments_.last(); ++s) {
    if (!segments_.AliveAt(s)) continue;
    const Segment<R>& g = segments_.At(s);
    h.AddU32(s);
    h.AddU32(static_cast<uint32_t>(g.front) << 16 | g.rear);
    h.AddU32(static_cast<uint32_t>(g.count) << 16 | static_cast<uint32_t>(g.emitter) << 8 |
             g.flags);
    h.Add(g.land_y);
  }
  return h.value();
}

template uint64_t World<Fixed>::StateHash() const;
template uint64_t World<float>::StateHash() const;
template uint64_t World<double>::StateHash() const;

}  // namespace shizuku
