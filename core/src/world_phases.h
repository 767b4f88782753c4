// The step's phases and what they share (private to core/src). World<R>::Step() lists the
// phases in the model's order of rules; each phase lives in a file of its own:
//
//   phase_tracks.cpp      tracks and input poses move the containers
//   phase_containers.cpp  up vector, outflow point F, V_m and the level; dipping
//   phase_scoop.cpp       a dipped container fills through its rim
//   phase_move.cpp        key particles and droplets fly (Verlet)
//   phase_emit.cpp        taps and over-full containers emit key particles
//   phase_convert.cpp     ring corners that reach a liquid or the ground convert (a/A rule)
//   phase_splash.cpp      first contacts splash; droplets land
//   phase_shed.cpp        streams that break up or thin throw droplets (with stream_shed)
//   phase_splash_groups.cpp  the same with `groups`: a splash as one group (splash_groups.h)
//   phase_split.cpp       stretched segments break up; the segments' topology
//   phase_vortex.cpp      stirring rods and dipped containers: waves, spin, the vortex
//   phase_waves.cpp       the surfaces' height fields: excitation, sub-steps, crest spills
//   phase_dyes.cpp        the dye grids: arrivals spread, the swirl, diffusion (with `color`)
//   conventional.cpp      the conventional model's own phases (emit, move, convert grains)
//
// Every change of a volume between two places (a tap, a container, a particle, a droplet,
// a grain, the ground) goes through Transfer(), so the ledger balances by construction.
#pragma once

#include <cstdint>

#include "shizuku/envelope.h"
#include "shizuku/hash.h"
#include "shizuku/world.h"

namespace shizuku {

/// Where liquid is, as the ledger sees it.
enum class PlaceKind : uint8_t {
  kNowhere,    ///< no place (a corner still in the air)
  kSupply,     ///< a tap's supply, outside the world: taking from it emits (index: emitter)
  kContainer,  ///< index: container
  kParticle,   ///< a key particle in flight (index: its slot in particles_)
  kDroplet,    ///< a splash droplet (index: its slot in droplets_)
  kGrain,      ///< a conventional particle (index: its slot in grains_)
  kGround,     ///< spilled: the ground, or far outside the scene
  kFlow,       ///< on its way between two parts of a concave container (index: container)
  kPart,       ///< one convex part of a concave container (index: container x kMaxParts + part)
};

struct Place {
  PlaceKind kind;
  uint16_t index;

  static constexpr Place Nowhere() { return {PlaceKind::kNowhere, 0}; }
  static constexpr Place Ground() { return {PlaceKind::kGround, 0}; }
  static constexpr Place Supply(int emitter) {
    return {PlaceKind::kSupply, static_cast<uint16_t>(emitter)};
  }
  static constexpr Place Container(int i) {
    return {PlaceKind::kContainer, static_cast<uint16_t>(i)};
  }
  static constexpr Place Particle(uint16_t slot) { return {PlaceKind::kParticle, slot}; }
  static constexpr Place Droplet(uint16_t slot) { return {PlaceKind::kDroplet, slot}; }
  static constexpr Place Grain(uint16_t slot) { return {PlaceKind::kGrain, slot}; }
  static constexpr Place Flow(int container) {
    return {PlaceKind::kFlow, static_cast<uint16_t>(container)};
  }
  static constexpr Place Part(int container, int part) {
    return {PlaceKind::kPart, static_cast<uint16_t>(container * kMaxParts + part)};
  }
  /// The container a place belongs to (a container, its flows or one of its parts), or -1.
  constexpr int OwnContainer() const {
    return kind == PlaceKind::kContainer || kind == PlaceKind::kFlow ? index
           : kind == PlaceKind::kPart                                ? index / kMaxParts
                                                                     : -1;
  }
  /// Where liquid from an emitter comes from: a tap's supply, or the container it pours from.
  static constexpr Place OfOrigin(int emitter, uint8_t origin) {
    return origin == kOriginTap ? Supply(emitter) : Container(Origin_Container(origin));
  }

