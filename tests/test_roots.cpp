// The integer square roots (core/include/shizuku/fixed_roots.h) against the digit-by-digit method
// they replaced, kept here as the reference: Isqrt64, Sqrt, Rsqrt, Length and Normalize must
// give the same bits for every input (every pinned state hash depends on them). Each piece's
// bound is checked where it is tightest (both ends of every table interval, at every scale),
// and the results over whole ranges, at the boundaries where a root's rounding turns
// (k^2 +- k), and over a few million random inputs: under a second in a Release build.
// RootsExhaustive.* (disabled: run with --gtest_also_run_disabled_tests) compares every
// positive Q16.16 input of Sqrt and Rsqrt, 2^31 each, in a few minutes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "shizuku/fixed.h"
#include "shizuku/fixed_roots.h"
#include "shizuku/vec.h"

namespace test_roots {
namespace {

using shizuku::Fixed;
using shizuku::Vec3;
namespace rd = shizuku::roots_detail;

// ---- The reference: the method of core/src/math.cpp before the table-seeded roots -------

uint32_t RefIsqrt64(uint64_t v) {
  if (v == 0) return 0;
  const int top = 63 - __builtin_clzll(v);
  uint64_t bit = uint64_t{1} << (top & ~1);
  uint64_t rem = v, root = 0;
  while (bit != 0) {
    const uint64_t trial = root + bit;
    const uint64_t take = uint64_t{0} - static_cast<uint64_t>(rem >= trial);
    rem -= trial & take;
    root = (root >> 1) + (bit & take);
    bit >>= 2;
  }
  if (rem > root && root < 0xffffffffu) ++root;
  return static_cast<uint32_t>(root);
}
Fixed RefSqrt(Fixed x) {
  if (x.raw() <= 0) return Fixed();
  return Fixed::FromRaw(static_cast<int32_t>(RefIsqrt64(static_cast<uint64_t>(x.raw()) << 16)));
}
Fixed RefRsqrt(Fixed x) {
  if (x.raw() <= 0) return Fixed::Max();
  uint64_t v = static_cast<uint64_t>(x.raw());
  const int lz = __builtin_clzll(v);
  const int k = lz > 1 ? (lz - 1) / 2 : 0;
  v <<= 2 * k;
  const uint64_t t = RefIsqrt64(v);
  const uint64_t q = ((uint64_t{1} << (24 + k)) + t / 2) / t;
  return q > INT32_MAX ? Fixed::Max() : Fixed::FromRaw(static_cast<int32_t>(q));
}
uint64_t SquaredRaw(Fixed v) {
  const int64_t r = v.raw();
  return static_cast<uint64_t>(r * r);
}
Fixed RefLength(Vec3<Fixed> a) {
  const uint32_t l = RefIsqrt64(SquaredRaw(a.x) + SquaredRaw(a.y) + SquaredRaw(a.z));
  return l > INT32_MAX ? Fixed::Max() : Fixed::FromRaw(static_cast<int32_t>(l));
}
Vec3<Fixed> RefNormalize(Vec3<Fixed> a) {
  uint64_t s = SquaredRaw(a.x) + SquaredRaw(a.y) + SquaredRaw(a.z);
  if (s == 0) return shizuku::Vec3_Zero<Fixed>();
  const int lz = __builtin_clzll(s);
  const int k = lz > 2 ? (lz - 2) / 2 : 0;
  s <<= 2 * k;
  const int64_t l = RefIsqrt64(s);
  const int64_t scale = int64_t{65536} << k;
  auto c = [l, scale](Fixed v) {
    return Fixed::Saturate(Fixed::DivRound(int64_t{v.raw()} * scale, l));
  };
  return {c(a.x), c(a.y), c(a.z)};
}

// ---- Inputs --------------------------------------------------------------------------------

uint64_t Mix64(uint64_t x) {  // splitmix64
  x += UINT64_C(0x9e3779b97f4a7c15);
  x = (x ^ (x >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
  x = (x ^ (x >> 27)) * UINT64_C(0x94d049bb133111eb);
  return x ^ (x >> 31);
}
/// A random value of log-uniform magnitude (0 to 64 bits).
uint64_t LogUniform64(uint64_t i) {
  return Mix64(i) >> (Mix64(~i) % 64);
}
/// Both ends of every table interval, scaled into the domain [2^lo_bit, 2^63] at every
/// even shift, with neighbours: where the seed, and so every estimate, is worst.
template <class F>
void ForTableEnds(int lo_bit, F f) {
  for (uint64_t i = 128; i <= 512; ++i) {
    for (int d = -3; d <= 3; ++d) {
      const uint64_t m = (i == 512 ? 0 : i << 55) + static_cast<uint64_t>(int64_t{d});
      for (int sh = 0; sh <= 62 - lo_bit; sh += 2) f(m >> sh);
    }
  }
}
Fixed R(int32_t raw) {
  return Fixed::FromRaw(raw);
}

::testing::AssertionResult SameIsqrt(uint64_t v) {
  const uint32_t got = shizuku::Isqrt64(v), want = RefIsqrt64(v);
  if (got == want) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "Isqrt64(" << v << ") = " << got << ", not " << want;
}
::testing::AssertionResult SameRoots(int32_t raw) {
  const Fixed s = shizuku::Sqrt(R(raw)), rs = shizuku::Rsqrt(R(raw));
  if (s == RefSqrt(R(raw)) && rs == RefRsqrt(R(raw))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "raw " << raw << ": Sqrt " << s.raw() << " (want " << RefSqrt(R(raw)).raw()
         << "), Rsqrt " << rs.raw() << " (want " << RefRsqrt(R(raw)).raw() << ")";
}
::testing::AssertionResult SameVec(Vec3<Fixed> a) {
  const Vec3<Fixed> n = shizuku::Normalize(a), rn = RefNormalize(a);
  const Fixed l = shizuku::Length(a), rl = RefLength(a);
  if (n == rn && l == rl) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << a.x.raw() << ", " << a.y.raw() << ", " << a.z.raw() << "): Normalize ("
         << n.x.raw() << ", " << n.y.raw() << ", " << n.z.raw() << ") want (" << rn.x.raw() << ", "
         << rn.y.raw() << ", " << rn.z.raw() << "); Length " << l.raw() << " want " << rl.raw();
}

// ---- The pieces' bounds ----------------------------------------------------------------------

TEST(Roots, SeedTableWithinItsBound) {
  // Every entry 2 / (sqrt(a) + sqrt(b)) for its interval [a, b), and so within 2^-9 (and
  // the Q1.15 rounding) of 1/sqrt(x) at both ends.
  for (int i = 128; i < 512; ++i) {
    const double a = i / 512.0, b = (i + 1) / 512.0, r = rd::kRsqrtSeeds.q15[i - 128] / 32768.0;
    EXPECT_NEAR(r, 2 / (std::sqrt(a) + std::sqrt(b)), 0.5 / 32768 + 1e-12) << i;
    EXPECT_LT(std::fabs(r * std::sqrt(a) - 1), std::ldexp(1.0, -9) * 1.01) << i;
    EXPECT_LT(std::fabs(r * std::sqrt(b) - 1), std::ldexp(1.0, -9) * 1.01) << i;
  }
}

TEST(Roots, EstimateWithinItsBounds) {
  // root in (sqrt(m) - 1.15, sqrt(m) + 0.15), rsqrt within 2^-17.4 (relative) of 2^62 /
  // sqrt(m): at the ends of every table interval and their neighbourhoods (a 2^40-wide
  // window at each, spaced), and at random m. Measured here: -1.10 and +0.00, 2^-17.42.
  double lo = 0, hi = 0, rel = 0;
  auto check = [&](uint64_t m) {
    if (m < (uint64_t{1} << 62)) return;
    const rd::RootEstimate e = rd::EstimateRoot(m);
    const double t = std::sqrt(static_cast<double>(m));  // within 2^-21 of sqrt(m)
    const double err = static_cast<double>(e.root) - t;
    lo = std::min(lo, err);
    hi = std::max(hi, err);
    rel = std::max(rel, std::fabs(e.rsqrt * t / 4611686018427387904.0 - 1));
  };
  for (uint64_t i = 128; i <= 512; ++i) {
    const uint64_t end = i == 512 ? 0 : i << 55;
    for (uint64_t d = 0; d < 2048; ++d) {
      const uint64_t step = (d * d * 262147) & ((uint64_t{1} << 40) - 1);
      check(end + d);
      check(end - 1 - d);
      check(end + step);
      check(end - 1 - step);
    }
  }
  for (uint64_t i = 0; i < 200000; ++i) check(Mix64(i) | uint64_t{1} << 62);
  EXPECT_GT(lo, -1.15);
  EXPECT_LT(hi, 0.15);
  EXPECT_LT(rel, std::ldexp(1.0, -17) * 0.76);  // 2^-17.4 = 0.758 2^-17
}

TEST(Roots, ReciprocalFromBelowWithinFour) {
  for (uint64_t i = 0; i < 200000; ++i) {
    const uint64_t m = Mix64(i) | uint64_t{1} << 62;
    const uint32_t n = shizuku::Isqrt64(m >> 2);  // in [2^30, 2^31]
    const rd::RootEstimate e = rd::EstimateRoot(m);
    const uint64_t r = rd::Reciprocal63(n, uint64_t{e.rsqrt} << 2);
    const uint64_t exact = (uint64_t{1} << 63) / n;  // floor: r <= 2^63 / n iff r <= exact
    ASSERT_LE(r, exact) << m;
    ASSERT_LT(exact - r, 4u) << m;
  }
}

// ---- The results, bit for bit ------------------------------------------------------------

TEST(Roots, Isqrt64SameAsDigitByDigit) {
  for (uint64_t v = 0; v < (uint64_t{1} << 18); ++v) ASSERT_TRUE(SameIsqrt(v));
  ForTableEnds(0, [](uint64_t v) { ASSERT_TRUE(SameIsqrt(v)); });
  for (uint64_t i = 0; i < 300000; ++i) {
    ASSERT_TRUE(SameIsqrt(LogUniform64(i)));
    // Where the rounded root turns: k^2 +- k (and the perfect squares), for k of every size
    // and near 2^32, where the result saturates.
    const uint64_t u = Mix64(i + (uint64_t{1} << 40));
    uint64_t k = u >> (u % 32 + 32);
    if (i % 8 == 0) k = 0xffffffffu - (u & 0xff);
    if (k == 0) continue;
    for (int d = -1; d <= 1; ++d) {
      const uint64_t dd = static_cast<uint64_t>(int64_t{d});
      ASSERT_TRUE(SameIsqrt(k * k + dd));
      ASSERT_TRUE(SameIsqrt(k * k + k + dd));
      ASSERT_TRUE(SameIsqrt(k * k - k + dd));
    }
  }
  for (uint64_t d = 0; d < 4096; ++d) ASSERT_TRUE(SameIsqrt(UINT64_MAX - d * d * d));
}

TEST(Roots, SqrtAndRsqrtSameAsDigitByDigit) {
  for (int32_t raw = -70000; raw < (1 << 18); ++raw) ASSERT_TRUE(SameRoots(raw));
  for (int32_t raw = INT32_MAX; raw > INT32_MAX - 70000; --raw) ASSERT_TRUE(SameRoots(raw));
  ASSERT_TRUE(SameRoots(INT32_MIN));
  // The table ends as Sqrt sees them (raw 2^16 << 2j) and as Rsqrt does (raw 4^k in
  // [2^61, 2^63)), with neighbours; and random raw values of every size.
  ForTableEnds(16, [](uint64_t v) {
    for (uint64_t w : {v >> 16, v >> 17, v >> 31, v >> 32, v >> 33}) {
      if (w != 0 && w <= INT32_MAX) {
        ASSERT_TRUE(SameRoots(static_cast<int32_t>(w)));
      }
    }
  });
  for (uint64_t i = 0; i < 400000; ++i) {
    ASSERT_TRUE(SameRoots(static_cast<int32_t>(Mix64(i) >> (33 + Mix64(~i) % 31))));
  }
}

TEST(Roots, LengthAndNormalizeSameAsDigitByDigit) {
  // Every small vector (components -6..6 raw), where rounding is coarsest.
  for (int x = -6; x <= 6; ++x) {
    for (int y = -6; y <= 6; ++y) {
      for (int z = -6; z <= 6; ++z) ASSERT_TRUE(SameVec({R(x), R(y), R(z)}));
    }
  }
  // The extremes: every component at the ends of the range, and axes of every length.
  const int32_t ends[] = {INT32_MIN, INT32_MIN + 1, -1, 0, 1, INT32_MAX - 1, INT32_MAX};
  for (int32_t x : ends) {
    for (int32_t y : ends) {
      for (int32_t z : ends) ASSERT_TRUE(SameVec({R(x), R(y), R(z)}));
    }
  }
  for (int b = 0; b < 31; ++b) {
    for (int32_t d = -2; d <= 2; ++d) {
      const int32_t v = static_cast<int32_t>((int64_t{1} << b) + d);
      ASSERT_TRUE(SameVec({R(v), R(0), R(0)}));
      ASSERT_TRUE(SameVec({R(0), R(-v), R(v)}));
      ASSERT_TRUE(SameVec({R(v), R(v), R(-v)}));
    }
  }
  // Random vectors: components sharing a magnitude (2^0..2^31 raw), one of them up to 2^15
  // times shorter, so that lengths span the range and tiny vectors occur.
  for (uint64_t i = 0; i < 400000; ++i) {
    const uint64_t u = Mix64(i * 4), shift = (u >> 40) % 32;
    auto c = [shift](uint64_t r) {
      const int64_t v = static_cast<int32_t>(static_cast<uint32_t>(r));
      return R(static_cast<int32_t>(v / (int64_t{1} << ((shift + (r >> 60)) % 32))));
    };
    ASSERT_TRUE(SameVec({c(Mix64(i * 4 + 1)), c(Mix64(i * 4 + 2)), c(Mix64(i * 4 + 3))}));
  }
}

// ---- Every input (by hand) -----------------------------------------------------------------

TEST(RootsExhaustive, DISABLED_EverySqrtAndRsqrt) {
  uint64_t bad = 0;
  for (int64_t raw = 1; raw <= INT32_MAX; ++raw) {
    const Fixed x = R(static_cast<int32_t>(raw));
    bad += shizuku::Sqrt(x) != RefSqrt(x) || shizuku::Rsqrt(x) != RefRsqrt(x);
  }
  EXPECT_EQ(bad, 0u);
}

// CbrtFloor (real.h) stands in for Cbrt in a monotone test (Envelope_TubeRadius): it must
// never be above Cbrt's own result, and it is useful only if close (above 0.43 of it).
TEST(CbrtFloor, IsBelowCbrtAndWithinAFactorOfItInEveryType) {
  int below = 0, far = 0;
  auto check = [&](double floor_v, double cbrt_v) {
    if (!(floor_v <= cbrt_v)) ++below;
    if (!(floor_v > 0.43 * cbrt_v)) ++far;
  };
  for (int32_t raw = 1; raw < 65536; ++raw) {  // every Fixed below 1, then a spread above
    const Fixed x = Fixed::FromRaw(raw);
    check(shizuku::CbrtFloor(x).ToDouble(), shizuku::Cbrt(x).ToDouble());
  }
  uint64_t rng = 99;
  for (int i = 0; i < 100000; ++i) {
    rng = rng * 6364136223846793005u + 1442695040888963407u;
    const Fixed x = Fixed::FromRaw(static_cast<int32_t>((rng >> 33) | 1u));
    check(shizuku::CbrtFloor(x).ToDouble(), shizuku::Cbrt(x).ToDouble());
    const double e = static_cast<double>(static_cast<int>((rng >> 20) % 120u)) - 60.0;
    const double m = 1.0 + static_cast<double>((rng >> 40) & 0xffffu) / 65536.0;
    const float xf = static_cast<float>(std::ldexp(m, static_cast<int>(e)));
    check(shizuku::CbrtFloor(xf), shizuku::Cbrt(xf));
    const double xd = std::ldexp(m, static_cast<int>(e) / 2);  // Cbrt's own range
    check(shizuku::CbrtFloor(xd), shizuku::Cbrt(xd));
  }
  for (double p : {1e-9, 0.125, 1.0, 8.0, 64.0, 1e9}) {  // exact cubes of powers of two and others
    check(shizuku::CbrtFloor(p), shizuku::Cbrt(p));
    check(shizuku::CbrtFloor(static_cast<float>(p)), shizuku::Cbrt(static_cast<float>(p)));
  }
  EXPECT_EQ(below, 0);
  EXPECT_EQ(far, 0);
  EXPECT_EQ(shizuku::CbrtFloor(Fixed()).raw(), 0);
  EXPECT_EQ(shizuku::CbrtFloor(-1.0f), 0.0f);
  EXPECT_EQ(shizuku::CbrtFloor(0.0), 0.0);
}

}  // namespace
}  // namespace test_roots
