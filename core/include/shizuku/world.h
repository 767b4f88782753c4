// The world: containers, sources and the ground of one scene, stepped at a fixed rate.
//
// Memory: the World object itself is small (sizeof(World<R>)); everything whose size
// depends on the scene lives in one caller-provided buffer, sized by World_BufferBytes(), so
// a scene pays only for what it names. memory_bytes() is the total. No heap, ever.
//
// Time is kept as an integer step count, so a run of any length has no rounding drift, and
// track times are integer microseconds.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shizuku/angle.h"
#include "shizuku/chemistry.h"
#include "shizuku/container.h"
#include "shizuku/dye_field.h"
#include "shizuku/dyes.h"
#include "shizuku/particles.h"
#include "shizuku/parts.h"
#include "shizuku/pool.h"
#include "shizuku/scene.h"
#include "shizuku/vec.h"
#include "shizuku/waves.h"

/// World<R>::SetContainerPose exists (for platform code that predates it).
#define SHIZUKU_HAVE_SET_POSE 1
/// World<R>::dye_field exists.
#define SHIZUKU_HAVE_DYE_FIELD 1

namespace shizuku {

#define SHIZUKU_WORLD_ERRORS(X)                                          \
  X(kOk, "ok")                                                           \
  X(kBufferTooSmall, "the world buffer is smaller than the scene needs") \
  X(kBadScene, "the scene description is inconsistent (parse it with Scene_Parse)")

enum class WorldError : uint8_t {
#define SHIZUKU_X(code, text) code,
  SHIZUKU_WORLD_ERRORS(SHIZUKU_X)
#undef SHIZUKU_X
};
const char* WorldError_Text(WorldError e);

/// How far beyond the scene's box (its containers, sources, tracks and ground) liquid may
/// fly before it counts as spilled, cm; the bounds never reach past +-kWorldLimitCm.
constexpr int kBoundsMarginCm = 1000;
/// How far input may carry a movable container from the origin, cm per axis (an input log's
/// limit); the bounds hold that far too.
constexpr int kMaxInputCm = 10000;
/// The most liquid one key particle holds, µL (1000 L): more waits in its container or tap.
constexpr int32_t kMaxParticleUl = 1000000000;
constexpr int kWorldLimitCm = 16000;

/// ContainerState::dipped_into of a container not dipped into another.
constexpr int8_t kNotDipped = -1;

/// One pose of a container: centre C and orientation (CONTRACT.md angles).
template <class R>
struct Pose {
  Vec3<R> position;  ///< cm, world
  Angle theta, phi, psi;
};

/// A key of a container's track, kept as the scene's exact integers: poses between keys are
/// interpolated in integer arithmetic, so every scalar type sees the same motion.
struct TrackKeyState {
  int64_t t_us;       ///< microseconds from the start
  int64_t pos_e6[3];  ///< cm x 10^6
  int64_t deg_e6[3];  ///< theta, phi, psi in degrees x 10^6 (not wrapped: 0 -> 270 turns 270)
};

/// ContainerState::kept: up_local, outflow_local, V_m and `upright` are those of `rotation`
/// (taken again only when it turns).
constexpr uint8_t kContainerFigures = 1;
/// ContainerState::kept: `level` is what the level rule gives from it for the present volume,
/// displacement and tilt (the rule would return it unchanged); any change of those clears it.
constexpr uint8_t kContainerLevelSettled = 2;

template <class R>
struct ContainerState {
  char name[kNameCapacity];
  Shape shape;
  ContainerShape<R> geometry;  ///< inner and outer shape (container.h)
  R sphere_radius;             ///< cm, radius of the enclosing sphere about C (inner + wall)
  R opening_radius;            ///< cm, inner radius of the rim (box: half the smaller side)
  R half_height;               ///< cm, rim height above C along the container's axis
  Pose<R> pose;
  Mat3<R> rotation;           ///< local to world
  Mat3<R> previous_rotation;  ///< at the previous step (rim velocity)
  int64_t volume_ul;          ///< liquid inside, µL
  int64_t displaced_ul;       ///< U: volume displaced by containers dipped into it, µL
  int64_t max_volume_ul;      ///< V_m at the present tilt, µL
  R max_volume;               ///< V_m at the present tilt, in the container's unit (8^scale mL)
  R level;                    ///< H: resting level above C for volume + displaced, cm
  Vec3<R> up_local;           ///< world up in container coordinates
  Vec3<R> outflow_local;      ///< F relative to C, container coordinates
  Vec3<R> outflow_world;      ///< F in the world, cm
  Vec3<R> velocity;           ///< cm/s, from the track
  int8_t dipped_into;         ///< index of the container it is dipped into, or kNotDipped
  bool upright;               ///< rotation is exactly the identity (the Containers phase)
  bool input_driven;          ///< its pose comes from input (SetContainerPose), not the track
  bool pose_pending;          ///< a pose from input waits for the next step
  bool movable;
  /// What the Containers phase may keep from the last step (kContainerFigures,
  /// kContainerLevelSettled); 0 until it first has taken them.
  uint8_t kept;
  uint16_t track_count;
  Pose<R> pending;             ///< the pose from input that waits (pose_pending)
  const TrackKeyState* track;  ///< into the world buffer; nullptr: no track
  WaveField<R>* surface;       ///< into the world buffer, with `waves` or `vortex`; else null
  DyeField<R>* dye_field;      ///< into the world buffer, with `color` and a dye; else null
  /// A concave profile's convex parts and the flows between them (parts.h), in the world
  /// buffer; null for a convex container. volume_ul is then the sum of its parts' liquid.
  ContainerParts<R>* parts;
  int64_t flow_ul;  ///< µL moving between its parts (with `flows`): the ledger's `flows`
};

/// A stirring rod (`[rod NAME]`): a solid cylinder of `radius` and `length` along its local
/// +y axis about its centre. It stirs (vortex) and makes waves where it passes through a
/// liquid's surface; it holds and displaces no liquid, and falling liquid passes it.
template <class R>
struct RodState {
  char name[kNameCapacity];
  R radius, length;  ///< cm
  Pose<R> pose;
  Mat3<R> rotation;  ///< local to world
  Mat3<R> previous_rotation;
  Vec3<R> velocity;          ///< cm/s, of its centre
  int8_t in_container;       ///< the container whose liquid's surface it crosses, or kNotDipped
  Vec3<R> at_surface;        ///< where its axis crosses that surface (world, cm)
  Vec3<R> surface_velocity;  ///< cm/s, that point's horizontal velocity
  R immersed;                ///< cm, its length below that surface (vertical)
  bool input_driven;
  bool pose_pending;
  Pose<R> pending;
  const TrackKeyState* track;
  uint16_t track_count;
  bool movable;
};

template <class R>
struct SourceState {
  char name[kNameCapacity];
  Vec3<R> position;          ///< cm, outflow point
  Vec3<R> velocity;          ///< cm/s
  int64_t rate_ul_s;         ///< µL per second while open
  const OpenInterval* open;  ///< into the world buffer (seconds as Dec)
  uint16_t open_count;
  bool has_open;    ///< false: opened and closed by input only
  bool input_open;  ///< state set by input (used when !has_open)
  bool is_open;     ///< state during the last step
};

/// Volumes by place, µL; `error` = initial + emitted - everything else (must be 0).
struct VolumeLedger {
  int64_t initial_ul;
  int64_t emitted_ul;
  int64_t containers_ul;
  int64_t flows_ul;
  int64_t falling_ul;
  int64_t droplets_ul;
  int64_t ground_ul;
  int64_t error_ul;
};

/// Counters of graceful degradation (MODEL.md §6): each is an event that kept all liquid.
struct DegradeCounters {
  uint32_t particle_pool_full;
  uint32_t segment_pool_full;
  uint32_t droplet_pool_full;
};

/// The model's tuning constants (MODEL.md §6-8); defaults in World_DefaultParams().
template <class R>
struct ModelParams {
  R key_distance;           ///< D, cm: a source's newest particle absorbs outflow while this close
  R split_ratio;            ///< S: a segment is cut where s = age / capillary time exceeds it
  R capillary_constant;     ///< s/cm^1.5: breakup time of a stream of radius r is this * r^1.5
  int corners;              ///< A: polygon corners per envelope ring, 3..16
  R spill_speed;            ///< cm/s along the rim's downhill direction for container outflow
  R inflow_coefficient;     ///< fraction of the rim area that scooping inflow passes through
  R min_radius;             ///< cm, smallest tube radius
  int32_t splash_small_ul;  ///< M_small: a segment's first landing particle splashes above it
  int32_t splash_big_ul;    ///< M_big: the particles after it splash above this
  int32_t droplet_ul;       ///< w: volume of one droplet
  R splash_j;               ///< s: j per cube root of the particle's mL (cylinder size / speed)
  R splash_first_factor;    ///< j is this much larger for a segment's first impact
  R splash_liquid_factor;   ///< j is this much larger on liquid than on the ground
  /// Splashes along the stream (with `splash`; `[scene] stream_shed`): the fraction of a key
  /// particle's volume thrown off as droplets, once, where its stream breaks up (Split's cut)
  /// or thins (stretched past shed_stretch). 0 (the default) is off: the phase does not run.
  R stream_shed;
  R shed_stretch;       ///< the tube between two neighbours necks once longer than this * radius
  R spread;             ///< cm: random spread R(t) of conventional particles per step
  int container_nodes;  ///< Gauss nodes per cut frustum of the container functions, 2..8
  // Surface waves and the vortex (waves.h), with `waves` or `vortex`.
  R wave_courant;   ///< the largest Courant number c dt / cell a sub-step may have (< 0.707)
  R wave_decay;     ///< s: waves' amplitude falls by 1/e in this time (damping)
  R impact_factor;  ///< fraction of a landing's momentum that makes waves
  R rod_drag;       ///< C_d of a stirring rod (a cylinder across a flow: about 1.2)
  R viscosity;      ///< cm^2/s: the liquid's kinematic viscosity (water 0.01): spin-down
  R core_time;      ///< s: the vortex's core radius follows the stirrer's orbit this fast
  /// Splashes (MODEL.md §10): 0, every droplet is a key particle (the default); 1, a splash
  /// is one group whose droplets are drawn about its control particle (thesis 3.5.1,
  /// splash_groups.h). Its records come with the scene's `groups` feature, which sets it
  /// to 1; without them it stays 0.
  uint8_t splash_groups;
  /// 1 (the default): a ring is told first from its centre and reach against each container
  /// (HintFor's hints), and only where that cannot tell are its corners tested one by one.
  /// 0: every ring near a surface through the whole corner rule, corner by corner; the
  /// results are the same to the bit (a test holds them so), only slower.
  uint8_t corner_hints;
};
template <class R>
ModelParams<R> World_DefaultParams();

/// Scene-derived capacities of the world's pools.
struct WorldCapacity {
  uint16_t particles;
  uint16_t segments;
  uint16_t droplets;  ///< 0 unless the scene lists `splash`
  uint16_t grains;    ///< 0 unless the scene uses the conventional model
  uint16_t groups;    ///< 1: every droplet slot has a splash-group record (`groups`), else 0
};
WorldCapacity World_DefaultCapacity(const SceneDesc& desc);

/// The step's phases, in the order World::Step runs them (world.cpp; a phase a scene does
/// not need is not run, and takes no time).
enum class StepPhase : uint8_t {
  kTracks,         ///< containers and rods take their pose
  kContainers,     ///< up, F, V_m and the level; dipping
  kScoop,          ///< a dipped container fills through its rim
  kMove,           ///< key particles and droplets fly
  kMoveGrains,     ///< conventional particles fly
  kEmitSources,    ///< taps emit
  kConvert,        ///< key particles' corners land, first contacts splash
  kLandDroplets,   ///< droplets (or splash groups) land
  kConvertGrains,  ///< conventional particles land
  kStir,           ///< rods and dipped containers stir the surfaces
  kWaves,          ///< the surfaces' height fields step
  kDyes,           ///< the dye grids
  kFlows,          ///< concave containers' inner flows
  kEmitOverflow,   ///< over-full containers pour
  kShed,           ///< the stream throws droplets
  kSplit,          ///< stretched segments break up
  kChemistry,      ///< the pH
  kCount
};
constexpr int kStepPhaseCount = static_cast<int>(StepPhase::kCount);

/// The phase's name, as the bench prints it ("move", "convert", ...).
const char* StepPhase_Name(StepPhase p);

/// Whether the phase is the falling liquid's own work (what is emitted, flies, lands,
/// splashes, sheds and splits: the key-particle or the conventional model), rather than the
/// containers' (poses, levels, scooping, stirring, waves, dyes, flows, the pH), which both
/// models share.
bool StepPhase_IsFalling(StepPhase p);

/// A caller's clock for World::Step: `now(context)` returns a monotonic count (ns, cycles:
/// the core does not care), and Step adds each phase's share to `ticks`. The core reads no
/// clock of its own; without a clock the step costs the same as before.
struct PhaseClock {
  uint64_t (*now)(void* context) = nullptr;
  void* context = nullptr;
  uint64_t ticks[kStepPhaseCount] = {};  ///< summed over the steps timed, per StepPhase
  uint64_t laps = 0;                     ///< readings taken (to subtract the clock's own cost)
};

template <class R>
struct EnvelopeRing;
template <class R>
struct WorldPhases;

template <class R>
class World {
 public:
  /// Bytes of buffer that Init needs for this scene (with the default capacities, or with
  /// `capacity` when given).
  static size_t BufferBytes(const SceneDesc& desc, const WorldCapacity* capacity = nullptr);

