// The envelope mesh (MODEL.md §7): rings from Envelope_ForEachRing joined into closed tubes.
#include "shizuku/envelope.h"

#include <cstddef>  // offsetof (freestanding)

namespace shizuku {
namespace {

template <class R>
void Put(MeshVertex* v, Vec3<R> p, Vec3<R> n) {
  v->position[0] = ToFloat(p.x);
  v->position[1] = ToFloat(p.y);
  v->position[2] = ToFloat(p.z);
  v->normal[0] = ToFloat(n.x);
  v->normal[1] = ToFloat(n.y);
  v->normal[2] = ToFloat(n.z);
}

template <class R>
Vec3<float> ToFloat3(Vec3<R> p) {
  return Vec3<float>{ToFloat(p.x), ToFloat(p.y), ToFloat(p.z)};
}

// A ring's `a` vertices about `at`, radius r: normal dir = ref cos_k + side sin_k, position
// at + dir r. The same float operations, component by component, as Vec3<float>'s (the same
// bits), four lanes at a time (GCC's and Clang's vector extension: SSE, NEON or WebAssembly
// SIMD where the target has it, else lowered to scalars). cos4 and sin4 hold each corner's
// cosine and sine in every lane.
typedef float Lanes __attribute__((vector_size(16)));
// Each vertex is written as two 16-byte stores: the position's fourth lane (0) lands on the
// normal's x, written next, and the normal's (0) on the next vertex's position x. After the
// ring's last vertex that is the first vertex after the ring, which the caller always
// writes afterwards (a tip, or the next ring) and which is inside the buffer (the caller
// has checked room for the whole segment or droplet, tips included).
void PutRing(MeshVertex* v, uint32_t a, Vec3<float> at, Vec3<float> ref, Vec3<float> side, float r,
             const Lanes* cos4, const Lanes* sin4) {
  const Lanes at4 = {at.x, at.y, at.z, 0.0f}, ref4 = {ref.x, ref.y, ref.z, 0.0f};
  const Lanes side4 = {side.x, side.y, side.z, 0.0f};
  static_assert(sizeof(MeshVertex) == 24, "a vertex: position then normal, 3 floats each");
  unsigned char* out = reinterpret_cast<unsigned char*>(v);  // the buffer's bytes
  for (uint32_t k = 0; k < a; ++k, out += sizeof(MeshVertex)) {
    const Lanes dir = ref4 * cos4[k] + side4 * sin4[k];
    const Lanes pos = at4 + dir * r;
    __builtin_memcpy(out + offsetof(MeshVertex, position), &pos, sizeof pos);
    __builtin_memcpy(out + offsetof(MeshVertex, normal), &dir, sizeof dir);
  }
}

}  // namespace

template <class R>
void Envelope_BuildMesh(const World<R>& w, MeshBuffer* mesh, bool hold_fronts,
                        MeshSources* sources) {
  mesh->vertex_count = 0;
  mesh->index_count = 0;
  mesh->segments_drawn = 0;
  mesh->segments_dropped = 0;
  mesh->droplets_drawn = 0;
  uint16_t* const slot_of = sources != nullptr ? sources->slot : nullptr;
  const uint32_t a = static_cast<uint32_t>(w.params().corners);
  const Pool<Segment<R>>& segments = w.segments();
  const Pool<KeyParticle<R>>& particles = w.particles();
  Lanes cos4[kMaxRingCorners] = {}, sin4[kMaxRingCorners] = {};
  for (uint32_t k = 0; k < a && k < kMaxRingCorners; ++k) {
    const float c = ToFloat(w.ring_cos(static_cast<int>(k)));
    const float sn = ToFloat(w.ring_sin(static_cast<int>(k)));
    cos4[k] = Lanes{c, c, c, c}, sin4[k] = Lanes{sn, sn, sn, sn};
  }
  for (uint16_t ss = 1; ss <= segments.last(); ++ss) {
    if (!segments.AliveAt(ss)) continue;
    const Segment<R>& s = segments.At(ss);
    const uint32_t nv = Envelope_SegmentVertices(s.count, a);
    const uint32_t ni = Envelope_SegmentIndices(s.count, a);
    const uint32_t base = mesh->vertex_count;
    if (s.count == 0 || base + nv > mesh->vertex_capacity || base + nv > 65536 ||
        mesh->index_count + ni > mesh->index_capacity) {
      ++mesh->segments_dropped;
      continue;
    }
    const EnvelopeEnds<R> ends = Envelope_Ends(w, s, hold_fronts);
    MeshVertex* v = mesh->vertices + base;
    uint16_t* idx = mesh->indices + mesh->index_count;
    uint32_t ring = 0;
    // Envelope_ForEachRing's rings, their frames in float: the mesh's own numbers, which
    // nothing else reads (in Q16.16 each ring's two normalisations cost more than its eight
    // corners); the radii are the core's (Envelope_Ends hands the ends' to their rings).
    Vec3<float> first_normal{}, last_normal{}, ref{}, normal{0.0f, -1.0f, 0.0f};
    Vec3<float> last = ToFloat3(ends.front_free);
    for (uint16_t slot = s.front; slot != kNoSlot; slot = particles.At(slot).newer) {
      const KeyParticle<R>& p = particles.At(slot);
      const Vec3<float> at = ToFloat3(p.position);
      const Vec3<float> n = Normalize(at - last);
      if (n != Vec3_Zero<float>()) normal = n;
      if (ring == 0) {
        ref = Envelope_Perpendicular(normal);
        first_normal = normal;
      } else {
        // Rotation-minimising frame by projection, as Envelope_ForEachRing.
        const Vec3<float> r = Normalize(ref - normal * Dot(ref, normal));
        ref = r != Vec3_Zero<float>() ? r : Envelope_Perpendicular(normal);
      }
      last_normal = normal;
      const Vec3<float> side = Cross(normal, ref);
      const R tube = slot == s.front                            ? ends.front_radius
                     : slot == s.rear && ends.rear_radius > R() ? ends.rear_radius
                                                                : w.TubeRadius(slot);
      const float radius = ToFloat(tube * w.ring_scale());
      PutRing(v + ring * a, a, at, ref, side, radius, cos4, sin4);
      if (slot_of != nullptr) {
        for (uint32_t k = 0; k < a; ++k) slot_of[base + ring * a + k] = slot;
      }
      last = at;
      ++ring;
    }
    const uint32_t tip_front = base + s.count * a, tip_rear = tip_front + 1;
    Put(v + s.count * a, ToFloat3(ends.front), -first_normal);
    Put(v + s.count * a + 1, ToFloat3(ends.rear), last_normal);
    if (slot_of != nullptr) {
      slot_of[tip_front] = s.front;
      slot_of[tip_rear] = s.rear;
    }
    auto vi = [base, a](uint32_t ring_index, uint32_t k) {
      return static_cast<uint16_t>(base + ring_index * a + (k % a));
    };
    for (uint32_t k = 0; k < a; ++k) {  // front cap: (m_f, b, a)
      *idx++ = static_cast<uint16_t>(tip_front);
      *idx++ = vi(0, k + 1);
      *idx++ = vi(0, k);
    }
    for (uint32_t j = 0; j + 1 < s.count; ++j) {  // sides: (a, b, c), (a, c, d)
      for (uint32_t k = 0; k < a; ++k) {
        *idx++ = vi(j, k);
        *idx++ = vi(j, k + 1);
        *idx++ = vi(j + 1, k + 1);
        *idx++ = vi(j, k);
        *idx++ = vi(j + 1, k + 1);
        *idx++ = vi(j + 1, k);
      }
    }
    for (uint32_t k = 0; k < a; ++k) {  // rear cap: (m_r, a, b)
      *idx++ = static_cast<uint16_t>(tip_rear);
      *idx++ = vi(s.count - 1, k);
      *idx++ = vi(s.count - 1, k + 1);
    }
    mesh->vertex_count = base + nv;
    mesh->index_count += ni;
    ++mesh->segments_drawn;
  }
  // Droplets: one ring each, closed by two cones of height r (a segment of one particle).
  if (sources != nullptr) sources->droplet_first = mesh->vertex_count;
  const Pool<KeyParticle<R>>& droplets = w.droplets();
  const float ring_scale = ToFloat(w.ring_scale());
  // A droplet's triangles, its first vertex's index added: the cone to the rear tip (m_f,
  // b, a), then to the front tip (m_r, a, b), as a segment's caps.
  uint16_t pattern[Envelope_SegmentIndices(1, kMaxRingCorners)] = {};
  for (uint32_t k = 0; k < a && k < kMaxRingCorners; ++k) {
    const uint16_t next = static_cast<uint16_t>(k + 1 < a ? k + 1 : 0);
    uint16_t* t = pattern + 3 * k;
    t[0] = static_cast<uint16_t>(a), t[1] = next, t[2] = static_cast<uint16_t>(k);
    t += 3 * a;
    t[0] = static_cast<uint16_t>(a + 1), t[1] = static_cast<uint16_t>(k), t[2] = next;
  }
  for (uint16_t ds = 1; ds <= droplets.last(); ++ds) {
    if (!droplets.AliveAt(ds)) continue;
    const KeyParticle<R>& p = droplets.At(ds);
    if ((p.flags & kParticleGroup) != 0 && Envelope_AddSplashGroup(w, ds, mesh, sources)) continue;
    const uint32_t nv = Envelope_SegmentVertices(1, a), ni = Envelope_SegmentIndices(1, a);
    const uint32_t base = mesh->vertex_count;
    if (base + nv > mesh->vertex_capacity || base + nv > 65536 ||
        mesh->index_count + ni > mesh->index_capacity) {
      ++mesh->segments_dropped;
      continue;
    }
    // In float whatever R is: these are the mesh's own floats, and nothing else reads them
    // (in Q16.16 the two square roots and the ring's products cost as much as the droplet's
    // whole step). The ring's frame about the motion n is Duff et al.'s ("Building an
    // orthonormal basis, revisited", 2017): one division, no square root, where projecting
    // an axis and normalising it took a chain of two roots and four divisions, half of the
    // droplet's drawing time. A droplet's ring is a frame of its own (no neighbour's to
    // follow), so any turn of it about n draws the same spindle.
    const Vec3<float> at = ToFloat3(p.position);
    Vec3<float> n = ToFloat3(p.previous) - at;  // as a segment's front ring: -u
    const float len2 = Dot(n, n);
    n = len2 > 0.0f ? n * (1.0f / __builtin_sqrtf(len2)) : Vec3<float>{0.0f, 1.0f, 0.0f};
    const float sign = n.z >= 0.0f ? 1.0f : -1.0f;
    const float fa = -1.0f / (sign + n.z), fb = n.x * n.y * fa;
    const Vec3<float> ref{1.0f + sign * n.x * n.x * fa, sign * fb, -sign * n.x};
    const Vec3<float> side{fb, sign + n.y * n.y * fa, -n.y};  // n x ref
    const float tip = ToFloat(w.DropletRadius(ds));
    const float r = tip * ring_scale;
    MeshVertex* v = mesh->vertices + base;
    PutRing(v, a, at, ref, side, r, cos4, sin4);
    Put(v + a, at - n * tip, -n);
    Put(v + a + 1, at + n * tip, n);
    if (slot_of != nullptr) {
      for (uint32_t k = 0; k < nv; ++k) slot_of[base + k] = ds;
    }
    uint16_t* idx = mesh->indices + mesh->index_count;
    for (uint32_t k = 0; k < ni; ++k) idx[k] = static_cast<uint16_t>(base + pattern[k]);
    mesh->vertex_count = base + nv;
    mesh->index_count += ni;
    ++mesh->droplets_drawn;
  }
}

template void Envelope_BuildMesh<Fixed>(const World<Fixed>&, MeshBuffer*, bool, MeshSources*);
template void Envelope_BuildMesh<float>(const World<float>&, MeshBuffer*, bool, MeshSources*);
template void Envelope_BuildMesh<double>(const World<double>&, MeshBuffer*, bool, MeshSources*);

double Mesh_EnclosedVolume(const MeshBuffer& mesh) {
  double six_v = 0;
  for (uint32_t i = 0; i + 2 < mesh.index_count; i += 3) {
    const float* p0 = mesh.vertices[mesh.indices[i]].position;
    const float* p1 = mesh.vertices[mesh.indices[i + 1]].position;
    const float* p2 = mesh.vertices[mesh.indices[i + 2]].position;
    // Signed tetrahedron volume with the origin: p0 . (p1 x p2) / 6.
    const double cx = static_cast<double>(p1[1]) * p2[2] - static_cast<double>(p1[2]) * p2[1];
    const double cy = static_cast<double>(p1[2]) * p2[0] - static_cast<double>(p1[0]) * p2[2];
    const double cz = static_cast<double>(p1[0]) * p2[1] - static_cast<double>(p1[1]) * p2[0];
    six_v += p0[0] * cx + p0[1] * cy + p0[2] * cz;
  }
  return six_v / 6.0;
}

}  // namespace shizuku

