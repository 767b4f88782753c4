// Container geometry: see container.h for the method; docs/accuracy.md for its errors.
//
// Notation (local frame, the container's axis is y). With u the world's up direction,
// s = |(u.x, u.z)| (the sine of the tilt) and c = u.y (its cosine), a point at height y on
// the axis and at distance t from it along the uphill horizontal direction e = (u.x, u.z)/s
// is s t + c y above C. The slice of a frustum at height y is a disc of radius r(y); the
// plane dot(p, u) = H cuts it along the chord t = d/s, d = H - c y, and the slice's area
// below the plane is r² a(x) with x = d/(s r) and a(x) = φ - sin φ cos φ, φ = acos(-x) (the
// normalised circular segment: 0 at x = -1, π at x = 1).
#include "shizuku/container.h"

#include <cstdint>

#include "shizuku/angle.h"
#include "shizuku/fixed.h"

namespace shizuku {
namespace {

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
inline float SatAdd(float a, float b) {
  return a + b;
}
inline double SatAdd(double a, double b) {
  return a + b;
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

uint64_t Magnitude(int32_t raw) {
  return raw < 0 ? uint64_t{0} - static_cast<uint64_t>(int64_t{raw}) : static_cast<uint64_t>(raw);
}
Fixed SignedSaturate(uint64_t magnitude, bool negative) {
  if (magnitude > uint64_t{INT32_MAX}) return negative ? Fixed::Min() : Fixed::Max();
  const int32_t m = static_cast<int32_t>(magnitude);
  return Fixed::FromRaw(negative ? -m : m);
}

Fixed Mul3(Fixed a, Fixed b, Fixed c) {
  const bool negative = (a.raw() < 0) != (b.raw() < 0) ? c.raw() >= 0 : c.raw() < 0;
  // |a b| < 2^62 in Q32; times |c| < 2^32 in Q16 gives Q48, rounded back to Q16: split the
  // first product into 32-bit halves so that no partial product exceeds 2^63.
  const uint64_t p = Magnitude(a.raw()) * Magnitude(b.raw());
  const uint64_t mc = Magnitude(c.raw());
  const uint64_t q = (p >> 32) * mc + (((p & 0xffffffffu) * mc + (uint64_t{1} << 31)) >> 32);
  return SignedSaturate(q, negative && q != 0);
}
Fixed MulDiv(Fixed a, Fixed b, Fixed c) {
  if (c.raw() == 0) return Fixed();
  const int64_t p = int64_t{a.raw()} * b.raw();  // Q32, |p| <= 2^62
  return Fixed::Saturate(Fixed::DivRound(p, c.raw()));
}
inline Fixed SatAdd(Fixed a, Fixed b) {
  return Fixed_SatAdd(a, b);
}
inline Fixed SatDiv(Fixed a, Fixed b) {
  return b.raw() == 0 ? Fixed() : Fixed_SatDiv(a, b);
}
Fixed ScaleVolume(Fixed v, int shift) {
  return Fixed::Saturate(int64_t{v.raw()} * (int64_t{1} << (3 * shift)));
}
Fixed MulQ30(Fixed v, uint32_t q) {
  return Fixed::FromRaw(static_cast<int32_t>((int64_t{v.raw()} * q + (int64_t{1} << 29)) >> 30));
}
Fixed SqrtOneMinusSquare(Fixed x) {
  // The exact Q32 product (1 - x)(1 + x), so that a chord near the disc's edge keeps its
  // precision.
  const int64_t r = x.raw() > 65536 ? 65536 : x.raw() < -65536 ? -65536 : x.raw();
  return Fixed::FromRaw(
      static_cast<int32_t>(Isqrt64(static_cast<uint64_t>((65536 - r) * (65536 + r)))));
}
template <>
Fixed TurnToRadians<Fixed>(uint32_t turn) {
  // turn * 2π / 2^32 in Q16.16: 2π 2^24 = 105414357.45 (relative error 4e-9).
  return Fixed::FromRaw(
      static_cast<int32_t>((int64_t{turn} * INT64_C(105414357) + (INT64_C(1) << 39)) >> 40));
}

// ---- Gauss-Legendre rules -----------------------------------------------------------------

struct GaussRule {
  double t[kContainerMaxNodes];  // nodes on [0, 1]
  double w[kContainerMaxNodes];  // weights, summing to 1
};
constexpr GaussRule kGauss[kContainerMaxNodes + 1] = {
    {{}, {}},
    {{0.5}, {1.0}},
    {{0.21132486540518712, 0.78867513459481288}, {0.5, 0.5}},
    {{0.11270166537925831, 0.5, 0.88729833462074169},
     {0.27777777777777778, 0.44444444444444444, 0.27777777777777778}},
    {{0.069431844202973712, 0.33000947820757187, 0.66999052179242813, 0.93056815579702629},
     {0.17392742256872693, 0.32607257743127307, 0.32607257743127307, 0.17392742256872693}},
    {{0.046910077030668004, 0.23076534494715845, 0.5, 0.76923465505284155, 0.953089922969332},
     {0.11846344252809454, 0.23931433524968323, 0.28444444444444444, 0.23931433524968323,
      0.11846344252809454}},
    {{0.033765242898423986, 0.16939530676686774, 0.38069040695840155, 0.61930959304159845,
      0.83060469323313226, 0.96623475710157601},
     {0.085662246189585173, 0.1803807865240693, 0.23395696728634552, 0.23395696728634552,
      0.1803807865240693, 0.085662246189585173}},
    {{0.025446043828620738, 0.12923440720030278, 0.29707742431130142, 0.5, 0.70292257568869858,
      0.87076559279969722, 0.97455395617137926},
     {0.064742483084434847, 0.13985269574463833, 0.19091502525255947, 0.20897959183673469,
      0.19091502525255947, 0.13985269574463833, 0.064742483084434847}},
    {{0.019855071751231884, 0.10166676129318663, 0.23723379504183551, 0.4082826787521751,
      0.5917173212478249, 0.76276620495816449, 0.89833323870681337, 0.98014492824876812},
     {0.05061426814518813, 0.11119051722668724, 0.15685332293894364, 0.18134189168918099,
      0.18134189168918099, 0.15685332293894364, 0.11119051722668724, 0.05061426814518813}},
};

// Where the integrand of a cut cone behaves like (y - y*)^(3/2) (the chord leaves the disc
// at an end y* of the interval), the node positions are pulled towards that end: y = y* + L τ²
// (one end) or the smoothstep 3τ² - 2τ³ (both ends). The integrand becomes smooth in τ and
// the rule converges quickly again.
enum Ends { kPlainEnds = 0, kSingularLow = 1, kSingularHigh = 2, kSingularBoth = 3 };

struct NodeTable {
  uint32_t f[4][kContainerMaxNodes + 1][kContainerMaxNodes];  // node positions, Q2.30 in [0, 1]
  uint32_t w[4][kContainerMaxNodes + 1][kContainerMaxNodes];  // weights, Q2.30, sum 2^30
};

constexpr uint32_t RoundQ30(double v) {
  return static_cast<uint32_t>(v * 1073741824.0 + 0.5);
}

constexpr NodeTable MakeNodeTable() {
  NodeTable table{};
  for (int e = 0; e < 4; ++e) {
    for (int n = 1; n <= kContainerMaxNodes; ++n) {
      int64_t sum = 0;
      int largest = 0;
      for (int i = 0; i < n; ++i) {
        const double t = kGauss[n].t[i], w = kGauss[n].w[i];
        double f = t, dw = w;
        if (e == kSingularLow) f = t * t, dw = 2.0 * t * w;
        if (e == kSingularHigh) f = 1.0 - (1.0 - t) * (1.0 - t), dw = 2.0 * (1.0 - t) * w;
        if (e == kSingularBoth) f = t * t * (3.0 - 2.0 * t), dw = 6.0 * t * (1.0 - t) * w;
        table.f[e][n][i] = RoundQ30(f);
        table.w[e][n][i] = RoundQ30(dw);
        sum += table.w[e][n][i];
        if (table.w[e][n][i] > table.w[e][n][largest]) largest = i;
      }
      // The weights sum to exactly one, so that a constant integrand is integrated exactly.
      table.w[e][n][largest] =
          static_cast<uint32_t>(int64_t{table.w[e][n][largest]} + (int64_t{1} << 30) - sum);
    }
  }
  return table;
}
constexpr NodeTable kNodes = MakeNodeTable();

int ClampNodes(int nodes) {
  return nodes < kContainerMinNodes   ? kContainerMinNodes
         : nodes > kContainerMaxNodes ? kContainerMaxNodes
                                      : nodes;
}

// ---- Circular segments ---------------------------------------------------------------------

constexpr uint32_t kTurnOneRadian = 683565276u;  // 2^32 / 2π
constexpr uint32_t kTurnHalf = 1u << 31;

/// w (φ - sin φ cos φ) for φ < 1 from its series, so that a small segment keeps its
/// relative precision: 2/3 φ³ - 2/15 φ⁵ + 4/315 φ⁷ - 2/2835 φ⁹ + 4/155925 φ¹¹ - 4/6081075 φ¹³.
template <class R>
R SmallSegment(R w, R phi) {
  const R p = phi * phi;
  R poly = Lit<R>(-4.0 / 6081075.0);
  poly = poly * p + Lit<R>(4.0 / 155925.0);
  poly = poly * p + Lit<R>(-2.0 / 2835.0);
  poly = poly * p + Lit<R>(4.0 / 315.0);
  poly = poly * p + Lit<R>(-2.0 / 15.0);
  poly = poly * p + Lit<R>(2.0 / 3.0);
  return Mul3(Mul3(w, phi, phi), phi, poly);
}

/// w a(φ) for φ = turn in [0, half turn], with sin φ and cos φ given.
template <class R>
R WeightedSegment(R w, uint32_t turn, R sin_phi, R cos_phi) {
  if (turn < kTurnOneRadian) return SmallSegment(w, TurnToRadians<R>(turn));
  if (turn > kTurnHalf - kTurnOneRadian) {
    return w * Pi<R>() - SmallSegment(w, TurnToRadians<R>(kTurnHalf - turn));
  }
  return w * TurnToRadians<R>(turn) - Mul3(w, sin_phi, cos_phi);
}

/// The chord at x = d/(s r) in [-1, 1]: its angle φ = acos(-x) (as a turn) and sin φ.
template <class R>
struct Chord {
  R x, sin_phi;
  uint32_t turn;
};
template <class R>
Chord<R> ChordAt(R x) {
  const R sn = SqrtOneMinusSquare(x);
  return {x, sn, Atan2(sn, -x).turn};
}
/// x = d / sr clamped to [-1, 1] (never divides when the chord is outside the disc).
template <class R>
R ChordPosition(R d, R sr) {
  if (!(d < sr)) return One<R>();
  if (!(d > -sr)) return -One<R>();
  return Clamp(d / sr, -One<R>(), One<R>());
}

// ---- One frustum cut by a plane ------------------------------------------------------------

template <class R>
struct Plane {
  R s, c, H;  // dot(p, u) = s t + c y; the cut keeps s t + c y <= H
};

/// π ∫ r² dy over a frustum of length L and end radii ra, rb.
template <class R>
R FullFrustum(R L, R ra, R rb) {
  if (ra == rb) return Mul3(L, ra, ra) * Pi<R>();
  const R sum = Mul3(L, ra, ra) + Mul3(L, ra, rb) + Mul3(L, rb, rb);
  return MulDiv(sum, Pi<R>(), FromInt<R>(3));
}

/// The part of a frustum whose slices are cut by the chord, y in [ya, yb], radius ra..rb;
/// xa, xb: the chord's x at the ends; singular_a/b: the chord leaves the disc at that end.
/// Adds the section's length-weighted chord sum (for the area) to *chord_sum when asked:
/// area = 2/s ∫ r sqrt(1 - x²) dy.
template <class R>
R CutPiece(R ya, R yb, R ra, R rb, R xa, R xb, bool singular_a, bool singular_b, const Plane<R>& pl,
           int nodes, R* chord_sum) {
  const R L = yb - ya;
  if (!(L > R())) return R();
  if (ra == rb) {
    // A cylinder: x is linear in y, so the mean of a over y is its mean over x.
    const R r = ra;
    const R P = Mul3(L, r, r);  // cm³ per unit of normalised area
    const R lo = Min(xa, xb), hi = Max(xa, xb), dx = hi - lo;
    if (dx >= Lit<R>(0.5)) {
      // Exact: ∫ a dx = g(x) = sin φ - φ cos φ - sin³φ / 3 (= s1 + x φ - s1³/3).
      const Chord<R> ch = ChordAt(hi), cl = ChordAt(lo);
      const R ph = TurnToRadians<R>(ch.turn), phl = TurnToRadians<R>(cl.turn);
      const R gh = ch.sin_phi + hi * ph - ch.sin_phi * ch.sin_phi * ch.sin_phi / 3;
      const R gl = cl.sin_phi + lo * phl - cl.sin_phi * cl.sin_phi * cl.sin_phi / 3;
      if (chord_sum) {
        // ∫ 2 sqrt(1 - x²) dx = a(x) = φ + x sin φ.
        const R ah = ph + hi * ch.sin_phi, al = phl + lo * cl.sin_phi;
        *chord_sum = SatAdd(*chord_sum, MulDiv(L * r, ah - al, dx * 2));
      }
      return MulDiv(P, gh - gl, dx);
    }
    // The chord moves little along the axis (tilt near 90°, or a cut near the disc's edge):
    // integrate over the chord angle, where the integrand a(φ) sin φ is an entire function.
    // mean_y a = ∫ a(φ) sin φ dφ / ∫ sin φ dφ, both with the same rule.
    const uint32_t ta = ChordAt(xa).turn, tb = ChordAt(xb).turn;
    const uint32_t t0 = ta < tb ? ta : tb, span = ta < tb ? tb - ta : ta - tb;
    const int n = nodes;
    uint32_t turn[kContainerMaxNodes];
    R q[kContainerMaxNodes], sn[kContainerMaxNodes];
    R total = R();
    for (int i = 0; i < n; ++i) {
      turn[i] = t0 + static_cast<uint32_t>((uint64_t{span} * kNodes.f[kPlainEnds][n][i]) >> 30);
      sn[i] = Sin<R>(Angle{turn[i]});
      q[i] = MulQ30(sn[i], kNodes.w[kPlainEnds][n][i]);
      total += q[i];
    }
    if (!(total > R())) return t0 >= (1u << 30) ? P * Pi<R>() : R();  // φ = 0 or π only
    R v = R(), mean_sin = R();
    for (int i = 0; i < n; ++i) {
      v += WeightedSegment(MulDiv(P, q[i], total), turn[i], sn[i], Cos<R>(Angle{turn[i]}));
      mean_sin += MulDiv(q[i], sn[i], total);
    }
    if (chord_sum) *chord_sum = SatAdd(*chord_sum, L * r * mean_sin);
    return v;
  }
  const int n = nodes;
  R v = R();
  if (Abs(xb - xa) >= Lit<R>(1.0 / 16)) {
    // A cone frustum: x(y) is no longer linear, but the substitution that makes it linear
    // between the ends, y = ya + L (x_lin(φ) - xa) / (xb - xa) with x_lin = -cos φ, still
    // turns the (y - y*)^(3/2) behaviour where the chord leaves the disc (at an end, or just
    // beyond it) into a smooth integrand in φ. Jacobian ∝ sin φ; the weights are normalised,
    // so a constant integrand is exact.
    const uint32_t ta = ChordAt(xa).turn, tb = ChordAt(xb).turn;
    const R dx = xb - xa;
    R x[kContainerMaxNodes], r[kContainerMaxNodes], q[kContainerMaxNodes], total = R();
    for (int i = 0; i < n; ++i) {
      const uint32_t f = kNodes.f[kPlainEnds][n][i];
      const uint32_t t = tb >= ta ? ta + static_cast<uint32_t>((uint64_t{tb - ta} * f) >> 30)
                                  : ta - static_cast<uint32_t>((uint64_t{ta - tb} * f) >> 30);
      const R frac = Clamp((-Cos<R>(Angle{t}) - xa) / dx, R(), One<R>());
      r[i] = ra + (rb - ra) * frac;
      x[i] = ChordPosition(pl.H - pl.c * (ya + L * frac), pl.s * r[i]);
      q[i] = MulQ30(Sin<R>(Angle{t}), kNodes.w[kPlainEnds][n][i]);
      total += q[i];
    }
    if (!(total > R())) return R();
    for (int i = 0; i < n; ++i) {
      const Chord<R> ch = ChordAt(x[i]);
      v += WeightedSegment(MulDiv(Mul3(L, r[i], r[i]), q[i], total), ch.turn, ch.sin_phi, -x[i]);
      if (chord_sum) *chord_sum = SatAdd(*chord_sum, MulDiv(L * r[i], ch.sin_phi * q[i], total));
    }
    return v;
  }
  // Nearly constant x along the piece: Gauss-Legendre in y, nodes pulled towards the ends
  // where the chord leaves the disc.
  const int e = (singular_a ? kSingularLow : 0) | (singular_b ? kSingularHigh : 0);
  for (int i = 0; i < n; ++i) {
    const uint32_t f = kNodes.f[e][n][i], w = kNodes.w[e][n][i];
    const R y = ya + MulQ30(L, f);
    const R r = ra + MulQ30(rb - ra, f);
    const R x = ChordPosition(pl.H - pl.c * y, pl.s * r);
    const Chord<R> ch = ChordAt(x);
    v += WeightedSegment(MulQ30(Mul3(L, r, r), w), ch.turn, ch.sin_phi, -x);
    if (chord_sum) *chord_sum = SatAdd(*chord_sum, MulQ30(L * r * ch.sin_phi, w));
  }
  return v;
}

enum EndKind { kSegmentEnd, kFullCrossing, kEmptyCrossing };

/// Volume of the frustum y0..y1 (radii r0, r1) below the plane; adds its section area to
/// *area when asked.
template <class R>
R FrustumVolume(R y0, R y1, R r0, R r1, const Plane<R>& pl, int nodes, R* area) {
  const R L = y1 - y0;
  if (!(L > R())) return R();
  const R s = pl.s, c = pl.c, H = pl.H;
  // dm >= 0: the whole slice is below the plane; dp <= 0: the whole slice is above it.
  const R dm0 = H - c * y0 - s * r0, dm1 = H - c * y1 - s * r1;
  const R dp0 = H - c * y0 + s * r0, dp1 = H - c * y1 + s * r1;
  if (area && Abs(c) > s * 64 && Abs(c) > Lit<R>(0.5)) {
    // Nearly upright: the section is nearly the ellipse π r² / |c| at the axis' crossing
    // (only a slope hint for Newton's method).
    const R yc = H / c;
    if (!(yc < y0) && !(yc > y1)) {
      const R rc = r0 + MulDiv(r1 - r0, yc - y0, L);
      *area = SatAdd(*area, MulDiv(rc * Pi<R>(), rc, Abs(c)));
    }
    area = nullptr;
  }
  if (!(dm0 < R()) && !(dm1 < R())) return FullFrustum(L, r0, r1);
  if (!(dp0 > R()) && !(dp1 > R())) return R();
  // Cut the axis where dm and dp change sign (both are linear in y).
  R yk[4];
  EndKind kind[4];
  int k = 0;
  yk[k] = y0, kind[k++] = kSegmentEnd;
  if ((dm0 < R()) != (dm1 < R()) && dm0 != R() && dm1 != R()) {
    yk[k] = y0 + MulDiv(L, dm0, dm0 - dm1), kind[k++] = kFullCrossing;
  }
  if ((dp0 < R()) != (dp1 < R()) && dp0 != R() && dp1 != R()) {
    yk[k] = y0 + MulDiv(L, dp0, dp0 - dp1), kind[k++] = kEmptyCrossing;
    if (k == 3 && yk[2] < yk[1]) {
      const R ty = yk[1];
      yk[1] = yk[2], yk[2] = ty;
      const EndKind tk = kind[1];
      kind[1] = kind[2], kind[2] = tk;
    }
  }
  yk[k] = y1, kind[k++] = kSegmentEnd;
  R v = R(), chord_sum = R();
  for (int i = 0; i + 1 < k; ++i) {
    const R ya = yk[i], yb = yk[i + 1];
    if (!(yb > ya)) continue;
    const R ra = r0 + MulDiv(r1 - r0, ya - y0, L), rb = r0 + MulDiv(r1 - r0, yb - y0, L);
    const R ym = ya + (yb - ya) / 2, rm = (ra + rb) / 2;
    if (!(H - c * ym - s * rm < R())) {
      v = SatAdd(v, FullFrustum(yb - ya, ra, rb));
    } else if (H - c * ym + s * rm > R()) {
      const R xa = kind[i] == kFullCrossing    ? One<R>()
                   : kind[i] == kEmptyCrossing ? -One<R>()
                                               : ChordPosition(H - c * ya, s * ra);
      const R xb = kind[i + 1] == kFullCrossing    ? One<R>()
                   : kind[i + 1] == kEmptyCrossing ? -One<R>()
                                                   : ChordPosition(H - c * yb, s * rb);
      v = SatAdd(v, CutPiece(ya, yb, ra, rb, xa, xb, kind[i] != kSegmentEnd,
                             kind[i + 1] != kSegmentEnd, pl, nodes, area ? &chord_sum : nullptr));
    }
  }
  if (area && s > R()) *area = SatAdd(*area, SatDiv(chord_sum * 2, s));
  return v;
}

// ---- Whole shapes ---------------------------------------------------------------------------

template <class R>
struct Frame {
  Vec3<R> u;
  R s, c;
};
template <class R>
Frame<R> MakeFrame(Vec3<R> u) {
  return {u, Length(Vec3<R>{u.x, R(), u.z}), u.y};
}

template <class R>
R ProfileLowest(const ContainerProfile<R>& p, const Frame<R>& f) {
  R lo = f.c * p.y[0] - f.s * p.r[0];
  for (int i = 1; i < p.count; ++i) lo = Min(lo, f.c * p.y[i] - f.s * p.r[i]);
  return lo;
}
template <class R>
R ProfileHighest(const ContainerProfile<R>& p, const Frame<R>& f) {
  R hi = f.c * p.y[0] + f.s * p.r[0];
  for (int i = 1; i < p.count; ++i) hi = Max(hi, f.c * p.y[i] + f.s * p.r[i]);
  return hi;
}

/// Volume of a stack of frustums below H (lengths in the profile's own scale).
template <class R>
R ProfileVolume(const ContainerProfile<R>& p, const Frame<R>& f, R H, int nodes, R* area) {
  const R lo = ProfileLowest(p, f), hi = ProfileHighest(p, f);
  if (!(H > lo)) return R();
  // Above the highest point the plane leaves everything below: keep H in range so that
  // H - c y - s r cannot overflow.
  const bool above = !(H < hi);
  const Plane<R> pl{f.s, f.c, above ? hi : H};
  R v = R();
  for (int i = 0; i + 1 < p.count; ++i) {
    v = SatAdd(v, FrustumVolume(p.y[i], p.y[i + 1], p.r[i], p.r[i + 1], pl, nodes,
                                above ? nullptr : area));
  }
  return v;
}

/// The sum of three uniform variables on [0, w1], [0, w2], [0, w3] (w1 >= w2 >= w3), as the
/// volume e1 e2 e3 P(sum <= t) of a box below a plane: e the extents along the three axes in
/// that order, m = |u| along them (w = m e).
template <class R>
struct BoxAxes {
  R w[3], e[3], m[3];
  R total;  // e1 e2 e3
};

/// G(s) = e1 e2 e3 P(U1 + U2 <= s): piecewise quadratic; piece 0..4 between 0, w2, w1, w1 + w2.
template <class R>
R BoxPair(const BoxAxes<R>& b, int piece, R s) {
  switch (piece) {
    case 0:
      return R();
    case 1:
      return Mul3(b.e[2], s / b.m[0], s / b.m[1]) / 2;
    case 2:
      return Mul3(b.e[1], b.e[2], (s - b.w[1] / 2) / b.m[0]);
    case 3: {
      const R q = b.w[0] + b.w[1] - s;
      return b.total - Mul3(b.e[2], q / b.m[0], q / b.m[1]) / 2;
    }
    default:
      return b.total;
  }
}
template <class R>
int BoxPiece(const BoxAxes<R>& b, R s) {
  if (!(s > R())) return 0;
  if (!(s > b.w[1])) return 1;
  if (!(s > b.w[0])) return 2;
  if (s < b.w[0] + b.w[1]) return 3;
  return 4;
}
/// dG/ds (for the slope when w3 is about 0).
template <class R>
R BoxPairSlope(const BoxAxes<R>& b, R s) {
  switch (BoxPiece(b, s)) {
    case 1:
      return MulDiv(b.e[2], s / b.m[1], b.m[0]);
    case 2:
      return MulDiv(b.e[1], b.e[2], b.m[0]);
    case 3:
      return MulDiv(b.e[2], (b.w[0] + b.w[1] - s) / b.m[1], b.m[0]);
    default:
      return R();
  }
}

/// Volume of the box of half extents h centred at the origin below dot(p, u) = H.
template <class R>
R BoxVolume(Vec3<R> h, Vec3<R> u, R H, R* area) {
  BoxAxes<R> b;
  const R hs[3] = {h.x, h.y, h.z}, us[3] = {Abs(u.x), Abs(u.y), Abs(u.z)};
  for (int i = 0; i < 3; ++i) b.e[i] = hs[i] * 2, b.m[i] = us[i], b.w[i] = us[i] * b.e[i];
  // Sort by w, largest first.
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2 - i; ++j) {
      if (b.w[j] < b.w[j + 1]) {
        R t = b.w[j];
        b.w[j] = b.w[j + 1], b.w[j + 1] = t;
        t = b.e[j], b.e[j] = b.e[j + 1], b.e[j + 1] = t;
        t = b.m[j], b.m[j] = b.m[j + 1], b.m[j + 1] = t;
      }
    }
  }
  b.total = Mul3(b.e[0], b.e[1], b.e[2]);
  const R half_span = (b.w[0] + b.w[1] + b.w[2]) / 2;
  if (!(H > -half_span)) return R();
  if (!(H < half_span)) return b.total;
  const R t = H + half_span;  // height above the lowest corner
  const R w3 = b.w[2];
  if (!(w3 > R())) {
    if (area) *area = BoxPairSlope(b, t);
    return BoxPair(b, BoxPiece(b, t), t);
  }
  // e1 e2 e3 P(U1 + U2 + U3 <= t) = (1/w3) ∫_{t-w3}^{t} G(s) ds, piece by piece; Simpson's
  // rule is exact on each quadratic piece, and (β - α)/w3 <= 1 keeps every term in range.
  // Offsets o = t - s in [0, w3] rather than positions s: a piece without a breakpoint
  // inside gets the weight exactly 1, however small w3 is.
  const R bounds[4] = {R(), b.w[1], b.w[0], b.w[0] + b.w[1]};
  R v = R();
  for (int piece = 1; piece <= 4; ++piece) {
    const R o_hi = Min(w3, t - bounds[piece - 1]);
    const R o_lo = piece == 4 ? R() : Max(R(), t - bounds[piece]);
    if (!(o_hi > o_lo)) continue;
    const R s_lo = t - o_hi, s_hi = t - o_lo, s_mid = t - (o_lo + (o_hi - o_lo) / 2);
    const R simpson = BoxPair(b, piece, s_lo) / 6 + BoxPair(b, piece, s_hi) / 6 +
                      MulDiv(BoxPair(b, piece, s_mid), FromInt<R>(2), FromInt<R>(3));
    v += MulDiv(o_hi - o_lo, simpson, w3);
  }
  const R from = t - w3;
  if (area) {
    *area = w3 >= Lit<R>(1.0 / 64)
                ? SatDiv(BoxPair(b, BoxPiece(b, t), t) - BoxPair(b, BoxPiece(b, from), from), w3)
                : BoxPairSlope(b, from + w3 / 2);
  }
  return v;
}

template <class R>
R OutflowHeight(const ContainerShape<R>& sh, const Frame<R>& f) {
  if (sh.shape == Shape::kBox) {
    return sh.half.y * f.u.y - sh.half.x * Abs(f.u.x) - sh.half.z * Abs(f.u.z);
  }
  const int top = sh.inner.count - 1;
  return f.c * sh.inner.y[top] - f.s * sh.inner.r[top];
}

template <class R>
R BottomHeight(const ContainerShape<R>& sh, const Frame<R>& f) {
  if (sh.shape == Shape::kBox) {
    return -(sh.half.x * Abs(f.u.x) + sh.half.y * Abs(f.u.y) + sh.half.z * Abs(f.u.z));
  }
  return ProfileLowest(sh.inner, f);
}

/// The inner volume below H, not clamped by V_m.
template <class R>
R InnerVolume(const ContainerShape<R>& sh, const Frame<R>& f, R H, R* area) {
  if (sh.shape == Shape::kBox) return BoxVolume(sh.half, f.u, H, area);
  return ProfileVolume(sh.inner, f, H, ClampNodes(sh.nodes), area);
}

// How close Container_Level gets, in cm: near the resolution of a volume evaluation (the
// binary angles of the chord resolve 2^-32 turn, so double gets a few 1e-9 relative).
template <class R>
constexpr R LevelTolerance() {
  return Lit<R>(1e-8);
}
template <>
constexpr float LevelTolerance<float>() {
  return 2e-6f;
}
template <>
constexpr Fixed LevelTolerance<Fixed>() {
  return Fixed::FromRaw(4);
}

/// A profile's points from scene numbers (value x 10^6), lengths divided by 2^shift.
template <class R>
R FromE6Scaled(int64_t e6, int shift) {
  return FromRatio<R>(e6, INT64_C(1000000) << shift);
}

}  // namespace