  /// Builds the world of `desc` inside `buffer` (which must outlive the world). Pool
  /// capacities are World_DefaultCapacity(desc) unless `capacity` is given (a capacity
  /// profile: smaller pools for a tighter memory budget, at the cost of degrading sooner).
  WorldError Init(const SceneDesc& desc, void* buffer, size_t bytes,
                  const WorldCapacity* capacity = nullptr);

  /// Advances one fixed step of 1/step_hz seconds; with `clock`, adds each phase's time to
  /// it (PhaseClock).
  void Step(PhaseClock* clock = nullptr);

  /// Sets the model constants (before the first Step; Init sets the defaults).
  void SetParams(const ModelParams<R>& p);
  const ModelParams<R>& params() const { return params_; }

  /// Replays the scene's script (tracks and open schedules) every `period_us` microseconds;
  /// 0 (the default) plays it once. The liquid's state carries on across repeats.
  void SetLoop(int64_t period_us) { loop_us_ = period_us > 0 ? period_us : 0; }

  /// Input control: the movable container `i` takes this pose at the start of the next step
  /// (its velocity comes from the move over that step) and its track, if any, no longer
  /// drives it. False, and nothing changes, for a container that is not movable.
  bool SetContainerPose(int i, Vec3<R> position, Angle theta, Angle phi, Angle psi);

