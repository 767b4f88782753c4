// Phase: chemistry (`features = chemistry`, chemistry.h). At the end of a step, the pH of
// every place whose composition changed since its last solve: containers that received
// liquid, falling liquid that merged into a place already holding some, and the ground. A place
// that is only poured from keeps its pH (its mixture is the same), and an empty place that receives
// liquid takes the pH of what it received (transfer.cpp), so the solve runs only where two
// mixtures meet.
#include "world_phases.h"

namespace shizuku {

template <class R>
void WorldPhases<R>::Chemistry(W& w) {
  SoluteState<R>& s = *w.solutes_;
  const size_t k = static_cast<size_t>(s.count);
  for (int i = 0; i < w.container_count_; ++i) {
    if (s.container_dirty[i] == 0) continue;
    s.container_dirty[i] = 0;
    s.container_ph[i] = Chem_PhOfAmounts(s, s.container + static_cast<size_t>(i) * k,
                                         w.containers_[i].volume_ul + w.containers_[i].flow_ul);
    ++s.solves;
  }
  if (s.ground_dirty != 0) {  // what was spilled: the puddle's colour
    s.ground_dirty = 0;
    s.ground_ph = Chem_PhOfAmounts(s, s.ground, w.ground_ul_);
    ++s.solves;
  }
  auto pool = [&s, k](auto& p, int64_t* amounts, R* ph, uint8_t* dirty) {
    for (uint16_t t = 1; t <= p.last(); ++t) {
      if (dirty[t] == 0) continue;
      dirty[t] = 0;
      if (!p.AliveAt(t)) continue;
      ph[t] = Chem_PhOfAmounts(s, amounts + static_cast<size_t>(t) * k, p.At(t).volume_ul);
      ++s.solves;
    }
  };
  if (s.falling_dirty == 0) return;  // no falling liquid met another mixture this step
  s.falling_dirty = 0;
  pool(w.particles_, s.particle, s.particle_ph, s.particle_dirty);
  pool(w.droplets_, s.droplet, s.droplet_ph, s.droplet_dirty);
  pool(w.grains_, s.grain, s.grain_ph, s.grain_dirty);
}

#define SHIZUKU_X(R) template void WorldPhases<R>::Chemistry(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
