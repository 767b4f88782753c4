// Phase "containers": the pose-dependent figures of every container (world up in its own
// frame, the outflow point F, V_m) and its level, with dipping: a container inside another's
// opening displaces that one's liquid (eq. 2.8-2.11).
#include "world_phases.h"

namespace shizuku {

template <class R>
void WorldPhases<R>::Containers(W& w) {
  const R zero{};
  // Pose-dependent figures: up direction, outflow point, V_m.
  for (int i = 0; i < w.container_count_; ++i) {
    ContainerState<R>& c = w.containers_[i];
    // All but F in the world depend on the rotation alone (the Tracks phase keeps the last
    // step's in previous_rotation): a container that has not turned keeps them.
    if ((c.kept & kContainerFigures) == 0 || !(c.rotation == c.previous_rotation)) {
      c.up_local = {c.rotation.c0.y, c.rotation.c1.y, c.rotation.c2.y};  // R^T (0, 1, 0)
      c.outflow_local = Container_ToCm(c.geometry, Container_Outflow(c.geometry, c.up_local));
      c.max_volume = Container_MaxVolume(c.geometry, c.up_local);
      c.max_volume_ul = Container_ToMicrolitres(c.geometry, c.max_volume);
      c.upright = c.rotation == Mat3_Identity<R>();
      c.kept = kContainerFigures;  // the level's tilt has changed
    }
    c.outflow_world = c.pose.position + c.rotation * c.outflow_local;
    c.dipped_into = kNotDipped;
  }
  // Dipping (eq. 2.8-2.11): a movable container i inside the opening of a larger container
  // j (under its opening, its centre above j's inner bottom), whose sphere reaches below j's
  // surface, displaces j's liquid. The surface and the
  // displacement depend on each other; each pass of surface -> displacement -> level shrinks
  // the error by the ratio of i's waterline area to j's (a few per cent), and every step
  // starts from the last step's level, so the pair stays converged while things move.
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < w.container_count_; ++j) {
      ContainerState<R>& cj = w.containers_[j];
      const R surface = cj.pose.position.y + cj.level;
      const Vec3<R> rim = cj.pose.position + cj.rotation * Vec3<R>{zero, cj.half_height, zero};
      int64_t displaced = 0;
      for (int i = 0; i < w.container_count_; ++i) {
        ContainerState<R>& ci = w.containers_[i];
        if (i == j || !ci.movable || !(ci.sphere_radius < cj.sphere_radius)) continue;
        if (!(ci.pose.position.y - ci.sphere_radius < surface)) continue;
        const R dx = ci.pose.position.x - rim.x, dz = ci.pose.position.z - rim.z;
        if (!(Length(Vec3<R>{dx, zero, dz}) < cj.opening_radius)) continue;
        // And inside j, not under it: i's centre above j's inner bottom, along j's axis (a
        // cup below a tank must not scoop it through the bottom).
        if (!(Dot(ci.pose.position - cj.pose.position, cj.rotation.c1) > -cj.half_height)) {
          continue;
        }
        ci.dipped_into = static_cast<int8_t>(j);
        // j's surface relative to C_i, in i's own unit.
        const R depth = Container_FromCm(ci.geometry, surface - ci.pose.position.y);
        // Displacement: i's outer volume below j's surface, less the part of it filled by
        // i's own liquid (that liquid is counted in i, not in j).
        const ContainerShape<R>& gi = ci.geometry;
        const int64_t outer =
            Container_ToMicrolitres(gi, Container_OuterVolume(gi, ci.up_local, depth));
        const int64_t inner = Container_ToMicrolitres(gi, Container_Volume(gi, ci.up_local, depth));
        const int64_t own = ci.volume_ul < inner ? ci.volume_ul : inner;
        displaced += outer > own ? outer - own : 0;
      }
      if (cj.displaced_ul != displaced) cj.kept &= static_cast<uint8_t>(~kContainerLevelSettled);
      cj.displaced_ul = displaced;
      // Newton from the last level: usually one or two volume evaluations (a concave
      // container: each part's, parts.cpp).
      RefreshLevel(w, j);
    }
  }
}

#define SHIZUKU_X(R) template void WorldPhases<R>::Containers(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
