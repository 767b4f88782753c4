#include "render_gles/render_geometry.h"

#include <cmath>

namespace shizuku {
namespace {

constexpr float kPi = 3.14159265358979f;

float E6(Dec d) {
  return static_cast<float>(static_cast<double>(d.e6) / 1e6);
}

// Corner-radius factor that gives an A-gon the area of the circle of radius 1.
float AreaScale(int sectors) {
  const double a = 2.0 * 3.14159265358979323846 / sectors;
  return static_cast<float>(std::sqrt(a / std::sin(a)));
}

int ClampSectors(int sectors) {
  return sectors < 3 ? 3 : sectors > kRenderMaxSectors ? kRenderMaxSectors : sectors;
}

bool Room(GeomBuilder* b, uint32_t vertices, uint32_t indices) {
  if (b->overflow || b->vertex_count + vertices > b->vertex_capacity ||
      b->vertex_count + vertices > 65536 || b->index_count + indices > b->index_capacity) {
    b->overflow = true;
    return false;
  }
  return true;
}

uint32_t AddVertex(GeomBuilder* b, V3 p, V3 n) {
  MeshVertex& v = b->vertices[b->vertex_count];
  v.position[0] = p.x, v.position[1] = p.y, v.position[2] = p.z;
  v.normal[0] = n.x, v.normal[1] = n.y, v.normal[2] = n.z;
  return b->vertex_count++;
}

void AddTri(GeomBuilder* b, uint32_t i0, uint32_t i1, uint32_t i2) {
  b->indices[b->index_count++] = static_cast<uint16_t>(i0);
  b->indices[b->index_count++] = static_cast<uint16_t>(i1);
  b->indices[b->index_count++] = static_cast<uint16_t>(i2);
}

V3 Pos(const MeshVertex& v) {
  return {v.position[0], v.position[1], v.position[2]};
}

// A triangle wound so that its face normal points along `facing`.
void AddTriFacing(GeomBuilder* b, uint32_t i0, uint32_t i1, uint32_t i2, V3 facing) {
  const V3 p0 = Pos(b->vertices[i0]), p1 = Pos(b->vertices[i1]), p2 = Pos(b->vertices[i2]);
  if (V3_Dot(V3_Cross(p1 - p0, p2 - p0), facing) < 0) {
    AddTri(b, i0, i2, i1);
  } else {
    AddTri(b, i0, i1, i2);
  }
}

V3 Ring(float r, float y, int k, int sectors) {
  const float a = 2 * kPi * static_cast<float>(k) / static_cast<float>(sectors);
  return {r * std::cos(a), y, r * std::sin(a)};
}

// A band of a solid of revolution from (ya, ra) up to (yb, rb); `outward` false faces the
// axis (the glass's surface towards the liquid). Windings follow from the parametrisation
// (r cos a, y, r sin a): (A_k, B_k, A_k+1) faces away from the axis.
void Band(GeomBuilder* b, float ya, float ra, float yb, float rb, bool outward, int sectors) {
  const uint32_t n = static_cast<uint32_t>(sectors) + 1;
  if (!Room(b, 2 * n, 6 * static_cast<uint32_t>(sectors))) return;
  float nr = yb - ya, ny = -(rb - ra);
  const float len = std::sqrt(nr * nr + ny * ny);
  nr /= len, ny /= len;
  if (!outward) nr = -nr, ny = -ny;
  const uint32_t base = b->vertex_count;
  for (int k = 0; k <= sectors; ++k) {
    const V3 dir = Ring(1, 0, k, sectors);
    const V3 normal{dir.x * nr, ny, dir.z * nr};
    AddVertex(b, Ring(ra, ya, k, sectors), normal);
    AddVertex(b, Ring(rb, yb, k, sectors), normal);
  }
  for (uint32_t k = 0; k < static_cast<uint32_t>(sectors); ++k) {
    const uint32_t a0 = base + 2 * k, b0 = a0 + 1, a1 = a0 + 2, b1 = a0 + 3;
    if (outward) {
      AddTri(b, a0, b0, a1);
      AddTri(b, a1, b0, b1);
    } else {
      AddTri(b, a0, a1, b0);
      AddTri(b, a1, b1, b0);
    }
  }
}

// An annulus (r0 < r1; r0 = 0 gives a disc) in the plane y, facing +y (up) or -y.
void Annulus(GeomBuilder* b, float y, float r0, float r1, bool up, int sectors) {
  const uint32_t n = static_cast<uint32_t>(sectors) + 1;
  if (!Room(b, 2 * n, 6 * static_cast<uint32_t>(sectors))) return;
  const V3 normal{0, up ? 1.0f : -1.0f, 0};
  const uint32_t base = b->vertex_count;
  for (int k = 0; k <= sectors; ++k) {
    AddVertex(b, Ring(r0, y, k, sectors), normal);
    AddVertex(b, Ring(r1, y, k, sectors), normal);
  }
  for (uint32_t k = 0; k < static_cast<uint32_t>(sectors); ++k) {
    const uint32_t i0 = base + 2 * k, o0 = i0 + 1, i1 = i0 + 2, o1 = i0 + 3;
    // (o_k, o_k+1, i_k) seen from above turns clockwise: it faces -y.
    if (up) {
      AddTri(b, o0, i0, o1);
      AddTri(b, o1, i0, i1);
    } else {
      AddTri(b, o0, o1, i0);
      AddTri(b, o1, i1, i0);
    }
  }
}

// A planar quad p0 p1 p2 p3 (in order around it) facing `normal`.
void Quad(GeomBuilder* b, V3 p0, V3 p1, V3 p2, V3 p3, V3 normal) {
  if (!Room(b, 4, 6)) return;
  const uint32_t i0 = AddVertex(b, p0, normal), i1 = AddVertex(b, p1, normal);
  const uint32_t i2 = AddVertex(b, p2, normal), i3 = AddVertex(b, p3, normal);
  AddTriFacing(b, i0, i1, i2, normal);
  AddTriFacing(b, i0, i2, i3, normal);
}

// The six faces of an axis-aligned box from lo to hi; `inward` faces its inside. The top
// face is left out when `open_top`.
void BoxFaces(GeomBuilder* b, V3 lo, V3 hi, bool inward, bool open_top) {
  const float s = inward ? -1.0f : 1.0f;
  // -x, +x
  Quad(b, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z},
       {-s, 0, 0});
  Quad(b, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z},
       {s, 0, 0});
  // -z, +z
  Quad(b, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z},
       {0, 0, -s});
  Quad(b, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z},
       {0, 0, s});
  // bottom, top
  Quad(b, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z},
       {0, -s, 0});
  if (!open_top) {
    Quad(b, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z},
         {0, s, 0});
  }
}

}  // namespace

