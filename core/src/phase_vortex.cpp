// Phase "stirring" (MODEL.md §5, thesis 2.4.1): rods and dipped containers that pass through
// a liquid's surface push waves ahead of them (with `waves`) and spin the liquid up (with
// `vortex`); the spin decays by Ekman spin-down, and the surface takes the Rankine combined
// vortex's dip about the grid's centre, with the waves carried round on the swirl.
//
// Spin-up: the stirrer's drag on the liquid, F = C_d rho (2 r_b l) |dv| dv / 2 (a cylinder of
// radius r_b across a flow, l of it immersed, dv its speed relative to the swirl at its
// orbit r), turns the liquid's rotation, I = rho pi R^4 d / 2 for a section of radius R and
// depth d: dOmega/dt = (2 C_d / pi) r_b l r |dv| dv / (R^4 d), never past the stirrer's own
// angular speed. The core radius follows the stirrer's orbit radius (plus its own radius)
// within ModelParams::core_time. Spin-down: the bottom's Ekman layer, tau = d / sqrt(nu Omega).
#include "waves_internal.h"

namespace shizuku {

using waves_detail::CellAt;
using waves_detail::CellOffset;
using waves_detail::ClampUnits;
using waves_detail::FromUnits;
using waves_detail::Rebalance;
using waves_detail::ToUnits;

namespace {

// Something crossing a surface: where, how fast (horizontal), its radius and how deep.
template <class R>
struct Stirrer {
  Vec3<R> at;
  Vec3<R> velocity;
  R radius;
  R immersed;
};

constexpr int kMaxStirrers = kMaxRods + kMaxContainers;

// Makes the wet cells' values of `a` sum to zero exactly (the rounding's remainder spread).
template <class R>
void ZeroSum(const WaveField<R>& f, int32_t* a) {
  int64_t sum = 0;
  for (int k = 0; k < f.n * f.n; ++k) sum += f.wet[k] ? a[k] : 0;
  waves_detail::TakeEvenly(f, a, sum);
}

// A value of the grid `a` at a point (cm from the grid's centre), bilinear over the places
// where `open(index)` holds; `own` where none is near. `shift_i` and `shift_j` place the
// values: 0 at the cells' centres (u), 1/2 on the +x faces (qx) or the +z faces (qz).
template <class R, class Open>
int32_t SampleAt(const WaveField<R>& f, const int32_t* a, Open open, R x, R z, R shift_i, R shift_j,
                 int32_t own) {
  const R half = FromInt<R>(f.n) * Lit<R>(0.5) - Lit<R>(0.5);
  const R fi = x / f.cell + half - shift_i, fj = z / f.cell + half - shift_j;
  const int i0 = waves_detail::FloorInt(fi), j0 = waves_detail::FloorInt(fj);
  const R ti = fi - FromInt<R>(i0), tj = fj - FromInt<R>(j0);
  const R one = FromInt<R>(1);
  R sum{}, weight{};
  for (int dj = 0; dj < 2; ++dj) {
    for (int di = 0; di < 2; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= f.n || j >= f.n || !open(j * f.n + i)) continue;
      const R wgt = (di ? ti : one - ti) * (dj ? tj : one - tj);
      sum += FromUnits<R>(a[j * f.n + i]) * wgt;
      weight += wgt;
    }
  }
  if (!(weight > Lit<R>(0.01))) return own;
  return ToUnits(sum / weight);
}

}  // namespace