  /// The same for a movable rod.
  bool SetRodPose(int i, Vec3<R> position, Angle theta, Angle phi, Angle psi);

  /// Opens or closes a source that has no `open` schedule (input control).
  void SetSourceOpen(int source, bool open);

  int64_t steps() const { return steps_; }
  int step_hz() const { return step_hz_; }
  /// Microseconds simulated so far (exact).
  int64_t time_us() const { return steps_ * 1000000 / step_hz_; }

  int container_count() const { return container_count_; }
  const ContainerState<R>& container(int i) const { return containers_[i]; }
  int source_count() const { return source_count_; }
  const SourceState<R>& source(int i) const { return sources_[i]; }
  int rod_count() const { return rod_count_; }
  const RodState<R>& rod(int i) const { return rods_[i]; }
  /// Container i's convex parts (parts.h), or nullptr for a convex container.
  const ContainerParts<R>* parts(int i) const { return containers_[i].parts; }
  /// Container i's surface waves (waves.h), or nullptr when the scene has neither `waves`
  /// nor `vortex`.
  const WaveField<R>* surface(int i) const { return containers_[i].surface; }
  uint32_t features() const { return features_; }

  const Pool<KeyParticle<R>>& particles() const { return particles_; }
  const Pool<Segment<R>>& segments() const { return segments_; }
  /// Splash droplets in flight (capacity 0 unless the scene lists `splash`).
  const Pool<KeyParticle<R>>& droplets() const { return droplets_; }
  int64_t droplets_created() const { return droplets_created_; }
  /// The splash group whose control particle is droplet `slot` (splash_groups.h), or
  /// nullptr for a plain droplet.
  const SplashGroup<R>* splash_group(uint16_t slot) const {
    return groups_ != nullptr && (droplets_.At(slot).flags & kParticleGroup) != 0 ? groups_ + slot
                                                                                  : nullptr;
  }
  /// The conventional model's particles (capacity 0 for the key-particle model).
  const Pool<Grain<R>>& grains() const { return grains_; }
  ModelKind model() const { return model_; }
  /// Radius of a droplet's ring (a double cone holding its volume), cm.
  R DropletRadius(uint16_t slot) const {
    // A pure function of the droplet's volume, kept per slot until the volume changes: a
    // droplet's volume changes only when it lands, and it is looked at every step.
    DropletRadiusCache& c = droplet_radius_[slot];
    const int32_t ul = droplets_.At(slot).volume_ul;
    if (c.ul != ul) FillDropletRadius(&c, ul);
    return c.radius < params_.min_radius ? params_.min_radius : c.radius;
  }
  /// The world position of an emitter's outflow point (taps first, then containers).
  Vec3<R> EmitterPoint(int emitter) const;
  /// Tube radius of a particle: r = sqrt(V / (pi l)), l half the distance to each
  /// neighbour plus a third of any end cone (MODEL.md §7; Envelope_TubeRadius), cm.
  R TubeRadius(uint16_t slot) const;
  /// Corner distance of its ring: the tube radius scaled so that the A-gon's area is pi r^2.
  R RingRadius(uint16_t slot) const { return TubeRadius(slot) * ring_scale_; }
  /// cos and sin of corner k's angle, 2 pi k / A.
  R ring_cos(int k) const { return ring_cos_[k]; }
  R ring_sin(int k) const { return ring_sin_[k]; }
  /// Ring corner distance over tube radius (the A-gon holds pi r^2).
  R ring_scale() const { return ring_scale_; }
  /// The box liquid may fly in (cm, world); what leaves it is spilled on the ground.
  Vec3<R> bounds_min() const { return bounds_min_; }
  Vec3<R> bounds_max() const { return bounds_max_; }
  /// µL that left the world's sources so far.
  int64_t emitted_ul() const { return emitted_ul_; }
  int64_t ground_ul() const { return ground_ul_; }

