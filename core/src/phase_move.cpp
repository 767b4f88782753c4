// Phase "moving": key particles and splash droplets fly ballistically, by Verlet's rule
// (eq. 2.1), exact for constant acceleration (phase_emit.cpp starts each one right).
#include "world_phases.h"

namespace shizuku {
namespace {

template <class R>
void MovePool(Pool<KeyParticle<R>>* pool, Vec3<R> gdt2, R max_step) {
  for (uint16_t s = 1; s <= pool->last(); ++s) {
    if (!pool->AliveAt(s)) continue;
    KeyParticle<R>& p = pool->At(s);
    // Verlet (eq. 2.1): P(t) = 2 P(t - dt) - P(t - 2 dt) + g dt^2.
    const Vec3<R> next = p.position + LimitStep((p.position - p.previous) + gdt2, max_step);
    p.previous = p.position;
    p.position = next;
    if (p.age < 0xffff) ++p.age;
  }
}

}  // namespace

template <class R>
void WorldPhases<R>::Move(W& w) {
  MovePool(&w.particles_, w.gdt2_, w.max_step_);
  MovePool(&w.droplets_, w.gdt2_, w.max_step_);
}

#define SHIZUKU_X(R) template void WorldPhases<R>::Move(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
