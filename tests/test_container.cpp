// Container geometry (container.h) against an independent reference, for Fixed, float and
// double: level h, volume v, outflow point F, maximum volume V_m and outer volume v⁺.
//
// The reference is written separately from core/src/container.cpp and shares none of its
// code: solids of revolution are integrated slice by slice in double with std::acos, with
// 20-point Gauss-Legendre on every interval between the heights where the chord enters or
// leaves the disc (split in two, nodes pulled quadratically towards each end, where the
// integrand behaves like a 3/2 power); a box is clipped as a polyhedron and its volume is
// the divergence theorem's sum over the clipped faces (exact up to rounding). Closed forms
// check the reference itself.
//
// ContainerAccuracy.PrintTable prints the accuracy/cost table of docs/accuracy.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "real_names.h"
#include "shizuku/container.h"

namespace shizuku {
namespace test_container {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- Scalars -------------------------------------------------------------------------------

template <class R>
R ToR(double v) {
  return static_cast<R>(v);
}
template <>
Fixed ToR<Fixed>(double v) {
  return Fixed::FromDouble(v);
}
template <class R>
Vec3<R> ToR3(double x, double y, double z) {
  return {ToR<R>(x), ToR<R>(y), ToR<R>(z)};
}
struct D3 {
  double x, y, z;
};
template <class R>
D3 ToD3(Vec3<R> v) {
  return {ToDouble(v.x), ToDouble(v.y), ToDouble(v.z)};
}
double Dot(D3 a, D3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
D3 Sub(D3 a, D3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
D3 Add(D3 a, D3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
D3 Scale(D3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
D3 CrossD(D3 a, D3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double Norm(D3 a) {
  return std::sqrt(Dot(a, a));
}

int64_t E6(double v) {
  return std::llround(v * 1e6);
}
double Num(Dec d) {
  return static_cast<double>(d.e6) / 1e6;
}

// ---- Scene descriptions --------------------------------------------------------------------

ContainerDesc BaseDesc(Shape shape, double wall) {
  ContainerDesc d;
  std::memset(&d, 0, sizeof d);
  std::strcpy(d.name, "c");
  d.shape = shape;
  d.wall.e6 = E6(wall);
  return d;
}
ContainerDesc CylinderDesc(double r, double h, double wall) {
  ContainerDesc d = BaseDesc(Shape::kCylinder, wall);
  d.radius.e6 = E6(r);
  d.height.e6 = E6(h);
  return d;
}
ContainerDesc FrustumDesc(double rb, double rt, double h, double wall) {
  ContainerDesc d = BaseDesc(Shape::kFrustum, wall);
  d.radius_bottom.e6 = E6(rb);
  d.radius_top.e6 = E6(rt);
  d.height.e6 = E6(h);
  return d;
}
ContainerDesc BoxDesc(double sx, double sy, double sz, double wall) {
  ContainerDesc d = BaseDesc(Shape::kBox, wall);
  d.size = {{E6(sx)}, {E6(sy)}, {E6(sz)}};
  d.height.e6 = E6(sy);
  return d;
}
ContainerDesc ProfileDesc(std::vector<std::pair<double, double>> zr, double wall) {
  ContainerDesc d = BaseDesc(Shape::kProfile, wall);
  d.profile_count = static_cast<int>(zr.size());
  for (size_t i = 0; i < zr.size(); ++i) {
    d.profile_z[i].e6 = E6(zr[i].first);
    d.profile_r[i].e6 = E6(zr[i].second);
  }
  d.height.e6 = E6(zr.back().first);
  return d;
}

// ---- The reference -------------------------------------------------------------------------

struct GaussLegendre {
  double t[20], w[20];  // on [0, 1]
  GaussLegendre() {
    const int n = 20;
    for (int i = 0; i < n; ++i) {
      long double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        long double p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        const long double dx = p1 / dp;
        x -= dx;
        if (std::fabs(static_cast<double>(dx)) < 1e-19) break;
      }
      t[i] = static_cast<double>((1 - x) / 2);
      w[i] = static_cast<double>(1 / ((1 - x * x) * dp * dp));
    }
  }
};
const GaussLegendre& GL() {
  static const GaussLegendre gl;
  return gl;
}

/// ∫_a^b f with the nodes pulled quadratically towards both ends (the interval is split in
/// the middle): exact enough for integrands that behave like (y - end)^(3/2).
double IntegrateEnds(const std::function<double(double)>& f, double a, double b) {
  const GaussLegendre& gl = GL();
  const double m = 0.5 * (a + b), h = m - a;
  double sum = 0;
  for (int i = 0; i < 20; ++i) {
    const double t = gl.t[i];
    sum += gl.w[i] * 2 * t * h * (f(a + h * t * t) + f(b - h * t * t));
  }
  return sum;
}

/// Area of the disc of radius r on the side x <= d of a chord.
double DiscBelow(double r, double d) {
  if (d <= -r) return 0;
  if (d >= r) return kPi * r * r;
  return r * r * std::acos(-d / r) + d * std::sqrt(r * r - d * d);
}

struct RefProfile {
  std::vector<double> y, r;
};

/// Volume of a stack of frustums below s t + c y <= H.
double RefProfileVolume(const RefProfile& p, double s, double c, double H) {
  double v = 0;
  for (size_t i = 0; i + 1 < p.y.size(); ++i) {
    const double y0 = p.y[i], y1 = p.y[i + 1], r0 = p.r[i], r1 = p.r[i + 1];
    const double k = (r1 - r0) / (y1 - y0);
    auto radius = [&](double y) { return r0 + k * (y - y0); };
    if (s == 0) {
      // Horizontal slices: π ∫ r² over the part with c y <= H.
      double a = y0, b = y1;
      if (c > 0) b = std::min(y1, H / c);
      if (c < 0) a = std::max(y0, H / c);
      if (c == 0 && H < 0) b = a;
      if (b > a) {
        const double ra = radius(a), rb = radius(b);
        v += kPi * (b - a) * (ra * ra + ra * rb + rb * rb) / 3;
      }
      continue;
    }
    // Heights where the chord touches the disc: H - c y = ±s r(y).
    std::vector<double> cuts = {y0, y1};
    for (double sign : {-1.0, 1.0}) {
      const double den = c + sign * s * k;
      if (den != 0) {
        const double y = (H - sign * s * (r0 - k * y0)) / den;
        if (y > y0 && y < y1) cuts.push_back(y);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    auto slice = [&](double y) { return DiscBelow(radius(y), (H - c * y) / s); };
    for (size_t j = 0; j + 1 < cuts.size(); ++j) {
      if (cuts[j + 1] > cuts[j]) v += IntegrateEnds(slice, cuts[j], cuts[j + 1]);
    }
  }
  return v;
}

/// Volume of the box |x - cx| <= hx, ... below dot(p, u) <= H: the box clipped by the plane
/// as a polyhedron; V = 1/3 Σ_faces (a point of the face) · (area vector of the face).
double RefBoxVolume(D3 h, D3 centre, D3 u, double H) {
  const double len = Norm(u);
  const D3 n = Scale(u, 1 / len);
  const double off = H / len;
  const double sx[2] = {-1, 1};
  std::vector<std::vector<D3>> faces;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : sx) {
      // A quad with outward normal along ±axis, counter-clockwise seen from outside.
      D3 q[4];
      for (int k = 0; k < 4; ++k) {
        const double a = (k == 1 || k == 2) ? 1 : -1, b = (k >= 2) ? 1 : -1;
        double c3[3];
        c3[axis] = side;
        c3[(axis + 1) % 3] = a * side;
        c3[(axis + 2) % 3] = b;
        q[k] = {centre.x + c3[0] * h.x, centre.y + c3[1] * h.y, centre.z + c3[2] * h.z};
      }
      faces.push_back({q[0], q[1], q[2], q[3]});
    }
  }
  double v = 0;
  D3 area_sum{0, 0, 0};
  for (auto& face : faces) {
    // Sutherland-Hodgman against n.p <= off.
    std::vector<D3> out;
    for (size_t i = 0; i < face.size(); ++i) {
      const D3 a = face[i], b = face[(i + 1) % face.size()];
      const double da = Dot(n, a) - off, db = Dot(n, b) - off;
      if (da <= 0) out.push_back(a);
      if ((da < 0) != (db < 0) && da != 0 && db != 0) {
        out.push_back(Add(a, Scale(Sub(b, a), da / (da - db))));
      }
    }
    if (out.size() < 3) continue;
    D3 area{0, 0, 0};
    for (size_t i = 0; i < out.size(); ++i)
      area = Add(area, CrossD(out[i], out[(i + 1) % out.size()]));
    area = Scale(area, 0.5);
    v += Dot(out[0], area) / 3;
    area_sum = Add(area_sum, area);
  }
  // The cap closes the surface: its area vector is minus the others' sum; its points have
  // n.p = off.
  v += off * Dot(n, Scale(area_sum, -1)) / 3;
  return std::max(v, 0.0);
}

/// A shape as the reference sees it, built from the scene numbers (not from ContainerShape).
struct RefShape {
  bool box = false;
  RefProfile inner, outer;
  D3 half{}, outer_half{}, outer_centre{};
  double capacity = 0;

  static RefShape From(const ContainerDesc& d) {
    RefShape s;
    const double w = Num(d.wall);
    if (d.shape == Shape::kBox) {
      s.box = true;
      s.half = {Num(d.size.x) / 2, Num(d.size.y) / 2, Num(d.size.z) / 2};
      s.outer_half = {s.half.x + w, s.half.y + w / 2, s.half.z + w};
      s.outer_centre = {0, -w / 2, 0};
      s.capacity = 8 * s.half.x * s.half.y * s.half.z;
      return s;
    }
    std::vector<double> z, r;
    if (d.shape == Shape::kProfile) {
      for (int i = 0; i < d.profile_count; ++i) {
        z.push_back(Num(d.profile_z[i]));
        r.push_back(Num(d.profile_r[i]));
      }
    } else {
      z = {0, Num(d.height)};
      if (d.shape == Shape::kCylinder) {
        r = {Num(d.radius), Num(d.radius)};
      } else {
        r = {Num(d.radius_bottom), Num(d.radius_top)};
      }
    }
    const double h = z.back();
    s.outer.y.push_back(-h / 2 - w);
    s.outer.r.push_back(r[0] + w);
    for (size_t i = 0; i < z.size(); ++i) {
      s.inner.y.push_back(z[i] - h / 2);
      s.inner.r.push_back(r[i]);
      s.outer.y.push_back(z[i] - h / 2);
      s.outer.r.push_back(r[i] + w);
    }
    s.capacity = RefProfileVolume(s.inner, 0, 1, 1e9);
    return s;
  }
};

/// The reference geometry at one orientation u (the same u the engine gets, in double).
struct RefAt {
  const RefShape* shape;
  D3 u;
  double s, c;

  RefAt(const RefShape& sh, D3 up) : shape(&sh), u(up), s(std::hypot(up.x, up.z)), c(up.y) {}

  double Bottom() const {
    if (shape->box) {
      const D3 h = shape->half;
      return -(std::fabs(u.x) * h.x + std::fabs(u.y) * h.y + std::fabs(u.z) * h.z);
    }
    double lo = 1e300;
    for (size_t i = 0; i < shape->inner.y.size(); ++i) {
      lo = std::min(lo, c * shape->inner.y[i] - s * shape->inner.r[i]);
    }
    return lo;
  }
  /// The lowest rim point (box: brute force over the four rim corners).
  D3 Outflow() const {
    if (shape->box) {
      const D3 h = shape->half;
      D3 best{0, 0, 0};
      double lo = 1e300;
      for (double x : {-h.x, h.x}) {
        for (double z : {-h.z, h.z}) {
          const D3 p{x, h.y, z};
          if (Dot(p, u) < lo) lo = Dot(p, u), best = p;
        }
      }
      return best;
    }
    const double yt = shape->inner.y.back(), rt = shape->inner.r.back();
    if (s == 0) return {rt, yt, 0};
    return {-rt * u.x / s, yt, -rt * u.z / s};
  }
  double OutflowHeight() const { return Dot(Outflow(), u); }
  /// Not clamped by V_m.
  double RawVolume(double H) const {
    if (shape->box) return RefBoxVolume(shape->half, {0, 0, 0}, u, H);
    return RefProfileVolume(shape->inner, s, c, H);
  }
  double MaxVolume() const {
    const double hf = OutflowHeight();
    return hf > Bottom() ? RawVolume(hf) : 0.0;
  }
  double Volume(double H) const { return RawVolume(std::min(H, OutflowHeight())); }
  double Outer(double H) const {
    if (shape->box) return RefBoxVolume(shape->outer_half, shape->outer_centre, u, H);
    return RefProfileVolume(shape->outer, s, c, H);
  }
  /// The level for V, by the Illinois method inside [lo, hi] (which must bracket it).
  double Level(double V, double lo, double hi) const {
    const double vm = MaxVolume();
    if (V <= 0) return Bottom();
    if (V >= vm) return OutflowHeight();
    double flo = RawVolume(lo) - V, fhi = RawVolume(hi) - V;
    if (flo > 0 || fhi < 0) {
      lo = Bottom(), hi = OutflowHeight();
      flo = -V, fhi = vm - V;
    }
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
      double m = (lo * fhi - hi * flo) / (fhi - flo);
      if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
      const double fm = RawVolume(m) - V;
      if (fm == 0) return m;
      if (fm < 0) {
        lo = m, flo = fm;
        if (side == -1) fhi /= 2;
        side = -1;
      } else {
        hi = m, fhi = fm;
        if (side == 1) flo /= 2;
        side = 1;
      }
    }
    return 0.5 * (lo + hi);
  }
  double Level(double V) const { return Level(V, Bottom(), OutflowHeight()); }
};

// ---- Test shapes and orientations -----------------------------------------------------------

struct TestShape {
  const char* name;
  ContainerDesc desc;
};
std::vector<TestShape> Shapes() {
  return {
      {"beaker", CylinderDesc(4, 10, 0.3)},
      {"glass", FrustumDesc(3, 4.5, 12, 0.2)},
      {"bottle", FrustumDesc(5, 2, 8, 0.2)},
      {"tank", BoxDesc(30, 15, 20, 0.5)},
      {"flask", ProfileDesc({{0, 5}, {6, 5}, {10, 1.5}, {16, 1.5}}, 0.2)},
  };
}

/// Containers above 30 L, which measure themselves in a coarser unit (ContainerShape::scale).
std::vector<TestShape> BigShapes() {
  return {
      {"labtank", BoxDesc(40, 30, 30, 0.8)},  // 36 L
      {"bath", BoxDesc(150, 50, 70, 1.5)},    // 525 L
      {"water", CylinderDesc(55, 95, 1)},     // 903 L
      {"vat", FrustumDesc(50, 65, 90, 1)},    // 940 L
  };
}

struct Tilt {
  double theta, phi, psi;  // degrees
};
template <class R>
Vec3<R> UpFor(Tilt t) {
  return Container_Up(Mat3_FromTilt<R>(Angle_FromDegreesE6(E6(t.theta)),
                                       Angle_FromDegreesE6(E6(t.phi)),
                                       Angle_FromDegreesE6(E6(t.psi))));
}

/// Tilts 0..180 (plus the edge cases around 90°), at a few headings; boxes also tilted about
/// both axes.
std::vector<Tilt> Tilts(bool box, double step) {
  std::vector<Tilt> out;
  std::vector<double> thetas;
  for (double a = 0; a <= 180.0 + 1e-9; a += step) thetas.push_back(a);
  for (double a : {1.0, 45.0, 85.0, 89.0, 89.9, 90.0, 90.1, 91.0, 179.0}) thetas.push_back(a);
  std::sort(thetas.begin(), thetas.end());
  thetas.erase(std::unique(thetas.begin(), thetas.end()), thetas.end());
  const std::vector<double> headings =
      box ? std::vector<double>{0, 30, 45} : std::vector<double>{0, 37};
  for (double psi : headings) {
    for (double a : thetas) out.push_back({a, 0, psi});
  }
  if (box) {
    for (double a : {10.0, 30.0, 60.0}) out.push_back({a, 25, 10});
  }
  return out;
}

/// Fractions of the height range [bottom, F] at which the level is checked (those that hold
/// less than 1 µL, the engine's smallest volume, are skipped); and 1 µL and V_m themselves.
const std::vector<double>& HeightFractions(bool coarse) {
  static const std::vector<double> fine = {0.0, 0.005, 0.02, 0.05, 0.1,  0.2,  0.3,   0.4, 0.5,
                                           0.6, 0.7,   0.8,  0.9,  0.95, 0.98, 0.995, 1.0};
  static const std::vector<double> few = {0.0, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0};
  return coarse ? few : fine;
}

struct SweepStats {
  std::vector<double> level_errors;  // cm
  double volume_max = 0;             // mL
  double vm_rel_max = 0;             // V_m error / V_m, where V_m >= 1 mL
  double vm_abs_max = 0;             // mL
  double f_max = 0;                  // cm, F position (where unique) or height
  double level_max() const {
    double m = 0;
    for (double e : level_errors) m = std::max(m, e);
    return m;
  }
  double level_median() const {
    std::vector<double> v = level_errors;
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
};

struct LevelCall {
  Vec3<double> u;
  double v;
};

template <class R>
SweepStats Sweep(const TestShape& ts, const std::vector<Tilt>& tilts,
                 const std::vector<double>& fractions, std::vector<LevelCall>* calls = nullptr) {
  SweepStats st;
  const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
  const RefShape ref = RefShape::From(ts.desc);
  // The engine's lengths are in the container's unit (2^scale cm), its volumes in 8^scale mL.
  const double unit_ml = static_cast<double>(int64_t{1} << (3 * shape.scale));
  for (const Tilt& t : tilts) {
    const Vec3<R> u = UpFor<R>(t);
    const RefAt g(ref, ToD3(u));
    const double bottom = g.Bottom(), hf = g.OutflowHeight(), vm = g.MaxVolume();
    // V_m and F.
    const double vm_r = ToDouble(Container_MaxVolume(shape, u)) * unit_ml;
    st.vm_abs_max = std::max(st.vm_abs_max, std::fabs(vm_r - vm));
    if (vm >= 1) st.vm_rel_max = std::max(st.vm_rel_max, std::fabs(vm_r - vm) / vm);
    const D3 f = ToD3(Container_ToCm(shape, Container_Outflow(shape, u))), fr = g.Outflow();
    const bool unique_f = ref.box ? (u.x != R() && u.z != R()) : g.s > 1e-3;
    st.f_max = std::max(st.f_max, unique_f ? Norm(Sub(f, fr)) : std::fabs(Dot(f, g.u) - hf));
    // Levels at fractions of the height range, at 1 µL and at V_m.
    std::vector<double> targets;
    for (double q : fractions) {
      const double H = bottom + q * (hf - bottom);
      targets.push_back(q == 0 ? 0.0 : q == 1 ? vm : g.Volume(H));
      // The volume at that height.
      const R hr = Container_FromCm(shape, ToR<R>(H));
      const double err = std::fabs(ToDouble(Container_Volume(shape, u, hr)) * unit_ml -
                                   g.Volume(ToDouble(Container_ToCm(shape, hr))));
      st.volume_max = std::max(st.volume_max, err);
    }
    if (vm > 0.002) targets.push_back(0.001);
    for (size_t i = 0; i < targets.size(); ++i) {
      // The engine's volumes are whole µL: below 1 µL a level is not asked for (and Q16.16's
      // 0.015 µL volume resolution alone moves such a level by up to 0.005 mm).
      if (targets[i] > 0 && targets[i] < 0.001) continue;
      const R v = ToR<R>(targets[i] / unit_ml);
      const double vq = ToDouble(v) * unit_ml;
      const double h = ToDouble(Container_ToCm(shape, Container_Level(shape, u, v)));
      // The exact level for the volume the engine was given (after rounding to R).
      double expect;
      if (i < fractions.size() && fractions[i] > 0 && fractions[i] < 1) {
        const double H = bottom + fractions[i] * (hf - bottom), d = 1e-4;
        expect = g.Level(vq, std::max(bottom, H - d), std::min(hf, H + d));
      } else {
        expect = g.Level(vq);
      }
      st.level_errors.push_back(std::fabs(h - expect));
      if (calls) calls->push_back({{ToDouble(u.x), ToDouble(u.y), ToDouble(u.z)}, ToDouble(v)});
    }
  }
  return st;
}

// ---- The reference itself against closed forms ----------------------------------------------

/// V_m of a cylinder tilted by alpha (radians): the plane through the lowest rim point.
double CylinderMaxVolume(double r, double h, double alpha) {
  const double m = std::tan(alpha);
  if (m * 2 * r <= h) return kPi * r * r * (h - r * m);  // the surface cuts the side only
  // The surface cuts the bottom along the chord t = t0 (a "hoof"): ∫ (h - m (t + r)) 2 sqrt(r² -
  // t²) dt.
  const double t0 = h / m - r;
  const double chord =
      t0 * std::sqrt(r * r - t0 * t0) + r * r * std::asin(t0 / r) + kPi * r * r / 2;
  return (h - m * r) * chord + 2 * m / 3 * std::pow(r * r - t0 * t0, 1.5);
}

TEST(ContainerReference, MatchesClosedForms) {
  const RefShape beaker = RefShape::From(CylinderDesc(4, 10, 0.3));
  EXPECT_NEAR(beaker.capacity, kPi * 16 * 10, 1e-9);
  for (double a : {0.0, 10.0, 30.0, 51.0, 60.0, 75.0, 88.0}) {
    const double al = a * kPi / 180;
    const RefAt g(beaker, {std::sin(al), std::cos(al), 0});
    EXPECT_NEAR(g.MaxVolume(), CylinderMaxVolume(4, 10, al), 1e-9) << a;
    // Side walls only: π r² (H/c + h/2).
    const double c = std::cos(al), s = std::sin(al);
    if (c * 5 - s * 4 > -c * 5 + s * 4) {
      const double H = 0.5 * ((-c * 5 + s * 4) + (c * 5 - s * 4));
      EXPECT_NEAR(g.RawVolume(H), kPi * 16 * (H / c + 5), 1e-9) << a;
    }
  }
  // A box: side walls only, and the polyhedron against the corner formula t³ / (6 u_x u_y u_z).
  const RefShape tank = RefShape::From(BoxDesc(30, 15, 20, 0.5));
  const D3 level{0.1, std::sqrt(1 - 0.01 - 0.03), std::sqrt(0.03)};
  EXPECT_NEAR(RefAt(tank, level).RawVolume(-1), 600 * (-1 / level.y + 7.5), 1e-9);
  const D3 u{0.3, 0.8, std::sqrt(1 - 0.09 - 0.64)};
  const RefAt g(tank, u);
  const double t = 0.7, corner = g.Bottom();
  EXPECT_NEAR(g.RawVolume(corner + t), t * t * t / (6 * u.x * u.y * u.z), 1e-12);
  EXPECT_NEAR(g.RawVolume(-corner), 9000, 1e-9);
  EXPECT_NEAR(g.RawVolume(0), 4500, 1e-9);  // symmetric about C
}

// ---- Accuracy against the reference, all three scalar types -------------------------------

template <class R>
struct Tolerance;
// Fixed: the binding goal is a level error below 0.005 cm (0.05 mm) for the beaker; the
// regression bounds below are tighter (about twice the measured worst case).
template <>
struct Tolerance<Fixed> {
  static constexpr double kLevel = 5e-4;   // cm
  static constexpr double kVolume = 0.02;  // mL
  static constexpr double kMaxVolumeRel = 3e-4;
  static constexpr double kOutflow = 2e-4;  // cm
  static constexpr double kClosed = 2e-4;   // cm (levels), relative (volumes)
};
template <>
struct Tolerance<float> {
  static constexpr double kLevel = 5e-5;
  static constexpr double kVolume = 3e-3;
  static constexpr double kMaxVolumeRel = 1e-4;
  static constexpr double kOutflow = 2e-5;
  static constexpr double kClosed = 2e-5;
};
template <>
struct Tolerance<double> {
  static constexpr double kLevel = 5e-5;  // the cone frustums' 6-node rule; cylinder, box ~1e-8
  static constexpr double kVolume = 3e-3;
  static constexpr double kMaxVolumeRel = 1e-5;
  static constexpr double kOutflow = 1e-9;
  static constexpr double kClosed = 1e-7;
};

template <class R>
class ContainerTest : public ::testing::Test {};
using Reals = ::testing::Types<Fixed, float, double>;
TYPED_TEST_SUITE(ContainerTest, Reals, RealNames);

TYPED_TEST(ContainerTest, MatchesTheReferenceAtEveryTiltAndFill) {
  using R = TypeParam;
  for (const TestShape& ts : Shapes()) {
    const bool box = ts.desc.shape == Shape::kBox;
    const SweepStats st = Sweep<R>(ts, Tilts(box, 30), HeightFractions(true));
    SCOPED_TRACE(ts.name);
    EXPECT_LT(st.level_max(), Tolerance<R>::kLevel) << "cm";
    EXPECT_LT(st.volume_max, Tolerance<R>::kVolume) << "mL";
    EXPECT_LT(st.vm_rel_max, Tolerance<R>::kMaxVolumeRel);
    EXPECT_LT(st.f_max, Tolerance<R>::kOutflow) << "cm";
  }
}

TYPED_TEST(ContainerTest, BeakerMeetsTheLevelGoalEverywhere) {
  // The binding goal: below 0.05 mm for the 4 cm x 10 cm beaker at any tilt and fill.
  using R = TypeParam;
  const SweepStats st = Sweep<R>(Shapes()[0], Tilts(false, 15), HeightFractions(false));
  EXPECT_LT(st.level_max(), 0.005);
  EXPECT_GT(st.level_errors.size(), 300u);
}

TYPED_TEST(ContainerTest, BigContainersKeepTheirLevelsAtAnyTilt) {
  // 36-940 L containers measure themselves in 2-4 cm units: in Q16.16 the level is still
  // within a fraction of a millimetre at any tilt and fill (docs/accuracy.md has the table).
  using R = TypeParam;
  const bool fixed = std::is_same<R, Fixed>::value;
  for (const TestShape& ts : BigShapes()) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    EXPECT_GT(shape.scale, 0) << ts.name;
    const SweepStats st =
        Sweep<R>(ts, Tilts(ts.desc.shape == Shape::kBox, 15), HeightFractions(false));
    EXPECT_LT(st.level_max(), fixed ? 0.03 : 0.0001) << ts.name;  // cm
    EXPECT_LT(st.level_median(), fixed ? 0.0002 : 0.00001) << ts.name;
    EXPECT_LT(st.vm_rel_max, fixed ? 2e-3 : 1e-4) << ts.name;
  }
}

template <class R>
double Level(const ContainerShape<R>& s, Vec3<R> u, double v) {
  return ToDouble(Container_Level(s, u, ToR<R>(v)));
}
template <class R>
double Volume(const ContainerShape<R>& s, Vec3<R> u, double h) {
  return ToDouble(Container_Volume(s, u, ToR<R>(h)));
}

TYPED_TEST(ContainerTest, UprightClosedForms) {
  using R = TypeParam;
  const double tol = Tolerance<R>::kClosed;
  const Vec3<R> up = UpFor<R>({0, 0, 0});
  // Cylinder: v = π r² (H + h/2).
  const ContainerShape<R> cyl = ContainerShape_FromDesc<R>(CylinderDesc(4, 10, 0.3));
  EXPECT_NEAR(ToDouble(cyl.capacity), kPi * 160, 160 * tol);
  EXPECT_NEAR(ToDouble(Container_MaxVolume(cyl, up)), kPi * 160, 160 * tol);
  for (double H = -5; H <= 5; H += 0.625) {
    EXPECT_NEAR(Volume(cyl, up, H), kPi * 16 * (H + 5), 160 * tol) << H;
    EXPECT_NEAR(Level(cyl, up, kPi * 16 * (H + 5)), H, tol) << H;
  }
  const D3 f = ToD3(Container_Outflow(cyl, up));
  EXPECT_NEAR(f.x, 4, tol);
  EXPECT_NEAR(f.y, 5, tol);
  EXPECT_NEAR(f.z, 0, tol);
  // Frustum: v = π/3 L (r0² + r0 r + r²).
  const ContainerShape<R> glass = ContainerShape_FromDesc<R>(FrustumDesc(3, 4.5, 12, 0.2));
  for (double H = -6; H <= 6; H += 0.75) {
    const double L = H + 6, r = 3 + 1.5 * L / 12;
    const double v = kPi / 3 * L * (9 + 3 * r + r * r);
    EXPECT_NEAR(Volume(glass, up, H), v, 300 * tol) << H;
    EXPECT_NEAR(Level(glass, up, v), H, tol) << H;
  }
  // Box: v = a c (H + b/2).
  const ContainerShape<R> tank = ContainerShape_FromDesc<R>(BoxDesc(30, 15, 20, 0.5));
  EXPECT_NEAR(ToDouble(tank.capacity), 9000, 9000 * tol);
  for (double H = -7.5; H <= 7.5; H += 1.25) {
    EXPECT_NEAR(Volume(tank, up, H), 600 * (H + 7.5), 9000 * tol) << H;
    EXPECT_NEAR(Level(tank, up, 600 * (H + 7.5)), H, tol) << H;
  }
  const D3 fb = ToD3(Container_Outflow(tank, up));
  EXPECT_NEAR(fb.x, 15, tol);
  EXPECT_NEAR(fb.y, 7.5, tol);
  EXPECT_NEAR(fb.z, 0, tol);
  // Profile (flask 0 5, 6 5, 10 1.5, 16 1.5): a cylinder, a cone frustum, a cylinder.
  const ContainerShape<R> flask =
      ContainerShape_FromDesc<R>(ProfileDesc({{0, 5}, {6, 5}, {10, 1.5}, {16, 1.5}}, 0.2));
  const double body = kPi * 25 * 6, shoulder = kPi / 3 * 4 * (25 + 7.5 + 2.25);
  EXPECT_NEAR(ToDouble(flask.capacity), body + shoulder + kPi * 2.25 * 6, 700 * tol);
  EXPECT_NEAR(Volume(flask, up, -5), kPi * 25 * 3, 700 * tol);
  EXPECT_NEAR(Level(flask, up, body + shoulder + kPi * 2.25), 3, tol);
  EXPECT_NEAR(Volume(flask, up, 0), body + kPi / 3 * 2 * (25 + 5 * 3.25 + 3.25 * 3.25), 700 * tol);
}

TYPED_TEST(ContainerTest, TiltedCylinderCuttingOnlyTheSideWall) {
  // v = π r² (H_axis + h/2), H_axis = H / cos α: the height where the surface crosses the axis.
  using R = TypeParam;
  const double tol = Tolerance<R>::kClosed;
  const ContainerShape<R> cyl = ContainerShape_FromDesc<R>(CylinderDesc(4, 10, 0.3));
  for (double a : {5.0, 20.0, 35.0, 45.0}) {
    for (double psi : {0.0, 70.0}) {
      const Vec3<R> u = UpFor<R>({a, 0, psi});
      const double c = ToDouble(u.y), s = std::hypot(ToDouble(u.x), ToDouble(u.z));
      const double lo = -5 * c + 4 * s,
                   hi = 5 * c - 4 * s;  // surface above the bottom, below the rim
      for (double q : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const double H = lo + q * (hi - lo);
        const double v = kPi * 16 * (H / c + 5);
        EXPECT_NEAR(Volume(cyl, u, H), v, 500 * tol) << a << " " << H;
        EXPECT_NEAR(Level(cyl, u, v), H, tol) << a << " " << H;
      }
    }
  }
}

TYPED_TEST(ContainerTest, TiltedCylinderMaxVolumeAndOutflowPoint) {
  using R = TypeParam;
  const double tol = Tolerance<R>::kClosed;
  const ContainerShape<R> cyl = ContainerShape_FromDesc<R>(CylinderDesc(4, 10, 0.3));
  for (double a : {0.0, 10.0, 30.0, 51.0, 52.0, 60.0, 75.0, 85.0, 89.0}) {
    for (double psi : {0.0, 25.0, 200.0}) {
      const Mat3<R> rot =
          Mat3_FromTilt<R>(Angle_FromDegreesE6(E6(a)), Angle{0}, Angle_FromDegreesE6(E6(psi)));
      const Vec3<R> u = Container_Up(rot);
      const double alpha = std::acos(std::min(1.0, ToDouble(u.y)));
      const double vm = CylinderMaxVolume(4, 10, alpha);
      EXPECT_NEAR(ToDouble(Container_MaxVolume(cyl, u)), vm,
                  2 * vm * Tolerance<R>::kMaxVolumeRel + 1e-4)
          << a << " " << psi;
      // F in the world: the rim point on the side the top tips to, whatever the heading.
      const D3 fw = ToD3(rot * Container_Outflow(cyl, u));
      const double th = a * kPi / 180;
      if (a > 0) {
        EXPECT_NEAR(fw.x, -4 * std::cos(th) - 5 * std::sin(th), 10 * tol) << a << " " << psi;
        EXPECT_NEAR(fw.y, -4 * std::sin(th) + 5 * std::cos(th), 10 * tol) << a << " " << psi;
        EXPECT_NEAR(fw.z, 0, 10 * tol) << a << " " << psi;
      }
      // The level at V_m is F's height.
      EXPECT_NEAR(ToDouble(Container_Level(cyl, u, Container_MaxVolume(cyl, u))),
                  ToDouble(Dot(Container_Outflow(cyl, u), u)), 10 * tol);
    }
  }
  // The same tilt about another axis holds the same: the level depends on the tilt only.
  const Vec3<R> ua = UpFor<R>({40, 0, 0}), ub = UpFor<R>({0, 40, 0});
  EXPECT_NEAR(ToDouble(Container_MaxVolume(cyl, ua)), ToDouble(Container_MaxVolume(cyl, ub)),
              502 * Tolerance<R>::kMaxVolumeRel);
  EXPECT_NEAR(Level(cyl, ua, 200), Level(cyl, ub, 200), 10 * tol);
}

TYPED_TEST(ContainerTest, TiltedBoxClosedForms) {
  using R = TypeParam;
  const double tol = Tolerance<R>::kClosed;
  const ContainerShape<R> tank = ContainerShape_FromDesc<R>(BoxDesc(30, 15, 20, 0.5));
  for (Tilt t :
       {Tilt{10, 0, 0}, Tilt{20, 0, 0}, Tilt{0, 15, 0}, Tilt{12, 8, 33}, Tilt{20, 0, 90}}) {
    const Vec3<R> u = UpFor<R>(t);
    const double ux = std::fabs(ToDouble(u.x)), uy = ToDouble(u.y), uz = std::fabs(ToDouble(u.z));
    // Side walls only: v = 4 hx hz (H / u_y + hy).
    const double lo = 15 * ux + 10 * uz - 7.5 * uy, hi = 7.5 * uy - 15 * ux - 10 * uz;
    for (double q : {0.0, 0.3, 0.7, 1.0}) {
      const double H = lo + q * (hi - lo), v = 600 * (H / uy + 7.5);
      EXPECT_NEAR(Volume(tank, u, H), v, 9000 * tol) << t.theta << " " << H;
      EXPECT_NEAR(Level(tank, u, v), H, tol) << t.theta << " " << H;
    }
    // F is the lowest rim corner, V_m the volume below it (side walls only here).
    const D3 f = ToD3(Container_Outflow(tank, u));
    const double hf = 7.5 * uy - 15 * ux - 10 * uz;
    EXPECT_NEAR(f.x * ToDouble(u.x) + f.y * uy + f.z * ToDouble(u.z), hf, tol);
    EXPECT_NEAR(ToDouble(Container_MaxVolume(tank, u)), 600 * (hf / uy + 7.5), 9000 * tol);
  }
  // Tilted about z by θ (tan θ <= b/a): V_m = a c (b - a/2 tan θ), F the middle of the low edge.
  const Vec3<R> u = UpFor<R>({20, 0, 0});
  const double tn = ToDouble(u.x) / ToDouble(u.y);
  EXPECT_NEAR(ToDouble(Container_MaxVolume(tank, u)), 600 * (15 - 15 * tn), 9000 * tol);
  const D3 f = ToD3(Container_Outflow(tank, u));
  EXPECT_NEAR(f.x, -15, tol);
  EXPECT_NEAR(f.z, 0, tol);
}

TYPED_TEST(ContainerTest, VolumeIsMonotoneAndLevelInvertsIt) {
  using R = TypeParam;
  // Fixed-point rounding makes v wobble by a few µL at most (cone frustums); float less.
  const double wobble = std::is_same<R, Fixed>::value   ? 0.01
                        : std::is_same<R, float>::value ? 1e-3
                                                        : 1e-7;
  for (const TestShape& ts : Shapes()) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    for (Tilt t :
         {Tilt{0, 0, 0}, Tilt{33, 0, 0}, Tilt{62, 11, 20}, Tilt{89, 0, 0}, Tilt{-120, 0, 5}}) {
      const Vec3<R> u = UpFor<R>(t);
      const double lo = ToDouble(Container_BottomHeight(shape, u));
      const double hf = ToDouble(Dot(Container_Outflow(shape, u), u));
      double previous = -1;
      for (int i = -2; i <= 202; ++i) {
        const double H = lo + (hf - lo) * i / 200.0;
        const double v = Volume(shape, u, H);
        EXPECT_GE(v, previous - wobble) << ts.name << " " << t.theta << " " << H;
        previous = std::max(previous, v);
        if (i > 0 && i < 200 && v >= 0.001) {
          // Round trip h(v(H)): as close as v's resolution allows (dv = area dH).
          const double h =
              ToDouble(Container_Level(shape, u, Container_Volume(shape, u, ToR<R>(H))));
          const double round_trip = std::is_same<R, double>::value ? 1e-6 : 2e-3;
          EXPECT_NEAR(h, H, round_trip) << ts.name << " " << t.theta;
        }
      }
    }
  }
}

TYPED_TEST(ContainerTest, UpsideDownHoldsNothing) {
  using R = TypeParam;
  for (const TestShape& ts : Shapes()) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    for (Tilt t : {Tilt{180, 0, 0}, Tilt{0, 180, 0}, Tilt{150, 0, 0}, Tilt{120, 30, 0}}) {
      const Vec3<R> u = UpFor<R>(t);
      SCOPED_TRACE(ts.name);
      EXPECT_EQ(ToDouble(Container_MaxVolume(shape, u)), 0.0) << t.theta;
      EXPECT_EQ(Volume(shape, u, 0), 0.0);
      EXPECT_EQ(Volume(shape, u, 100), 0.0);
      const double hf = ToDouble(Dot(Container_Outflow(shape, u), u));
      EXPECT_NEAR(Level(shape, u, 100), hf, 1e-3);
      EXPECT_NEAR(Level(shape, u, 0), ToDouble(Container_BottomHeight(shape, u)), 1e-9);
    }
  }
}

TYPED_TEST(ContainerTest, LyingOnItsSide) {
  using R = TypeParam;
  const Vec3<R> u = UpFor<R>({90, 0, 0});
  const std::vector<TestShape> shapes = Shapes();
  // A cylinder, a widening glass and a box lying down have their rim at the bottom: nothing.
  for (int k : {0, 1, 3}) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(shapes[k].desc);
    EXPECT_NEAR(ToDouble(Container_MaxVolume(shape, u)), 0.0, 1e-4) << shapes[k].name;
  }
  // A narrowing bottle (r 5 -> 2) and the flask hold what lies below their opening.
  for (int k : {2, 4}) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(shapes[k].desc);
    const RefShape ref = RefShape::From(shapes[k].desc);
    const RefAt g(ref, ToD3(u));
    const double vm = g.MaxVolume();
    EXPECT_GT(vm, 10.0);
    EXPECT_NEAR(ToDouble(Container_MaxVolume(shape, u)), vm, vm * Tolerance<R>::kMaxVolumeRel);
    for (double q : {0.01, 0.3, 0.9}) {
      const R v = ToR<R>(q * vm);
      EXPECT_NEAR(ToDouble(Container_Level(shape, u, v)), g.Level(ToDouble(v)),
                  Tolerance<R>::kLevel)
          << shapes[k].name << " " << q;
    }
  }
}

TYPED_TEST(ContainerTest, EmptyAndFull) {
  using R = TypeParam;
  for (const TestShape& ts : Shapes()) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    for (Tilt t : {Tilt{0, 0, 0}, Tilt{30, 0, 0}, Tilt{70, 10, 40}}) {
      const Vec3<R> u = UpFor<R>(t);
      SCOPED_TRACE(ts.name);
      const R bottom = Container_BottomHeight(shape, u);
      const R hf = Dot(Container_Outflow(shape, u), u);
      const R vm = Container_MaxVolume(shape, u);
      EXPECT_EQ(Container_Level(shape, u, R()), bottom);
      EXPECT_EQ(Container_Level(shape, u, -FromInt<R>(5)), bottom);
      EXPECT_NEAR(ToDouble(Container_Level(shape, u, vm)), ToDouble(hf), 1e-4);
      EXPECT_NEAR(ToDouble(Container_Level(shape, u, vm * 2)), ToDouble(hf), 1e-4);
      EXPECT_EQ(ToDouble(Container_Volume(shape, u, bottom - FromInt<R>(1))), 0.0);
      EXPECT_EQ(ToDouble(Container_Volume(shape, u, bottom)), 0.0);
      EXPECT_EQ(ToDouble(Container_Volume(shape, u, hf + FromInt<R>(5))), ToDouble(vm));
      EXPECT_EQ(ToDouble(Container_Volume(shape, u, FromInt<R>(30000))), ToDouble(vm));
      EXPECT_EQ(ToDouble(Container_Volume(shape, u, -FromInt<R>(30000))), 0.0);
      if (t.theta == 0) {
        EXPECT_NEAR(ToDouble(vm), ToDouble(shape.capacity), 1e-6);
      }
    }
  }
}

