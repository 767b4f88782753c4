#include "platform/input/input_control.h"

#include <cmath>

namespace shizuku {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

double E6(Dec d) {
  return static_cast<double>(d.e6) / 1e6;
}

double Dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// R v for R = Rz(theta) Rx(phi) Ry(psi) (vec.h's Mat3_FromTilt), angles in degrees.
void Rotate(const double ang[3], const double v[3], double out[3]) {
  const double ct = std::cos(ang[0] * kDegree), st = std::sin(ang[0] * kDegree);
  const double cf = std::cos(ang[1] * kDegree), sf = std::sin(ang[1] * kDegree);
  const double cp = std::cos(ang[2] * kDegree), sp = std::sin(ang[2] * kDegree);
  const double x1 = cp * v[0] + sp * v[2], y1 = v[1], z1 = -sp * v[0] + cp * v[2];
  const double y2 = cf * y1 - sf * z1, z2 = sf * y1 + cf * z1;
  out[0] = ct * x1 - st * y2;
  out[1] = st * x1 + ct * y2;
  out[2] = z2;
}

int64_t ToE6(double v) {
  return static_cast<int64_t>(std::llround(v * 1e6));
}

double WrapDegrees(double a) {
  if (!std::isfinite(a)) return 0;  // never from a parsed record; never loop on it either
  return std::remainder(a, 360.0);  // exact, in [-180, 180]
}

// The pose (or rod) command for object i's present pose, after keeping it above the table; the
// control then works on from exactly the numbers it sent.
bool Emit(Control* c, int i, InputRecord* out) {
  // Inside what a log may hold (a steep drag ray, a large tracker scale can reach far).
  for (int k = 0; k < 3; ++k) {
    c->pos[i][k] = std::fmax(-kInputLogMaxCm, std::fmin(kInputLogMaxCm, c->pos[i][k]));
  }
  InputRecord r{};
  const bool rod = Control_IsRod(c, i);
  r.kind = rod ? InputKind::kRodPose : InputKind::kPose;
  r.index = rod ? i - c->container_count : i;
  // The angles as sent first, then the height for them; then the position as sent, a
  // millionth of a cm up if its rounding took the lowest point under the table.
  for (int k = 0; k < 3; ++k) {
    r.deg_e6[k] = ToE6(c->ang[i][k]);
    c->ang[i][k] = static_cast<double>(r.deg_e6[k]) / 1e6;
  }
  const double lowest = Control_LowestPoint(c, i, c->pos[i], c->ang[i]);
  if (lowest < c->ground_y) c->pos[i][1] += c->ground_y - lowest;
  if (c->pos[i][1] > kInputLogMaxCm) c->pos[i][1] = kInputLogMaxCm;
  for (int k = 0; k < 3; ++k) {
    r.pos_e6[k] = ToE6(c->pos[i][k]);
    c->pos[i][k] = static_cast<double>(r.pos_e6[k]) / 1e6;
  }
  if (Control_LowestPoint(c, i, c->pos[i], c->ang[i]) < c->ground_y - 1e-9 &&
      r.pos_e6[1] < ToE6(kInputLogMaxCm)) {
    c->pos[i][1] = static_cast<double>(++r.pos_e6[1]) / 1e6;
  }
  c->held[i] = true;
  *out = r;
  return true;
}

}  // namespace