ContainerGeom ContainerGeom_FromDesc(const ContainerDesc& d) {
  ContainerGeom g{};
  g.shape = d.shape;
  g.wall = E6(d.wall);
  switch (d.shape) {
    case Shape::kCylinder:
      g.half_height = E6(d.height) * 0.5f;
      g.count = 2;
      g.y[0] = -g.half_height, g.r[0] = E6(d.radius);
      g.y[1] = g.half_height, g.r[1] = E6(d.radius);
      break;
    case Shape::kFrustum:
      g.half_height = E6(d.height) * 0.5f;
      g.count = 2;
      g.y[0] = -g.half_height, g.r[0] = E6(d.radius_bottom);
      g.y[1] = g.half_height, g.r[1] = E6(d.radius_top);
      break;
    case Shape::kProfile: {
      const int n = d.profile_count < kMaxProfilePoints ? d.profile_count : kMaxProfilePoints;
      const float height = n > 0 ? E6(d.profile_z[n - 1]) : 0.0f;
      g.half_height = height * 0.5f;
      g.count = n;
      for (int i = 0; i < n; ++i) {
        g.y[i] = E6(d.profile_z[i]) - g.half_height;
        g.r[i] = E6(d.profile_r[i]);
      }
      break;
    }
    case Shape::kBox:
      g.half = {E6(d.size.x) * 0.5f, E6(d.size.y) * 0.5f, E6(d.size.z) * 0.5f};
      g.half_height = g.half.y;
      g.count = 0;
      break;
  }
  return g;
}

float ContainerGeom_BoundingRadius(const ContainerGeom& g) {
  if (g.shape == Shape::kBox) {
    const V3 h{g.half.x + g.wall, g.half.y + g.wall, g.half.z + g.wall};
    return V3_Length(h);
  }
  float r = 0;
  for (int i = 0; i < g.count; ++i) {
    const float y = std::fabs(g.y[i]) + g.wall, rr = g.r[i] + g.wall;
    const float d = std::sqrt(y * y + rr * rr);
    if (d > r) r = d;
  }
  return r;
}

