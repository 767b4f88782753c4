// The falling liquid as metaballs, polygonised by marching cubes: the lab's earlier way of
// drawing it (the thesis's reference [20], MODEL.md §12), kept as a third way beside the
// key-particle envelope (envelope.h) and the conventional model's quads, so that the three
// can be compared in one run (docs/rendering.md "Marching cubes").
//
// Each element of falling liquid (a conventional grain, a key particle, a splash droplet) is
// a ball of the sphere radius r of its own volume, with the compact kernel
// K(d) = (1 - d^2 / h^2)^3 of support h = 2 r; the surface is where the summed field equals
// K(r) = 27/64, so that a lone ball's surface is its own sphere. The field is sampled on a
// lattice of cubes of the knob `cell_um`, only in bricks of 8 x 8 x 8 cells that some ball
// reaches (the empty grid is never walked), and each cell is polygonised by marching cubes
// (Lorensen & Cline) with a table generated at compile time from a rule on the cube's faces
// that two neighbouring cells always agree on, so that the mesh is closed. Normals are the
// field's gradient (central differences of the samples). Every byte comes from a buffer the
// caller provides (Metaballs_ScratchBytes); the mesh goes into the envelope's MeshBuffer.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shizuku/envelope.h"

namespace shizuku {

/// Which falling elements are balls (MetaballDesc::sources).
enum MetaballSource : uint8_t {
  kMetaballGrains = 1u << 0,     ///< World::grains (the conventional model)
  kMetaballParticles = 1u << 1,  ///< World::particles (key particles)
  kMetaballDroplets = 1u << 2,   ///< World::droplets (splash droplets)
  kMetaballAll = 7u,
};

/// Cells along a brick's edge: a brick holds (8 + 1)^3 field samples.
constexpr uint32_t kMetaballBrick = 8;
constexpr uint32_t kMetaballBrickSamples =
    (kMetaballBrick + 1) * (kMetaballBrick + 1) * (kMetaballBrick + 1);
/// The largest grid (cells per axis) a MetaballDesc may name: edge keys fit 32 bits.
constexpr uint32_t kMetaballMaxCells = 1000;

/// The knobs of the marching-cubes mesh.
struct MetaballDesc {
  int32_t cell_um;        ///< µm, the lattice's cell edge (100..100000)
  uint16_t max_cells;     ///< cells per axis the grid may span (8..1000): a wider falling
                          ///< liquid is drawn with a cell a whole number of times larger
  uint16_t max_bricks;    ///< bricks of 8^3 cells that can be sampled in one mesh (1..65535)
  uint32_t max_vertices;  ///< vertices the edge table holds (1..65536)
  uint8_t sources;        ///< MetaballSource bits
};

/// 1 mm cells, a grid of up to 512 cells per axis (51 cm at 1 mm), 4096 bricks (2 L of
/// samples at 1 mm: heavy-pour's key particles as balls take up to 2000), 65536 vertices,
/// every kind of falling element.
constexpr MetaballDesc Metaballs_DefaultDesc() {
  return MetaballDesc{1000, 512, 4096, 65536, kMetaballAll};
}

/// True when every knob is in its range.
constexpr bool Metaballs_DescValid(const MetaballDesc& d) {
  return d.cell_um >= 100 && d.cell_um <= 100000 && d.max_cells >= 8 &&
         d.max_cells <= kMetaballMaxCells && d.max_bricks >= 1 && d.max_vertices >= 1 &&
         d.max_vertices <= 65536 && d.sources != 0;
}

/// Entries of the edge table for `max_vertices`: the power of two at least twice as many.
constexpr uint32_t Metaballs_EdgeSlots(uint32_t max_vertices) {
  uint32_t n = 1;
  while (n < 2 * max_vertices) n *= 2;
  return n;
}

/// Bricks per axis of the largest grid.
constexpr uint32_t Metaballs_BricksPerAxis(uint32_t max_cells) {
  return (max_cells + kMetaballBrick - 1) / kMetaballBrick;
}

/// Bytes of scratch Metaballs_BuildMesh<R> needs for `d` (0 for an invalid desc): the brick
/// index over the largest grid (2 bytes a brick), the bricks (their samples in R and their
/// place), and the edge table (6 bytes an entry), each with its alignment.
template <class R>
constexpr size_t Metaballs_ScratchBytes(const MetaballDesc& d) {
  if (!Metaballs_DescValid(d)) return 0;
  const size_t b = Metaballs_BricksPerAxis(d.max_cells);
  const size_t slots = Metaballs_EdgeSlots(d.max_vertices);
  return b * b * b * sizeof(uint16_t) + 16 +
         static_cast<size_t>(d.max_bricks) * (kMetaballBrickSamples * sizeof(R) + 8) + 16 +
         slots * (sizeof(uint32_t) + sizeof(uint16_t)) + 16;
}

/// The most bricks (at most 65535, at least 1) whose scratch for `d` fits `bytes`.
template <class R>
constexpr uint16_t Metaballs_BricksThatFit(MetaballDesc d, size_t bytes) {
  d.max_bricks = 1;
  const size_t one = Metaballs_ScratchBytes<R>(d), per = kMetaballBrickSamples * sizeof(R) + 8;
  const size_t more = bytes > one ? (bytes - one) / per : 0;
  return static_cast<uint16_t>(more + 1 < 65535 ? more + 1 : 65535);
}

/// What one mesh took and where it degraded.
struct MetaballStats {
  uint32_t balls;              ///< elements sampled
  uint32_t balls_dropped;      ///< elements not (wholly) sampled: every brick was in use
  uint32_t bricks;             ///< bricks sampled
  uint32_t cells;              ///< cells polygonised (bricks x 512)
  uint32_t triangles;          ///< triangles in the mesh
  uint32_t triangles_dropped;  ///< triangles left out: the mesh or the edge table was full
  uint32_t coarsen;            ///< the cell used over the desc's (1: as asked)
  int32_t cell_um;             ///< µm, the cell used
  uint32_t grid[3];            ///< cells per axis of the grid the balls span
};

/// Builds the metaballs' surface of the falling elements `desc.sources` names into `mesh`
/// (vertex_count, index_count; segments_drawn = balls sampled, segments_dropped = balls
/// dropped + triangles dropped, droplets_drawn = 0), outward winding, unit normals. Nothing is
/// built (every count 0) when `scratch` is smaller than Metaballs_ScratchBytes<R>(desc) or the
/// desc is invalid. Never allocates; a full buffer drops and counts, never overruns.
template <class R>
MetaballStats Metaballs_BuildMesh(const World<R>& w, const MetaballDesc& desc, void* scratch,
                                  size_t scratch_bytes, MeshBuffer* mesh);

/// One ball given by the caller (Metaballs_BuildMeshOf): its centre and its volume.
template <class R>
struct MetaballBall {
  Vec3<R> position;   ///< cm
  int32_t volume_ul;  ///< µL: its sphere's radius is cbrt(3 V / (4 pi))
};

/// As Metaballs_BuildMesh, for the caller's own balls (desc.sources is not read).
template <class R>
MetaballStats Metaballs_BuildMeshOf(const MetaballBall<R>* balls, uint32_t count,
                                    const MetaballDesc& desc, void* scratch, size_t scratch_bytes,
                                    MeshBuffer* mesh);

/// The liquid the balls of `sources` stand for: their volumes' sum, µL.
template <class R>
int64_t Metaballs_LiquidUl(const World<R>& w, uint8_t sources);

/// The marching-cubes table (generated at compile time): case `cfg` (bit k: corner
/// k = x + 2y + 4z is inside) as the cube's edges (axis * 4 + the other two axes' bits, lowest
/// axis first), three a triangle, outward winding, ended by -1.
const int8_t* Metaballs_TableRow(uint32_t cfg);
constexpr int kMetaballTableRow = 37;  ///< entries a row holds, the -1 included

}  // namespace shizuku
