// Phase "waves" (MODEL.md §5, thesis 2.4.1): each container's surface as a height field
// (waves.h). The grid follows the container; when its tilt or level has changed, the wet
// cells, the local depths and the faces' Courant numbers are rebuilt. Then the field is
// excited (the container's own acceleration, landings: Impact) and stepped in sub-steps that
// keep every face within ModelParams::wave_courant, and crests above the rim spill.
#include "waves_internal.h"
#include "waves_substep.h"

namespace shizuku {

using waves_detail::CellAt;
using waves_detail::CellOffset;
using waves_detail::ClampUnits;
using waves_detail::FromUnits;
using waves_detail::MulUnits;
using waves_detail::Rebalance;
using waves_detail::SubStep;
using waves_detail::TakeEvenly;
using waves_detail::Tanh;
using waves_detail::ToQ16;
using waves_detail::ToUnits;

namespace {

constexpr int kMaxSubsteps = 64;

// The half-width of the world-horizontal square that holds the container's inner space at
// its present tilt, cm: the larger horizontal half-extent of the inner space's bounding box.
template <class R>
R SurfaceReach(const ContainerState<R>& c) {
  const Mat3<R>& m = c.rotation;
  if (c.shape == Shape::kBox) {
    const Vec3<R> h = Container_ToCm(c.geometry, c.geometry.half);
    const R ex = Abs(m.c0.x) * h.x + Abs(m.c1.x) * h.y + Abs(m.c2.x) * h.z;
    const R ez = Abs(m.c0.z) * h.x + Abs(m.c1.z) * h.y + Abs(m.c2.z) * h.z;
    return Max(ex, ez);
  }
  // A solid of revolution: radius r about the axis a, half-height hh along it.
  R r{};
  const ContainerProfile<R>& p = c.geometry.inner;
  for (int k = 0; k < p.count; ++k) r = Max(r, p.r[k]);
  r = Container_ToCm(c.geometry, p.shift > 0 ? r * FromInt<R>(int64_t{1} << p.shift) : r);
  const R one = FromInt<R>(1);
  const R ex = c.half_height * Abs(m.c1.x) + r * Sqrt(Max(R(), one - m.c1.x * m.c1.x));
  const R ez = c.half_height * Abs(m.c1.z) + r * Sqrt(Max(R(), one - m.c1.z * m.c1.z));
  return Max(ex, ez);
}

template <class R>
bool Moved(const Vec3<R>& a, const Vec3<R>& b, R tolerance) {
  return Abs(a.x - b.x) > tolerance || Abs(a.y - b.y) > tolerance || Abs(a.z - b.z) > tolerance;
}

}  // namespace

template <class R>
void WorldPhases<R>::RefreshSurface(W& w, int index) {
  ContainerState<R>& c = w.containers_[index];
  WaveField<R>& f = *c.surface;
  const int n = f.n, cells = n * n;
  const R zero{};
  // The grid: centred above C on the resting surface, wide enough for the inner space.
  const R reach = SurfaceReach(c);
  const R cell = Max(reach * FromRatio<R>(2, n), Lit<R>(0.01));
  const bool resize = !(f.cell > zero) || Abs(cell - f.cell) > f.cell * Lit<R>(0.1);
  if (resize) {
    // A new cell size: the displacements are carried over from the nearest old cell (qx is
    // their scratch copy), the fluxes start again from rest.
    const R old_cell = f.cell;
    for (int k = 0; k < cells; ++k) f.qx[k] = f.u[k];
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        int32_t v = 0;
        if (old_cell > zero) {
          const R x = f.centre.x + CellOffset(f, i) * cell / old_cell;
          const R z = f.centre.z + CellOffset(f, j) * cell / old_cell;
          const int from = CellAt(f, x, z);
          if (from >= 0 && f.wet[from]) v = f.qx[from];
        }
        f.u[j * n + i] = v;
      }
    }
    for (int k = 0; k < cells; ++k) f.qx[k] = f.qz[k] = 0;
    f.cell = cell;
  }
  f.centre = {c.pose.position.x, c.pose.position.y + c.level, c.pose.position.z};
  f.centre_local = {zero, c.level, zero};
  f.centre_local = c.rotation.TransposeMul(f.centre - c.pose.position);
  f.built_rotation = c.rotation;
  f.built_level = c.level;

  // Wet cells and their depths: the cell's centre on the resting plane inside the inner
  // space; the depth is the vertical distance from there down to the bottom's plane. Both
  // are linear over the grid: the centres in the container's frame step by `di` along i
  // and `dj` along j, and the depths by ddi, ddj units (one division for the grid).
  const Vec3<R> up = c.up_local;
  const Mat3<R>& m = c.rotation;
  const R deepest = (c.half_height + c.sphere_radius) * FromInt<R>(2);
  const Vec3<R> di{m.c0.x * f.cell, m.c1.x * f.cell, m.c2.x * f.cell};
  const Vec3<R> dj{m.c0.z * f.cell, m.c1.z * f.cell, m.c2.z * f.cell};
  const R o0 = CellOffset(f, 0);
  const Vec3<R> first =
      f.centre_local +
      Vec3<R>{m.c0.x * o0 + m.c0.z * o0, m.c1.x * o0 + m.c1.z * o0, m.c2.x * o0 + m.c2.z * o0};
  const int64_t most = ToUnits(deepest);
  int64_t d00 = most, ddi = 0, ddj = 0;
  if (up.y > Lit<R>(0.05)) {
    const R per = FromInt<R>(1) / up.y;
    d00 = ToUnits((first.y + c.half_height) * per);
    ddi = ToUnits(di.y * per);
    ddj = ToUnits(dj.y * per);
  }
  int32_t* depth = f.kz;  // scratch (units): the cells' depths, then tanh(k d) / k
  int wet = 0;
  for (int j = 0; j < n; ++j) {
    Vec3<R> local = first + dj * FromInt<R>(j);
    int64_t d = d00 + ddj * j;
    for (int i = 0; i < n; ++i, local = local + di, d += ddi) {
      const int k = j * n + i;
      const int64_t dk = d < most ? d : most;
      const bool inside = dk > 0 && c.volume_ul > 0 &&
                          Container_Contains(c.geometry, Container_FromCm(c.geometry, local));
      f.wet[k] = inside ? 1 : 0;
      depth[k] = inside ? static_cast<int32_t>(dk) : 0;
      wet += inside ? 1 : 0;
      if (!inside) f.u[k] = 0;
    }
  }
  f.wet_count = wet;
  f.first_row = n - 1;
  f.last_row = 0;
  const int below = CellAt(f, f.centre.x, f.centre.z);
  f.depth = below >= 0 ? FromUnits<R>(depth[below]) : zero;
  // The first sloshing mode's wavenumber: a box's pi / L along its longer side; a circular
  // section's 1.8412 / a, with a the radius of the wet cells' area.
  // (in this order: wet cells x cell^2 passes 32767 in Q16.16 for a large tank)
  f.radius = Sqrt(FromInt<R>(wet > 0 ? wet : 1) / Lit<R>(kPi)) * f.cell;
  if (c.shape == Shape::kBox) {
    const Vec3<R> h = Container_ToCm(c.geometry, c.geometry.half);
    f.wavenumber = Lit<R>(kPi / 2) / Max(h.x, h.z);
  } else {
    f.wavenumber = Lit<R>(1.841184) / f.radius;
  }
  // Wave speed per cell from the dispersion relation, c^2 = g tanh(k d) / k, kept as
  // tanh(k d) / k (cm) until the sub-step is known: c^2 dt_s^2 / cell^2 = that x g dt_s^2 / cell^2.
  // (In integers: k d in Q16 from the depth's units and k in Q16, tanh from the table, and
  // tanh(k d) x (1 / k) in units.)
  const R g = w.gravity_abs_y_;
  const int64_t k_q16 = waves_detail::ToQ16Wide(f.wavenumber);
  const int64_t per_k = ToUnits(FromInt<R>(1) / f.wavenumber);
  int32_t longest_units = 0;
  for (int k = 0; k < cells; ++k) {
    const int32_t span = static_cast<int32_t>(
        (waves_detail::TanhQ16((int64_t{depth[k]} * k_q16) >> kWaveUnitShift) * per_k) >> 16);
    depth[k] = f.wet[k] ? span : 0;
    longest_units = depth[k] > longest_units ? depth[k] : longest_units;
  }
  const R longest = FromUnits<R>(longest_units);
  // A round section drawn in square cells: the staircase wall lowers the first mode's
  // frequency by about 0.19 cell / a (measured against the exact disc at 8, 16 and 32 cells
  // across: 5 %, 2.4 %, 1.2 % low); the wave speed is raised by as much to cancel it.
  const R boost =
      c.shape == Shape::kBox ? FromInt<R>(1) : FromInt<R>(1) + Lit<R>(0.19) * f.cell / f.radius;
  // Sub-steps: the fastest cell's Courant number c dt_s / cell within wave_courant.
  const R c_max = Sqrt(g) * Sqrt(longest) * boost;  // g x longest may pass Q16.16's range
  const R courant = Clamp(w.params_.wave_courant, Lit<R>(0.05), Lit<R>(0.65));
  const R needed = c_max * w.dt_ / (f.cell * courant);
  int sub = 1;
  while (sub < kMaxSubsteps && FromInt<R>(sub) < needed) ++sub;
  f.substeps = sub;
  const R step_over_cell = w.dt_ / FromInt<R>(sub) / f.cell;
  // A face's k: factor x the smaller span of its two cells, within courant^2; in integers
  // (spans below 2^29 units, the factor saturated at 2^33: the product fits 64 bits).
  const int64_t factor =
      waves_detail::ToQ16Wide(g * step_over_cell * step_over_cell * boost * boost);
  const int64_t limit = ToQ16(courant * courant);
  auto face = [&](int32_t a, int32_t b) {
    const int64_t v = (int64_t{a < b ? a : b} * factor) >> kWaveUnitShift;
    return static_cast<int32_t>(v < limit ? v : limit);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      int32_t kx = 0, kzv = 0;
      if (f.wet[k] && i + 1 < n && f.wet[k + 1]) kx = face(depth[k], depth[k + 1]);
      if (f.wet[k] && j + 1 < n && f.wet[k + n]) kzv = face(depth[k], depth[k + n]);
      f.kx[k] = kx;
      f.qx[k] = kx != 0 ? f.qx[k] : 0;
      depth[k] = kzv;  // f.kz[k]: the scratch of cell k is no longer needed
      f.qz[k] = kzv != 0 ? f.qz[k] : 0;
      if (f.wet[k]) {
        f.first_row = f.first_row < j ? f.first_row : j;
        f.last_row = f.last_row > j ? f.last_row : j;
      }
    }
  }
  // The displacements of cells that went dry have gone; the rest keep a zero mean. So does
  // the vortex's surface over the new wet cells (Stir rebuilds it next step).
  if (f.ref != nullptr) {
    int64_t ref_sum = 0;
    for (int k = 0; k < cells; ++k) {
      if (!f.wet[k]) f.ref[k] = 0;
      ref_sum += f.ref[k];
    }
    waves_detail::TakeEvenly(f, f.ref, ref_sum);
  }
  int64_t sum = 0;
  for (int k = 0; k < cells; ++k) sum += f.wet[k] ? f.u[k] : 0;
  Rebalance(f, sum);
  f.asleep = false;
}