GlassRanges Geom_Glass(const ContainerGeom& g, int sectors, GeomBuilder* b) {
  sectors = ClampSectors(sectors);
  GlassRanges out{};
  out.outer_first = b->index_count;
  const float w = g.wall;
  if (g.shape == Shape::kBox) {
    const V3 h = g.half;
    BoxFaces(b, {-h.x - w, -h.y - w, -h.z - w}, {h.x + w, h.y, h.z + w}, false, true);
    out.outer_count = b->index_count - out.outer_first;
    out.inner_first = b->index_count;
    BoxFaces(b, {-h.x, -h.y, -h.z}, {h.x, h.y, h.z}, true, true);
    out.inner_count = b->index_count - out.inner_first;
    out.rim_first = b->index_count;
    const V3 up{0, 1, 0};
    const float y = h.y, ox = h.x + w, oz = h.z + w;
    Quad(b, {-ox, y, -oz}, {-ox, y, oz}, {-h.x, y, oz}, {-h.x, y, -oz}, up);
    Quad(b, {h.x, y, -oz}, {h.x, y, oz}, {ox, y, oz}, {ox, y, -oz}, up);
    Quad(b, {-h.x, y, -oz}, {-h.x, y, -h.z}, {h.x, y, -h.z}, {h.x, y, -oz}, up);
    Quad(b, {-h.x, y, h.z}, {-h.x, y, oz}, {h.x, y, oz}, {h.x, y, h.z}, up);
    out.rim_count = b->index_count - out.rim_first;
    return out;
  }
  const float k = AreaScale(sectors);
  const int n = g.count;
  // Outer surface: the bottom's edge (wall thick), then the sides.
  Band(b, g.y[0] - w, (g.r[0] + w) * k, g.y[0], (g.r[0] + w) * k, true, sectors);
  for (int i = 0; i + 1 < n; ++i) {
    Band(b, g.y[i], (g.r[i] + w) * k, g.y[i + 1], (g.r[i + 1] + w) * k, true, sectors);
  }
  Annulus(b, g.y[0] - w, 0, (g.r[0] + w) * k, false, sectors);
  out.outer_count = b->index_count - out.outer_first;
  out.inner_first = b->index_count;
  // Inner surface (facing the liquid) and the inner bottom.
  for (int i = 0; i + 1 < n; ++i) {
    Band(b, g.y[i], g.r[i] * k, g.y[i + 1], g.r[i + 1] * k, false, sectors);
  }
  Annulus(b, g.y[0], 0, g.r[0] * k, true, sectors);
  out.inner_count = b->index_count - out.inner_first;
  out.rim_first = b->index_count;
  Annulus(b, g.y[n - 1], g.r[n - 1] * k, (g.r[n - 1] + w) * k, true, sectors);
  out.rim_count = b->index_count - out.rim_first;
  return out;
}

void Geom_Cylinder(V3 a, V3 b, float r, int sectors, GeomBuilder* out) {
  sectors = ClampSectors(sectors);
  const V3 axis = V3_Normalize(b - a);
  const V3 e = std::fabs(axis.x) < 0.5f ? V3{1, 0, 0} : V3{0, 0, 1};
  const V3 s = V3_Normalize(V3_Cross(axis, e));
  const V3 t = V3_Cross(axis, s);
  const uint32_t n = static_cast<uint32_t>(sectors) + 1;
  if (!Room(out, 4 * n + 2, 12 * static_cast<uint32_t>(sectors))) return;
  const uint32_t side = out->vertex_count;
  for (int k = 0; k <= sectors; ++k) {
    const float ang = 2 * kPi * static_cast<float>(k) / static_cast<float>(sectors);
    const V3 d = s * std::cos(ang) + t * std::sin(ang);
    AddVertex(out, a + d * r, d);
    AddVertex(out, b + d * r, d);
  }
  for (uint32_t k = 0; k < static_cast<uint32_t>(sectors); ++k) {
    const uint32_t a0 = side + 2 * k, b0 = a0 + 1, a1 = a0 + 2, b1 = a0 + 3;
    const V3 d = Pos(out->vertices[a0]) - a;
    AddTriFacing(out, a0, b0, a1, d);
    AddTriFacing(out, a1, b0, b1, d);
  }
  for (int end = 0; end < 2; ++end) {
    const V3 c = end == 0 ? a : b;
    const V3 normal = end == 0 ? axis * -1.0f : axis;
    const uint32_t centre = AddVertex(out, c, normal);
    const uint32_t ring = out->vertex_count;
    for (int k = 0; k <= sectors; ++k) {
      const float ang = 2 * kPi * static_cast<float>(k) / static_cast<float>(sectors);
      AddVertex(out, c + (s * std::cos(ang) + t * std::sin(ang)) * r, normal);
    }
    for (uint32_t k = 0; k < static_cast<uint32_t>(sectors); ++k) {
      AddTriFacing(out, centre, ring + k, ring + k + 1, normal);
    }
  }
}

