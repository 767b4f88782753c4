// Container capacities from a scene's exact dimensions, in integers: 128-bit products
// without __int128 (32-bit ARM has none), so every machine refuses the same scenes.
#include "scene_reader.h"

namespace shizuku {
namespace scene_detail {
namespace {

// ---- 128-bit products for container capacities (no __int128: 32-bit ARM has none) ------

struct U128 {
  uint64_t hi, lo;
};

U128 Mul64(uint64_t a, uint64_t b) {
  const uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  return U128{p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & 0xFFFFFFFFu)};
}

U128 Add(U128 a, U128 b) {
  const uint64_t lo = a.lo + b.lo;
  return U128{a.hi + b.hi + (lo < a.lo ? 1u : 0u), lo};
}

/// a x m, when the product fits 128 bits.
U128 Mul(U128 a, uint64_t m) {
  U128 r = Mul64(a.lo, m);
  r.hi += a.hi * m;
  return r;
}

/// floor(a / d) by shift and subtract; needs a.hi < d (the quotient fits 64 bits).
uint64_t Div(U128 a, uint64_t d) {
  uint64_t r = a.hi;
  uint64_t q = 0;
  for (int bit = 63; bit >= 0; --bit) {
    const bool carry = (r >> 63) != 0;
    r = (r << 1) | ((a.lo >> bit) & 1u);
    q <<= 1;
    if (carry || r >= d) {
      r -= d;
      q |= 1u;
    }
  }
  return q;
}

}  // namespace

/// Upright inner capacity of a container, in µL, exact to the µL (pi = 103993/33102, whose
/// relative error is 2e-10). Dimensions must already be checked (positive, <= 200 cm).
int64_t InnerCapacityUl(const ContainerDesc& c) {
  // Lengths are Dec (cm x 10^6), so a product of three is in 10^-18 cm^3 = 10^-15 µL.
  constexpr uint64_t kScaleA = 1000000000000u;  // 10^12, then 10^3 x the rest
  if (c.shape == Shape::kBox) {
    const U128 v =
        Mul(Mul64(static_cast<uint64_t>(c.size.x.e6), static_cast<uint64_t>(c.size.y.e6)),
            static_cast<uint64_t>(c.size.z.e6));
    return static_cast<int64_t>((Div(v, kScaleA) + 500u) / 1000u);
  }
  // A solid of revolution is a stack of frustums: pi/3 x sum dz (r1^2 + r1 r2 + r2^2).
  Dec z[kMaxProfilePoints], r[kMaxProfilePoints];
  int n = 2;
  z[0].e6 = 0;
  if (c.shape == Shape::kProfile) {
    n = c.profile_count;
    for (int i = 0; i < n; ++i) {
      z[i] = c.profile_z[i];
      r[i] = c.profile_r[i];
    }
  } else {
    z[1] = c.height;
    r[0] = c.shape == Shape::kCylinder ? c.radius : c.radius_bottom;
    r[1] = c.shape == Shape::kCylinder ? c.radius : c.radius_top;
  }
  U128 sum{0, 0};
  for (int i = 1; i < n; ++i) {
    const uint64_t r1 = static_cast<uint64_t>(r[i - 1].e6), r2 = static_cast<uint64_t>(r[i].e6);
    const uint64_t dz = static_cast<uint64_t>(z[i].e6 - z[i - 1].e6);
    sum = Add(sum, Mul64(r1 * r1 + r1 * r2 + r2 * r2, dz));
  }
  constexpr uint64_t kPiNum = 103993u, kPiDen = 33102u;
  constexpr uint64_t kRest = kPiDen * 3u * 1000u;
  return static_cast<int64_t>((Div(Mul(sum, kPiNum), kScaleA) + kRest / 2u) / kRest);
}

}  // namespace scene_detail
}  // namespace shizuku