namespace shizuku {

template <class R>
void Conventional_BuildQuads(const World<R>& w, const float right[3], const float up[3],
                             float half_size, MeshBuffer* mesh, MeshSources* sources) {
  mesh->vertex_count = 0;
  mesh->index_count = 0;
  mesh->segments_drawn = 0;
  mesh->segments_dropped = 0;
  mesh->droplets_drawn = 0;
  // Towards the camera (which looks along -(right x up), as in OpenGL): right x up.
  const float n[3] = {right[1] * up[2] - right[2] * up[1], right[2] * up[0] - right[0] * up[2],
                      right[0] * up[1] - right[1] * up[0]};
  const Pool<Grain<R>>& grains = w.grains();
  for (uint16_t s = 1; s <= grains.last(); ++s) {
    if (!grains.AliveAt(s)) continue;
    const uint32_t base = mesh->vertex_count;
    if (base + 4 > mesh->vertex_capacity || base + 4 > 65536 ||
        mesh->index_count + 6 > mesh->index_capacity) {
      ++mesh->segments_dropped;
      continue;
    }
    const Vec3<R> p = grains.At(s).position;
    const float c[3] = {ToFloat(p.x), ToFloat(p.y), ToFloat(p.z)};
    static constexpr float kCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      MeshVertex& v = mesh->vertices[base + static_cast<uint32_t>(k)];
      if (sources != nullptr) sources->slot[base + static_cast<uint32_t>(k)] = s;
      for (int i = 0; i < 3; ++i) {
        v.position[i] = c[i] + half_size * (kCorner[k][0] * right[i] + kCorner[k][1] * up[i]);
        v.normal[i] = n[i];
      }
    }
    uint16_t* idx = mesh->indices + mesh->index_count;
    const uint16_t b = static_cast<uint16_t>(base);
    idx[0] = b;
    idx[1] = static_cast<uint16_t>(b + 1);
    idx[2] = static_cast<uint16_t>(b + 2);
    idx[3] = b;
    idx[4] = static_cast<uint16_t>(b + 2);
    idx[5] = static_cast<uint16_t>(b + 3);
    mesh->vertex_count = base + 4;
    mesh->index_count += 6;
    ++mesh->segments_drawn;
  }
  if (sources != nullptr) sources->droplet_first = mesh->vertex_count;
}

