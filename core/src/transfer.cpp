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
    case PlaceKind::kContainer: {
      ContainerState<R>& c = w.containers_[at.index];
      c.volume_ul += ul;
      if (ul != 0) c.kept &= static_cast<uint8_t>(~kContainerLevelSettled);
      if (c.parts != nullptr) {
        // A concave container (parts.h): what arrives (through the rim) joins the last part; what
        // leaves (at the rim) leaves the last part, and the parts below it should it ever
        // be more.
        ContainerParts<R>& ps = *c.parts;
        if (ul > 0) ps.part[ps.count - 1].volume_ul += ul;
        for (int k = ps.count - 1; k >= 0 && ul < 0; --k) {
          const int64_t take = ps.part[k].volume_ul < -ul ? ps.part[k].volume_ul : -ul;
          ps.part[k].volume_ul -= take;
          ul += take;
        }
      }
      break;
    }
    case PlaceKind::kPart: {
      ContainerState<R>& c = w.containers_[at.index / kMaxParts];
      c.volume_ul += ul;
      if (ul != 0) c.kept &= static_cast<uint8_t>(~kContainerLevelSettled);
      c.parts->part[at.index % kMaxParts].volume_ul += ul;
      break;
    }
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
    case PlaceKind::kFlow:
      w.containers_[at.index].flow_ul += ul;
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

// Adds (sign 1) or takes (sign -1) `units` to or from amounts[0..k), in proportion to
// weights[0..k) (which sum to at least `units`), largest remainder first: exact, and never
// taking more of a dye than its weight.
void Share(int64_t* amounts, const int64_t* weights, int k, int64_t units, int sign) {
  int64_t total = 0;
  for (int d = 0; d < k; ++d) total += weights[d];
  if (total <= 0 || units <= 0) return;
  int64_t part[kMaxDyes], rest[kMaxDyes], given = 0;
  for (int d = 0; d < k; ++d) {
    // units <= total <= 2e9 (the volume's limit) and weights as much: the product fits.
    part[d] = weights[d] * units / total;
    rest[d] = weights[d] * units % total;
    given += part[d];
  }
  while (given < units) {
    int best = -1;
    for (int d = 0; d < k; ++d) {
      if (part[d] < weights[d] && (best < 0 || rest[d] > rest[best])) best = d;
    }
    if (best < 0) break;
    ++part[best], ++given, rest[best] = -1;
  }
  for (int d = 0; d < k; ++d) amounts[d] += sign * part[d];
}

}  // namespace

