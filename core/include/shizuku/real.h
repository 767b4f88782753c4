// The core's scalar types and the operations generic code uses on them.
//
// The core is written once over a scalar type R, one of Fixed (the default for devices),
// float and double (the accuracy reference), and explicitly instantiated for all three, so
// one program can run and measure them side by side. Generic code never converts
// implicitly: it uses Lit<R>(constant), FromE6<R>(scene number), FromInt<R>, FromRatio<R>.
#pragma once

#include <cstdint>

#include "shizuku/fixed.h"

namespace shizuku {

/// A compile-time constant of type R (rounded to nearest for Fixed).
template <class R>
constexpr R Lit(double v) {
  return static_cast<R>(v);
}
template <>
constexpr Fixed Lit<Fixed>(double v) {
  return Fixed::FromDouble(v);
}

/// A scene number (value x 10^6) as R; exact integer arithmetic for Fixed.
template <class R>
constexpr R FromE6(int64_t e6) {
  return static_cast<R>(static_cast<double>(e6) / 1e6);
}
template <>
constexpr Fixed FromE6<Fixed>(int64_t e6) {
  return Fixed::FromRatio(e6, 1000000);
}

template <class R>
constexpr R FromInt(int64_t v) {
  return static_cast<R>(v);
}
template <>
constexpr Fixed FromInt<Fixed>(int64_t v) {
  return Fixed::FromInt(v);
}

/// num/den as R (rounded to nearest for Fixed).
template <class R>
constexpr R FromRatio(int64_t num, int64_t den) {
  return static_cast<R>(static_cast<double>(num) / static_cast<double>(den));
}
template <>
constexpr Fixed FromRatio<Fixed>(int64_t num, int64_t den) {
  return Fixed::FromRatio(num, den);
}

constexpr double ToDouble(double v) {
  return v;
}
constexpr double ToDouble(float v) {
  return v;
}
constexpr double ToDouble(Fixed v) {
  return v.ToDouble();
}
/// The value as a float (the meshes' own numbers).
constexpr float ToFloat(double v) {
  return static_cast<float>(v);
}
constexpr float ToFloat(float v) {
  return v;
}
constexpr float ToFloat(Fixed v) {
  return v.ToFloat();
}

/// The name used on command lines and in reports.
template <class R>
constexpr const char* RealName();
template <>
constexpr const char* RealName<Fixed>() {
  return "fixed";
}
template <>
constexpr const char* RealName<float>() {
  return "float";
}
template <>
constexpr const char* RealName<double>() {
  return "double";
}

/// The largest value of the type (Fixed: 32767.99998; float/double: a huge finite value
/// that keeps the same role, "unreachable", without overflowing in later arithmetic).
template <class R>
constexpr R Huge() {
  return static_cast<R>(1e30);
}
template <>
constexpr Fixed Huge<Fixed>() {
  return Fixed::Max();
}

/// a + b, saturated for Fixed (the plain sum for float and double).
template <class R>
constexpr R SatAdd(R a, R b) {
  return a + b;
}
template <>
constexpr Fixed SatAdd<Fixed>(Fixed a, Fixed b) {
  return Fixed_SatAdd(a, b);
}

/// a * b, saturated for Fixed (the plain product for float and double).
template <class R>
constexpr R SatMul(R a, R b) {
  return a * b;
}
template <>
constexpr Fixed SatMul<Fixed>(Fixed a, Fixed b) {
  return Fixed_SatMul(a, b);
}

inline float Sqrt(float x) {
  return x > 0 ? __builtin_sqrtf(x) : 0.0f;
}
inline double Sqrt(double x) {
  return x > 0 ? __builtin_sqrt(x) : 0.0;
}
inline float Rsqrt(float x) {
  return x > 0 ? 1.0f / __builtin_sqrtf(x) : 1e30f;
}
inline double Rsqrt(double x) {
  return x > 0 ? 1.0 / __builtin_sqrt(x) : 1e300;
}
constexpr float Abs(float a) {
  return a < 0 ? -a : a;
}
constexpr double Abs(double a) {
  return a < 0 ? -a : a;
}
template <class R>
constexpr R Min(R a, R b) {
  return a < b ? a : b;
}
template <class R>
constexpr R Max(R a, R b) {
  return a < b ? b : a;
}
template <class R>
constexpr R Clamp(R v, R lo, R hi) {
  return v < lo ? lo : hi < v ? hi : v;
}

/// The whole part of a non-negative R (an index into a table or a grid).
template <class R>
constexpr int ToIndex(R v) {
  return static_cast<int>(v);
}
template <>
constexpr int ToIndex<Fixed>(Fixed v) {
  return v.Floor();
}

/// Cube root for the scalar types (x >= 0; 0 for x <= 0). Defined in math.cpp for Fixed,
/// float and double.
template <class R>
R Cbrt(R x);

/// A cheap lower bound of Cbrt(x) for x > 0, above 0.43 of it: 7/8 of the power of two at or
/// below the true cube root (the 7/8 covers Cbrt's own rounding); 0 for x <= 0 or a float
/// too small to be normal. For a test that passes with it in place of Cbrt(x) and is
/// monotone in it, Cbrt need not be taken (Envelope_TubeRadius).
inline int CbrtFloorExponent(int k) {  // floor(k / 3) for any sign
  return k >= 0 ? k / 3 : -((2 - k) / 3);
}
inline Fixed CbrtFloor(Fixed x) {
  if (x.raw() <= 0) return Fixed();
  const int e = CbrtFloorExponent(31 - __builtin_clz(static_cast<uint32_t>(x.raw())) - 16);
  return Fixed::FromRaw((INT32_C(1) << (e + 16)) / 8 * 7);  // e in -6..4
}
inline float CbrtFloor(float x) {
  uint32_t b = 0;
  __builtin_memcpy(&b, &x, sizeof b);
  const int biased = static_cast<int>((b >> 23) & 0xffu);
  if (!(x > 0.0f) || biased == 0 || biased == 0xff) return 0.0f;
  const uint32_t p = static_cast<uint32_t>(CbrtFloorExponent(biased - 127) + 127) << 23;
  float r = 0.0f;
  __builtin_memcpy(&r, &p, sizeof r);
  return r * 0.875f;
}
inline double CbrtFloor(double x) {
  uint64_t b = 0;
  __builtin_memcpy(&b, &x, sizeof b);
  const int biased = static_cast<int>((b >> 52) & 0x7ffu);
  if (!(x > 0.0) || biased == 0 || biased == 0x7ff) return 0.0;
  const uint64_t p = static_cast<uint64_t>(CbrtFloorExponent(biased - 1023) + 1023) << 52;
  double r = 0.0;
  __builtin_memcpy(&r, &p, sizeof r);
  return r * 0.875;
}

}  // namespace shizuku
