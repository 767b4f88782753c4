// The dye grids (dye_field.h): their bytes and set-up, and what Transfer asks of them when
// liquid arrives in or leaves a container at a point. The update (arrivals spread, swirl,
// diffusion, renormalisation) is the step's phase in phase_dyes.cpp.
#include "dye_field_internal.h"

namespace shizuku {

namespace {

int Clamped(int v, int lo, int hi, int otherwise) {
  return v < lo || v > hi ? otherwise : v;
}

}  // namespace

int DyeGrid(const SceneDesc& d) {
  return Clamped(d.dye_grid, kDyeGridMin, kDyeGridMax, kDyeGridDefault);
}
int DyeLayers(const SceneDesc& d) {
  return Clamped(d.dye_layers, kDyeLayersMin, kDyeLayersMax, kDyeLayersDefault);
}

template <class R>
size_t DyeField_Bytes(const SceneDesc& d, int count) {
  const size_t cells = static_cast<size_t>(DyeGrid(d) * DyeGrid(d));
  const size_t k = static_cast<size_t>(count);
  const size_t layers = static_cast<size_t>(DyeLayers(d));
  return Arena::BytesFor<DyeField<R>>(1) + 2 * Arena::BytesFor<uint8_t>(cells) +
         3 * Arena::BytesFor<R>(cells) +
         Arena::BytesFor<typename DyeStore<R>::type>(cells * layers * k) +
         Arena::BytesFor<int64_t>(cells * (2 + k));
}

template <class R>
size_t DyeField_ScratchBytes(const SceneDesc& d, int count) {
  const size_t cells = static_cast<size_t>(DyeGrid(d) * DyeGrid(d));
  return Arena::BytesFor<typename DyeStore<R>::type>(cells * static_cast<size_t>(count)) +
         Arena::BytesFor<typename DyeStore<R>::type>(cells * kDyeWeights);
}

template <class R>
int DyeField_ColumnAt(const DyeField<R>& f, R x, R z) {
  const R half = Lit<R>(0.5);
  const R fx = x / f.cell_x + FromInt<R>(f.n) * half;
  const R fz = z / f.cell_z + FromInt<R>(f.n) * half;
  // Clamped before the conversion: a point far off the grid takes its edge.
  const R top = FromInt<R>(f.n - 1);
  const int i = ToIndex(Clamp(fx, R(), top));
  const int j = ToIndex(Clamp(fz, R(), top));
  return f.nearest[j * f.n + i];
}

namespace {

// The container's widest inner half-widths (cm, local x and z) and the local y of the
// bottom of the column at radius rho (revolution shapes) or anywhere (a box).
template <class R>
struct Section {
  R half_x, half_z;
  const ContainerDesc* desc;

