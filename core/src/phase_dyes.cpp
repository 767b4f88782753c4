// The dye grids' phase (dye_field.h), with `color`: every `every` steps each awake grid
//  1. takes its columns' depths and shares of the volume from the present pose and level;
//  2. spreads what arrived since the last update, ring by ring round where it landed;
//  3. turns with the vortex's swirl (with `vortex`);
//  4. diffuses: `sweeps` backward-Euler sub-steps, one Gauss-Seidel sweep each (alternate
//     directions), every cell a weighted mean of itself and its neighbours;
//  5. is renormalised to the container's exact amounts, and sleeps once it is uniform.
// A sleeping grid only checks that its mean still is the container's.
#include "dye_field_internal.h"

namespace shizuku {

namespace {

// The largest D dt / dx^2 of a sub-step: beyond it a sweep mixes a cell with its neighbours
// all but completely anyway.
constexpr int kDyeMostAlpha = 1024;

template <class R>
R CellOffset(int index, int n, R cell) {
  return FromRatio<R>(2 * index + 1 - n, 2) * cell;
}

// 1. Depths and shares: the liquid over each column's bottom, measured along world up.
template <class R>
void Geometry(const ContainerState<R>& c, DyeField<R>& f) {
  const int n = f.n;
  const Vec3<R> u = c.up_local;
  int wet = 0;
  R mean = R();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int at = j * n + i;
      if (!f.wet[at]) continue;
      ++wet;
      const Vec3<R> bottom{CellOffset(i, n, f.cell_x), f.bottom[at], CellOffset(j, n, f.cell_z)};
      const R d = Clamp(c.level - Dot(bottom, u), R(), c.half_height - f.bottom[at]);
      f.depth[at] = d;
    }
  }
  if (wet == 0) return;
  const R count = FromInt<R>(wet);
  for (int at = 0; at < n * n; ++at) mean += f.wet[at] ? f.depth[at] / count : R();
  const R floor = Lit<R>(1.0 / 1024);
  for (int at = 0; at < n * n; ++at) {
    if (!f.wet[at]) {
      f.share[at] = R();
    } else if (mean > floor) {
      f.share[at] = f.depth[at] / mean / count;
    } else {
      // Hardly any depth anywhere (tipped over, or nearly empty): alike, a thin film.
      f.share[at] = FromInt<R>(1) / count;
      f.depth[at] = floor;
    }
  }
}

