// The surface waves' sub-step (phase_waves.cpp): the integer kernel that every awake
// surface runs a few times a step, kept apart so that its loops stay plain passes over the
// arrays. Private to core/src.
#pragma once

#include "waves_internal.h"

namespace shizuku {
namespace waves_detail {

// |slope| between neighbouring cells at most 2^26 units (64 cm): a steeper step is no wave,
// and the bound keeps Flux's products within 32 bits.
constexpr int32_t kSlopeLimit = int32_t{1} << 26;
// The damping's share of a flux per sub-step at most 1/2 (Q16), for the same reason.
constexpr int32_t kMostLost = 32767;

// A face's flux after one sub-step: q less its damped share (q lost / 2^16), plus slope x k
// (k Q16) in flux units (2^kFluxFineBits finer than displacements), each rounded half away
// from zero (a rounding biased one way feeds the waves: half up made them grow at rest),
// within +-kUnitLimit. In 32-bit integers only, so that the loops below vectorise (NEON,
// SSE): each product is split into 16-bit halves, whose partial products fit (k < 2^15 as
// the Courant bound keeps it, lost < 2^15, |slope| <= 2^26, |q| <= 2^29), and the sums are
// the exact products' roundings.
inline int32_t Flux(int32_t q, int32_t slope, int32_t k, int32_t lost) {
  constexpr int kShift = 16 - kFluxFineBits;
  slope = slope < -kSlopeLimit ? -kSlopeLimit : slope > kSlopeLimit ? kSlopeLimit : slope;
  const int32_t sh = slope >> 16, sl = slope & 0xFFFF;
  const int32_t add =
      sh * k * (1 << kFluxFineBits) + ((sl * k + (1 << (kShift - 1)) - (slope < 0)) >> kShift);
  const int32_t qh = q >> 16, ql = q & 0xFFFF;
  const int32_t damp = qh * lost + ((ql * lost + 32768 - (q < 0)) >> 16);
  const int32_t v = q - damp + add;
  const int32_t most = static_cast<int32_t>(kUnitLimit);
  return v < -most ? -most : v > most ? most : v;
}

// One sub-step over the wet rows, as flat passes over the arrays (which the compiler
// vectorises: a wet row's dry cells and the face from a row's last cell to the next row's
// first are closed faces, k 0, whose fluxes stay 0). First every face's flux from the slopes
// (less the vortex's surface `ref` when kRef, and the acceleration's tilt ox, oz), from the
// displacements before the sub-step; then every cell takes what its four faces bring. A
// face's flux moves the same units out of one cell and into the other, so the sum is kept
// exactly. Integers only and no branch on the data. When kLast, returns whether any |flux|
// is more than one unit and sets `lo`, `hi` to the lowest and highest wet displacement
// (less ref).
// `clamped` gains a set bit when a cell's displacement met +-kUnitLimit (512 cm, a violent
// tilt's slosh under strong gravity): what the clamp cut is then no longer in the sum, and
// the caller puts it back (KeepZeroSum).
template <bool kRef, bool kLast, class R>
bool SubStep(WaveField<R>& f, int32_t ox, int32_t oz, int32_t lost, int32_t* lo, int32_t* hi,
             uint32_t* clamped) {
  const int n = f.n;
  int32_t* __restrict u = f.u;
  int32_t* __restrict qx = f.qx;
  int32_t* __restrict qz = f.qz;
  const int32_t* __restrict kx = f.kx;
  const int32_t* __restrict kz = f.kz;
  const int32_t* __restrict ref = f.ref;
  constexpr int kFine = kFluxFineBits;
  const int first = f.first_row * n, end = (f.last_row + 1) * n;  // the wet rows' cells
  uint32_t moving = 0;
  // +x faces of every cell but the grid's last (its own has none: k 0).
  for (int k = first; k < end - 1; ++k) {
    const int32_t slope = kRef ? (u[k] - ref[k]) - (u[k + 1] - ref[k + 1]) : u[k] - u[k + 1];
    qx[k] = Flux(qx[k], slope - ox, kx[k], lost);
    if (kLast) moving |= static_cast<uint32_t>(qx[k] + (1 << kFine)) > (2u << kFine);
  }
  // +z faces of every row but the grid's last.
  const int z_end = end < n * (n - 1) ? end : n * (n - 1);
  for (int k = first; k < z_end; ++k) {
    const int32_t slope = kRef ? (u[k] - ref[k]) - (u[k + n] - ref[k + n]) : u[k] - u[k + n];
    qz[k] = Flux(qz[k], slope - oz, kz[k], lost);
    if (kLast) moving |= static_cast<uint32_t>(qz[k] + (1 << kFine)) > (2u << kFine);
  }
  // The bodies' bumps are put back before the fluxes move anything.
  uint32_t cut = 0;
  const int32_t most = static_cast<int32_t>(kUnitLimit);
  for (int b = 0; b < f.bumps; ++b) {
    const int64_t v = int64_t{u[f.bump_cell[b]]} + f.bump_units[b];
    cut |= static_cast<uint32_t>(v < -most) | static_cast<uint32_t>(v > most);
    u[f.bump_cell[b]] = ClampUnits(v);
  }
  // Each cell: in through its -x face qx[k - 1] and its -z face qz[k - n], out through its
  // own. Cell 0 has neither of the first two, the grid's first row no -z faces.
  int k = first;
  if (k == 0) {
    const int64_t v0 = int64_t{u[0]} - FluxMoves(qx[0]) - FluxMoves(qz[0]);
    cut |= static_cast<uint32_t>(v0 < -most) | static_cast<uint32_t>(v0 > most);
    u[0] = ClampUnits(v0);
    for (k = 1; k < n && k < end; ++k) {
      const int32_t v = u[k] + FluxMoves(qx[k - 1]) - FluxMoves(qx[k]) - FluxMoves(qz[k]);
      const int32_t c = v < -most ? -most : v > most ? most : v;
      cut |= static_cast<uint32_t>(v ^ c);  // not 0 where it was clamped
      u[k] = c;
    }
  }
  for (; k < end; ++k) {
    const int32_t v =
        u[k] + FluxMoves(qx[k - 1]) - FluxMoves(qx[k]) + FluxMoves(qz[k - n]) - FluxMoves(qz[k]);
    const int32_t c = v < -most ? -most : v > most ? most : v;
    cut |= static_cast<uint32_t>(v ^ c);  // not 0 where it was clamped
    u[k] = c;
  }
  *clamped |= cut;
  if (kLast) {
    int32_t a = INT32_MAX, b = INT32_MIN;
    for (int c = first; c < end; ++c) {
      const int32_t l = kRef ? u[c] - ref[c] : u[c];
      const int32_t v = f.wet[c] ? l : a;
      a = v < a ? v : a;
      const int32_t w = f.wet[c] ? l : b;
      b = w > b ? w : b;
    }
    *lo = a, *hi = b;
  }
  return moving != 0;
}

}  // namespace waves_detail
}  // namespace shizuku
