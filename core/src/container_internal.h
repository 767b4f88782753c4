// Container geometry, private to core/src: the arithmetic shared by the frustum integrals
// (container_frustum.cpp) and the whole shapes (container.cpp). See container.cpp for the
// notation.
#pragma once

#include <cstdint>

#include "shizuku/angle.h"
#include "shizuku/container.h"
#include "shizuku/fixed.h"

namespace shizuku {
namespace container_detail {

constexpr double kPi = 3.14159265358979323846;

template <class R>
constexpr R Pi() {
  return Lit<R>(kPi);
}
template <class R>
constexpr R One() {
  return FromInt<R>(1);
}

// ---- Products with one rounding -----------------------------------------------------------
//
// For Fixed, a product of three lengths (a volume) would overflow Q16.16 in its first two
// factors long before the volume does (200 cm x 200 cm), so Mul3 and MulDiv keep the exact
// 64/96-bit product and round once; results out of range saturate (they only occur in the
// slope hints of Container_Level). float and double just multiply.

inline float Mul3(float a, float b, float c) {
  return a * b * c;
}
inline double Mul3(double a, double b, double c) {
  return a * b * c;
}
inline float MulDiv(float a, float b, float c) {
  return c != 0.0f ? a * b / c : 0.0f;
}
inline double MulDiv(double a, double b, double c) {
  return c != 0.0 ? a * b / c : 0.0;
}
inline float SatDiv(float a, float b) {
  return b != 0.0f ? a / b : 0.0f;
}
inline double SatDiv(double a, double b) {
  return b != 0.0 ? a / b : 0.0;
}
/// v * 2^(3 shift): an outer volume computed at a coarser length scale.
inline float ScaleVolume(float v, int shift) {
  return v * static_cast<float>(int64_t{1} << (3 * shift));
}
inline double ScaleVolume(double v, int shift) {
  return v * static_cast<double>(int64_t{1} << (3 * shift));
}
/// v / 2^k (an exact power of two for float and double).
inline float DivPow2(float v, int k) {
  return v / static_cast<float>(1 << k);
}
inline double DivPow2(double v, int k) {
  return v / static_cast<double>(1 << k);
}
inline Fixed DivPow2(Fixed v, int k) {
  return v / (int32_t{1} << k);
}
/// v * q / 2^30 with q a Q2.30 fraction in [0, 1] (quadrature nodes and weights).
inline float MulQ30(float v, uint32_t q) {
  return v * (static_cast<float>(q) * 0x1p-30f);
}
inline double MulQ30(double v, uint32_t q) {
  return v * (static_cast<double>(q) * 0x1p-30);
}
/// sqrt(1 - x²) for |x| <= 1.
inline float SqrtOneMinusSquare(float x) {
  return Sqrt((1.0f - x) * (1.0f + x));
}
inline double SqrtOneMinusSquare(double x) {
  return Sqrt((1.0 - x) * (1.0 + x));
}
/// A binary angle in [0, half turn] in radians.
template <class R>
R TurnToRadians(uint32_t turn) {
  return static_cast<R>(static_cast<double>(turn) * (2.0 * kPi / 4294967296.0));
}

inline uint64_t Magnitude(int32_t raw) {
  return raw < 0 ? uint64_t{0} - static_cast<uint64_t>(int64_t{raw}) : static_cast<uint64_t>(raw);
}
inline Fixed SignedSaturate(uint64_t magnitude, bool negative) {
  if (magnitude > uint64_t{INT32_MAX}) return negative ? Fixed::Min() : Fixed::Max();
  const int32_t m = static_cast<int32_t>(magnitude);
  return Fixed::FromRaw(negative ? -m : m);
}

inline Fixed Mul3(Fixed a, Fixed b, Fixed c) {
  const bool negative = (a.raw() < 0) != (b.raw() < 0) ? c.raw() >= 0 : c.raw() < 0;
  // |a b| < 2^62 in Q32; times |c| < 2^32 in Q16 gives Q48, rounded back to Q16: split the
  // first product into 32-bit halves so that no partial product exceeds 2^63.
  const uint64_t p = Magnitude(a.raw()) * Magnitude(b.raw());
  const uint64_t mc = Magnitude(c.raw());
  const uint64_t q = (p >> 32) * mc + (((p & 0xffffffffu) * mc + (uint64_t{1} << 31)) >> 32);
  return SignedSaturate(q, negative && q != 0);
}
inline Fixed MulDiv(Fixed a, Fixed b, Fixed c) {
  if (c.raw() == 0) return Fixed();
  const int64_t p = int64_t{a.raw()} * b.raw();  // Q32, |p| <= 2^62
  return Fixed::Saturate(Fixed::DivRound(p, c.raw()));
}
inline Fixed SatDiv(Fixed a, Fixed b) {
  return b.raw() == 0 ? Fixed() : Fixed_SatDiv(a, b);
}
inline Fixed ScaleVolume(Fixed v, int shift) {
  return Fixed::Saturate(int64_t{v.raw()} * (int64_t{1} << (3 * shift)));
}
inline Fixed MulQ30(Fixed v, uint32_t q) {
  return Fixed::FromRaw(static_cast<int32_t>((int64_t{v.raw()} * q + (int64_t{1} << 29)) >> 30));
}
inline Fixed SqrtOneMinusSquare(Fixed x) {
  // The exact Q32 product (1 - x)(1 + x), so that a chord near the disc's edge keeps its
  // precision.
  const int64_t r = x.raw() > 65536 ? 65536 : x.raw() < -65536 ? -65536 : x.raw();
  return Fixed::FromRaw(
      static_cast<int32_t>(Isqrt64(static_cast<uint64_t>((65536 - r) * (65536 + r)))));
}
template <>
inline Fixed TurnToRadians<Fixed>(uint32_t turn) {
  // turn * 2π / 2^32 in Q16.16: 2π 2^24 = 105414357.45 (relative error 4e-9).
  return Fixed::FromRaw(
      static_cast<int32_t>((int64_t{turn} * INT64_C(105414357) + (INT64_C(1) << 39)) >> 40));
}

/// The cutting plane in a frustum's frame.
template <class R>
struct Plane {
  R s, c, H;  // dot(p, u) = s t + c y; the cut keeps s t + c y <= H
};

/// Gauss nodes per frustum, clamped to kContainerMinNodes..kContainerMaxNodes.
int ClampNodes(int nodes);

/// π ∫ r² dy over a frustum of length L and end radii ra, rb.
template <class R>
R FullFrustum(R L, R ra, R rb);

/// Volume of the frustum y0..y1 (radii r0, r1) below the plane; adds its section area to
/// *area when asked.
template <class R>
R FrustumVolume(R y0, R y1, R r0, R r1, const Plane<R>& pl, int nodes, R* area);

}  // namespace container_detail
}  // namespace shizuku
