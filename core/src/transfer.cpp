// The one primitive that moves liquid between places (MODEL.md §11). Each place's counter
// and the ledger's total for its kind change together, by the same integer µL, so
// World::Ledger() balances by construction: no phase changes a volume any other way.
// (The colour and chemistry of later issues ride on the same call: what a transfer moves,
// it moves in proportion.)
#include "world_phases.h"

namespace shizuku {
// Adds `ul` (negative: takes) to a place and to its kind's total.
template <class R>
void WorldPhases<R>::Credit(W& w, Place at, int64_t ul) {
  switch (at.kind) {
    case PlaceKind::kNowhere:
      break;  // Transfer never moves liquid to or from nowhere
    case PlaceKind::kSupply:
      w.emitted_ul_ -= ul;  // taking from a tap's supply emits
      break;
    case PlaceKind::kContainer:
      w.containers_[at.index].volume_ul += ul;
      break;
    case PlaceKind::kParticle:
      w.particles_.At(at.index).volume_ul += static_cast<int32_t>(ul);
      w.falling_ul_ += ul;
      break;
    case PlaceKind::kDroplet:
      w.droplets_.At(at.index).volume_ul += static_cast<int32_t>(ul);
      w.droplets_ul_ += ul;
      break;
    case PlaceKind::kGrain:
      w.grains_.At(at.index).volume_ul += static_cast<int32_t>(ul);
      w.falling_ul_ += ul;
      break;
    case PlaceKind::kGround:
      w.ground_ul_ += ul;
      break;
  }
}

template <class R>
void WorldPhases<R>::Transfer(W& w, Place from, Place to, int64_t ul) {
  if (ul == 0 || from.IsNowhere() || to.IsNowhere()) return;
  Credit(w, from, -ul);
  Credit(w, to, ul);
}

#define SHIZUKU_X(R)                                                        \
  template void WorldPhases<R>::Transfer(World<R>&, Place, Place, int64_t); \
  template void WorldPhases<R>::Credit(World<R>&, Place, int64_t);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