template <class R>
void WorldPhases<R>::RefreshDepth(W& w, int index) {
  ContainerState<R>& c = w.containers_[index];
  WaveField<R>& f = *c.surface;
  f.depth = Max(R(), f.depth + (c.level - f.built_level));
  f.built_level = c.level;
  f.centre = {c.pose.position.x, c.pose.position.y + c.level, c.pose.position.z};
  f.centre_local = c.rotation.TransposeMul(f.centre - c.pose.position);
  const R g = w.gravity_abs_y_;
  const R span = Tanh(f.wavenumber * f.depth) / f.wavenumber;
  const R boost =
      c.shape == Shape::kBox ? FromInt<R>(1) : FromInt<R>(1) + Lit<R>(0.19) * f.cell / f.radius;
  const R courant = Clamp(w.params_.wave_courant, Lit<R>(0.05), Lit<R>(0.65));
  const R needed = Sqrt(g) * Sqrt(span) * boost * w.dt_ / (f.cell * courant);
  int sub = 1;
  while (sub < kMaxSubsteps && FromInt<R>(sub) < needed) ++sub;
  f.substeps = sub;
  const R step_over_cell = w.dt_ / FromInt<R>(sub) / f.cell;
  const int32_t k =
      ToQ16(Min(courant * courant, g * step_over_cell * step_over_cell * boost * boost * span));
  for (int i = 0; i < f.n * f.n; ++i) {
    if (f.kx[i] != 0) f.kx[i] = k;
    if (f.kz[i] != 0) f.kz[i] = k;
  }
  f.asleep = false;
}

