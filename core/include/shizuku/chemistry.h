// Acid–base chemistry, its first part (issue 15): the pH of an ideal aqueous mixture at 25 °C
// by charge balance, for any mix of strong acids and bases, monoprotic weak acids and bases
// and indicators (weak acids of negligible amount), in every scalar type and deterministic
// in Q16.16. Not yet: solutes carried by the world, `solution =` in scene files, the report,
// indicator colours (docs/chemistry.md says what stands).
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

#include "shizuku/real.h"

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
  int64_t nmol;  ///< amount, nmol (1e-9 mol): 0.01 M in 25 mL is 250000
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

}  // namespace shizuku