  constexpr bool IsNowhere() const { return kind == PlaceKind::kNowhere; }
  constexpr bool IsContainer() const { return kind == PlaceKind::kContainer; }
};

/// Where and how fast liquid crosses into or out of a container (world, cm and cm/s):
/// Transfer's optional hint for the dye grids.
template <class R>
struct Crossing {
  Vec3<R> point;
  Vec3<R> velocity;
};

template <class R>
struct WorldPhases {
  using W = World<R>;

  // ---- The phases, in the order Step() calls them ----------------------------------------
  /// Containers take their pose for this step: a pending input pose, or their track.
  static void Tracks(W& w);  // phase_tracks.cpp
  /// Pose-dependent figures (up, F, V_m) and the levels, with dipping (eq. 2.8-2.11).
  static void Containers(W& w);  // phase_containers.cpp
  /// A dipped container below the outer surface fills through its rim.
  static void Scoop(W& w);  // phase_scoop.cpp
  /// Key particles and droplets fly one step (eq. 2.1).
  static void Move(W& w);  // phase_move.cpp
  /// Taps open for the step [t, t + dt) emit an exact share of their rate.
  static void EmitSources(W& w, int64_t script_time_us);  // phase_emit.cpp
  /// Over-full containers (V + U > V_m, eq. 2.12-2.14) pour the excess at F.
  static void EmitOverflow(W& w);  // phase_emit.cpp
  /// Ring corners of every segment that reached a liquid or the ground convert.
  static void Convert(W& w);  // phase_convert.cpp
  /// Splash droplets land by the same corner rule, never splashing again.
  static void LandDroplets(W& w);  // phase_splash.cpp
  /// With stream_shed: particles where a segment is about to break up or has thinned throw
  /// a share of their volume sideways as droplets (splashes along the stream).
  static void Shed(W& w);  // phase_shed.cpp
  /// Segments stretched past their capillary breakup time are cut.
  static void Split(W& w);  // phase_split.cpp
  /// Rods and dipped containers crossing a surface make waves and spin the vortex.
  static void Stir(W& w);  // phase_vortex.cpp
  /// The surfaces' height fields step; crests above a rim are marked to spill.
  static void Waves(W& w);  // phase_waves.cpp
  /// Concave containers: liquid runs between their parts (phase_flows.cpp, parts.h).
  static void Flows(W& w);
  /// The dye grids: what arrived spreads, the swirl turns them, they diffuse (with `color`).
  static void Dyes(W& w);  // phase_dyes.cpp
  /// With `chemistry`: the pH of every place whose composition changed (phase_chemistry.cpp).
  static void Chemistry(W& w);
  /// The conventional model: its particles fly with a random spread ...
  static void MoveGrains(W& w);  // conventional.cpp
  /// ... and convert whole when they reach a surface.
  static void ConvertGrains(W& w);  // conventional.cpp

  // ---- What the phases share -------------------------------------------------------------
  /// The one primitive that moves liquid: `ul` µL from one place to another. `at`, when
  /// given, is where (and how fast) the liquid leaves or enters a container: with `color` a
  /// container's dye grid gives or takes the dye there (null: the container's mean).
  static void Transfer(W& w, Place from, Place to, int64_t ul,
                       const Crossing<R>* at = nullptr);  // transfer.cpp
  /// Transfer's half: adds `ul` (negative: takes) to a place and its kind's ledger total.
  static void Credit(W& w, Place at, int64_t ul);  // transfer.cpp
  /// Transfer's dyes (with `color`): the amounts `ul` of the place's volume carries (in
  /// proportion, floor; all of them when it is all the volume) leave it for `to`.
  static void MoveDyes(W& w, Place from, Place to, int64_t ul, const Crossing<R>* at);
  /// Transfer's solutes (with `chemistry`): in proportion, rounded to nearest (all of them
  /// with the last µL); a tap's at its solution's concentration, the remainder carried.
  static void MoveSolutes(W& w, Place from, Place to, int64_t ul);
  /// The solutes' share of the world buffer, and their set-up (solutes.cpp).
  static size_t SoluteBytes(const SceneDesc& desc, const WorldCapacity& cap);
  static bool InitSolutes(W& w, const SceneDesc& desc);
  /// The dyes' share of the world buffer, and their set-up (dyes.cpp).
  static size_t DyeBytes(const SceneDesc& desc, const WorldCapacity& cap);
  static bool InitDyes(W& w, const SceneDesc& desc);
  /// The containers' dye grids (dye_field.cpp): set-up; liquid of `ul` µL carrying `moved`
  /// arriving at `at` (kept for the next update); and the amounts `ul` leaving at `at`
  /// carries (false: the grid sleeps or has no say, the container's mean applies).
  static bool InitDyeFields(W& w, const SceneDesc& desc);
  static void DyeArrive(W& w, int i, const Crossing<R>* at, int64_t ul, const int64_t* moved);
  static bool DyeDepart(W& w, int i, const Crossing<R>* at, int64_t ul, int64_t* moved);