template <class R>
void WorldPhases<R>::Impact(W& w, int index, Vec3<R> point, Vec3<R> velocity, int64_t ul) {
  if ((w.features_ & kFeatureWaves) == 0) return;
  WaveField<R>* f = w.containers_[index].surface;
  if (f == nullptr || f->wet_count == 0 || ul <= 0) return;
  // The landing's downward momentum V w, shared with the liquid under the cell (a column of
  // the cell's area and of its depth, at least a cell deep), becomes the surface's downward
  // speed there, a fraction impact_factor of it making waves (the rest goes into splashes
  // and turbulence); the cell's four faces carry it out to its neighbours, so no volume is
  // made. A crater never goes deeper than half the depth or half a cell: a stream that keeps
  // landing holds a dip of that depth and sends ripples out from it.
  // A layer thinner than a cell carries a landing's momentum off as a sheet (a hydraulic
  // jump), not as waves: the kick falls with its depth, and below a quarter cell there is none.
  if (!(f->depth > f->cell * Lit<R>(0.25))) return;
  const R deep = Max(f->depth, f->cell);
  const R down = Min(Max(R(), -velocity.y), FromInt<R>(kMaxSpeedCmS));
  // Saturating: a deep tank's column (a 10 cm cell 3 m deep) passes Q16.16's 32768 mL, and
  // V / (V + column) is then all but 0 either way.
  const R column = SatMul(SatMul(f->cell, f->cell), deep);
  const R volume = FromMicrolitres<R>(ul);
  // depth / cell only below 1 (a tall column over a small cell would pass Q16.16's range).
  const R thin = f->depth < f->cell ? f->depth / f->cell : FromInt<R>(1);
  const R speed = down * (volume / SatAdd(volume, column)) * w.params_.impact_factor * thin;
  const R kick = speed * w.dt_ / FromInt<R>(f->substeps) / FromInt<R>(4);
  // Shared among the four cells round the landing point by their bilinear weights, so that
  // the ring starts where the liquid landed, not at a cell's centre.
  const int n = f->n;
  const R half = FromInt<R>(n) * Lit<R>(0.5) - Lit<R>(0.5);
  const R fi = (point.x - f->centre.x) / f->cell + half,
          fj = (point.z - f->centre.z) / f->cell + half;
  const int i0 = waves_detail::FloorInt(fi), j0 = waves_detail::FloorInt(fj);
  const R ti = fi - FromInt<R>(i0), tj = fj - FromInt<R>(j0), one = FromInt<R>(1);
  for (int dj = 0; dj < 2; ++dj) {
    for (int di = 0; di < 2; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= n || j >= n) continue;
      const int c = j * n + i;
      if (!f->wet[c] || f->u[c] <= -ToUnits(Min(f->depth, f->cell) * Lit<R>(0.5))) continue;
      const int32_t each = ToUnits(kick * (di ? ti : one - ti) * (dj ? tj : one - tj) *
                                   FromInt<R>(1 << waves_detail::kFluxFineBits));
      if (each == 0) continue;
      if (i + 1 < n && f->kx[c] != 0) f->qx[c] = ClampUnits(int64_t{f->qx[c]} + each);
      if (i > 0 && f->kx[c - 1] != 0) f->qx[c - 1] = ClampUnits(int64_t{f->qx[c - 1]} - each);
      if (j + 1 < n && f->kz[c] != 0) f->qz[c] = ClampUnits(int64_t{f->qz[c]} + each);
      if (j > 0 && f->kz[c - n] != 0) f->qz[c - n] = ClampUnits(int64_t{f->qz[c - n]} - each);
    }
  }
  f->asleep = false;
}