TYPED_TEST(ContainerTest, OuterVolume) {
  using R = TypeParam;
  const double tol = Tolerance<R>::kClosed;
  const Vec3<R> up = UpFor<R>({0, 0, 0});
  // Upright: the outer cylinder (r + wall) from wall below the inner bottom to the rim.
  const ContainerShape<R> cyl = ContainerShape_FromDesc<R>(CylinderDesc(4, 10, 0.3));
  for (double H = -6; H <= 6; H += 0.5) {
    const double v = kPi * 4.3 * 4.3 * std::min(std::max(H + 5.3, 0.0), 10.3);
    EXPECT_NEAR(ToDouble(Container_OuterVolume(cyl, up, ToR<R>(H))), v, 600 * tol) << H;
  }
  const ContainerShape<R> tank = ContainerShape_FromDesc<R>(BoxDesc(30, 15, 20, 0.5));
  for (double H = -9; H <= 9; H += 1.5) {
    const double v = 31 * 21 * std::min(std::max(H + 8, 0.0), 15.5);
    EXPECT_NEAR(ToDouble(Container_OuterVolume(tank, up, ToR<R>(H))), v, 10000 * tol) << H;
  }
  // Tilted, against the reference; never below the inner volume; not clamped by V_m.
  for (const TestShape& ts : Shapes()) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    const RefShape ref = RefShape::From(ts.desc);
    for (Tilt t : {Tilt{25, 0, 0}, Tilt{70, 20, 30}, Tilt{130, 0, 0}}) {
      const Vec3<R> u = UpFor<R>(t);
      const RefAt g(ref, ToD3(u));
      const double lo = g.Bottom() - 1, hi = -lo;
      for (double q = 0; q <= 1.0; q += 0.125) {
        const R H = ToR<R>(lo + q * (hi - lo));
        const double out = ToDouble(Container_OuterVolume(shape, u, H));
        EXPECT_NEAR(out, g.Outer(ToDouble(H)), Tolerance<R>::kVolume + 2e-6 * ref.capacity)
            << ts.name << " " << t.theta << " " << q;
        EXPECT_GE(out + Tolerance<R>::kVolume, g.RawVolume(ToDouble(H)));
      }
    }
  }
}