// 2. What arrived at column s (ul µL carrying `amounts`) mixes into the top cell there;
// the volume that column cannot keep (the level rises alike everywhere, by the columns'
// shares) is pushed on to the ring of columns round it, which mix in what they receive and
// push on what they cannot keep, ring by ring.
template <class R>
void Spread(DyeField<R>& f, int s, int64_t ul, const int64_t* amounts, int64_t plunge_mm,
            int64_t before_ul) {
  using M = DyeMath<R>;
  using C = typename M::C;
  const int n = f.n, k = f.count;
  C in[kMaxDyes], out[kMaxDyes];
  for (int d = 0; d < k; ++d) in[d] = DyeField_Mean<R>(amounts[d], ul);
  const int si = s % n, sj = s / n;
  int64_t flow = ul;
  const R one = FromInt<R>(1);
  for (int ring = 0; ring < n && flow > 0; ++ring) {
    int cells[4 * kDyeGridMax];
    int m = 0;
    auto add = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= n || j >= n) return;
      if (f.share[j * n + i] > R()) cells[m++] = j * n + i;
    };
    if (ring == 0) {
      add(si, sj);
    } else {
      for (int di = -ring; di <= ring; ++di) add(si + di, sj - ring), add(si + di, sj + ring);
      for (int dj = -ring + 1; dj < ring; ++dj) add(si - ring, sj + dj), add(si + ring, sj + dj);
    }
    if (m == 0) continue;
    const int64_t each = flow / m, rest = flow - each * m;
    int64_t passed = 0;
    for (int d = 0; d < k; ++d) out[d] = M::Zero();
    for (int q = 0; q < m; ++q) {
      const int at = cells[q];
      const int64_t got = each + (q == 0 ? rest : 0);
      if (got <= 0) continue;
      // The layers it plunges through (from the top) share it alike.
      const R thick = f.depth[at] / FromInt<R>(f.layers);
      const R plunge = FromRatio<R>(Min<int64_t>(plunge_mm, 100000), 10);  // cm
      const int reach = !(plunge < f.depth[at]) || !(thick > R())
                            ? f.layers
                            : Min(f.layers, 1 + ToIndex(plunge / thick));  // < layers + 1
      const int64_t volume = DyeField_Part(f.share[at], before_ul) / f.layers;
      const int64_t keep = Min(got, DyeField_Part(f.share[at], ul));
      const int64_t part = got / reach;
      const R r = volume + part > 0 ? FromRatio<R>(part, volume + part) : one;
      C now[kMaxDyes] = {};
      for (int l = 0; l < reach; ++l) {
        typename DyeStore<R>::type* cell = f.c + (static_cast<size_t>(l) * n * n + at) * k;
        for (int d = 0; d < k; ++d) {
          const C c = M::Load(cell[d]);
          const C v = Clamp(c + M::Mul(in[d] - c, r), M::Zero(), M::One());
          cell[d] = M::Save(v);
          now[d] += M::Div(v, FromInt<R>(reach));
        }
      }
      const int64_t on = got - keep;
      if (on <= 0) continue;
      passed += on;
      const R w = FromRatio<R>(on, passed);
      for (int d = 0; d < k; ++d) out[d] += M::Mul(now[d] - out[d], w);
    }
    flow = passed;
    for (int d = 0; d < k; ++d) in[d] = out[d];
  }
}

// 3. The swirl: each layer turned about the axis by the angle the vortex turns at each
// column in dt (omega inside the core radius, omega core^2 / r^2 outside), semi-Lagrangian
// with a bilinear sample of the columns that hold liquid.
template <class R>
void Swirl(DyeField<R>& f, const WaveField<R>& w, R dt) {
  const int n = f.n, k = f.count, cells = n * n;
  const R one = FromInt<R>(1), half = Lit<R>(0.5), limit = Lit<R>(0.5);
  const R turn = w.omega * dt;
  // Lengths in the longer column side u (cm^2 may pass Q16.16's range; a box's columns need
  // not be square): a column's centre lies within n/2 of the axis, the core within n.
  const R u = Max(f.cell_x, f.cell_z);
  const R sx = f.cell_x / u, sz = f.cell_z / u;
  const R core_u = Min(w.core / u, FromInt<R>(n));
  const R core2 = core_u * core_u;
  using M = DyeMath<R>;
  using C = typename M::C;
  for (int l = 0; l < f.layers; ++l) {
    typename DyeStore<R>::type* layer = f.c + static_cast<size_t>(l) * cells * k;
    for (int q = 0; q < cells * k; ++q) f.scratch[q] = layer[q];
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int at = j * n + i;
        if (!(f.share[at] > R())) continue;
        const R x = FromRatio<R>(2 * i + 1 - n, 2) * sx, z = FromRatio<R>(2 * j + 1 - n, 2) * sz;
        const R r2 = x * x + z * z;
        const R phi = Clamp(r2 < core2 ? turn : turn * (core2 / Max(r2, one)), -limit, limit);
        const R cs = one - phi * phi * half, sn = phi - phi * phi * phi / FromInt<R>(6);
        // The departure point, in columns from the grid's corner.
        const R dx = (x * cs - z * sn) / sx + FromInt<R>(n) * half - half;
        const R dz = (x * sn + z * cs) / sz + FromInt<R>(n) * half - half;
        const R top = FromInt<R>(n - 1);
        const R cx = Clamp(dx, R(), top), cz = Clamp(dz, R(), top);
        const int i0 = Min(ToIndex(cx), n - 2), j0 = Min(ToIndex(cz), n - 2);
        const R tx = cx - FromInt<R>(i0), tz = cz - FromInt<R>(j0);
        const int corner[4] = {j0 * n + i0, j0 * n + i0 + 1, (j0 + 1) * n + i0,
                               (j0 + 1) * n + i0 + 1};
        const R weight[4] = {(one - tx) * (one - tz), tx * (one - tz), (one - tx) * tz, tx * tz};
        R sum_w = R();
        C acc[kMaxDyes] = {};
        for (int q = 0; q < 4; ++q) {
          if (!(f.share[corner[q]] > R()) || !(weight[q] > R())) continue;
          sum_w += weight[q];
          for (int d = 0; d < k; ++d)
            acc[d] += M::Mul(M::Load(f.scratch[corner[q] * k + d]), weight[q]);
        }
        if (!(sum_w > Lit<R>(0.01))) continue;
        for (int d = 0; d < k; ++d) {
          layer[at * k + d] = M::Save(Clamp(M::Div(acc[d], sum_w), M::Zero(), M::One()));
        }
      }
    }
  }
}

