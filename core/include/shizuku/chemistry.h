// Acid–base chemistry (`features = chemistry`, issue 15): solutes carried as exact integer
// amounts (pmol) by every place that holds liquid, moved only by the one transfer primitive
// (core/src/transfer.cpp) in proportion to the volume it moves, and the pH of an ideal
// aqueous mixture at 25 °C by charge balance, for any mix of strong acids and bases,
// monoprotic weak acids and bases and indicators (weak acids of negligible amount), in every
// scalar type and deterministic in Q16.16. Indicator colours follow from the pH in
// render_gles/render_dyes.h (the core has no libm). docs/chemistry.md is the user's guide.
//
// Method. Every charge's concentration spans many decades (1e-14 to 10 M), beyond what
// Q16.16 holds, so the balance is solved in log10: with
//   P(pH) = [H3O+] + sum strong base cations + sum BH+ (weak bases)
//   N(pH) = [OH-]  + sum strong acid anions  + sum A-  (weak acids, indicators)
// each term's log10 is a sum of its log10 concentration and the "softplus"
// log10(1 + 10^x) of pKa - pH (the dissociated fraction 1 / (1 + 10^(pKa - pH))), and
// log10 of a sum is max + log10(1 + 10^-|a - b|): one table (kLog10OnePlusQ16, 513 entries
// over [0, 8], linear interpolation within 2.4e-5). log10 P - log10 N decreases strictly in
// pH, so bisection on [-2, 16] brackets the root for any mixture, pure water and 1e-8 M acid
// included (Kw = 1.0e-14).
#pragma once

#include <cstdint>

#include "shizuku/dyes.h"
#include "shizuku/real.h"
#include "shizuku/scene.h"

namespace shizuku {

enum class SoluteKind : uint8_t {
  kStrongAcid,  ///< HA -> H+ + A- fully (HCl)
  kStrongBase,  ///< MOH -> M+ + OH- fully (NaOH)
  kWeakAcid,    ///< HA <-> H+ + A-, pKa (acetic acid 4.756, HF 3.17)
  kWeakBase,    ///< B + H+ <-> BH+, pKa of BH+ (NH3: 9.25)
  kIndicator,   ///< a weak acid HIn <-> H+ + In-, pK_In, of negligible amount
};
// A salt is two terms: CH3COONa is a strong base's cation (Na+, as NaOH) and the weak acid's
// total (acetate and acetic acid together); NH4Cl a strong acid's anion and the weak base.

/// One solute of a mixture, as the charge balance sees it: its amount in the mixture's
/// volume (exact integers, as the engine carries amounts) and its pKa.
template <class R>
struct Solute {
  SoluteKind kind;
  int64_t pmol;  ///< amount, pmol (1e-12 mol): 0.01 M in 25 mL is 250000000
  R pka;         ///< weak acids, indicators: the acid's pKa; weak bases: BH+'s
};

/// log10(num / den) for num, den > 0 (integer arithmetic and two tables in Q16.16; within
/// 2e-5).
template <class R>
R Chem_Log10Ratio(int64_t num, int64_t den);

/// log10(1 + 10^x), any x (within 2.4e-5).
template <class R>
R Chem_Softplus10(R x);

/// The pH of `count` solutes in `volume_ul` µL of water by charge balance; pure water is 7.
/// The parts that cancel at an equivalence point (a strong base's cations against a weak
/// acid's total, say) are summed exactly as integers before any logarithm: each weak acid
/// counts as its total less its undissociated part HA where the pH is above its pKa (as A-
/// below it), each weak base as its total less B where the pH is below BH+'s pKa.
template <class R>
R Chem_Ph(const Solute<R>* solutes, int count, int64_t volume_ul);

/// Terms of the charge balance a species gives per mole (a salt gives two; an indicator,
/// of negligible amount, none), into `out[0..2)`; returns how many.
template <class R>
int Chem_Terms(const SpeciesDesc& species, int64_t pmol, Solute<R>* out);

/// The built-in species (CONTRACT.md): HCl NaOH CH3COOH CH3COONa NH3 NH4Cl HF NaF and the
/// indicators BTB (pK 7.1, yellow -> blue), phenolphthalein (9.4, colourless -> pink) and
/// methyl_orange (3.7, red -> yellow).
int Species_BuiltinCount();
const SpeciesDesc& Species_Builtin(int index);
/// The built-in species of that name, or nullptr.
const SpeciesDesc* Species_FindBuiltin(const char* name);

/// SoluteState::particle_tap of liquid that is not one tap's solution alone.
constexpr uint8_t kNoTap = 0xFF;

/// The solutes of a `chemistry` scene (World::solutes; read only outside the core): each
/// place's amounts, pmol, in the same layout as DyeState's, and each place's pH, solved
/// again at the end of a step only where the composition changed (`dirty`). Carved from
/// the world buffer only when the scene lists `chemistry` and names a species.
template <class R>
struct SoluteState {
  int count;                         ///< species, 1..kMaxSpecies
  SpeciesDesc species[kMaxSpecies];  ///< what each is (SceneDesc::species)
  int64_t* container;                ///< container i's amounts: [i * count + j], pmol
  int64_t* particle;                 ///< per key-particle slot s (1..capacity): [s * count + j]
  int64_t* droplet;                  ///< per droplet slot (with `splash`), the same layout
  int64_t* grain;                    ///< per conventional particle slot, the same layout
  int64_t* source_pmol_per_l;        ///< per source: its solution, [s * count + j]
  int64_t* source_carry;             ///< per source: pmol x 10^-6 not yet emitted (exact)
  R* container_ph;                   ///< per container: the pH of its mean mixture
  R* particle_ph;                    ///< per key-particle slot
  R* droplet_ph;                     ///< per droplet slot
  R* grain_ph;                       ///< per conventional particle slot
  R* source_ph;                      ///< per source: the pH of its solution
  uint8_t* container_dirty;          ///< composition changed since the last solve
  uint8_t* particle_dirty;
  uint8_t* droplet_dirty;
  uint8_t* grain_dirty;
  uint8_t falling_dirty;  ///< some falling slot is dirty: the phase looks at the pools
  /// Per falling slot: the tap whose solution alone it holds (its composition is that
  /// solution's, to rounding), or kNoTap once it has met anything else. Two of the same
  /// tap merge without a solve.
  uint8_t* particle_tap;
  uint8_t* droplet_tap;
  uint8_t* grain_tap;
  int64_t ground[kMaxSpecies];  ///< what was spilled on the ground
  R ground_ph;                  ///< the pH of what was spilled (the puddle's colour)
  uint8_t ground_dirty;
  int64_t emitted[kMaxSpecies];  ///< what the sources emitted so far
  int64_t initial[kMaxSpecies];  ///< what the containers held at the start
  int64_t solves;                ///< pH solves so far (the cost: how often it runs)
};

/// One species' ledger (pmol): the same places as a dye's, and its error must be 0 at every
/// step too.
using SoluteLedger = DyeLedger;

/// The pH of `volume_ul` µL holding `amounts[0..s.count)` pmol of s's species.
template <class R>
R Chem_PhOfAmounts(const SoluteState<R>& s, const int64_t* amounts, int64_t volume_ul);

/// pmol of a solution of `pmol_per_l` in `volume_ul` µL, rounded to nearest (exact integer
/// arithmetic, no overflow for 20 M in 2000 L).
int64_t Chem_AmountIn(int64_t pmol_per_l, int64_t volume_ul);

}  // namespace shizuku