template void Conventional_BuildQuads<Fixed>(const World<Fixed>&, const float*, const float*, float,
                                             MeshBuffer*, MeshSources*);
template void Conventional_BuildQuads<float>(const World<float>&, const float*, const float*, float,
                                             MeshBuffer*, MeshSources*);
template void Conventional_BuildQuads<double>(const World<double>&, const float*, const float*,
                                              float, MeshBuffer*, MeshSources*);

// ---- Tube radii and the segment's end points (MODEL.md §7) ------------------------------

template <class R>
R Envelope_TubeRadius(int32_t volume_ul, R length, int round_caps, R cone_length, R min_radius) {
  if (volume_ul <= 0) return min_radius;
  const R pi = Lit<R>(3.14159265358979323846);
  // Above 4 L in decimetres and litres: in Q16.16, 3 V / pi in cm^3 wraps from 10.9 L.
  const bool big = volume_ul > 4000000;
  const R unit = FromInt<R>(big ? 10 : 1);  // cm per length unit
  // Cubic units. Each ratio's constant denominator, and x / 1 taken as x (exact in every R,
  // the same bits as the division): a Q16.16 division costs tens of cycles, most of all
  // where there is no hardware divider.
  const R v = big ? FromRatio<R>(volume_ul, 1000000) : FromRatio<R>(volume_ul, 1000);
  if (big) {
    length = length / unit;
    cone_length = cone_length / unit;
  }
  // The particle stands for a tube of `length` plus, at a segment's end, a cone to the
  // end point: of height r for a round cap (m_f = P + r u), or `cone_length` to the spout.
  // A cone holds a third of its cylinder, so V = pi r^2 (length + caps r / 3 + cone / 3).
  // Without any length the piece is one or two cones of height r: r^3 = 3 V / (caps pi).
  // The one-cone radius bounds r for very short pieces (and keeps r^2 = V / (pi l) from
  // overflowing).
  const R x = v * FromInt<R>(3) / pi;
  const R base = length + cone_length / FromInt<R>(3);
  // The bound's tests below are monotone in it, and the lengths only grow (l >= base): when
  // the first passes with a lower bound of the cube root, every one passes with the root
  // itself, which is then not needed (the same bits, without the cube root's divisions).
  const R low = CbrtFloor(x);
  const bool long_piece = SatMul(SatMul(pi, base), low * low) > v;
  const R bound = long_piece ? R() : Cbrt(x);
  R r = bound;
  if (long_piece || SatMul(SatMul(pi, base), bound * bound) > v) r = Sqrt(v / SatMul(pi, base));
  if (round_caps > 0) {
    // Two fixed-point steps of r = sqrt(V / (pi (base + caps r / 3))) from the bound.
    for (int i = 0; i < 2; ++i) {
      const R l = base + r * FromInt<R>(round_caps) / FromInt<R>(3);
      if (long_piece || SatMul(SatMul(pi, l), bound * bound) > v) r = Sqrt(v / SatMul(pi, l));
    }
  }
  r = r * unit;
  return r < min_radius ? min_radius : r;
}
template Fixed Envelope_TubeRadius<Fixed>(int32_t, Fixed, int, Fixed, Fixed);
template float Envelope_TubeRadius<float>(int32_t, float, int, float, float);
template double Envelope_TubeRadius<double>(int32_t, double, int, double, double);