// 4. Diffusion: backward Euler, split (Lie) into the layers' plane and the columns'
// vertical: D dt / dx^2 between neighbouring cells of a layer (as much as the thinner of the
// two columns passes), D dt / thickness^2 between the layers of a column. Each sub-step is
// one Gauss-Seidel sweep of each part, every cell a weighted mean of itself and its
// neighbours; the weights are formed once an update (no division in the sweeps).
template <class R>
void Diffuse(DyeField<R>& f, R dt) {
  using M = DyeMath<R>;
  using C = typename M::C;
  using S = typename DyeStore<R>::type;
  const int n = f.n, k = f.count, cells = n * n, layers = f.layers;
  const R num = f.diffusion * (dt / FromInt<R>(f.sweeps));
  if (!(num > R())) return;
  const C one = M::One(), most = M::Ratio(kDyeMostAlpha, 1);
  const C ax = M::Alpha(num, f.cell_x, f.cell_x, most);
  const C az = M::Alpha(num, f.cell_z, f.cell_z, most);
  const R per_layer = FromInt<R>(1) / FromInt<R>(layers);
  // The weights: [0] itself, [1..4] its -x, +x, -z, +z neighbours (0: none); with layers,
  // [5], [6] itself and its neighbour at an end layer, [7], [8] between two.
  S* wt = f.weights;
  for (int at = 0; at < cells; ++at) {
    S* w = wt + at * kDyeWeights;
    if (!(f.share[at] > R())) continue;
    const int i = at % n, j = at / n;
    const R th = f.depth[at] * per_layer;
    C a[4] = {};
    auto side = [&](int q, int ni, int nj, C base) {
      if (ni < 0 || nj < 0 || ni >= n || nj >= n || !(f.share[nj * n + ni] > R())) return;
      const R other = f.depth[nj * n + ni] * per_layer;
      a[q] = other < th ? M::Mul(base, other / th) : base;
    };
    side(0, i - 1, j, ax);
    side(1, i + 1, j, ax);
    side(2, i, j - 1, az);
    side(3, i, j + 1, az);
    const C den = one + a[0] + a[1] + a[2] + a[3];
    w[0] = M::Save(M::Weight(one, den));
    for (int q = 0; q < 4; ++q) w[1 + q] = M::Save(M::Weight(a[q], den));
    if (layers > 1) {
      const C av = M::Alpha(num, th, th, most);
      w[5] = M::Save(M::Weight(one, one + av)), w[6] = M::Save(M::Weight(av, one + av));
      w[7] = M::Save(M::Weight(one, one + av + av)), w[8] = M::Save(M::Weight(av, one + av + av));
    }
  }
  const int step[4] = {-1, 1, -n, n};
  for (int s = 0; s < f.sweeps; ++s) {
    const bool forward = (s & 1) == 0;
    for (int l = 0; l < layers; ++l) {
      S* layer = f.c + static_cast<size_t>(l) * cells * k;
      for (int q = 0; q < cells; ++q) {
        const int at = forward ? q : cells - 1 - q;
        if (!(f.share[at] > R())) continue;
        const S* w = wt + at * kDyeWeights;
        C wq[5];
        for (int e = 0; e < 5; ++e) wq[e] = M::Load(w[e]);
        for (int d = 0; d < k; ++d) {
          C sum = M::Mul2(M::Load(layer[at * k + d]), wq[0]);
          for (int e = 0; e < 4; ++e) {
            if (wq[1 + e] != C()) sum += M::Mul2(M::Load(layer[(at + step[e]) * k + d]), wq[1 + e]);
          }
          layer[at * k + d] = M::Save(Clamp(sum, M::Zero(), one));
        }
      }
    }
    if (layers == 1) continue;
    for (int at = 0; at < cells; ++at) {
      if (!(f.share[at] > R())) continue;
      const S* w = wt + at * kDyeWeights;
      const C end_self = M::Load(w[5]), end_nb = M::Load(w[6]);
      const C mid_self = M::Load(w[7]), mid_nb = M::Load(w[8]);
      for (int d = 0; d < k; ++d) {
        S* c = f.c + static_cast<size_t>(at) * k + d;  // layer l at c[l * cells * k]
        const size_t stride = static_cast<size_t>(cells) * k;
        for (int l0 = 0; l0 < layers; ++l0) {
          const int l = forward ? l0 : layers - 1 - l0;
          const bool end = l == 0 || l == layers - 1;
          C sum = M::Mul2(M::Load(c[l * stride]), end ? end_self : mid_self);
          const C nb = end ? end_nb : mid_nb;
          if (l > 0) sum += M::Mul2(M::Load(c[(l - 1) * stride]), nb);
          if (l + 1 < layers) sum += M::Mul2(M::Load(c[(l + 1) * stride]), nb);
          c[l * stride] = M::Save(Clamp(sum, M::Zero(), one));
        }
      }
    }
  }
}