  VolumeLedger Ledger() const;
  /// The dyes (dyes.h) with `color`, else nullptr.
  const DyeState* dyes() const { return dyes_; }
  /// Where container i's dye is (dye_field.h), with `color` and a dye; else nullptr.
  const DyeField<R>* dye_field(int i) const { return containers_[i].dye_field; }
  /// Dye d's ledger (all zero without `color`); its error must be 0 at every step.
  DyeLedger DyeLedgerOf(int d) const;
  /// The solutes (chemistry.h) with `chemistry` and a species, else nullptr.
  const SoluteState<R>* solutes() const { return solutes_; }
  /// Species j's ledger (all zero without `chemistry`); its error must be 0 at every step.
  SoluteLedger SoluteLedgerOf(int j) const;
  /// The pH of container i's mean mixture (7 without `chemistry`).
  R ContainerPh(int i) const {
    return solutes_ != nullptr ? solutes_->container_ph[i] : FromInt<R>(7);
  }
  DegradeCounters degrade() const { return degrade_; }
  WorldCapacity capacity() const { return capacity_; }

  /// Hash of the whole simulation state (FNV-1a over every state value, in a fixed order).
  uint64_t StateHash() const;
  /// Bytes of memory this world occupies: the object plus the part of its buffer it uses.
  size_t memory_bytes() const { return sizeof(*this) + arena_.used(); }