TYPED_TEST(ContainerTest, LargeShapesStayInRange) {
  // Q16.16 holds 32767: a 200 x 200 cm tray or a 150 cm disc (within the scene's 30 L) must not
  // overflow any intermediate (the sanitizer build traps on a wrap), and an outer volume beyond
  // the range saturates (Fixed) instead of wrapping.
  using R = TypeParam;
  const std::vector<ContainerDesc> descs = {
      BoxDesc(200, 0.7, 200, 0.2), CylinderDesc(150, 0.4, 0.2), FrustumDesc(100, 120, 0.6, 0.5),
      CylinderDesc(20, 23, 20)};
  for (const ContainerDesc& d : descs) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(d);
    const RefShape ref = RefShape::From(d);
    for (Tilt t : {Tilt{0, 0, 0}, Tilt{0.05, 0.03, 10}, Tilt{0.2, 0, 0}, Tilt{1, 0.5, 10},
                   Tilt{45, 0, 0}, Tilt{90, 0, 0}}) {
      const Vec3<R> u = UpFor<R>(t);
      const RefAt g(ref, ToD3(u));
      const double vm = g.MaxVolume();
      // In level terms (volume error / section area): Q16.16 rounds sin(tilt) to 1.5e-5,
      // which a 150 cm lever turns into 2.4 µm of level but 20 mL of a 70 000 cm² surface.
      const double hf_ref = g.OutflowHeight();
      const double section = (g.RawVolume(hf_ref) - g.RawVolume(hf_ref - 1e-3)) / 1e-3;
      EXPECT_NEAR(ToDouble(Container_MaxVolume(shape, u)), vm, 5e-4 * section + 1e-3) << t.theta;
      for (double q : {0.01, 0.5, 0.99}) {
        if (vm < 1) break;
        const R v = ToR<R>(q * vm);
        EXPECT_NEAR(ToDouble(Container_Level(shape, u, v)), g.Level(ToDouble(v)), 2e-3) << t.theta;
      }
      const double lo = g.Bottom(), hf = g.OutflowHeight();
      for (double q = 0; q <= 1; q += 0.125) {
        const R H = ToR<R>(lo + q * (hf - lo));
        const double h = ToDouble(H);
        const double area = (g.RawVolume(h + 5e-4) - g.RawVolume(h - 5e-4)) / 1e-3;
        EXPECT_NEAR(ToDouble(Container_Volume(shape, u, H)), g.Volume(h), 5e-4 * area + 1e-3)
            << t.theta << " " << q;
      }
      for (double H : {-300.0, -1.0, 0.0, 0.1, 30.0, 300.0}) {
        const double out = ToDouble(Container_OuterVolume(shape, u, ToR<R>(H)));
        const double expect = std::min(g.Outer(H), ToDouble(Huge<R>()));
        EXPECT_NEAR(out, expect, 1e-3 * std::max(expect, 1.0) + 0.05) << t.theta << " " << H;
      }
    }
  }
}

