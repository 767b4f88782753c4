// Surface waves, sloshing and the stirred vortex (MODEL.md §5, thesis 2.4.1): the liquid's
// top in a container as a height field over a world-horizontal grid.
//
// The grid: n x n square cells of side `cell` cm in world x (i) and z (j), centred on the
// point where the container's axis meets its resting surface (the plane at the level H). A
// cell whose centre on that plane lies inside the container is wet; the others are wall,
// and no liquid crosses a face next to one (the boundary reflects). The grid is carved from
// the world buffer only when the scene lists `waves` or `vortex`.
//
// The numerics are the linearised shallow-water form of the 2D wave equation on a staggered
// grid: u (the surface's displacement from the resting plane) in the cells, q (the volume
// crossing each face per sub-step, as a displacement) on the faces between them:
//
//   q_f += k_f ((u_a - ref_a) - (u_b - ref_b) - a_f cell / g);   q_f *= damping
//   u_a -= q_f;   u_b += q_f
//
// with k_f = (c_f dt_s / cell)^2, the squared Courant number of the face (Q16). u, q and k
// are integers (2^-20 cm, 0.01 µm) in every scalar type (the sub-steps are an integer kernel,
// as a phone's integer unit runs it best), so each flux leaves one cell exactly as it
// enters the other: the mean displacement over the wet cells is exactly zero at every step,
// and waves never change a container's volume (the µL ledger does not see them). The wave
// speed c_f comes from the dispersion relation for the face's local depth d,
// c^2 = g tanh(k d) / k, at the container's first sloshing mode's wavenumber k (1.8412 / a
// for a circular section of radius a, pi / L for a box of length L): a shallow layer
// carries waves at sqrt(g d), and the first mode of a deep glass has its analytic frequency.
// Sub-steps keep every face's Courant number within ModelParams::wave_courant (< 1/sqrt 2,
// the scheme's bound) at any step rate and grid size.
#pragma once

#include <cstdint>

#include "shizuku/real.h"
#include "shizuku/vec.h"

namespace shizuku {

/// Displacements and fluxes are integers in 2^-20 cm in every scalar type: fine enough that
/// rounding a sub-step's flux does not speed up the smallest ripples (at 2^-16 cm a flux of
/// half a unit rounded to one made micrometre waves run 40 % fast), and within 2^29 units
/// (512 cm) of range.
constexpr int kWaveUnitShift = 20;

/// One container's surface (World<R>::surface). Read-only outside the core.
template <class R>
struct WaveField {
  int n;                    ///< cells per side (the scene's wave_grid)
  R cell;                   ///< cm, side of a cell
  Vec3<R> centre;           ///< world point on the resting surface at the grid's centre (the
                            ///< vortex's axis): cell (i, j) is centred at x = centre.x + (i + 1/2
                            ///< - n/2) cell, z likewise with j
  Vec3<R> centre_local;     ///< the same point in the container's frame (cm)
  int32_t* u;               ///< n*n displacements, index j*n + i (2^-20 cm)
  int32_t* qx;              ///< flux from cell (i, j) to (i+1, j), per sub-step (2^-24 cm)
  int32_t* qz;              ///< flux from cell (i, j) to (i, j+1)
  int32_t* kx;              ///< squared Courant number of each +x face, Q16 (0: closed)
  int32_t* kz;              ///< the same for each +z face
  int first_row, last_row;  ///< the rows (j) that hold wet cells
  int32_t* ref;             ///< the vortex's surface (zero mean over the wet cells); with vortex
  int32_t* scratch;         ///< 3 n*n, for carrying the waves round with the swirl; with vortex
  uint8_t* wet;             ///< 1: the cell holds liquid
  int wet_count;
  int substeps;              ///< sub-steps per world step
  R depth;                   ///< cm, the liquid's depth below the grid's centre
  R wavenumber;              ///< 1/cm, k of the first sloshing mode
  Mat3<R> built_rotation;    ///< the rotation the mask and coefficients were built for
  R built_level;             ///< cm, the level they were built for
  Vec3<R> surface_velocity;  ///< cm/s, the resting surface's centre at the previous step
  Vec3<R> pending_dv;        ///< cm/s of its change not yet felt (at most 10 g a step)
  bool asleep;               ///< every u and q is zero and nothing excites it: no work
  // Pressure under bodies crossing the surface this step (phase_vortex.cpp): cell k's
  // equilibrium is raised by bump_units (ahead of a body) or lowered (behind it).
  int bumps;
  int32_t bump_cell[8];
  int32_t bump_units[8];
  // The vortex (with `vortex`): angular speed and core radius of a Rankine vortex about the
  // grid's centre.
  R omega;   ///< rad/s
  R core;    ///< cm
  R dip;     ///< cm, the vortex's surface at its axis below the resting level
  R radius;  ///< cm, the radius of a disc of the wet cells' area
  // Figures over the run.
  int64_t max_abs;     ///< the largest |u - ref| so far (2^-20 cm)
  int64_t spilled_ul;  ///< µL that crests have spilled over the rim so far
  // A crest above the rim this step (emitted by the overflow phase): µL, where, how fast.
  int64_t spill_ul;
  Vec3<R> spill_point;
  Vec3<R> spill_velocity;
};

/// The displacement (cm) at the world point (x, z): bilinear over the wet cells near it (a
/// point off the grid takes its nearest cells). Its surface is the resting plane plus this.
template <class R>
R WaveField_HeightAt(const WaveField<R>& f, R x, R z);

/// Figures of one surface, for reports and traces (cm; omega rad/s).
template <class R>
struct WaveFigures {
  R rms;        ///< RMS over the wet cells of the waves (u - ref: without the vortex's dip)
  R max;        ///< the largest |u - ref| so far
  R at_x_wall;  ///< u at the inner wall on the world +x side of the grid's centre
  R omega;      ///< the vortex's angular speed
  R core;       ///< its core radius
  R dip;        ///< the vortex's surface at its axis below the resting level (ref, >= 0)
};
template <class R>
WaveFigures<R> WaveField_Figures(const WaveField<R>& f);

}  // namespace shizuku