template <class R>
void WorldPhases<R>::Stir(W& w) {
  const R zero{}, one = FromInt<R>(1);
  const R g = w.gravity_abs_y_;
  const R hz = FromInt<R>(w.step_hz_);
  const bool waves = (w.features_ & kFeatureWaves) != 0;
  const bool vortex = (w.features_ & kFeatureVortex) != 0;
  for (int r = 0; r < w.rod_count_; ++r) w.rods_[r].in_container = kNotDipped;
  for (int index = 0; index < w.container_count_; ++index) {
    ContainerState<R>& c = w.containers_[index];
    if (c.surface == nullptr) continue;
    WaveField<R>& f = *c.surface;
    f.bumps = 0;
    if (f.wet_count == 0) {
      f.omega = zero;
      f.dip = zero;
      continue;
    }
    const int n = f.n, cells = n * n;
    // What crosses this surface: rods whose axis passes through it inside the container,
    // and containers dipped into it.
    Stirrer<R> stirrers[kMaxStirrers];
    int count = 0;
    const R surface_y = f.centre.y;
    for (int r = 0; r < w.rod_count_; ++r) {
      RodState<R>& rod = w.rods_[r];
      const Vec3<R> half = rod.rotation.c1 * (rod.length * Lit<R>(0.5));
      const Vec3<R> a = rod.pose.position - half, b = rod.pose.position + half;
      if ((a.y < surface_y) == (b.y < surface_y)) continue;  // not across (no product: it may wrap)
      const Vec3<R> at = a + (b - a) * ((surface_y - a.y) / (b.y - a.y));
      const int k = CellAt(f, at.x, at.z);
      if (k < 0 || !f.wet[k]) continue;
      const Vec3<R> arm = at - rod.pose.position;
      // The rod's point there a step ago (its centre's motion and its turning).
      const Vec3<R> before = rod.previous_rotation * rod.rotation.TransposeMul(arm);
      Vec3<R> v = LimitSpeed(SatAdd(rod.velocity, SatScale(arm - before, hz)));
      v.y = zero;
      rod.in_container = static_cast<int8_t>(index);
      rod.at_surface = at;
      rod.surface_velocity = v;
      rod.immersed = Min(surface_y - Min(a.y, b.y), Max(f.depth, rod.radius));
      stirrers[count++] = {at, v, rod.radius, rod.immersed};
    }
    for (int i = 0; i < w.container_count_; ++i) {
      const ContainerState<R>& ci = w.containers_[i];
      if (ci.dipped_into != index) continue;
      const Vec3<R> at = {ci.pose.position.x, surface_y, ci.pose.position.z};
      const int k = CellAt(f, at.x, at.z);
      if (k < 0 || !f.wet[k]) continue;
      const R bottom = ci.pose.position.y - ci.half_height - ci.geometry.wall;
      const R immersed = Clamp(surface_y - bottom, zero, Max(f.depth, zero));
      stirrers[count++] = {
          at, {ci.velocity.x, zero, ci.velocity.z}, ci.opening_radius + ci.geometry.wall, immersed};
    }

    // Waves: a body moving through the liquid raises its surface ahead of it by the
    // stagnation head v^2 / 2g of its speed relative to the liquid (which swirls at
    // Omega x r) and lowers it behind by as much: a moving pressure, the bow wave and the wake
    // it sends out (phase_waves.cpp applies it through the step's sub-steps).
    f.bumps = 0;
    for (int s = 0; s < count && waves && g > zero; ++s) {
      const Stirrer<R>& st = stirrers[s];
      const R rx = st.at.x - f.centre.x, rz = st.at.z - f.centre.z;
      const Vec3<R> rel = {st.velocity.x - f.omega * rz, zero, st.velocity.z + f.omega * rx};
      const R speed = Min(Length(rel), FromInt<R>(150));
      if (!(speed > Lit<R>(0.5))) continue;
      const Vec3<R> dir = rel / speed;
      const R reach = st.radius + f.cell * Lit<R>(0.5);
      const int ahead = CellAt(f, st.at.x + dir.x * reach, st.at.z + dir.z * reach);
      const int behind = CellAt(f, st.at.x - dir.x * reach, st.at.z - dir.z * reach);
      if (ahead < 0 || behind < 0 || ahead == behind || !f.wet[ahead] || !f.wet[behind]) continue;
      const R head = Min(speed * (speed / g) * Lit<R>(0.5), Max(f.depth, zero) * Lit<R>(0.5));
      const int32_t lift = ToUnits(head);
      if (lift == 0 || f.bumps + 2 > 8) continue;
      f.bump_cell[f.bumps] = ahead;
      f.bump_units[f.bumps++] = lift;
      f.bump_cell[f.bumps] = behind;
      f.bump_units[f.bumps++] = -lift;
      f.asleep = false;
    }
    if (!vortex || f.ref == nullptr) continue;

    // Spin-up by drag, towards each stirrer's own angular speed about the axis.
    const R radius = Max(f.radius, f.cell);
    const R depth = Max(f.depth, f.cell * Lit<R>(0.25));
    const R cd = w.params_.rod_drag * Lit<R>(2.0 / kPi);
    bool stirred = false;
    for (int s = 0; s < count; ++s) {
      const Stirrer<R>& st = stirrers[s];
      const R rx = st.at.x - f.centre.x, rz = st.at.z - f.centre.z;
      const R orbit = Length(Vec3<R>{rx, zero, rz});
      if (!(orbit < radius)) continue;
      const R arm = Max(orbit, st.radius);
      // Omega_s = (r x v)_y / r^2, in two divisions (r^2 v may not fit Q16.16).
      // (r/arm <= 1 first: r v itself passes Q16.16's range for a tank and a fast rod)
      const R own = ((rz / arm) * st.velocity.x - (rx / arm) * st.velocity.z) / arm;
      const R dv = (own - f.omega) * arm;
      const R k = cd * (st.radius / radius) * (Min(st.immersed, depth) / depth) * (arm / radius);
      R change = SatMul(SatMul(k * Abs(dv) / radius, dv / radius), w.dt_);
      const R gap = own - f.omega;
      change = gap > zero ? Clamp(change, zero, gap) : Clamp(change, gap, zero);
      f.omega += change;
      if (Abs(own) > Lit<R>(0.1)) {
        stirred = true;
        const R target = Clamp(orbit + st.radius, Max(st.radius, f.cell), radius * Lit<R>(0.9));
        if (!(f.core > zero)) f.core = target;
        f.core += (target - f.core) * Min(one, w.dt_ / Max(w.params_.core_time, w.dt_));
      }
    }
    // Spin-down: the bottom's Ekman layer, tau = d / sqrt(nu |Omega|).
    const R spin = Abs(f.omega);
    const R rate = Sqrt(w.params_.viscosity * spin) / depth;
    f.omega -= f.omega * Min(one, rate * w.dt_);
    if (!stirred && Abs(f.omega) < Lit<R>(0.02)) f.omega = zero;
    f.omega = Clamp(f.omega, FromInt<R>(-100), FromInt<R>(100));
    if (!(f.core > zero)) f.core = radius * Lit<R>(0.5);

    // The Rankine surface as g z / Omega^2 = s(r): (r^2 - 2 a^2) / 2 inside the core,
    // -a^4 / (2 r^2) outside, its mean over the wet cells, and the dip at the axis below that
    // mean, (mean + a^2) Omega^2 / g. Lengths in cells here (a tank's cm^2 would pass
    // Q16.16's range). Omega is kept so that the dip stays above the bottom (90 % of the
    // depth under the axis).
    const R half = Lit<R>(0.5), cell2 = f.cell * f.cell;
    const R a_c = f.core / f.cell, core2 = a_c * a_c;  // in cells
    const R mid = FromRatio<R>(n - 1, 2);              // the grid's centre, in cell indices
    auto shape = [&](int i, int j) {
      const R x = FromInt<R>(i) - mid, z = FromInt<R>(j) - mid;
      const R r2 = x * x + z * z;
      return r2 < core2 ? (r2 - core2 - core2) * half : -(core2 * half) * (core2 / r2);
    };
    int32_t* ref_new = f.scratch;
    R mean{};
    const R per_cell = FromRatio<R>(1, f.wet_count);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        if (f.wet[j * n + i]) mean += shape(i, j) * per_cell;
      }
    }
    // The dip is Omega^2 (mean + a^2) cell^2 / g; formed as w (w A) with w = Omega / sqrt g
    // and A = (mean + a^2) cell^2 (cm^2), which keeps Q16.16's precision for a glass and its
    // range for a tank. Omega is kept so that the dip stays above the bottom: at most
    // sqrt(room / A) sqrt(g), and 100 rad/s.
    const R area = Max((mean + core2) * cell2, Lit<R>(1e-3));
    const R root_g = Sqrt(g);
    if (g > zero) {
      const R room = Lit<R>(0.9) * depth;
      const R ratio = room * Lit<R>(1e-4) < area ? Sqrt(room / area) : FromInt<R>(100);
      const R most = ratio < FromInt<R>(100) / root_g ? ratio * root_g : FromInt<R>(100);
      f.omega = Clamp(f.omega, -most, most);
    }
    const R w_g = g > zero ? f.omega / root_g : zero;
    f.dip = w_g * (w_g * area);
    // Each cell's vortex surface, the dip times its shape relative to the axis's, (s - mean)
    // / (mean + a^2): O(1) numbers whatever the container's size.
    const R per_shape = (mean + core2) > Lit<R>(0.01) ? f.dip / (mean + core2) : zero;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int k = j * n + i;
        ref_new[k] = f.wet[k] ? ToUnits(SatMul(per_shape, shape(i, j) - mean)) : 0;
      }
    }
    ZeroSum(f, ref_new);
    // The surface follows the vortex (u - ref, the waves, is kept) ...
    bool changed = false;
    for (int k = 0; k < cells; ++k) {
      const int32_t d = f.wet[k] ? ref_new[k] - f.ref[k] : 0;
      if (d != 0) changed = true;
      f.u[k] = ClampUnits(int64_t{f.u[k]} + d);
      f.ref[k] = ref_new[k];
    }
    if (changed) f.asleep = false;
    // ... and the waves are carried round on the swirl, semi-Lagrangian: each cell takes
    // the waves from where the flow brings them, the cell's centre (a face's, for the fluxes)
    // turned back by the angle the swirl turns there in a step (Omega inside the core,
    // Omega a^2 / r^2 outside); the fluxes, a vector, turn with it.
    if (!waves || !(Abs(f.omega) > Lit<R>(0.05)) || f.asleep) continue;
    int32_t* wave = f.scratch;
    int32_t* fx = f.scratch + cells;
    int32_t* fz = f.scratch + 2 * cells;
    for (int k = 0; k < cells; ++k) {
      wave[k] = f.wet[k] ? f.u[k] - f.ref[k] : 0;
      fx[k] = f.qx[k];
      fz[k] = f.qz[k];
    }
    const R turn = f.omega * w.dt_;
    const R limit = Lit<R>(0.5), half_cell = f.cell * Lit<R>(0.5);
    auto wet_at = [&f](int k) { return f.wet[k] != 0; };
    auto x_open = [&f](int k) { return f.kx[k] != 0; };
    auto z_open = [&f](int k) { return f.kz[k] != 0; };
    // The angle turned in a step at (x, z), and its cosine and sine (series: |phi| <= 1/2).
    auto rotate = [&](R x, R z, R* cs, R* sn) {
      const R xc = x / f.cell, zc = z / f.cell;  // in cells (cm^2 may pass Q16.16's range)
      const R r2 = xc * xc + zc * zc;
      const R phi = Clamp(r2 < core2 ? turn : turn * (core2 / Max(r2, one)), -limit, limit);
      *cs = one - phi * phi * Lit<R>(0.5);
      *sn = phi - phi * phi * phi / FromInt<R>(6);
    };
    for (int j = 0; j < n; ++j) {
      const R oz = CellOffset(f, j);
      for (int i = 0; i < n; ++i) {
        const int k = j * n + i;
        if (!f.wet[k]) continue;
        const R ox = CellOffset(f, i);
        R cs, sn;
        rotate(ox, oz, &cs, &sn);
        // The departure point: the centre turned by -phi about +y.
        f.u[k] = ClampUnits(int64_t{f.ref[k]} + SampleAt(f, wave, wet_at, ox * cs - oz * sn,
                                                         ox * sn + oz * cs, zero, zero, wave[k]));
        const R h = Lit<R>(0.5);
        if (f.kx[k] != 0) {
          const R x = ox + half_cell;
          rotate(x, oz, &cs, &sn);
          const R dx = x * cs - oz * sn, dz = x * sn + oz * cs;
          const R ax = FromUnits<R>(SampleAt(f, fx, x_open, dx, dz, h, zero, fx[k]));
          const R az = FromUnits<R>(SampleAt(f, fz, z_open, dx, dz, zero, h, 0));
          f.qx[k] = ToUnits(ax * cs + az * sn);
        }
        if (f.kz[k] != 0) {
          const R z = oz + half_cell;
          rotate(ox, z, &cs, &sn);
          const R dx = ox * cs - z * sn, dz = ox * sn + z * cs;
          const R ax = FromUnits<R>(SampleAt(f, fx, x_open, dx, dz, h, zero, 0));
          const R az = FromUnits<R>(SampleAt(f, fz, z_open, dx, dz, zero, h, fz[k]));
          f.qz[k] = ToUnits(az * cs - ax * sn);
        }
      }
    }
    int64_t total = 0;
    for (int k = 0; k < cells; ++k) total += f.wet[k] ? f.u[k] : 0;
    Rebalance(f, total);
  }
}

#define SHIZUKU_X(R) template void WorldPhases<R>::Stir(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