TYPED_TEST(ContainerTest, QualityKnob) {
  // More Gauss nodes per cut cone frustum, smaller error (the glass at a pouring tilt).
  using R = TypeParam;
  const TestShape glass = Shapes()[1];
  double previous = 1e9;
  for (int nodes : {2, 4, 8}) {
    ContainerShape<R> shape = ContainerShape_FromDesc<R>(glass.desc);
    shape.nodes = nodes;
    const RefShape ref = RefShape::From(glass.desc);
    double worst = 0;
    for (double a : {20.0, 45.0, 58.0, 80.0}) {
      const Vec3<R> u = UpFor<R>({a, 0, 0});
      const RefAt g(ref, ToD3(u));
      for (double q = 0.05; q < 1; q += 0.1) {
        const double H = g.Bottom() + q * (g.OutflowHeight() - g.Bottom());
        worst = std::max(worst, std::fabs(Volume(shape, u, H) - g.Volume(ToDouble(ToR<R>(H)))));
      }
    }
    EXPECT_LT(worst, previous) << nodes;
    previous = worst;
  }
  EXPECT_LT(previous, 0.02);
}

TYPED_TEST(ContainerTest, LevelFromAGuessAgreesWithLevel) {
  // Whatever the guess (the previous level, a wild one, none), the same level.
  using R = TypeParam;
  for (const TestShape& ts : Shapes()) {
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    for (Tilt t : {Tilt{0, 0, 0}, Tilt{35, 0, 10}, Tilt{75, 20, 0}}) {
      const Vec3<R> u = UpFor<R>(t);
      const R vm = Container_MaxVolume(shape, u);
      for (double q : {0.001, 0.2, 0.6, 0.97}) {
        const R v = ToR<R>(q * ToDouble(vm));
        const double h = ToDouble(Container_Level(shape, u, v));
        const R near = Container_Level(shape, u, ToR<R>(q * 1.02 * ToDouble(vm)));
        for (R guess : {near, Huge<R>(), -Huge<R>(), R(), ToR<R>(h + 0.5)}) {
          EXPECT_NEAR(ToDouble(Container_LevelFrom(shape, u, v, vm, guess)), h,
                      Tolerance<R>::kLevel)
              << ts.name << " " << t.theta << " " << q;
        }
      }
    }
  }
}