template <class R>
R World<R>::TubeRadius(uint16_t slot) const {
  const KeyParticle<R>& p = particles_.At(slot);
  R length{}, cone{};
  int caps = 0;
  if (p.older != kNoSlot) {
    length += Length(p.position - particles_.At(p.older).position) / 2;
  } else {
    ++caps;  // the front's round cap
  }
  if (p.newer != kNoSlot) {
    length += Length(p.position - particles_.At(p.newer).position) / 2;
  } else {
    const uint8_t emitter = segments_.At(p.segment).emitter;
    if (emitter != kSegmentDetached) {
      cone = Length(p.position - EmitterPoint(Segment_Emitter(emitter)));  // joined to the spout
    } else {
      ++caps;  // the rear's round cap
    }
  }
  return Envelope_TubeRadius(p.volume_ul, length, caps, cone, params_.min_radius);
}

template <class R>
void World<R>::FillDropletRadius(DropletRadiusCache* c, int32_t ul) {
  c->ul = ul;
  c->radius = Envelope_TubeRadius(ul, R(), 2, R(), R());  // DropletRadius applies min_radius
}

template <class R>
Vec3<R> World<R>::EmitterPoint(int e) const {
  if (e < source_count_) return sources_[e].position;
  return containers_[e - source_count_].outflow_world;
}