 private:
  struct Emitter {
    int64_t backlog_ul;  ///< tap: µL due but not yet emitted (pools were full)
    int64_t accum;       ///< tap: µL x step_hz not yet emitted (exact rate division)
    Handle segment;      ///< the segment still attached to it, or null
    bool flowed;         ///< liquid left it at the previous step
  };

  // The step's phases (core/src/world_phases.h) work on the state below.
  friend struct WorldPhases<R>;

  ModelParams<R> params_{};
  Pool<KeyParticle<R>> particles_;
  Pool<Segment<R>> segments_;
  Pool<KeyParticle<R>> droplets_;
  Pool<Grain<R>> grains_;
  int64_t droplets_ul_ = 0;
  int64_t droplets_created_ = 0;
  SplashGroup<R>* groups_ = nullptr;  ///< with `groups`: a record per droplet slot
  // DropletRadius's answers per droplet slot, for the volume it was computed at (a cache of a
  // pure function, not state: it is not hashed). In the buffer, with the droplet pool.
  struct DropletRadiusCache {
    int32_t ul;  ///< the volume `radius` is for; -1: none yet
    R radius;    ///< without min_radius (DropletRadius applies it)
  };
  mutable DropletRadiusCache* droplet_radius_ = nullptr;
  static void FillDropletRadius(DropletRadiusCache* c, int32_t ul);
  Emitter* emitters_ = nullptr;  // source_count_ taps, then container_count_ containers
  R ring_cos_[kMaxRingCorners] = {};
  R ring_sin_[kMaxRingCorners] = {};
  R ring_scale_{};
  R dt_{};
  int64_t falling_ul_ = 0;