TYPED_TEST(ContainerTest, ContainsPoints) {
  using R = TypeParam;
  const std::vector<TestShape> shapes = Shapes();
  const ContainerShape<R> cyl = ContainerShape_FromDesc<R>(shapes[0].desc);
  EXPECT_TRUE(Container_Contains(cyl, ToR3<R>(0, 0, 0)));
  EXPECT_TRUE(Container_Contains(cyl, ToR3<R>(2.8, 4.9, -2.8)));
  EXPECT_FALSE(Container_Contains(cyl, ToR3<R>(2.9, 0, 2.9)));
  EXPECT_FALSE(Container_Contains(cyl, ToR3<R>(0, 5.1, 0)));
  EXPECT_FALSE(Container_Contains(cyl, ToR3<R>(0, -5.1, 0)));
  const ContainerShape<R> flask = ContainerShape_FromDesc<R>(shapes[4].desc);
  EXPECT_TRUE(Container_Contains(flask, ToR3<R>(4.9, -7, 0)));
  EXPECT_FALSE(Container_Contains(flask, ToR3<R>(2, 5, 0)));  // the neck is 1.5 wide
  EXPECT_TRUE(Container_Contains(flask, ToR3<R>(0, 7.9, 1.4)));
  EXPECT_TRUE(Container_Contains(flask, ToR3<R>(3.2, 0, 0)));  // the shoulder: r = 3.25 at z = 8
  EXPECT_FALSE(Container_Contains(flask, ToR3<R>(3.3, 0, 0)));
  const ContainerShape<R> tank = ContainerShape_FromDesc<R>(shapes[3].desc);
  EXPECT_TRUE(Container_Contains(tank, ToR3<R>(14.9, -7.4, 9.9)));
  EXPECT_FALSE(Container_Contains(tank, ToR3<R>(15.1, 0, 0)));
  EXPECT_FALSE(Container_Contains(tank, ToR3<R>(0, 0, -10.1)));
}

