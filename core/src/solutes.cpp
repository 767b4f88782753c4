// Solutes (chemistry.h): the built-in species, each place's amounts at the start, the pH of
// a place's amounts, and the ledgers. Amounts change only in Transfer (transfer.cpp); the pH
// is solved again in the Chemistry phase (phase_chemistry.cpp).
#include "shizuku/chemistry.h"
#include "world_phases.h"

namespace shizuku {
namespace {

constexpr int64_t kE6 = 1000000;
constexpr Rgba kClear = {{kE6}, {kE6}, {kE6}, {kE6}};

constexpr Rgba Tint(int64_t r, int64_t g, int64_t b) {
  return Rgba{{r}, {g}, {b}, {kE6}};
}

// pKa: acetic acid 4.756, HF 3.17, NH4+ 9.25 (the values); the indicators' pK_In and
// their forms' 1-cm transmittance at 0.1 mM (chosen to look as they do in a beaker, not a
// spectrum: docs/chemistry.md).
const SpeciesDesc kBuiltins[] = {
    {"HCl", SpeciesKind::kStrongAcid, {0}, kClear, kClear, 0},
    {"NaOH", SpeciesKind::kStrongBase, {0}, kClear, kClear, 0},
    {"CH3COOH", SpeciesKind::kWeakAcid, {4756000}, kClear, kClear, 0},
    {"CH3COONa", SpeciesKind::kSaltOfWeakAcid, {4756000}, kClear, kClear, 0},
    {"NH3", SpeciesKind::kWeakBase, {9250000}, kClear, kClear, 0},
    {"NH4Cl", SpeciesKind::kSaltOfWeakBase, {9250000}, kClear, kClear, 0},
    {"HF", SpeciesKind::kWeakAcid, {3170000}, kClear, kClear, 0},
    {"NaF", SpeciesKind::kSaltOfWeakAcid, {3170000}, kClear, kClear, 0},
    {"BTB",
     SpeciesKind::kIndicator,
     {7100000},
     Tint(960000, 860000, 400000),
     Tint(400000, 620000, 940000),
     0},
    {"phenolphthalein",
     SpeciesKind::kIndicator,
     {9400000},
     kClear,
     Tint(920000, 350000, 720000),
     0},
    {"methyl_orange",
     SpeciesKind::kIndicator,
     {3700000},
     Tint(950000, 400000, 450000),
     Tint(970000, 780000, 350000),
     0},
};
constexpr int kBuiltinCount = static_cast<int>(sizeof kBuiltins / sizeof kBuiltins[0]);

bool SameName(const char* a, const char* b) {
  int i = 0;
  for (; i < kNameCapacity && a[i] != 0; ++i) {
    if (a[i] != b[i]) return false;
  }
  return i == kNameCapacity || b[i] == 0;
}

size_t Slots(uint16_t capacity) {
  return capacity > 0 ? static_cast<size_t>(capacity) + 1 : 0;
}

}  // namespace

int Species_BuiltinCount() {
  return kBuiltinCount;
}

const SpeciesDesc& Species_Builtin(int index) {
  return kBuiltins[index < 0 ? 0 : index >= kBuiltinCount ? kBuiltinCount - 1 : index];
}

const SpeciesDesc* Species_FindBuiltin(const char* name) {
  for (const SpeciesDesc& s : kBuiltins) {
    if (SameName(s.name, name)) return &s;
  }
  return nullptr;
}

int64_t Chem_AmountIn(int64_t pmol_per_l, int64_t volume_ul) {
  if (pmol_per_l <= 0 || volume_ul <= 0) return 0;
  // pmol/L x µL / 10^6, split so that neither product passes 2^63 (2e13 x 2e9 would).
  const int64_t whole = pmol_per_l / kE6, part = pmol_per_l % kE6;
  return whole * volume_ul + (part * volume_ul + kE6 / 2) / kE6;
}

template <class R>
int Chem_Terms(const SpeciesDesc& sp, int64_t pmol, Solute<R>* out) {
  const R pka = FromRatio<R>(sp.pka.e6, kE6);
  switch (sp.kind) {
    case SpeciesKind::kStrongAcid:
      out[0] = {SoluteKind::kStrongAcid, pmol, R()};
      return 1;
    case SpeciesKind::kStrongBase:
      out[0] = {SoluteKind::kStrongBase, pmol, R()};
      return 1;
    case SpeciesKind::kWeakAcid:
      out[0] = {SoluteKind::kWeakAcid, pmol, pka};
      return 1;
    case SpeciesKind::kWeakBase:
      out[0] = {SoluteKind::kWeakBase, pmol, pka};
      return 1;
    case SpeciesKind::kIndicator:
      // Of negligible amount (the issue; a drop of it in a titration): its colour follows
      // the pH, but it does not set it. Counted, 0.1 mM BTB would take pure water to 5.6
      // and move a strong acid's equivalence point by 1.3 pH. Chem_Ph still takes
      // kIndicator terms from a caller that wants them counted.
      (void)pka;
      return 0;
    case SpeciesKind::kSaltOfWeakAcid:  // Na+ and the acid's total (A- with HA)
      out[0] = {SoluteKind::kStrongBase, pmol, R()};
      out[1] = {SoluteKind::kWeakAcid, pmol, pka};
      return 2;
    case SpeciesKind::kSaltOfWeakBase:  // Cl- and the base's total (BH+ with B)
      out[0] = {SoluteKind::kStrongAcid, pmol, R()};
      out[1] = {SoluteKind::kWeakBase, pmol, pka};
      return 2;
  }
  return 0;
}

template <class R>
R Chem_PhOfAmounts(const SoluteState<R>& s, const int64_t* amounts, int64_t volume_ul) {
  if (volume_ul <= 0) return FromInt<R>(7);  // empty: nothing in it
  Solute<R> terms[2 * kMaxSpecies];
  int n = 0;
  for (int j = 0; j < s.count; ++j) {
    if (amounts[j] > 0) n += Chem_Terms<R>(s.species[j], amounts[j], terms + n);
  }
  return n > 0 ? Chem_Ph<R>(terms, n, volume_ul) : FromInt<R>(7);  // pure water
}

template <class R>
size_t WorldPhases<R>::SoluteBytes(const SceneDesc& desc, const WorldCapacity& cap) {
  if ((desc.features & kFeatureChemistry) == 0 || desc.species_count <= 0) return 0;
  const size_t k = static_cast<size_t>(desc.species_count);
  const size_t containers = static_cast<size_t>(desc.container_count);
  const size_t sources = static_cast<size_t>(desc.source_count);
  return Arena::BytesFor<SoluteState<R>>(1) + Arena::BytesFor<int64_t>(k * containers) +
         Arena::BytesFor<int64_t>(k * Slots(cap.particles)) +
         Arena::BytesFor<int64_t>(k * Slots(cap.droplets)) +
         Arena::BytesFor<int64_t>(k * Slots(cap.grains)) +
         2 * Arena::BytesFor<int64_t>(k * sources) + Arena::BytesFor<R>(containers) +
         Arena::BytesFor<R>(Slots(cap.particles)) + Arena::BytesFor<R>(Slots(cap.droplets)) +
         Arena::BytesFor<R>(Slots(cap.grains)) + Arena::BytesFor<R>(sources) +
         Arena::BytesFor<uint8_t>(containers) + Arena::BytesFor<uint8_t>(Slots(cap.particles)) +
         Arena::BytesFor<uint8_t>(Slots(cap.droplets)) +
         Arena::BytesFor<uint8_t>(Slots(cap.grains)) +
         Arena::BytesFor<uint8_t>(Slots(cap.particles)) +
         Arena::BytesFor<uint8_t>(Slots(cap.droplets)) +
         Arena::BytesFor<uint8_t>(Slots(cap.grains));
}

template <class R>
bool WorldPhases<R>::InitSolutes(W& w, const SceneDesc& desc) {
  w.solutes_ = nullptr;
  if ((desc.features & kFeatureChemistry) == 0 || desc.species_count <= 0) return true;
  if (desc.species_count > kMaxSpecies) return false;
  SoluteState<R>* s = w.arena_.template TakeArray<SoluteState<R>>(1);
  if (s == nullptr) return false;
  *s = SoluteState<R>{};
  s->count = desc.species_count;
  for (int j = 0; j < s->count; ++j) s->species[j] = desc.species[j];
  const size_t k = static_cast<size_t>(s->count);
  const size_t containers = static_cast<size_t>(w.container_count_);
  const size_t sources = static_cast<size_t>(w.source_count_);
  const size_t particles = Slots(w.capacity_.particles), droplets = Slots(w.capacity_.droplets),
               grains = Slots(w.capacity_.grains);
  Arena& a = w.arena_;
  s->container = a.template TakeArray<int64_t>(k * containers);
  s->particle = a.template TakeArray<int64_t>(k * particles);
  s->droplet = a.template TakeArray<int64_t>(k * droplets);
  s->grain = a.template TakeArray<int64_t>(k * grains);
  s->source_pmol_per_l = a.template TakeArray<int64_t>(k * sources);
  s->source_carry = a.template TakeArray<int64_t>(k * sources);
  s->container_ph = a.template TakeArray<R>(containers);
  s->particle_ph = a.template TakeArray<R>(particles);
  s->droplet_ph = a.template TakeArray<R>(droplets);
  s->grain_ph = a.template TakeArray<R>(grains);
  s->source_ph = a.template TakeArray<R>(sources);
  s->container_dirty = a.template TakeArray<uint8_t>(containers);
  s->particle_dirty = a.template TakeArray<uint8_t>(particles);
  s->droplet_dirty = a.template TakeArray<uint8_t>(droplets);
  s->grain_dirty = a.template TakeArray<uint8_t>(grains);
  s->particle_tap = a.template TakeArray<uint8_t>(particles);
  s->droplet_tap = a.template TakeArray<uint8_t>(droplets);
  s->grain_tap = a.template TakeArray<uint8_t>(grains);
  if (!a.Ok()) return false;
  const R neutral = FromInt<R>(7);
  auto clear = [neutral](int64_t* amounts, R* ph, uint8_t* dirty, size_t n, size_t kk) {
    for (size_t i = 0; i < n * kk; ++i) amounts[i] = 0;
    for (size_t i = 0; i < n; ++i) ph[i] = neutral, dirty[i] = 0;
  };
  s->ground_ph = neutral;
  clear(s->container, s->container_ph, s->container_dirty, containers, k);
  clear(s->particle, s->particle_ph, s->particle_dirty, particles, k);
  clear(s->droplet, s->droplet_ph, s->droplet_dirty, droplets, k);
  clear(s->grain, s->grain_ph, s->grain_dirty, grains, k);
  for (size_t i = 0; i < particles; ++i) s->particle_tap[i] = kNoTap;
  for (size_t i = 0; i < droplets; ++i) s->droplet_tap[i] = kNoTap;
  for (size_t i = 0; i < grains; ++i) s->grain_tap[i] = kNoTap;
  for (size_t i = 0; i < k * sources; ++i) s->source_pmol_per_l[i] = 0, s->source_carry[i] = 0;
  for (int i = 0; i < w.source_count_; ++i) {
    const SolutionDesc& sol = desc.sources[i].solution;
    int64_t* row = s->source_pmol_per_l + static_cast<size_t>(i) * k;
    for (int p = 0; p < sol.count; ++p) row[sol.part[p].species] = sol.part[p].pmol_per_l;
    int64_t litre[kMaxSpecies] = {};
    for (size_t j = 0; j < k; ++j) litre[j] = Chem_AmountIn(row[j], 1000000);
    s->source_ph[i] = Chem_PhOfAmounts(*s, litre, 1000000);
    ++s->solves;
  }
  for (int i = 0; i < w.container_count_; ++i) {
    const ContainerDesc& c = desc.containers[i];
    int64_t* row = s->container + static_cast<size_t>(i) * k;
    for (int p = 0; p < c.solution.count; ++p) {
      const int j = c.solution.part[p].species;
      row[j] = Chem_AmountIn(c.solution.part[p].pmol_per_l, c.volume_ul);
      s->initial[j] += row[j];
    }
    s->container_ph[i] = Chem_PhOfAmounts(*s, row, c.volume_ul);
    ++s->solves;
  }
  w.solutes_ = s;
  return true;
}

template <class R>
SoluteLedger World<R>::SoluteLedgerOf(int j) const {
  SoluteLedger l{};
  if (solutes_ == nullptr || j < 0 || j >= solutes_->count) return l;
  const SoluteState<R>& s = *solutes_;
  const int k = s.count;
  l.initial = s.initial[j];
  l.emitted = s.emitted[j];
  for (int i = 0; i < container_count_; ++i) l.containers += s.container[i * k + j];
  for (uint16_t t = 1; t <= particles_.last(); ++t) {
    if (particles_.AliveAt(t)) l.falling += s.particle[t * k + j];
  }
  for (uint16_t t = 1; t <= grains_.last(); ++t) {
    if (grains_.AliveAt(t)) l.falling += s.grain[t * k + j];
  }
  for (uint16_t t = 1; t <= droplets_.last(); ++t) {
    if (droplets_.AliveAt(t)) l.droplets += s.droplet[t * k + j];
  }
  l.ground = s.ground[j];
  l.error = l.initial + l.emitted - (l.containers + l.falling + l.droplets + l.ground);
  return l;
}

#define SHIZUKU_X(R)                                                                   \
  template int Chem_Terms<R>(const SpeciesDesc&, int64_t, Solute<R>*);                 \
  template R Chem_PhOfAmounts<R>(const SoluteState<R>&, const int64_t*, int64_t);      \
  template size_t WorldPhases<R>::SoluteBytes(const SceneDesc&, const WorldCapacity&); \
  template bool WorldPhases<R>::InitSolutes(World<R>&, const SceneDesc&);              \
  template SoluteLedger World<R>::SoluteLedgerOf(int) const;
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