template <class R>
ContainerShape<R> ContainerShape_FromDesc(const ContainerDesc& d) {
  ContainerShape<R> sh{};
  sh.shape = d.shape;
  sh.nodes = kContainerDefaultNodes;
  sh.wall = FromE6<R>(d.wall.e6 > 0 ? d.wall.e6 : 0);
  const int64_t wall = d.wall.e6 > 0 ? d.wall.e6 : 0;
  // The outer shape is computed at a coarser length scale when its volume would not fit
  // Q16.16 (thick walls): lengths / 2^shift, volumes x 8^shift. Decided in double (at set-up
  // only; IEEE arithmetic, so the same on every machine).
  auto shift_for = [](double outer_ml) {
    int shift = 0;
    while (shift < 8 && outer_ml > 16000.0) outer_ml /= 8.0, ++shift;
    return shift;
  };
  if (d.shape == Shape::kBox) {
    const int64_t sx = d.size.x.e6, sy = d.size.y.e6, sz = d.size.z.e6;
    sh.half = {FromRatio<R>(sx, 2000000), FromRatio<R>(sy, 2000000), FromRatio<R>(sz, 2000000)};
    sh.half_height = sh.half.y;
    sh.capacity = Mul3(sh.half.x * 2, sh.half.y * 2, sh.half.z * 2);
    const double w = static_cast<double>(wall);
    const double outer = (static_cast<double>(sx) + 2.0 * w) * (static_cast<double>(sy) + w) *
                         (static_cast<double>(sz) + 2.0 * w) * 1e-18;
    const int k = shift_for(outer);
    sh.outer_shift = k;
    sh.outer_half = {FromE6Scaled<R>(sx + 2 * wall, k + 1), FromE6Scaled<R>(sy + wall, k + 1),
                     FromE6Scaled<R>(sz + 2 * wall, k + 1)};
    sh.outer_centre_y = -FromE6Scaled<R>(wall, k + 1);
    // A box still gets a two-point profile (its rim and bottom heights), unused.
    sh.inner.count = 2;
    sh.inner.y[0] = -sh.half.y, sh.inner.y[1] = sh.half.y;
    sh.outer.count = 2;
    return sh;
  }
  // Solids of revolution: (z, r) from the inner bottom up; y = z - height/2.
  int64_t z[kMaxProfilePoints], r[kMaxProfilePoints];
  int n = 2;
  if (d.shape == Shape::kProfile) {
    n = d.profile_count < 2                   ? 2
        : d.profile_count > kMaxProfilePoints ? kMaxProfilePoints
                                              : d.profile_count;
    for (int i = 0; i < n; ++i) {
      z[i] = d.profile_z[i].e6;
      r[i] = d.profile_r[i].e6 > 0 ? d.profile_r[i].e6 : 0;
    }
    if (d.profile_count < 2) z[0] = z[1] = 0, r[0] = r[1] = 0;
  } else {
    z[0] = 0, z[1] = d.height.e6;
    r[0] = d.shape == Shape::kCylinder ? d.radius.e6 : d.radius_bottom.e6;
    r[1] = d.shape == Shape::kCylinder ? d.radius.e6 : d.radius_top.e6;
  }
  const int64_t height = z[n - 1];
  sh.half_height = FromRatio<R>(height, 2000000);
  sh.inner.count = n;
  for (int i = 0; i < n; ++i) {
    sh.inner.y[i] = FromRatio<R>(2 * z[i] - height, 2000000);
    sh.inner.r[i] = FromE6<R>(r[i]);
  }
  sh.inner.volume[0] = R();
  double rmax = 0.0;
  for (int i = 0; i < n; ++i) rmax = Max(rmax, static_cast<double>(r[i]));
  const double wall_d = static_cast<double>(wall), height_d = static_cast<double>(height);
  for (int i = 0; i + 1 < n; ++i) {
    sh.inner.volume[i + 1] =
        SatAdd(sh.inner.volume[i],
               FullFrustum(sh.inner.y[i + 1] - sh.inner.y[i], sh.inner.r[i], sh.inner.r[i + 1]));
  }
  sh.capacity = sh.inner.volume[n - 1];
  // Outer: every radius + wall, and a bottom slab of thickness wall below the inner bottom.
  const double outer = kPi * (rmax + wall_d) * (rmax + wall_d) * (height_d + wall_d) * 1e-18;
  const int k = shift_for(outer);
  sh.outer.shift = k;
  sh.outer.count = n + 1;
  sh.outer.y[0] = FromE6Scaled<R>(-height - 2 * wall, k + 1);
  sh.outer.r[0] = FromE6Scaled<R>(r[0] + wall, k);
  for (int i = 0; i < n; ++i) {
    sh.outer.y[i + 1] = FromE6Scaled<R>(2 * z[i] - height, k + 1);
    sh.outer.r[i + 1] = FromE6Scaled<R>(r[i] + wall, k);
  }
  return sh;
}