TEST(ContainerFixed, ResultsArePinnedAcrossArchitectures) {
  // Fixed results are bit-identical on every machine (CI runs this under qemu for arm64 and
  // armhf). The constant is the x86-64 result; a deliberate change of the method (or of the
  // core's trigonometry) changes it, and then it is updated here for all targets at once.
  uint64_t hash = 1469598103934665603u;  // FNV-1a over the raw values
  auto mix = [&hash](Fixed v) {
    for (int i = 0; i < 4; ++i) {
      hash ^= (static_cast<uint32_t>(v.raw()) >> (8 * i)) & 0xffu;
      hash *= 1099511628211u;
    }
  };
  for (const TestShape& ts : Shapes()) {
    const ContainerShape<Fixed> shape = ContainerShape_FromDesc<Fixed>(ts.desc);
    for (double a = 0; a <= 180; a += 15) {
      const Vec3<Fixed> u = UpFor<Fixed>({a, a / 7, a / 3});
      const Vec3<Fixed> f = Container_Outflow(shape, u);
      const Fixed vm = Container_MaxVolume(shape, u);
      mix(f.x), mix(f.y), mix(f.z), mix(vm), mix(Container_BottomHeight(shape, u));
      for (int q = 0; q <= 8; ++q) {
        mix(Container_Level(shape, u,
                            Fixed::FromRaw(static_cast<int32_t>(int64_t{vm.raw()} * q / 8))));
        const Fixed H = Fixed::FromRatio(q - 4, 1) * 2;
        mix(Container_Volume(shape, u, H));
        mix(Container_OuterVolume(shape, u, H));
      }
    }
  }
  EXPECT_EQ(hash, UINT64_C(0x34b83f3e182eabaf)) << std::hex << hash;
}

