// Container geometry: see container.h for the method; docs/accuracy.md for its errors.
//
// Notation (local frame, the container's axis is y). With u the world's up direction,
// s = |(u.x, u.z)| (the sine of the tilt) and c = u.y (its cosine), a point at height y on
// the axis and at distance t from it along the uphill horizontal direction e = (u.x, u.z)/s
// is s t + c y above C. The slice of a frustum at height y is a disc of radius r(y); the
// plane dot(p, u) = H cuts it along the chord t = d/s, d = H - c y, and the slice's area
// below the plane is r² a(x) with x = d/(s r) and a(x) = φ - sin φ cos φ, φ = acos(-x) (the
// normalised circular segment: 0 at x = -1, π at x = 1).
//
// This file: one frustum cut by a plane, integrated by Gauss-Legendre rules over its slices.
#include "container_internal.h"

namespace shizuku {
namespace container_detail {
namespace {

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

}  // namespace

int ClampNodes(int nodes) {
  return nodes < kContainerMinNodes   ? kContainerMinNodes
         : nodes > kContainerMaxNodes ? kContainerMaxNodes
                                      : nodes;
}

namespace {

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

}  // namespace

/// π ∫ r² dy over a frustum of length L and end radii ra, rb.
template <class R>
R FullFrustum(R L, R ra, R rb) {
  if (ra == rb) return Mul3(L, ra, ra) * Pi<R>();
  const R sum = Mul3(L, ra, ra) + Mul3(L, ra, rb) + Mul3(L, rb, rb);
  return MulDiv(sum, Pi<R>(), FromInt<R>(3));
}

namespace {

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

}  // namespace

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

#define SHIZUKU_X(R)                  \
  template R FullFrustum<R>(R, R, R); \
  template R FrustumVolume<R>(R, R, R, R, const Plane<R>&, int, R*);
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

}  // namespace container_detail
}  // namespace shizuku
