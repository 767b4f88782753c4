// The one primitive that moves liquid between places (MODEL.md §11). Each place's counter
// and the ledger's total for its kind change together, by the same integer µL, so
// World::Ledger() balances by construction: no phase changes a volume any other way.
// With `color` the dyes ride on the same call (MoveDyes): what a transfer moves, it moves in
// proportion, so every dye's ledger balances by construction too.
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

namespace {

// A place's volume (µL) and its row of dye amounts (nullptr for the ground and a supply).
struct DyeRow {
  int64_t volume = 0;
  int64_t* wide = nullptr;    // a container's
  int32_t* narrow = nullptr;  // a particle's, droplet's or grain's
};

}  // namespace

template <class R>
void WorldPhases<R>::MoveDyes(W& w, Place from, Place to, int64_t ul) {
  DyeState& s = *w.dyes_;
  const int k = s.count;
  auto row = [&](Place p) {
    DyeRow r;
    switch (p.kind) {
      case PlaceKind::kContainer:
        r.volume = w.containers_[p.index].volume_ul;
        r.wide = s.container + static_cast<size_t>(p.index) * k;
        break;
      case PlaceKind::kParticle:
        r.volume = w.particles_.At(p.index).volume_ul;
        r.narrow = s.particle + static_cast<size_t>(p.index) * k;
        break;
      case PlaceKind::kDroplet:
        r.volume = w.droplets_.At(p.index).volume_ul;
        r.narrow = s.droplet + static_cast<size_t>(p.index) * k;
        break;
      case PlaceKind::kGrain:
        r.volume = w.grains_.At(p.index).volume_ul;
        r.narrow = s.grain + static_cast<size_t>(p.index) * k;
        break;
      default:
        break;
    }
    return r;
  };
  int64_t moved[kMaxDyes] = {};
  if (from.kind == PlaceKind::kSupply) {
    // A tap's liquid is its own dye, pure (or clear water).
    const int d = from.index < w.source_count_ ? s.source_dye[from.index] : -1;
    if (d >= 0) moved[d] = ul, s.emitted[d] += ul;
  } else {
    const DyeRow a = row(from);
    for (int d = 0; d < k; ++d) {
      const int64_t have = a.wide != nullptr ? a.wide[d] : a.narrow != nullptr ? a.narrow[d] : 0;
      // The share of `ul` out of the volume, floor: amounts <= volume <= 2000 L (2e9 µL,
      // the reader's limit), so have x ul < 4e18 fits 64 bits. All of it with the last µL.
      const int64_t m = ul >= a.volume ? have : a.volume > 0 ? have * ul / a.volume : 0;
      if (a.wide != nullptr) {
        a.wide[d] -= m;
      } else if (a.narrow != nullptr) {
        a.narrow[d] = static_cast<int32_t>(a.narrow[d] - m);
      }
      moved[d] = m;
    }
  }
  const DyeRow b = row(to);
  for (int d = 0; d < k; ++d) {
    if (b.wide != nullptr) {
      b.wide[d] += moved[d];
    } else if (b.narrow != nullptr) {
      b.narrow[d] = static_cast<int32_t>(b.narrow[d] + moved[d]);
    } else if (to.kind == PlaceKind::kGround) {
      s.ground[d] += moved[d];
    }
  }
}

template <class R>
void WorldPhases<R>::Transfer(W& w, Place from, Place to, int64_t ul) {
  if (ul == 0 || from.IsNowhere() || to.IsNowhere()) return;
  if (w.dyes_ != nullptr) {
    if (ul > 0) {
      MoveDyes(w, from, to, ul);
    } else {
      MoveDyes(w, to, from, -ul);
    }
  }
  Credit(w, from, -ul);
  Credit(w, to, ul);
}

#define SHIZUKU_X(R)                                                        \
  template void WorldPhases<R>::Transfer(World<R>&, Place, Place, int64_t); \
  template void WorldPhases<R>::MoveDyes(World<R>&, Place, Place, int64_t); \
  template void WorldPhases<R>::Credit(World<R>&, Place, int64_t);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