void Control_Init(Control* c, const SceneDesc& scene) {
  *c = Control{};
  c->container_count = scene.container_count;
  c->ground_y = E6(scene.ground_y);
  c->selected = -1;
  for (int i = 0; i < scene.container_count; ++i) {
    const ContainerDesc& d = scene.containers[i];
    c->movable[i] = d.movable;
    c->shape[i] = d.shape;
    const double w = c->wall[i] = E6(d.wall);
    // The inner profile as (z from the inner bottom, radius) points.
    double z[kMaxProfilePoints], r[kMaxProfilePoints];
    int n = 0;
    switch (d.shape) {
      case Shape::kCylinder:
      case Shape::kFrustum: {
        const bool cyl = d.shape == Shape::kCylinder;
        n = 2;
        z[0] = 0, z[1] = E6(d.height);
        r[0] = E6(cyl ? d.radius : d.radius_bottom);
        r[1] = E6(cyl ? d.radius : d.radius_top);
        break;
      }
      case Shape::kProfile:
        n = d.profile_count < kMaxProfilePoints ? d.profile_count : kMaxProfilePoints;
        for (int k = 0; k < n; ++k) z[k] = E6(d.profile_z[k]), r[k] = E6(d.profile_r[k]);
        break;
      case Shape::kBox:
        c->half[i][0] = E6(d.size.x) / 2;
        c->half[i][1] = E6(d.size.y) / 2;
        c->half[i][2] = E6(d.size.z) / 2;
        break;
    }
    if (d.shape == Shape::kBox) {
      const double hx = c->half[i][0] + w, hy = c->half[i][1] + w, hz = c->half[i][2] + w;
      c->radius[i] = std::sqrt(hx * hx + hy * hy + hz * hz);
    } else if (n > 0) {
      // C is the midpoint of the inner axis; the outer bottom lies a wall below the inner one.
      const double half_height = z[n - 1] / 2;
      c->ring_count[i] = n + 1;
      c->ring_y[i][0] = -half_height - w;
      c->ring_r[i][0] = r[0] + w;
      for (int k = 0; k < n; ++k) {
        c->ring_y[i][k + 1] = z[k] - half_height;
        c->ring_r[i][k + 1] = r[k] + w;
      }
      for (int k = 0; k <= n; ++k) {
        c->radius[i] = std::fmax(c->radius[i], std::hypot(c->ring_y[i][k], c->ring_r[i][k]));
      }
    }
    c->pos[i][0] = E6(d.position.x);
    c->pos[i][1] = E6(d.position.y);
    c->pos[i][2] = E6(d.position.z);
    c->ang[i][0] = E6(d.theta);
    c->ang[i][1] = E6(d.phi);
    c->ang[i][2] = E6(d.heading);
    if (c->selected < 0 && d.movable) c->selected = i;
  }
  // The rods after the containers: solid cylinders (no wall), their end discs as rings.
  c->rod_count = scene.rod_count;
  c->object_count = scene.container_count + scene.rod_count;
  for (int k = 0; k < scene.rod_count; ++k) {
    const RodDesc& d = scene.rods[k];
    const int i = scene.container_count + k;
    c->movable[i] = d.movable;
    c->shape[i] = Shape::kCylinder;
    c->wall[i] = 0;
    const double half_length = E6(d.length) / 2, radius = E6(d.radius);
    c->ring_count[i] = 2;
    c->ring_y[i][0] = -half_length, c->ring_y[i][1] = half_length;
    c->ring_r[i][0] = c->ring_r[i][1] = radius;
    c->radius[i] = std::hypot(half_length, radius);
    c->pos[i][0] = E6(d.position.x);
    c->pos[i][1] = E6(d.position.y);
    c->pos[i][2] = E6(d.position.z);
    c->ang[i][0] = E6(d.theta);
    c->ang[i][1] = E6(d.phi);
    c->ang[i][2] = E6(d.heading);
    if (c->selected < 0 && d.movable) c->selected = i;
  }
}

void Control_Reset(Control* c) {
  for (int i = 0; i < c->object_count; ++i) c->held[i] = false;
  c->dragging = false;
}

namespace {

// The rod i under the ray: the ray's parameter at its closest approach to the rod's axis
// (a segment), or -1 if it passes farther than the pick distance.
double RodHit(const Control* c, int i, const ControlRay& ray) {
  const double up[3] = {0, 1, 0};
  double a[3];
  Rotate(c->ang[i], up, a);
  const double half = c->ring_y[i][1];
  const double reach = std::fmax(kRodPickCm, c->ring_r[i][0]);
  // Closest points of the ray o + t d and the axis p + s a, s within +-half.
  const double w[3] = {ray.origin[0] - c->pos[i][0], ray.origin[1] - c->pos[i][1],
                       ray.origin[2] - c->pos[i][2]};
  const double b = Dot(ray.dir, a), dd = Dot(ray.dir, w), e = Dot(a, w);
  const double denom = 1 - b * b;  // |d| = |a| = 1
  double s = denom > 1e-12 ? (e - b * dd) / denom : 0;
  s = std::fmax(-half, std::fmin(half, s));
  // The ray's nearest point to that axis point.
  const double q[3] = {c->pos[i][0] + a[0] * s - ray.origin[0],
                       c->pos[i][1] + a[1] * s - ray.origin[1],
                       c->pos[i][2] + a[2] * s - ray.origin[2]};
  const double t = Dot(q, ray.dir);
  if (!(t > 0)) return -1;
  const double d2 = Dot(q, q) - t * t;
  return d2 <= reach * reach ? t : -1;
}

}  // namespace

int Control_Pick(const Control* c, const ControlRay& ray) {
  int best = -1;
  double best_t = 1e300;
  for (int i = c->container_count; i < c->object_count; ++i) {
    if (!c->movable[i]) continue;
    const double t = RodHit(c, i, ray);
    if (t > 0 && t < best_t) best_t = t, best = i;
  }
  if (best >= 0) return best;
  for (int i = 0; i < c->container_count; ++i) {
    if (!c->movable[i]) continue;
    const double oc[3] = {c->pos[i][0] - ray.origin[0], c->pos[i][1] - ray.origin[1],
                          c->pos[i][2] - ray.origin[2]};
    const double t = Dot(oc, ray.dir);
    const double d2 = Dot(oc, oc) - t * t;
    if (t > 0 && d2 <= c->radius[i] * c->radius[i] && t < best_t) best_t = t, best = i;
  }
  return best;
}

