// 3-vectors and 3x3 rotations over the core's scalar type (no glm).
//
// Fixed has its own Dot, Cross, Length and Normalize: they accumulate in 64 bits and round
// once, so |v| is right for any vector in range (the plain square of a 182 cm length would
// already overflow Q16.16).
#pragma once

#include "shizuku/angle.h"
#include "shizuku/real.h"

namespace shizuku {

template <class R>
struct Vec3 {
  R x, y, z;

  friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  friend constexpr Vec3 operator*(Vec3 a, R s) { return {a.x * s, a.y * s, a.z * s}; }
  friend constexpr Vec3 operator*(R s, Vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
  friend constexpr Vec3 operator/(Vec3 a, R s) { return {a.x / s, a.y / s, a.z / s}; }
  constexpr Vec3& operator+=(Vec3 b) { return *this = *this + b; }
  constexpr Vec3& operator-=(Vec3 b) { return *this = *this - b; }
  friend constexpr bool operator==(Vec3 a, Vec3 b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
  friend constexpr bool operator!=(Vec3 a, Vec3 b) { return !(a == b); }
};

template <class R>
constexpr Vec3<R> Vec3_Zero() {
  return {R(), R(), R()};
}

template <class R>
constexpr R Dot(Vec3<R> a, Vec3<R> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class R>
constexpr Vec3<R> Cross(Vec3<R> a, Vec3<R> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R>
inline R Length(Vec3<R> a) {
  return Sqrt(Dot(a, a));
}
/// a / |a|; the zero vector stays zero.
template <class R>
inline Vec3<R> Normalize(Vec3<R> a) {
  const R len = Length(a);
  return len > R() ? a / len : Vec3_Zero<R>();
}
template <class R>
constexpr Vec3<R> Lerp(Vec3<R> a, Vec3<R> b, R t) {
  return a + (b - a) * t;
}

// Fixed: 64-bit accumulation, one rounding, saturation instead of overflow. Dot and Cross
// are inline: they are the hottest small functions of the core.

/// a + b, saturated to the int64_t range.
inline int64_t Int64_SatAdd(int64_t a, int64_t b) {
  int64_t s;
  if (__builtin_add_overflow(a, b, &s)) return a > 0 ? INT64_MAX : INT64_MIN;
  return s;
}
/// A Q32.32 value to Q16.16, rounded (ties towards +infinity), saturated.
constexpr Fixed Fixed_FromQ32(int64_t v) {
  return v > INT64_MAX - 0x8000 ? Fixed::Max() : Fixed::Saturate((v + 0x8000) >> 16);
}
inline Fixed Dot(Vec3<Fixed> a, Vec3<Fixed> b) {
  int64_t s = int64_t{a.x.raw()} * b.x.raw();
  s = Int64_SatAdd(s, int64_t{a.y.raw()} * b.y.raw());
  s = Int64_SatAdd(s, int64_t{a.z.raw()} * b.z.raw());
  return Fixed_FromQ32(s);
}
constexpr Vec3<Fixed> Cross(Vec3<Fixed> a, Vec3<Fixed> b) {
  return {Fixed_FromQ32(int64_t{a.y.raw()} * b.z.raw() - int64_t{a.z.raw()} * b.y.raw()),
          Fixed_FromQ32(int64_t{a.z.raw()} * b.x.raw() - int64_t{a.x.raw()} * b.z.raw()),
          Fixed_FromQ32(int64_t{a.x.raw()} * b.y.raw() - int64_t{a.y.raw()} * b.x.raw())};
}
Fixed Length(Vec3<Fixed> a);
Vec3<Fixed> Normalize(Vec3<Fixed> a);

/// A 3x3 matrix stored by columns; for a rotation, the columns are the images of the x, y
/// and z axes.
template <class R>
struct Mat3 {
  Vec3<R> c0, c1, c2;

  /// M v
  constexpr Vec3<R> operator*(Vec3<R> v) const { return c0 * v.x + c1 * v.y + c2 * v.z; }
  /// M^T v (the inverse for a rotation)
  Vec3<R> TransposeMul(Vec3<R> v) const { return {Dot(c0, v), Dot(c1, v), Dot(c2, v)}; }
  constexpr Mat3 operator*(const Mat3& b) const {
    return {*this * b.c0, *this * b.c1, *this * b.c2};
  }
  friend constexpr bool operator==(const Mat3& a, const Mat3& b) {
    return a.c0 == b.c0 && a.c1 == b.c1 && a.c2 == b.c2;
  }
};

template <class R>
constexpr Mat3<R> Mat3_Identity() {
  const R o = FromInt<R>(1), z = R();
  return {{o, z, z}, {z, o, z}, {z, z, o}};
}

/// The container orientation of CONTRACT.md: spin psi about the container's own axis (y),
/// then phi about world x, then theta about world z: R = Rz(theta) Rx(phi) Ry(psi).
/// theta > 0 tips the top (+y) towards -x; phi > 0 tips it towards +z.
template <class R>
Mat3<R> Mat3_FromTilt(Angle theta, Angle phi, Angle psi) {
  const R ct = Cos<R>(theta), st = Sin<R>(theta);
  const R cf = Cos<R>(phi), sf = Sin<R>(phi);
  const R cp = Cos<R>(psi), sp = Sin<R>(psi);
  const R z = R(), o = FromInt<R>(1);
  const Mat3<R> rz{{ct, st, z}, {-st, ct, z}, {z, z, o}};
  const Mat3<R> rx{{o, z, z}, {z, cf, sf}, {z, -sf, cf}};
  const Mat3<R> ry{{cp, z, -sp}, {z, o, z}, {sp, z, cp}};
  return rz * (rx * ry);
}

}  // namespace shizuku
