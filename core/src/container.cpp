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

#include "container_internal.h"

namespace shizuku {
using namespace container_detail;  // NOLINT: the private helpers of container_internal.h
namespace {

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

// The container's own length unit: 2^scale cm, so that its capacity in (2^scale cm)^3 =
// 8^scale mL stays below kContainerMaxUnitVolume and Q16.16 holds every volume the
// functions form. 0 (cm and mL) for everything up to 30 L. Decided in double at set-up
// (IEEE arithmetic, so the same on every machine).
int ScaleFor(double capacity_ml) {
  int scale = 0;
  while (scale < 6 && capacity_ml > kContainerMaxUnitVolume) capacity_ml /= 8.0, ++scale;
  return scale;
}

template <class R>
ContainerShape<R> ContainerShape_FromDesc(const ContainerDesc& d) {
  ContainerShape<R> sh{};
  sh.shape = d.shape;
  sh.nodes = kContainerDefaultNodes;
  const int64_t wall = d.wall.e6 > 0 ? d.wall.e6 : 0;
  // The outer shape is computed at a coarser length scale still when its volume would not
  // fit Q16.16 (thick walls): lengths / 2^shift, volumes x 8^shift, on top of the scale.
  auto shift_for = [](double outer_units) {
    int shift = 0;
    while (shift < 8 && outer_units > 16000.0) outer_units /= 8.0, ++shift;
    return shift;
  };
  if (d.shape == Shape::kBox) {
    const int64_t sx = d.size.x.e6, sy = d.size.y.e6, sz = d.size.z.e6;
    const int u = ScaleFor(static_cast<double>(sx) * static_cast<double>(sy) *
                           static_cast<double>(sz) * 1e-18);
    sh.scale = u;
    sh.wall = FromE6Scaled<R>(wall, u);
    sh.half = {FromE6Scaled<R>(sx, u + 1), FromE6Scaled<R>(sy, u + 1), FromE6Scaled<R>(sz, u + 1)};
    sh.half_height = sh.half.y;
    sh.capacity = Mul3(sh.half.x * 2, sh.half.y * 2, sh.half.z * 2);
    const double w = static_cast<double>(wall);
    const double outer = (static_cast<double>(sx) + 2.0 * w) * (static_cast<double>(sy) + w) *
                         (static_cast<double>(sz) + 2.0 * w) * 1e-18 /
                         static_cast<double>(1 << (3 * u));
    const int k = shift_for(outer);
    sh.outer_shift = k;
    sh.outer_half = {FromE6Scaled<R>(sx + 2 * wall, u + k + 1),
                     FromE6Scaled<R>(sy + wall, u + k + 1),
                     FromE6Scaled<R>(sz + 2 * wall, u + k + 1)};
    sh.outer_centre_y = -FromE6Scaled<R>(wall, u + k + 1);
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
  double capacity_ml = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double ra = static_cast<double>(r[i]) * 1e-6, rb = static_cast<double>(r[i + 1]) * 1e-6;
    capacity_ml +=
        kPi * static_cast<double>(z[i + 1] - z[i]) * 1e-6 * (ra * ra + ra * rb + rb * rb) / 3.0;
  }
  const int u = ScaleFor(capacity_ml);
  sh.scale = u;
  sh.wall = FromE6Scaled<R>(wall, u);
  const int64_t height = z[n - 1];
  sh.half_height = FromE6Scaled<R>(height, u + 1);
  sh.inner.count = n;
  for (int i = 0; i < n; ++i) {
    sh.inner.y[i] = FromE6Scaled<R>(2 * z[i] - height, u + 1);
    sh.inner.r[i] = FromE6Scaled<R>(r[i], u);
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
  const double outer = kPi * (rmax + wall_d) * (rmax + wall_d) * (height_d + wall_d) * 1e-18 /
                       static_cast<double>(1 << (3 * u));
  const int k = shift_for(outer);
  sh.outer.shift = k;
  sh.outer.count = n + 1;
  sh.outer.y[0] = FromE6Scaled<R>(-height - 2 * wall, u + k + 1);
  sh.outer.r[0] = FromE6Scaled<R>(r[0] + wall, u + k);
  for (int i = 0; i < n; ++i) {
    sh.outer.y[i + 1] = FromE6Scaled<R>(2 * z[i] - height, u + k + 1);
    sh.outer.r[i + 1] = FromE6Scaled<R>(r[i] + wall, u + k);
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

namespace {
// The level of V on [lo, hi], where the inner volume is vm (the level Container_LevelFrom
// and Container_ClosedLevel share).
template <class R>
R LevelIn(const ContainerShape<R>& shape, const Frame<R>& f, R V, R lo, R hi, R vm, R guess) {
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
}  // namespace

template <class R>
R Container_LevelFrom(const ContainerShape<R>& shape, Vec3<R> u, R V, R vm, R guess) {
  const Frame<R> f = MakeFrame(u);
  return LevelIn(shape, f, V, BottomHeight(shape, f), OutflowHeight(shape, f), vm, guess);
}

template <class R>
R Container_ClosedVolume(const ContainerShape<R>& shape, Vec3<R> u, R H, R* area) {
  return InnerVolume(shape, MakeFrame(u), H, area);
}

template <class R>
R Container_ClosedLevel(const ContainerShape<R>& shape, Vec3<R> u, R V, R guess) {
  const Frame<R> f = MakeFrame(u);
  const R hi =
      shape.shape == Shape::kBox ? -BottomHeight(shape, f) : ProfileHighest(shape.inner, f);
  return LevelIn(shape, f, V, BottomHeight(shape, f), hi, shape.capacity, guess);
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
  const R dr = q.r[i + 1] - q.r[i];
  const R r = L > R() && dr != R() ? q.r[i] + MulDiv(dr, p.y - q.y[i], L) : q.r[i];
  return Container_WithinRadius(p.x, p.z, r);  // (the waves ask it of every cell)
}

template <class R>
int64_t Container_ToMicrolitres(const ContainerShape<R>& shape, R volume) {
  const double v = ToDouble(volume) * 1000.0 * static_cast<double>(int64_t{1} << (3 * shape.scale));
  return v <= 0 ? 0 : static_cast<int64_t>(v + 0.5);
}
template <>
int64_t Container_ToMicrolitres<Fixed>(const ContainerShape<Fixed>& shape, Fixed volume) {
  const int64_t raw = volume.raw();
  // Exact integer rounding: |raw| < 2^31, 1000 x 8^6 < 2^28.
  return raw <= 0 ? 0 : (raw * (INT64_C(1000) << (3 * shape.scale)) + 32768) >> 16;
}

template <class R>
R Container_FromMicrolitres(const ContainerShape<R>& shape, int64_t ul) {
  return FromRatio<R>(ul, INT64_C(1000) << (3 * shape.scale));
}

#define SHIZUKU_CONTAINER_INSTANTIATE(R)                                          \
  template R Container_FromMicrolitres<R>(const ContainerShape<R>&, int64_t);     \
  template ContainerShape<R> ContainerShape_FromDesc<R>(const ContainerDesc&);    \
  template R Container_Volume<R>(const ContainerShape<R>&, Vec3<R>, R);           \
  template R Container_Level<R>(const ContainerShape<R>&, Vec3<R>, R);            \
  template R Container_LevelFrom<R>(const ContainerShape<R>&, Vec3<R>, R, R, R);  \
  template R Container_ClosedVolume<R>(const ContainerShape<R>&, Vec3<R>, R, R*); \
  template R Container_ClosedLevel<R>(const ContainerShape<R>&, Vec3<R>, R, R);   \
  template Vec3<R> Container_Outflow<R>(const ContainerShape<R>&, Vec3<R>);       \
  template R Container_MaxVolume<R>(const ContainerShape<R>&, Vec3<R>);           \
  template R Container_OuterVolume<R>(const ContainerShape<R>&, Vec3<R>, R);      \
  template R Container_BottomHeight<R>(const ContainerShape<R>&, Vec3<R>);        \
  template bool Container_Contains<R>(const ContainerShape<R>&, Vec3<R>);
SHIZUKU_CONTAINER_INSTANTIATE(Fixed)
SHIZUKU_CONTAINER_INSTANTIATE(float)
SHIZUKU_CONTAINER_INSTANTIATE(double)
template int64_t Container_ToMicrolitres<float>(const ContainerShape<float>&, float);
template int64_t Container_ToMicrolitres<double>(const ContainerShape<double>&, double);
#undef SHIZUKU_CONTAINER_INSTANTIATE

}  // namespace shizuku