// ---- The accuracy/cost table (docs/accuracy.md) ---------------------------------------------

template <class R>
double NanosecondsPerLevel(const ContainerShape<R>& shape, const std::vector<LevelCall>& calls) {
  std::vector<std::pair<Vec3<R>, R>> in;
  for (const LevelCall& c : calls) in.push_back({ToR3<R>(c.u.x, c.u.y, c.u.z), ToR<R>(c.v)});
  const size_t count = in.size();
  std::vector<double> runs;
  double sink = 0;
  for (int run = 0; run < 5; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    R acc = R();
    for (size_t i = 0; i < count; ++i) {
      const auto& c = in[i % in.size()];
      acc += Container_Level(shape, c.first, c.second);
    }
    const auto t1 = std::chrono::steady_clock::now();
    sink += ToDouble(acc);
    runs.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                   static_cast<double>(count));
  }
  std::sort(runs.begin(), runs.end());
  return sink == 12345.678 ? 0 : runs[2];
}

/// The same calls through Container_LevelFrom as a stepping world would make them: V_m known,
/// and the level of the previous step (here: of a volume 1% smaller) as the guess.
template <class R>
double NanosecondsPerWarmLevel(const ContainerShape<R>& shape,
                               const std::vector<LevelCall>& calls) {
  struct In {
    Vec3<R> u;
    R v, vm, guess;
  };
  std::vector<In> in;
  for (const LevelCall& c : calls) {
    const Vec3<R> u = ToR3<R>(c.u.x, c.u.y, c.u.z);
    const R vm = Container_MaxVolume(shape, u);
    in.push_back({u, ToR<R>(c.v), vm, Container_Level(shape, u, ToR<R>(c.v * 0.99))});
  }
  const size_t count = in.size();
  std::vector<double> runs;
  double sink = 0;
  for (int run = 0; run < 5; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    R acc = R();
    for (size_t i = 0; i < count; ++i) {
      const In& c = in[i % in.size()];
      acc += Container_LevelFrom(shape, c.u, c.v, c.vm, c.guess);
    }
    const auto t1 = std::chrono::steady_clock::now();
    sink += ToDouble(acc);
    runs.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                   static_cast<double>(count));
  }
  std::sort(runs.begin(), runs.end());
  return sink == 12345.678 ? 0 : runs[2];
}

