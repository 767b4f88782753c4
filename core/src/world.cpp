// The world: set-up from a scene description, the step as its list of phases, input
// control and the ledger. The phases themselves are in core/src/phase_*.cpp (world_phases.h).
#include "shizuku/world.h"

#include "world_phases.h"

namespace shizuku {

const char* WorldError_Text(WorldError e) {
  switch (e) {
#define SHIZUKU_X(code, text) \
  case WorldError::code:      \
    return text;
    SHIZUKU_WORLD_ERRORS(SHIZUKU_X)
#undef SHIZUKU_X
  }
  return "unknown error";
}

namespace {

void CopyName(char* dst, const char* src) {
  int i = 0;
  for (; i < kNameCapacity - 1 && src[i] != 0; ++i) dst[i] = src[i];
  dst[i] = 0;
}

// Enclosing-sphere radius about C, and the rim's radius, from the scene's dimensions.
template <class R>
void Dimensions(const ContainerDesc& d, R* sphere, R* opening, R* half_height) {
  const R wall = FromE6<R>(d.wall.e6);
  R rmax{}, hh{};
  switch (d.shape) {
    case Shape::kCylinder:
      rmax = FromE6<R>(d.radius.e6);
      *opening = rmax;
      hh = FromE6<R>(d.height.e6) / 2;
      break;
    case Shape::kFrustum:
      rmax = Max(FromE6<R>(d.radius_bottom.e6), FromE6<R>(d.radius_top.e6));
      *opening = FromE6<R>(d.radius_top.e6);
      hh = FromE6<R>(d.height.e6) / 2;
      break;
    case Shape::kBox: {
      const R hx = FromE6<R>(d.size.x.e6) / 2, hz = FromE6<R>(d.size.z.e6) / 2;
      rmax = Sqrt(hx * hx + hz * hz);
      *opening = Min(hx, hz);
      hh = FromE6<R>(d.size.y.e6) / 2;
      break;
    }
    case Shape::kProfile:
      for (int i = 0; i < d.profile_count; ++i) rmax = Max(rmax, FromE6<R>(d.profile_r[i].e6));
      *opening = FromE6<R>(d.profile_r[d.profile_count > 0 ? d.profile_count - 1 : 0].e6);
      hh = FromE6<R>(d.profile_z[d.profile_count > 0 ? d.profile_count - 1 : 0].e6) / 2;
      break;
  }
  *half_height = hh;
  *sphere = Length(Vec3<R>{rmax + wall, hh + wall, R()});
}

// The box liquid may fly in, from the scene's exact numbers (the same integers for every
// scalar type): its containers (each as a cube of its largest dimension about C; a movable
// one anywhere input can put it), sources, track keys and the ground, grown by kBoundsMarginCm and
// kept inside +-kWorldLimitCm so that a Q16.16 position never wraps before a particle is found
// outside.
void SceneBoundsE6(const SceneDesc& d, int64_t lo[3], int64_t hi[3]) {
  constexpr int64_t kE6 = 1000000;
  for (int k = 0; k < 3; ++k) lo[k] = INT64_MAX, hi[k] = INT64_MIN;
  auto add = [&](const Dec3& p, int64_t reach) {
    const int64_t v[3] = {p.x.e6, p.y.e6, p.z.e6};
    for (int k = 0; k < 3; ++k) {
      if (v[k] - reach < lo[k]) lo[k] = v[k] - reach;
      if (v[k] + reach > hi[k]) hi[k] = v[k] + reach;
    }
  };
  for (int i = 0; i < d.container_count; ++i) {
    const ContainerDesc& c = d.containers[i];
    int64_t reach = c.radius.e6;
    const int64_t dims[] = {c.radius_bottom.e6, c.radius_top.e6, c.height.e6,
                            c.size.x.e6,        c.size.y.e6,     c.size.z.e6};
    for (int64_t v : dims) reach = v > reach ? v : reach;
    for (int k = 0; k < c.profile_count; ++k) {
      reach = c.profile_z[k].e6 > reach ? c.profile_z[k].e6 : reach;
      reach = c.profile_r[k].e6 > reach ? c.profile_r[k].e6 : reach;
    }
    reach += c.wall.e6;
    add(c.position, reach);
    if (c.movable) {
      // Input may carry a movable container anywhere an input pose reaches (+-10000 cm).
      add(Dec3{Dec{-kMaxInputCm * kE6}, Dec{-kMaxInputCm * kE6}, Dec{-kMaxInputCm * kE6}}, reach);
      add(Dec3{Dec{kMaxInputCm * kE6}, Dec{kMaxInputCm * kE6}, Dec{kMaxInputCm * kE6}}, reach);
    }
    for (int k = 0; k < c.track_count; ++k) add(d.track_keys[c.track_first + k].position, reach);
  }
  for (int i = 0; i < d.source_count; ++i) add(d.sources[i].position, 0);
  add(Dec3{Dec{0}, d.ground_y, Dec{0}}, 0);  // the ground below (and the origin, if empty)
  for (int k = 0; k < 3; ++k) {
    lo[k] -= kBoundsMarginCm * kE6;
    hi[k] += kBoundsMarginCm * kE6;
    if (lo[k] < -kWorldLimitCm * kE6) lo[k] = -kWorldLimitCm * kE6;
    if (hi[k] > kWorldLimitCm * kE6) hi[k] = kWorldLimitCm * kE6;
  }
}

// The surface grid's side, cells: the scene's wave_grid, within the build's limits.
int WaveGrid(const SceneDesc& d) {
  return d.wave_grid < kWaveGridMin   ? kWaveGridDefault
         : d.wave_grid > kWaveGridMax ? kWaveGridMax
                                      : d.wave_grid;
}

}  // namespace

// Bytes of one container's surface (waves.h): the field, and per cell its displacement,
// two fluxes, two Courant numbers (all int32) and its wet flag; with `vortex` the vortex's surface
// and a scratch of three arrays (the waves and both fluxes, carried round on the swirl) too.
template <class R>
static size_t SurfaceBytes(const SceneDesc& d) {
  const size_t cells = static_cast<size_t>(WaveGrid(d) * WaveGrid(d));
  size_t n = Arena::BytesFor<WaveField<R>>(1);
  n += 5 * Arena::BytesFor<int32_t>(cells);
  n += Arena::BytesFor<uint8_t>(cells);
  if ((d.features & kFeatureVortex) != 0)
    n += Arena::BytesFor<int32_t>(cells) + Arena::BytesFor<int32_t>(3 * cells);
  return n;
}

template <class R>
size_t World<R>::BufferBytes(const SceneDesc& desc, const WorldCapacity* capacity) {
  const WorldCapacity cap = capacity != nullptr ? *capacity : World_DefaultCapacity(desc);
  const size_t emitters = static_cast<size_t>(desc.source_count + desc.container_count);
  size_t n = 0;
  n += Arena::BytesFor<ContainerState<R>>(static_cast<size_t>(desc.container_count));
  n += Arena::BytesFor<SourceState<R>>(static_cast<size_t>(desc.source_count));
  n += Arena::BytesFor<Emitter>(emitters);
  n += Arena::BytesFor<TrackKeyState>(static_cast<size_t>(desc.track_key_count));
  for (int i = 0; i < desc.source_count; ++i) {
    n += Arena::BytesFor<OpenInterval>(static_cast<size_t>(desc.sources[i].open_count));
  }
  n += Arena::BytesFor<RodState<R>>(static_cast<size_t>(desc.rod_count));
  if ((desc.features & (kFeatureWaves | kFeatureVortex)) != 0) {
    n += static_cast<size_t>(desc.container_count) * SurfaceBytes<R>(desc);
  }
  n += Pool<KeyParticle<R>>::BytesFor(cap.particles);
  n += Pool<Segment<R>>::BytesFor(cap.segments);
  if (cap.droplets > 0) {
    n += Pool<KeyParticle<R>>::BytesFor(cap.droplets);
    n += Arena::BytesFor<DropletRadiusCache>(size_t{cap.droplets} + 1u);  // slots 1..capacity
  }
  if (cap.grains > 0) n += Pool<Grain<R>>::BytesFor(cap.grains);
  n += WorldPhases<R>::DyeBytes(desc, cap);     // with `color`
  n += WorldPhases<R>::SoluteBytes(desc, cap);  // with `chemistry`
  n += WorldPhases<R>::PartsBytes(desc);        // concave profiles
  n += WorldPhases<R>::GroupBytes(cap);         // with `groups`
  return n;
}

template <class R>
WorldError World<R>::Init(const SceneDesc& desc, void* buffer, size_t bytes,
                          const WorldCapacity* capacity) {
  *this = World();
  if (desc.container_count < 0 || desc.container_count > kMaxContainers || desc.source_count < 0 ||
      desc.source_count > kMaxSources || desc.step_hz < 30 || desc.step_hz > 240 ||
      desc.track_key_count < 0 || desc.track_key_count > kMaxTrackKeys) {
    return WorldError::kBadScene;
  }
  if (buffer == nullptr || bytes < BufferBytes(desc, capacity)) {
    return WorldError::kBufferTooSmall;
  }
  arena_.Init(buffer, bytes);
  step_hz_ = desc.step_hz;
  dt_ = FromRatio<R>(1, step_hz_);
  gravity_abs_y_ = Abs(FromE6<R>(desc.gravity.y.e6));
  // g dt^2 from the exact integers: (cm/s^2 x 10^6) / hz^2.
  const int64_t hz2 = int64_t{step_hz_} * step_hz_;
  gdt2_ = {FromRatio<R>(desc.gravity.x.e6, hz2 * 1000000),
           FromRatio<R>(desc.gravity.y.e6, hz2 * 1000000),
           FromRatio<R>(desc.gravity.z.e6, hz2 * 1000000)};
  ground_y_ = FromE6<R>(desc.ground_y.e6);
  // sqrt(2 |g_y|) once, from the scene's exact number (IEEE double at set-up: the same on
  // every machine): 2 g itself does not fit Q16.16 above 16384 cm/s^2.
  const double g_y = static_cast<double>(desc.gravity.y.e6) * 1e-6;
  sqrt_2g_ = Lit<R>(__builtin_sqrt(2.0 * (g_y < 0 ? -g_y : g_y)));
  max_step_ = FromRatio<R>(kMaxSpeedCmS, step_hz_);
  int64_t lo[3], hi[3];
  SceneBoundsE6(desc, lo, hi);
  bounds_min_ = Vec3FromE6<R>(lo);
  bounds_max_ = Vec3FromE6<R>(hi);
  rng_state_ = desc.seed != 0 ? desc.seed : 0x9e3779b9u;
  features_ = desc.features;
  capacity_ = capacity != nullptr ? *capacity : World_DefaultCapacity(desc);
  ModelParams<R> params = World_DefaultParams<R>();
  params.stream_shed = FromE6<R>(desc.stream_shed.e6);  // the scene's knob (with `splash`)
  SetParams(params);

  container_count_ = desc.container_count;
  containers_ = arena_.TakeArray<ContainerState<R>>(static_cast<size_t>(container_count_));
  TrackKeyState* keys = arena_.TakeArray<TrackKeyState>(static_cast<size_t>(desc.track_key_count));
  for (int k = 0; k < desc.track_key_count && keys != nullptr; ++k) {
    const TrackKey& tk = desc.track_keys[k];
    TrackKeyState& s = keys[k];
    s.t_us = ToMicros(tk.t);
    s.pos_e6[0] = tk.position.x.e6;
    s.pos_e6[1] = tk.position.y.e6;
    s.pos_e6[2] = tk.position.z.e6;
    s.deg_e6[0] = tk.theta.e6;
    s.deg_e6[1] = tk.phi.e6;
    s.deg_e6[2] = tk.psi.e6;
  }
  for (int i = 0; i < container_count_; ++i) {
    const ContainerDesc& d = desc.containers[i];
    ContainerState<R>& c = containers_[i];
    c = ContainerState<R>{};
    CopyName(c.name, d.name);
    c.shape = d.shape;
    c.geometry = ContainerShape_FromDesc<R>(d);
    c.geometry.nodes = params_.container_nodes;
    Dimensions(d, &c.sphere_radius, &c.opening_radius, &c.half_height);
    const int64_t pos[3] = {d.position.x.e6, d.position.y.e6, d.position.z.e6};
    const int64_t deg[3] = {d.theta.e6, d.phi.e6, d.heading.e6};
    SetPose(&c, pos, deg);
    c.velocity = Vec3_Zero<R>();
    c.volume_ul = d.volume_ul;
    c.movable = d.movable;
    c.dipped_into = kNotDipped;
    initial_ul_ += d.volume_ul;
    if (d.track_count > 0) {
      if (d.track_first < 0 || d.track_first + d.track_count > desc.track_key_count) {
        return WorldError::kBadScene;
      }
      c.track = keys + d.track_first;
      c.track_count = static_cast<uint16_t>(d.track_count);
      WorldPhases<R>::UpdateTrack(*this, &c);
    }
    c.previous_rotation = c.rotation;
  }

  source_count_ = desc.source_count;
  sources_ = arena_.TakeArray<SourceState<R>>(static_cast<size_t>(source_count_));
  for (int i = 0; i < source_count_; ++i) {
    const SourceDesc& d = desc.sources[i];
    SourceState<R>& s = sources_[i];
    s = SourceState<R>{};
    CopyName(s.name, d.name);
    s.position = {FromE6<R>(d.position.x.e6), FromE6<R>(d.position.y.e6),
                  FromE6<R>(d.position.z.e6)};
    s.velocity = {FromE6<R>(d.velocity.x.e6), FromE6<R>(d.velocity.y.e6),
                  FromE6<R>(d.velocity.z.e6)};
    s.rate_ul_s = d.rate.e6 / 1000;  // mL/s x 10^6 -> µL/s
    s.has_open = d.has_open;
    s.open_count = static_cast<uint16_t>(d.open_count);
    OpenInterval* open = arena_.TakeArray<OpenInterval>(static_cast<size_t>(d.open_count));
    for (int k = 0; k < d.open_count && open != nullptr; ++k) open[k] = d.open[k];
    s.open = open;
  }
  rod_count_ = desc.rod_count < 0 ? 0 : desc.rod_count > kMaxRods ? kMaxRods : desc.rod_count;
  rods_ = arena_.TakeArray<RodState<R>>(static_cast<size_t>(rod_count_));
  for (int i = 0; i < rod_count_ && rods_ != nullptr; ++i) {
    const RodDesc& d = desc.rods[i];
    RodState<R>& r = rods_[i];
    r = RodState<R>{};
    CopyName(r.name, d.name);
    r.radius = FromE6<R>(d.radius.e6);
    r.length = FromE6<R>(d.length.e6);
    const int64_t pos[3] = {d.position.x.e6, d.position.y.e6, d.position.z.e6};
    const int64_t deg[3] = {d.theta.e6, d.phi.e6, d.heading.e6};
    SetPose(&r, pos, deg);
    r.movable = d.movable;
    r.in_container = kNotDipped;
    if (d.track_count > 0) {
      if (d.track_first < 0 || d.track_first + d.track_count > desc.track_key_count) {
        return WorldError::kBadScene;
      }
      r.track = keys + d.track_first;
      r.track_count = static_cast<uint16_t>(d.track_count);
      WorldPhases<R>::UpdateTrack(*this, &r);
    }
    r.previous_rotation = r.rotation;
  }
  if ((features_ & (kFeatureWaves | kFeatureVortex)) != 0) {
    const int n = WaveGrid(desc);
    wave_grid_ = n;
    const size_t cells = static_cast<size_t>(n * n);
    for (int i = 0; i < container_count_; ++i) {
      WaveField<R>* f = arena_.TakeArray<WaveField<R>>(1);
      if (f == nullptr) return WorldError::kBufferTooSmall;
      *f = WaveField<R>{};
      f->n = n;
      f->u = arena_.TakeArray<int32_t>(cells);
      f->qx = arena_.TakeArray<int32_t>(cells);
      f->qz = arena_.TakeArray<int32_t>(cells);
      f->kx = arena_.TakeArray<int32_t>(cells);
      f->kz = arena_.TakeArray<int32_t>(cells);
      f->wet = arena_.TakeArray<uint8_t>(cells);
      if ((features_ & kFeatureVortex) != 0) {
        f->ref = arena_.TakeArray<int32_t>(cells);
        f->scratch = arena_.TakeArray<int32_t>(3 * cells);
      }
      if (!arena_.Ok()) return WorldError::kBufferTooSmall;
      for (size_t k = 0; k < cells; ++k) {
        f->u[k] = f->qx[k] = f->qz[k] = 0;
        f->kx[k] = f->kz[k] = 0;
        f->wet[k] = 0;
        if (f->ref != nullptr)
          f->ref[k] = f->scratch[k] = f->scratch[k + cells] = f->scratch[k + 2 * cells] = 0;
      }
      containers_[i].surface = f;
    }
  }
  const size_t emitters = static_cast<size_t>(source_count_ + container_count_);
  emitters_ = arena_.TakeArray<Emitter>(emitters);
  for (size_t i = 0; i < emitters && emitters_ != nullptr; ++i) emitters_[i] = Emitter{};
  // Each pool exists only when the scene needs it: droplets for `splash`, grains for the
  // conventional model, key particles and segments for the key-particle model.
  model_ = desc.model;
  grain_ul_ = 1000 / (desc.particles_per_ml > 0 ? desc.particles_per_ml : 10);
  if (grain_ul_ < 1) grain_ul_ = 1;
  if ((capacity_.particles > 0 && !particles_.Init(&arena_, capacity_.particles)) ||
      (capacity_.segments > 0 && !segments_.Init(&arena_, capacity_.segments)) ||
      (capacity_.droplets > 0 && !droplets_.Init(&arena_, capacity_.droplets)) ||
      (capacity_.grains > 0 && !grains_.Init(&arena_, capacity_.grains)) || !arena_.Ok()) {
    return WorldError::kBufferTooSmall;
  }
  if (capacity_.droplets > 0) {
    const size_t slots = size_t{capacity_.droplets} + 1u;
    droplet_radius_ = arena_.TakeArray<DropletRadiusCache>(slots);
    if (droplet_radius_ == nullptr) return WorldError::kBufferTooSmall;
    for (size_t i = 0; i < slots; ++i) droplet_radius_[i] = DropletRadiusCache{-1, R()};
  }
  if (!WorldPhases<R>::InitGroups(*this)) return WorldError::kBufferTooSmall;  // `groups`
  // The dyes (with `color`): more than kMaxDyes colours is a scene the reader refuses.
  if (!WorldPhases<R>::InitDyes(*this, desc)) return WorldError::kBadScene;
  if (!WorldPhases<R>::InitSolutes(*this, desc)) return WorldError::kBadScene;
  for (int i = 0; i < container_count_; ++i) {
    ContainerState<R>& c = containers_[i];
    c.level = Container_ToCm(c.geometry,
                             Container_Level(c.geometry, Container_Up(c.rotation),
                                             Container_FromMicrolitres(c.geometry, c.volume_ul)));
  }
  if (!WorldPhases<R>::InitParts(*this, desc)) return WorldError::kBadScene;
  for (int i = 0; i < 3; ++i) WorldPhases<R>::Containers(*this);  // settle any dipping at the start
  // A container over-full at the start (tilted, or upside down) pours its excess now, so
  // that the first report and the first frame already show it settled.
  WorldPhases<R>::EmitOverflow(*this);
  if (solutes_ != nullptr) WorldPhases<R>::Chemistry(*this);
  return WorldError::kOk;
}

template <class R>
void World<R>::SetParams(const ModelParams<R>& p) {
  params_ = p;
  if (groups_ == nullptr) params_.splash_groups = 0;  // no group records: per droplet
  if (params_.corners < 3) params_.corners = 3;
  if (params_.corners > kMaxRingCorners) params_.corners = kMaxRingCorners;
  const int a = params_.corners;
  for (int k = 0; k < a; ++k) {
    const Angle t{static_cast<uint32_t>((uint64_t{1} << 32) * static_cast<uint64_t>(k) /
                                        static_cast<uint64_t>(a))};
    ring_cos_[k] = Cos<R>(t);
    ring_sin_[k] = Sin<R>(t);
  }
  params_.stream_shed = Clamp(params_.stream_shed, R(), Lit<R>(0.5));  // a share, at most half
  if (params_.container_nodes < kContainerMinNodes) params_.container_nodes = kContainerMinNodes;
  if (params_.container_nodes > kContainerMaxNodes) params_.container_nodes = kContainerMaxNodes;
  for (int i = 0; i < container_count_; ++i) {
    containers_[i].geometry.nodes = params_.container_nodes;
    containers_[i].kept = 0;  // the figures and the level are taken again with these nodes
  }
  // An A-gon of circumradius rho has area (A/2) rho^2 sin(2 pi / A); make it pi r^2.
  const R area_factor = FromInt<R>(a) / FromInt<R>(2) * ring_sin_[1];
  ring_scale_ = Sqrt(Lit<R>(3.14159265358979323846) / area_factor);
}

namespace {

// Reads the caller's clock after a phase and charges the time since the last reading to it.
class PhaseLap {
 public:
  explicit PhaseLap(PhaseClock* clock) : clock_(clock) {
    if (clock_ != nullptr && clock_->now != nullptr) {
      mark_ = clock_->now(clock_->context);
      ++clock_->laps;
    } else {
      clock_ = nullptr;
    }
  }
  void operator()(StepPhase p) {
    if (clock_ == nullptr) return;
    const uint64_t t = clock_->now(clock_->context);
    clock_->ticks[static_cast<int>(p)] += t - mark_;
    ++clock_->laps;
    mark_ = t;
  }

