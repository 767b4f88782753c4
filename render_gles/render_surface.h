// The liquid's top as a displaced surface (docs/rendering.md, "The liquid's surface"), built
// on the CPU without GL so that tests can check it.
//
// With `waves` or `vortex` the core keeps a height field per container (waves.h). The
// renderer computes no physics: it only reads the field, through SurfaceField's function,
// at the points it draws. The liquid body is the container's inner solid below the surface
// y = resting plane + displacement(x, z) (world), which Liquid_ClipSurface makes the way
// Liquid_Clip makes it below the flat plane: every edge of the solid that crosses the
// surface is cut once, where it crosses it, so the body's walls end exactly at the surface's
// rim. The top is then a polar mesh over each closed loop of cut points: rings from the
// loop's centroid out to the loop, thinned towards the centre so that neighbouring vertices
// stay about `spacing` apart, every vertex moved along world up onto the surface (one
// sample of the field each), and given the normal of the sampled heights around it (the
// mean of its triangles' normals: finite differences of the height).
#pragma once

#include <cstdint>

#include "render_gles/render_geometry.h"
#include "render_gles/render_math.h"

namespace shizuku {

/// Drawn displacement per displacement of the core's field: 1, as simulated. A slosh (1-2 cm
/// at the wall) and the vortex's dip (5 mm) show at the default camera as they are, and a
/// larger factor would lift a slosh over the rim; ripples (a fraction of a millimetre) are
/// shown by their lighting instead (kSurfaceRippleGain).
constexpr float kSurfaceDisplayScale = 1.0f;
/// Lighting only: the normals show a slope g as g (1 + (gain - 1) / (1 + g / slope)), so
/// ripples' slopes of a degree or so are lit up to `gain` times steeper, while a slosh's
/// tilt (tens of degrees) is lit nearly as it is. The mesh's heights are not changed.
constexpr float kSurfaceRippleGain = 4.0f;
constexpr float kSurfaceRippleSlope = 0.03f;  ///< the slope (about 1.7 degrees) where it halves
constexpr int kSurfaceMaxRings = 16;          ///< rings of the polar mesh, centroid excluded

/// A container's surface as the renderer reads it (RenderFrame_FromWorld fills it from
/// World::surface). `field` null: no surface waves, the liquid's top is flat and lit as the
/// liquid. A field without `height_at` is a surface at rest: level, but lit as a surface.
struct SurfaceField {
  const void* field;  ///< the core's WaveField<R>, opaque here
  /// The displacement of the liquid's top from its resting plane at world (x, z), cm.
  float (*height_at)(const void* field, float x, float z);
  float cell;  ///< cm, the field's cell: the scale of its detail
};

/// How Liquid_ClipSurface reads and draws one container's surface.
struct SurfaceParams {
  SurfaceField field;
  V3 position;                ///< C, cm, world
  V3 axis_x, axis_y, axis_z;  ///< the container's axes in the world (local to world)
  float display_scale;        ///< drawn displacement per simulated one (kSurfaceDisplayScale)
  float spacing;              ///< cm, the mesh's target distance between neighbouring vertices
  float ripple_gain;          ///< small slopes lit this much steeper (kSurfaceRippleGain)
};

/// The defaults for a field of cells of `cell` cm: vertices about a cell apart.
SurfaceParams SurfaceParams_For(const SurfaceField& field, V3 position, V3 axis_x, V3 axis_y,
                                V3 axis_z);

/// Working memory of the top's polar mesh (about 660 KiB): its points and triangles.
struct SurfaceScratch {
  static constexpr int kMaxPoints = 16384;  ///< within 16-bit indices; rings are cut to fit
  static constexpr int kMaxTriangles = 2 * kMaxPoints;
  int loop[LiquidClipScratch::kMaxCuts];  ///< the loop's cut points in order
  V3 position[kMaxPoints];
  V3 normal[kMaxPoints];
  int spoke[kMaxPoints];  ///< which of the loop's points each ring point lies towards
  uint16_t tri[kMaxTriangles][3];
};

/// The part of solid `s` (local frame) below the displaced surface dot(p, up) = level +
/// display_scale x height(world x, z of p), closed by the surface's mesh; `up` is world up
/// in container coordinates. Writes a triangle list like Liquid_Clip, the body first and
/// then the top (from `cap_first`). Without a field or its height function it gives exactly
/// Liquid_Clip's mesh.
LiquidClipInfo Liquid_ClipSurface(const LiquidSolid& s, V3 up, float level, const SurfaceParams& p,
                                  LiquidClipScratch* scratch, SurfaceScratch* surface,
                                  MeshVertex* out, uint32_t capacity);

}  // namespace shizuku