template <class R>
R Container_Volume(const ContainerShape<R>& shape, Vec3<R> u, R H) {
  const Frame<R> f = MakeFrame(u);
  return InnerVolume(shape, f, Min(H, OutflowHeight(shape, f)), static_cast<R*>(nullptr));
}

template <class R>
R Container_MaxVolume(const ContainerShape<R>& shape, Vec3<R> u) {
  const Frame<R> f = MakeFrame(u);
  return InnerVolume(shape, f, OutflowHeight(shape, f), static_cast<R*>(nullptr));
}

template <class R>
R Container_BottomHeight(const ContainerShape<R>& shape, Vec3<R> u) {
  return BottomHeight(shape, MakeFrame(u));
}

/// A first guess for the level: the surface cutting only the side walls. Then v equals the
/// upright volume below the point where the surface crosses the axis, at height c y, so the
/// guess is exact for a cylinder or a box whose surface touches neither bottom nor rim, and
/// close for a frustum.
template <class R>
R LevelGuess(const ContainerShape<R>& sh, const Frame<R>& f, R V) {
  if (sh.shape == Shape::kBox) {
    // V / (4 hx hz), dividing by the longer side first: each quotient is at most a face's
    // area of a box of at most 30 L (4 hx hz itself overflows Q16.16 for a 2 m tray).
    const R a = Max(sh.half.x, sh.half.z) * 2, b = Min(sh.half.x, sh.half.z) * 2;
    return f.c * (V / a / b - sh.half.y);
  }
  const ContainerProfile<R>& p = sh.inner;
  int i = 0;
  while (i + 2 < p.count && V > p.volume[i + 1]) ++i;
  const R dv = p.volume[i + 1] - p.volume[i], L = p.y[i + 1] - p.y[i];
  const R y = dv > R() ? p.y[i] + MulDiv(L, Clamp(V - p.volume[i], R(), dv), dv) : p.y[i];
  return f.c * y;
}

