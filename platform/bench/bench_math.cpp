// `shizuku-bench math`: sweeps the core's scalar math over its domain, compares every result
// with a higher-precision reference evaluated at the exact input the function received (a
// Fixed's raw value, a binary angle, a float: input quantisation is not counted as error),
// and times each function for Fixed, float and double in turn. docs/accuracy.md shows the
// tables this prints.
//
// References: double/libm for Fixed and float results; long double (64-bit mantissa on
// x86-64, 113 bits on arm64, plain double on armhf) where the result itself is a double.
#include "platform/bench/bench_math.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "platform/bench/bench_output.h"
#include "platform/common/cli.h"
#include "platform/common/stats.h"
#include "shizuku/angle.h"
#include "shizuku/fixed.h"
#include "shizuku/real.h"
#include "shizuku/vec.h"

namespace shizuku {
namespace bench {
namespace {

using Ld = long double;
constexpr Ld kTwoPiL = 6.283185307179586476925286766559005768L;
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kTurn = 4294967296.0;                          // binary-angle units per turn
constexpr double kRad16PerTurnUnit = kTwoPi / kTurn * 65536.0;  // 2^-32 turn in 2^-16 rad

struct Options {
  uint32_t stride = 97;         ///< step through 32-bit domains (raw values, angles, floats)
  uint64_t samples = 1u << 22;  ///< inputs drawn from domains of more than 32 bits
  bool full = false;
  const char* csv = nullptr;
  const char* md = nullptr;
};

// ---- Inputs -------------------------------------------------------------------------------

uint64_t Mix64(uint64_t x) {  // splitmix64
  x += UINT64_C(0x9e3779b97f4a7c15);
  x = (x ^ (x >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
  x = (x ^ (x >> 27)) * UINT64_C(0x94d049bb133111eb);
  return x ^ (x >> 31);
}
/// A raw Fixed value of log-uniform magnitude: a random 32-bit value divided by 2^0..2^31.
int32_t RandomRaw(uint64_t u) {
  const int64_t v = static_cast<int32_t>(static_cast<uint32_t>(u));
  return static_cast<int32_t>(v / (int64_t{1} << ((u >> 32) & 31)));
}
/// A vector whose components share a magnitude (2^0..2^31 raw) with one of them up to 2^8
/// times shorter, so that lengths span the whole range and tiny vectors occur.
Vec3<Fixed> RandomVec(uint64_t i) {
  const uint64_t u = Mix64(i * 4), shift = (u >> 40) % 32;
  auto c = [shift](uint64_t r) {
    const int64_t v = static_cast<int32_t>(static_cast<uint32_t>(r));
    return Fixed::FromRaw(static_cast<int32_t>(v / (int64_t{1} << ((shift + (r >> 60)) % 32))));
  };
  return {c(Mix64(i * 4 + 1)), c(Mix64(i * 4 + 2)), c(Mix64(i * 4 + 3))};
}
float FloatFromBits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
double DoubleFromBits(uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}
double Raw16(int32_t raw) {
  return raw / 65536.0;
}
/// The value of a Fixed as R (exact for Fixed and double, rounded for float).
template <class R>
R FromFixed(Fixed f) {
  return static_cast<R>(f.ToDouble());
}
template <>
Fixed FromFixed<Fixed>(Fixed f) {
  return f;
}

// ---- Units --------------------------------------------------------------------------------

/// The ulp of the binade of |t| in a format with `mant` fraction bits and smallest ulp 2^min.
double Ulp(Ld t, int mant, int min_exp) {
  t = std::fabs(t);
  int e = 0;
  std::frexp(static_cast<double>(t), &e);  // t = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, std::max(e - 1 - mant, min_exp));
}
double UlpFloat(Ld t) {
  return Ulp(t, 23, -149);
}
double UlpDouble(Ld t) {
  return Ulp(t, 52, -1074);
}
template <class R>
double UlpOf(Ld t);
template <>
double UlpOf<float>(Ld t) {
  return UlpFloat(t);
}
template <>
double UlpOf<double>(Ld t) {
  return UlpDouble(t);
}
template <>
double UlpOf<Fixed>(Ld) {
  return 1.0 / 65536;
}
/// The unit of vector and matrix entries: 2^-16 (Fixed), 2^-23 (float), 2^-52 (double).
template <class R>
constexpr double EntryUnit();
template <>
constexpr double EntryUnit<Fixed>() {
  return 1.0 / 65536.0;
}
template <>
constexpr double EntryUnit<float>() {
  return 1.0 / 8388608.0;
}
template <>
constexpr double EntryUnit<double>() {
  return 1.0 / 4503599627370496.0;
}
template <class R>
const char* EntryUnitName() {
  return std::is_same<R, Fixed>::value   ? "2^-16"
         : std::is_same<R, float>::value ? "2^-23"
                                         : "2^-52";
}

// sin and cos of a binary angle in long double: exact integer reduction to the nearest
// quarter turn, then sinl/cosl on |x| <= pi/4.
void SinCosRef(uint32_t turn, Ld* s, Ld* c) {
  const uint32_t q = ((turn + (1u << 29)) >> 30) & 3u;
  const int32_t r = static_cast<int32_t>(turn - (q << 30));
  const Ld x = static_cast<Ld>(r) * (kTwoPiL / 4294967296.0L);
  const Ld sx = std::sin(x), cx = std::cos(x);
  const Ld ss[4] = {sx, cx, -sx, -cx}, cc[4] = {cx, -sx, -cx, sx};
  *s = ss[q];
  *c = cc[q];
}
/// An angle error in 2^-32 turn: the binary angle minus the reference (radians), wrapped.
double TurnError(Angle a, Ld ref_radians) {
  Ld d = static_cast<Ld>(a.turn) - ref_radians * (4294967296.0L / kTwoPiL);
  d = std::fmod(d, 4294967296.0L);
  if (d > 2147483648.0L) d -= 4294967296.0L;
  if (d < -2147483648.0L) d += 4294967296.0L;
  return static_cast<double>(d);
}

// ---- Error statistics ---------------------------------------------------------------------

class ErrorStats {
 public:
  ErrorStats() : hist_(kBins, 0) {}

  /// err: in the row's unit; abs_err: in value units (radians for angles); rel_err < 0 when
  /// relative error is meaningless for this result. describe() names the input; it is
  /// called only for a new worst case.
  template <class Describe>
  void Add(double err, double abs_err, double rel_err, Describe&& describe) {
    err = std::fabs(err);
    if (!(err == err)) err = HUGE_VAL;  // a NaN result is the worst error there is
    ++n_;
    sum_sq_ += err * err;
    ++hist_[Bin(err)];
    max_abs_ = std::max(max_abs_, std::fabs(abs_err));
    max_rel_ = std::max(max_rel_, rel_err);
    if (n_ == 1 || err > max_) {
      max_ = err;
      worst_ = describe();
    }
  }
  uint64_t n() const { return n_; }
  double max() const { return max_; }
  double rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }
  double max_abs() const { return max_abs_; }
  double max_rel() const { return max_rel_; }
  const std::string& worst() const { return worst_; }
  /// The median, to 1/64 of an octave (0 when at least half the errors are below 2^-24).
  double median() const {
    uint64_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += hist_[b];
      if (2 * seen >= n_) return BinMiddle(b);
    }
    return max_;
  }

 private:
  static constexpr int kSubBins = 64, kMinExp = -24, kMaxExp = 40;
  static constexpr int kBins = (kMaxExp - kMinExp) * kSubBins + 1;
  static int Bin(double e) {
    if (!(e >= std::ldexp(1.0, kMinExp))) return 0;
    if (e >= std::ldexp(1.0, kMaxExp)) return kBins - 1;
    int ex = 0;
    const double m = std::frexp(e, &ex);  // e = m 2^ex, m in [0.5, 1)
    return (ex - 1 - kMinExp) * kSubBins + static_cast<int>((2 * m - 1) * kSubBins) + 1;
  }
  static double BinMiddle(int b) {
    if (b == 0) return 0.0;
    --b;
    return std::ldexp(1.0 + (b % kSubBins + 0.5) / kSubBins, b / kSubBins + kMinExp);
  }

  uint64_t n_ = 0;
  double max_ = 0, sum_sq_ = 0, max_abs_ = 0, max_rel_ = -1;
  std::string worst_;
  std::vector<uint64_t> hist_;
};

/// One line of the accuracy table.
struct Row {
  std::string function, type, unit;
  bool angle = false;  ///< the unit is 2^-32 turn: also shown in 2^-16 rad
  ErrorStats stats;
  bool show_abs = true;  ///< false where results are unbounded (float/double Sqrt...)
};

class Table {
 public:
  Row& Add(const char* function, const char* type, const char* unit, bool angle = false) {
    rows_.push_back(Row{function, type, unit, angle, ErrorStats(), true});
    return rows_.back();
  }
  std::deque<Row>& rows() { return rows_; }

