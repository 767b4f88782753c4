// What the dye grids' code shares (dye_field.cpp, phase_dyes.cpp, transfer.cpp): private to
// core/src.
#pragma once

#include <cstdint>

#include "shizuku/dye_field.h"
#include "world_phases.h"

namespace shizuku {

/// The scene's dye_grid and dye_layers, within the build's limits.
int DyeGrid(const SceneDesc& d);
int DyeLayers(const SceneDesc& d);

/// Bytes of one container's grid, and of the scratch all grids share.
template <class R>
size_t DyeField_Bytes(const SceneDesc& d, int count);
template <class R>
size_t DyeField_ScratchBytes(const SceneDesc& d, int count);

/// Every cell of the grid at the mean of these amounts in this volume.
template <class R>
void DyeField_Fill(DyeField<R>& f, const int64_t* amounts, int64_t volume_ul);

/// The arithmetic of concentrations: C, what they are computed in (float, double, or in
/// Q16.16 worlds an int64 of 2^-30 units), loaded from and saved to the grid's store, and
/// multiplied or divided only by weights in R (Q16.16: products stay below 2^60 while a
/// concentration is below 2^13 and a weight below 2^26, as every use here keeps them).
template <class R>
struct DyeMath {
  using C = R;
  using S = R;
  static C Load(S s) { return s; }
  static S Save(C c) { return c; }
  static C Mul(C c, R w) { return c * w; }
  static C Div(C c, R w) { return c / w; }
  static C One() { return FromInt<R>(1); }
  static C Zero() { return R(); }
  static C Ratio(int64_t a, int64_t b) { return FromRatio<R>(a, b); }
  /// floor(c x ul) for a concentration c in [0, 1].
  static int64_t Part(C c, int64_t ul) {
    const double v = ToDouble(c) * static_cast<double>(ul);
    return v <= 0 ? 0 : static_cast<int64_t>(v);
  }
  static double ToReal(C c) { return ToDouble(c); }
  static C Abs(C c) { return c < C() ? -c : c; }
  /// a / b as a weight (b > 0).
  static R Scale(C a, C b) { return a / b; }
  /// A product of two concentrations (or a concentration and a weight in C).
  static C Mul2(C a, C b) { return a * b; }
  /// min(most, num / (a b)) for positive lengths a, b (most when either is 0).
  static C Alpha(R num, R a, R b, C most) {
    return a > R() && b > R() ? Min(most, num / a / b) : most;
  }
  /// a / den for 0 <= a <= den, den >= 1.
  static C Weight(C a, C den) { return a / den; }
  /// 1 / t for a concentration t in (0, 2].
  static C Inverse(C t) { return FromInt<R>(1) / t; }
};
template <>
struct DyeMath<Fixed> {
  using C = int64_t;
  using S = DyeQ30;
  static constexpr int kBits = 30;
  static C Load(S s) { return s.raw; }
  static S Save(C c) { return DyeQ30{static_cast<int32_t>(c)}; }
  // Rounded to nearest: a floor's bias eats a slow diffusion's far tails.
  static C Mul(C c, Fixed w) { return (c * w.raw() + (C{1} << 15)) >> 16; }
  static C Div(C c, Fixed w) { return w.raw() > 0 ? (c << 16) / w.raw() : c; }
  static C One() { return C{1} << kBits; }
  static C Zero() { return 0; }
  static C Ratio(int64_t a, int64_t b) { return b > 0 ? (a << kBits) / b : 0; }
  static int64_t Part(C c, int64_t ul) { return c <= 0 ? 0 : (c * ul) >> kBits; }
  static double ToReal(C c) { return static_cast<double>(c) / static_cast<double>(One()); }
  static C Abs(C c) { return c < 0 ? -c : c; }
  static Fixed Scale(C a, C b) { return FromRatio<Fixed>(a, b); }
  // Q2.30 x Q2.30 (a below 2^31, b at most 2^30: below 2^61).
  static C Mul2(C a, C b) { return (a * b + (C{1} << (kBits - 1))) >> kBits; }
  // num (Q16.16, below 2^23) over a b (Q16.16 each, formed in 64 bits): Q30, at most most.
  static C Alpha(Fixed num, Fixed a, Fixed b, C most) {
    const int64_t ab = (int64_t{a.raw()} * b.raw()) >> 16;
    if (ab <= 0) return most;
    const C q = (int64_t{num.raw()} << kBits) / ab;
    return q < most ? q : most;
  }
  // a (below 2^41) over den (at least 2^30), to 2^-30 within 2^-20 of den's precision.
  static C Weight(C a, C den) { return (a << 20) / (den >> 10); }
  // 1 / t in Q2.30 for t in (0, 2^31]: 2^60 / t.
  static C Inverse(C t) { return t > 0 ? (C{1} << 60) / t : One(); }
};

/// A concentration amount / volume in [0, 1] (0 for no volume).
template <class R>
typename DyeMath<R>::C DyeField_Mean(int64_t amount, int64_t volume) {
  using M = DyeMath<R>;
  if (volume <= 0 || amount <= 0) return M::Zero();
  if (amount >= volume) return M::One();
  return M::Ratio(amount, volume);
}

/// floor(share x ul) for a weight in [0, 1] of R.
template <class R>
int64_t DyeField_Part(R w, int64_t ul) {
  const double v = ToDouble(w) * static_cast<double>(ul);
  return v <= 0 ? 0 : static_cast<int64_t>(v);
}
template <>
inline int64_t DyeField_Part<Fixed>(Fixed w, int64_t ul) {
  return w.raw() <= 0 ? 0 : (int64_t{w.raw()} * ul) >> 16;
}

}  // namespace shizuku