template <class R>
R Container_Level(const ContainerShape<R>& shape, Vec3<R> u, R V) {
  return Container_LevelFrom(shape, u, V, Container_MaxVolume(shape, u), Huge<R>());
}

template <class R>
R Container_LevelFrom(const ContainerShape<R>& shape, Vec3<R> u, R V, R vm, R guess) {
  const Frame<R> f = MakeFrame(u);
  R lo = BottomHeight(shape, f), hi = OutflowHeight(shape, f);
  if (!(hi > lo)) return hi;
  if (!(V > R())) return lo;
  if (!(V < vm)) return hi;
  // Safeguarded Newton: the slope is the section's area; a step that would leave the
  // bracket [lo, hi] (which always holds the root, and shrinks with every evaluation) is
  // replaced by bisection. Only a Newton step below the tolerance ends the iteration.
  const R tol = LevelTolerance<R>();
  const R bottom = lo, sqrt_v = Sqrt(V);
  R H = guess > lo && guess < hi ? guess : LevelGuess(shape, f, V);
  if (!(H > lo && H < hi)) H = lo + MulDiv(hi - lo, V, vm);
  for (int iteration = 0; iteration < 64; ++iteration) {
    R area = R();
    const R excess = InnerVolume(shape, f, H, &area) - V;
    if (excess == R()) return H;
    if (excess < R()) {
      lo = H;
    } else {
      hi = H;
    }
    if (!(hi - lo > tol)) return H;
    if (area > R()) {
      R step = SatDiv(excess, area);
      if (!(Abs(step) > tol)) return H - step;
      // In the convex foot of v (a nearly empty tilted container: v ~ (H - bottom)^p with
      // p = 2.5 or 3) Newton's method crawls from above; on sqrt(v) it converges much faster:
      // the step becomes 2 (v - sqrt(v V)) / area. p is estimated as area (H - bottom) / v.
      const R v = excess + V;
      if (Abs(excess) > V / 4 && v > R() && MulDiv(area, H - bottom, v) > Lit<R>(1.5)) {
        step = SatDiv(v - Sqrt(v) * sqrt_v, area / 2);
      }
      if (Abs(step) < hi - lo && H - step > lo && H - step < hi) {
        H = H - step;
        continue;
      }
    }
    H = lo + (hi - lo) / 2;
  }
  return H;
}