 private:
  std::deque<Row> rows_;  // a deque: Add() keeps the references it returned valid
};

std::string Fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
std::string RawStr(int32_t r) {
  return Fmt("raw %.0f", r);
}
std::string VecStr(Vec3<Fixed> v) {
  return Fmt("raw (%.0f, %.0f, %.0f)", v.x.raw(), v.y.raw(), v.z.raw());
}

/// Relative error, or -1 where |ref| < floor (relative error meaningless near zero).
double Rel(Ld err, Ld ref, Ld floor) {
  return std::fabs(ref) >= floor && ref != 0 ? static_cast<double>(std::fabs(err / ref)) : -1;
}
constexpr Ld kFixedRelFloor = 1.0L / 256;  // Fixed: relative error where |result| >= 256 LSB

// ---- Sweeps -------------------------------------------------------------------------------

template <class F>
void ForStride(int64_t first, int64_t last, uint32_t stride, F f) {
  for (int64_t v = first; v <= last; v += stride) f(v);
}

void SweepSqrt(const Options& o, Table& t) {
  Row& fs = t.Add("Sqrt", "fixed", "2^-16");
  Row& fr = t.Add("Rsqrt", "fixed", "2^-16");
  ForStride(0, INT32_MAX, o.stride, [&](int64_t v) {
    const int32_t raw = static_cast<int32_t>(v);
    const double x = Raw16(raw), ref = std::sqrt(x);
    const double e = Sqrt(Fixed::FromRaw(raw)).ToDouble() - ref;
    fs.stats.Add(e * 65536, e, Rel(e, ref, kFixedRelFloor), [&] { return RawStr(raw); });
    if (raw == 0) return;
    const double rref = 1.0 / ref, re = Rsqrt(Fixed::FromRaw(raw)).ToDouble() - rref;
    fr.stats.Add(re * 65536, re, Rel(re, rref, kFixedRelFloor), [&] { return RawStr(raw); });
  });
  // float: every positive finite float (with the stride).
  Row& ss = t.Add("Sqrt", "float", "ulp");
  Row& sr = t.Add("Rsqrt", "float", "ulp");
  ForStride(1, 0x7f7fffff, o.stride, [&](int64_t b) {
    const float x = FloatFromBits(static_cast<uint32_t>(b));
    const double ref = std::sqrt(static_cast<double>(x)), rref = 1.0 / ref;
    const double e = Sqrt(x) - ref, re = Rsqrt(x) - rref;
    auto d = [x] { return Fmt("%.9g", x); };
    ss.stats.Add(e / UlpFloat(ref), e, Rel(e, ref, FLT_MIN), d);
    sr.stats.Add(re / UlpFloat(rref), re, Rel(re, rref, FLT_MIN), d);
  });
  // double: random positive finite bit patterns.
  Row& ds = t.Add("Sqrt", "double", "ulp");
  Row& dr = t.Add("Rsqrt", "double", "ulp");
  ss.show_abs = sr.show_abs = ds.show_abs = dr.show_abs = false;
  for (uint64_t i = 0; i < o.samples; ++i) {
    const uint64_t b = Mix64(i) >> 1;
    if (b == 0 || (b >> 52) == 0x7ff) continue;
    const double x = DoubleFromBits(b);
    const Ld ref = std::sqrt(static_cast<Ld>(x)), rref = 1.0L / ref;
    const Ld e = Sqrt(x) - ref, re = Rsqrt(x) - rref;
    auto d = [x] { return Fmt("%.17g", x); };
    ds.stats.Add(static_cast<double>(e / UlpDouble(ref)), static_cast<double>(e),
                 Rel(e, ref, DBL_MIN), d);
    dr.stats.Add(static_cast<double>(re / UlpDouble(rref)), static_cast<double>(re),
                 Rel(re, rref, DBL_MIN), d);
  }
}

void SweepSinCos(const Options& o, Table& t) {
  Row* rows[2][3];
  const char* names[2] = {"Sin", "Cos"};
  for (int f = 0; f < 2; ++f) {
    rows[f][0] = &t.Add(names[f], "fixed", "2^-16");
    rows[f][1] = &t.Add(names[f], "float", "ulp");
    rows[f][2] = &t.Add(names[f], "double", "ulp");
  }
  ForStride(0, UINT32_MAX, o.stride, [&](int64_t v) {
    const Angle a{static_cast<uint32_t>(v)};
    Ld ref[2];
    SinCosRef(a.turn, &ref[0], &ref[1]);
    const Fixed fx[2] = {Sin<Fixed>(a), Cos<Fixed>(a)};
    const float fl[2] = {Sin<float>(a), Cos<float>(a)};
    const double db[2] = {Sin<double>(a), Cos<double>(a)};
    auto d = [a] { return Fmt("turn %.0f (%.9g deg)", a.turn, a.turn * (360.0 / kTurn)); };
    for (int f = 0; f < 2; ++f) {
      const Ld r = ref[f];
      const Ld ex = static_cast<Ld>(fx[f].ToDouble()) - r;
      rows[f][0]->stats.Add(static_cast<double>(ex * 65536), static_cast<double>(ex),
                            Rel(ex, r, kFixedRelFloor), d);
      const Ld ef = static_cast<Ld>(fl[f]) - r;
      rows[f][1]->stats.Add(static_cast<double>(ef / UlpFloat(r)), static_cast<double>(ef),
                            Rel(ef, r, FLT_MIN), d);
      const Ld ed = static_cast<Ld>(db[f]) - r;
      rows[f][2]->stats.Add(static_cast<double>(ed / UlpDouble(r)), static_cast<double>(ed),
                            Rel(ed, r, DBL_MIN), d);
    }
  });
}

void AddAngle(Row& row, Angle a, Ld ref_radians, const std::function<std::string()>& d) {
  const double e = TurnError(a, ref_radians);
  row.stats.Add(e, e * (kTwoPi / kTurn), -1, d);
}

void SweepAtan2(const Options& o, Table& t) {
  Row& rf = t.Add("Atan2", "fixed", "2^-32 turn", true);
  Row& rl = t.Add("Atan2", "float", "2^-32 turn", true);
  Row& rd = t.Add("Atan2", "double", "2^-32 turn", true);
  for (uint64_t i = 0; i < o.samples; ++i) {
    // Even i: independent log-uniform coordinates (extreme ratios); odd i: a uniform
    // direction at a log-uniform distance (2^0..2^31 raw).
    int32_t y = RandomRaw(Mix64(2 * i)), x = RandomRaw(Mix64(2 * i + 1));
    if (i & 1) {
      const uint64_t u = Mix64(2 * i);
      const double dir = static_cast<double>(u >> 32) * (kTwoPi / kTurn);
      const double r = std::exp2(static_cast<double>(u & 0xffffffffu) * (31.0 / kTurn));
      y = static_cast<int32_t>(std::lround(r * std::sin(dir)));
      x = static_cast<int32_t>(std::lround(r * std::cos(dir)));
    }
    if (x == 0 && y == 0) continue;
    const Ld ref = std::atan2(static_cast<Ld>(y), static_cast<Ld>(x));
    auto d = [x, y] { return Fmt("y raw %.0f, x raw %.0f", y, x); };
    AddAngle(rf, Atan2(Fixed::FromRaw(y), Fixed::FromRaw(x)), ref, d);
    AddAngle(rd, Atan2(Raw16(y), Raw16(x)), ref, d);
    const float fy = static_cast<float>(Raw16(y)), fx = static_cast<float>(Raw16(x));
    AddAngle(rl, Atan2(fy, fx), std::atan2(static_cast<Ld>(fy), static_cast<Ld>(fx)),
             [fx, fy] { return Fmt("y %.9g, x %.9g", fy, fx); });
  }
}

void SweepAcos(const Options& o, Table& t) {
  Row& rf = t.Add("Acos", "fixed", "2^-32 turn", true);
  for (int32_t r = -65536; r <= 65536; ++r) {  // the whole domain, always
    AddAngle(rf, Acos(Fixed::FromRaw(r)), std::acos(static_cast<Ld>(r) / 65536),
             [r] { return RawStr(r); });
  }
  Row& rl = t.Add("Acos", "float", "2^-32 turn", true);
  ForStride(0, 2 * int64_t{0x3f800000} + 1, o.stride, [&](int64_t v) {  // every float in [-1, 1]
    const uint32_t mag = static_cast<uint32_t>(v >> 1), sign = static_cast<uint32_t>(v & 1);
    const float x = FloatFromBits(mag | sign << 31);
    AddAngle(rl, Acos(x), std::acos(static_cast<Ld>(x)), [x] { return Fmt("%.9g", x); });
  });
  Row& rd = t.Add("Acos", "double", "2^-32 turn", true);
  for (uint64_t i = 0; i < o.samples; ++i) {
    // A third uniform in [-1, 1], a third near +-1, a third near 0 (log-uniform distances).
    const uint64_t u = Mix64(i);
    const double m = static_cast<double>(u >> 11) * 0x1p-53, s = (u & 1) ? -1.0 : 1.0;
    const int e = static_cast<int>((u >> 1) % 60);
    const double x = i % 3 == 0   ? s * m
                     : i % 3 == 1 ? s * (1 - std::ldexp(m, -e))
                                  : s * std::ldexp(m, -e);
    AddAngle(rd, Acos(x), std::acos(static_cast<Ld>(x)), [x] { return Fmt("%.17g", x); });
  }
}

void SweepMulDiv(const Options& o, Table& t) {
  Row& rm = t.Add("mul", "fixed", "2^-16");
  Row& rq = t.Add("div", "fixed", "2^-16");
  for (uint64_t i = 0; i < o.samples; ++i) {
    const int32_t a = RandomRaw(Mix64(2 * i)), b = RandomRaw(Mix64(2 * i + 1));
    const Fixed fa = Fixed::FromRaw(a), fb = Fixed::FromRaw(b);
    auto d = [a, b] { return Fmt("raw %.0f, raw %.0f", a, b); };
    if (!Fixed_MulOverflows(fa, fb)) {
      const int64_t p = int64_t{a} * b;                        // exact, Q32.32
      const int64_t e = int64_t{(fa * fb).raw()} * 65536 - p;  // exact error, Q32.32
      const double err = static_cast<double>(e) / 65536;
      rm.stats.Add(err, err / 65536,
                   Rel(static_cast<Ld>(e), static_cast<Ld>(p), 4294967296.0L / 256), d);
    }
    // a/b when it fits: |a| * 2^16 / |b| < 2^31 - 1/2.
    if (b != 0 && std::fabs(static_cast<double>(a) * 65536 / b) < 2147483647.0) {
      const int64_t q = (fa / fb).raw();
      const int64_t e = q * b - int64_t{a} * 65536;  // (q - a 2^16 / b) * b, exact
      const double err = static_cast<double>(e) / static_cast<double>(b);
      const Ld ref = static_cast<Ld>(a) * 65536 / b;
      rq.stats.Add(err, err / 65536, Rel(err, ref, 256), d);
    }
  }
}

template <class R>
Vec3<R> ToVec(Vec3<Fixed> v) {
  return {FromFixed<R>(v.x), FromFixed<R>(v.y), FromFixed<R>(v.z)};
}
template <class R>
Ld LengthRef(Vec3<R> v) {
  auto sq = [](R c) { return static_cast<Ld>(ToDouble(c)) * static_cast<Ld>(ToDouble(c)); };
  return std::sqrt(sq(v.x) + sq(v.y) + sq(v.z));
}
template <class R>
Ld Entry(R v) {
  return static_cast<Ld>(ToDouble(v));
}

template <class R>
void VecSweepOne(Row& len, Row& norm, Vec3<Fixed> fv) {
  const Vec3<R> v = ToVec<R>(fv);
  const Ld l = LengthRef(v);
  if (l == 0) return;
  const double unit = UlpOf<R>(l);                        // Fixed: 2^-16
  if (!std::is_same<R, Fixed>::value || l < 32767.99L) {  // a Fixed length saturates above
    const Ld e = Entry(Length(v)) - l;
    len.stats.Add(static_cast<double>(e / unit), static_cast<double>(e),
                  Rel(e, l, std::is_same<R, Fixed>::value ? kFixedRelFloor : DBL_MIN),
                  [fv] { return VecStr(fv); });
  }
  const Vec3<R> n = Normalize(v);
  const Ld ex = Entry(n.x) - Entry(v.x) / l, ey = Entry(n.y) - Entry(v.y) / l;
  const Ld ez = Entry(n.z) - Entry(v.z) / l;
  const Ld e = std::max(std::fabs(ex), std::max(std::fabs(ey), std::fabs(ez)));
  norm.stats.Add(static_cast<double>(e / EntryUnit<R>()), static_cast<double>(e), -1,
                 [fv] { return VecStr(fv); });
}

void SweepVec(const Options& o, Table& t) {
  Row& dot = t.Add("Dot", "fixed", "2^-16");
  Row* len[3] = {&t.Add("Length", "fixed", "2^-16"), &t.Add("Length", "float", "ulp"),
                 &t.Add("Length", "double", "ulp")};
  len[1]->show_abs = len[2]->show_abs = false;
  Row* norm[3] = {&t.Add("Normalize", "fixed", "2^-16"), &t.Add("Normalize", "float", "2^-23"),
                  &t.Add("Normalize", "double", "2^-52")};
  for (uint64_t i = 0; i < o.samples; ++i) {
    const Vec3<Fixed> a = RandomVec(2 * i), b = RandomVec(2 * i + 1);
    // Dot: the exact error, in Q32.32 modulo 2^64 (it is far smaller than 2^63).
    const Ld approx = static_cast<Ld>(a.x.raw()) * b.x.raw() +
                      static_cast<Ld>(a.y.raw()) * b.y.raw() +
                      static_cast<Ld>(a.z.raw()) * b.z.raw();
    if (std::fabs(approx) < 2147483647.0L * 65536) {
      auto p = [](Fixed u, Fixed v) { return static_cast<uint64_t>(int64_t{u.raw()} * v.raw()); };
      const uint64_t wrapped = static_cast<uint64_t>(int64_t{Dot(a, b).raw()}) * 65536u -
                               p(a.x, b.x) - p(a.y, b.y) - p(a.z, b.z);
      const double e = static_cast<double>(static_cast<int64_t>(wrapped)) / 65536;
      dot.stats.Add(e, e / 65536, Rel(e, approx / 65536, 256),
                    [a, b] { return VecStr(a) + " . " + VecStr(b); });
    }
    VecSweepOne<Fixed>(*len[0], *norm[0], a);
    VecSweepOne<float>(*len[1], *norm[1], a);
    VecSweepOne<double>(*len[2], *norm[2], a);
  }
}

template <class R>
void TiltOne(Row& row, Angle th, Angle ph, Angle ps) {
  Ld s[3], c[3];
  SinCosRef(th.turn, &s[0], &c[0]);
  SinCosRef(ph.turn, &s[1], &c[1]);
  SinCosRef(ps.turn, &s[2], &c[2]);
  // Row-major reference R = Rz(theta) Rx(phi) Ry(psi).
  const Ld rz[3][3] = {{c[0], -s[0], 0}, {s[0], c[0], 0}, {0, 0, 1}};
  const Ld rx[3][3] = {{1, 0, 0}, {0, c[1], -s[1]}, {0, s[1], c[1]}};
  const Ld ry[3][3] = {{c[2], 0, s[2]}, {0, 1, 0}, {-s[2], 0, c[2]}};
  Ld xy[3][3] = {}, ref[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) xy[i][j] += rx[i][k] * ry[k][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) ref[i][j] += rz[i][k] * xy[k][j];
  const Mat3<R> m = Mat3_FromTilt<R>(th, ph, ps);
  const Vec3<R> col[3] = {m.c0, m.c1, m.c2};
  Ld e = 0;
  for (int j = 0; j < 3; ++j) {
    e = std::max(e, std::fabs(Entry(col[j].x) - ref[0][j]));
    e = std::max(e, std::fabs(Entry(col[j].y) - ref[1][j]));
    e = std::max(e, std::fabs(Entry(col[j].z) - ref[2][j]));
  }
  row.stats.Add(static_cast<double>(e / EntryUnit<R>()), static_cast<double>(e), -1, [=] {
    return Fmt("theta %.9g, phi %.9g, psi %.9g deg", Angle_ToDegrees(th), Angle_ToDegrees(ph),
               Angle_ToDegrees(ps));
  });
}

void SweepTilt(const Options& o, Table& t) {
  Row& f = t.Add("Mat3_FromTilt", "fixed", "2^-16");
  Row& l = t.Add("Mat3_FromTilt", "float", "2^-23");
  Row& d = t.Add("Mat3_FromTilt", "double", "2^-52");
  const uint64_t n = o.samples / 4;
  for (uint64_t i = 0; i < n; ++i) {
    const uint64_t u = Mix64(i), w = Mix64(i + (UINT64_C(1) << 40));
    const Angle th{static_cast<uint32_t>(u)}, ph{static_cast<uint32_t>(u >> 32)};
    const Angle ps{static_cast<uint32_t>(w)};
    TiltOne<Fixed>(f, th, ph, ps);
    TiltOne<float>(l, th, ph, ps);
    TiltOne<double>(d, th, ph, ps);
  }
}

// ---- Cost ---------------------------------------------------------------------------------

constexpr int kTimingInputs = 4096;

/// Hides a value from the optimiser (forces it through memory), so that every call is made
/// in a scalar loop for all three types alike: no vectorisation, no hoisting.
template <class T>
inline void Opaque(T& v) {
  asm volatile("" : "+m"(v));
}

/// A timed loop: f over inputs, kTimingInputs per pass.
class Kernel {
 public:
  template <class In, class F>
  static Kernel Make(std::vector<In> in, F f) {
    using Out = decltype(f(in[0]));
    auto out = std::make_shared<std::vector<Out>>(in.size());
    auto inp = std::make_shared<std::vector<In>>(std::move(in));
    Kernel k;
    k.run_ = [inp, out, f](int reps) {
      const size_t n = inp->size();
      for (int r = 0; r < reps; ++r) {
        for (size_t i = 0; i < n; ++i) {
          In a = (*inp)[i];
          Opaque(a);
          (*out)[i] = f(a);
        }
        asm volatile("" : : "r"(out->data()) : "memory");
      }
    };
    return k;
  }
  bool valid() const { return static_cast<bool>(run_); }
  /// Nanoseconds per call over one pass of `reps` repetitions.
  double Time(int reps) const {
    const int64_t t0 = MonotonicNs();
    run_(reps);
    const double dt = static_cast<double>(MonotonicNs() - t0);
    return dt / (static_cast<double>(reps) * kTimingInputs);
  }