namespace {

// The plane of container c's rim (its axis more than 0.05 up) over a grid about `centre`.
template <class R>
struct RimPlane {
  Vec3<R> rim;  ///< the rim's centre
  R gx, gz;     ///< dy_rim / dx, dy_rim / dz
  R gap0;       ///< cm, the rim's plane above the resting surface at the grid's centre
};
template <class R>
RimPlane<R> RimPlaneOf(const ContainerState<R>& c, Vec3<R> centre) {
  const Vec3<R> axis = c.rotation.c1;
  RimPlane<R> p;
  p.rim = c.pose.position + axis * c.half_height;
  p.gx = -axis.x / axis.y, p.gz = -axis.z / axis.y;
  p.gap0 = p.rim.y - centre.y + p.gx * (centre.x - p.rim.x) + p.gz * (centre.z - p.rim.z);
  return p;
}

// The rim's height over each cell's resting height, units: linear over the grid, so three
// numbers give every cell's (in integers, the same in every pass): g00 + gdi i + gdj j.
struct GridGaps {
  int64_t g00, gdi, gdj;
};
template <class R>
GridGaps GapsOver(const WaveField<R>& f, const RimPlane<R>& p) {
  return {ToUnits(p.gap0 + p.gx * CellOffset(f, 0) + p.gz * CellOffset(f, 0)),
          ToUnits(p.gx * f.cell), ToUnits(p.gz * f.cell)};
}

// Whether the rim's plane of tilted container c now lies below the resting surface (at its
// present level) over a cell that was wet when f's grid was built: a container tipping at
// its lip lowers its rim past the edge cells between two rebuilds (half a degree apart), and
// those cells would show liquid above the rim.
template <class R>
bool RimBelowAWetCell(const ContainerState<R>& c, const WaveField<R>& f) {
  if (!(c.rotation.c1.y > Lit<R>(0.05))) return false;  // the spill's own rule does not apply
  const RimPlane<R> p =
      RimPlaneOf(c, Vec3<R>{c.pose.position.x, c.pose.position.y + c.level, c.pose.position.z});
  const R reach = (Abs(p.gx) + Abs(p.gz)) * f.cell * FromRatio<R>(f.n, 2);
  if (!(p.gap0 < reach)) return false;   // the rim is above the resting plane over the whole grid
  const GridGaps gaps = GapsOver(f, p);  // as the spill's own test
  for (int j = 0; j < f.n; ++j) {
    int64_t g = gaps.g00 + gaps.gdj * j;
    const uint8_t* wet = f.wet + j * f.n;
    for (int i = 0; i < f.n; ++i, g += gaps.gdi) {
      if (g < 0 && wet[i]) return true;
    }
  }
  return false;
}

}  // namespace

