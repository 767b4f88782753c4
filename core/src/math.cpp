// Square roots, trigonometry and the Fixed vector operations. Integer-only for Fixed;
// float and double use the core's own polynomials, so the core needs no libm at all.
#include "shizuku/angle.h"
#include "shizuku/fixed.h"
#include "shizuku/vec.h"

namespace shizuku {
namespace {
#include "trig_tables.inc"

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kTurnPerRadian = 4294967296.0 / kTwoPi;  // binary-angle units per radian

// ---- Fixed ------------------------------------------------------------------------------

// sin of a binary angle in Q2.30: quarter-wave table, linear interpolation.
int32_t SinQ30(uint32_t turn) {
  const uint32_t quadrant = turn >> 30;
  uint32_t p = turn & 0x3fffffffu;         // position within the quarter, 30 bits
  if (quadrant & 1u) p = 0x40000000u - p;  // falling quarter: mirror, p in (0, 2^30]
  constexpr int kFracBits = 30 - kSinSegmentsLog2;
  const uint32_t idx = p >> kFracBits;
  const uint32_t frac = p & ((1u << kFracBits) - 1u);
  int64_t v = kSinQ30[idx];
  if (frac != 0) {
    v += (int64_t{kSinQ30[idx + 1] - kSinQ30[idx]} * frac + (int64_t{1} << (kFracBits - 1))) >>
         kFracBits;
  }
  return static_cast<int32_t>(quadrant & 2u ? -v : v);
}

// Q2.30 to Q16.16, rounding the magnitude so that sin(-a) == -sin(a) exactly.
Fixed Q30ToFixed(int32_t v) {
  const int32_t m = v < 0 ? -v : v;
  const int32_t r = (m + (1 << 13)) >> 14;
  return Fixed::FromRaw(v < 0 ? -r : r);
}

// atan(t) for t in [0, 1] given in Q2.30, as binary-angle units.
uint32_t AtanTurnQ30(uint32_t t) {
  constexpr int kFracBits = 30 - kAtanSegmentsLog2;
  const uint32_t idx = t >> kFracBits;
  const uint32_t frac = t & ((1u << kFracBits) - 1u);
  int64_t v = kAtanTurn[idx];
  if (frac != 0) {
    const int64_t step = int64_t{kAtanTurn[idx + 1]} - int64_t{kAtanTurn[idx]};
    v += (step * frac + (int64_t{1} << (kFracBits - 1))) >> kFracBits;
  }
  return static_cast<uint32_t>(v);
}

// Places an angle in [0, 1/8 turn] into its octant.
Angle FromOctant(uint32_t u, bool swapped, bool x_negative, bool y_negative) {
  if (swapped) u = (1u << 30) - u;
  if (x_negative) u = (1u << 31) - u;
  if (y_negative) u = 0u - u;
  return Angle{u};
}

// atan2 of two integers of any common scale (raw values).
Angle Atan2Raw(int64_t y, int64_t x) {
  const uint64_t ax = static_cast<uint64_t>(x < 0 ? -x : x);
  const uint64_t ay = static_cast<uint64_t>(y < 0 ? -y : y);
  if (ax == 0 && ay == 0) return Angle{0};
  const bool swapped = ay > ax;
  const uint64_t num = swapped ? ax : ay, den = swapped ? ay : ax;
  const uint64_t t = ((num << 30) + den / 2) / den;  // num <= 2^31: fits
  return FromOctant(AtanTurnQ30(static_cast<uint32_t>(t)), swapped, x < 0, y < 0);
}

// ---- double (and float through double) ----------------------------------------------------

// Taylor polynomials on |x| <= pi/4; the truncation error is below 1e-17.
double SinPoly(double x) {
  const double x2 = x * x;
  double p = 1.0 / 1307674368000.0;  // 1/15!
  p = p * -x2 + 1.0 / 6227020800.0;
  p = p * -x2 + 1.0 / 39916800.0;
  p = p * -x2 + 1.0 / 362880.0;
  p = p * -x2 + 1.0 / 5040.0;
  p = p * -x2 + 1.0 / 120.0;
  p = p * -x2 + 1.0 / 6.0;
  return x - x * x2 * p;
}
double CosPoly(double x) {
  const double x2 = x * x;
  double p = 1.0 / 20922789888000.0;  // 1/16!
  p = p * -x2 + 1.0 / 87178291200.0;
  p = p * -x2 + 1.0 / 479001600.0;
  p = p * -x2 + 1.0 / 3628800.0;
  p = p * -x2 + 1.0 / 40320.0;
  p = p * -x2 + 1.0 / 720.0;
  p = p * -x2 + 1.0 / 24.0;
  p = p * -x2 + 0.5;
  return 1.0 - x2 * p;
}
// sin of a binary angle: exact integer reduction to the nearest quarter turn, then a
// polynomial on [-pi/4, pi/4].
double SinTurn(uint32_t turn) {
  const uint32_t q = ((turn + (1u << 29)) >> 30) & 3u;
  const int32_t r = static_cast<int32_t>(turn - (q << 30));
  const double x = r * (kTwoPi / 4294967296.0);
  switch (q) {
    case 0:
      return SinPoly(x);
    case 1:
      return CosPoly(x);
    case 2:
      return -SinPoly(x);
    default:
      return -CosPoly(x);
  }
}
// atan(u) for |u| <= tan(pi/8): one argument halving, then an odd Taylor series.
double AtanSmall(double u) {
  const double v = u / (1.0 + __builtin_sqrt(1.0 + u * u));  // |v| <= 0.2
  const double v2 = v * v;
  double p = 1.0 / 23.0;
  for (int k = 21; k >= 3; k -= 2) p = p * -v2 + 1.0 / k;
  return 2.0 * (v - v * v2 * p);
}
// atan(t) for t in [0, 1], radians.
double AtanUnit(double t) {
  if (t > 0.41421356237309504880) return kTwoPi / 8.0 + AtanSmall((t - 1.0) / (t + 1.0));
  return AtanSmall(t);
}
Angle Atan2Double(double y, double x) {
  if (!(x == x) || !(y == y)) return Angle{0};
  const double ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  if (ax == 0 && ay == 0) return Angle{0};
  const bool swapped = ay > ax;
  double t = swapped ? ax / ay : ay / ax;
  if (!(t == t)) t = 1.0;  // both infinite
  const double a = AtanUnit(t) * kTurnPerRadian + 0.5;
  return FromOctant(static_cast<uint32_t>(static_cast<int64_t>(a)), swapped, x < 0, y < 0);
}

}  // namespace

uint32_t Isqrt64(uint64_t v) {
  if (v == 0) return 0;
  // Digit-by-digit square root, branch-free: each step decides one bit of the root with a
  // mask instead of a jump (a mispredicted jump per bit cost more than the arithmetic).
  // Starts at the highest even bit position at or below v's top bit.
  const int top = 63 - __builtin_clzll(v);
  uint64_t bit = uint64_t{1} << (top & ~1);
  uint64_t rem = v, root = 0;
  while (bit != 0) {
    const uint64_t trial = root + bit;
    const uint64_t take = uint64_t{0} - static_cast<uint64_t>(rem >= trial);  // all ones or 0
    rem -= trial & take;
    root = (root >> 1) + (bit & take);
    bit >>= 2;
  }
  // root = floor(sqrt(v)), rem = v - root^2; round up when v > (root + 1/2)^2.
  if (rem > root && root < 0xffffffffu) ++root;
  return static_cast<uint32_t>(root);
}

Fixed Sqrt(Fixed x) {
  if (x.raw() <= 0) return Fixed();
  return Fixed::FromRaw(static_cast<int32_t>(Isqrt64(static_cast<uint64_t>(x.raw()) << 16)));
}

Fixed Rsqrt(Fixed x) {
  if (x.raw() <= 0) return Fixed::Max();
  // Normalise so the integer root keeps 31 significant bits: v = raw * 4^k in [2^61, 2^63).
  uint64_t v = static_cast<uint64_t>(x.raw());
  const int lz = __builtin_clzll(v);  // v >= 2^(63 - lz): the smallest k with v 4^k >= 2^61
  const int k = lz > 1 ? (lz - 1) / 2 : 0;
  v <<= 2 * k;
  const uint64_t t = Isqrt64(v);  // sqrt(x) * 2^(8 + k)
  // 1/sqrt(x) in Q16.16 = 2^(24 + k) / t.
  const uint64_t q = ((uint64_t{1} << (24 + k)) + t / 2) / t;
  return q > INT32_MAX ? Fixed::Max() : Fixed::FromRaw(static_cast<int32_t>(q));
}

Angle Angle_FromRadians(double radians) {
  const double t = radians * kTurnPerRadian;
  if (!(t == t) || t > 9e18 || t < -9e18) return Angle{0};
  const int64_t i = static_cast<int64_t>(t < 0 ? t - 0.5 : t + 0.5);
  return Angle{static_cast<uint32_t>(static_cast<uint64_t>(i))};
}

Fixed Sin(Angle a, Fixed*) {
  return Q30ToFixed(SinQ30(a.turn));
}
Fixed Cos(Angle a, Fixed*) {
  return Q30ToFixed(SinQ30(a.turn + (1u << 30)));
}
double Sin(Angle a, double*) {
  return SinTurn(a.turn);
}
double Cos(Angle a, double*) {
  return SinTurn(a.turn + (1u << 30));
}
float Sin(Angle a, float*) {
  return static_cast<float>(SinTurn(a.turn));
}
float Cos(Angle a, float*) {
  return static_cast<float>(SinTurn(a.turn + (1u << 30)));
}

Angle Atan2(Fixed y, Fixed x) {
  return Atan2Raw(y.raw(), x.raw());
}
Angle Atan2(double y, double x) {
  return Atan2Double(y, x);
}
Angle Atan2(float y, float x) {
  return Atan2Double(y, x);
}

Angle Acos(Fixed x) {
  const int64_t r = x.raw() > 65536 ? 65536 : x.raw() < -65536 ? -65536 : x.raw();
  // sin = sqrt((1 - x)(1 + x)) in Q16.16 from the exact Q32.32 product.
  const uint32_t s = Isqrt64(static_cast<uint64_t>((65536 - r) * (65536 + r)));
  return Atan2Raw(s, r);
}
Angle Acos(double x) {
  const double c = x > 1.0 ? 1.0 : x < -1.0 ? -1.0 : x;
  return Atan2Double(Sqrt((1.0 - c) * (1.0 + c)), c);
}
Angle Acos(float x) {
  return Acos(static_cast<double>(x));
}

// ---- Fixed vectors -------------------------------------------------------------------------

namespace {
int64_t SatAdd64(int64_t a, int64_t b) {
  int64_t s;
  if (__builtin_add_overflow(a, b, &s)) return a > 0 ? INT64_MAX : INT64_MIN;
  return s;
}
// A Q32.32 value to Q16.16, rounded (ties towards +infinity), saturated.
Fixed Q32ToFixed(int64_t v) {
  if (v > INT64_MAX - 0x8000) return Fixed::Max();
  return Fixed::Saturate((v + 0x8000) >> 16);
}
}  // namespace

Fixed Dot(Vec3<Fixed> a, Vec3<Fixed> b) {
  int64_t s = int64_t{a.x.raw()} * b.x.raw();
  s = SatAdd64(s, int64_t{a.y.raw()} * b.y.raw());
  s = SatAdd64(s, int64_t{a.z.raw()} * b.z.raw());
  return Q32ToFixed(s);
}

Vec3<Fixed> Cross(Vec3<Fixed> a, Vec3<Fixed> b) {
  return {Q32ToFixed(int64_t{a.y.raw()} * b.z.raw() - int64_t{a.z.raw()} * b.y.raw()),
          Q32ToFixed(int64_t{a.z.raw()} * b.x.raw() - int64_t{a.x.raw()} * b.z.raw()),
          Q32ToFixed(int64_t{a.x.raw()} * b.y.raw() - int64_t{a.y.raw()} * b.x.raw())};
}

namespace {
uint64_t SquaredRaw(Fixed v) {
  const int64_t r = v.raw();
  return static_cast<uint64_t>(r * r);
}
uint32_t LengthRaw(Vec3<Fixed> a) {
  return Isqrt64(SquaredRaw(a.x) + SquaredRaw(a.y) + SquaredRaw(a.z));  // < 3 * 2^62
}
}  // namespace

Fixed Length(Vec3<Fixed> a) {
  const uint32_t l = LengthRaw(a);
  return l > INT32_MAX ? Fixed::Max() : Fixed::FromRaw(static_cast<int32_t>(l));
}

Vec3<Fixed> Normalize(Vec3<Fixed> a) {
  uint64_t s = SquaredRaw(a.x) + SquaredRaw(a.y) + SquaredRaw(a.z);
  if (s == 0) return Vec3_Zero<Fixed>();
  // Divide by |a| * 2^k rounded to at least 31 significant bits, not by the rounded |a|:
  // for a short vector (|a| of a few hundred raw units) that rounding alone was an error of
  // tens of LSB in the result. Scaling s by 4^k into [2^60, 2^62) when it is smaller keeps
  // |v| * 2^k below 2^31, so |v| * 2^(16 + k) fits easily.
  const int lz = __builtin_clzll(s);  // s >= 2^(63 - lz): the smallest k with s 4^k >= 2^60
  const int k = lz > 2 ? (lz - 2) / 2 : 0;
  s <<= 2 * k;
  const int64_t l = Isqrt64(s);
  const int64_t scale = int64_t{65536} << k;  // k <= 30
  auto c = [l, scale](Fixed v) {
    return Fixed::Saturate(Fixed::DivRound(int64_t{v.raw()} * scale, l));
  };
  return {c(a.x), c(a.y), c(a.z)};
}

// Cube root (real.h).
template <class R>
R Cbrt(R x) {
  if (!(x > R())) return R();
  // Scale into [1/8, 1) by powers of 8, then Newton from 0.8: four steps reach the
  // type's precision on that interval.
  const R eight = FromInt<R>(8), one = FromInt<R>(1), eighth = Lit<R>(0.125);
  R scale = one;
  int guard = 0;
  while (!(x < one) && guard++ < 32) x = x / eight, scale = scale * FromInt<R>(2);
  while (x < eighth && guard++ < 64) x = x * eight, scale = scale / FromInt<R>(2);
  R y = Lit<R>(0.8);
  for (int i = 0; i < 5; ++i) y = (y * FromInt<R>(2) + x / (y * y)) / FromInt<R>(3);
  return y * scale;
}
template Fixed Cbrt<Fixed>(Fixed);
template float Cbrt<float>(float);
template double Cbrt<double>(double);

}  // namespace shizuku