 private:
  std::function<void(int)> run_;
};

struct CostRow {
  std::string function;
  Kernel k[3];  ///< fixed, float, double (invalid: not measured)
  double ns[3] = {NAN, NAN, NAN};
};

/// Median of 5 passes per type, the types in turn in each round (same process, same load).
void TimeRow(CostRow& row) {
  int reps[3] = {1, 1, 1};
  for (int t = 0; t < 3; ++t) {
    if (!row.k[t].valid()) continue;
    row.k[t].Time(1);  // warm-up
    while (row.k[t].Time(reps[t]) * reps[t] * kTimingInputs < 2e7 && reps[t] < (1 << 20)) {
      reps[t] *= 2;  // a pass of at least 20 ms
    }
  }
  std::vector<double> samples[3];
  for (int round = 0; round < 5; ++round) {
    for (int t = 0; t < 3; ++t) {
      if (row.k[t].valid()) samples[t].push_back(row.k[t].Time(reps[t]));
    }
  }
  for (int t = 0; t < 3; ++t) {
    if (samples[t].empty()) continue;
    row.ns[t] = Median(samples[t]);
  }
}

template <class R>
std::vector<R> ScalarInputs(bool positive) {
  std::vector<R> v;
  for (int i = 0; i < kTimingInputs; ++i) {
    const int32_t raw = RandomRaw(Mix64(static_cast<uint64_t>(i)));
    const int32_t mag = raw == INT32_MIN ? 1 : raw < 0 ? -raw : raw;
    v.push_back(FromFixed<R>(Fixed::FromRaw(positive ? mag | 1 : raw)));
  }
  return v;
}
template <class R>
std::vector<R> UnitInputs() {  // [-1, 1]
  std::vector<R> v;
  for (int i = 0; i < kTimingInputs; ++i) {
    const int32_t raw = static_cast<int32_t>(Mix64(static_cast<uint64_t>(i)) % 131073) - 65536;
    v.push_back(Lit<R>(Raw16(raw)));
  }
  return v;
}
template <class R>
struct Pair {
  R a, b;
};
template <class R>
std::vector<Pair<R>> PairInputs(bool small) {
  std::vector<Pair<R>> v;
  for (int i = 0; i < kTimingInputs; ++i) {
    // small: both factors below 2^7.5 in size, so that products and quotients stay in range.
    auto g = [small](uint64_t u) {
      const int32_t raw = RandomRaw(u);
      return Lit<R>(Raw16(small ? raw / 256 : raw) + (small ? 1.0 / 64 : 0.0));
    };
    v.push_back(
        {g(Mix64(2 * static_cast<uint64_t>(i))), g(Mix64(2 * static_cast<uint64_t>(i) + 1))});
  }
  return v;
}
std::vector<Angle> AngleInputs() {
  std::vector<Angle> v;
  for (int i = 0; i < kTimingInputs; ++i) {
    v.push_back(Angle{static_cast<uint32_t>(Mix64(static_cast<uint64_t>(i)))});
  }
  return v;
}
template <class R>
std::vector<Vec3<R>> VecInputs() {
  std::vector<Vec3<R>> v;
  for (int i = 0; i < kTimingInputs; ++i) {
    Vec3<Fixed> f = RandomVec(static_cast<uint64_t>(i));
    // Keep lengths in range for Fixed, like the engine's vectors (below 2^13 cm).
    f = {Fixed::FromRaw(f.x.raw() / 8), Fixed::FromRaw(f.y.raw() / 8),
         Fixed::FromRaw(f.z.raw() / 8)};
    v.push_back(ToVec<R>(f));
  }
  return v;
}

struct Tilt {
  Angle th, ph, ps;
};

template <class R>
void AddKernels(std::vector<CostRow>& rows, int t) {
  auto row = [&rows](const char* name) -> CostRow& {
    for (CostRow& r : rows) {
      if (r.function == name) return r;
    }
    rows.emplace_back();
    rows.back().function = name;
    return rows.back();
  };
  row("add").k[t] = Kernel::Make(PairInputs<R>(true), [](Pair<R> p) { return p.a + p.b; });
  row("mul").k[t] = Kernel::Make(PairInputs<R>(true), [](Pair<R> p) { return p.a * p.b; });
  row("div").k[t] = Kernel::Make(PairInputs<R>(true), [](Pair<R> p) { return p.a / p.b; });
  row("Sqrt").k[t] = Kernel::Make(ScalarInputs<R>(true), [](R x) { return Sqrt(x); });
  row("Rsqrt").k[t] = Kernel::Make(ScalarInputs<R>(true), [](R x) { return Rsqrt(x); });
  row("Sin").k[t] = Kernel::Make(AngleInputs(), [](Angle a) { return Sin<R>(a); });
  row("Cos").k[t] = Kernel::Make(AngleInputs(), [](Angle a) { return Cos<R>(a); });
  row("Atan2").k[t] = Kernel::Make(PairInputs<R>(false), [](Pair<R> p) { return Atan2(p.a, p.b); });
  row("Acos").k[t] = Kernel::Make(UnitInputs<R>(), [](R x) { return Acos(x); });
  std::vector<Pair<Vec3<R>>> vp;
  const std::vector<Vec3<R>> vi = VecInputs<R>();
  for (int i = 0; i < kTimingInputs; ++i) vp.push_back({vi[i], vi[(i * 7 + 1) % kTimingInputs]});
  row("Dot").k[t] = Kernel::Make(vp, [](Pair<Vec3<R>> p) { return Dot(p.a, p.b); });
  row("Length").k[t] = Kernel::Make(vi, [](Vec3<R> v) { return Length(v); });
  row("Normalize").k[t] = Kernel::Make(vi, [](Vec3<R> v) { return Normalize(v); });
  std::vector<Tilt> ti;
  const std::vector<Angle> an = AngleInputs();
  for (int i = 0; i < kTimingInputs; ++i) {
    ti.push_back({an[i], an[(i + 1) % kTimingInputs], an[(i + 2) % kTimingInputs]});
  }
  row("Mat3_FromTilt").k[t] =
      Kernel::Make(ti, [](Tilt a) { return Mat3_FromTilt<R>(a.th, a.ph, a.ps); });
}

// ---- Output -------------------------------------------------------------------------------

std::string Num(double v, const char* f = "%.3g") {
  if (!(v == v) || v < 0) return "-";
  return Fmt(f, v);
}
std::string Machine() {
  std::string model = "unknown CPU";
  if (FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f)) {
      if (std::strncmp(line, "model name", 10) == 0 || std::strncmp(line, "Model", 5) == 0) {
        const char* c = std::strchr(line, ':');
        if (c) {
          model = c + 1;
          model.erase(0, model.find_first_not_of(" \t"));
          model.erase(model.find_last_not_of(" \t\n") + 1);
          break;
        }
      }
    }
    std::fclose(f);
  }
  return model;
}
const char* Arch() {
#if defined(__x86_64__)
  return "x86-64";
#elif defined(__aarch64__)
  return "arm64";
#elif defined(__arm__)
  return "armhf";
#else
  return "unknown architecture";
#endif
}
std::string Compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("g++ ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

std::string MarkdownAccuracy(std::deque<Row>& rows) {
  std::string s =
      "| function | type | inputs | unit | max | median | RMS | max (2^-16 rad) | max abs | "
      "max rel | worst input |\n"
      "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (Row& r : rows) {
    const ErrorStats& e = r.stats;
    s += "| " + r.function + " | " + r.type + " | " + Fmt("%.0f", static_cast<double>(e.n())) +
         " | " + r.unit + " | " + Num(e.max(), "%.6g") + " | " + Num(e.median(), "%.3g") + " | " +
         Num(e.rms(), "%.3g") + " | " +
         (r.angle ? Num(e.max() * kRad16PerTurnUnit, "%.4g") : std::string("-")) + " | " +
         (r.show_abs ? Num(e.max_abs(), "%.3g") : std::string("-")) + " | " +
         Num(e.max_rel(), "%.3g") + " | " + e.worst() + " |\n";
  }
  return s;
}
std::string MarkdownCost(const std::vector<CostRow>& rows) {
  std::string s =
      "| function | fixed ns | float ns | double ns | fixed/float | fixed/double |\n"
      "|---|---:|---:|---:|---:|---:|\n";
  for (const CostRow& r : rows) {
    s += "| " + r.function + " | " + Num(r.ns[0], "%.2f") + " | " + Num(r.ns[1], "%.2f") + " | " +
         Num(r.ns[2], "%.2f") + " | " + Num(r.ns[0] / r.ns[1], "%.2f") + " | " +
         Num(r.ns[0] / r.ns[2], "%.2f") + " |\n";
  }
  return s;
}
std::string CsvField(const std::string& v) {
  if (v.find_first_of(",\"") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
std::string Csv(std::deque<Row>& rows, const std::vector<CostRow>& cost) {
  std::string s =
      "function,type,inputs,unit,max,median,rms,max_rad16,max_abs,max_rel,worst_input,"
      "ns_per_call\n";
  auto ns = [&cost](const std::string& f, const std::string& type) {
    const int t = type == "fixed" ? 0 : type == "float" ? 1 : 2;
    for (const CostRow& c : cost) {
      if (c.function == f && c.ns[t] == c.ns[t]) return Fmt("%.3f", c.ns[t]);
    }
    return std::string();
  };
  auto g = [](double v) { return v == v && v >= 0 ? Fmt("%.6g", v) : std::string(); };
  for (Row& r : rows) {
    const ErrorStats& e = r.stats;
    s += r.function + "," + r.type + "," + Fmt("%.0f", static_cast<double>(e.n())) + "," + r.unit +
         "," + g(e.max()) + "," + g(e.median()) + "," + g(e.rms()) + "," +
         (r.angle ? g(e.max() * kRad16PerTurnUnit) : std::string()) + "," +
         (r.show_abs ? g(e.max_abs()) : std::string()) + "," + g(e.max_rel()) + "," +
         CsvField(e.worst()) + "," + ns(r.function, r.type) + "\n";
  }
  // Functions that are timed only.
  const char* types[3] = {"fixed", "float", "double"};
  for (const CostRow& c : cost) {
    for (int t = 0; t < 3; ++t) {
      bool listed = false;
      for (Row& r : rows) listed = listed || (r.function == c.function && r.type == types[t]);
      if (!listed && c.ns[t] == c.ns[t]) {
        s += c.function + "," + types[t] + ",,,,,,,,,," + Fmt("%.3f", c.ns[t]) + "\n";
      }
    }
  }
  return s;
}
}  // namespace

int RunMath(int argc, char** argv) {
  Options o;
  enum : int { kFull = 256, kCsv, kMd };
  static const option kOptions[] = {{"full", no_argument, nullptr, kFull},
                                    {"csv", required_argument, nullptr, kCsv},
                                    {"md", required_argument, nullptr, kMd},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  std::string cmd = "shizuku-bench math";
  for (int i = 1; i < argc; ++i) cmd += std::string(" ") + argv[i];
  CommandLine cl("shizuku-bench math", argc, argv, kOptions);
  for (int c; (c = cl.Next()) != -1;) {
    if (c == kFull) {
      o.full = true;
      o.stride = 1;
      o.samples = UINT64_C(1) << 28;
    } else if (c == kCsv) {
      o.csv = cl.value();
    } else if (c == kMd) {
      o.md = cl.value();
    } else {  // 'h'
      std::printf("usage: shizuku-bench math [--csv FILE] [--md FILE] [--full]\n");
      return 0;
    }
  }
  if (cl.operand_count() > 0) cl.Fail("unexpected argument '%s'", cl.operand(0));
  CheckOutputPath("shizuku-bench math", "--csv", o.csv);
  CheckOutputPath("shizuku-bench math", "--md", o.md);
  const int64_t t0 = MonotonicNs();

  Table table;
  SweepMulDiv(o, table);
  SweepSqrt(o, table);
  SweepSinCos(o, table);
  SweepAtan2(o, table);
  SweepAcos(o, table);
  SweepVec(o, table);
  SweepTilt(o, table);
  const double t_sweep = static_cast<double>(MonotonicNs() - t0) / 1e9;

  std::vector<CostRow> cost;
  AddKernels<Fixed>(cost, 0);
  AddKernels<float>(cost, 1);
  AddKernels<double>(cost, 2);
  for (CostRow& r : cost) TimeRow(r);
  const double t_all = static_cast<double>(MonotonicNs() - t0) / 1e9;

  std::string md =
      "Command: `" + cmd + "` (" +
      (o.full ? std::string("every value of each 32-bit domain, 2^28 samples of "
                            "the others")
              : Fmt("32-bit domains with a stride of %.0f, %.0f samples of the others", o.stride,
                    static_cast<double>(o.samples))) +
      ")\n\nMachine: " + Machine() + " (" + Arch() + "), " + Compiler() +
      Fmt(", reference long double with %.0f-bit mantissa. Sweep %.0f s, total %.0f s.\n\n",
          LDBL_MANT_DIG, t_sweep, t_all);
  md += "### Accuracy\n\n" + MarkdownAccuracy(table.rows()) + "\n### Cost (ns per call)\n\n" +
        MarkdownCost(cost);
  std::fputs(md.c_str(), stdout);
  bool ok = true;
  if (o.md) ok = WriteFile(o.md, md) && ok;
  if (o.csv) ok = WriteFile(o.csv, Csv(table.rows(), cost)) && ok;
  return ok ? 0 : 1;
}

}  // namespace bench
}  // namespace shizuku
