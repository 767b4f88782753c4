// Marching cubes over the falling liquid's metaballs (metaballs.h): the table, generated at
// compile time, and the three passes of a mesh (the grid the balls span, their field sampled
// brick by brick, each sampled cell polygonised).
#include "shizuku/metaballs.h"

namespace shizuku {
namespace {

// ---- the table ----------------------------------------------------------------------------
// Corner c = x + 2y + 4z. Edge e = axis * 4 + the other two axes' bits (lowest axis first).

constexpr int EdgeBetween(int c0, int c1) {
  const int d = c0 ^ c1;
  const int axis = d == 1 ? 0 : d == 2 ? 1 : 2;
  const int lo = c0 & c1;
  const int x = lo & 1, y = (lo >> 1) & 1, z = (lo >> 2) & 1;
  const int bits = axis == 0 ? y | z << 1 : axis == 1 ? x | z << 1 : x | y << 1;
  return axis * 4 + bits;
}

struct Table {
  int8_t row[256][kMetaballTableRow];
  bool ok;
};

// Each face of the cube is walked counter-clockwise seen from outside the cube; a crossing
// from an outside corner to an inside one starts a piece of the surface's outline, which ends
// at the next crossing from inside to outside. On a face whose corners alternate, this keeps
// the two inside corners apart; the neighbouring cell sees the same face and makes the same
// choice, so the surface has no holes. The pieces chain into loops (each crossed edge ends one
// piece and starts another) that run counter-clockwise seen from outside the liquid; a fan
// of each loop gives the triangles.
constexpr Table MakeTable() {
  Table t{};
  t.ok = true;
  constexpr int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int cfg = 0; cfg < 256; ++cfg) {
    int next[12] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
    for (int a = 0; a < 3; ++a) {
      for (int s = 0; s < 2; ++s) {
        const int u = (a + 1) % 3, v = (a + 2) % 3;  // u x v = +a
        int q[4] = {0, 0, 0, 0};
        bool in[4] = {false, false, false, false};
        for (int i = 0; i < 4; ++i) {
          const int k = s == 1 ? i : 3 - i;  // the -a face is walked the other way round
          q[i] = s << a | uv[k][0] << u | uv[k][1] << v;
          in[i] = ((cfg >> q[i]) & 1) != 0;
        }
        for (int i = 0; i < 4; ++i) {
          if (in[i] || !in[(i + 1) % 4]) continue;
          for (int k = 1; k < 4; ++k) {
            const int j = (i + k) % 4;
            if (in[j] && !in[(j + 1) % 4]) {
              next[EdgeBetween(q[i], q[(i + 1) % 4])] = EdgeBetween(q[j], q[(j + 1) % 4]);
              break;
            }
          }
        }
      }
    }
    bool used[12] = {};
    int n = 0;
    for (int e = 0; e < 12; ++e) {
      if (next[e] < 0 || used[e]) continue;
      int loop[12] = {};
      int len = 0;
      for (int x = e; x >= 0 && !used[x]; x = next[x]) {
        used[x] = true;
        loop[len++] = x;
      }
      for (int k = 1; k + 1 < len; ++k) {
        if (n + 3 >= kMetaballTableRow) {
          t.ok = false;
          break;
        }
        t.row[cfg][n++] = static_cast<int8_t>(loop[0]);
        t.row[cfg][n++] = static_cast<int8_t>(loop[k]);
        t.row[cfg][n++] = static_cast<int8_t>(loop[k + 1]);
      }
    }
    t.row[cfg][n] = -1;
  }
  return t;
}

constexpr Table kTable = MakeTable();
static_assert(kTable.ok, "a case of the marching-cubes table needs more triangles than a row");

// ---- the balls ----------------------------------------------------------------------------

/// cm -> µm, rounded down.
inline int64_t ToUm(Fixed x) {
  return (static_cast<int64_t>(x.raw()) * 10000) >> 16;
}
inline int64_t FloorToInt(double v) {
  const int64_t i = static_cast<int64_t>(v);
  return static_cast<double>(i) > v ? i - 1 : i;
}
inline int64_t ToUm(float x) {
  return FloorToInt(static_cast<double>(x) * 10000.0);
}
inline int64_t ToUm(double x) {
  return FloorToInt(x * 10000.0);
}

constexpr int64_t FloorDiv(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

/// The sphere radius of a volume (cm), the last answer kept: grains, and a splash's droplets,
/// share one volume.
template <class R>
struct RadiusOfVolume {
  int32_t ul = -1;
  R r{};
  R operator()(int32_t volume_ul) {
    if (volume_ul != ul) {
      ul = volume_ul;
      // r = cbrt(3 V / (4 pi)), V = ul / 1000 cm^3; cbrt(3 / (4 pi)) = 0.6203505.
      r = Cbrt(FromRatio<R>(volume_ul, 1000)) * Lit<R>(0.6203505);
    }
    return r;
  }
};

/// Calls f(position, volume_ul) for each ball of `sources`, in a fixed order.
template <class R, class F>
void ForEachBall(const World<R>& w, uint8_t sources, F&& f) {
  auto each = [&](const auto& pool) {
    for (uint16_t s = 1; s <= pool.capacity(); ++s) {
      if (pool.AliveAt(s) && pool.At(s).volume_ul > 0) f(pool.At(s).position, pool.At(s).volume_ul);
    }
  };
  if ((sources & kMetaballGrains) != 0) each(w.grains());
  if ((sources & kMetaballParticles) != 0) each(w.particles());
  if ((sources & kMetaballDroplets) != 0) each(w.droplets());
}

/// A ball's lattice points (inclusive range per axis, absolute lattice coordinates) and where
/// it is: every point nearer than its support h = 2 r is in the range.
template <class R>
struct BallSpan {
  int64_t p_um[3];
  int64_t a0[3], a1[3];
  R h;
};

template <class R>
BallSpan<R> SpanOf(Vec3<R> p, R r, int64_t cell) {
  BallSpan<R> b;
  b.h = r * FromInt<R>(2);
  const int64_t h_um = ToUm(b.h) + 1;
  const R c[3] = {p.x, p.y, p.z};
  for (int a = 0; a < 3; ++a) {
    b.p_um[a] = ToUm(c[a]);
    b.a0[a] = FloorDiv(b.p_um[a] - h_um, cell);
    b.a1[a] = FloorDiv(b.p_um[a] + h_um, cell) + 1;
  }
  return b;
}

// ---- the mesh -----------------------------------------------------------------------------

constexpr uint32_t kEmpty = 0xffffffffu;
constexpr uint32_t kB = kMetaballBrick, kS = kMetaballBrick + 1;  // cells, samples per axis

template <class R>
struct Grid {
  int64_t lo[3];          // lattice coordinates of sample (0, 0, 0)
  uint32_t nb[3];         // bricks per axis
  int64_t cell;           // µm
  const R* samples;       // brick b's at b * kMetaballBrickSamples
  const uint16_t* place;  // brick b's (bx, by, bz) at 4 b
  uint32_t* keys;
  uint16_t* values;
  uint32_t slot_mask, shift;
  uint32_t vertex_limit;
  R iso;
};

/// d f / d axis at sample i of a brick (in samples' units; the scale is normalised away).
template <class R>
R Gradient(const R* f, uint32_t i, uint32_t coord, uint32_t stride) {
  if (coord == 0) return (f[i + stride] - f[i]) * FromInt<R>(2);
  if (coord == kB) return (f[i] - f[i - stride]) * FromInt<R>(2);
  return f[i + stride] - f[i - stride];
}

/// The vertex on edge `e` of cell (x, y, z) of brick b: found in the edge table, or made.
/// False when the mesh or the table holds no more.
template <class R>
bool EdgeVertex(const Grid<R>& g, uint32_t b, uint32_t x, uint32_t y, uint32_t z, int e,
                MeshBuffer* mesh, uint16_t* out) {
  const uint32_t axis = static_cast<uint32_t>(e) >> 2, bits = static_cast<uint32_t>(e) & 3u;
  uint32_t l[3] = {x, y, z};
  const uint32_t o1 = axis == 0 ? 1 : 0, o2 = axis == 2 ? 1 : 2;  // the other two axes
  l[o1] += bits & 1u;
  l[o2] += bits >> 1;
  const uint16_t* pl = g.place + 4 * b;
  const uint32_t gp[3] = {pl[0] * kB + l[0], pl[1] * kB + l[1], pl[2] * kB + l[2]};
  const uint32_t sx = g.nb[0] * kB + 1, sy = g.nb[1] * kB + 1;
  const uint32_t key = ((gp[2] * sy + gp[1]) * sx + gp[0]) * 3 + axis;
  uint32_t h = (key * 2654435761u) >> g.shift;
  while (g.keys[h] != kEmpty) {
    if (g.keys[h] == key) {
      *out = g.values[h];
      return true;
    }
    h = (h + 1) & g.slot_mask;
  }
  if (mesh->vertex_count >= g.vertex_limit) return false;
  const R* f = g.samples + static_cast<size_t>(b) * kMetaballBrickSamples;
  const uint32_t stride[3] = {1, kS, kS * kS};
  const uint32_t i0 = (l[2] * kS + l[1]) * kS + l[0], i1 = i0 + stride[axis];
  const R t = (g.iso - f[i0]) / (f[i1] - f[i0]);
  const double td = ToDouble(t);
  MeshVertex& v = mesh->vertices[mesh->vertex_count];
  float n[3];
  double len2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double at =
        static_cast<double>(g.lo[a] + gp[a]) + (static_cast<uint32_t>(a) == axis ? td : 0.0);
    v.position[a] = static_cast<float>(at * static_cast<double>(g.cell) / 10000.0);
    uint32_t c1[3] = {l[0], l[1], l[2]};
    if (static_cast<uint32_t>(a) == axis) ++c1[a];
    const double g0 = ToDouble(Gradient(f, i0, l[a], stride[a]));
    const double g1 = ToDouble(Gradient(f, i1, c1[a], stride[a]));
    n[a] = static_cast<float>(-(g0 + (g1 - g0) * td));  // the field falls outwards
    len2 += static_cast<double>(n[a]) * n[a];
  }
  if (len2 > 0) {
    const float inv = 1.0f / Sqrt(static_cast<float>(len2));
    for (int a = 0; a < 3; ++a) v.normal[a] = n[a] * inv;
  } else {
    v.normal[0] = v.normal[2] = 0.0f;
    v.normal[1] = 1.0f;
  }
  g.keys[h] = key;
  g.values[h] = static_cast<uint16_t>(mesh->vertex_count);
  *out = static_cast<uint16_t>(mesh->vertex_count++);
  return true;
}

/// Polygonises the 512 cells of brick b.
template <class R>
void MarchBrick(const Grid<R>& g, uint32_t b, MeshBuffer* mesh, MetaballStats* st) {
  const R* f = g.samples + static_cast<size_t>(b) * kMetaballBrickSamples;
  constexpr uint32_t kZ = kS * kS;
  for (uint32_t z = 0; z < kB; ++z) {
    for (uint32_t y = 0; y < kB; ++y) {
      for (uint32_t x = 0; x < kB; ++x) {
        const uint32_t base = (z * kS + y) * kS + x;
        // Bit c: corner c = x + 2y + 4z of the cell is inside.
        const R* p = f + base;
        const R iso = g.iso;
        const uint32_t cfg = (iso < p[0] ? 1u : 0u) | (iso < p[1] ? 2u : 0u) |
                             (iso < p[kS] ? 4u : 0u) | (iso < p[kS + 1] ? 8u : 0u) |
                             (iso < p[kZ] ? 16u : 0u) | (iso < p[kZ + 1] ? 32u : 0u) |
                             (iso < p[kZ + kS] ? 64u : 0u) | (iso < p[kZ + kS + 1] ? 128u : 0u);
        if (cfg == 0 || cfg == 255) continue;
        const int8_t* row = kTable.row[cfg];
        for (int k = 0; row[k] >= 0; k += 3) {
          uint16_t v[3];
          const bool fits = mesh->index_count + 3 <= mesh->index_capacity &&
                            EdgeVertex(g, b, x, y, z, row[k], mesh, &v[0]) &&
                            EdgeVertex(g, b, x, y, z, row[k + 1], mesh, &v[1]) &&
                            EdgeVertex(g, b, x, y, z, row[k + 2], mesh, &v[2]);
          if (!fits) {
            ++st->triangles_dropped;
            continue;
          }
          for (int j = 0; j < 3; ++j) mesh->indices[mesh->index_count++] = v[j];
          ++st->triangles;
        }
      }
    }
  }
}

/// The grid the balls span: its lattice corner and size in cells (false: no ball), with the
/// cell made a whole number of times larger until it spans at most max_cells per axis.
template <class R, class Balls>
bool SpanGrid(const Balls& balls, const MetaballDesc& d, MetaballStats* st, int64_t lo[3],
              int64_t n[3]) {
  RadiusOfVolume<R> radius;
  for (int guard = 0; guard < 16; ++guard) {
    const int64_t cell = static_cast<int64_t>(d.cell_um) * st->coarsen;
    int64_t hi[3] = {INT64_MIN, INT64_MIN, INT64_MIN};
    for (int a = 0; a < 3; ++a) lo[a] = INT64_MAX;
    bool any = false;
    balls([&](Vec3<R> p, int32_t ul) {
      const BallSpan<R> s = SpanOf(p, radius(ul), cell);
      for (int a = 0; a < 3; ++a) {
        lo[a] = s.a0[a] < lo[a] ? s.a0[a] : lo[a];
        hi[a] = s.a1[a] > hi[a] ? s.a1[a] : hi[a];
      }
      any = true;
    });
    if (!any) return false;
    int64_t widest = 0;
    for (int a = 0; a < 3; ++a) {
      n[a] = hi[a] - lo[a];
      widest = n[a] > widest ? n[a] : widest;
    }
    st->cell_um = static_cast<int32_t>(cell);
    if (widest <= d.max_cells) return true;
    const int64_t more = (widest + d.max_cells - 1) / d.max_cells;
    const int64_t next = st->coarsen * (more > 1 ? more : 2);
    if (next * d.cell_um > 100000000) return false;  // beyond 100 m a cell: nothing drawn
    st->coarsen = static_cast<uint32_t>(next);
  }
  return false;
}

template <class R, class Balls>
MetaballStats Build(const Balls& balls, const MetaballDesc& d, void* scratch, size_t scratch_bytes,
                    MeshBuffer* mesh) {
  MetaballStats st{};
  st.coarsen = 1;
  st.cell_um = d.cell_um;
  mesh->vertex_count = mesh->index_count = 0;
  mesh->segments_drawn = mesh->segments_dropped = mesh->droplets_drawn = 0;
  const size_t need = Metaballs_ScratchBytes<R>(d);
  if (need == 0 || scratch == nullptr || scratch_bytes < need) return st;
  Arena arena;
  arena.Init(scratch, scratch_bytes);
  const uint32_t bpa = Metaballs_BricksPerAxis(d.max_cells);
  const uint32_t slots = Metaballs_EdgeSlots(d.max_vertices);
  uint16_t* index = arena.TakeArray<uint16_t>(static_cast<size_t>(bpa) * bpa * bpa);
  R* samples = arena.TakeArray<R>(static_cast<size_t>(d.max_bricks) * kMetaballBrickSamples);
  uint16_t* place = arena.TakeArray<uint16_t>(static_cast<size_t>(d.max_bricks) * 4);
  uint32_t* keys = arena.TakeArray<uint32_t>(slots);
  uint16_t* values = arena.TakeArray<uint16_t>(slots);
  if (!arena.Ok()) return st;

  // 1. The grid the balls span.
  int64_t lo[3], n[3];
  if (!SpanGrid<R>(balls, d, &st, lo, n)) return st;
  const int64_t cell = st.cell_um;
  uint32_t nb[3];
  for (int a = 0; a < 3; ++a) {
    st.grid[a] = static_cast<uint32_t>(n[a]);
    nb[a] = static_cast<uint32_t>((n[a] + kB - 1) / kB);
  }
  for (uint32_t i = 0; i < nb[0] * nb[1] * nb[2]; ++i) index[i] = 0;

  // 2. Each ball's field into the bricks it reaches, a brick taken when first reached.
  const R one = FromInt<R>(1), cell_r = FromRatio<R>(cell, 10000);
  RadiusOfVolume<R> radius;
  balls([&](Vec3<R> p, int32_t ul) {
    const BallSpan<R> s = SpanOf(p, radius(ul), cell);
    const R inv_h = one / s.h;
    int64_t g0[3], g1[3];
    uint32_t b0[3], b1[3];
    R off[3];  // cm from the ball's first lattice point to its centre
    for (int a = 0; a < 3; ++a) {
      g0[a] = s.a0[a] - lo[a];
      g1[a] = s.a1[a] - lo[a];
      b0[a] = g0[a] >= 1 ? static_cast<uint32_t>((g0[a] - 1) / kB) : 0;
      b1[a] = static_cast<uint32_t>(g1[a] / kB);
      if (b1[a] > nb[a] - 1) b1[a] = nb[a] - 1;
      off[a] = FromRatio<R>(s.p_um[a] - s.a0[a] * cell, 10000);
    }
    bool dropped = false;
    for (uint32_t bz = b0[2]; bz <= b1[2]; ++bz) {
      for (uint32_t by = b0[1]; by <= b1[1]; ++by) {
        for (uint32_t bx = b0[0]; bx <= b1[0]; ++bx) {
          uint16_t& e = index[(bz * nb[1] + by) * nb[0] + bx];
          if (e == 0) {
            if (st.bricks == d.max_bricks) {
              dropped = true;
              continue;
            }
            e = static_cast<uint16_t>(++st.bricks);
            uint16_t* pl = place + 4 * (e - 1u);
            pl[0] = static_cast<uint16_t>(bx), pl[1] = static_cast<uint16_t>(by);
            pl[2] = static_cast<uint16_t>(bz), pl[3] = 0;
            R* f = samples + static_cast<size_t>(e - 1u) * kMetaballBrickSamples;
            for (uint32_t i = 0; i < kMetaballBrickSamples; ++i) f[i] = R();
          }
          R* f = samples + static_cast<size_t>(e - 1u) * kMetaballBrickSamples;
          // (d / h)^2 along each axis for the brick's samples within the ball's range.
          const uint32_t b[3] = {bx, by, bz};
          R sq[3][kS];
          uint32_t l0[3], l1[3];
          for (int a = 0; a < 3; ++a) {
            const int64_t first = static_cast<int64_t>(b[a]) * kB;
            l0[a] = static_cast<uint32_t>(g0[a] > first ? g0[a] - first : 0);
            l1[a] = static_cast<uint32_t>(g1[a] - first < kB ? g1[a] - first : kB);
            for (uint32_t i = l0[a]; i <= l1[a]; ++i) {
              const R dx = FromInt<R>(first + i - g0[a]) * cell_r - off[a];
              const R q = dx * inv_h;
              sq[a][i] = q * q;
            }
          }
          for (uint32_t z = l0[2]; z <= l1[2]; ++z) {
            if (!(sq[2][z] < one)) continue;
            for (uint32_t y = l0[1]; y <= l1[1]; ++y) {
              const R qyz = sq[2][z] + sq[1][y];
              if (!(qyz < one)) continue;
              R* row = f + (z * kS + y) * kS;
              for (uint32_t x = l0[0]; x <= l1[0]; ++x) {
                const R q = qyz + sq[0][x];
                if (!(q < one)) continue;
                const R t = one - q;
                row[x] += t * t * t;
              }
            }
          }
        }
      }
    }
    if (dropped) {
      ++st.balls_dropped;
    } else {
      ++st.balls;
    }
  });

  // 3. Every cell of every brick taken, polygonised.
  for (uint32_t i = 0; i < slots; ++i) keys[i] = kEmpty;
  uint32_t shift = 32;
  for (uint32_t s = slots; s > 1; s /= 2) --shift;
  Grid<R> g{};
  for (int a = 0; a < 3; ++a) g.lo[a] = lo[a], g.nb[a] = nb[a];
  g.cell = cell;
  g.samples = samples;
  g.place = place;
  g.keys = keys;
  g.values = values;
  g.slot_mask = slots - 1;
  g.shift = shift;
  g.vertex_limit = mesh->vertex_capacity < d.max_vertices ? mesh->vertex_capacity : d.max_vertices;
  if (g.vertex_limit > 65536) g.vertex_limit = 65536;  // 16-bit indices
  g.iso = FromRatio<R>(27, 64);                        // K(r) = (1 - 1/4)^3
  for (uint32_t b = 0; b < st.bricks; ++b) MarchBrick(g, b, mesh, &st);
  st.cells = st.bricks * kB * kB * kB;
  mesh->segments_drawn = st.balls;
  mesh->segments_dropped = st.balls_dropped + st.triangles_dropped;
  return st;
}

}  // namespace