template <class R>
void WorldPhases<R>::Waves(W& w) {
  const R zero{};
  const R g = w.gravity_abs_y_;
  for (int index = 0; index < w.container_count_; ++index) {
    ContainerState<R>& c = w.containers_[index];
    if (c.surface == nullptr) continue;
    WaveField<R>& f = *c.surface;
    const int n = f.n, cells = n * n;
    f.spill_ul = 0;
    if (c.volume_ul <= 0) {
      if (f.wet_count > 0) {  // emptied: nothing left to move (Init zeroed the arrays)
        for (int k = 0; k < cells; ++k) f.u[k] = f.qx[k] = f.qz[k] = 0, f.wet[k] = 0;
        f.wet_count = 0;
        f.omega = zero;
      }
      continue;
    }
    // Rebuild the grid when the tilt has changed by more than about half a degree, or the
    // level by a quarter of a cell.
    const R turn = Lit<R>(0.03);
    const bool turned = !(f.cell > zero) || f.wet_count == 0 ||
                        Moved(c.rotation.c0, f.built_rotation.c0, turn) ||
                        Moved(c.rotation.c1, f.built_rotation.c1, turn) ||
                        Moved(c.rotation.c2, f.built_rotation.c2, turn);
    if (turned) {
      RefreshSurface(w, index);
    } else if (Abs(c.level - f.built_level) > f.cell * Lit<R>(0.25)) {
      // Only the level moved. An upright container with straight walls (a cylinder, a box)
      // keeps its wet cells, and its depth is the same everywhere: one speed for every face.
      if ((c.shape == Shape::kCylinder || c.shape == Shape::kBox) &&
          c.rotation.c1.y > Lit<R>(0.9999)) {
        RefreshDepth(w, index);
      } else {
        RefreshSurface(w, index);
      }
    } else if (c.rotation.c1.y < Lit<R>(0.9999) && RimBelowAWetCell(c, f)) {
      RefreshSurface(w, index);  // tipping at its lip: the rim has come down past a wet cell
    }
    f.centre = {c.pose.position.x, c.pose.position.y + c.level, c.pose.position.z};
    if (f.wet_count == 0) continue;

    // The container's own acceleration (its track or input moving it, or tilting it fast)
    // tilts the surface's equilibrium by -a / g.
    // The liquid's body moves with the point half its depth below the surface's centre: a
    // glass tipped fast about a point above that swings the liquid sideways.
    const Vec3<R> arm = f.centre_local - c.up_local * (f.depth * Lit<R>(0.5));
    const Vec3<R> v_surface = SatAdd(
        c.velocity, SatScale(c.rotation * arm - c.previous_rotation * arm, FromInt<R>(w.step_hz_)));
    // A velocity change is felt as an acceleration of at most 10 g: a jump (a track's key,
    // an input pose far from the last) is spread over the next steps rather than cut, so
    // every step rate feels the same impulse.
    f.pending_dv = SatAdd(f.pending_dv, SatSub(v_surface, f.surface_velocity));
    f.surface_velocity = v_surface;
    int32_t ox = 0, oz = 0;
    if ((w.features_ & kFeatureWaves) != 0 && g > zero) {
      const R most = g * w.dt_ * FromInt<R>(10);  // the largest change felt in one step
      const R dvx = Clamp(f.pending_dv.x, -most, most), dvz = Clamp(f.pending_dv.z, -most, most);
      f.pending_dv.x -= dvx;
      f.pending_dv.z -= dvz;
      f.pending_dv.y = zero;
      // -a / g of the surface's tilt, a = dv / dt, times the cell: dv step_hz cell / g.
      const R per = FromInt<R>(w.step_hz_) * f.cell / g;
      ox = ToUnits(dvx * per);
      oz = ToUnits(dvz * per);
      if (ox != 0 || oz != 0) f.asleep = false;
    } else {
      f.pending_dv = Vec3_Zero<R>();
    }
    if (f.asleep) continue;

    // Sub-steps: fluxes from the slopes (less the vortex's and the acceleration's), damped,
    // then each flux moves its displacement from one cell to the next (SubStep).
    const R decay = Max(w.params_.wave_decay, Lit<R>(0.05));
    // The damping of a sub-step: amplitude 1/e in `decay`, the fluxes losing twice that rate.
    const int32_t share =
        waves_detail::ToQ16(FromInt<R>(2) * w.dt_ / FromInt<R>(f.substeps) / decay);
    const int32_t lost = share < waves_detail::kMostLost ? share : waves_detail::kMostLost;
    const int32_t* ref = f.ref;
    bool moving = false;
    int32_t lowest = 0, highest = 0;
    uint32_t clamped = 0;
    for (int s = 0; s < f.substeps; ++s) {
      // Pressure under bodies (Stir) raises or lowers their cells' equilibrium: the fluxes
      // see the displacement less the bump, the volume stays where it is (SubStep puts the
      // bumps back before the fluxes move anything).
      for (int b = 0; b < f.bumps; ++b) f.u[f.bump_cell[b]] -= f.bump_units[b];
      const bool last = s + 1 == f.substeps;
      // (Damping every sub-step: applied once a step instead, in the last one, the waves grew
      // at rest, slowly, below 0.1 mm.)
      if (last) {
        moving = ref != nullptr
                     ? SubStep<true, true>(f, ox, oz, lost, &lowest, &highest, &clamped)
                     : SubStep<false, true>(f, ox, oz, lost, &lowest, &highest, &clamped);
      } else if (ref != nullptr) {
        SubStep<true, false>(f, ox, oz, lost, &lowest, &highest, &clamped);
      } else {
        SubStep<false, false>(f, ox, oz, lost, &lowest, &highest, &clamped);
      }
    }
    if (clamped != 0) waves_detail::KeepZeroSum(f);  // a cell met the units' limit
    // At rest until excited again once no flux moves more than a unit a sub-step (a
    // rounding's dance of 0.01 µm, which would otherwise keep the field awake forever), or
    // once the waves are below a micrometre from crest to trough: the fluxes stop, and what
    // is left stands still (invisible) until something excites the surface again.
    if ((highest - lowest) < ToUnits(Lit<R>(1e-4))) moving = false;
    if (!moving && ox == 0 && oz == 0 && f.bumps == 0) {
      for (int k = 0; k < cells; ++k) f.qx[k] = f.qz[k] = 0;
      f.asleep = true;
    }
    {
      const int64_t big = -int64_t{lowest} > highest ? -int64_t{lowest} : highest;
      if (big > f.max_abs) f.max_abs = big;
    }

    // Crests above the rim spill (the overflow phase emits them), and no cell shows liquid
    // above the rim. The rim's plane over the grid: y_rim(x, z) from its centre and axis.
    if (c.rotation.c1.y > Lit<R>(0.05)) {
      const RimPlane<R> plane = RimPlaneOf(c, f.centre);
      const R gx = plane.gx, gz = plane.gz, gap0 = plane.gap0;
      // Nothing to do while the highest cell is below the rim's lowest point over the grid
      // (and no trough can reach the bottom): the usual case, at the cost of four numbers.
      const R reach_x = Abs(gx) * f.cell * FromRatio<R>(f.n, 2);
      const R reach_z = Abs(gz) * f.cell * FromRatio<R>(f.n, 2);
      const int64_t lowest_gap = ToUnits(gap0 - reach_x - reach_z);
      const bool may_spill = ref != nullptr || highest >= lowest_gap;
      const bool may_ground = lowest <= -ToUnits(f.depth * Lit<R>(0.9));
      if (may_spill || may_ground) {
        // The liquid above the rim leaves; what is left keeps the field's zero mean, which
        // (once the level has fallen by what left) raises every cell by the same S. So S is the
        // rise at which exactly S x wet units lie above the rim: Over(S) = sum of
        // max(0, u + S - gap) = S wet, found by bisection (Over(S) - S wet falls as S grows),
        // and every cell ends at min(u + S, gap), with the last units of rounding put into
        // cells below the rim: the sum is kept exactly, and no cell is above its rim.
        // No trough below the bottom (a thin layer): the cell is held at 90 % of the depth,
        // and what that adds is taken back from all the cells.
        const int32_t floor = -ToUnits(f.depth * Lit<R>(0.9));
        int64_t lifted = 0;
        for (int k = 0; k < cells; ++k) {
          if (f.wet[k] && f.u[k] < floor) lifted += floor - f.u[k], f.u[k] = floor;
        }
        Rebalance(f, lifted);
        const GridGaps gaps = GapsOver(f, plane);  // the rim over each cell, units
        auto gap_at = [&](int k) { return gaps.g00 + gaps.gdi * (k % n) + gaps.gdj * (k / n); };
        auto over_at = [&](int64_t rise) {
          int64_t total = 0;
          for (int k = 0; k < cells; ++k) {
            if (!f.wet[k]) continue;
            const int64_t top = gap_at(k);
            const int64_t o = f.u[k] + rise - (top > 0 ? top : 0);
            if (o > 0) total += o;
          }
          return total;
        };
        int64_t removed = over_at(0);
        int32_t worst = 0;
        int worst_cell = -1;
        if (removed > 0) {
          int64_t lo = 0, hi = removed / f.wet_count + 1;  // Over(lo) >= lo wet, Over(hi) < hi wet
          // (A surface entirely at or above its rim, which a violent tilt can make for a
          // step, has no such S: the rise is then capped, and the sum kept below.)
          constexpr int64_t kMostRise = int64_t{1} << 29;
          while (hi < kMostRise && over_at(hi) >= hi * f.wet_count) hi *= 2;
          if (hi > kMostRise) hi = kMostRise;
          while (hi - lo > 1) {
            const int64_t mid = lo + (hi - lo) / 2;
            (over_at(mid) >= mid * f.wet_count ? lo : hi) = mid;
          }
          const int64_t rise = lo;
          removed = 0;
          int64_t kept = 0;  // the sum of the changes to u, to bring back to zero
          for (int k = 0; k < cells; ++k) {
            if (!f.wet[k]) continue;
            const int64_t top = gap_at(k) > 0 ? gap_at(k) : 0;
            const int64_t raised = f.u[k] + rise;
            if (raised > top) {
              removed += raised - top;
              if (raised - top > worst) worst = static_cast<int32_t>(raised - top), worst_cell = k;
            }
            const int64_t now = raised > top ? top : raised;
            kept += now - f.u[k];
            f.u[k] = ClampUnits(now);
          }
          // kept = rise wet - Over(rise) is -(fewer than the cells below the rim): one unit
          // more in as many of them brings the sum back exactly.
          for (int k = 0; k < cells && kept < 0; ++k) {
            if (!f.wet[k] || f.u[k] >= (gap_at(k) > 0 ? gap_at(k) : 0)) continue;
            f.u[k] += 1;
            ++kept;
          }
          if (kept != 0) TakeEvenly(f, f.u, kept);  // only when the rise was capped
        }
        if (removed > 0 && worst_cell >= 0) {
          // The crest's liquid leaves the container (exact µL, through the overflow phase);
          // the level drops by what left.
          // (Saturating: a crest over a big tank's rim under strong gravity can pass 32 L in
          // Q16.16; the µL that leave are what the ledger counts, at most the container's.)
          const R cm3 = SatMul(SatMul(FromUnits<R>(removed), f.cell), f.cell);
          int64_t ul = ToMicrolitres(cm3);
          if (ul > c.volume_ul) ul = c.volume_ul;
          f.spill_ul = ul;
          f.spilled_ul += ul;
          const int wi = worst_cell % n, wj = worst_cell / n;
          const R x = f.centre.x + CellOffset(f, wi), z = f.centre.z + CellOffset(f, wj);
          f.spill_point = {x, f.centre.y + gap0 + gx * CellOffset(f, wi) + gz * CellOffset(f, wj),
                           z};
          Vec3<R> out = f.spill_point - plane.rim;
          out.y = zero;
          f.spill_velocity = LimitSpeed(SatAdd(v_surface, Normalize(out) * w.params_.spill_speed));
          f.asleep = false;
        }
      }
    }
  }
  (void)g;
}

#define SHIZUKU_X(R)                                                               \
  template void WorldPhases<R>::RefreshSurface(World<R>&, int);                    \
  template void WorldPhases<R>::RefreshDepth(World<R>&, int);                      \
  template void WorldPhases<R>::Impact(World<R>&, int, Vec3<R>, Vec3<R>, int64_t); \
  template void WorldPhases<R>::Waves(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
