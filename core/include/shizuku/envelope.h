// Envelope geometry of falling liquid (MODEL.md §7): the rings of a segment, walked from
// its front to its rear with a rotation-minimising frame, and the two end points m_f and
// m_r. The world uses the same rings to decide which corners entered a liquid (§8), and
// the mesh builder (Envelope_BuildMesh) turns them into triangles for the renderer.
#pragma once

#include "shizuku/world.h"

namespace shizuku {

/// One polygon of the envelope: centre, plane normal, in-plane frame, radius.
template <class R>
struct EnvelopeRing {
  Vec3<R> center;  ///< cm, the particle's position
  Vec3<R> normal;  ///< unit: direction from the previous ring (m_f for the first) to this one
  Vec3<R> ref;     ///< unit, in the ring's plane: corner 0's direction
  Vec3<R> side;    ///< unit, normal x ref: corner A/4's direction
  R radius;        ///< cm, corner distance from the centre (polygon area = pi r_tube^2)
  uint16_t slot;   ///< the particle's pool slot
};

/// The end points of a segment: m_f before its front, m_r behind its rear (= the outflow
/// point while the segment is still leaving its emitter).
template <class R>
struct EnvelopeEnds {
  Vec3<R> front;
  Vec3<R> rear;
  Vec3<R> front_free;  ///< m_f as if not held (Envelope_ForEachRing's first direction)
  R front_radius;      ///< the front particle's tube radius (World::TubeRadius)
  R rear_radius;       ///< the rear's, when the segment is detached from its spout; else 0
};

/// m_f = P(front) + r u, or, with `hold_front` once the front has landed, the point on that
/// line at the landing surface's height (the stream drawn joined to the pool); m_r as above.
template <class R>
EnvelopeEnds<R> Envelope_Ends(const World<R>& w, const Segment<R>& s, bool hold_front = true);

/// Tube radius (cm) of a particle of `volume_ul` that stands for `length` cm of tube plus
/// `round_caps` (0..2) end cones of height r and a cone of `cone_length` to the spout, so that
/// the envelope holds the particle's volume; never below `min_radius`.
template <class R>
R Envelope_TubeRadius(int32_t volume_ul, R length, int round_caps, R cone_length, R min_radius);

/// A unit vector perpendicular to the unit vector n (deterministic choice).
template <class R>
Vec3<R> Envelope_Perpendicular(Vec3<R> n) {
  const R half = Lit<R>(0.5);
  const Vec3<R> e =
      Abs(n.x) < half ? Vec3<R>{FromInt<R>(1), R(), R()} : Vec3<R>{R(), R(), FromInt<R>(1)};
  return Normalize(e - n * Dot(e, n));
}

/// Calls f(const EnvelopeRing<R>&) for every particle of the segment, front to rear.
template <class R, class F>
void Envelope_ForEachRing(const World<R>& w, const Segment<R>& s, F&& f) {
  const Pool<KeyParticle<R>>& pool = w.particles();
  const EnvelopeEnds<R> ends = Envelope_Ends(w, s, false);
  EnvelopeRing<R> ring{};
  Vec3<R> last = ends.front;
  Vec3<R> normal{R(), FromInt<R>(-1), R()};
  bool first = true;
  for (uint16_t slot = s.front; slot != kNoSlot; slot = pool.At(slot).newer) {
    const KeyParticle<R>& p = pool.At(slot);
    const Vec3<R> n = Normalize(p.position - last);
    if (n != Vec3_Zero<R>()) normal = n;
    if (first) {
      ring.ref = Envelope_Perpendicular(normal);
      first = false;
    } else {
      // Rotation-minimising frame by projection: carry the previous ring's reference
      // direction into the new plane, so consecutive rings do not twist.
      const Vec3<R> r = Normalize(ring.ref - normal * Dot(ring.ref, normal));
      ring.ref = r != Vec3_Zero<R>() ? r : Envelope_Perpendicular(normal);
    }
    ring.center = p.position;
    ring.normal = normal;
    ring.side = Cross(normal, ring.ref);
    // The ends' radii were taken from the same state: f changes no position, and no
    // particle's volume but its own ring's.
    ring.radius = slot == s.front                            ? ends.front_radius * w.ring_scale()
                  : slot == s.rear && ends.rear_radius > R() ? ends.rear_radius * w.ring_scale()
                                                             : w.RingRadius(slot);
    ring.slot = slot;
    f(static_cast<const EnvelopeRing<R>&>(ring));
    last = p.position;
  }
}

}  // namespace shizuku