  R BottomAt(R rho) const {
    const ContainerDesc& c = *desc;
    const R h = FromE6<R>(c.height.e6);
    const R base = -h * Lit<R>(0.5);
    if (c.shape == Shape::kFrustum) {
      const R rb = FromE6<R>(c.radius_bottom.e6), rt = FromE6<R>(c.radius_top.e6);
      if (!(rho > rb) || !(rt > rb)) return base;
      if (!(rho - rb < rt - rb)) return base + h;  // beyond the rim's radius (and no division)
      return base + h * ((rho - rb) / (rt - rb));
    }
    if (c.shape == Shape::kProfile && c.profile_count > 1) {
      for (int k = 0; k + 1 < c.profile_count; ++k) {
        const R z0 = FromE6<R>(c.profile_z[k].e6), z1 = FromE6<R>(c.profile_z[k + 1].e6);
        const R r0 = FromE6<R>(c.profile_r[k].e6), r1 = FromE6<R>(c.profile_r[k + 1].e6);
        if (!(rho > r0)) return base + z0;
        if (!(rho > r1) && r1 > r0) return base + z0 + (z1 - z0) * ((rho - r0) / (r1 - r0));
      }
      return base + h;
    }
    return base;  // a cylinder or a box: a flat bottom
  }
};

template <class R>
Section<R> SectionOf(const ContainerDesc& c) {
  Section<R> s{R(), R(), &c};
  switch (c.shape) {
    case Shape::kCylinder:
      s.half_x = s.half_z = FromE6<R>(c.radius.e6);
      break;
    case Shape::kFrustum:
      s.half_x = s.half_z = FromE6<R>(Max(c.radius_bottom.e6, c.radius_top.e6));
      break;
    case Shape::kBox:
      s.half_x = FromE6<R>(c.size.x.e6 / 2);
      s.half_z = FromE6<R>(c.size.z.e6 / 2);
      break;
    default: {
      int64_t most = 0;
      for (int k = 0; k < c.profile_count; ++k) most = Max(most, c.profile_r[k].e6);
      s.half_x = s.half_z = FromE6<R>(most);
      break;
    }
  }
  return s;
}

}  // namespace

template <class R>
bool WorldPhases<R>::InitDyeFields(W& w, const SceneDesc& desc) {
  const DyeState& s = *w.dyes_;
  const int n = DyeGrid(desc), layers = DyeLayers(desc), k = s.count;
  const size_t cells = static_cast<size_t>(n * n);
  using S = typename DyeStore<R>::type;
  S* scratch = w.arena_.template TakeArray<S>(cells * static_cast<size_t>(k));
  S* weights = w.arena_.template TakeArray<S>(cells * kDyeWeights);
  // Steps between updates: the step rate over dye_hz, at least one.
  const int hz = desc.dye_hz > 0 ? desc.dye_hz : kDyeHzDefault;
  const int every = Max(1, w.step_hz_ / hz);
  const int sweeps = Clamped(desc.dye_sweeps, kDyeSweepsMin, kDyeSweepsMax, kDyeSweepsDefault);
  for (int i = 0; i < w.container_count_; ++i) {
    DyeField<R>* f = w.arena_.template TakeArray<DyeField<R>>(1);
    if (f == nullptr) return false;
    *f = DyeField<R>{};
    f->n = n;
    f->layers = layers;
    f->count = k;
    f->wet = w.arena_.template TakeArray<uint8_t>(cells);
    f->nearest = w.arena_.template TakeArray<uint8_t>(cells);
    f->bottom = w.arena_.template TakeArray<R>(cells);
    f->share = w.arena_.template TakeArray<R>(cells);
    f->depth = w.arena_.template TakeArray<R>(cells);
    f->c = w.arena_.template TakeArray<S>(cells * static_cast<size_t>(layers * k));
    f->pending = w.arena_.template TakeArray<int64_t>(cells * static_cast<size_t>(2 + k));
    f->scratch = scratch;
    f->weights = weights;
    if (!w.arena_.Ok()) return false;
    f->every = every;
    f->sweeps = sweeps;
    f->diffusion = FromE6<R>(desc.dye_diffusion.e6);
    const Section<R> sec = SectionOf<R>(desc.containers[i]);
    f->cell_x = sec.half_x * FromInt<R>(2) / FromInt<R>(n);
    f->cell_z = sec.half_z * FromInt<R>(2) / FromInt<R>(n);
    const bool round = desc.containers[i].shape != Shape::kBox;
    for (int j = 0; j < n; ++j) {
      for (int c = 0; c < n; ++c) {
        const int at = j * n + c;
        // In units of the half-width (1 at the wall), so that the test stays in range.
        const R u = (FromInt<R>(2 * c + 1 - n)) / FromInt<R>(n);
        const R v = (FromInt<R>(2 * j + 1 - n)) / FromInt<R>(n);
        const R rho2 = u * u + v * v;
        f->wet[at] = static_cast<uint8_t>(!round || !(rho2 > FromInt<R>(1)));
        f->bottom[at] = sec.BottomAt(round ? sec.half_x * Sqrt(rho2) : R());
        f->share[at] = f->depth[at] = R();
      }
    }
    // Every column's nearest wet column (by the distance between centres, in cells).
    for (int j = 0; j < n; ++j) {
      for (int c = 0; c < n; ++c) {
        int best = j * n + c, best_d = 1 << 30;
        for (int q = 0; q < static_cast<int>(cells) && !f->wet[j * n + c]; ++q) {
          if (!f->wet[q]) continue;
          const int di = q % n - c, dj = q / n - j, d2 = di * di + dj * dj;
          if (d2 < best_d) best_d = d2, best = q;
        }
        f->nearest[j * n + c] = static_cast<uint8_t>(best);
      }
    }
    for (size_t q = 0; q < cells * static_cast<size_t>(2 + k); ++q) f->pending[q] = 0;
    // The start: every column holds the container's mean.
    DyeField_Fill(*f, s.container + static_cast<size_t>(i) * k, w.containers_[i].volume_ul);
    f->asleep = true;
    w.containers_[i].dye_field = f;
  }
  return true;
}

template <class R>
void DyeField_Fill(DyeField<R>& f, const int64_t* amounts, int64_t volume_ul) {
  typename DyeMath<R>::S mean[kMaxDyes];
  for (int d = 0; d < f.count; ++d)
    mean[d] = DyeMath<R>::Save(DyeField_Mean<R>(amounts[d], volume_ul));
  const int total = f.n * f.n * f.layers;
  for (int q = 0; q < total; ++q) {
    for (int d = 0; d < f.count; ++d) f.c[q * f.count + d] = mean[d];
  }
  ++f.version;
}

template <class R>
void WorldPhases<R>::DyeArrive(W& w, int i, const Crossing<R>* at, int64_t ul,
                               const int64_t* moved) {
  DyeField<R>* f = w.containers_[i].dye_field;
  if (f == nullptr || ul <= 0) return;
  const int k = f->count;
  if (at == nullptr && w.containers_[i].volume_ul > 0) {
    // Liquid arriving nowhere in particular (through the rim, when a container is dipped in
    // another) mixes into every cell alike; a sleeping field stays uniform and takes the
    // new mean at its next update.
    if (f->asleep) return;
    using M = DyeMath<R>;
    const R r = FromRatio<R>(ul, w.containers_[i].volume_ul + ul);
    typename M::C in[kMaxDyes];
    for (int d = 0; d < k; ++d) in[d] = DyeField_Mean<R>(moved[d], ul);
    const int total = f->n * f->n * f->layers;
    for (int q = 0; q < total; ++q) {
      for (int d = 0; d < k; ++d) {
        const typename M::C c = M::Load(f->c[q * k + d]);
        f->c[q * k + d] = M::Save(c + M::Mul(in[d] - c, r));
      }
    }
    ++f->version;
    return;
  }
  if (w.containers_[i].volume_ul <= 0) {
    // Into an empty container: all of it is what arrived (and nothing else is pending).
    DyeField_Fill(*f, moved, ul);
    f->asleep = true;
    if (f->any_pending) {
      const int rows = f->n * f->n * (2 + k);
      for (int q = 0; q < rows; ++q) f->pending[q] = 0;
      f->any_pending = false;
    }
    return;
  }
  if (f->asleep) {
    // Liquid of the container's own composition changes nothing.
    using M = DyeMath<R>;
    const typename M::C tolerance = M::Ratio(1, kDyeUniformInverse);
    bool same = true;
    for (int d = 0; d < k && same; ++d) {
      same = !(M::Abs(DyeField_Mean<R>(moved[d], ul) - M::Load(f->c[d])) > tolerance);
    }
    if (same) return;
    f->asleep = false;
  }
  const ContainerState<R>& c = w.containers_[i];
  const Vec3<R> p = c.rotation.TransposeMul(at->point - c.pose.position);
  const int col = DyeField_ColumnAt(*f, p.x, p.z);
  int64_t* row = f->pending + static_cast<size_t>(col) * (2 + k);
  row[0] += ul;
  for (int d = 0; d < k; ++d) row[1 + d] += moved[d];
  // How deep it plunges: as deep as its downward speed would carry it up, v^2 / 2g (a jet
  // from a tap goes through a glass, a drip stays on top); kept as µL x mm.
  const R down = Clamp(-at->velocity.y, R(), FromInt<R>(1000)) / Lit<R>(44.2869);  // sqrt(2g)
  row[1 + k] += DyeField_Part(down * down * FromInt<R>(10), ul);
  f->any_pending = true;
}

template <class R>
bool WorldPhases<R>::DyeDepart(W& w, int i, const Crossing<R>* at, int64_t ul, int64_t* moved) {
  const DyeField<R>* f = w.containers_[i].dye_field;
  if (f == nullptr || at == nullptr || f->asleep) return false;
  const ContainerState<R>& c = w.containers_[i];
  const int k = f->count;
  const int64_t* have = w.dyes_->container + static_cast<size_t>(i) * k;
  if (ul >= c.volume_ul) {
    for (int d = 0; d < k; ++d) moved[d] = have[d];
    return true;
  }
  // The composition of the top cell of the column there (the surface is what pours).
  const Vec3<R> p = c.rotation.TransposeMul(at->point - c.pose.position);
  const int col = DyeField_ColumnAt(*f, p.x, p.z);
  if (!(f->share[col] > R())) return false;  // no liquid there at the last update: the mean
  const typename DyeStore<R>::type* top = f->c + static_cast<size_t>(col) * k;
  for (int d = 0; d < k; ++d)
    moved[d] = Min(have[d], DyeMath<R>::Part(DyeMath<R>::Load(top[d]), ul));
  return true;
}

#define SHIZUKU_X(R)                                                                   \
  template size_t DyeField_Bytes<R>(const SceneDesc&, int);                            \
  template size_t DyeField_ScratchBytes<R>(const SceneDesc&, int);                     \
  template int DyeField_ColumnAt(const DyeField<R>&, R, R);                            \
  template void DyeField_Fill(DyeField<R>&, const int64_t*, int64_t);                  \
  template bool WorldPhases<R>::InitDyeFields(World<R>&, const SceneDesc&);            \
  template void WorldPhases<R>::DyeArrive(World<R>&, int, const Crossing<R>*, int64_t, \
                                          const int64_t*);                             \
  template bool WorldPhases<R>::DyeDepart(World<R>&, int, const Crossing<R>*, int64_t, int64_t*);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