  Arena arena_;
  DyeState* dyes_ = nullptr;           ///< with `color` (dyes.h)
  SoluteState<R>* solutes_ = nullptr;  ///< with `chemistry` (chemistry.h)
  ContainerState<R>* containers_ = nullptr;
  SourceState<R>* sources_ = nullptr;
  RodState<R>* rods_ = nullptr;
  int container_count_ = 0;
  int parts_count_ = 0;  ///< containers split into convex parts (concave profiles)
  int source_count_ = 0;
  int rod_count_ = 0;
  int wave_grid_ = kWaveGridDefault;
  int step_hz_ = 60;
  int64_t steps_ = 0;
  int64_t loop_us_ = 0;
  R gravity_abs_y_{};  ///< |g_y|, cm/s^2 (the surfaces' wave speed)
  Vec3<R> gdt2_{};     ///< g dt^2, cm
  R ground_y_{};
  Vec3<R> bounds_min_{}, bounds_max_{};  ///< cm: see bounds_min()
  R sqrt_2g_{};   ///< sqrt(2 |g_y|), sqrt(cm)/s: Torricelli and splashes (2 g wraps in Q16.16)
  R max_step_{};  ///< cm: kMaxSpeedCmS / step_hz, the most liquid moves in one step
  uint32_t rng_state_ = 1;
  uint32_t features_ = 0;
  int32_t grain_ul_ = 100;  ///< µL of one conventional particle (1000 / N)
  WorldCapacity capacity_{};
  ModelKind model_ = ModelKind::kKey;
  DegradeCounters degrade_{};  // (the small members together: no padding between them)
  int64_t initial_ul_ = 0;
  int64_t emitted_ul_ = 0;
  int64_t ground_ul_ = 0;
};

extern template class World<Fixed>;
extern template class World<float>;
extern template class World<double>;

}  // namespace shizuku