template <class R>
Vec3<R> Container_Outflow(const ContainerShape<R>& shape, Vec3<R> u) {
  const Frame<R> f = MakeFrame(u);
  if (shape.shape == Shape::kBox) {
    const Vec3<R> h = shape.half;
    // The lowest corner is at -sign(u) on x and z; an exactly level edge gives its middle,
    // an exactly upright box the middle of the +x edge.
    if (u.x == R() && u.z == R()) return {h.x, h.y, R()};
    const R x = u.x > R() ? -h.x : u.x < R() ? h.x : R();
    const R z = u.z > R() ? -h.z : u.z < R() ? h.z : R();
    return {x, h.y, z};
  }
  const int top = shape.inner.count - 1;
  const R rt = shape.inner.r[top], yt = shape.inner.y[top];
  if (!(f.s > R())) return {rt, yt, R()};
  // F = -r_top e, e = (u.x, u.z) / s the uphill horizontal direction.
  return {-MulDiv(rt, u.x, f.s), yt, -MulDiv(rt, u.z, f.s)};
}

template <class R>
R Container_OuterVolume(const ContainerShape<R>& shape, Vec3<R> u, R H) {
  const Frame<R> f = MakeFrame(u);
  if (shape.shape == Shape::kBox) {
    const int k = shape.outer_shift;
    // Keep H in the box's range before scaling and offsetting it.
    const R reach = Abs(u.x) * shape.outer_half.x + Abs(u.y) * shape.outer_half.y +
                    Abs(u.z) * shape.outer_half.z + Abs(shape.outer_centre_y) + One<R>();
    const R hs = Clamp(DivPow2(H, k), -reach, reach) - shape.outer_centre_y * u.y;
    return ScaleVolume(BoxVolume(shape.outer_half, u, hs, static_cast<R*>(nullptr)), k);
  }
  const int k = shape.outer.shift;
  const R hs = Clamp(DivPow2(H, k), ProfileLowest(shape.outer, f) - One<R>(),
                     ProfileHighest(shape.outer, f) + One<R>());
  return ScaleVolume(
      ProfileVolume(shape.outer, f, hs, ClampNodes(shape.nodes), static_cast<R*>(nullptr)), k);
}

