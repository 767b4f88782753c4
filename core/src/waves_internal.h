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

/// v / 2^kShift rounded half away from zero, without a branch on v's sign (the sub-step's
/// inner loops run on wave data whose signs no branch predictor can guess): for v < 0,
/// -floor((-v + half) / 2^s) = floor((v + half - 1) / 2^s), and v >> 31 is that -1.
template <int kShift>
inline int32_t RoundShift32(int32_t v) {
  return (v + (int32_t{1} << (kShift - 1)) + (v >> 31)) >> kShift;
}

/// Fluxes carry 4 bits more than displacements (2^-24 cm): a sub-step moves a flux's value
/// rounded to whole displacement units, and the fraction stays in the flux, so that the
/// smallest Courant numbers (a shallow tray at 240 Hz: k = 0.005) still move micrometre waves.
constexpr int kFluxFineBits = 4;
/// A flux's displacement per sub-step, in displacement units (rounded half away from zero).
inline int32_t FluxMoves(int32_t q) {
  static_assert(kFluxFineBits > 0, "fluxes carry fine bits");
  return RoundShift32<kFluxFineBits>(q);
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

/// tanh(i / 32) for i = 0..192 (x up to 6), Q16, rounded (generated with Python's math.tanh).
constexpr int32_t kTanhQ16[193] = {
    0,     2047,  4091,  6126,  8150,  10157, 12146, 14112, 16051, 17961, 19838, 21681, 23485,
    25250, 26973, 28652, 30285, 31873, 33412, 34904, 36346, 37740, 39084, 40379, 41625, 42823,
    43972, 45075, 46131, 47142, 48108, 49031, 49912, 50752, 51552, 52314, 53038, 53727, 54382,
    55003, 55593, 56152, 56683, 57185, 57660, 58110, 58536, 58939, 59320, 59680, 60019, 60340,
    60643, 60929, 61199, 61454, 61694, 61920, 62134, 62335, 62524, 62703, 62871, 63029, 63179,
    63319, 63451, 63576, 63693, 63803, 63907, 64004, 64096, 64182, 64263, 64340, 64412, 64479,
    64543, 64603, 64659, 64712, 64761, 64808, 64852, 64893, 64932, 64968, 65003, 65035, 65065,
    65093, 65120, 65145, 65169, 65191, 65212, 65231, 65250, 65267, 65283, 65299, 65313, 65327,
    65339, 65351, 65362, 65373, 65383, 65392, 65401, 65409, 65417, 65424, 65431, 65437, 65443,
    65449, 65454, 65459, 65464, 65468, 65472, 65476, 65480, 65483, 65486, 65489, 65492, 65495,
    65497, 65500, 65502, 65504, 65506, 65508, 65509, 65511, 65512, 65514, 65515, 65516, 65518,
    65519, 65520, 65521, 65522, 65523, 65523, 65524, 65525, 65526, 65526, 65527, 65527, 65528,
    65528, 65529, 65529, 65530, 65530, 65530, 65531, 65531, 65531, 65532, 65532, 65532, 65532,
    65533, 65533, 65533, 65533, 65533, 65534, 65534, 65534, 65534, 65534, 65534, 65534, 65534,
    65534, 65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535,
};

/// tanh(x) for x >= 0 in any scalar type, deterministic in Q16.16: the table above,
/// interpolated linearly (at most 1e-4 off, 4e-6 relative near 0; a wave's speed goes as its
/// square root), and 1 from x = 6 (tanh 6 = 1 - 1.2e-5). A table look-up: RefreshSurface
/// takes one for every wet cell whenever a container turns.
template <class R>
R Tanh(R x) {
  if (!(x > R())) return R();
  if (!(x < FromInt<R>(6))) return FromInt<R>(1);
  const R s = x * FromInt<R>(32);
  int i = static_cast<int>(s);  // s >= 0: truncation is the floor
  if (i > 191) i = 191;
  const R t = s - FromInt<R>(i);
  const R a = static_cast<R>(kTanhQ16[i]) * R(1.0 / 65536);
  const R b = static_cast<R>(kTanhQ16[i + 1]) * R(1.0 / 65536);
  return a + (b - a) * t;
}
/// The same in integers: x and tanh x in Q16.
inline int32_t TanhQ16(int64_t x) {
  if (x <= 0) return 0;
  if (x >= 6 * 65536) return 65536;
  const int32_t s = static_cast<int32_t>(x) * 32;  // Q16 of x * 32, below 192 * 2^16 < 2^24
  const int i = s >> 16;
  const int64_t t = s & 0xFFFF;
  const int32_t a = kTanhQ16[i], b = kTanhQ16[i + 1];
  return a + static_cast<int32_t>(((b - a) * t + 0x8000) >> 16);
}
template <>
inline Fixed Tanh<Fixed>(Fixed x) {
  return Fixed::FromRaw(TanhQ16(x.raw()));
}

/// A non-negative factor as Q16 in 64 bits, rounded, saturated at 2^33 (8.6e9 x 2^-16:
/// 131072); negative gives 0.
template <class R>
int64_t ToQ16Wide(R k) {
  const R s = k * FromInt<R>(65536);
  if (!(s > R())) return 0;
  if (!(s < R(8589934592.0))) return int64_t{1} << 33;
  return static_cast<int64_t>(s + R(0.5));
}
template <>
inline int64_t ToQ16Wide<Fixed>(Fixed k) {
  return k.raw() < 0 ? 0 : k.raw();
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

/// Brings the wet cells' displacements back to a zero sum after a clamp to +-kUnitLimit cut
/// some: taken evenly, again while a cell at the limit could not give its share (each pass
/// leaves less: some cell always has room on the side the sum needs).
template <class R>
void KeepZeroSum(WaveField<R>& f) {
  const int cells = f.n * f.n;
  for (int pass = 0; pass < 64; ++pass) {
    int64_t sum = 0;
    for (int c = 0; c < cells; ++c) sum += f.wet[c] ? f.u[c] : 0;
    if (sum == 0) return;
    TakeEvenly(f, f.u, sum);
  }
}

}  // namespace waves_detail
}  // namespace shizuku