  /// Concave containers' parts (parts.cpp): their share of the world buffer, their set-up
  /// with the liquid settled at the start, and their levels after liquid came or went (what
  /// arrived joins the last part, what left at the rim left the last part).
  static size_t PartsBytes(const SceneDesc& desc);
  static bool InitParts(W& w, const SceneDesc& desc);
  static void RefreshParts(W& w, int i);
  /// A container's level for its volume (and displacement) now: its parts' for a concave one.
  static void RefreshLevel(W& w, int i);

  /// The script's time: steps so far, wrapped by the loop period (phase_tracks.cpp).
  static int64_t ScriptTime(const W& w);
  /// A container's (or a rod's) pose from its track at the script's time (phase_tracks.cpp).
  template <class Body>
  static void UpdateTrack(const W& w, Body* c);

  /// Emits `volume_ul` from emitter `e` at `point` as key particles (phase_emit.cpp).
  static void Emit(W& w, int e, int64_t volume_ul, Vec3<R> point, Vec3<R> velocity, uint8_t origin);
  /// The same for the conventional model: equal grains of 1000 / N µL (conventional.cpp).
  static void EmitGrains(W& w, int e, int64_t volume_ul, Vec3<R> point, Vec3<R> velocity,
                         uint8_t origin);

  /// Where a corner is absorbed: a container, the ground, or nowhere (phase_convert.cpp).
  static Place TargetAt(const W& w, Vec3<R> corner, Vec3<R> previous, uint8_t origin,
                        uint8_t flags);
  /// Converts the corners of one ring; returns the place of its first contact if that
  /// happened now, else nowhere (phase_convert.cpp).
  static constexpr int kTestCorners = -1, kNoContainer = -2;
  /// What the caller knows of a ring's corners (phase_convert.cpp's NearOf, by HintFor), so that
  /// AbsorbCorners tests as few of them as it can; its results are the rule's exactly.
  struct NearGate;
  struct CornerHint {
    /// kTestCorners: nothing, every corner goes through TargetAt; kNoContainer: no container
    /// can take one (the ground's rule is left); else the one container that can: a corner
    /// inside its inner shape lands when it is at or below its liquid's surface.
    int container = kTestCorners;
    /// The ring may reach above the plane of that container's rim (`rim`) or below its inner
    /// bottom (`bottom`, at `bottom_y` cm in its frame): then a corner's height in its frame
    /// is looked at first, and within a margin of either TargetAt decides.
    bool rim = false, bottom = false;
    /// With `bottom`: a step ago the ring lay wholly inside the inner shape and the wall rule
    /// applies to it, so a corner now below the bottom has gone through it.
    bool was_inside = false;
    /// Every corner lands in that container now (the ring's frame is not needed): the whole
    /// ring lies inside its inner shape at or below its liquid's surface, or went through
    /// its bottom from inside with the rest under the surface.
    bool all_in = false;
    /// That container is the only one near, and its walls are too: each corner is tested
    /// against its gate first (`gate`: upright, a box or two-point profile), and only where
    /// it cannot tell goes through TargetAt; `may_wall`: the wall rule applies to it.
    bool test_one = false, may_wall = false;
    const NearGate* gate = nullptr;
    R bottom_y{};
  };
  /// A landing's one wave impact a step into each container it lands in (Impact): the
  /// container it is into, and the µL moved there so far.
  struct StepImpact {
    int container = -1;
    int64_t ul = 0;
    void Flush(W& w, Vec3<R> point, Vec3<R> velocity) {
      if (ul > 0) Impact(w, container, point, velocity, ul);
      ul = 0;
    }
  };
  /// The corners in `mask` of particle p (at `self`) land in `target`, the particle's entry
  /// volume set: their exact a/A shares move there in one Transfer (crossing `at`, eq. 3.3),
  /// and what they moved into a container joins `impact` (flushed when the container
  /// changes). Both AbsorbCorners and a splash group's landing (LandGroups) take corners so.
  static void LandCorners(W& w, Place self, KeyParticle<R>* p, uint16_t mask, Place target,
                          const Crossing<R>& at, Vec3<R> velocity, StepImpact* impact);
  /// What particle (or droplet) p's ring of `radius` can do this step: false when no corner
  /// of it can land (nothing to test); else *hint for AbsorbCorners (phase_convert.cpp).
  /// One container's constants for HintFor, taken once a phase: its pose, level and shape do
  /// not change while liquid lands (Transfer changes volumes, the Containers phase levels).
  struct NearGate {
    Vec3<R> centre;     ///< cm, world
    R sphere;           ///< cm, its enclosing sphere's radius
    R rim;              ///< cm, the rim's plane above C in its frame
    R liquid_top;       ///< cm, world height of its liquid's surface
    R bottom_y, top_y;  ///< cm, its inner bottom and top in its frame
    R side_x, side_z;   ///< cm: a box's inner half extents; a revolution shape's widest radius
    R y0, r0, slope;    ///< two-point profile: r(y) = r0 + slope (y - y0), y in [bottom, top]
    uint8_t form;       ///< kGateBox, kGateTwoPoint or kGateProfile
    bool upright;
    bool rim_at_top;  ///< the inner top is the rim's plane: no gap between them
    bool quiet;       ///< upright, rim_at_top, a box or two-point profile: HintFor's shortcut
  };
  static constexpr uint8_t kGateBox = 0, kGateTwoPoint = 1, kGateProfile = 2;
  struct NearGates {
    NearGate at[kMaxContainers];
  };
  /// The gates of every container of w, for HintFor (phase_convert.cpp).
  static void GatesFor(const W& w, NearGates* gates);
  static bool HintFor(W& w, const NearGates& gates, KeyParticle<R>* p, R radius, CornerHint* hint);
  static Place AbsorbCorners(W& w, Place self, const EnvelopeRing<R>& ring, bool first_of_segment,
                             const CornerHint& hint = CornerHint{});
  /// A vector from a container's centre in its own frame, R^T d: d itself, exactly, for an
  /// upright container (its rotation the identity: the same bits as the product).
  static Vec3<R> ToFrame(const ContainerState<R>& c, Vec3<R> d) {
    return c.upright ? d : c.rotation.TransposeMul(d);
  }
  /// Whether a point lies inside the world's bounds (liquid outside them is spilled).
  static bool InBounds(const W& w, Vec3<R> p);
  /// The height of the surface of a place a particle landed in, cm.
  static R SurfaceHeight(const W& w, Place target);