const int8_t* Metaballs_TableRow(uint32_t cfg) {
  return kTable.row[cfg & 255u];
}

template <class R>
MetaballStats Metaballs_BuildMesh(const World<R>& w, const MetaballDesc& desc, void* scratch,
                                  size_t scratch_bytes, MeshBuffer* mesh) {
  auto balls = [&](auto&& f) { ForEachBall(w, desc.sources, f); };
  return Build<R>(balls, desc, scratch, scratch_bytes, mesh);
}

template <class R>
MetaballStats Metaballs_BuildMeshOf(const MetaballBall<R>* balls, uint32_t count,
                                    const MetaballDesc& desc, void* scratch, size_t scratch_bytes,
                                    MeshBuffer* mesh) {
  auto each = [&](auto&& f) {
    for (uint32_t i = 0; i < count; ++i) {
      if (balls[i].volume_ul > 0) f(balls[i].position, balls[i].volume_ul);
    }
  };
  return Build<R>(each, desc, scratch, scratch_bytes, mesh);
}

template <class R>
int64_t Metaballs_LiquidUl(const World<R>& w, uint8_t sources) {
  int64_t ul = 0;
  ForEachBall(w, sources, [&](Vec3<R>, int32_t v) { ul += v; });
  return ul;
}

#define SHIZUKU_X(R)                                                                              \
  template MetaballStats Metaballs_BuildMesh(const World<R>&, const MetaballDesc&, void*, size_t, \
                                             MeshBuffer*);                                        \
  template int64_t Metaballs_LiquidUl(const World<R>&, uint8_t);                                  \
  template MetaballStats Metaballs_BuildMeshOf(const MetaballBall<R>*, uint32_t,                  \
                                               const MetaballDesc&, void*, size_t, MeshBuffer*);
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

}  // namespace shizuku
