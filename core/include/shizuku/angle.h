// Binary angles and the trigonometric functions of the core.
//
// An Angle is an unsigned 32-bit fraction of a full turn (2^32 = 360 degrees): adding angles
// wraps exactly, and every machine reduces them the same way. Sin, Cos, Acos and Atan2 exist
// for each scalar type; the Fixed versions use only integer arithmetic and two constant
// tables (6 KB of read-only data, core/src/trig_tables.inc), the float and double versions
// use the core's own polynomials (no libm). Accuracy is measured in docs/accuracy.md.
#pragma once

#include <cstdint>

#include "shizuku/fixed.h"

namespace shizuku {

struct Angle {
  uint32_t turn;  ///< 2^32 per full turn

  static constexpr Angle FromTurn(uint32_t t) { return Angle{t}; }
  friend constexpr Angle operator+(Angle a, Angle b) { return Angle{a.turn + b.turn}; }
  friend constexpr Angle operator-(Angle a, Angle b) { return Angle{a.turn - b.turn}; }
  constexpr Angle operator-() const { return Angle{0u - turn}; }
  friend constexpr bool operator==(Angle a, Angle b) { return a.turn == b.turn; }
  friend constexpr bool operator!=(Angle a, Angle b) { return a.turn != b.turn; }
  /// The angle as a signed fraction of a turn, in [-2^31, 2^31).
  constexpr int32_t Signed() const { return static_cast<int32_t>(turn); }
};

constexpr Angle kQuarterTurn{1u << 30};
constexpr Angle kHalfTurn{1u << 31};

/// Degrees x 10^6 (a scene number) to a binary angle, rounded to nearest, exact arithmetic.
constexpr Angle Angle_FromDegreesE6(int64_t deg_e6) {
  const int64_t full = INT64_C(360000000);
  int64_t d = deg_e6 % full;
  if (d < 0) d += full;
  // d * 2^32 / 360e6 = d * 2^26 / 5625000 (2^32 / 360e6 reduced by 2^6); d*2^26 < 2^55.
  const int64_t t = (d * (INT64_C(1) << 26) + 2812500) / 5625000;
  return Angle{static_cast<uint32_t>(static_cast<uint64_t>(t))};
}
/// Degrees as a double (for programs and tests, not for the core's fixed path).
constexpr double Angle_ToDegrees(Angle a) {
  return a.Signed() * (360.0 / 4294967296.0);
}
constexpr double Angle_ToRadians(Angle a) {
  return a.Signed() * (6.283185307179586476925 / 4294967296.0);
}
/// Radians (double) to a binary angle, rounded to nearest; for programs and tests.
Angle Angle_FromRadians(double radians);

Fixed Sin(Angle a, Fixed*);
Fixed Cos(Angle a, Fixed*);
float Sin(Angle a, float*);
float Cos(Angle a, float*);
double Sin(Angle a, double*);
double Cos(Angle a, double*);
Angle Atan2(Fixed y, Fixed x);
Angle Atan2(float y, float x);
Angle Atan2(double y, double x);
/// acos(x) in [0, half turn]; x is clamped to [-1, 1].
Angle Acos(Fixed x);
Angle Acos(float x);
Angle Acos(double x);

/// sin and cos in the scalar type R: Sin<R>(a).
template <class R>
inline R Sin(Angle a) {
  return Sin(a, static_cast<R*>(nullptr));
}
template <class R>
inline R Cos(Angle a) {
  return Cos(a, static_cast<R*>(nullptr));
}

}  // namespace shizuku