  /// Rebuilds container `i`'s grid for its present tilt and level (phase_waves.cpp).
  static void RefreshSurface(W& w, int i);
  /// The same when only the level of an upright straight-walled container moved: its depth
  /// and its faces' Courant numbers (phase_waves.cpp).
  static void RefreshDepth(W& w, int i);
  /// Liquid of `ul` µL landing in container `i` at `point` with `velocity` excites its
  /// surface (with `waves`; phase_waves.cpp). No volume moves: Transfer does that.
  static void Impact(W& w, int i, Vec3<R> point, Vec3<R> velocity, int64_t ul);

  /// A particle landing with enough volume throws droplets (phase_splash.cpp).
  static void Splash(W& w, uint16_t slot, Place target, bool first_of_segment);
  /// What a landing particle's splash is (MODEL.md §10, eq. 3.4-3.5), per droplet or as a
  /// group alike: n droplets holding `total` µL in all, placed in an elliptic cylinder of
  /// radii long_r along e1 (horizontal, unit) and short_r across it, `height` tall, standing
  /// on `impact`, launched at their offset times `rate` (1/s).
  struct SplashShape {
    int32_t total, n;
    R long_r, short_r, height, rate;
    Vec3<R> e1, impact;
  };
  /// False when particle `slot` landing on `target` does not splash.
  static bool SplashShapeOf(const W& w, uint16_t slot, Place target, bool first_of_segment,
                            SplashShape* out);
  /// A droplet of `ul` µL out of key particle `slot`, at `position` with `velocity` (cm/s),
  /// through Transfer; false (counted: droplet_pool_full) when the pool is full. Splash and
  /// Shed both make their droplets with it.
  static bool MakeDroplet(W& w, uint16_t slot, Vec3<R> position, Vec3<R> velocity, int32_t ul,
                          uint8_t flags) {
    const Handle h = w.droplets_.Create();
    if (h.IsNull()) {
      ++w.degrade_.droplet_pool_full;  // the rest stays in the particle
      return false;
    }
    KeyParticle<R>& d = *w.droplets_.Get(h);
    d.position = position;
    d.previous = d.position - velocity * w.dt_ + w.gdt2_ * Lit<R>(0.5);
    d.flags = static_cast<uint8_t>(flags | kParticleDroplet);
    Transfer(w, Place::Particle(slot), Place::Droplet(h.slot()), ul);
    ++w.droplets_created_;
    return true;
  }
  /// Throws the stream_shed share of particle `slot`'s volume off as droplets from `at`
  /// across the stream, its tube radius there `radius` (phase_shed.cpp).
  static void ShedParticle(W& w, uint16_t slot, Vec3<R> at, R radius);
  /// S capillary breakup times of the stream between particle `s` and its newer neighbour
  /// `next`, s: Split cuts there once the younger one's age exceeds it (Shed sheds there).
  static R BreakupTime(const W& w, uint16_t s, uint16_t next) {
    return BreakupTimeOf(w, w.TubeRadius(s), w.TubeRadius(next));
  }
  /// The same from the two particles' tube radii.
  static R BreakupTimeOf(const W& w, R radius_s, R radius_next) {
    const R radius = (radius_s + radius_next) / 2;
    const R breakup = w.params_.capillary_constant * radius * Sqrt(radius);
    return w.params_.split_ratio * breakup;
  }