#define SHIZUKU_X(R)                                                       \
  template R World<R>::TubeRadius(uint16_t) const;                         \
  template void World<R>::FillDropletRadius(DropletRadiusCache*, int32_t); \
  template Vec3<R> World<R>::EmitterPoint(int) const;
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

template <class R>
EnvelopeEnds<R> Envelope_Ends(const World<R>& w, const Segment<R>& s, bool hold_front) {
  const Pool<KeyParticle<R>>& pool = w.particles();
  const KeyParticle<R>& f = pool.At(s.front);
  const KeyParticle<R>& r = pool.At(s.rear);
  const Vec3<R> down{R(), FromInt<R>(-1), R()};
  Vec3<R> uf = Normalize(f.position - f.previous);
  if (uf == Vec3_Zero<R>()) uf = down;
  Vec3<R> ur = Normalize(r.position - r.previous);
  if (ur == Vec3_Zero<R>()) ur = down;
  EnvelopeEnds<R> e;
  const R rf = w.TubeRadius(s.front);
  e.front_radius = rf;
  e.rear_radius = R();
  e.front = f.position + uf * rf;  // m_f = P(i,0) + a u(i,0), a = the front's radius
  e.front_free = e.front;
  if (hold_front && (s.flags & kSegmentFrontLanded) != 0 && uf.y < R()) {
    // The front entered a surface: m_f stays on it while the inflow lasts.
    R t = (s.land_y - f.position.y) / uf.y;
    t = Clamp(t, R(), FromInt<R>(50));
    e.front = f.position + uf * t;
  }
  if (s.emitter != kSegmentDetached) {
    e.rear = w.EmitterPoint(Segment_Emitter(s.emitter));
  } else {
    e.rear_radius = s.rear == s.front ? rf : w.TubeRadius(s.rear);
    e.rear = r.position - ur * e.rear_radius;  // m_r = P - b u
  }
  return e;
}
template EnvelopeEnds<Fixed> Envelope_Ends(const World<Fixed>&, const Segment<Fixed>&, bool);
template EnvelopeEnds<float> Envelope_Ends(const World<float>&, const Segment<float>&, bool);
template EnvelopeEnds<double> Envelope_Ends(const World<double>&, const Segment<double>&, bool);

}  // namespace shizuku
