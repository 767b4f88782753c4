// The liquid body inside a container (render_geometry.h, render_surface.h): the inner solid
// clipped below the liquid's top, flat (Liquid_Clip) or displaced by the core's height field
// (Liquid_ClipSurface), and closed by that top.
#include <cmath>

#include "render_gles/render_geometry.h"
#include "render_gles/render_surface.h"

namespace shizuku {
namespace {

// The displaced surface as the clip sees it: heights of the (scaled) field at local points.
struct Surface {
  const SurfaceParams* p;
  V3 up;        // world up, local frame (unit)
  float level;  // cm, the resting plane: dot(p, up) = level

  float AtWorld(float x, float z) const {
    return p->display_scale * p->field.height_at(p->field.field, x, z);
  }
  float WorldX(V3 l) const {
    return p->position.x + p->axis_x.x * l.x + p->axis_y.x * l.y + p->axis_z.x * l.z;
  }
  float WorldZ(V3 l) const {
    return p->position.z + p->axis_x.z * l.x + p->axis_y.z * l.y + p->axis_z.z * l.z;
  }
  // Height of local point l above the surface (along world up), cm.
  float Above(V3 l) const { return V3_Dot(l, up) - level - AtWorld(WorldX(l), WorldZ(l)); }
  // l moved along world up onto the surface (its world x and z stay).
  V3 OnSurface(V3 l) const { return l - up * Above(l); }
};

// Distance along each solid position above the top (flat plane or surface), nudged off 0.
void SignedDistances(const LiquidSolid& s, V3 u, float level, const Surface* surface, float* d,
                     bool* any_below) {
  *any_below = false;
  for (int i = 0; i < s.position_count; ++i) {
    float v =
        surface != nullptr ? surface->Above(s.positions[i]) : V3_Dot(s.positions[i], u) - level;
    // No point exactly on the plane: such a point counts as above, so every crossing is a
    // proper edge crossing and the flat top's boundary closes.
    if (std::fabs(v) < 1e-5f) v = 1e-5f;
    d[i] = v;
    *any_below = *any_below || v < 0;
  }
}

// Where on the segment a + (b - a) t the surface is crossed: regula falsi from the linear
// guess (the field is smooth over an edge; four steps bring it within a micrometre).
V3 RefineCut(const Surface& surface, V3 a, V3 b, float da, float db) {
  float t0 = 0, g0 = da, t1 = 1, g1 = db;
  float t = g0 / (g0 - g1);
  V3 p = a + (b - a) * t;
  for (int it = 0; it < 4; ++it) {
    const float g = surface.Above(p);
    if (std::fabs(g) < 1e-4f) break;
    if ((g < 0) == (g0 < 0)) {
      t0 = t, g0 = g;
    } else {
      t1 = t, g1 = g;
    }
    t = t0 + (t1 - t0) * g0 / (g0 - g1);
    p = a + (b - a) * t;
  }
  return p;
}

// The index of the point where edge (a, b) crosses the top, made once per edge so that
// both triangles that share the edge use the very same point.
int CutPoint(LiquidClipScratch* sc, int* cut_count, const LiquidSolid& s, const float* d, int a,
             int b, const Surface* surface) {
  const int lo = a < b ? a : b, hi = a < b ? b : a;
  const uint32_t key = (static_cast<uint32_t>(lo) << 16 | static_cast<uint32_t>(hi)) + 1;
  uint32_t h = (key * 2654435761u) & (LiquidClipScratch::kHashSize - 1);
  while (sc->hash_key[h] != 0) {
    if (sc->hash_key[h] == key) return sc->hash_value[h];
    h = (h + 1) & (LiquidClipScratch::kHashSize - 1);
  }
  if (*cut_count >= LiquidClipScratch::kMaxCuts) return -1;
  const int id = (*cut_count)++;
  sc->hash_key[h] = key;
  sc->hash_value[h] = static_cast<uint16_t>(id);
  if (surface != nullptr) {
    sc->cut_position[id] = RefineCut(*surface, s.positions[lo], s.positions[hi], d[lo], d[hi]);
  } else {
    const float t = d[lo] / (d[lo] - d[hi]);
    sc->cut_position[id] = s.positions[lo] + (s.positions[hi] - s.positions[lo]) * t;
  }
  sc->next[id] = -1;
  sc->visited[id] = false;
  return id;
}

struct ClipVertex {
  V3 p, n;
};

// Triangles into the caller's list; out of room: `overflow`, nothing more is written.
struct Emitter {
  MeshVertex* out;
  uint32_t capacity;
  LiquidClipInfo* info;
  void operator()(V3 p, V3 n) {
    if (info->vertices >= capacity) {
      info->overflow = true;
      return;
    }
    MeshVertex& m = out[info->vertices++];
    m.position[0] = p.x, m.position[1] = p.y, m.position[2] = p.z;
    m.normal[0] = n.x, m.normal[1] = n.y, m.normal[2] = n.z;
  }
};

// The largest power of two s such that a ring of the loop's `points` every s-th point has at
// least about `wanted` points.
int Stride(int points, float wanted) {
  int s = 1;
  while (s * 2 < points && static_cast<float>((points + s * 2 - 1) / (s * 2)) >= 0.7f * wanted) {
    s *= 2;
  }
  return s;
}

void AddTriangle(SurfaceScratch* ss, int* count, int a, int b, int c) {
  ss->tri[*count][0] = static_cast<uint16_t>(a);
  ss->tri[*count][1] = static_cast<uint16_t>(b);
  ss->tri[*count][2] = static_cast<uint16_t>(c);
  ++*count;
}

// Triangles between ring A (inner: points [a0, a0 + m)) and ring B (outer: [b0, b0 + n)),
// both starting at spoke 0 and ascending by spoke, by merging them in spoke order; a ring
// of one point (the centroid) makes a fan. (c, B_k, B_k+1) faces up, so do these.
void Zip(SurfaceScratch* ss, int* count, int a0, int m, int b0, int n, int spokes) {
  if (m == 1) {
    for (int b = 0; b < n; ++b) AddTriangle(ss, count, a0, b0 + b, b0 + (b + 1) % n);
    return;
  }
  int a = 0, b = 0;
  while (a < m || b < n) {
    const int na = a + 1 < m ? ss->spoke[a0 + a + 1] : spokes;
    const int nb = b + 1 < n ? ss->spoke[b0 + b + 1] : spokes;
    if (b < n && (a >= m || nb <= na)) {
      AddTriangle(ss, count, a0 + a % m, b0 + b, b0 + (b + 1) % n);
      ++b;
    } else {
      AddTriangle(ss, count, a0 + a, b0 + b % n, a0 + (a + 1) % m);
      ++a;
    }
  }
}

// The vertex normal of the drawn surface at each point: the area-weighted mean of its
// triangles' normals (each the plane through three sampled heights: finite differences),
// with small slopes steepened by the ripple gain.
void Normals(const Surface& surface, SurfaceScratch* ss, int points, int triangles) {
  for (int k = 0; k < points; ++k) ss->normal[k] = {0, 0, 0};
  for (int t = 0; t < triangles; ++t) {
    const uint16_t* q = ss->tri[t];
    const V3 a = ss->position[q[0]], b = ss->position[q[1]], c = ss->position[q[2]];
    const V3 n = V3_Cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) ss->normal[q[k]] = ss->normal[q[k]] + n;
  }
  const SurfaceParams& p = *surface.p;
  for (int k = 0; k < points; ++k) {
    const V3 l = ss->normal[k];
    const V3 w = p.axis_x * l.x + p.axis_y * l.y + p.axis_z * l.z;  // to the world
    if (!(w.y > 1e-12f)) {
      ss->normal[k] = surface.up;
      continue;
    }
    float gx = -w.x / w.y, gz = -w.z / w.y;
    const float g = std::sqrt(gx * gx + gz * gz);
    const float gain = 1 + (p.ripple_gain - 1) / (1 + g / kSurfaceRippleSlope);
    gx *= gain, gz *= gain;
    const V3 n = V3_Normalize({-gx, 1, -gz});
    ss->normal[k] = {V3_Dot(n, p.axis_x), V3_Dot(n, p.axis_y), V3_Dot(n, p.axis_z)};
  }
}

// The displaced top over one closed loop of `n` cut points (ss->loop order; (c, B_k, B_k+1)
// faces up): rings at t = j / M of the way from the centroid to the loop, the outermost the
// loop itself; ring j takes every s_j-th of the loop's spokes, s_j a power of two, so that
// its points stay about `spacing` apart; consecutive rings are zipped by spoke. Each point
// is sampled once (the loop's points already lie on the surface).
void SurfaceCap(const Surface& surface, const LiquidClipScratch& sc, SurfaceScratch* ss, int n,
                V3 centroid, Emitter* emit) {
  float perimeter = 0, reach = 0;
  for (int k = 0; k < n; ++k) {
    const V3 b = sc.cut_position[ss->loop[k]];
    perimeter += V3_Length(sc.cut_position[ss->loop[(k + 1) % n]] - b);
    reach = std::fmax(reach, V3_Length(b - centroid));
  }
  const float spacing = surface.p->spacing > 0.01f ? surface.p->spacing : 0.01f;
  int rings = static_cast<int>(std::ceil(reach / spacing));
  const int most = SurfaceScratch::kMaxPoints / n - 1;  // every ring could hold all n points
  rings = rings > kSurfaceMaxRings ? kSurfaceMaxRings : rings > most ? most : rings;
  rings = rings < 1 ? 1 : rings;
  int points = 0, triangles = 0;
  ss->position[0] = surface.OnSurface(centroid);
  ss->spoke[0] = 0;
  points = 1;
  int prev = 0, prev_count = 1;
  for (int j = 1; j <= rings; ++j) {
    const float t = static_cast<float>(j) / static_cast<float>(rings);
    const int stride = j == rings ? 1 : Stride(n, std::fmax(6.0f, t * perimeter / spacing));
    const int first = points;
    for (int k = 0; k < n; k += stride) {
      const V3 b = sc.cut_position[ss->loop[k]];
      // The outermost ring is the loop itself: the body's walls end there.
      ss->position[points] = j == rings ? b : surface.OnSurface(centroid + (b - centroid) * t);
      ss->spoke[points] = k;
      ++points;
    }
    Zip(ss, &triangles, prev, prev_count, first, points - first, n);
    prev = first, prev_count = points - first;
  }
  Normals(surface, ss, points, triangles);
  for (int t = 0; t < triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int q = ss->tri[t][k];
      (*emit)(ss->position[q], ss->normal[q]);
    }
  }
}