 private:
  PhaseClock* clock_;
  uint64_t mark_ = 0;
};

}  // namespace

const char* StepPhase_Name(StepPhase p) {
  static constexpr const char* kNames[kStepPhaseCount] = {
      "tracks",  "containers",    "scoop",          "move",  "move grains", "emit sources",
      "convert", "land droplets", "convert grains", "stir",  "waves",       "dyes",
      "flows",   "emit overflow", "shed",           "split", "chemistry"};
  const int i = static_cast<int>(p);
  return i >= 0 && i < kStepPhaseCount ? kNames[i] : "?";
}

bool StepPhase_IsFalling(StepPhase p) {
  switch (p) {
    case StepPhase::kMove:
    case StepPhase::kMoveGrains:
    case StepPhase::kEmitSources:
    case StepPhase::kConvert:
    case StepPhase::kLandDroplets:
    case StepPhase::kConvertGrains:
    case StepPhase::kEmitOverflow:
    case StepPhase::kShed:
    case StepPhase::kSplit:
      return true;
    default:
      return false;
  }
}

template <class R>
void World<R>::Step(PhaseClock* clock) {
  using Phase = WorldPhases<R>;
  using P = StepPhase;
  PhaseLap lap(clock);
  // A source is open for the step [t, t + dt) when t lies in one of its intervals, so an
  // interval of length L at rate q emits exactly q L; poses are those at the step's end.
  const int64_t t = Phase::ScriptTime(*this);
  ++steps_;
  Phase::Tracks(*this);  // containers take their pose: pending input, else their track
  lap(P::kTracks);
  Phase::Containers(*this);  // up, F, V_m and the level; dipping displaces (eq. 2.8-2.11)
  lap(P::kContainers);
  Phase::Scoop(*this);  // a dipped container fills through its rim (Torricelli)
  lap(P::kScoop);
  Phase::Move(*this);  // key particles and droplets fly (Verlet, eq. 2.1)
  lap(P::kMove);
  if (model_ == ModelKind::kConventional) {
    Phase::MoveGrains(*this);  // conventional: particles fly with a random spread (§9)
    lap(P::kMoveGrains);
  }
  Phase::EmitSources(*this, t);  // taps emit an exact share of their rate (creation rule 3.1)
  lap(P::kEmitSources);
  Phase::Convert(*this);  // corners reaching a surface convert (a/A, eq. 3.3); first
                          // contacts splash (phase_splash.cpp, MODEL.md §10)
  lap(P::kConvert);
  Phase::LandDroplets(*this);  // splash droplets land by the same rule, never splashing again
  lap(P::kLandDroplets);
  if (model_ == ModelKind::kConventional) {
    Phase::ConvertGrains(*this);  // conventional: a particle reaching a surface converts whole
    lap(P::kConvertGrains);
  }
  if (containers_ != nullptr && container_count_ > 0 && containers_[0].surface != nullptr) {
    Phase::Stir(*this);  // rods and dipped containers crossing a surface: waves, the vortex
    lap(P::kStir);
    Phase::Waves(*this);  // the surfaces' height fields step (waves.h); crests over a rim
    lap(P::kWaves);
  }
  if (dyes_ != nullptr) {
    Phase::Dyes(*this);  // the dye grids: arrivals spread, the swirl, diffusion (dye_field.h)
    lap(P::kDyes);
  }
  if (parts_count_ > 0) {
    Phase::Flows(*this);  // concave containers: liquid runs between their parts (parts.h)
    lap(P::kFlows);
  }
  Phase::EmitOverflow(*this);  // over-full containers pour the excess at F (eq. 2.12-2.14),
                               // and crests their spill, after what landed this step
  lap(P::kEmitOverflow);
  if (params_.stream_shed > R() && droplets_.capacity() > 0) {
    Phase::Shed(*this);  // where the stream breaks up or thins it throws droplets (§10)
    lap(P::kShed);
  }
  Phase::Split(*this);  // stretched segments break up (capillary time, 3.2.3)
  lap(P::kSplit);
  if (solutes_ != nullptr) {
    Phase::Chemistry(*this);  // the pH where the composition changed (charge balance)
    lap(P::kChemistry);
  }
}

template <class R>
bool World<R>::SetContainerPose(int i, Vec3<R> position, Angle theta, Angle phi, Angle psi) {
  if (i < 0 || i >= container_count_ || !containers_[i].movable) return false;
  ContainerState<R>& c = containers_[i];
  c.pending = Pose<R>{position, theta, phi, psi};
  c.pose_pending = true;
  c.input_driven = true;
  return true;
}

template <class R>
bool World<R>::SetRodPose(int i, Vec3<R> position, Angle theta, Angle phi, Angle psi) {
  if (i < 0 || i >= rod_count_ || !rods_[i].movable) return false;
  RodState<R>& r = rods_[i];
  r.pending = Pose<R>{position, theta, phi, psi};
  r.pose_pending = true;
  r.input_driven = true;
  return true;
}

template <class R>
void World<R>::SetSourceOpen(int source, bool open) {
  if (source >= 0 && source < source_count_) sources_[source].input_open = open;
}

template <class R>
VolumeLedger World<R>::Ledger() const {
  VolumeLedger l{};
  l.initial_ul = initial_ul_;
  l.emitted_ul = emitted_ul_;
  for (int i = 0; i < container_count_; ++i) {
    l.containers_ul += containers_[i].volume_ul;
    l.flows_ul += containers_[i].flow_ul;
  }
  l.falling_ul = falling_ul_;
  l.droplets_ul = droplets_ul_;
  l.ground_ul = ground_ul_;
  l.error_ul = l.initial_ul + l.emitted_ul -
               (l.containers_ul + l.flows_ul + l.falling_ul + l.droplets_ul + l.ground_ul);
  return l;
}

template class World<Fixed>;
template class World<float>;
template class World<double>;

}  // namespace shizuku
