// The core's scalar math: Fixed arithmetic and conversions, square roots, binary angles and
// trigonometry, the Fixed vector functions and Mat3_FromTilt.
//
// Every function is compared with double/libm evaluated at the exact input it received (a
// Fixed's raw value, a binary angle, a float), so input quantisation is not counted as
// error. The bounds are the worst errors that `shizuku-bench math --full` measured over the
// whole domain (docs/accuracy.md), rounded up a little. Sweeps step through 32-bit domains
// with a prime stride near 2^16 (about 65.5k inputs) and add the extremes.
//
// MathBitExact pins exact raw results (literals and FNV-1a hashes over strided inputs): the
// CI runs it on x86-64, arm64 and armhf, so any platform difference fails there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "shizuku/angle.h"
#include "shizuku/fixed.h"
#include "shizuku/real.h"
#include "shizuku/vec.h"

namespace test_math {
namespace {
#include "../core/src/trig_tables.inc"
}  // namespace
}  // namespace test_math

namespace test_math {
namespace {

using shizuku::Acos;
using shizuku::Angle;
using shizuku::Atan2;
using shizuku::Fixed;
using shizuku::Mat3;
using shizuku::Vec3;

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kTurn = 4294967296.0;     // binary-angle units per turn
constexpr uint32_t kStride = 65521;        // the largest prime below 2^16
constexpr double kRad16 = kTwoPi / 65536;  // 2^-32 turn, in 2^-16 rad

Fixed R(int32_t raw) {
  return Fixed::FromRaw(raw);
}
double D(Fixed f) {
  return f.ToDouble();
}

uint64_t Mix64(uint64_t x) {  // splitmix64: deterministic inputs, integers only
  x += UINT64_C(0x9e3779b97f4a7c15);
  x = (x ^ (x >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
  x = (x ^ (x >> 27)) * UINT64_C(0x94d049bb133111eb);
  return x ^ (x >> 31);
}
/// A raw value of log-uniform magnitude: a random 32-bit value divided by 2^0..2^31.
int32_t RandomRaw(uint64_t u) {
  const int64_t v = static_cast<int32_t>(static_cast<uint32_t>(u));
  return static_cast<int32_t>(v / (int64_t{1} << ((u >> 32) & 31)));
}
/// A vector whose components share a magnitude (2^0..2^31 raw), one of them possibly up to
/// 2^15 times shorter.
Vec3<Fixed> RandomVec(uint64_t i) {
  const uint64_t shift = (Mix64(i * 4) >> 40) % 32;
  auto c = [shift](uint64_t r) {
    const int64_t v = static_cast<int32_t>(static_cast<uint32_t>(r));
    return R(static_cast<int32_t>(v / (int64_t{1} << ((shift + (r >> 60)) % 32))));
  };
  return {c(Mix64(i * 4 + 1)), c(Mix64(i * 4 + 2)), c(Mix64(i * 4 + 3))};
}

/// Every kStride-th raw value from INT32_MIN, then the extremes and their neighbours.
template <class F>
void SweepRaw(F f) {
  for (int64_t r = INT32_MIN; r <= INT32_MAX; r += kStride) f(static_cast<int32_t>(r));
  for (int32_t r : {INT32_MIN, INT32_MIN + 1, -65537, -65536, -65535, -2, -1, 0, 1, 2, 65535, 65536,
                    65537, INT32_MAX - 1, INT32_MAX}) {
    f(r);
  }
}
/// Every kStride-th binary angle, then the quadrant boundaries and their neighbours.
template <class F>
void SweepTurn(F f) {
  for (uint64_t t = 0; t <= UINT32_MAX; t += kStride) f(Angle{static_cast<uint32_t>(t)});
  for (uint32_t q = 0; q < 4; ++q) {
    for (uint32_t d : {0u, 1u, 2u, 0xffffffffu, 0xfffffffeu}) f(Angle{(q << 30) + d});
  }
}

// References for sin and cos of a binary angle: the exact integer reduction to the nearest
// quarter turn, then libm on x = r * 2 pi / 2^32, |x| <= pi/4.
//
// Double: x = xh + xl with xh = r * hi exact (hi: 2 pi / 2^32 to 23 bits) and xl carrying
// the rest to about 2^-100; sin(xh + xl) = sin xh + (xl cos xh - xl^2/2 sin xh). About one
// ulp (libm's rounding and the final addition).
void SinCosRef(Angle a, double* s, double* c) {
  const uint32_t q = ((a.turn + (1u << 29)) >> 30) & 3u;
  const int32_t r = static_cast<int32_t>(a.turn - (q << 30));
  const double step = kTwoPi / kTurn;
  const double hi = std::ldexp(std::floor(std::ldexp(step, 52)), -52);
  const double lo = (step - hi) + 2.4492935982947064e-16 / kTurn;  // 2 pi - double(2 pi)
  const double xh = r * hi, xl = r * lo, h = xl * xl / 2;
  const double sh = std::sin(xh), ch = std::cos(xh);
  const double sx = sh + (ch * xl - sh * h), cx = ch - (sh * xl + ch * h);
  const double ss[4] = {sx, cx, -sx, -cx}, cc[4] = {cx, -sx, -cx, sx};
  *s = ss[q];
  *c = cc[q];
}

// Long double, for double results: where it is wider than double (x86-64: 64-bit
// mantissa, arm64: 113 bits) sinl/cosl of x in long double; on armhf long double is double
// and this is the double reference above, so the bounds for double results widen there.
using Ld = long double;
constexpr bool kWideLd = LDBL_MANT_DIG > DBL_MANT_DIG;
void SinCosRefL(Angle a, Ld* s, Ld* c) {
  if (!kWideLd) {
    double ds, dc;
    SinCosRef(a, &ds, &dc);
    *s = ds;
    *c = dc;
    return;
  }
  const uint32_t q = ((a.turn + (1u << 29)) >> 30) & 3u;
  const int32_t r = static_cast<int32_t>(a.turn - (q << 30));
  const Ld x = static_cast<Ld>(r) * (6.283185307179586476925286766559005768L / 4294967296.0L);
  const Ld sx = std::sin(x), cx = std::cos(x);
  const Ld ss[4] = {sx, cx, -sx, -cx}, cc[4] = {cx, -sx, -cx, sx};
  *s = ss[q];
  *c = cc[q];
}
/// The error of a binary angle against a reference in radians, in 2^-32 turn, wrapped.
double TurnError(Angle a, double ref_radians) {
  double d = a.turn - ref_radians * (kTurn / kTwoPi);
  d = std::fmod(d, kTurn);
  if (d > kTurn / 2) d -= kTurn;
  if (d < -kTurn / 2) d += kTurn;
  return d;
}
/// The ulp of the binade of |t| (float: 23 fraction bits, double: 52).
double Ulp(double t, int mant, int min_exp) {
  int e = 0;
  std::frexp(std::fabs(t), &e);
  return std::ldexp(1.0, std::max(e - 1 - mant, min_exp));
}
double UlpF(double t) {
  return Ulp(t, 23, -149);
}
double UlpD(double t) {
  return Ulp(t, 52, -1074);
}

/// Tracks the worst error and the input that gave it.
struct Worst {
  double err = 0;
  double at = 0;
  void Add(double e, double input) {
    e = std::fabs(e);
    if (!(e <= err)) err = e, at = input;  // a NaN counts as the worst
  }
};

// ---- Fixed arithmetic ----------------------------------------------------------------------

TEST(FixedArith, AddSubExactAndWrap) {
  for (uint64_t i = 0; i < 20000; ++i) {
    const int32_t a = RandomRaw(Mix64(2 * i)), b = RandomRaw(Mix64(2 * i + 1));
    const int64_t s = int64_t{a} + b, d = int64_t{a} - b;
    if (s >= INT32_MIN && s <= INT32_MAX) {
      ASSERT_EQ((R(a) + R(b)).raw(), s);
      ASSERT_FALSE(shizuku::Fixed_AddOverflows(R(a), R(b)));
    } else {
      ASSERT_TRUE(shizuku::Fixed_AddOverflows(R(a), R(b)));
    }
    if (d >= INT32_MIN && d <= INT32_MAX) {
      ASSERT_EQ((R(a) - R(b)).raw(), d);
    }
  }
  EXPECT_EQ((Fixed::One() + Fixed::One()).raw(), 131072);
  EXPECT_EQ((Fixed::Max() - Fixed::Max()).raw(), 0);
  EXPECT_EQ((Fixed::Min() + Fixed::Max()).raw(), -1);
  EXPECT_EQ((-Fixed::Max()).raw(), INT32_MIN + 1);
#if !defined(SHIZUKU_FIXED_TRAP)
  // Plain operators wrap modulo 2^32 like two's-complement integers.
  EXPECT_EQ(Fixed::Max() + Fixed::Epsilon(), Fixed::Min());
  EXPECT_EQ(Fixed::Min() - Fixed::Epsilon(), Fixed::Max());
  EXPECT_EQ(-Fixed::Min(), Fixed::Min());
  EXPECT_EQ(Fixed::Max() + Fixed::Max(), R(-2));
#endif
}

#if defined(SHIZUKU_FIXED_TRAP)
// With SHIZUKU_FIXED_TRAP (sanitizer builds) a wrapping plain operator traps at once.
TEST(FixedArithDeathTest, PlainOverflowTraps) {
  volatile int32_t max_raw = INT32_MAX, min_raw = INT32_MIN;
  EXPECT_DEATH((void)(R(max_raw) + Fixed::Epsilon()), "");
  EXPECT_DEATH((void)(R(min_raw) - Fixed::Epsilon()), "");
  EXPECT_DEATH((void)(-R(min_raw)), "");
  EXPECT_DEATH((void)(shizuku::FromInt<Fixed>(256) * R(max_raw / 128)), "");  // 65536
  EXPECT_DEATH((void)(Fixed::One() / R(max_raw / INT32_MAX)), "");            // 2^16: does not fit
}
#endif

// Round-half-up (towards +infinity) of p / 2^16, by an independent route.
int64_t MulRef(int32_t a, int32_t b) {
  const int64_t p = int64_t{a} * b;
  int64_t q = p / 65536, rem = p % 65536;
  if (rem < 0) q -= 1, rem += 65536;  // floor division
  return rem >= 32768 ? q + 1 : q;
}

TEST(FixedArith, MulRoundsToNearestTiesUp) {
  int checked = 0;
  Worst w;
  for (uint64_t i = 0; i < 60000; ++i) {
    const int32_t a = RandomRaw(Mix64(2 * i)), b = RandomRaw(Mix64(2 * i + 1));
    const int64_t ref = MulRef(a, b);
    const bool fits = ref >= INT32_MIN && ref <= INT32_MAX;
    ASSERT_EQ(shizuku::Fixed_MulOverflows(R(a), R(b)), !fits) << a << " * " << b;
    ASSERT_EQ(shizuku::Fixed_SatMul(R(a), R(b)).raw(), fits      ? ref
                                                       : ref > 0 ? INT32_MAX
                                                                 : INT32_MIN);
    if (!fits) continue;
    ++checked;
    ASSERT_EQ((R(a) * R(b)).raw(), ref) << a << " * " << b;
    const double p = static_cast<double>(a) * b;  // exact below 2^53
    if (std::fabs(p) < 9e15) w.Add(static_cast<double>(ref) - p / 65536, a);
  }
  EXPECT_GT(checked, 30000);
  EXPECT_LE(w.err, 0.5 + 1e-6);
  // Ties: +-1/2 LSB goes towards +infinity.
  EXPECT_EQ((R(1) * R(32768)).raw(), 1);
  EXPECT_EQ((R(-1) * R(32768)).raw(), 0);
  EXPECT_EQ((R(3) * R(32768)).raw(), 2);
  EXPECT_EQ((R(-3) * R(32768)).raw(), -1);
  EXPECT_EQ((R(1) * R(32767)).raw(), 0);
  EXPECT_EQ((Fixed::One() * Fixed::Max()), Fixed::Max());
  EXPECT_EQ((Fixed::One() * Fixed::Min()), Fixed::Min());
  EXPECT_EQ((R(-65536) * Fixed::Max()).raw(), -INT32_MAX);
  EXPECT_EQ((R(3) * int32_t{-7}).raw(), -21);
#if !defined(SHIZUKU_FIXED_TRAP)
  EXPECT_EQ(shizuku::FromInt<Fixed>(256) * shizuku::FromInt<Fixed>(128), Fixed::Min());  // 2^31
  EXPECT_EQ(R(-65536) * Fixed::Min(), Fixed::Min());  // -1 * -32768 wraps
#endif
}

TEST(FixedArith, DivRoundsToNearestTiesAway) {
  int checked = 0;
  for (uint64_t i = 0; i < 60000; ++i) {
    const int32_t a = RandomRaw(Mix64(2 * i + 7)), b = RandomRaw(Mix64(2 * i + 8));
    if (b == 0) continue;
    const int64_t n = int64_t{a} * 65536;
    // Whether the rounded quotient fits, from double (exact to far below an LSB here).
    const double exact = static_cast<double>(n) / b;
    if (exact >= 2147483647.5 || exact <= -2147483648.5) {
      ASSERT_EQ(shizuku::Fixed_SatDiv(R(a), R(b)).raw(), exact > 0 ? INT32_MAX : INT32_MIN);
      continue;
    }
    if (std::fabs(exact) >= 2147483647.0) continue;  // rounds to the limit or just past it
    ++checked;
    const int64_t q = (R(a) / R(b)).raw();
    ASSERT_EQ(shizuku::Fixed_SatDiv(R(a), R(b)).raw(), q);
    // |q b - n| <= |b| / 2, and at a tie q is the one further from zero.
    const int64_t e = q * b - n, twice = 2 * (e < 0 ? -e : e), ab = b < 0 ? -int64_t{b} : b;
    ASSERT_LE(twice, ab) << a << " / " << b << " gave " << q;
    if (twice == ab) {
      ASSERT_GT(std::fabs(static_cast<double>(q)), std::fabs(exact));
    }
  }
  EXPECT_GT(checked, 30000);
  // Negative divisors round like positive ones (this was 1.5 LSB off before the fix).
  EXPECT_EQ((Fixed::One() / shizuku::FromInt<Fixed>(3)).raw(), 21845);
  EXPECT_EQ((Fixed::One() / shizuku::FromInt<Fixed>(-3)).raw(), -21845);
  EXPECT_EQ((-Fixed::One() / shizuku::FromInt<Fixed>(-3)).raw(), 21845);
  EXPECT_EQ((-Fixed::One() / shizuku::FromInt<Fixed>(3)).raw(), -21845);
  EXPECT_EQ((R(1) / R(131072)).raw(), 1);  // 1/2 LSB: away from zero
  EXPECT_EQ((R(-1) / R(131072)).raw(), -1);
  EXPECT_EQ((R(1) / R(-131072)).raw(), -1);
  EXPECT_EQ((R(-1) / R(-131072)).raw(), 1);
  EXPECT_EQ((R(1) / R(131073)).raw(), 0);
  EXPECT_EQ((R(3) / int32_t{2}).raw(), 2);  // by an integer: the same rounding
  EXPECT_EQ((R(3) / int32_t{-2}).raw(), -2);
  EXPECT_EQ((R(-3) / int32_t{-2}).raw(), 2);
  EXPECT_EQ((R(5) / int32_t{3}).raw(), 2);
  // Division by zero: the saturated value of the dividend's sign; 0 / 0 = 0.
  EXPECT_EQ(Fixed::One() / Fixed(), Fixed::Max());
  EXPECT_EQ(-Fixed::Epsilon() / Fixed(), Fixed::Min());
  EXPECT_EQ(Fixed() / Fixed(), Fixed());
  EXPECT_EQ(Fixed::One() / int32_t{0}, Fixed::Max());
  EXPECT_EQ(Fixed::Min() / int32_t{0}, Fixed::Min());
  EXPECT_EQ(Fixed() / int32_t{0}, Fixed());
  EXPECT_EQ(shizuku::Fixed_SatDiv(-Fixed::One(), Fixed()), Fixed::Min());
#if !defined(SHIZUKU_FIXED_TRAP)
  EXPECT_EQ(Fixed::Min() / R(-65536), Fixed::Min());      // 32768 wraps
  EXPECT_EQ((Fixed::One() / Fixed::Epsilon()).raw(), 0);  // 2^32 wraps to 0
#endif
}

TEST(FixedSat, SaturatesAtBothEnds) {
  using shizuku::Fixed_SatAdd;
  using shizuku::Fixed_SatDiv;
  using shizuku::Fixed_SatMul;
  using shizuku::Fixed_SatNeg;
  using shizuku::Fixed_SatSub;
  const Fixed mx = Fixed::Max(), mn = Fixed::Min(), e = Fixed::Epsilon(), one = Fixed::One();
  EXPECT_EQ(Fixed_SatAdd(mx, e), mx);
  EXPECT_EQ(Fixed_SatAdd(mx, mx), mx);
  EXPECT_EQ(Fixed_SatAdd(mn, -e), mn);
  EXPECT_EQ(Fixed_SatAdd(mn, mn), mn);
  EXPECT_EQ(Fixed_SatAdd(mx, mn), R(-1));
  EXPECT_EQ(Fixed_SatAdd(mx, -e), R(INT32_MAX - 1));
  EXPECT_EQ(Fixed_SatSub(mn, e), mn);
  EXPECT_EQ(Fixed_SatSub(mx, -e), mx);
  EXPECT_EQ(Fixed_SatSub(mx, mn), mx);
  EXPECT_EQ(Fixed_SatSub(mn, mx), mn);
  EXPECT_EQ(Fixed_SatSub(Fixed(), mn), mx);
  EXPECT_EQ(Fixed_SatNeg(mn), mx);
  EXPECT_EQ(Fixed_SatNeg(mx), R(INT32_MIN + 1));
  EXPECT_EQ(Fixed_SatNeg(one), -one);
  EXPECT_EQ(shizuku::Abs(mn), mx);
  EXPECT_EQ(shizuku::Abs(-one), one);
  EXPECT_EQ(Fixed_SatMul(shizuku::FromInt<Fixed>(256), shizuku::FromInt<Fixed>(128)), mx);
  EXPECT_EQ(Fixed_SatMul(shizuku::FromInt<Fixed>(-256), shizuku::FromInt<Fixed>(128)), mn);
  EXPECT_EQ(Fixed_SatMul(shizuku::FromInt<Fixed>(-256), shizuku::FromInt<Fixed>(129)), mn);
  EXPECT_EQ(Fixed_SatMul(mn, mn), mx);
  EXPECT_EQ(Fixed_SatMul(mn, mx), mn);
  EXPECT_EQ(Fixed_SatMul(mx, -one), R(-INT32_MAX));
  EXPECT_EQ(Fixed_SatMul(mn, -one), mx);
  EXPECT_EQ(Fixed_SatDiv(one, e), mx);
  EXPECT_EQ(Fixed_SatDiv(-one, e), mn);
  EXPECT_EQ(Fixed_SatDiv(mn, -one), mx);
  EXPECT_EQ(Fixed_SatDiv(mn, one), mn);
  EXPECT_EQ(Fixed_SatDiv(one, Fixed()), mx);
  EXPECT_EQ(Fixed_SatDiv(Fixed(), Fixed()), Fixed());
  // Where nothing overflows, the saturating operations equal the plain ones.
  for (uint64_t i = 0; i < 20000; ++i) {
    const Fixed a = R(RandomRaw(Mix64(3 * i))), b = R(RandomRaw(Mix64(3 * i + 1)));
    if (!shizuku::Fixed_AddOverflows(a, b)) {
      ASSERT_EQ(Fixed_SatAdd(a, b), a + b);
    }
    if (!shizuku::Fixed_MulOverflows(a, b)) {
      ASSERT_EQ(Fixed_SatMul(a, b), a * b);
    }
  }
  EXPECT_EQ(shizuku::Min(one, -one), -one);
  EXPECT_EQ(shizuku::Max(one, -one), one);
}

TEST(FixedArith, FloorAndRound) {
  EXPECT_EQ(R(-32768).Floor(), -1);  // -0.5
  EXPECT_EQ(R(32768).Floor(), 0);
  EXPECT_EQ(R(-65536).Floor(), -1);
  EXPECT_EQ(Fixed::Max().Floor(), 32767);
  EXPECT_EQ(Fixed::Min().Floor(), -32768);
  EXPECT_EQ(R(32768).Round(), 1);  // ties towards +infinity
  EXPECT_EQ(R(-32768).Round(), 0);
  EXPECT_EQ(R(-98304).Round(), -1);  // -1.5
  EXPECT_EQ(R(-98305).Round(), -2);
  EXPECT_EQ(R(32767).Round(), 0);
  EXPECT_EQ(Fixed::Max().Round(), 32768);
  EXPECT_EQ(Fixed::Min().Round(), -32768);
}

// ---- Conversions ---------------------------------------------------------------------------

TEST(FixedConv, FromIntSaturates) {
  using shizuku::FromInt;
  EXPECT_EQ(FromInt<Fixed>(0).raw(), 0);
  EXPECT_EQ(FromInt<Fixed>(1).raw(), 65536);
  EXPECT_EQ(FromInt<Fixed>(-1).raw(), -65536);
  EXPECT_EQ(FromInt<Fixed>(32767).raw(), 32767 * 65536);
  EXPECT_EQ(FromInt<Fixed>(-32768), Fixed::Min());
  EXPECT_EQ(FromInt<Fixed>(32768), Fixed::Max());
  EXPECT_EQ(FromInt<Fixed>(-32769), Fixed::Min());
  EXPECT_EQ(FromInt<Fixed>(INT64_MAX), Fixed::Max());
  EXPECT_EQ(FromInt<Fixed>(INT64_MIN), Fixed::Min());
  EXPECT_EQ(FromInt<float>(-3), -3.0f);
  EXPECT_EQ(FromInt<double>(1 << 20), 1048576.0);
}

TEST(FixedConv, FromRatioRoundsTiesAwayAndSaturates) {
  const Fixed mx = Fixed::Max(), mn = Fixed::Min();
  EXPECT_EQ(Fixed::FromRatio(1, 3).raw(), 21845);
  EXPECT_EQ(Fixed::FromRatio(2, 3).raw(), 43691);
  EXPECT_EQ(Fixed::FromRatio(-1, 3).raw(), -21845);
  EXPECT_EQ(Fixed::FromRatio(1, -3).raw(), -21845);
  EXPECT_EQ(Fixed::FromRatio(-2, -3).raw(), 43691);
  EXPECT_EQ(Fixed::FromRatio(1, 131072).raw(), 1);  // 1/2 LSB
  EXPECT_EQ(Fixed::FromRatio(-1, 131072).raw(), -1);
  EXPECT_EQ(Fixed::FromRatio(1, -131072).raw(), -1);
  EXPECT_EQ(Fixed::FromRatio(1, 131073).raw(), 0);
  EXPECT_EQ(Fixed::FromRatio(7, 0), mx);
  EXPECT_EQ(Fixed::FromRatio(-7, 0), mn);
  EXPECT_EQ(Fixed::FromRatio(0, 0), Fixed());
  EXPECT_EQ(Fixed::FromRatio(32768, 1), mx);
  EXPECT_EQ(Fixed::FromRatio(-32768, 1), mn);
  EXPECT_EQ(Fixed::FromRatio(-65537, 2), mn);
  EXPECT_EQ(Fixed::FromRatio(2147483647, 65536), mx);
  EXPECT_EQ(Fixed::FromRatio(4294967295, 131072).raw(), INT32_MAX);  // 32767.99999237
  // The whole int64_t range, also with huge denominators (long division).
  EXPECT_EQ(Fixed::FromRatio(INT64_MAX, 1), mx);
  EXPECT_EQ(Fixed::FromRatio(INT64_MIN, 1), mn);
  EXPECT_EQ(Fixed::FromRatio(INT64_MIN, -1), mx);
  EXPECT_EQ(Fixed::FromRatio(1, INT64_MIN), Fixed());
  EXPECT_EQ(Fixed::FromRatio(INT64_MIN, INT64_MIN), Fixed::One());
  EXPECT_EQ(Fixed::FromRatio(INT64_MAX, INT64_MAX), Fixed::One());
  EXPECT_EQ(Fixed::FromRatio(INT64_MAX, INT64_MIN), -Fixed::One());
  EXPECT_EQ(Fixed::FromRatio(INT64_MAX - 1, INT64_MAX), Fixed::One());
  EXPECT_EQ(Fixed::FromRatio(INT64_MAX / 3, INT64_MAX).raw(), 21845);
  EXPECT_EQ(Fixed::FromRatio(INT64_C(1) << 45, INT64_C(1) << 62).raw(), 1);  // 1/2 LSB
  EXPECT_EQ(Fixed::FromRatio((INT64_C(1) << 45) - 1, INT64_C(1) << 62).raw(), 0);
  EXPECT_EQ(Fixed::FromRatio(-(INT64_C(1) << 45), INT64_C(1) << 62).raw(), -1);
  EXPECT_EQ(Fixed::FromRatio(INT64_C(1) << 50, INT64_C(3) << 50).raw(), 21845);
  // Random ratios, checked exactly: |r den - num 2^16| <= |den| / 2, ties away from zero.
  for (uint64_t i = 0; i < 40000; ++i) {
    const uint64_t u = Mix64(i), v = Mix64(i + 999999);
    const int64_t num = static_cast<int64_t>(u >> 18) * ((u & 1) ? -1 : 1) >> (u >> 58);
    int64_t den = static_cast<int32_t>(static_cast<uint32_t>(v)) >> ((v >> 40) % 31);
    if (den == 0) den = 1;
    const Fixed f = Fixed::FromRatio(num, den);
    const double exact = static_cast<double>(num) * 65536 / static_cast<double>(den);
    if (exact >= 2147483647.5 || exact <= -2147483648.5) {
      ASSERT_EQ(f, exact > 0 ? mx : mn) << num << "/" << den;
      continue;
    }
    if (std::fabs(exact) >= 2147483647.0) continue;
    const int64_t n = num * 65536, e = int64_t{f.raw()} * den - n;
    const int64_t twice = 2 * (e < 0 ? -e : e), ad = den < 0 ? -den : den;
    ASSERT_LE(twice, ad) << num << "/" << den << " gave " << f.raw();
    if (twice == ad) {
      ASSERT_GT(std::fabs(static_cast<double>(f.raw())), std::fabs(exact));
    }
  }
  // Huge denominators: against double (ratio exact to 2^-52).
  for (uint64_t i = 0; i < 20000; ++i) {
    const int64_t den = static_cast<int64_t>(Mix64(i) >> 1) | (INT64_C(1) << 50);
    const int64_t num = static_cast<int64_t>(Mix64(i + 77) >> (1 + i % 40)) * (i & 1 ? -1 : 1);
    const double exact = static_cast<double>(num) / static_cast<double>(den) * 65536;
    if (std::fabs(exact) >= 2147483647.0) continue;
    ASSERT_LE(std::fabs(Fixed::FromRatio(num, den).raw() - exact), 0.5 + 1e-6) << num << "/" << den;
  }
  EXPECT_EQ(shizuku::FromRatio<Fixed>(1, 4).raw(), 16384);
  EXPECT_EQ(shizuku::FromRatio<double>(1, 4), 0.25);
  EXPECT_EQ(shizuku::FromRatio<float>(-3, 4), -0.75f);
}

TEST(FixedConv, FromDoubleRoundsAndSaturates) {
  const double lsb = 1.0 / 65536;
  EXPECT_EQ(Fixed::FromDouble(0.5 * lsb).raw(), 1);  // ties away from zero
  EXPECT_EQ(Fixed::FromDouble(-0.5 * lsb).raw(), -1);
  EXPECT_EQ(Fixed::FromDouble(1.5 * lsb).raw(), 2);
  EXPECT_EQ(Fixed::FromDouble(-2.5 * lsb).raw(), -3);
  EXPECT_EQ(Fixed::FromDouble(std::nextafter(0.5, 0.0) * lsb).raw(), 0);  // was 1
  EXPECT_EQ(Fixed::FromDouble(-std::nextafter(0.5, 0.0) * lsb).raw(), 0);
  EXPECT_EQ(Fixed::FromDouble(0.1).raw(), 6554);
  EXPECT_EQ(Fixed::FromDouble(-0.1).raw(), -6554);
  EXPECT_EQ(Fixed::FromDouble(32767.99999).raw(), INT32_MAX);
  EXPECT_EQ(Fixed::FromDouble(32768.0), Fixed::Max());
  EXPECT_EQ(Fixed::FromDouble(1e300), Fixed::Max());
  EXPECT_EQ(Fixed::FromDouble(-32768.0), Fixed::Min());
  EXPECT_EQ(Fixed::FromDouble(-32768.000001), Fixed::Min());
  EXPECT_EQ(Fixed::FromDouble(-32767.999995).raw(), INT32_MIN);  // rounds to -32768
  EXPECT_EQ(Fixed::FromDouble(std::numeric_limits<double>::infinity()), Fixed::Max());
  EXPECT_EQ(Fixed::FromDouble(-std::numeric_limits<double>::infinity()), Fixed::Min());
  EXPECT_EQ(Fixed::FromDouble(std::numeric_limits<double>::quiet_NaN()), Fixed());
  EXPECT_EQ(Fixed::FromDouble(5e-324), Fixed());
  SweepRaw([](int32_t r) {  // exact round trip
    ASSERT_EQ(Fixed::FromDouble(R(r).ToDouble()).raw(), r);
    ASSERT_EQ(shizuku::Lit<Fixed>(R(r).ToDouble()).raw(), r);
    ASSERT_EQ(R(r).ToFloat(), static_cast<float>(R(r).ToDouble()));
  });
  for (uint64_t i = 0; i < 20000; ++i) {  // rounding to nearest, ties away
    const double d = static_cast<double>(RandomRaw(Mix64(i))) / 65536 +
                     static_cast<double>(Mix64(i + 5) >> 11) * 0x1p-53 / 65536;
    const double s = d * 65536, f = Fixed::FromDouble(d).raw();
    if (std::fabs(s) >= 2147483647.0) continue;
    ASSERT_LE(std::fabs(f - s), 0.5) << d;
    if (std::fabs(f - s) == 0.5) {
      ASSERT_GT(std::fabs(f), std::fabs(s));
    }
  }
}

TEST(FixedConv, FromE6IsExact) {
  using shizuku::FromE6;
  EXPECT_EQ(FromE6<Fixed>(1500000).raw(), 98304);
  EXPECT_EQ(FromE6<Fixed>(-1500000).raw(), -98304);
  EXPECT_EQ(FromE6<Fixed>(7630).raw(), 500);  // 500.04
  EXPECT_EQ(FromE6<Fixed>(7).raw(), 0);       // 0.46
  EXPECT_EQ(FromE6<Fixed>(8).raw(), 1);       // 0.52
  EXPECT_EQ(FromE6<Fixed>(-8).raw(), -1);
  EXPECT_EQ(FromE6<Fixed>(-980665000).raw(), -64268861);  // -64268861.44
  EXPECT_EQ(FromE6<Fixed>(32768000000), Fixed::Max());
  EXPECT_EQ(FromE6<Fixed>(32767999992).raw(), INT32_MAX);
  EXPECT_EQ(FromE6<Fixed>(-32768000000), Fixed::Min());
  EXPECT_EQ(FromE6<Fixed>(-32768000001), Fixed::Min());
  EXPECT_EQ(FromE6<Fixed>(INT64_MAX), Fixed::Max());
  EXPECT_EQ(FromE6<Fixed>(INT64_MIN), Fixed::Min());
  EXPECT_EQ(FromE6<double>(-980665000), -980.665);
  EXPECT_EQ(FromE6<float>(250000), 0.25f);
  // Exact rounding over the range: |r 10^6 - e6 2^16| <= 10^6 / 2 (never a tie).
  for (int64_t e6 = -32768000000; e6 <= 32767999999; e6 += 1000003 * 17) {
    const int64_t r = FromE6<Fixed>(e6).raw();
    const int64_t err = r * 1000000 - e6 * 65536;
    ASSERT_LT(2 * (err < 0 ? -err : err), 1000000) << e6;
  }
}

// ---- Square roots --------------------------------------------------------------------------

/// Checks that r is sqrt(v) rounded to nearest (or 2^32 - 1 where that does not fit).
::testing::AssertionResult IsqrtOk(uint64_t v, uint32_t r) {
  // Round to nearest: (r - 1/2)^2 < v < (r + 1/2)^2, i.e. r^2 - r + 1 <= v <= r^2 + r.
  const uint64_t rr = r;
  const uint64_t lo = rr == 0 ? 0 : rr * (rr - 1) + 1, hi = rr * (rr + 1);
  const bool ok = v >= lo && (v <= hi || r == UINT32_MAX);
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "Isqrt64(" << v << ") = " << r;
}

TEST(Isqrt, ExactOverRandom64BitValues) {
  using shizuku::Isqrt64;
  for (uint64_t i = 0; i < 100000; ++i) {
    const uint64_t u = Mix64(i);
    ASSERT_TRUE(IsqrtOk(u, Isqrt64(u)));
    const uint64_t s = u >> (i % 64);  // all magnitudes
    ASSERT_TRUE(IsqrtOk(s, Isqrt64(s)));
  }
}

TEST(Isqrt, EdgeCasesAndPerfectSquares) {
  using shizuku::Isqrt64;
  EXPECT_EQ(Isqrt64(0), 0u);
  EXPECT_EQ(Isqrt64(1), 1u);
  EXPECT_EQ(Isqrt64(2), 1u);
  EXPECT_EQ(Isqrt64(3), 2u);
  EXPECT_EQ(Isqrt64(4), 2u);
  EXPECT_EQ(Isqrt64(6), 2u);                                     // 2.449
  EXPECT_EQ(Isqrt64(7), 3u);                                     // 2.646
  EXPECT_EQ(Isqrt64(UINT64_MAX), UINT32_MAX);                    // 2^32 - 2^-33 would round to 2^32
  EXPECT_EQ(Isqrt64(UINT64_C(0xfffffffe00000001)), UINT32_MAX);  // (2^32 - 1)^2
  EXPECT_EQ(Isqrt64(UINT64_C(0xfffffffe00000000)), UINT32_MAX);
  EXPECT_EQ(Isqrt64(UINT64_C(1) << 62), 1u << 31);
  EXPECT_EQ(Isqrt64(UINT64_C(1) << 63), 3037000500u);  // 3037000499.98
  for (uint64_t i = 0; i < 20000; ++i) {
    const uint64_t k = 1 + Mix64(i) % (UINT64_C(0xffffffff) - 1);  // 1 .. 2^32 - 2
    ASSERT_EQ(Isqrt64(k * k), k);
    ASSERT_EQ(Isqrt64(k * k - 1), k);
    ASSERT_EQ(Isqrt64(k * k + 1), k);
    ASSERT_EQ(Isqrt64(k * k + k), k);          // (k + 1/2)^2 - 1/4: still k
    ASSERT_EQ(Isqrt64(k * k + k + 1), k + 1);  // just above (k + 1/2)^2
    ASSERT_EQ(Isqrt64(k * k - k + 1), k);      // just above (k - 1/2)^2
    ASSERT_EQ(Isqrt64(k * k - k), k - 1);
  }
  for (uint64_t k = 1; k < 3000; ++k) ASSERT_EQ(Isqrt64(k * k), k);
}

TEST(FixedSqrt, SqrtIsCorrectlyRounded) {
  Worst w;
  SweepRaw([&](int32_t r) {
    const uint32_t s = static_cast<uint32_t>(shizuku::Sqrt(R(r)).raw());
    if (r <= 0) {
      ASSERT_EQ(s, 0u) << r;
      return;
    }
    ASSERT_TRUE(IsqrtOk(static_cast<uint64_t>(r) << 16, s));
    w.Add(s - std::sqrt(static_cast<double>(r) * 65536), r);
  });
  EXPECT_LE(w.err, 0.5 + 1e-9) << "at raw " << w.at;
  EXPECT_EQ(shizuku::Sqrt(shizuku::FromInt<Fixed>(4)), shizuku::FromInt<Fixed>(2));
  EXPECT_EQ(shizuku::Sqrt(Fixed::One()), Fixed::One());
  EXPECT_EQ(shizuku::Sqrt(Fixed::Epsilon()).raw(), 256);   // 2^-8
  EXPECT_EQ(shizuku::Sqrt(R(2)).raw(), 362);               // 362.04
  EXPECT_EQ(shizuku::Sqrt(Fixed::Max()).raw(), 11863283);  // 181.019336
  EXPECT_EQ(shizuku::Sqrt(Fixed::Min()), Fixed());
  EXPECT_EQ(shizuku::Sqrt(-Fixed::One()), Fixed());
}

TEST(FixedSqrt, RsqrtWithinHalfLsb) {
  Worst w;
  SweepRaw([&](int32_t r) {
    const Fixed q = shizuku::Rsqrt(R(r));
    if (r <= 0) {
      ASSERT_EQ(q, Fixed::Max()) << r;
      return;
    }
    w.Add(q.raw() - 65536.0 / std::sqrt(static_cast<double>(r) / 65536), r);
  });
  EXPECT_LE(w.err, 0.50001) << "at raw " << w.at;
  EXPECT_EQ(shizuku::Rsqrt(Fixed::One()), Fixed::One());
  EXPECT_EQ(shizuku::Rsqrt(shizuku::FromInt<Fixed>(4)).raw(), 32768);
  EXPECT_EQ(shizuku::Rsqrt(Fixed::Epsilon()).raw(), 1 << 24);  // 256
  EXPECT_EQ(shizuku::Rsqrt(R(2)).raw(), 11863283);             // 181.02
  EXPECT_EQ(shizuku::Rsqrt(Fixed::Max()).raw(), 362);          // 0.005524
  EXPECT_EQ(shizuku::Rsqrt(Fixed()), Fixed::Max());
}

// ---- Binary angles -------------------------------------------------------------------------

TEST(AngleConv, FromDegreesE6IsExact) {
  using shizuku::Angle_FromDegreesE6;
  EXPECT_EQ(Angle_FromDegreesE6(0).turn, 0u);
  EXPECT_EQ(Angle_FromDegreesE6(90000000), shizuku::kQuarterTurn);
  EXPECT_EQ(Angle_FromDegreesE6(180000000), shizuku::kHalfTurn);
  EXPECT_EQ(Angle_FromDegreesE6(-90000000).turn, 3u << 30);
  EXPECT_EQ(Angle_FromDegreesE6(360000000).turn, 0u);
  EXPECT_EQ(Angle_FromDegreesE6(45000000).turn, 1u << 29);
  EXPECT_EQ(Angle_FromDegreesE6(1000000).turn, 11930465u);  // 11930464.71
  EXPECT_EQ(Angle_FromDegreesE6(1).turn, 12u);              // 11.93
  EXPECT_EQ(Angle_FromDegreesE6(-1).turn, 0u - 12u);
  EXPECT_EQ(Angle_FromDegreesE6(110000000).turn, 1312351118u);  // 1312351118.22
  EXPECT_EQ(Angle_FromDegreesE6(-110000000).turn, 0u - 1312351118u);
  EXPECT_EQ(Angle_FromDegreesE6(720000000 + 30000000), Angle_FromDegreesE6(30000000));
  EXPECT_EQ(Angle_FromDegreesE6(INT64_MAX), Angle_FromDegreesE6(INT64_MAX % 360000000));
  EXPECT_EQ(Angle_FromDegreesE6(INT64_MIN), Angle_FromDegreesE6(INT64_MIN % 360000000 + 360000000));
  // round(d 2^32 / 360e6) computed without the reduction by 2^6 (d 2^32 < 2^61).
  for (int64_t d = -400000000; d <= 400000000; d += 12207) {
    const int64_t m = ((d % 360000000) + 360000000) % 360000000;
    const int64_t ref = (m * (INT64_C(1) << 32) + 180000000) / 360000000;
    ASSERT_EQ(Angle_FromDegreesE6(d).turn, static_cast<uint32_t>(ref)) << d;
  }
}

TEST(AngleConv, FromRadiansRoundsToNearest) {
  using shizuku::Angle_FromRadians;
  const double pi = kTwoPi / 2;
  EXPECT_EQ(Angle_FromRadians(0.0).turn, 0u);
  EXPECT_EQ(Angle_FromRadians(pi / 2), shizuku::kQuarterTurn);
  EXPECT_EQ(Angle_FromRadians(pi), shizuku::kHalfTurn);
  EXPECT_EQ(Angle_FromRadians(-pi), shizuku::kHalfTurn);
  EXPECT_EQ(Angle_FromRadians(-pi / 2).turn, 3u << 30);
  EXPECT_EQ(Angle_FromRadians(2 * pi).turn, 0u);
  EXPECT_EQ(Angle_FromRadians(1.0).turn, 683565276u);  // 683565275.58
  EXPECT_EQ(Angle_FromRadians(std::numeric_limits<double>::quiet_NaN()).turn, 0u);
  EXPECT_EQ(Angle_FromRadians(std::numeric_limits<double>::infinity()).turn, 0u);
  EXPECT_EQ(Angle_FromRadians(1e300).turn, 0u);
  Worst w;
  for (uint64_t i = 0; i < 20000; ++i) {
    const double x = (static_cast<double>(Mix64(i) >> 11) * 0x1p-53 - 0.5) * 200.0;
    w.Add(TurnError(Angle_FromRadians(x), x), x);
    const Angle a{static_cast<uint32_t>(Mix64(i))};  // round trip of an exact angle
    ASSERT_EQ(Angle_FromRadians(shizuku::Angle_ToRadians(a)), a);
  }
  EXPECT_LE(w.err, 0.5 + 1e-5) << "at " << w.at;
  EXPECT_NEAR(shizuku::Angle_ToDegrees(shizuku::Angle_FromDegreesE6(-30000000)), -30.0, 1e-7);
  EXPECT_EQ(shizuku::Angle_ToDegrees(shizuku::kHalfTurn), -180.0);  // signed: [-180, 180)
}

TEST(AngleConv, WrapsExactly) {
  const Angle a{0xf0000000u}, b{0x20000000u};
  EXPECT_EQ((a + b).turn, 0x10000000u);
  EXPECT_EQ((b - a).turn, 0x30000000u);
  EXPECT_EQ((-b).turn, 0xe0000000u);
  EXPECT_EQ(a.Signed(), -0x10000000);
}

// ---- Trigonometry, Fixed -------------------------------------------------------------------

TEST(FixedTrig, SinCosWithinBound) {
  Worst ws, wc;
  SweepTurn([&](Angle a) {
    double s, c;
    SinCosRef(a, &s, &c);
    ws.Add(shizuku::Sin<Fixed>(a).raw() - s * 65536, a.turn);
    wc.Add(shizuku::Cos<Fixed>(a).raw() - c * 65536, a.turn);
  });
  // The full sweep (2^32 angles) measured 0.51925 LSB for both.
  EXPECT_LE(ws.err, 0.5195) << "Sin at turn " << ws.at;
  EXPECT_LE(wc.err, 0.5195) << "Cos at turn " << wc.at;
  EXPECT_GT(ws.err, 0.5);  // the interpolation error shows (the bound is tight)
}

TEST(FixedTrig, SinCosExactValuesAndSymmetry) {
  using shizuku::Cos;
  using shizuku::Sin;
  const Fixed one = Fixed::One();
  EXPECT_EQ(Sin<Fixed>(Angle{0}), Fixed());
  EXPECT_EQ(Sin<Fixed>(shizuku::kQuarterTurn), one);
  EXPECT_EQ(Sin<Fixed>(shizuku::kHalfTurn), Fixed());
  EXPECT_EQ(Sin<Fixed>(Angle{3u << 30}), -one);
  EXPECT_EQ(Cos<Fixed>(Angle{0}), one);
  EXPECT_EQ(Cos<Fixed>(shizuku::kQuarterTurn), Fixed());
  EXPECT_EQ(Cos<Fixed>(shizuku::kHalfTurn), -one);
  EXPECT_EQ(Sin<Fixed>(shizuku::Angle_FromDegreesE6(30000000)).raw(), 32768);
  EXPECT_EQ(Cos<Fixed>(shizuku::Angle_FromDegreesE6(60000000)).raw(), 32768);
  EXPECT_EQ(Sin<Fixed>(shizuku::Angle_FromDegreesE6(45000000)).raw(), 46341);  // 46340.95
  SweepTurn([&](Angle a) {
    const Fixed s = Sin<Fixed>(a), c = Cos<Fixed>(a);
    ASSERT_EQ(Sin<Fixed>(-a), -s) << a.turn;  // odd, exactly
    ASSERT_EQ(Cos<Fixed>(-a), c) << a.turn;   // even, exactly
    ASSERT_EQ(Sin<Fixed>(a + shizuku::kHalfTurn), -s) << a.turn;
    ASSERT_EQ(Sin<Fixed>(a + shizuku::kQuarterTurn), c) << a.turn;
    ASSERT_LE(shizuku::Abs(s), one);
    ASSERT_LE(shizuku::Abs(c), one);
    const double n = D(s) * D(s) + D(c) * D(c);  // about 1 LSB at most
    ASSERT_NEAR(n, 1.0, 2.0 / 65536) << a.turn;
  });
}

TEST(FixedTrig, Atan2WithinBound) {
  Worst w;
  auto check = [&w](int32_t y, int32_t x) {
    if (x == 0 && y == 0) return;
    w.Add(TurnError(Atan2(R(y), R(x)), std::atan2(static_cast<double>(y), x)), y);
  };
  for (uint64_t i = 0; i < 40000; ++i) {
    check(RandomRaw(Mix64(2 * i)), RandomRaw(Mix64(2 * i + 1)));
    // A uniform direction at a log-uniform distance.
    const uint64_t u = Mix64(i + 123456789);
    const double dir = static_cast<double>(u >> 32) * (kTwoPi / kTurn);
    const double r = std::exp2(static_cast<double>(u & 0xffffffffu) * (31.0 / kTurn));
    check(static_cast<int32_t>(std::lround(r * std::sin(dir))),
          static_cast<int32_t>(std::lround(r * std::cos(dir))));
  }
  SweepRaw([&](int32_t v) {
    check(v, 65536);
    check(65536, v);
    check(v, INT32_MIN);
    check(INT32_MAX, v);
  });
  // The full measurement: 213 units of 2^-32 turn (0.0204 x 2^-16 rad).
  EXPECT_LE(w.err, 214.0) << "at y raw " << w.at;
  EXPECT_LE(w.err * kRad16, 0.0206);
  EXPECT_GT(w.err, 150.0);
}

TEST(FixedTrig, Atan2ExactValuesAndSymmetry) {
  const Fixed one = Fixed::One(), z = Fixed();
  EXPECT_EQ(Atan2(z, z).turn, 0u);
  EXPECT_EQ(Atan2(z, one).turn, 0u);
  EXPECT_EQ(Atan2(z, -one), shizuku::kHalfTurn);
  EXPECT_EQ(Atan2(one, z), shizuku::kQuarterTurn);
  EXPECT_EQ(Atan2(-one, z).turn, 3u << 30);
  EXPECT_EQ(Atan2(one, one).turn, 1u << 29);
  EXPECT_EQ(Atan2(-one, -one).turn, 5u << 29);
  EXPECT_EQ(Atan2(Fixed::Min(), Fixed::Min()).turn, 5u << 29);
  EXPECT_EQ(Atan2(Fixed::Max(), Fixed::Max()).turn, 1u << 29);
  EXPECT_EQ(Atan2(Fixed::Epsilon(), Fixed::Max()).turn, 1u);  // 0.32: t is rounded to 2^-30
  EXPECT_EQ(Atan2(Fixed::Min(), z).turn, 3u << 30);
  for (uint64_t i = 0; i < 20000; ++i) {
    const int32_t y = RandomRaw(Mix64(2 * i)), x = RandomRaw(Mix64(2 * i + 1));
    if (y == INT32_MIN || x == INT32_MIN) continue;
    const Angle a = Atan2(R(y), R(x));
    ASSERT_EQ(Atan2(R(-y), R(x)), y == 0 && x < 0 ? a : -a) << y << " " << x;
    if (x != 0) {
      ASSERT_EQ(Atan2(R(y), R(-x)), shizuku::kHalfTurn - a) << y << " " << x;
    }
  }
}

TEST(FixedTrig, AcosWholeDomain) {
  Worst w;
  for (int32_t r = -65536; r <= 65536; ++r) {
    w.Add(TurnError(Acos(R(r)), std::acos(r / 65536.0)), r);
  }
  // sqrt(1 - x^2) is rounded to 2^-16 before atan2: about 1/2 LSB in radians.
  EXPECT_LE(w.err * kRad16, 0.5025) << "at raw " << w.at;
  EXPECT_GT(w.err * kRad16, 0.45);
  EXPECT_EQ(Acos(Fixed::One()).turn, 0u);
  EXPECT_EQ(Acos(-Fixed::One()), shizuku::kHalfTurn);
  EXPECT_EQ(Acos(Fixed()), shizuku::kQuarterTurn);
  EXPECT_EQ(Acos(shizuku::FromInt<Fixed>(2)).turn, 0u);  // clamped to [-1, 1]
  EXPECT_EQ(Acos(Fixed::Max()).turn, 0u);
  EXPECT_EQ(Acos(Fixed::Min()), shizuku::kHalfTurn);
  EXPECT_EQ(Acos(R(-65537)), shizuku::kHalfTurn);
  for (int32_t r = 0; r <= 65536; r += 7) {
    ASSERT_EQ((Acos(R(r)) + Acos(R(-r))).turn, 1u << 31) << r;  // acos(-x) = pi - acos(x)
  }
}

// ---- Trigonometry and roots, float and double ---------------------------------------------

TEST(RealTrig, SinCosDoubleAndFloat) {
  Worst sd, cd, sf, cf;
  SweepTurn([&](Angle a) {
    Ld s, c;
    SinCosRefL(a, &s, &c);
    const double ds = static_cast<double>(s), dc = static_cast<double>(c);
    sd.Add(static_cast<double>((shizuku::Sin<double>(a) - s) / UlpD(ds)), a.turn);
    cd.Add(static_cast<double>((shizuku::Cos<double>(a) - c) / UlpD(dc)), a.turn);
    sf.Add((shizuku::Sin<float>(a) - ds) / UlpF(ds), a.turn);
    cf.Add((shizuku::Cos<float>(a) - dc) / UlpF(dc), a.turn);
  });
  // The full sweep (2^32 angles, x86-64) measured 1.82 ulp for double; float results are
  // correctly rounded.
  const double bound = kWideLd ? 1.85 : 2.85;
  EXPECT_LE(sd.err, bound) << "at turn " << sd.at;
  EXPECT_LE(cd.err, bound) << "at turn " << cd.at;
  EXPECT_GT(sd.err, 1.0);
  EXPECT_LE(sf.err, 0.5 + 1e-6) << "at turn " << sf.at;
  EXPECT_LE(cf.err, 0.5 + 1e-6) << "at turn " << cf.at;
  EXPECT_EQ(shizuku::Sin<double>(Angle{0}), 0.0);
  EXPECT_EQ(shizuku::Sin<double>(shizuku::kQuarterTurn), 1.0);
  EXPECT_EQ(shizuku::Cos<double>(shizuku::kHalfTurn), -1.0);
  EXPECT_EQ(shizuku::Sin<double>(shizuku::kHalfTurn), 0.0);  // not 1.2e-16: exact reduction
  EXPECT_EQ(shizuku::Cos<float>(shizuku::kQuarterTurn), 0.0f);
  EXPECT_NEAR(shizuku::Sin<double>(Angle{1}), kTwoPi / kTurn, 1e-25);
}

TEST(RealTrig, Atan2AndAcosDoubleAndFloat) {
  // Binary-angle results: the best possible is 1/2 unit (2^-33 turn, 7.3e-10 rad).
  Worst ad, af, cd, cf;
  for (uint64_t i = 0; i < 40000; ++i) {
    const uint64_t u = Mix64(i), v = Mix64(i + 555);
    const double y =
        std::ldexp(static_cast<double>(u >> 11) * 0x1p-53 - 0.5, static_cast<int>(u % 200) - 100);
    const double x =
        std::ldexp(static_cast<double>(v >> 11) * 0x1p-53 - 0.5, static_cast<int>(v % 200) - 100);
    ad.Add(TurnError(Atan2(y, x), std::atan2(y, x)), y);
    const float fy = static_cast<float>(y), fx = static_cast<float>(x);
    af.Add(TurnError(Atan2(fy, fx), std::atan2(static_cast<double>(fy), fx)), fy);
    const double c = static_cast<double>(v >> 11) * 0x1p-52 - 1.0;  // [-1, 1)
    const double near1 = (i & 1 ? -1 : 1) * (1 - std::ldexp(c + 1, -static_cast<int>(u % 60)));
    cd.Add(TurnError(Acos(c), std::acos(c)), c);
    cd.Add(TurnError(Acos(near1), std::acos(near1)), near1);
    const float fc = static_cast<float>(c);
    cf.Add(TurnError(Acos(fc), std::acos(static_cast<double>(fc))), fc);
  }
  EXPECT_LE(ad.err, 0.5 + 1e-6) << "at y " << ad.at;
  EXPECT_LE(af.err, 0.5 + 1e-6) << "at y " << af.at;
  EXPECT_LE(cd.err, 0.5 + 1e-6) << "at " << cd.at;
  EXPECT_LE(cf.err, 0.5 + 1e-6) << "at " << cf.at;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Atan2(0.0, 0.0).turn, 0u);
  EXPECT_EQ(Atan2(0.0, -1.0), shizuku::kHalfTurn);
  EXPECT_EQ(Atan2(-0.0, -1.0), shizuku::kHalfTurn);  // -pi and pi are one binary angle
  EXPECT_EQ(Atan2(-1.0, 0.0).turn, 3u << 30);
  EXPECT_EQ(Atan2(inf, inf).turn, 1u << 29);
  EXPECT_EQ(Atan2(-inf, 1.0).turn, 3u << 30);
  EXPECT_EQ(Atan2(1e-300, 1e300).turn, 0u);
  EXPECT_EQ(Atan2(nan, 1.0).turn, 0u);  // NaN gives 0
  EXPECT_EQ(Atan2(1.0f, -1.0f).turn, 3u << 29);
  EXPECT_EQ(Acos(2.0).turn, 0u);  // clamped
  EXPECT_EQ(Acos(-2.0), shizuku::kHalfTurn);
  EXPECT_EQ(Acos(0.0), shizuku::kQuarterTurn);
  EXPECT_EQ(Acos(nan).turn, 0u);
  EXPECT_EQ(Acos(-1.0f), shizuku::kHalfTurn);
}

TEST(RealRoots, SqrtAndRsqrtDoubleAndFloat) {
  Worst rf;
  for (uint64_t i = 0; i < 40000; ++i) {
    uint64_t b = Mix64(i) >> 1;
    if ((b >> 52) == 0x7ff) b &= ~(UINT64_C(1) << 62);  // finite
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (x == 0) continue;
    ASSERT_EQ(shizuku::Sqrt(x), std::sqrt(x)) << x;       // correctly rounded: identical
    ASSERT_EQ(shizuku::Rsqrt(x), 1 / std::sqrt(x)) << x;  // two roundings (1.5 ulp)
    uint32_t fb = static_cast<uint32_t>(Mix64(i + 3)) >> 1;
    if ((fb >> 23) == 0xff) fb &= ~(1u << 30);
    float f;
    std::memcpy(&f, &fb, sizeof f);
    if (f == 0) continue;
    ASSERT_EQ(shizuku::Sqrt(f), std::sqrt(f)) << f;
    const double rr = 1 / std::sqrt(static_cast<double>(f));
    rf.Add((shizuku::Rsqrt(f) - rr) / UlpF(rr), f);
  }
  EXPECT_LE(rf.err, 1.5) << "at " << rf.at;  // against double: measured 1.49 ulp
  EXPECT_GT(rf.err, 1.0);
  EXPECT_EQ(shizuku::Sqrt(-1.0), 0.0);
  EXPECT_EQ(shizuku::Sqrt(0.0f), 0.0f);
  EXPECT_EQ(shizuku::Sqrt(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(shizuku::Rsqrt(0.0), 1e300);
  EXPECT_EQ(shizuku::Rsqrt(-1.0f), 1e30f);
  EXPECT_EQ(shizuku::Rsqrt(4.0), 0.5);
}

// ---- The trigonometric tables --------------------------------------------------------------

TEST(TrigTables, EveryEntryMatchesDouble) {
  static_assert(kSinSegmentsLog2 == 10 && kAtanSegmentsLog2 == 9, "table sizes changed");
  static_assert(sizeof kSinQ30 + sizeof kAtanTurn == 6152, "6 KB of tables");
  for (int i = 0; i <= 1 << kSinSegmentsLog2; ++i) {
    const double ref = std::sin(kTwoPi / 4 * i / (1 << kSinSegmentsLog2)) * 1073741824.0;
    ASSERT_LE(std::fabs(kSinQ30[i] - ref), 0.5 + 1e-6) << "kSinQ30[" << i << "]";
    if (i > 0) {
      ASSERT_GT(kSinQ30[i], kSinQ30[i - 1]);
    }
  }
  EXPECT_EQ(kSinQ30[0], 0);
  EXPECT_EQ(kSinQ30[1 << kSinSegmentsLog2], 1 << 30);
  for (int i = 0; i <= 1 << kAtanSegmentsLog2; ++i) {
    const double ref =
        std::atan(static_cast<double>(i) / (1 << kAtanSegmentsLog2)) / kTwoPi * kTurn;
    ASSERT_LE(std::fabs(kAtanTurn[i] - ref), 0.5 + 1e-6) << "kAtanTurn[" << i << "]";
    if (i > 0) {
      ASSERT_GT(kAtanTurn[i], kAtanTurn[i - 1]);
    }
  }
  EXPECT_EQ(kAtanTurn[0], 0u);
  EXPECT_EQ(kAtanTurn[1 << kAtanSegmentsLog2], 1u << 29);
}

// ---- Fixed vectors -------------------------------------------------------------------------

/// The exact error of a Q16.16 result r against a Q32.32 value given as a sum of products,
/// in LSB: r 2^16 - sum, taken modulo 2^64 (exact because it is far below 2^63).
double Q32Error(Fixed r, uint64_t sum) {
  const uint64_t d = static_cast<uint64_t>(int64_t{r.raw()}) * 65536u - sum;
  return static_cast<double>(static_cast<int64_t>(d)) / 65536;
}
uint64_t P(Fixed a, Fixed b) {
  return static_cast<uint64_t>(int64_t{a.raw()} * b.raw());
}
double ExactDot(Vec3<Fixed> a, Vec3<Fixed> b) {  // in raw units, to 2^-52 relative
  return (static_cast<double>(a.x.raw()) * b.x.raw() + static_cast<double>(a.y.raw()) * b.y.raw() +
          static_cast<double>(a.z.raw()) * b.z.raw()) /
         65536;
}
Vec3<Fixed> V(int32_t x, int32_t y, int32_t z) {
  return {R(x), R(y), R(z)};
}
double LengthRef(Vec3<Fixed> v) {  // in raw units
  const double x = v.x.raw(), y = v.y.raw(), z = v.z.raw();
  return std::sqrt(x * x + y * y + z * z);
}

TEST(FixedVec, DotAndCrossRoundOnceAndSaturate) {
  using shizuku::Cross;
  using shizuku::Dot;
  int in_range = 0;
  for (uint64_t i = 0; i < 40000; ++i) {
    const Vec3<Fixed> a = RandomVec(2 * i), b = RandomVec(2 * i + 1);
    const double d = ExactDot(a, b);
    const Fixed r = Dot(a, b);
    if (std::fabs(d) < 2147483647.0) {
      ++in_range;
      const double e = Q32Error(r, P(a.x, b.x) + P(a.y, b.y) + P(a.z, b.z));
      ASSERT_LE(e, 0.5) << i;  // ties go towards +infinity: +1/2 happens, -1/2 never
      ASSERT_GT(e, -0.5) << i;
    } else {
      ASSERT_EQ(r, d > 0 ? Fixed::Max() : Fixed::Min()) << i;
    }
    const Vec3<Fixed> c = Cross(a, b);
    const double cx =
        (static_cast<double>(a.y.raw()) * b.z.raw() - static_cast<double>(a.z.raw()) * b.y.raw()) /
        65536;
    if (std::fabs(cx) < 2147483647.0) {
      ASSERT_LE(std::fabs(Q32Error(c.x, P(a.y, b.z) - P(a.z, b.y))), 0.5) << i;
    } else {
      ASSERT_EQ(c.x, cx > 0 ? Fixed::Max() : Fixed::Min()) << i;
    }
  }
  EXPECT_GT(in_range, 20000);
  // Near the range limit, where a naive x * x would overflow long before.
  const Fixed m = Fixed::Max(), n = Fixed::Min();
  EXPECT_EQ(Dot(Vec3<Fixed>{m, m, m}, Vec3<Fixed>{m, m, m}), m);
  EXPECT_EQ(Dot(Vec3<Fixed>{n, n, n}, Vec3<Fixed>{n, n, n}), m);
  EXPECT_EQ(Dot(Vec3<Fixed>{n, n, n}, Vec3<Fixed>{m, m, m}), n);
  EXPECT_EQ(Dot(Vec3<Fixed>{n, n, n}, Vec3<Fixed>{n, n, m}), m);
  const Fixed big = shizuku::FromInt<Fixed>(30000), half = Fixed::FromRatio(1, 2);
  EXPECT_EQ(Dot(Vec3<Fixed>{big, big, Fixed()}, Vec3<Fixed>{half, -half, Fixed::One()}),
            Fixed());  // 15000 - 15000: the huge terms cancel exactly
  EXPECT_EQ(Dot(Vec3<Fixed>{big, n, m}, Vec3<Fixed>{Fixed::One(), Fixed(), Fixed()}), big);
  EXPECT_EQ(Dot(V(1, 0, 0), V(32768, 0, 0)).raw(), 1);  // 1/2 LSB: towards +infinity
  EXPECT_EQ(Dot(V(-1, 0, 0), V(32768, 0, 0)).raw(), 0);
  EXPECT_EQ(Cross(Vec3<Fixed>{m, Fixed(), Fixed()}, Vec3<Fixed>{Fixed(), m, Fixed()}),
            (Vec3<Fixed>{Fixed(), Fixed(), m}));
  EXPECT_EQ(Cross(Vec3<Fixed>{n, n, n}, Vec3<Fixed>{m, n, n}).y, n);  // 2^31 - 2^63: no wrap
  const Vec3<Fixed> ex{Fixed::One(), Fixed(), Fixed()}, ey{Fixed(), Fixed::One(), Fixed()};
  EXPECT_EQ(Cross(ex, ey), (Vec3<Fixed>{Fixed(), Fixed(), Fixed::One()}));
}

TEST(FixedVec, LengthCorrectlyRoundedToTheLimit) {
  Worst w;
  for (uint64_t i = 0; i < 40000; ++i) {
    const Vec3<Fixed> v = RandomVec(i);
    const double ref = LengthRef(v);
    const Fixed l = shizuku::Length(v);
    if (ref >= 2147483647.5) {
      ASSERT_EQ(l, Fixed::Max()) << i;
      continue;
    }
    w.Add(l.raw() - ref, static_cast<double>(i));
  }
  EXPECT_LE(w.err, 0.5 + 1e-6) << "at " << w.at;
  const int32_t k = 18000 * 65536;  // |v| = 31176.9: in range, while x * x is not
  EXPECT_EQ(shizuku::Length(V(k, k, k)).raw(), 2043210271);  // 31176.8358 * 2^16
  EXPECT_EQ(shizuku::Length(V(k, -k, 0)).raw(), 1668274200);
  EXPECT_EQ(shizuku::Length(V(INT32_MIN, 0, 0)), Fixed::Max());  // 32768 does not fit
  EXPECT_EQ(shizuku::Length(V(INT32_MAX, 0, 0)), Fixed::Max());
  EXPECT_EQ(shizuku::Length(V(INT32_MIN, INT32_MIN, INT32_MIN)), Fixed::Max());
  EXPECT_EQ(shizuku::Length(V(0, 0, 0)), Fixed());
  EXPECT_EQ(shizuku::Length(V(1, 1, 1)).raw(), 2);  // 1.73 LSB
  EXPECT_EQ(shizuku::Length(V(3, 4, 0)).raw(), 5);
  EXPECT_EQ(shizuku::Length(V(-3 * 65536, 0, 4 * 65536)).raw(), 5 * 65536);
}

TEST(FixedVec, NormalizeWithinHalfLsbAtAnyLength) {
  Worst w;
  for (uint64_t i = 0; i < 40000; ++i) {
    const Vec3<Fixed> v = RandomVec(i + 1000000);
    const double l = LengthRef(v);
    const Vec3<Fixed> n = shizuku::Normalize(v);
    if (l == 0) {
      ASSERT_EQ(n, shizuku::Vec3_Zero<Fixed>());
      continue;
    }
    w.Add(n.x.raw() - v.x.raw() / l * 65536, static_cast<double>(i));
    w.Add(n.y.raw() - v.y.raw() / l * 65536, static_cast<double>(i));
    w.Add(n.z.raw() - v.z.raw() / l * 65536, static_cast<double>(i));
    ASSERT_NEAR(D(shizuku::Length(n)), 1.0, 1.5 / 65536) << i;
  }
  // Measured 0.50003 over 2^28 vectors (the root carries >= 31 bits).
  EXPECT_LE(w.err, 0.5001) << "at " << w.at;
  // Short vectors keep their direction (the divisor is not the rounded |v|).
  EXPECT_EQ(shizuku::Normalize(V(1, 1, 0)), V(46341, 46341, 0));
  EXPECT_EQ(shizuku::Normalize(V(1, 0, 0)), V(65536, 0, 0));
  EXPECT_EQ(shizuku::Normalize(V(0, -1, 0)), V(0, -65536, 0));
  EXPECT_EQ(shizuku::Normalize(V(655, 300, -100)), V(59018, 27031, -9010));
  EXPECT_EQ(shizuku::Normalize(V(INT32_MIN, INT32_MIN, INT32_MIN)),
            V(-37837, -37837, -37837));  // 0.57735 * 2^16 = 37837.23
  EXPECT_EQ(shizuku::Normalize(V(INT32_MAX, 0, 0)), V(65536, 0, 0));
  EXPECT_EQ(shizuku::Normalize(V(0, 0, 0)), V(0, 0, 0));
}

// ---- Mat3_FromTilt -------------------------------------------------------------------------

// The reference rotation, built from CONTRACT.md's words: right-hand rotations about world
// axes, first psi about the container's own axis (y, which is world y before any tilt), then
// phi about world x, then theta about world z. Applied to a vector, in double.
struct Rot {
  Ld s, c;
};
Rot RotOf(Angle a) {
  Rot r;
  SinCosRefL(a, &r.s, &r.c);
  return r;
}
void Apply(Ld v[3], int axis, Rot r) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // x: (y, z), y: (z, x), z: (x, y)
  const Ld vi = v[i], vj = v[j];
  v[i] = r.c * vi - r.s * vj;
  v[j] = r.s * vi + r.c * vj;
}
template <class T>
Ld Val(T v) {
  return shizuku::ToDouble(v);
}

template <class T>
double TiltError(Angle th, Angle ph, Angle ps) {
  const Mat3<T> m = shizuku::Mat3_FromTilt<T>(th, ph, ps);
  const Vec3<T> col[3] = {m.c0, m.c1, m.c2};
  Ld err = 0;
  for (int k = 0; k < 3; ++k) {
    Ld v[3] = {k == 0 ? 1.0L : 0.0L, k == 1 ? 1.0L : 0.0L, k == 2 ? 1.0L : 0.0L};
    Apply(v, 1, RotOf(ps));
    Apply(v, 0, RotOf(ph));
    Apply(v, 2, RotOf(th));
    err = std::max(err, std::fabs(Val(col[k].x) - v[0]));
    err = std::max(err, std::fabs(Val(col[k].y) - v[1]));
    err = std::max(err, std::fabs(Val(col[k].z) - v[2]));
  }
  return static_cast<double>(err);
}

TEST(Tilt, MatchesTheContractConvention) {
  using shizuku::Angle_FromDegreesE6;
  const Angle ten = Angle_FromDegreesE6(10000000), zero{0};
  // theta > 0 tips the top (+y) towards -x; phi > 0 tips it towards +z; psi spins about y.
  const Mat3<double> t = shizuku::Mat3_FromTilt<double>(ten, zero, zero);
  EXPECT_LT(t.c1.x, -0.17);
  EXPECT_NEAR(t.c1.z, 0.0, 1e-15);
  const Mat3<double> p = shizuku::Mat3_FromTilt<double>(zero, ten, zero);
  EXPECT_GT(p.c1.z, 0.17);
  EXPECT_NEAR(p.c1.x, 0.0, 1e-15);
  const Mat3<Fixed> s = shizuku::Mat3_FromTilt<Fixed>(zero, zero, ten);
  EXPECT_EQ(s.c1, (Vec3<Fixed>{Fixed(), Fixed::One(), Fixed()}));  // the axis stays
  EXPECT_LT(s.c0.z, -Fixed::FromRatio(17, 100));                   // x turns towards -z
  // The order: psi first. With phi = 90 degrees the spin still turns about the container's
  // own axis, which now points along +z: x goes to (cos psi, sin psi, 0) in world axes...
  const Angle q = shizuku::kQuarterTurn;
  const Mat3<double> o = shizuku::Mat3_FromTilt<double>(zero, q, ten);
  EXPECT_NEAR(o.c1.z, 1.0, 1e-15);
  EXPECT_NEAR(o.c0.x, std::cos(shizuku::Angle_ToRadians(ten)), 1e-15);
  EXPECT_NEAR(o.c0.y, std::sin(shizuku::Angle_ToRadians(ten)), 1e-15);
  // ...and theta comes last, about world z.
  const Mat3<double> l = shizuku::Mat3_FromTilt<double>(q, q, zero);
  EXPECT_NEAR(l.c1.z, 1.0, 1e-15);  // z is theta's own axis: the top stays at +z
  EXPECT_NEAR(l.c0.y, 1.0, 1e-15);  // x turned to +y
  EXPECT_EQ(shizuku::Mat3_FromTilt<Fixed>(zero, zero, zero).c0,
            (shizuku::Mat3_Identity<Fixed>().c0));
}

TEST(Tilt, AccurateAndOrthonormal) {
  Worst wf, wl, wd, ortho;
  for (uint64_t i = 0; i < 8000; ++i) {
    const uint64_t u = Mix64(i), w = Mix64(i + 31337);
    const Angle th{static_cast<uint32_t>(u)}, ph{static_cast<uint32_t>(u >> 32)};
    const Angle ps{static_cast<uint32_t>(w)};
    wf.Add(TiltError<Fixed>(th, ph, ps) * 65536, static_cast<double>(i));
    wl.Add(TiltError<float>(th, ph, ps) * 8388608, static_cast<double>(i));
    wd.Add(TiltError<double>(th, ph, ps) * 4503599627370496.0, static_cast<double>(i));
    const Mat3<Fixed> m = shizuku::Mat3_FromTilt<Fixed>(th, ph, ps);
    const Vec3<Fixed> c[3] = {m.c0, m.c1, m.c2};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const double d = D(c[a].x) * D(c[b].x) + D(c[a].y) * D(c[b].y) + D(c[a].z) * D(c[b].z);
        ortho.Add((d - (a == b ? 1.0 : 0.0)) * 65536, static_cast<double>(i));
      }
    }
  }
  // Full measurement (2^26 matrices): 2.86 LSB (Fixed), 1.51 x 2^-23 (float), 2.10 x 2^-52
  // (double).
  EXPECT_LE(wf.err, 2.9) << "at " << wf.at;
  EXPECT_LE(wl.err, 1.55) << "at " << wl.at;
  EXPECT_LE(wd.err, kWideLd ? 2.15 : 8.0) << "at " << wd.at;
  EXPECT_LE(ortho.err, 5.7) << "at " << ortho.at;  // 2M matrices: 5.63 LSB
}

// ---- Bit-exactness across targets ----------------------------------------------------------

class Fnv {
 public:
  void Add(uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      h_ = (h_ ^ ((v >> (8 * i)) & 0xffu)) * UINT64_C(0x100000001b3);
    }
  }
  void Add(Fixed f) { Add(static_cast<uint32_t>(f.raw())); }
  void Add(Angle a) { Add(a.turn); }
  void Add(float f) {
    uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    Add(b);
  }
  void Add(double d) {
    uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    Add(static_cast<uint32_t>(b));
    Add(static_cast<uint32_t>(b >> 32));
  }
  template <class T>
  void Add(Vec3<T> v) {
    Add(v.x);
    Add(v.y);
    Add(v.z);
  }
  template <class T>
  void Add(const Mat3<T>& m) {
    Add(m.c0);
    Add(m.c1);
    Add(m.c2);
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = UINT64_C(0xcbf29ce484222325);
};

constexpr int kHashInputs = 20000;
constexpr uint32_t kHashStride = 214741;  // a prime near 2^32 / 20000

int32_t HashRaw(int i) {
  return static_cast<int32_t>(0x80000000u + kHashStride * i);
}
int32_t HashPositive(int i) {
  return static_cast<int32_t>((kHashStride / 2) * i + 1);
}
Angle HashAngle(int i) {
  return Angle{0x1234u + kHashStride * static_cast<uint32_t>(i)};
}
/// A second operand: pseudo-random, of log-uniform size.
int32_t HashOther(int i) {
  return RandomRaw(Mix64(static_cast<uint64_t>(i)));
}

struct Pinned {
  const char* name;
  uint64_t (*hash)();
  uint64_t expected;
};

template <class F>
uint64_t HashOf(F f) {
  Fnv h;
  for (int i = 0; i < kHashInputs; ++i) f(h, i);
  return h.value();
}

uint64_t HashSqrt() {
  return HashOf([](Fnv& h, int i) { h.Add(shizuku::Sqrt(R(HashPositive(i)))); });
}
uint64_t HashRsqrt() {
  return HashOf([](Fnv& h, int i) { h.Add(shizuku::Rsqrt(R(HashPositive(i)))); });
}
uint64_t HashSin() {
  return HashOf([](Fnv& h, int i) { h.Add(shizuku::Sin<Fixed>(HashAngle(i))); });
}
uint64_t HashCos() {
  return HashOf([](Fnv& h, int i) { h.Add(shizuku::Cos<Fixed>(HashAngle(i))); });
}
uint64_t HashAtan2() {
  return HashOf([](Fnv& h, int i) { h.Add(Atan2(R(HashRaw(i)), R(HashOther(i)))); });
}
uint64_t HashAcos() {
  return HashOf([](Fnv& h, int i) { h.Add(Acos(R(-70000 + 7 * i))); });
}
uint64_t HashMul() {
  return HashOf([](Fnv& h, int i) {
    const Fixed a = R(HashRaw(i)), b = R(HashOther(i));
    h.Add(shizuku::Fixed_MulOverflows(a, b) ? shizuku::Fixed_SatMul(a, b) : a * b);
  });
}
uint64_t HashDiv() {
  return HashOf([](Fnv& h, int i) {
    const Fixed a = R(HashRaw(i)), b = R(HashOther(i + 1));
    const int64_t q = b.raw() == 0 ? 0 : Fixed::DivRound(int64_t{a.raw()} * 65536, b.raw());
    h.Add(q >= INT32_MIN && q <= INT32_MAX ? a / b : shizuku::Fixed_SatDiv(a, b));
  });
}
uint64_t HashFromRatio() {
  return HashOf([](Fnv& h, int i) {
    const uint64_t u = Mix64(static_cast<uint64_t>(i) + 4242);
    h.Add(Fixed::FromRatio(static_cast<int64_t>(u) >> (i % 64), HashOther(i) | 1));
  });
}
uint64_t HashDot() {
  return HashOf([](Fnv& h, int i) {
    h.Add(shizuku::Dot(RandomVec(2 * static_cast<uint64_t>(i)),
                       RandomVec(2 * static_cast<uint64_t>(i) + 1)));
  });
}
uint64_t HashCross() {
  return HashOf([](Fnv& h, int i) {
    h.Add(shizuku::Cross(RandomVec(2 * static_cast<uint64_t>(i)),
                         RandomVec(2 * static_cast<uint64_t>(i) + 1)));
  });
}
uint64_t HashLength() {
  return HashOf([](Fnv& h, int i) { h.Add(shizuku::Length(RandomVec(static_cast<uint64_t>(i)))); });
}
uint64_t HashNormalize() {
  return HashOf(
      [](Fnv& h, int i) { h.Add(shizuku::Normalize(RandomVec(static_cast<uint64_t>(i)))); });
}
template <class T>
uint64_t HashTilt() {
  return HashOf([](Fnv& h, int i) {
    const uint64_t u = Mix64(static_cast<uint64_t>(i));
    h.Add(shizuku::Mat3_FromTilt<T>(Angle{static_cast<uint32_t>(u)},
                                    Angle{static_cast<uint32_t>(u >> 32)}, HashAngle(i)));
  });
}
uint64_t HashDegreesE6() {
  return HashOf([](Fnv& h, int i) {
    h.Add(shizuku::Angle_FromDegreesE6(static_cast<int64_t>(Mix64(static_cast<uint64_t>(i))) >>
                                       (i % 40)));
  });
}
// float and double: IEEE operations without contraction, so these are expected to agree too.
template <class T>
uint64_t HashRealTrig() {
  return HashOf([](Fnv& h, int i) {
    const Angle a = HashAngle(i);
    h.Add(shizuku::Sin<T>(a));
    h.Add(shizuku::Cos<T>(a));
    const T y = static_cast<T>(HashRaw(i) / 65536.0), x = static_cast<T>(HashOther(i) / 65536.0);
    h.Add(Atan2(y, x));
    h.Add(Acos(static_cast<T>((i - kHashInputs / 2) / (kHashInputs / 2.0))));
    h.Add(shizuku::Sqrt(static_cast<T>(HashPositive(i) / 65536.0)));
    h.Add(shizuku::Rsqrt(static_cast<T>(HashPositive(i) / 65536.0)));
  });
}
uint64_t HashFromRadians() {
  return HashOf([](Fnv& h, int i) {
    h.Add(shizuku::Angle_FromRadians(static_cast<double>(HashRaw(i)) / 1e6));
  });
}

TEST(MathBitExact, PinnedHashes) {
  const Pinned pins[] = {
      {"Sqrt", HashSqrt, UINT64_C(0xd55a75d447fa8fc5)},
      {"Rsqrt", HashRsqrt, UINT64_C(0x27c4128b025832d9)},
      {"Sin", HashSin, UINT64_C(0x3b743679241c7ea4)},
      {"Cos", HashCos, UINT64_C(0xb49d7b3c58918e37)},
      {"Atan2", HashAtan2, UINT64_C(0x531d83fc28a88198)},
      {"Acos", HashAcos, UINT64_C(0xac475ac5406a7b36)},
      {"mul", HashMul, UINT64_C(0xb78a6466a8bbff04)},
      {"div", HashDiv, UINT64_C(0x0203daadd8098499)},
      {"FromRatio", HashFromRatio, UINT64_C(0x403b23701e3f1210)},
      {"Dot", HashDot, UINT64_C(0x08944bd740743580)},
      {"Cross", HashCross, UINT64_C(0xb082e235cdc8990b)},
      {"Length", HashLength, UINT64_C(0xc7650e347c9fda38)},
      {"Normalize", HashNormalize, UINT64_C(0x63d4f00d5ef144ee)},
      {"Mat3_FromTilt<Fixed>", HashTilt<Fixed>, UINT64_C(0xa439ec73d09aab41)},
      {"Angle_FromDegreesE6", HashDegreesE6, UINT64_C(0x880f70ab9678c3a0)},
      {"Angle_FromRadians", HashFromRadians, UINT64_C(0x119698b69290de70)},
      {"float Sin/Cos/Atan2/Acos/Sqrt/Rsqrt", HashRealTrig<float>, UINT64_C(0x1878bcd4299c7cc7)},
      {"double Sin/Cos/Atan2/Acos/Sqrt/Rsqrt", HashRealTrig<double>, UINT64_C(0x8a341e8edc667a28)},
      {"Mat3_FromTilt<float>", HashTilt<float>, UINT64_C(0xebdee33babaa0a60)},
      {"Mat3_FromTilt<double>", HashTilt<double>, UINT64_C(0xb71aa94402443743)},
  };
  for (const Pinned& p : pins) {
    const uint64_t h = p.hash();
    EXPECT_EQ(h, p.expected) << p.name << ": 0x" << std::hex << h;
  }
}

TEST(MathBitExact, PinnedValues) {
  using shizuku::Cos;
  using shizuku::Sin;
  struct Raw {
    int32_t in, out;
  };
  struct Turn {
    uint32_t in;
    int32_t out;
  };
  struct Binary {
    int32_t a, b, out;
  };
  struct AngleOut {
    int32_t y, x;
    uint32_t out;
  };
  struct AcosCase {
    int32_t in;
    uint32_t out;
  };
  const Raw sqrt_cases[] = {
      {0, 0},
      {1, 256},
      {2, 362},
      {3, 443},
      {65535, 65535},
      {65536, 65536},
      {65537, 65536},
      {131072, 92682},
      {1000000, 256000},
      {123456789, 2844444},
      {2147483646, 11863283},
      {2147483647, 11863283},
      {-1, 0},
  };
  for (const Raw& c : sqrt_cases) EXPECT_EQ(shizuku::Sqrt(R(c.in)).raw(), c.out) << c.in;
  const Raw rsqrt_cases[] = {
      {0, 2147483647},   {1, 16777216},     {2, 11863283},    {3, 9686330},     {65535, 65537},
      {65536, 65536},    {65537, 65536},    {131072, 46341},  {1000000, 16777}, {123456789, 1510},
      {2147483646, 362}, {2147483647, 362}, {-1, 2147483647},
  };
  for (const Raw& c : rsqrt_cases) EXPECT_EQ(shizuku::Rsqrt(R(c.in)).raw(), c.out) << c.in;
  const Turn sin_cases[] = {
      {0x00000000u, 0},     {0x00000001u, 0},      {0x00003039u, 1},      {0x0fffffffu, 25080},
      {0x20000000u, 46341}, {0x3fffffffu, 65536},  {0x40000001u, 65536},  {0x5a5a5a5au, 52299},
      {0x80000001u, 0},     {0xa0000000u, -46341}, {0xc0000000u, -65536}, {0xdeadbeefu, -47819},
      {0xffffffffu, 0},
  };
  for (const Turn& c : sin_cases) EXPECT_EQ(Sin<Fixed>(Angle{c.in}).raw(), c.out) << c.in;
  const Turn cos_cases[] = {
      {0x00000000u, 65536},  {0x00000001u, 65536},  {0x00003039u, 65536}, {0x0fffffffu, 60547},
      {0x20000000u, 46341},  {0x3fffffffu, 0},      {0x40000001u, 0},     {0x5a5a5a5au, -39494},
      {0x80000001u, -65536}, {0xa0000000u, -46341}, {0xc0000000u, 0},     {0xdeadbeefu, 44814},
      {0xffffffffu, 65536},
  };
  for (const Turn& c : cos_cases) EXPECT_EQ(Cos<Fixed>(Angle{c.in}).raw(), c.out) << c.in;
  const AngleOut atan2_cases[] = {
      {65536, 65536, 0x20000000u},   {1, 3, 0x0d1bfa46u},
      {-1, 3, 0xf2e405bau},          {3, -1, 0x4d1bfa46u},
      {-7, -7, 0xa0000000u},         {100000, 1, 0x3fffe54du},
      {1, 100000, 0x00001ab3u},      {2147483647, -2147483648, 0x60000000u},
      {-2147483648, 1, 0xc0000001u}, {-12345678, 23456789, 0xec42b71au},
      {5, 0, 0x40000000u},           {0, -5, 0x80000000u},
      {777, -99999, 0x7faef4f0u},
  };
  for (const AngleOut& c : atan2_cases) {
    EXPECT_EQ(Atan2(R(c.y), R(c.x)).turn, c.out) << c.y << ", " << c.x;
  }
  const AcosCase acos_cases[] = {
      {-65537, 0x80000000u}, {-65536, 0x80000000u}, {-65535, 0x7fc662bau}, {-32768, 0x5555514cu},
      {-1, 0x400028beu},     {0, 0x40000000u},      {1, 0x3fffd742u},      {12345, 0x38476e4eu},
      {32768, 0x2aaaaeb4u},  {46341, 0x20000000u},  {65535, 0x00399d46u},  {65536, 0x00000000u},
      {65537, 0x00000000u},
  };
  for (const AcosCase& c : acos_cases) EXPECT_EQ(Acos(R(c.in)).turn, c.out) << c.in;
  const Binary mul_cases[] = {
      {65536, 65536, 65536},
      {1, 32768, 1},
      {-1, 32768, 0},
      {3, 32768, 2},
      {-3, 32768, -1},
      {12345678, -23456, -4418644},
      {-98765, -43210, 65119},
      {2147483647, 65536, 2147483647},
      {-2147483648, 65536, -2147483648},
      {11862016, 11862016, 2147024896},
      {7, 9, 0},
      {-32769, 65537, -32770},
      {1000000, 2000, 30518},
  };
  for (const Binary& c : mul_cases)
    EXPECT_EQ((R(c.a) * R(c.b)).raw(), c.out) << c.a << " * " << c.b;
  const Binary div_cases[] = {
      {65536, 196608, 21845},
      {65536, -196608, -21845},
      {-65536, -196608, 21845},
      {1, 131072, 1},
      {-1, 131072, -1},
      {1, -131072, -1},
      {123456789, 987654, 8192003},
      {-5, 3, -109227},
      {5, -3, -109227},
      {2147483647, 2147483647, 65536},
      {-2147483648, 2147483647, -65536},
      {65536, 65537, 65535},
      {-100, -7, 936229},
  };
  for (const Binary& c : div_cases)
    EXPECT_EQ((R(c.a) / R(c.b)).raw(), c.out) << c.a << " / " << c.b;
  struct VecCase {
    int32_t v[3], length, n[3];
  };
  const VecCase vec_cases[] = {
      {{65536, 0, 0}, 65536, {65536, 0, 0}},
      {{1, 1, 0}, 1, {46341, 46341, 0}},
      {{1, 1, 1}, 2, {37837, 37837, 37837}},
      {{3, 4, 0}, 5, {39322, 52429, 0}},
      {{655, 300, -100}, 727, {59018, 27031, -9010}},
      {{-123456, 654321, -111111}, 675073, {-11985, 63521, -10787}},
      {{2147483647, 2147483647, 2147483647}, 2147483647, {37837, 37837, 37837}},
      {{-2147483648, 0, 0}, 2147483647, {-65536, 0, 0}},
      {{1179648000, 1179648000, 1179648000}, 2043210271, {37837, 37837, 37837}},
      {{-5, 7, -9}, 12, {-26320, 36848, -47376}},
      {{1000, -1000000, 100000000}, 100005000, {1, -655, 65533}},
      {{-65536, -65536, 65536}, 113512, {-37837, -37837, 37837}},
  };
  const int32_t dot_next[] = {
      // Dot(vec_cases[i].v, vec_cases[i + 1].v)
      1, 0, 0, 0, 1931, 2147483647, -2147483648, -2147483648, -126000, -13840, 100999000, -65536,
  };
  const int n_vec = static_cast<int>(sizeof vec_cases / sizeof vec_cases[0]);
  for (int i = 0; i < n_vec; ++i) {
    const VecCase& c = vec_cases[i];
    const Vec3<Fixed> v = V(c.v[0], c.v[1], c.v[2]);
    EXPECT_EQ(shizuku::Length(v).raw(), c.length) << i;
    EXPECT_EQ(shizuku::Normalize(v), V(c.n[0], c.n[1], c.n[2])) << i;
    const VecCase& d = vec_cases[(i + 1) % n_vec];
    EXPECT_EQ(shizuku::Dot(v, V(d.v[0], d.v[1], d.v[2])).raw(), dot_next[i]) << i;
  }
  struct TiltCase {
    uint32_t theta, phi, psi;
    int32_t m[9];  // c0, c1, c2
  };
  const TiltCase tilt_cases[] = {
      {0x00000000u, 0x00000000u, 0x00000000u, {65536, 0, 0, 0, 65536, 0, 0, 0, 65536}},
      {0x0e38e38eu, 0x00000000u, 0x00000000u, {61584, 22415, 0, -22415, 61584, 0, 0, 0, 65536}},
      {0x00000000u, 0x0e38e38eu, 0x00000000u, {65536, 0, 0, 0, 61584, 22415, 0, -22415, 61584}},
      {0x00000000u, 0x00000000u, 0x0e38e38eu, {61584, 0, -22415, 0, 65536, 0, 22415, 0, 61584}},
      {0x40000000u, 0x40000000u, 0x40000000u, {-65536, 0, 0, 0, 0, 65536, 0, 65536, 0}},
      {0x12345678u,
       0x9abcdef0u,
       0x0fedcba9u,
       {61226, 12438, 19786, 22435, -46825, -39986, 6548, 44131, -48005}},
  };
  for (const TiltCase& c : tilt_cases) {
    const Mat3<Fixed> m = shizuku::Mat3_FromTilt<Fixed>(Angle{c.theta}, Angle{c.phi}, Angle{c.psi});
    EXPECT_EQ(m.c0, V(c.m[0], c.m[1], c.m[2])) << c.theta << " " << c.phi << " " << c.psi;
    EXPECT_EQ(m.c1, V(c.m[3], c.m[4], c.m[5])) << c.theta << " " << c.phi << " " << c.psi;
    EXPECT_EQ(m.c2, V(c.m[6], c.m[7], c.m[8])) << c.theta << " " << c.phi << " " << c.psi;
  }
}

}  // namespace
}  // namespace test_math
