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

// A place's volume (µL) and its row of dye amounts (none for a supply).
struct DyeRow {
  int64_t volume = 0;
  int64_t* wide = nullptr;    // a container's, or the ground's
  int32_t* narrow = nullptr;  // a particle's, droplet's or grain's
  int64_t At(int d) const { return wide != nullptr ? wide[d] : narrow != nullptr ? narrow[d] : 0; }
  void Add(int d, int64_t v) {
    if (wide != nullptr) {
      wide[d] += v;
    } else if (narrow != nullptr) {
      narrow[d] = static_cast<int32_t>(narrow[d] + v);
    }
  }
};

}  // namespace

template <class R>
void WorldPhases<R>::MoveDyes(W& w, Place from, Place to, int64_t ul) {
  DyeState& s = *w.dyes_;
  const int k = s.count;
  auto row = [&](Place p) {
    DyeRow r;
    const size_t at = static_cast<size_t>(p.index) * k;
    switch (p.kind) {
      case PlaceKind::kContainer:
        r.volume = w.containers_[p.index].volume_ul, r.wide = s.container + at;
        break;
      case PlaceKind::kGround:
        r.volume = w.ground_ul_, r.wide = s.ground;
        break;
      case PlaceKind::kParticle:
        r.volume = w.particles_.At(p.index).volume_ul, r.narrow = s.particle + at;
        break;
      case PlaceKind::kDroplet:
        r.volume = w.droplets_.At(p.index).volume_ul, r.narrow = s.droplet + at;
        break;
      case PlaceKind::kGrain:
        r.volume = w.grains_.At(p.index).volume_ul, r.narrow = s.grain + at;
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
    DyeRow a = row(from);
    for (int d = 0; d < k; ++d) {
      // The share of `ul` out of the volume, floor: amounts <= volume <= 2000 L (2e9 µL,
      // the reader's limit), so have x ul < 4e18 fits 64 bits. All of it with the last µL.
      const int64_t have = a.At(d);
      moved[d] = ul >= a.volume ? have : a.volume > 0 ? have * ul / a.volume : 0;
      a.Add(d, -moved[d]);
    }
  }
  DyeRow b = row(to);
  for (int d = 0; d < k; ++d) b.Add(d, moved[d]);
}

template <class R>
void WorldPhases<R>::Transfer(W& w, Place from, Place to, int64_t ul) {
  if (ul == 0 || from.IsNowhere() || to.IsNowhere()) return;
  if (w.dyes_ != nullptr) {
    // (A negative amount moves the other way, for the dyes as for Credit.)
    ul > 0 ? MoveDyes(w, from, to, ul) : MoveDyes(w, to, from, -ul);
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