void Control_CycleSelection(Control* c) {
  for (int k = 1; k <= c->object_count; ++k) {
    const int i = ((c->selected < 0 ? -1 : c->selected) + k) % c->object_count;
    if (c->movable[i]) {
      c->selected = i;
      return;
    }
  }
}

const char* Control_SelectedName(const Control* c, const SceneDesc& scene) {
  const int i = c->selected;
  if (i < 0 || i >= c->object_count) return "";
  if (Control_IsRod(c, i)) {
    const int k = i - c->container_count;
    return k < scene.rod_count ? scene.rods[k].name : "";
  }
  return i < scene.container_count ? scene.containers[i].name : "";
}

namespace {

bool Hit(const Control* c, const ControlRay& ray, double hit[3]) {
  const double denom = Dot(ray.dir, c->plane_normal);
  if (std::fabs(denom) < 1e-6) return false;
  const double t = (c->plane_d - Dot(ray.origin, c->plane_normal)) / denom;
  if (!(t > 0)) return false;
  for (int k = 0; k < 3; ++k) hit[k] = ray.origin[k] + ray.dir[k] * t;
  return true;
}

}  // namespace

bool Control_BeginDrag(Control* c, const ControlRay& ray, const double view_dir[3]) {
  const int i = c->selected;
  if (i < 0 || !c->movable[i]) return false;
  // A vertical plane through C facing the camera: its normal is the horizontal part of the
  // viewing direction (looking straight down, any vertical plane will do).
  double n[3] = {view_dir[0], 0, view_dir[2]};
  double len = std::sqrt(n[0] * n[0] + n[2] * n[2]);
  if (len < 1e-6) n[0] = 0, n[2] = 1, len = 1;
  for (int k = 0; k < 3; ++k) c->plane_normal[k] = n[k] / len;
  c->plane_d = Dot(c->pos[i], c->plane_normal);
  double hit[3];
  if (!Hit(c, ray, hit)) return false;
  for (int k = 0; k < 3; ++k) c->offset[k] = c->pos[i][k] - hit[k];
  c->dragging = true;
  return true;
}

bool Control_Drag(Control* c, const ControlRay& ray, InputRecord* out) {
  const int i = c->selected;
  if (!c->dragging || i < 0) return false;
  double hit[3];
  if (!Hit(c, ray, hit)) return false;
  for (int k = 0; k < 3; ++k) c->pos[i][k] = hit[k] + c->offset[k];
  return Emit(c, i, out);
}

void Control_EndDrag(Control* c) {
  c->dragging = false;
}

bool Control_Tilt(Control* c, double dtheta, double dphi, InputRecord* out) {
  const int i = c->selected;
  if (i < 0 || !c->movable[i]) return false;
  c->ang[i][0] = WrapDegrees(c->ang[i][0] + dtheta);
  c->ang[i][1] = WrapDegrees(c->ang[i][1] + dphi);
  return Emit(c, i, out);
}

bool Control_SetPose(Control* c, int i, const double pos[3], const double ang[3],
                     InputRecord* out) {
  if (i < 0 || i >= c->object_count || !c->movable[i]) return false;
  for (int k = 0; k < 3; ++k) c->pos[i][k] = pos[k], c->ang[i][k] = WrapDegrees(ang[k]);
  return Emit(c, i, out);
}

double Control_LowestPoint(const Control* c, int i, const double pos[3], const double ang[3]) {
  const double w = c->wall[i];
  if (c->shape[i] == Shape::kBox) {
    double lowest = 1e300;
    for (int k = 0; k < 8; ++k) {
      const double v[3] = {(k & 1) ? c->half[i][0] + w : -c->half[i][0] - w,
                           (k & 2) ? c->half[i][1] : -c->half[i][1] - w,
                           (k & 4) ? c->half[i][2] + w : -c->half[i][2] - w};
      double r[3];
      Rotate(ang, v, r);
      lowest = std::fmin(lowest, pos[1] + r[1]);
    }
    return lowest;
  }
  // The lowest point of a circle of radius r about centre m with axis a: m.y - r |a x y|.
  const double up[3] = {0, 1, 0};
  double a[3];
  Rotate(ang, up, a);
  const double spread = std::sqrt(std::fmax(0.0, 1 - a[1] * a[1]));
  double lowest = 1e300;
  for (int k = 0; k < c->ring_count[i]; ++k) {
    lowest = std::fmin(lowest, pos[1] + a[1] * c->ring_y[i][k] - c->ring_r[i][k] * spread);
  }
  return lowest < 1e300 ? lowest : pos[1];
}

}  // namespace shizuku