// 5. Scaled to the container's exact amounts (a scale, so that clear water stays clear),
// with the clear water as one more component: each cell's dyes and clear water are then
// made to add up to 1 again, so no cell holds more dye than liquid. Columns that hold no
// liquid now take the mean (what they held when they went dry is not the container's any
// more: a tipped glass refills them, and pours from them). Returns the largest difference
// of any cell from the mean.
template <class R>
typename DyeMath<R>::C Renormalise(DyeField<R>& f, const int64_t* have, int64_t volume_ul) {
  using M = DyeMath<R>;
  using C = typename M::C;
  const int cells = f.n * f.n, k = f.count;
  const size_t stride = static_cast<size_t>(cells) * k;
  const R per_layer = FromInt<R>(1) / FromInt<R>(f.layers);
  const C one = M::One();
  // Component k is the clear water: 1 less the cell's dyes.
  C target[kMaxDyes + 1], implied[kMaxDyes + 1] = {};
  int64_t held = 0;
  for (int d = 0; d < k; ++d) target[d] = DyeField_Mean<R>(have[d], volume_ul), held += have[d];
  target[k] = DyeField_Mean<R>(volume_ul - held, volume_ul);
  for (int at = 0; at < cells; ++at) {
    if (!(f.share[at] > R())) continue;
    C column[kMaxDyes + 1] = {};
    for (int l = 0; l < f.layers; ++l) {
      const typename DyeStore<R>::type* cell = f.c + l * stride + static_cast<size_t>(at) * k;
      C dyed = M::Zero();
      for (int d = 0; d < k; ++d) {
        const C c = M::Load(cell[d]);
        column[d] += c, dyed += c;
      }
      column[k] += Max(M::Zero(), one - dyed);
    }
    for (int d = 0; d <= k; ++d) implied[d] += M::Mul(M::Mul(column[d], f.share[at]), per_layer);
  }
  // Each component's scale; one the grid has (nearly) none of is spread alike.
  R scale[kMaxDyes + 1];
  bool alike[kMaxDyes + 1];
  for (int d = 0; d <= k; ++d) {
    alike[d] = !(implied[d] * 16 > target[d]) || !(implied[d] > M::Zero());
    scale[d] = alike[d] ? R() : M::Scale(target[d], implied[d]);
  }
  C spread = M::Zero();
  for (int l = 0; l < f.layers; ++l) {
    for (int at = 0; at < cells; ++at) {
      typename DyeStore<R>::type* cell = f.c + l * stride + static_cast<size_t>(at) * k;
      if (!(f.share[at] > R())) {
        for (int d = 0; d < k; ++d) cell[d] = M::Save(target[d]);
        continue;
      }
      C v[kMaxDyes + 1], dyed = M::Zero(), total = M::Zero();
      for (int d = 0; d < k; ++d) {
        const C c = M::Load(cell[d]);
        v[d] = alike[d] ? target[d] : M::Mul(c, scale[d]);
        dyed += c;
      }
      v[k] = alike[k] ? target[k] : M::Mul(Max(M::Zero(), one - dyed), scale[k]);
      for (int d = 0; d <= k; ++d) total += v[d];
      const C inverse = total > M::Zero() ? M::Inverse(total) : one;
      for (int d = 0; d < k; ++d) {
        const C c = total > M::Zero() ? Clamp(M::Mul2(v[d], inverse), M::Zero(), one) : target[d];
        cell[d] = M::Save(c);
        spread = Max(spread, M::Abs(c - target[d]));
      }
    }
  }
  return spread;
}

}  // namespace

