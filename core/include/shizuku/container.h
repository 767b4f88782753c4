// Container geometry (MODEL.md §3): level h, volume v, outflow point F, maximum volume V_m
// and outer volume v⁺ of the four shapes of a scene (cylinder, frustum, box, profile).
//
// Frame: container-local, origin at C (the midpoint of the inner axis, from the inside of
// the bottom to the rim; a box: the centre of its inner space); +y is the container's axis,
// the inner bottom at y = -height/2 and the rim at y = +height/2. Every function takes u,
// the world's up direction in these local coordinates (u = Rᵀ (0, 1, 0) for the rotation R
// of Mat3_FromTilt; Container_Up computes it). A local point p is dot(p, u) above C.
// u need not be exactly unit length: the functions use the plane dot(p, u) = H as given.
//
// A solid of revolution's level depends only on the tilt (u.y; the heading ψ only turns F
// about the axis). For a box u also carries ψ: a box's level does depend on its heading.
//
// Method (the measured errors and costs: ContainerAccuracy.PrintTable, docs/accuracy.md):
//  - Solids of revolution are stacks of frustums (a cylinder or a frustum is one, a profile
//    up to kMaxProfilePoints - 1). Along a frustum's axis the plane leaves a part entirely
//    below it (exact: π ∫ r² dy), a part entirely above it (nothing) and a part whose slices
//    perpendicular to the axis are discs cut by a chord (circular segments r² a(x), a(x) =
//    φ - sin φ cos φ with x = -cos φ the chord's position). For a cylinder that part is
//    exact: x is linear along the axis and ∫ a dx is elementary; when x hardly changes
//    (tilts near 90°, cuts near the disc's edge) the same integral is taken by a
//    Gauss-Legendre rule in φ instead, where the integrand a(φ) sin φ is an entire function
//    (no cancellation). For a cone frustum, Gauss-Legendre in φ through the substitution
//    that makes x linear between the part's ends: it removes the (y - y*)^(3/2) behaviour
//    where the chord leaves the disc, at the part's ends or just beyond them. Every slice
//    costs one acos; ContainerShape::nodes (2..8, default 6) is the rule's size, the
//    quality knob. Cone frustums are the only approximate part (a few 1e-6 of the volume at 6
//    nodes, about 1e-8 at 8); cylinders and boxes are exact up to rounding.
//  - A box is exact: the fraction of a box below a plane is the distribution function of a
//    sum of three uniform variables, a piecewise cubic, evaluated without any division by a
//    small width (Simpson's rule is exact on each quadratic piece).
//  - Container_Level inverts v by Newton's method with the section area dv/dH as the slope,
//    kept inside a bracket that always holds the root (bisection when a step would leave
//    it). It starts from the exact level of a surface that cuts only the side walls, and
//    in the convex foot of v (a nearly empty tilted container, v ~ depth^2.5) steps on
//    sqrt(v). 3 to 6 volume evaluations, V_m's included; Container_LevelFrom with the
//    previous level as the guess and V_m known needs about half that.
//  - Fixed (Q16.16): every product of three lengths is formed with one rounding in 64 bits
//    (no intermediate overflow for any scene-valid container: up to 200 cm, and up to 30 L
//    in its own unit, ContainerShape::scale, which a container of up to 2000 L has), small
//    circular segments use their series so that a nearly empty container keeps its relative
//    precision, and the outer shape of a thick-walled container is computed at a coarser
//    length scale (its volume saturates at 32767 mL). Fixed results are bit-identical on
//    every machine. The level resolves about 0.6 µm; below 1 µL (which the engine never
//    holds) the volume's own resolution, 0.015 µL, dominates.
//
// Concave profiles (a flask): v is the volume of the whole inner space below H, clamped to
// V_m, and V_m the volume below the plane through F, as for convex shapes. Really, liquid is
// held up to the lowest point over which it can reach the rim: tipped so far that a shoulder
// rises between the body and the neck (a flask turned past about 90°), the body keeps liquid
// above F's height, more than V_m; and the parts of the space below H need not be connected,
// so one level for all of them is an idealisation (MODEL.md §5 splits such vessels into
// convex parts).
#pragma once