template <class R>
void WorldPhases<R>::MoveDyes(W& w, Place from, Place to, int64_t ul, const Crossing<R>* at) {
  DyeState& s = *w.dyes_;
  const int k = s.count;
  auto row = [&](Place p) {
    DyeRow r;
    const size_t first = static_cast<size_t>(p.index) * k;
    switch (p.kind) {
      case PlaceKind::kContainer:
      case PlaceKind::kFlow:  // a container's parts and flows carry its mixture (parts.h)
      case PlaceKind::kPart: {
        const int i = p.OwnContainer();
        r.volume = w.containers_[i].volume_ul + w.containers_[i].flow_ul;
        r.wide = s.container + static_cast<size_t>(i) * k;
        break;
      }
      case PlaceKind::kGround:
        r.volume = w.ground_ul_, r.wide = s.ground;
        break;
      case PlaceKind::kParticle:
        r.volume = w.particles_.At(p.index).volume_ul, r.narrow = s.particle + first;
        break;
      case PlaceKind::kDroplet:
        r.volume = w.droplets_.At(p.index).volume_ul, r.narrow = s.droplet + first;
        break;
      case PlaceKind::kGrain:
        r.volume = w.grains_.At(p.index).volume_ul, r.narrow = s.grain + first;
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
    int64_t have[kMaxDyes] = {}, held = 0, sum = 0;
    for (int d = 0; d < k; ++d) have[d] = a.At(d), held += have[d];
    if (!(from.IsContainer() && DyeDepart(w, from.index, at, ul, moved))) {
      // The share of `ul` out of the volume, floor: amounts <= volume <= 2000 L (2e9 µL,
      // the reader's limit), so have x ul < 4e18 fits 64 bits. All of it with the last µL.
      // (Poured at a point of a container whose grid is awake: what is there, DyeDepart.)
      for (int d = 0; d < k; ++d) {
        moved[d] = ul >= a.volume ? have[d] : a.volume > 0 ? have[d] * ul / a.volume : 0;
      }
    }
    // Never more dye than liquid, in what leaves nor in what stays: rounding (floors of
    // shares that add up to the whole, concentrations that add up to about 1) moves a unit
    // from one to the other. Both hold together because amounts never exceed the volume.
    // The unit is shared out in proportion (to what each dye moves, or has left), so no dye
    // takes it because of its index.
    for (int d = 0; d < k; ++d) sum += moved[d];
    if (sum > ul) Share(moved, moved, k, sum - ul, -1);
    sum = 0;
    for (int d = 0; d < k; ++d) sum += moved[d];
    const int64_t excess = held - sum - (a.volume - ul);
    if (excess > 0) {
      int64_t left[kMaxDyes] = {};
      for (int d = 0; d < k; ++d) left[d] = have[d] - moved[d];
      Share(moved, left, k, excess, 1);
    }
    for (int d = 0; d < k; ++d) a.Add(d, -moved[d]);
  }
  if (to.IsContainer()) DyeArrive(w, to.index, at, ul, moved);
  DyeRow b = row(to);
  for (int d = 0; d < k; ++d) b.Add(d, moved[d]);
}

namespace {
// A place's solute row, its pH and its dirty flag (none for a supply).
template <class R>
struct SoluteRow {
  int64_t volume = 0;
  int64_t* amounts = nullptr;
  R* ph = nullptr;
  uint8_t* dirty = nullptr;
  uint8_t* tap = nullptr;  // falling liquid: the tap whose solution alone it holds
};
}  // namespace

template <class R>
void WorldPhases<R>::MoveSolutes(W& w, Place from, Place to, int64_t ul) {
  SoluteState<R>& s = *w.solutes_;
  const int k = s.count;
  auto row = [&](Place p) {
    SoluteRow<R> r;
    const size_t first = static_cast<size_t>(p.index) * k;
    switch (p.kind) {
      case PlaceKind::kContainer:
      case PlaceKind::kFlow:
      case PlaceKind::kPart: {
        const int i = p.OwnContainer();
        r.volume = w.containers_[i].volume_ul + w.containers_[i].flow_ul;
        r.amounts = s.container + static_cast<size_t>(i) * k;
        r.ph = s.container_ph + i, r.dirty = s.container_dirty + i;
        break;
      }
      case PlaceKind::kGround:
        r.volume = w.ground_ul_, r.amounts = s.ground;
        r.ph = &s.ground_ph, r.dirty = &s.ground_dirty;
        break;
      case PlaceKind::kParticle:
        r.volume = w.particles_.At(p.index).volume_ul, r.amounts = s.particle + first;
        r.ph = s.particle_ph + p.index, r.dirty = s.particle_dirty + p.index;
        r.tap = s.particle_tap + p.index;
        break;
      case PlaceKind::kDroplet:
        r.volume = w.droplets_.At(p.index).volume_ul, r.amounts = s.droplet + first;
        r.ph = s.droplet_ph + p.index, r.dirty = s.droplet_dirty + p.index;
        r.tap = s.droplet_tap + p.index;
        break;
      case PlaceKind::kGrain:
        r.volume = w.grains_.At(p.index).volume_ul, r.amounts = s.grain + first;
        r.ph = s.grain_ph + p.index, r.dirty = s.grain_dirty + p.index;
        r.tap = s.grain_tap + p.index;
        break;
      default:
        break;
    }
    return r;
  };
  int64_t moved[kMaxSpecies] = {};
  R from_ph = FromInt<R>(7);
  bool from_dirty = false;
  uint8_t from_tap = kNoTap;
  if (from.kind == PlaceKind::kSupply) {
    // A tap pours its solution: ul µL of it carry pmol/L x ul / 10^6, and what the floor
    // leaves (in units of 10^-6 pmol) is carried to its next transfer, so the amount it has
    // emitted is exact at any time.
    if (from.index < w.source_count_) {
      const size_t first = static_cast<size_t>(from.index) * k;
      for (int j = 0; j < k; ++j) {
        const int64_t c = s.source_pmol_per_l[first + j];
        int64_t& carry = s.source_carry[first + j];
        const int64_t part = (c % 1000000) * ul + carry;
        moved[j] = (c / 1000000) * ul + part / 1000000;
        carry = part % 1000000;
        s.emitted[j] += moved[j];
      }
      from_ph = s.source_ph[from.index];
      from_tap = static_cast<uint8_t>(from.index);
    }
  } else {
    SoluteRow<R> a = row(from);
    if (a.amounts == nullptr) return;
    for (int j = 0; j < k; ++j) {
      const int64_t have = a.amounts[j];
      if (ul >= a.volume) {
        moved[j] = have;  // all of it with the last µL
      } else if (have > 0 && a.volume > 0) {
        // have x ul / volume to nearest, as (q ul) + (r ul) / volume: r < volume <= 2e9 and
        // ul < volume, so neither product passes 2^63.
        const int64_t q = have / a.volume, r = have % a.volume;
        const int64_t m = q * ul + (r * ul + a.volume / 2) / a.volume;
        moved[j] = m < have ? m : have;
      }
      a.amounts[j] -= moved[j];
    }
    if (a.ph != nullptr) {
      from_ph = *a.ph, from_dirty = *a.dirty != 0;
      if (a.tap != nullptr) from_tap = *a.tap;
      if (ul >= a.volume) *a.ph = FromInt<R>(7), *a.dirty = 0;  // empty: nothing in it
    }
  }
  SoluteRow<R> b = row(to);
  if (b.amounts == nullptr) return;
  for (int j = 0; j < k; ++j) b.amounts[j] += moved[j];
  if (b.ph == nullptr) return;
  if (b.volume == 0 && !from_dirty) {
    *b.ph = from_ph;  // an empty place takes what it is given: the same mixture, no solve
    if (b.tap != nullptr) *b.tap = from_tap;
  } else if (b.tap != nullptr && *b.tap != kNoTap && *b.tap == from_tap && !from_dirty &&
             *b.dirty == 0) {
    // Two parts of one tap's solution (the burette's drops merging on the way down): the
    // same mixture, no solve.
  } else {
    *b.dirty = 1;
    if (b.tap != nullptr) *b.tap = kNoTap, s.falling_dirty = 1;
  }
}

template <class R>
void WorldPhases<R>::Transfer(W& w, Place from, Place to, int64_t ul, const Crossing<R>* at) {
  if (ul == 0 || from.IsNowhere() || to.IsNowhere()) return;
  // Between a concave container and its own flows the mixture stays the container's: the
  // dyes and solutes do not move (their row is the container's, flows included).
  const bool within = from.OwnContainer() >= 0 && from.OwnContainer() == to.OwnContainer() &&
                      !(from.IsContainer() && to.IsContainer());
  if (within) {
    Credit(w, from, -ul);
    Credit(w, to, ul);
    return;
  }
  if (w.dyes_ != nullptr) {
    // (A negative amount moves the other way, for the dyes as for Credit.)
    ul > 0 ? MoveDyes(w, from, to, ul, at) : MoveDyes(w, to, from, -ul, at);
  }
  if (w.solutes_ != nullptr) {
    ul > 0 ? MoveSolutes(w, from, to, ul) : MoveSolutes(w, to, from, -ul);
  }
  Credit(w, from, -ul);
  Credit(w, to, ul);
}

#define SHIZUKU_X(R)                                                                            \
  template void WorldPhases<R>::Transfer(World<R>&, Place, Place, int64_t, const Crossing<R>*); \
  template void WorldPhases<R>::MoveDyes(World<R>&, Place, Place, int64_t, const Crossing<R>*); \
  template void WorldPhases<R>::MoveSolutes(World<R>&, Place, Place, int64_t);                  \
  template void WorldPhases<R>::Credit(World<R>&, Place, int64_t);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
