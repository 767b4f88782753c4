// Phase "tracks": each container takes its pose for this step, from input (a pose set by
// SetContainerPose waits for the step, and its velocity is the move over the step) or from
// its track, interpolated in exact integers so every scalar type sees the same motion.
#include "world_phases.h"

namespace shizuku {
namespace {

// v0 + (v1 - v0) * dt / span, rounded, in integers: exact while the product fits 64 bits
// (any track of up to minutes between keys), else through a Q24 fraction of the span.
int64_t LerpTime(int64_t v0, int64_t v1, int64_t dt, int64_t span) {
  int64_t p;
  if (!__builtin_mul_overflow(v1 - v0, dt, &p)) return v0 + Fixed::DivRound(p, span);
  while (span >= (int64_t{1} << 38)) dt >>= 1, span >>= 1;
  const int64_t f = ((dt << 24) + span / 2) / span;
  const int64_t d = (v1 - v0) * f;  // |v1 - v0| < 2^38
  return v0 + (d >= 0 ? (d + (1 << 23)) >> 24 : -((-d + (1 << 23)) >> 24));
}

}  // namespace

namespace {

// One body (a container or a rod) takes its pose for this step.
template <class R, class Body>
void TakePose(const World<R>& w, Body& c) {
  c.previous_rotation = c.rotation;
  if (c.pose_pending) {
    // The move over the step, within the speed limit (a pose far from the last one,
    // a tracker's jump, must not wrap in Q16.16).
    c.velocity =
        LimitSpeed(SatScale(SatSub(c.pending.position, c.pose.position), FromInt<R>(w.step_hz())));
    c.pose = c.pending;
    c.rotation = Mat3_FromTilt<R>(c.pose.theta, c.pose.phi, c.pose.psi);
    c.pose_pending = false;
  } else if (c.input_driven) {
    c.velocity = Vec3_Zero<R>();  // held where input left it
  } else if (c.track != nullptr) {
    WorldPhases<R>::UpdateTrack(w, &c);
  }
}

}  // namespace

template <class R>
void WorldPhases<R>::Tracks(W& w) {
  for (int i = 0; i < w.container_count_; ++i) TakePose(w, w.containers_[i]);
  for (int i = 0; i < w.rod_count_; ++i) TakePose(w, w.rods_[i]);
}

template <class R>
int64_t WorldPhases<R>::ScriptTime(const W& w) {
  const int64_t t = w.time_us();
  return w.loop_us_ > 0 ? t % w.loop_us_ : t;
}

template <class R>
template <class Body>
void WorldPhases<R>::UpdateTrack(const W& w, Body* c) {
  const TrackKeyState* k = c->track;
  const int n = c->track_count;
  const int64_t t = ScriptTime(w);
  if (t <= k[0].t_us || n == 1) {
    SetPose(c, k[0].pos_e6, k[0].deg_e6);
    c->velocity = Vec3_Zero<R>();
    return;
  }
  if (t >= k[n - 1].t_us) {
    SetPose(c, k[n - 1].pos_e6, k[n - 1].deg_e6);
    c->velocity = Vec3_Zero<R>();
    return;
  }
  int i = 0;
  while (k[i + 1].t_us <= t) ++i;  // k[i].t <= t < k[i+1].t
  const TrackKeyState& a = k[i];
  const TrackKeyState& b = k[i + 1];
  const int64_t dt = t - a.t_us, span = b.t_us - a.t_us;
  int64_t pos[3], deg[3], vel[3];
  for (int j = 0; j < 3; ++j) {
    pos[j] = LerpTime(a.pos_e6[j], b.pos_e6[j], dt, span);
    deg[j] = LerpTime(a.deg_e6[j], b.deg_e6[j], dt, span);
    // cm/s x 10^6 = (cm x 10^6 per µs) x 10^6; |delta| < 2^35, so scale in two steps.
    vel[j] = (b.pos_e6[j] - a.pos_e6[j]) * 1000 / (b.t_us - a.t_us) * 1000;
    const int64_t limit = int64_t{kMaxSpeedCmS} * 1000000;
    vel[j] = vel[j] > limit ? limit : vel[j] < -limit ? -limit : vel[j];
  }
  SetPose(c, pos, deg);
  c->velocity = Vec3FromE6<R>(vel);
}

#define SHIZUKU_X(R)                                                              \
  template void WorldPhases<R>::Tracks(World<R>&);                                \
  template int64_t WorldPhases<R>::ScriptTime(const World<R>&);                   \
  template void WorldPhases<R>::UpdateTrack(const World<R>&, ContainerState<R>*); \
  template void WorldPhases<R>::UpdateTrack(const World<R>&, RodState<R>*);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
