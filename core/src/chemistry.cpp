// The pH by charge balance in log10 (chemistry.h).
#include "shizuku/chemistry.h"

namespace shizuku {
namespace {

#include "chemistry_tables.inc"

constexpr int kSteps = 64;  // kLog10OnePlusQ16 entries per unit of d
constexpr int kPkw = 14;    // -log10 Kw at 25 °C

// log10(1 + 10^-d) for d >= 0 (0 beyond the table's 8: below 4.4e-9).
template <class R>
R Log10OnePlus(R d) {
  const R x = Max(d, R()) * FromInt<R>(kSteps);
  if (!(x < FromInt<R>(8 * kSteps))) return R();
  const int i = ToIndex(x);
  const R t = x - FromInt<R>(i);
  return FromRatio<R>(kLog10OnePlusQ16[i], 65536) +
         FromRatio<R>(kLog10OnePlusQ16[i + 1] - kLog10OnePlusQ16[i], 65536) * t;
}

// log10(10^a + 10^b).
template <class R>
R LogSum(R a, R b) {
  return a < b ? b + Log10OnePlus(b - a) : a + Log10OnePlus(a - b);
}

// log2(n) for n >= 1, Q16.16 in an int64 (the leading bit's place and a table of the next
// eight bits, interpolated over the sixteen after them).
int64_t Log2Q16(int64_t n) {
  int msb = 63 - __builtin_clzll(static_cast<unsigned long long>(n));
  const int64_t f24 = msb >= 24 ? n >> (msb - 24) : n << (24 - msb);  // [2^24, 2^25)
  const int i = static_cast<int>((f24 - (int64_t{1} << 24)) >> 16);
  const int64_t t = f24 & 0xFFFF;
  const int64_t m =
      kLog2MantissaQ16[i] + (((kLog2MantissaQ16[i + 1] - kLog2MantissaQ16[i]) * t) >> 16);
  return int64_t{msb} * 65536 + m;
}

}  // namespace

template <class R>
R Chem_Log10Ratio(int64_t num, int64_t den) {
  if (num <= 0 || den <= 0) return FromInt<R>(-99);  // none: far below anything that counts
  // log10 2 = 0.30102999566 as 2^-32 units; log2 (< 64 in Q16.16: 2^22) times it fits.
  const int64_t l2 = Log2Q16(num) - Log2Q16(den);
  const int64_t l10 = (l2 * INT64_C(1292913987)) / (INT64_C(1) << 32);
  return FromRatio<R>(l10, 65536);
}

template <class R>
R Chem_Softplus10(R x) {
  return x > R() ? x + Log10OnePlus(x) : Log10OnePlus(-x);
}

template <class R>
R Chem_Ph(const Solute<R>* solutes, int count, int64_t volume_ul) {
  const int64_t per_litre = 1000000 * (volume_ul > 0 ? volume_ul : 1);  // pmol / this = mol/L
  // log10 P - log10 N at pH: decreasing in pH.
  auto balance = [&](R ph) {
    R pos = -ph, neg = ph - FromInt<R>(kPkw);  // [H3O+], [OH-]
    int64_t net = 0;                           // exact: cations less anions, pmol
    for (int k = 0; k < count; ++k) {
      const Solute<R>& s = solutes[k];
      if (s.pmol <= 0) continue;
      const R log_c = Chem_Log10Ratio<R>(s.pmol, per_litre);
      switch (s.kind) {
        case SoluteKind::kStrongAcid:
          net -= s.pmol;
          break;
        case SoluteKind::kStrongBase:
          net += s.pmol;
          break;
        case SoluteKind::kWeakBase:
          if (ph < s.pka) {  // BH+ = c - B, B = c / (1 + 10^(pKa - pH))
            net += s.pmol;
            neg = LogSum(neg, log_c - Chem_Softplus10(s.pka - ph));
          } else {  // BH+ = c / (1 + 10^(pH - pKa))
            pos = LogSum(pos, log_c - Chem_Softplus10(ph - s.pka));
          }
          break;
        default:             // weak acids and indicators
          if (ph > s.pka) {  // A- = c - HA, HA = c / (1 + 10^(pH - pKa))
            net -= s.pmol;
            pos = LogSum(pos, log_c - Chem_Softplus10(ph - s.pka));
          } else {  // A- = c / (1 + 10^(pKa - pH))
            neg = LogSum(neg, log_c - Chem_Softplus10(s.pka - ph));
          }
          break;
      }
    }
    if (net > 0) pos = LogSum(pos, Chem_Log10Ratio<R>(net, per_litre));
    if (net < 0) neg = LogSum(neg, Chem_Log10Ratio<R>(-net, per_litre));
    return pos - neg;
  };
  R lo = FromInt<R>(-2), hi = FromInt<R>(16);
  for (int i = 0; i < 48; ++i) {
    const R mid = (lo + hi) * Lit<R>(0.5);
    if (!(mid > lo) || !(mid < hi)) break;  // the type's resolution
    if (balance(mid) > R()) {
      lo = mid;  // more positive charge than negative: the pH is higher
    } else {
      hi = mid;
    }
  }
  return (lo + hi) * Lit<R>(0.5);
}

#define SHIZUKU_X(R)                               \
  template R Chem_Log10Ratio<R>(int64_t, int64_t); \
  template R Chem_Softplus10<R>(R);                \
  template R Chem_Ph<R>(const Solute<R>*, int, int64_t);
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

}  // namespace shizuku