LiquidClipInfo Clip(const LiquidSolid& s, V3 up, float level, const SurfaceParams* params,
                    LiquidClipScratch* sc, SurfaceScratch* ss, MeshVertex* out, uint32_t capacity) {
  LiquidClipInfo info{};
  const V3 u = V3_Normalize(up);
  const Surface surface_value{params, u, level};
  const bool displaced = params != nullptr && params->field.field != nullptr &&
                         params->field.height_at != nullptr && ss != nullptr;
  const Surface* surface = displaced ? &surface_value : nullptr;
  float d[LiquidSolid::kMaxPositions];
  bool any_below = false;
  SignedDistances(s, u, level, surface, d, &any_below);
  if (!any_below) return info;
  for (uint32_t i = 0; i < LiquidClipScratch::kHashSize; ++i) sc->hash_key[i] = 0;
  int cut_count = 0;
  Emitter emit_to{out, capacity, &info};
  auto emit = [&](const ClipVertex& v) { emit_to(v.p, v.n); };
  for (int t = 0; t < s.triangle_count; ++t) {
    const uint16_t* tri = s.tri[t];
    const bool in0 = d[tri[0]] < 0, in1 = d[tri[1]] < 0, in2 = d[tri[2]] < 0;
    if (!in0 && !in1 && !in2) continue;
    if (in0 && in1 && in2) {
      for (int k = 0; k < 3; ++k) emit({s.positions[tri[k]], s.normal[t][k]});
      continue;
    }
    // Sutherland-Hodgman against the top: at most 4 corners remain.
    ClipVertex poly[4];
    int count = 0, entry = -1, exit = -1;
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      const bool ina = d[a] < 0, inb = d[b] < 0;
      if (ina) poly[count++] = {s.positions[a], s.normal[t][k]};
      if (ina != inb) {
        const int id = CutPoint(sc, &cut_count, s, d, a, b, surface);
        if (id < 0) {
          info.overflow = true;
          return info;
        }
        const float f = d[a] / (d[a] - d[b]);
        const V3 n = V3_Normalize(s.normal[t][k] + (s.normal[t][(k + 1) % 3] - s.normal[t][k]) * f);
        poly[count++] = {sc->cut_position[id], n};
        if (ina) {
          exit = id;
        } else {
          entry = id;
        }
      }
    }
    for (int k = 1; k + 1 < count; ++k) {
      emit(poly[0]);
      emit(poly[k]);
      emit(poly[k + 1]);
    }
    // The kept part runs along the top from `exit` to `entry`; the top, which closes the
    // solid, runs the other way.
    if (entry >= 0 && exit >= 0) sc->next[entry] = exit;
  }
  info.cap_first = info.vertices;
  // The top: follow each closed loop of cut points; flat, fan it about its centroid.
  for (int start = 0; start < cut_count; ++start) {
    if (sc->visited[start] || sc->next[start] < 0) continue;
    V3 centroid{0, 0, 0};
    int n = 0;
    bool closed = false;
    for (int id = start; id >= 0 && !sc->visited[id]; id = sc->next[id]) {
      sc->visited[id] = true;
      centroid = centroid + sc->cut_position[id];
      if (surface != nullptr) ss->loop[n] = id;
      ++n;
      if (sc->next[id] == start) closed = true;
    }
    if (!closed || n < 3) continue;
    centroid = centroid * (1.0f / static_cast<float>(n));
    ++info.cap_loops;
    if (surface != nullptr) {
      SurfaceCap(*surface, *sc, ss, n, centroid, &emit_to);
      continue;
    }
    int id = start;
    do {
      const int nx = sc->next[id];
      emit({centroid, u});
      emit({sc->cut_position[id], u});
      emit({sc->cut_position[nx], u});
      id = nx;
    } while (id != start);
  }
  return info;
}

}  // namespace

LiquidClipInfo Liquid_Clip(const LiquidSolid& s, V3 up, float level, LiquidClipScratch* sc,
                           MeshVertex* out, uint32_t capacity) {
  return Clip(s, up, level, nullptr, sc, nullptr, out, capacity);
}

LiquidClipInfo Liquid_ClipSurface(const LiquidSolid& s, V3 up, float level, const SurfaceParams& p,
                                  LiquidClipScratch* scratch, SurfaceScratch* surface,
                                  MeshVertex* out, uint32_t capacity) {
  return Clip(s, up, level, &p, scratch, surface, out, capacity);
}

SurfaceParams SurfaceParams_For(const SurfaceField& field, V3 position, V3 axis_x, V3 axis_y,
                                V3 axis_z) {
  SurfaceParams p{};
  p.field = field;
  p.position = position;
  p.axis_x = axis_x, p.axis_y = axis_y, p.axis_z = axis_z;
  p.ripple_gain = kSurfaceRippleGain;
  p.display_scale = kSurfaceDisplayScale;
  const float cell = field.cell > 0.05f ? field.cell : 0.5f;
  p.spacing = std::fmin(std::fmax(cell, 0.15f), 4.0f);
  return p;
}

}  // namespace shizuku