void Geom_UnitDisc(int sectors, GeomBuilder* b) {
  sectors = ClampSectors(sectors);
  if (!Room(b, static_cast<uint32_t>(sectors) + 2, 3 * static_cast<uint32_t>(sectors))) return;
  const V3 up{0, 1, 0};
  const uint32_t centre = AddVertex(b, {0, 0, 0}, up);
  for (int k = 0; k <= sectors; ++k) AddVertex(b, Ring(1, 0, k, sectors), up);
  for (uint32_t k = 0; k < static_cast<uint32_t>(sectors); ++k) {
    AddTriFacing(b, centre, centre + 1 + k, centre + 2 + k, up);
  }
}

void Geom_Rect(float x0, float z0, float x1, float z1, float h, GeomBuilder* b) {
  Quad(b, {x0, h, z0}, {x1, h, z0}, {x1, h, z1}, {x0, h, z1}, {0, 1, 0});
}

namespace {

void SolidTri(LiquidSolid* s, int a, int b, int c, V3 na, V3 nb, V3 nc) {
  const int t = s->triangle_count++;
  s->tri[t][0] = static_cast<uint16_t>(a);
  s->tri[t][1] = static_cast<uint16_t>(b);
  s->tri[t][2] = static_cast<uint16_t>(c);
  s->normal[t][0] = na, s->normal[t][1] = nb, s->normal[t][2] = nc;
}

// A box's inner space with its walls in columns: the rectangle's outline from the +x side
// round towards +z (the angle's sense of Ring), at the bottom and at the top, the walls
// between them (wound like a solid of revolution's bands), the bottom and top fanned.
void BoxColumns(V3 h, float column, LiquidSolid* s) {
  constexpr int kMaxOutline = 512;  // within LiquidSolid's positions and triangles
  const float side_len[4] = {2 * h.z, 2 * h.x, 2 * h.z, 2 * h.x};
  int cols[4], outline = 0;
  for (int k = 0; k < 4; ++k) {
    cols[k] = static_cast<int>(std::ceil(side_len[k] / column));
    cols[k] = cols[k] < 1 ? 1 : cols[k] > kMaxOutline / 4 ? kMaxOutline / 4 : cols[k];
    outline += cols[k];
  }
  // Corners in order and each side's outward normal (x, z).
  const float cx[4] = {h.x, h.x, -h.x, -h.x}, cz[4] = {-h.z, h.z, h.z, -h.z};
  const V3 normals[4] = {{1, 0, 0}, {0, 0, 1}, {-1, 0, 0}, {0, 0, -1}};
  V3 side_normal[kMaxOutline];
  int at = 0;
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    for (int i = 0; i < cols[k]; ++i, ++at) {
      const float f = static_cast<float>(i) / static_cast<float>(cols[k]);
      const float x = cx[k] + (cx[k1] - cx[k]) * f, z = cz[k] + (cz[k1] - cz[k]) * f;
      s->positions[at] = {x, -h.y, z};
      s->positions[outline + at] = {x, h.y, z};
      side_normal[at] = normals[k];
    }
  }
  const int bottom = 2 * outline, top = bottom + 1;
  s->positions[bottom] = {0, -h.y, 0};
  s->positions[top] = {0, h.y, 0};
  s->position_count = 2 * outline + 2;
  const V3 down{0, -1, 0}, up{0, 1, 0};
  for (int j = 0; j < outline; ++j) {
    const int j1 = (j + 1) % outline;
    const V3 n = side_normal[j];
    SolidTri(s, j, outline + j, j1, n, n, n);
    SolidTri(s, j1, outline + j, outline + j1, n, n, n);
    SolidTri(s, bottom, j, j1, down, down, down);
    SolidTri(s, top, outline + j1, outline + j, up, up, up);
  }
}

}  // namespace