template <class R>
void WorldPhases<R>::Dyes(W& w) {
  if (w.dyes_ == nullptr) return;
  for (int i = 0; i < w.container_count_; ++i) {
    DyeField<R>* field = w.containers_[i].dye_field;
    if (field == nullptr || ++field->since_update < field->every) continue;
    DyeField<R>& f = *field;
    const R dt = w.dt_ * FromInt<R>(f.since_update);
    f.since_update = 0;
    const ContainerState<R>& c = w.containers_[i];
    const int k = f.count, cells = f.n * f.n;
    const int64_t* have = w.dyes_->container + static_cast<size_t>(i) * k;
    const int64_t volume = c.volume_ul;
    auto clear_pending = [&f, cells, k]() {
      if (!f.any_pending) return;
      for (int q = 0; q < cells * (2 + k); ++q) f.pending[q] = 0;
      f.any_pending = false;
    };
    if (f.asleep || volume <= 0) {
      // Asleep (or empty): uniform at the container's mean, refreshed when it moved.
      clear_pending();
      using M = DyeMath<R>;
      const typename M::C tolerance = M::Ratio(1, 4 * kDyeUniformInverse);
      bool moved = false;
      for (int d = 0; d < k && !moved; ++d) {
        moved = M::Abs(DyeField_Mean<R>(have[d], volume) - M::Load(f.c[d])) > tolerance;
      }
      if (moved) DyeField_Fill(f, have, volume);
      f.asleep = true;
      continue;
    }
    Geometry(c, f);
    if (f.any_pending) {
      int64_t arrived = 0;
      for (int at = 0; at < cells; ++at) arrived += f.pending[at * (2 + k)];
      const int64_t before = Max<int64_t>(0, volume - arrived);
      for (int at = 0; at < cells; ++at) {
        const int64_t* row = f.pending + static_cast<size_t>(at) * (2 + k);
        if (row[0] > 0) Spread(f, at, row[0], row + 1, row[1 + k] / row[0], before);
      }
      clear_pending();
    }
    if (c.surface != nullptr && (w.features_ & kFeatureVortex) != 0 &&
        Abs(c.surface->omega) > Lit<R>(0.05)) {
      Swirl(f, *c.surface, dt);
    }
    Diffuse(f, dt);
    if (!(Renormalise(f, have, volume) > DyeMath<R>::Ratio(1, kDyeUniformInverse))) {
      DyeField_Fill(f, have, volume);
      f.asleep = true;
    }
    ++f.version;
  }
}

#define SHIZUKU_X(R) template void WorldPhases<R>::Dyes(World<R>&);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
