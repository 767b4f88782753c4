// Where the dye is inside a container (`features = color`, MODEL.md "Colour", thesis 2.4.2):
// a coarse grid of concentrations, so that a stream's colour arrives where it lands, spreads
// from there, is stirred round by the vortex, and leaves with the liquid poured at the
// outflow point.
//
// The grid: n x n columns over the container's inner cross-section in its own frame (x and
// z, centred on the axis; cell (i, j) at x = (i + 1/2 - n/2) cell_x, z likewise), each
// column's liquid cut into `layers` equal slices of its depth (layer 0 at the surface, the
// last at the bottom): the thesis's stacked surface grids, whose outermost columns are
// what the side walls show (its vertical wall grid is the same numbers seen from the side).
// A column whose centre lies outside the cross-section at its widest is dry and holds none.
//
// What is exact and what is not: the container's dye amounts (DyeState::container, integer
// µL) are the ledger, moved only by Transfer. The grid is how those amounts are spread, in
// the scalar type R: after every update its concentrations times the cells' volumes add up
// to the ledger's amounts (renormalised), so it never creates or loses dye, and every
// concentration stays within [0, 1] because each rule forms convex combinations:
//  - arrival (Transfer into a container at a point): the liquid mixes into the top cell of
//    the column it lands in, and the volume the column cannot keep (the level rises
//    everywhere alike) is pushed outward ring by ring (Chebyshev rings round the column),
//    each ring mixing in what the inner ring passes on;
//  - departure at a point (poured at F, spilled by a crest): it takes the concentrations of
//    the top cell of the column there (never more than the container holds);
//  - diffusion: backward Euler, solved by Gauss–Seidel sweeps (DyeParams::sweeps), each
//    sweep a weighted mean of a cell and its neighbours, so it is stable at any step;
//  - the vortex's swirl turns each layer about the axis by omega dt (semi-Lagrangian,
//    bilinear: again a weighted mean).
// A field whose spread from its mean is below DyeParams::uniform_tolerance sleeps: it costs
// nothing until liquid of another composition arrives.
#pragma once

#include <cstdint>

#include "shizuku/dyes.h"
#include "shizuku/real.h"

namespace shizuku {

// The knobs' limits and defaults (kDyeGrid*, kDyeLayers*, ...) are in scene.h.

/// A concentration as a grid keeps it: in Q16.16 worlds a 2^-30 fraction (Q16.16's own
/// 2^-16 stalls a slow diffusion: its small increments round away), else the scalar type.
struct DyeQ30 {
  int32_t raw;  ///< concentration x 2^30, 0..2^30
};
constexpr double ToDouble(DyeQ30 c) {
  return static_cast<double>(c.raw) * (1.0 / 1073741824.0);
}
template <class R>
struct DyeStore {
  using type = R;
};
template <>
struct DyeStore<Fixed> {
  using type = DyeQ30;
};

/// Diffusion weights per column (phase_dyes.cpp): itself and its 4 neighbours within a
/// layer; itself and its neighbour above or below at a column's end layer, and in between.
constexpr int kDyeWeights = 9;

/// A field spreading less than this from its mean (concentration, µL per µL) sleeps.
constexpr int kDyeUniformInverse = 1024;

/// One container's dye grid (World<R>::dye_field). Read-only outside the core.
template <class R>
struct DyeField {
  int n;             ///< columns per side
  int layers;        ///< slices of each column's depth, layer 0 at the surface
  int count;         ///< dyes (DyeState::count)
  R cell_x, cell_z;  ///< cm, a column's sides (local x and z)
  uint8_t* wet;      ///< n*n, index j*n + i: 1 where the column can hold liquid
  uint8_t* nearest;  ///< n*n: the nearest wet column (itself when wet)
  R* bottom;         ///< n*n: cm, local y of the column's bottom
  R* share;          ///< n*n: the column's part of the container's volume (sums to 1)
  R* depth;          ///< n*n: cm, the column's liquid depth (world vertical) at the update
  /// Concentrations, µL of the dye's liquid per µL, in [0, 1] (ToDouble reads them):
  /// c[((layer * n*n) + j * n + i) * count + d].
  typename DyeStore<R>::type* c;
  typename DyeStore<R>::type* scratch;  ///< n*n*count: a layer's copy for the swirl (shared)
  /// n*n*kDyeWeights: each column's diffusion weights during an update (shared)
  typename DyeStore<R>::type* weights;
  /// n*n * (2 + count): what arrived since the update: µL, each dye's µL, and µL x the
  /// depth (mm) it plunges to
  int64_t* pending;
  bool any_pending;
  bool asleep;       ///< uniform: every c is the container's mean, and nothing is pending
  uint32_t version;  ///< changes whenever c changes (the renderer uploads on change)
  int since_update;  ///< steps since the last update
  int every;         ///< steps between updates (the scene's dye_hz)
  int sweeps;        ///< Gauss-Seidel sub-steps of an update (the scene's dye_sweeps)
  R diffusion;       ///< cm^2/s (the scene's dye_diffusion)
};

/// A column's index for the container-local point (x, z), cm: the nearest wet column.
template <class R>
int DyeField_ColumnAt(const DyeField<R>& f, R x, R z);

}  // namespace shizuku
