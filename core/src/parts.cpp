// Concave containers' convex parts (parts.h): the split of a profile, the parts' shapes and
// set-up, and their levels. The flows between them are phase_flows.cpp.
#include "parts_internal.h"

namespace shizuku {

int Container_SplitProfile(const ContainerDesc& d, int starts[kMaxParts + 1]) {
  starts[0] = 0;
  if (d.shape != Shape::kProfile || d.profile_count < 3) return 1;
  auto radius = [&d](int i) { return d.profile_r[i].e6 > 0 ? d.profile_r[i].e6 : int64_t{0}; };
  int n = 1;
  for (int i = 1; i + 1 < d.profile_count && i < kMaxProfilePoints - 1; ++i) {
    const int64_t z0 = d.profile_z[i - 1].e6, z1 = d.profile_z[i].e6, z2 = d.profile_z[i + 1].e6;
    const int64_t r0 = radius(i - 1), r1 = radius(i), r2 = radius(i + 1);
    // The slope dr/dz grows at point i: the solid bends outwards there, not convex. (Exact
    // in integers: lengths up to 2e8 in 10^-6 cm, products below 2^63.)
    if ((r2 - r1) * (z1 - z0) > (r1 - r0) * (z2 - z1)) {
      if (n > kMaxParts) return kMaxParts + 1;
      starts[n++] = i;
    }
  }
  return n;
}

namespace parts_detail {

template <class R>
int64_t PartVolumeBelow(const ContainerPart<R>& p, Vec3<R> u, R H, R* area_cm2) {
  const ContainerShape<R>& g = p.shape;
  R area = R();
  const R v = Container_ClosedVolume(g, u, Container_FromCm(g, H - u.y * p.centre_y),
                                     area_cm2 ? &area : nullptr);
  if (area_cm2 != nullptr) {
    // The section's area in the part's unit squared, as cm^2.
    *area_cm2 = g.scale == 0 ? area : SatMul(area, FromInt<R>(int64_t{1} << (2 * g.scale)));
  }
  const int64_t ul = Container_ToMicrolitres(g, v);
  return ul < p.capacity_ul ? ul : p.capacity_ul;
}

template <class R>
R PartLevel(const ContainerPart<R>& p, Vec3<R> u, int64_t ul, R guess) {
  const ContainerShape<R>& g = p.shape;
  const R offset = u.y * p.centre_y;
  R h;
  if (ul <= 0) {
    h = Container_BottomHeight(g, u);
  } else {
    const R guess_own = guess < Huge<R>() ? Container_FromCm(g, guess - offset) : Huge<R>();
    h = Container_ClosedLevel(g, u, Container_FromMicrolitres(g, ul), guess_own);
  }
  return Container_ToCm(g, h) + offset;
}

template <class R>
R PartBottom(const ContainerPart<R>& p, Vec3<R> u) {
  return Container_ToCm(p.shape, Container_BottomHeight(p.shape, u)) + u.y * p.centre_y;
}

#define SHIZUKU_X(R)                                                            \
  template int64_t PartVolumeBelow<R>(const ContainerPart<R>&, Vec3<R>, R, R*); \
  template R PartLevel<R>(const ContainerPart<R>&, Vec3<R>, int64_t, R);        \
  template R PartBottom<R>(const ContainerPart<R>&, Vec3<R>);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace parts_detail

using namespace parts_detail;  // NOLINT: this file's own helpers

template <class R>
size_t WorldPhases<R>::PartsBytes(const SceneDesc& desc) {
  size_t n = 0;
  for (int i = 0; i < desc.container_count; ++i) {
    int starts[kMaxParts + 1];
    const int parts = Container_SplitProfile(desc.containers[i], starts);
    if (parts > 1 && parts <= kMaxParts) {
      const size_t k = static_cast<size_t>(parts);
      n += Arena::BytesFor<ContainerParts<R>>(1) + Arena::BytesFor<ContainerPart<R>>(k) +
           Arena::BytesFor<PartFlow<R>>(k - 1);
      if ((desc.features & kFeatureFlows) != 0) n += Arena::BytesFor<FlowPackets>(k - 1);
    }
  }
  return n;
}

template <class R>
bool WorldPhases<R>::InitParts(W& w, const SceneDesc& desc) {
  for (int i = 0; i < w.container_count_; ++i) {
    const ContainerDesc& d = desc.containers[i];
    int starts[kMaxParts + 1];
    const int n = Container_SplitProfile(d, starts);
    if (n <= 1) continue;
    if (n > kMaxParts) return false;  // the reader refuses such a profile
    ContainerParts<R>* parts = w.arena_.template TakeArray<ContainerParts<R>>(1);
    if (parts == nullptr) return false;
    *parts = ContainerParts<R>{};
    parts->count = n;
    const size_t count = static_cast<size_t>(n);
    parts->part = w.arena_.template TakeArray<ContainerPart<R>>(count);
    parts->flow = w.arena_.template TakeArray<PartFlow<R>>(count - 1);
    if ((w.features_ & kFeatureFlows) != 0) {
      parts->packets = w.arena_.template TakeArray<FlowPackets>(count - 1);
      if (parts->packets == nullptr) return false;
      for (size_t j = 0; j + 1 < count; ++j) parts->packets[j] = FlowPackets{};
    }
    if (parts->part == nullptr || parts->flow == nullptr) return false;
    const int64_t height = d.profile_z[d.profile_count - 1].e6;
    for (int k = 0; k < n; ++k) {
      const int a = starts[k], b = k + 1 < n ? starts[k + 1] : d.profile_count - 1;
      ContainerDesc pd = d;
      pd.profile_count = b - a + 1;
      for (int m = 0; m <= b - a; ++m) {
        pd.profile_z[m].e6 = d.profile_z[a + m].e6 - d.profile_z[a].e6;
        pd.profile_r[m] = d.profile_r[a + m];
      }
      pd.height.e6 = pd.profile_z[b - a].e6;
      ContainerPart<R>& p = parts->part[k];
      p = ContainerPart<R>{};
      p.shape = ContainerShape_FromDesc<R>(pd);
      p.shape.nodes = w.params_.container_nodes;
      // The part's centre and top on the container's axis (C is the middle of the inner
      // height): exact from the scene's integers.
      p.centre_y = FromRatio<R>(d.profile_z[a].e6 + d.profile_z[b].e6 - height, 2000000);
      p.top_y = FromRatio<R>(2 * d.profile_z[b].e6 - height, 2000000);
      p.top_radius = FromE6<R>(d.profile_r[b].e6 > 0 ? d.profile_r[b].e6 : 0);
      p.capacity_ul = Container_ToMicrolitres(p.shape, p.shape.capacity);
    }
    for (int j = 0; j + 1 < n; ++j) {
      parts->flow[j] = PartFlow<R>{};
      parts->flow[j].began_step = -1;
    }
    // The liquid at the start, as it stood upright: the parts filled from the bottom along
    // the axis, the rest in the last. Tilted at the start, it runs from there at the rate
    // the openings allow (a bottle tipped at t = 0), and what is over the rim pours now.
    ContainerState<R>& c = w.containers_[i];
    c.parts = parts;
    ++w.parts_count_;
    const Vec3<R> u = Container_Up(c.rotation);
    int64_t left = c.volume_ul;
    for (int k = 0; k + 1 < n; ++k) {
      const int64_t v = parts->part[k].capacity_ul < left ? parts->part[k].capacity_ul : left;
      parts->part[k].volume_ul = v;
      left -= v;
    }
    parts->part[n - 1].volume_ul = left;
    for (int k = 0; k < n; ++k) parts->part[k].level = Huge<R>();
    c.up_local = u;
    RefreshParts(w, i);
  }
  return true;
}

template <class R>
void WorldPhases<R>::RefreshParts(W& w, int i) {
  ContainerState<R>& c = w.containers_[i];
  ContainerParts<R>& ps = *c.parts;
  const int n = ps.count;
  // (What came or went, Transfer already gave to or took from the parts: transfer.cpp.)
  const Vec3<R> u = c.up_local;
  int64_t held = 0;
  for (int k = 0; k < n; ++k) {
    ContainerPart<R>& p = ps.part[k];
    p.level = PartLevel(p, u, p.volume_ul, p.level);
    if (k + 1 < n) held += p.volume_ul;
  }
  // Liquid comes in through the rim: it lands on the last part's surface (its bottom, the
  // opening below it, when it is empty) and runs on from there as a falling or wall flow.
  c.level = ps.part[n - 1].level;
  // The rim's V_m is the last part's (a convex part: liquid above its lowest rim point
  // pours); what the parts below hold stays.
  const ContainerPart<R>& top = ps.part[n - 1];
  int64_t vm = Container_ToMicrolitres(top.shape, Container_MaxVolume(top.shape, u));
  if (vm > top.capacity_ul) vm = top.capacity_ul;
  c.max_volume_ul = held + vm;
}

template <class R>
void WorldPhases<R>::RefreshLevel(W& w, int i) {
  ContainerState<R>& c = w.containers_[i];
  if (c.parts != nullptr) {
    RefreshParts(w, i);
    return;
  }
  // The rule is Newton's from the last level: where it returned that level unchanged for the
  // same volume, displacement and tilt, it would again.
  if ((c.kept & kContainerLevelSettled) != 0) return;
  const ContainerShape<R>& g = c.geometry;
  const R before = c.level;
  c.level = Container_ToCm(
      g,
      Container_LevelFrom(g, c.up_local, Container_FromMicrolitres(g, c.volume_ul + c.displaced_ul),
                          c.max_volume, Container_FromCm(g, c.level)));
  if (c.level == before) c.kept |= kContainerLevelSettled;
}

#define SHIZUKU_X(R)                                                    \
  template size_t WorldPhases<R>::PartsBytes(const SceneDesc&);         \
  template bool WorldPhases<R>::InitParts(World<R>&, const SceneDesc&); \
  template void WorldPhases<R>::RefreshParts(World<R>&, int);           \
  template void WorldPhases<R>::RefreshLevel(World<R>&, int);
SHIZUKU_FOR_EACH_REAL(SHIZUKU_X)
#undef SHIZUKU_X

}  // namespace shizuku