#include <cstdint>

#include "shizuku/real.h"
#include "shizuku/scene.h"
#include "shizuku/vec.h"

namespace shizuku {

constexpr int kContainerMinNodes = 2;
constexpr int kContainerMaxNodes = 8;
constexpr int kContainerDefaultNodes = 6;  ///< Gauss nodes per cut frustum (quality knob)

/// A solid of revolution as a stack of frustums: radius r[i] at height y[i] (local), the
/// radius varying linearly between consecutive points; y strictly increasing.
template <class R>
struct ContainerProfile {
  int count;                        ///< points, 2..kMaxProfilePoints + 1
  R y[kMaxProfilePoints + 1];       ///< cm, local height of each point (scaled, see shift)
  R r[kMaxProfilePoints + 1];       ///< cm, radius there (scaled, see shift)
  R volume[kMaxProfilePoints + 1];  ///< mL, upright volume below each point (inner only)
  int shift;                        ///< lengths are stored divided by 2^shift (0 unless huge)
};

/// The largest capacity a container's own unit keeps, mL per unit^3: a container holding
/// more than this (30 L) measures itself in a coarser unit (ContainerShape::scale).
constexpr double kContainerMaxUnitVolume = 30000.0;

/// The geometry of one container, built once by ContainerShape_FromDesc. POD, no heap.
///
/// Units: every length the container functions take or return (levels H, points, F, the
/// fields below) is in the container's own unit of 2^scale cm, and every volume in that
/// unit cubed, 8^scale mL. scale is 0 (cm and mL) for any container up to 30 L, and grows
/// by one for each factor of 8 above it (a 1000 L tank has scale 2: 4 cm, 64 mL), so that
/// Q16.16 holds every volume the functions form. Container_ToCm, Container_FromCm,
/// Container_ToMicrolitres and Container_FromMicrolitres convert.
template <class R>
struct ContainerShape {
  int scale;                  ///< lengths in 2^scale cm, volumes in 8^scale mL
  Shape shape;                ///< cylinder, frustum, box or profile
  int nodes;                  ///< Gauss nodes per cut frustum, 2..8 (default 6): quality
  R wall;                     ///< cm, wall and bottom thickness
  R half_height;              ///< cm, rim height above C (half the inner height)
  R capacity;                 ///< mL, inner volume when upright
  ContainerProfile<R> inner;  ///< revolution shapes: the inner space (liquid)
  ContainerProfile<R> outer;  ///< revolution shapes: inner radii + wall, bottom below by wall
  Vec3<R> half;               ///< box: cm, inner half extents (x, y, z)
  Vec3<R> outer_half;         ///< box: cm, outer half extents (scaled, see outer_shift)
  R outer_centre_y;           ///< box: cm, local y of the outer box's centre (-wall/2, scaled)
  int outer_shift;            ///< box: outer lengths stored divided by 2^outer_shift
};

/// A length of the container's unit in cm, and back.
/// x^2 + z^2 <= r^2, without a square root: exact in Q16.16 (the raw squares in 64 bits).
template <class R>
bool Container_WithinRadius(R x, R z, R r) {
  return !(x * x + z * z > r * r);
}
template <>
inline bool Container_WithinRadius<Fixed>(Fixed x, Fixed z, Fixed r) {
  const int64_t a = x.raw(), b = z.raw(), c = r.raw();
  return a * a + b * b <= c * c;
}

template <class R>
R Container_ToCm(const ContainerShape<R>& shape, R length) {
  return shape.scale == 0 ? length : length * FromInt<R>(int64_t{1} << shape.scale);
}
template <class R>
R Container_FromCm(const ContainerShape<R>& shape, R cm) {
  return shape.scale == 0 ? cm : cm / FromInt<R>(int64_t{1} << shape.scale);
}
template <class R>
Vec3<R> Container_ToCm(const ContainerShape<R>& shape, Vec3<R> p) {
  return {Container_ToCm(shape, p.x), Container_ToCm(shape, p.y), Container_ToCm(shape, p.z)};
}
template <class R>
Vec3<R> Container_FromCm(const ContainerShape<R>& shape, Vec3<R> p) {
  return {Container_FromCm(shape, p.x), Container_FromCm(shape, p.y), Container_FromCm(shape, p.z)};
}
/// A volume of the container's unit in whole µL (rounded; negative gives 0), and µL in it.
template <class R>
int64_t Container_ToMicrolitres(const ContainerShape<R>& shape, R volume);
template <class R>
R Container_FromMicrolitres(const ContainerShape<R>& shape, int64_t ul);

/// The shape of a parsed container (units of the scene: cm). Radii, heights and the wall are
/// taken as given (ContainerDesc is validated by Scene_Parse).
template <class R>
ContainerShape<R> ContainerShape_FromDesc(const ContainerDesc& desc);

/// The world's up direction in container coordinates for a container rotation (local to
/// world): u = rotationᵀ (0, 1, 0).
template <class R>
constexpr Vec3<R> Container_Up(const Mat3<R>& rotation) {
  return {rotation.c0.y, rotation.c1.y, rotation.c2.y};
}

/// v: mL of the inner space below the plane dot(p, u) = H (cm above C), clamped to V_m:
/// 0 below the container, V_m from the outflow point's height up.
template <class R>
R Container_Volume(const ContainerShape<R>& shape, Vec3<R> u, R H);

/// h: the level (cm above C) at which the container holds V mL, the inverse of
/// Container_Volume on [0, V_m]. V <= 0 gives the lowest point of the inner space, V >= V_m
/// the height of the outflow point F.
template <class R>
R Container_Level(const ContainerShape<R>& shape, Vec3<R> u, R V);

/// Container_Level with what a caller stepping a container already has: max_volume must be
/// Container_MaxVolume(shape, u) (this saves one of the 3 to 6 volume evaluations), and
/// guess a level near the answer, such as the previous step's (Newton's method then usually
/// needs one or two evaluations). A guess outside the container (Huge<R>()) means none.
template <class R>
R Container_LevelFrom(const ContainerShape<R>& shape, Vec3<R> u, R V, R max_volume, R guess);

/// F: the lowest point of the rim, local coordinates (cm). Circular rim: the rim point in the
/// direction of steepest descent; box: the lowest rim corner (the middle of the lowest rim
/// edge when u has an exactly zero x or z component). Exactly upright, every rim point is
/// lowest: the one towards +x.
template <class R>
Vec3<R> Container_Outflow(const ContainerShape<R>& shape, Vec3<R> u);

/// V_m: mL of the inner space below the plane through F (0 from about 90° of tilt on for a
/// cylinder, and always when upside down).
template <class R>
R Container_MaxVolume(const ContainerShape<R>& shape, Vec3<R> u);

/// v⁺: mL of the container including its walls below dot(p, u) = H: the displacement of
/// the container dipped to that depth. Not clamped by V_m. Saturates at the largest value of
/// R (Fixed: 32767 mL).
template <class R>
R Container_OuterVolume(const ContainerShape<R>& shape, Vec3<R> u, R H);

/// The height (cm above C) of the lowest point of the inner space: the level when empty.
template <class R>
R Container_BottomHeight(const ContainerShape<R>& shape, Vec3<R> u);

/// The inner volume below H with no clamp: the shape as a closed solid, its opening shut by
/// a disc (a convex part of a concave container, whose openings are its neighbours').
/// `area`, when given, receives the section's area at H (dv/dH).
template <class R>
R Container_ClosedVolume(const ContainerShape<R>& shape, Vec3<R> u, R H, R* area = nullptr);

/// The inverse of Container_ClosedVolume on [0, capacity], by the same safeguarded Newton
/// iteration as Container_LevelFrom (guess: a level near the answer, or Huge<R>()).
template <class R>
R Container_ClosedLevel(const ContainerShape<R>& shape, Vec3<R> u, R V, R guess);

/// True when the local point p (cm) is in the inner space (closed: the wall's inner surface,
/// the bottom and the opening's plane count as inside).
template <class R>
bool Container_Contains(const ContainerShape<R>& shape, Vec3<R> p);

}  // namespace shizuku