  // ---- Splash groups (phase_splash_groups.cpp, splash_groups.h; with `groups`) -----------
  /// The group records' share of the world buffer, and their set-up.
  static size_t GroupBytes(const WorldCapacity& cap);
  static bool InitGroups(W& w);
  /// Splash's way with ModelParams::splash_groups: one group holding the splash's volume.
  static void SplashAsGroup(W& w, uint16_t slot, Place target, bool first_of_segment);
  /// LandDroplets' way with it: each group lands by the corners of its spread's ring.
  static void LandGroups(W& w);
  /// The group records of the live groups, into the state hash.
  static void HashGroups(const W& w, Hasher* h);

  /// Removes a particle whose volume is all gone (phase_split.cpp).
  static void RemoveParticle(W& w, uint16_t slot);
  /// Cuts a segment after particle `slot`; false when it could not (phase_split.cpp).
  static bool CutAfter(W& w, uint16_t seg_slot, uint16_t slot);

  // ---- The random generator (xorshift32: small, fast, the same on every machine) ---------
  static uint32_t NextRandom(W& w) {
    uint32_t x = w.rng_state_;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    w.rng_state_ = x;
    return x;
  }
  /// [0, 1) in 2^-24 steps.
  static R RandomUnit(W& w) { return FromRatio<R>(NextRandom(w) >> 8, 1 << 24); }
  /// [-1, 1) in 2^-23 steps.
  static R RandomSigned(W& w) {
    return FromRatio<R>(static_cast<int64_t>(NextRandom(w) >> 8) - (1 << 23), 1 << 23);
  }
};

// ---- Conversions shared by the phases ----------------------------------------------------

/// mL (cm^3) as R to whole µL, rounded to nearest; negative gives 0.
template <class R>
int64_t ToMicrolitres(R ml) {
  const double v = ToDouble(ml) * 1000.0;
  return v <= 0 ? 0 : static_cast<int64_t>(v + 0.5);
}
template <>
inline int64_t ToMicrolitres<Fixed>(Fixed ml) {
  const int64_t raw = ml.raw();
  return raw <= 0 ? 0 : (raw * 1000 + 32768) >> 16;  // exact integer rounding
}

/// µL as mL (cm^3) in R.
template <class R>
R FromMicrolitres(int64_t ul) {
  return FromRatio<R>(ul, 1000);
}

/// A scene vector of exact integers (x 10^6) in R.
template <class R>
Vec3<R> Vec3FromE6(const int64_t e6[3]) {
  return {FromE6<R>(e6[0]), FromE6<R>(e6[1]), FromE6<R>(e6[2])};
}

/// Sets a container's (or a rod's) pose and rotation from exact integers: cm and degrees
/// x 10^6.
template <class Body>
void SetPose(Body* c, const int64_t pos_e6[3], const int64_t deg_e6[3]) {
  using R = decltype(c->pose.position.x);
  c->pose.position = Vec3FromE6<R>(pos_e6);
  c->pose.theta = Angle_FromDegreesE6(deg_e6[0]);
  c->pose.phi = Angle_FromDegreesE6(deg_e6[1]);
  c->pose.psi = Angle_FromDegreesE6(deg_e6[2]);
  c->rotation = Mat3_FromTilt<R>(c->pose.theta, c->pose.phi, c->pose.psi);
}

/// Microseconds of a scene time (seconds x 10^6 is already microseconds).
constexpr int64_t ToMicros(Dec seconds) {
  return seconds.e6;
}

constexpr double kPi = 3.14159265358979323846;

/// a - b, a * k, a / k and a + b for vectors, saturating in Q16.16 (plain for float and
/// double).
template <class R>
Vec3<R> SatSub(Vec3<R> a, Vec3<R> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <>
inline Vec3<Fixed> SatSub<Fixed>(Vec3<Fixed> a, Vec3<Fixed> b) {
  return {Fixed_SatSub(a.x, b.x), Fixed_SatSub(a.y, b.y), Fixed_SatSub(a.z, b.z)};
}
template <class R>
Vec3<R> SatScale(Vec3<R> a, R k) {
  return {SatMul(a.x, k), SatMul(a.y, k), SatMul(a.z, k)};
}
template <class R>
Vec3<R> SatDiv(Vec3<R> a, R k) {
  return {a.x / k, a.y / k, a.z / k};
}
template <>
inline Vec3<Fixed> SatDiv<Fixed>(Vec3<Fixed> a, Fixed k) {
  return {Fixed_SatDiv(a.x, k), Fixed_SatDiv(a.y, k), Fixed_SatDiv(a.z, k)};
}
template <class R>
Vec3<R> SatAdd(Vec3<R> a, Vec3<R> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <>
inline Vec3<Fixed> SatAdd<Fixed>(Vec3<Fixed> a, Vec3<Fixed> b) {
  return {Fixed_SatAdd(a.x, b.x), Fixed_SatAdd(a.y, b.y), Fixed_SatAdd(a.z, b.z)};
}
// Liquid in flight moves at most `max_step` a step on each axis: the world's speed limit
// (kMaxSpeedCmS) is its terminal velocity, the same in every scalar type.
template <class R>
Vec3<R> LimitStep(Vec3<R> d, R max_step) {
  return {Clamp(d.x, -max_step, max_step), Clamp(d.y, -max_step, max_step),
          Clamp(d.z, -max_step, max_step)};
}

/// A velocity within the world's speed limit, each component within +-kMaxSpeedCmS.
template <class R>
Vec3<R> LimitSpeed(Vec3<R> v) {
  const R m = FromInt<R>(kMaxSpeedCmS);
  return {Clamp(v.x, -m, m), Clamp(v.y, -m, m), Clamp(v.z, -m, m)};
}

/// Explicit instantiation of a WorldPhases member for the three scalar types.
#define SHIZUKU_FOR_EACH_REAL(X) X(Fixed) X(float) X(double)

}  // namespace shizuku