namespace shizuku {

/// One vertex of a mesh the renderer draws: world position and unit normal, as float.
struct MeshVertex {
  float position[3];  ///< cm
  float normal[3];
};

/// A caller-provided, fixed-capacity triangle mesh (indexed, 16-bit indices).
struct MeshBuffer {
  MeshVertex* vertices;
  uint16_t* indices;
  uint32_t vertex_capacity;
  uint32_t index_capacity;
  uint32_t vertex_count;      ///< filled by the builder
  uint32_t index_count;       ///< filled by the builder; a multiple of 3
  uint32_t segments_drawn;    ///< segments that fitted
  uint32_t segments_dropped;  ///< segments (and droplets) left out because the buffer was full
  uint32_t droplets_drawn;    ///< splash droplets that fitted
};

/// Vertices and indices one segment of n particles needs with A corners.
constexpr uint32_t Envelope_SegmentVertices(uint32_t n, uint32_t corners) {
  return n * corners + 2;
}
constexpr uint32_t Envelope_SegmentIndices(uint32_t n, uint32_t corners) {
  return 6 * corners * n;
}

/// Optional, beside a MeshBuffer: which particle each vertex was made from (for drawing each
/// particle in its own colour, docs/rendering.md "Falling liquid in its particles' colour").
/// The caller provides `slot` with room for the mesh's vertex_capacity entries.
struct MeshSources {
  /// Per vertex: the pool slot of the particle it belongs to. Vertices [0, droplet_first) are
  /// key particles' (World::particles: a segment's rings and its two end points, m_f taking
  /// the front's slot and m_r the rear's), or for Conventional_BuildQuads grains'
  /// (World::grains); vertices [droplet_first, vertex_count) are splash droplets'
  /// (World::droplets).
  uint16_t* slot;
  uint32_t droplet_first;  ///< filled by the builder
};

/// Builds the envelope of every segment, then of every droplet: A-gon rings joined into a closed
/// tube, the ends closed on m_f and m_r, outward winding (counter-clockwise seen from outside).
/// Segments that do not fit are left out whole and counted. `hold_fronts` draws a landed stream
/// joined to the surface it runs into (for display; false measures the tube alone). With
/// `sources`, each vertex's particle slot is written too (the mesh itself is the same).
template <class R>
void Envelope_BuildMesh(const World<R>& w, MeshBuffer* mesh, bool hold_fronts = true,
                        MeshSources* sources = nullptr);

/// Envelope_BuildMesh's part for droplet `slot` when it is a splash group (splash_groups.h):
/// each of its droplets still in the air as an octahedron holding its share of the volume
/// (6 vertices, 8 outward triangles), all written or, when they do not fit, none (counted).
/// False, and nothing written, for a plain droplet (envelope_groups.cpp).
template <class R>
bool Envelope_AddSplashGroup(const World<R>& w, uint16_t slot, MeshBuffer* mesh,
                             MeshSources* sources);

/// The volume a closed, outward-wound mesh encloses (divergence theorem), cm^3.
double Mesh_EnclosedVolume(const MeshBuffer& mesh);

}  // namespace shizuku

namespace shizuku {

/// The conventional model's particles as camera-facing quads (MODEL.md §9): 4 vertices and
/// 6 indices each, centred on the particle, spanning +-half_size along the camera's unit
/// `right` and `up` vectors, normals towards the camera (right x up). Particles that do not fit are
/// left out and counted in segments_dropped. With `sources`, each vertex's grain slot is written
/// too (droplet_first = vertex_count: there are no droplets).
template <class R>
void Conventional_BuildQuads(const World<R>& w, const float right[3], const float up[3],
                             float half_size, MeshBuffer* mesh, MeshSources* sources = nullptr);

}  // namespace shizuku
