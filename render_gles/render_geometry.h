// Geometry the renderer draws, built on the CPU without GL (so tests can check it):
// container glass, the liquid body inside a container (its inner solid clipped by the
// world-horizontal plane of the liquid's level, with its flat top), taps, discs, the table.
//
// This is drawing, not physics: the level, the pose and the shape come from the core; the
// clip only makes a mesh of the region the core says the liquid occupies.
//
// Frames: container meshes are in the container's local frame (CONTRACT.md: origin at the
// centre C, +y the axis, inner bottom at -height/2, rim at +height/2). Solids of revolution
// are A-gons (A = `sectors`) whose corner radius is scaled so that each A-gon's area is
// pi r^2: the drawn liquid then holds the volume the core computed for true circles.
#pragma once

#include <cstdint>

#include "render_gles/render_math.h"
#include "shizuku/envelope.h"
#include "shizuku/scene.h"

namespace shizuku {

constexpr int kRenderSectors = 40;     ///< A-gon corners of drawn solids of revolution
constexpr int kRenderMaxSectors = 64;  ///< most corners any builder accepts

/// A container's drawable shape, from its scene description (cm, float).
struct ContainerGeom {
  Shape shape;
  int count;                       ///< inner profile points (revolution shapes), 2..17
  float y[kMaxProfilePoints + 1];  ///< local height of each profile point, cm
  float r[kMaxProfilePoints + 1];  ///< inner radius there, cm
  float wall;                      ///< cm, wall and bottom thickness
  float half_height;               ///< cm, rim above C
  V3 half;                         ///< box: inner half extents, cm
};

ContainerGeom ContainerGeom_FromDesc(const ContainerDesc& d);
/// Radius of a sphere about C that holds the whole container (walls included), cm.
float ContainerGeom_BoundingRadius(const ContainerGeom& g);

/// A fixed-capacity indexed triangle list being filled. Out of room: `overflow` is set and
/// nothing more is added (what was added stays valid).
struct GeomBuilder {
  MeshVertex* vertices;
  uint16_t* indices;
  uint32_t vertex_capacity, index_capacity;
  uint32_t vertex_count, index_count;
  bool overflow;
};

/// Where in the index list a container's glass lies: its outer surface (sides and bottom),
/// its inner surface (facing the liquid, with the inner bottom) and the rim (the top of the
/// wall, drawn as a highlight). The three ranges follow each other: together they close.
struct GlassRanges {
  uint32_t outer_first, outer_count;
  uint32_t inner_first, inner_count;
  uint32_t rim_first, rim_count;
};

/// The glass of a container: a closed, outward-wound solid (outer surface, inner surface,
/// bottom, rim), in the container's local frame.
GlassRanges Geom_Glass(const ContainerGeom& g, int sectors, GeomBuilder* b);

/// A closed cylinder from `a` to `b` (world), radius r, outward winding.
void Geom_Cylinder(V3 a, V3 b, float r, int sectors, GeomBuilder* b_out);
/// A disc of radius 1 in the plane y = 0, facing +y, centred at the origin.
void Geom_UnitDisc(int sectors, GeomBuilder* b);
/// A rectangle in the plane y = h from (x0, z0) to (x1, z1), facing +y.
void Geom_Rect(float x0, float z0, float x1, float z1, float h, GeomBuilder* b);

/// The inner space of a container as a closed solid (positions shared between faces, a
/// normal per triangle corner), outward-wound: the input of Liquid_Clip.
struct LiquidSolid {
  static constexpr int kMaxPositions = (kMaxProfilePoints + 1) * kRenderMaxSectors + 2;
  static constexpr int kMaxTriangles = 2 * (kMaxProfilePoints + 1) * kRenderMaxSectors;
  int position_count;
  int triangle_count;
  V3 positions[kMaxPositions];
  uint16_t tri[kMaxTriangles][3];  ///< position indices, counter-clockwise from outside
  V3 normal[kMaxTriangles][3];     ///< unit normal at each corner
};

/// `box_column` > 0 splits a box's walls into vertical columns at most that wide (cm), with
/// its bottom and top fanned from their centres: a surface with waves then meets the walls
/// at many points (Liquid_ClipSurface), as it does a solid of revolution's. 0: six faces.
void LiquidSolid_Build(const ContainerGeom& g, int sectors, LiquidSolid* s, float box_column = 0);

/// Working memory of Liquid_Clip (the points where the solid's edges cross the plane).
struct LiquidClipScratch {
  static constexpr int kMaxCuts = 4096;
  static constexpr int kHashSize = 8192;  ///< open addressing, a power of two
  uint32_t hash_key[kHashSize];           ///< (min index << 16 | max index) + 1; 0: empty
  uint16_t hash_value[kHashSize];
  V3 cut_position[kMaxCuts];
  int32_t next[kMaxCuts];  ///< the flat top's boundary: cut -> next cut
  bool visited[kMaxCuts];
};

/// Statistics of one clip, for tests and the heads-up text.
struct LiquidClipInfo {
  uint32_t vertices;   ///< vertices written (triangle list, 3 per triangle)
  uint32_t cap_loops;  ///< closed loops of the flat top (1 for a convex container)
  uint32_t cap_first;  ///< the top's first vertex: [0, cap_first) is the body's walls
  bool overflow;       ///< `capacity` was too small: the mesh is incomplete
};

/// The part of solid `s` below the plane dot(p, up) = level (local frame, cm; `up` is world
/// up in container coordinates, ContainerState::up_local), closed by its flat top: writes a
/// triangle list (3 vertices per triangle, outward winding, local frame) into `out`.
LiquidClipInfo Liquid_Clip(const LiquidSolid& s, V3 up, float level, LiquidClipScratch* scratch,
                           MeshVertex* out, uint32_t capacity);

/// Volume enclosed by a closed outward-wound triangle list (3 vertices per triangle), cm^3.
double Mesh_SoupVolume(const MeshVertex* v, uint32_t count);
/// Volume enclosed by an indexed closed outward-wound mesh range, cm^3.
double Mesh_IndexedVolume(const MeshVertex* v, const uint16_t* idx, uint32_t first, uint32_t count);

}  // namespace shizuku