template <class R>
bool Container_Contains(const ContainerShape<R>& shape, Vec3<R> p) {
  if (shape.shape == Shape::kBox) {
    return !(Abs(p.x) > shape.half.x) && !(Abs(p.y) > shape.half.y) && !(Abs(p.z) > shape.half.z);
  }
  const ContainerProfile<R>& q = shape.inner;
  if (p.y < q.y[0] || p.y > q.y[q.count - 1]) return false;
  int i = 0;
  while (i + 2 < q.count && p.y > q.y[i + 1]) ++i;
  const R L = q.y[i + 1] - q.y[i];
  const R r = L > R() ? q.r[i] + MulDiv(q.r[i + 1] - q.r[i], p.y - q.y[i], L) : q.r[i];
  return !(Length(Vec3<R>{p.x, R(), p.z}) > r);
}

#define SHIZUKU_CONTAINER_INSTANTIATE(R)                                         \
  template ContainerShape<R> ContainerShape_FromDesc<R>(const ContainerDesc&);   \
  template R Container_Volume<R>(const ContainerShape<R>&, Vec3<R>, R);          \
  template R Container_Level<R>(const ContainerShape<R>&, Vec3<R>, R);           \
  template R Container_LevelFrom<R>(const ContainerShape<R>&, Vec3<R>, R, R, R); \
  template Vec3<R> Container_Outflow<R>(const ContainerShape<R>&, Vec3<R>);      \
  template R Container_MaxVolume<R>(const ContainerShape<R>&, Vec3<R>);          \
  template R Container_OuterVolume<R>(const ContainerShape<R>&, Vec3<R>, R);     \
  template R Container_BottomHeight<R>(const ContainerShape<R>&, Vec3<R>);       \
  template bool Container_Contains<R>(const ContainerShape<R>&, Vec3<R>);
SHIZUKU_CONTAINER_INSTANTIATE(Fixed)
SHIZUKU_CONTAINER_INSTANTIATE(float)
SHIZUKU_CONTAINER_INSTANTIATE(double)
#undef SHIZUKU_CONTAINER_INSTANTIATE

}  // namespace shizuku
