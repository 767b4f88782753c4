// Phase "scooping": a container dipped into another fills through its rim while the outer
// surface stands above its rim (or above its own surface): Torricelli's outflow through a
// fraction of the rim's area (MODEL.md §5).
#include "world_phases.h"

namespace shizuku {

template <class R>
void WorldPhases<R>::Scoop(W& w) {
  const R zero{};
  for (int i = 0; i < w.container_count_; ++i) {
    ContainerState<R>& ci = w.containers_[i];
    if (ci.dipped_into == kNotDipped) continue;
    ContainerState<R>& cj = w.containers_[ci.dipped_into];
    const R outer_surface = cj.pose.position.y + cj.level;
    const R inner_surface = ci.pose.position.y + ci.level;
    const R threshold =
        ci.volume_ul > 0 ? Max(ci.outflow_world.y, inner_surface) : ci.outflow_world.y;
    const R head = outer_surface - threshold;
    if (!(head > zero)) continue;
    const int64_t room = ci.max_volume_ul - ci.volume_ul;
    if (room <= 0 || cj.volume_ul <= 0) continue;
    // Torricelli through a fraction of the rim's area: q = c pi r^2 sqrt(2 g h), as
    // sqrt(2 g) sqrt(h): in Q16.16, 2 g h wraps from h = 16.7 cm, and 2 g above 16384 cm/s^2.
    const R speed = w.sqrt_2g_ * Sqrt(head);
    const R area =
        SatMul(w.params_.inflow_coefficient * Lit<R>(kPi) * ci.opening_radius, ci.opening_radius);
    int64_t amount = ToMicrolitres(SatMul(area, speed * w.dt_));
    if (amount < 1) amount = 1;
    if (amount > room) amount = room;
    if (amount > cj.volume_ul) amount = cj.volume_ul;
    Transfer(w, Place::Container(ci.dipped_into), Place::Container(i), amount);
    if (ci.parts != nullptr) {
      RefreshParts(w, i);
      continue;
    }
    const ContainerShape<R>& gi = ci.geometry;
    ci.level = Container_ToCm(
        gi, Container_LevelFrom(gi, ci.up_local, Container_FromMicrolitres(gi, ci.volume_ul),
                                ci.max_volume, Container_FromCm(gi, ci.level)));
    ci.kept &= static_cast<uint8_t>(~kContainerLevelSettled);  // not the Containers phase's rule
  }
}

#define SHIZUKU_X(R) template void WorldPhases<R>::Scoop(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