void LiquidSolid_Build(const ContainerGeom& g, int sectors, LiquidSolid* s, float box_column) {
  sectors = ClampSectors(sectors);
  s->position_count = 0;
  s->triangle_count = 0;
  auto tri = [s](int a, int b, int c, V3 na, V3 nb, V3 nc) { SolidTri(s, a, b, c, na, nb, nc); };
  if (g.shape == Shape::kBox && box_column > 0) {
    BoxColumns(g.half, box_column, s);
    return;
  }
  if (g.shape == Shape::kBox) {
    const V3 h = g.half;
    for (int i = 0; i < 8; ++i) {
      s->positions[i] = {(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z};
    }
    s->position_count = 8;
    // Each face: four corners in order around it, and its outward normal.
    const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 2, 3, 1},
                             {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}};
    const V3 normals[6] = {{-1, 0, 0}, {1, 0, 0}, {0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}};
    for (int f = 0; f < 6; ++f) {
      const int* q = faces[f];
      const V3 n = normals[f];
      const V3 p0 = s->positions[q[0]], p1 = s->positions[q[1]], p2 = s->positions[q[2]];
      if (V3_Dot(V3_Cross(p1 - p0, p2 - p0), n) >= 0) {
        tri(q[0], q[1], q[2], n, n, n);
        tri(q[0], q[2], q[3], n, n, n);
      } else {
        tri(q[0], q[2], q[1], n, n, n);
        tri(q[0], q[3], q[2], n, n, n);
      }
    }
    return;
  }
  const float k = AreaScale(sectors);
  const int n = g.count;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < sectors; ++j)
      s->positions[i * sectors + j] = Ring(g.r[i] * k, g.y[i], j, sectors);
  }
  const int bottom = n * sectors, top = bottom + 1;
  s->positions[bottom] = {0, g.y[0], 0};
  s->positions[top] = {0, g.y[n - 1], 0};
  s->position_count = n * sectors + 2;
  for (int i = 0; i + 1 < n; ++i) {
    float nr = g.y[i + 1] - g.y[i], ny = -(g.r[i + 1] - g.r[i]);
    const float len = std::sqrt(nr * nr + ny * ny);
    nr /= len, ny /= len;
    for (int j = 0; j < sectors; ++j) {
      const int j1 = (j + 1) % sectors;
      const int a0 = i * sectors + j, a1 = i * sectors + j1;
      const int b0 = a0 + sectors, b1 = a1 + sectors;
      const V3 d0 = Ring(1, 0, j, sectors), d1 = Ring(1, 0, j + 1, sectors);
      const V3 n0{d0.x * nr, ny, d0.z * nr}, n1{d1.x * nr, ny, d1.z * nr};
      tri(a0, b0, a1, n0, n0, n1);
      tri(a1, b0, b1, n1, n0, n1);
    }
  }
  const V3 down{0, -1, 0}, up{0, 1, 0};
  const int last = (n - 1) * sectors;
  for (int j = 0; j < sectors; ++j) {
    const int j1 = (j + 1) % sectors;
    tri(bottom, j, j1, down, down, down);       // faces -y (see Annulus)
    tri(top, last + j1, last + j, up, up, up);  // faces +y
  }
}

double Mesh_SoupVolume(const MeshVertex* v, uint32_t count) {
  double six = 0;
  for (uint32_t i = 0; i + 2 < count; i += 3) {
    const float* a = v[i].position;
    const float* b = v[i + 1].position;
    const float* c = v[i + 2].position;
    six += static_cast<double>(a[0]) *
               (static_cast<double>(b[1]) * c[2] - static_cast<double>(b[2]) * c[1]) +
           static_cast<double>(a[1]) *
               (static_cast<double>(b[2]) * c[0] - static_cast<double>(b[0]) * c[2]) +
           static_cast<double>(a[2]) *
               (static_cast<double>(b[0]) * c[1] - static_cast<double>(b[1]) * c[0]);
  }
  return six / 6.0;
}

double Mesh_IndexedVolume(const MeshVertex* v, const uint16_t* idx, uint32_t first,
                          uint32_t count) {
  double six = 0;
  for (uint32_t i = first; i + 2 < first + count; i += 3) {
    const float* a = v[idx[i]].position;
    const float* b = v[idx[i + 1]].position;
    const float* c = v[idx[i + 2]].position;
    six += static_cast<double>(a[0]) *
               (static_cast<double>(b[1]) * c[2] - static_cast<double>(b[2]) * c[1]) +
           static_cast<double>(a[1]) *
               (static_cast<double>(b[2]) * c[0] - static_cast<double>(b[0]) * c[2]) +
           static_cast<double>(a[2]) *
               (static_cast<double>(b[0]) * c[1] - static_cast<double>(b[1]) * c[0]);
  }
  return six / 6.0;
}

}  // namespace shizuku