template <class R>
void PrintRows() {
  std::vector<TestShape> shapes = Shapes();
  for (const TestShape& ts : BigShapes()) shapes.push_back(ts);
  for (const TestShape& ts : shapes) {
    const bool box = ts.desc.shape == Shape::kBox;
    std::vector<LevelCall> calls;
    const SweepStats st = Sweep<R>(ts, Tilts(box, 10), HeightFractions(false), &calls);
    const ContainerShape<R> shape = ContainerShape_FromDesc<R>(ts.desc);
    std::printf("| %-6s | %-7s | %8.5f | %8.6f | %8.1e | %8.1e | %8.1e | %7.0f | %7.0f |\n",
                RealName<R>(), ts.name, st.level_max() * 10, st.level_median() * 10, st.vm_rel_max,
                st.volume_max, st.f_max * 10, NanosecondsPerLevel(shape, calls),
                NanosecondsPerWarmLevel(shape, calls));
  }
}

TEST(ContainerAccuracy, PrintTable) {
  std::printf(
      "Container_Level against the reference: tilts 0..180 degrees in 10 degree steps and 1, 45, "
      "85, 89, 89.9, 90, 90.1, 91, 179; headings 0, 37 (boxes 0, 30, 45 and three tilts about "
      "both axes); 17 heights from the bottom to F (volumes below 1 uL skipped) and 1 uL, V_m; "
      "%d Gauss nodes per cut cone frustum. ns: median of 5 runs over the sweep's calls; "
      "LevelFrom: with V_m given and the level of 1%% less volume as the guess.\n",
      kContainerDefaultNodes);
  std::printf(
      "| real   | shape  | level max mm | level median mm | V_m rel max | volume max mL "
      "| F max mm | ns/Level | ns/LevelFrom |\n");
  std::printf(
      "|--------|--------|----------|----------|----------|----------|----------|---------|"
      "---------|\n");
  PrintRows<Fixed>();
  PrintRows<float>();
  PrintRows<double>();
}

}  // namespace
}  // namespace test_container
}  // namespace shizuku
