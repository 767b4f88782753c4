// What the wave phases share (private to core/src): the field's integer units, in every
// scalar type, and the few functions of R the dispersion relation needs.
#pragma once

#include <cstdint>

#include "shizuku/waves.h"
#include "world_phases.h"

namespace shizuku {
namespace waves_detail {

/// |u| and |q| stay within 2^29 units (512 cm), so u - q never wraps 32 bits.
constexpr int64_t kUnitLimit = int64_t{1} << 29;

inline int32_t ClampUnits(int64_t v) {
  return static_cast<int32_t>(v > kUnitLimit ? kUnitLimit : v < -kUnitLimit ? -kUnitLimit : v);
}

/// Fluxes carry 4 bits more than displacements (2^-24 cm): a sub-step moves a flux's value
/// rounded to whole displacement units, and the fraction stays in the flux, so that the
/// smallest Courant numbers (a shallow tray at 240 Hz: k = 0.005) still move micrometre waves.
constexpr int kFluxFineBits = 4;
/// A flux's displacement per sub-step, in displacement units (rounded half away from zero).
inline int32_t FluxMoves(int32_t q) {
  if constexpr (kFluxFineBits == 0) return q;
  constexpr int32_t kHalf = kFluxFineBits > 0 ? 1 << (kFluxFineBits - 1) : 0;
  return q >= 0 ? (q + kHalf) >> kFluxFineBits : -((-q + kHalf) >> kFluxFineBits);
}

/// cm as the field's units (2^-20 cm), rounded to nearest and saturated.
template <class R>
int32_t ToUnits(R cm) {
  const R s = cm * FromInt<R>(int64_t{1} << kWaveUnitShift);
  if (!(s < R(1e9))) return ClampUnits(kUnitLimit);
  if (!(s > R(-1e9))) return ClampUnits(-kUnitLimit);
  return ClampUnits(static_cast<int64_t>(s < 0 ? s - R(0.5) : s + R(0.5)));
}
template <>
inline int32_t ToUnits<Fixed>(Fixed cm) {
  return ClampUnits(int64_t{cm.raw()} * (int64_t{1} << (kWaveUnitShift - Fixed::kFracBits)));
}

/// The field's units as cm.
template <class R>
R FromUnits(int64_t units) {
  return FromRatio<R>(units, int64_t{1} << kWaveUnitShift);
}
template <>
inline Fixed FromUnits<Fixed>(int64_t units) {
  constexpr int kShift = kWaveUnitShift - Fixed::kFracBits;
  return Fixed::FromRaw(ClampUnits((ClampUnits(units) + (1 << (kShift - 1))) >> kShift));
}

/// units x k, rounded to nearest (k a plain factor, |k| <= 2).
template <class R>
int32_t MulUnits(int64_t units, R k) {
  const R p = FromInt<R>(units) * k;
  return ClampUnits(static_cast<int64_t>(p < 0 ? p - R(0.5) : p + R(0.5)));
}
template <>
inline int32_t MulUnits<Fixed>(int64_t units, Fixed k) {
  return ClampUnits((units * k.raw() + 0x8000) >> 16);
}

/// v x k / 2^16 rounded half away from zero (k a Q16 factor), within the units' range.
inline int32_t MulQ16(int64_t v, int32_t k) {
  const int64_t p = v * k;
  return ClampUnits(p >= 0 ? (p + 0x8000) >> 16 : -((-p + 0x8000) >> 16));
}

/// A factor in 0..2 as Q16 (rounded), in every scalar type.
template <class R>
int32_t ToQ16(R k) {
  const R s = k * FromInt<R>(65536);
  if (!(s > R())) return 0;
  if (!(s < FromInt<R>(131072))) return 131072;
  return static_cast<int32_t>(s + R(0.5));
}
template <>
inline int32_t ToQ16<Fixed>(Fixed k) {
  return k.raw() < 0 ? 0 : k.raw() > 131072 ? 131072 : k.raw();
}

/// tanh(x) for x >= 0 in any scalar type, deterministic in Q16.16: the series below 1/2,
/// and the doubling formula tanh 2y = 2t / (1 + t^2) above it. Relative error below 1e-6
/// in double; within a few units of the last place in Q16.16.
template <class R>
R Tanh(R x) {
  if (!(x > R())) return R();
  if (x > FromInt<R>(8)) return FromInt<R>(1);
  int doublings = 0;
  const R half = Lit<R>(0.5);
  while (x > half) x = x * half, ++doublings;
  const R x2 = x * x;
  // x - x^3/3 + 2x^5/15 - 17x^7/315 + 62x^9/2835
  R t = x * (FromInt<R>(1) -
             x2 * (Lit<R>(1.0 / 3) -
                   x2 * (Lit<R>(2.0 / 15) - x2 * (Lit<R>(17.0 / 315) - x2 * Lit<R>(62.0 / 2835)))));
  for (int i = 0; i < doublings; ++i) t = (t + t) / (FromInt<R>(1) + t * t);
  return t;
}

/// The largest integer not above x (|x| < 2^30).
inline int FloorInt(Fixed x) {
  return x.Floor();
}
inline int FloorInt(float x) {
  const int t = static_cast<int>(x);
  return static_cast<float>(t) > x ? t - 1 : t;
}
inline int FloorInt(double x) {
  const int t = static_cast<int>(x);
  return static_cast<double>(t) > x ? t - 1 : t;
}

/// The index of the cell holding the world point (x, z), or -1 off the grid.
template <class R>
int CellAt(const WaveField<R>& f, R x, R z) {
  const R half = FromInt<R>(f.n) * Lit<R>(0.5);
  const R fi = (x - f.centre.x) / f.cell + half, fj = (z - f.centre.z) / f.cell + half;
  if (!(fi >= R()) || !(fj >= R()) || !(fi < FromInt<R>(f.n)) || !(fj < FromInt<R>(f.n))) return -1;
  const int i = FloorInt(fi), j = FloorInt(fj);
  if (i >= f.n || j >= f.n) return -1;
  return j * f.n + i;
}

/// The centre of cell (i, j) relative to the grid's centre, cm.
template <class R>
R CellOffset(const WaveField<R>& f, int i) {
  return f.cell * FromRatio<R>(2 * i + 1 - f.n, 2);
}

/// Takes `units` in all from the wet cells' values of `a` (a negative amount adds), as
/// evenly as integers allow: a change elsewhere then leaves their sum as it was.
template <class R>
void TakeEvenly(const WaveField<R>& f, int32_t* a, int64_t units) {
  if (units == 0 || f.wet_count == 0) return;
  const int cells = f.n * f.n;
  const int64_t each = units / f.wet_count;
  int64_t rest = units - each * f.wet_count;  // |rest| < wet_count, same sign as units
  for (int c = 0; c < cells; ++c) {
    if (!f.wet[c]) continue;
    int64_t take = each;
    if (rest > 0) take += 1, --rest;
    if (rest < 0) take -= 1, ++rest;
    a[c] = ClampUnits(a[c] - take);
  }
}

/// TakeEvenly for the displacements.
template <class R>
void Rebalance(WaveField<R>& f, int64_t units) {
  TakeEvenly(f, f.u, units);
}

}  // namespace waves_detail
}  // namespace shizuku
