// The world: set-up from a scene description, the fixed step, accounting and the state hash.
#include "shizuku/world.h"

#include "shizuku/envelope.h"
#include "shizuku/hash.h"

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

WorldCapacity World_DefaultCapacity(const SceneDesc& desc) {
  // Key particles in flight: a stream makes at most one particle a step, and a particle
  // lives about its fall time, sqrt(2 h / g). Each emitter (a tap, or a container that may
  // pour, from the highest point its track takes it to) gets 1.5 times its fall time in
  // steps, plus 4. Each particle may end up a segment of its own (a stream broken into
  // drops), so there are as many segments. A full pool degrades without losing liquid, and
  // the report counts it.
  WorldCapacity c{};
  int64_t g = -desc.gravity.y.e6;
  if (g < 1000000) g = 1000000;  // at least 1 cm/s^2 downwards for this estimate
  auto fall_steps = [&](int64_t height_e6) {
    int64_t h = height_e6 - desc.ground_y.e6;
    if (h < 1000000) h = 1000000;
    if (h > 20000000000) h = 20000000000;
    const int64_t fall_ms = Isqrt64(static_cast<uint64_t>(2 * h * 1000000 / g));
    return (fall_ms * desc.step_hz / 1000) * 3 / 2 + 4;
  };
  int64_t particles = 0;
  for (int i = 0; i < desc.source_count; ++i)
    particles += fall_steps(desc.sources[i].position.y.e6);
  for (int i = 0; i < desc.container_count; ++i) {
    const ContainerDesc& d = desc.containers[i];
    int64_t top = d.position.y.e6;
    for (int k = 0; k < d.track_count; ++k) {
      const int64_t y = desc.track_keys[d.track_first + k].position.y.e6;
      if (y > top) top = y;
    }
    const int64_t reach = d.shape == Shape::kBox ? d.size.y.e6
                          : d.shape == Shape::kProfile
                              ? d.profile_z[d.profile_count > 0 ? d.profile_count - 1 : 0].e6
                              : d.height.e6;
    particles += fall_steps(top + reach);
  }
  if (particles < 8) particles = 8;
  c.particles = static_cast<uint16_t>(particles > 4096 ? 4096 : particles);
  c.segments = static_cast<uint16_t>(c.particles * 2 / 3 + 2);
  c.droplets = static_cast<uint16_t>((desc.features & kFeatureSplash) != 0 ? 256 : 0);
  if (desc.model == ModelKind::kConventional) {
    // The conventional model: N particles per mL of what is in the air at once: a tap's
    // rate times 1.5 its fall time, and for a container that may pour, 300 mL/s (a brisk
    // pour) over 1.5 its fall time; plus 5 mL each. At most the pool's handle range.
    int64_t ml = 0;  // mL x 1000 in the air
    for (int i = 0; i < desc.source_count; ++i) {
      const int64_t steps = fall_steps(desc.sources[i].position.y.e6);
      ml += desc.sources[i].rate.e6 / 1000 * steps / (desc.step_hz > 0 ? desc.step_hz : 60) + 5000;
    }
    for (int i = 0; i < desc.container_count; ++i) {
      const ContainerDesc& d = desc.containers[i];
      int64_t top = d.position.y.e6;
      for (int k = 0; k < d.track_count; ++k) {
        const int64_t y = desc.track_keys[d.track_first + k].position.y.e6;
        if (y > top) top = y;
      }
      ml += 300000 * fall_steps(top) / (desc.step_hz > 0 ? desc.step_hz : 60) + 5000;
    }
    const int64_t n = desc.particles_per_ml > 0 ? desc.particles_per_ml : 10;
    const int64_t grains = n * ml / 1000;
    c.grains = static_cast<uint16_t>(grains > 65000 ? 65000 : grains < 64 ? 64 : grains);
    c.particles = 0;
    c.segments = 0;
    c.droplets = 0;
  }
  return c;
}

template <class R>
ModelParams<R> World_DefaultParams() {
  ModelParams<R> p{};
  p.key_distance = Lit<R>(1.0);
  p.split_ratio = Lit<R>(1.0);
  // Rayleigh breakup of a water jet (rho 1 g/cm^3, sigma 72 dyn/cm): the fastest mode grows
  // at 0.343 sqrt(sigma / (rho r^3)); a disturbance grows e^4.5-fold before the jet
  // pinches, so it breaks after about 13 sqrt(rho r^3 / sigma) = 1.53 r^1.5 seconds.
  p.capillary_constant = Lit<R>(1.532);
  p.corners = 8;
  p.spill_speed = Lit<R>(8.0);
  p.inflow_coefficient = Lit<R>(0.3);
  p.min_radius = Lit<R>(0.02);
  p.splash_small_ul = 500;
  p.splash_big_ul = 4000;
  p.droplet_ul = 50;
  p.splash_j = Lit<R>(0.008);
  p.splash_first_factor = Lit<R>(1.5);
  p.splash_liquid_factor = Lit<R>(1.25);
  p.spread = Lit<R>(0.01);
  p.container_nodes = kContainerDefaultNodes;
  return p;
}
template ModelParams<Fixed> World_DefaultParams<Fixed>();
template ModelParams<float> World_DefaultParams<float>();
template ModelParams<double> World_DefaultParams<double>();

template <class R>
R Cbrt(R x) {
  if (!(x > R())) return R();
  // Scale into [1/8, 1) by powers of 8, then Newton from 0.8: four steps reach the
  // type's precision on that interval.
  const R eight = FromInt<R>(8), one = FromInt<R>(1), eighth = Lit<R>(0.125);
  R scale = one;
  int guard = 0;
  while (!(x < one) && guard++ < 32) x = x / eight, scale = scale * FromInt<R>(2);
  while (x < eighth && guard++ < 64) x = x * eight, scale = scale / FromInt<R>(2);
  R y = Lit<R>(0.8);
  for (int i = 0; i < 5; ++i) y = (y * FromInt<R>(2) + x / (y * y)) / FromInt<R>(3);
  return y * scale;
}
template Fixed Cbrt<Fixed>(Fixed);
template float Cbrt<float>(float);
template double Cbrt<double>(double);

template <class R>
R Envelope_TubeRadius(int32_t volume_ul, R length, int round_caps, R cone_length, R min_radius) {
  if (volume_ul <= 0) return min_radius;
  const R pi = Lit<R>(3.14159265358979323846);
  const R v = FromRatio<R>(volume_ul, 1000);  // cm^3
  // The particle stands for a tube of `length` plus, at a segment's end, a cone to the
  // end point: of height r for a round cap (m_f = P + r u), or `cone_length` to the spout.
  // A cone holds a third of its cylinder, so V = pi r^2 (length + caps r / 3 + cone / 3).
  // Without any length the piece is one or two cones of height r: r^3 = 3 V / (caps pi).
  // The one-cone radius bounds r for very short pieces (and keeps r^2 = V / (pi l) from
  // overflowing).
  const R bound = Cbrt(v * FromInt<R>(3) / pi);
  const R base = length + cone_length / FromInt<R>(3);
  R r = bound;
  if (SatMul(pi * base, bound * bound) > v) r = Sqrt(v / (pi * base));
  if (round_caps > 0) {
    // Two fixed-point steps of r = sqrt(V / (pi (base + caps r / 3))) from the bound.
    for (int i = 0; i < 2; ++i) {
      const R l = base + r * FromInt<R>(round_caps) / FromInt<R>(3);
      if (SatMul(pi * l, bound * bound) > v) r = Sqrt(v / (pi * l));
    }
  }
  return r < min_radius ? min_radius : r;
}
template Fixed Envelope_TubeRadius<Fixed>(int32_t, Fixed, int, Fixed, Fixed);
template float Envelope_TubeRadius<float>(int32_t, float, int, float, float);
template double Envelope_TubeRadius<double>(int32_t, double, int, double, double);

namespace {

void CopyName(char* dst, const char* src) {
  int i = 0;
  for (; i < kNameCapacity - 1 && src[i] != 0; ++i) dst[i] = src[i];
  dst[i] = 0;
}

// Microseconds of a scene time (seconds x 10^6 is already microseconds).
constexpr int64_t ToMicros(Dec seconds) {
  return seconds.e6;
}

// v0 + (v1 - v0) * dt / span, rounded, in integers: exact while the product fits 64 bits
// (any track of up to minutes between keys), else through a Q24 fraction of the span.
int64_t LerpTime(int64_t v0, int64_t v1, int64_t dt, int64_t span) {
  int64_t p;
  if (!__builtin_mul_overflow(v1 - v0, dt, &p)) return v0 + Fixed::DivRound(p, span);
  while (span >= (int64_t{1} << 38)) dt >>= 1, span >>= 1;
  const int64_t f = ((dt << 24) + span / 2) / span;
  const int64_t d = (v1 - v0) * f;  // |v1 - v0| < 2^38
  return v0 + (d >= 0 ? (d + (1 << 23)) >> 24 : -((-d + (1 << 23)) >> 24));
}

template <class R>
Vec3<R> Vec3FromE6(const int64_t e6[3]) {
  return {FromE6<R>(e6[0]), FromE6<R>(e6[1]), FromE6<R>(e6[2])};
}

template <class R>
void SetPose(ContainerState<R>* c, const int64_t pos_e6[3], const int64_t deg_e6[3]) {
  c->pose.position = Vec3FromE6<R>(pos_e6);
  c->pose.theta = Angle_FromDegreesE6(deg_e6[0]);
  c->pose.phi = Angle_FromDegreesE6(deg_e6[1]);
  c->pose.psi = Angle_FromDegreesE6(deg_e6[2]);
  c->rotation = Mat3_FromTilt<R>(c->pose.theta, c->pose.phi, c->pose.psi);
}

}  // namespace

namespace {

// mL (cm^3) as R to whole µL, rounded to nearest; negative gives 0.
template <class R>
int64_t ToMicrolitres(R ml) {
  const double v = ToDouble(ml) * 1000.0;
  return v <= 0 ? 0 : static_cast<int64_t>(v + 0.5);
}
template <>
int64_t ToMicrolitres<Fixed>(Fixed ml) {
  const int64_t raw = ml.raw();
  return raw <= 0 ? 0 : (raw * 1000 + 32768) >> 16;  // exact integer rounding
}

template <class R>
R FromMicrolitres(int64_t ul) {
  return FromRatio<R>(ul, 1000);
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

}  // namespace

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
  n += Pool<KeyParticle<R>>::BytesFor(cap.particles);
  n += Pool<Segment<R>>::BytesFor(cap.segments);
  if (cap.droplets > 0) n += Pool<KeyParticle<R>>::BytesFor(cap.droplets);
  if (cap.grains > 0) n += Pool<Grain<R>>::BytesFor(cap.grains);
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
  gravity_ = {FromE6<R>(desc.gravity.x.e6), FromE6<R>(desc.gravity.y.e6),
              FromE6<R>(desc.gravity.z.e6)};
  // g dt^2 from the exact integers: (cm/s^2 x 10^6) / hz^2.
  const int64_t hz2 = int64_t{step_hz_} * step_hz_;
  gdt2_ = {FromRatio<R>(desc.gravity.x.e6, hz2 * 1000000),
           FromRatio<R>(desc.gravity.y.e6, hz2 * 1000000),
           FromRatio<R>(desc.gravity.z.e6, hz2 * 1000000)};
  ground_y_ = FromE6<R>(desc.ground_y.e6);
  rng_state_ = desc.seed != 0 ? desc.seed : 0x9e3779b9u;
  features_ = desc.features;
  capacity_ = capacity != nullptr ? *capacity : World_DefaultCapacity(desc);
  SetParams(World_DefaultParams<R>());

  container_count_ = desc.container_count;
  containers_ = arena_.TakeArray<ContainerState<R>>(static_cast<size_t>(container_count_));
  TrackKeyState* keys = arena_.TakeArray<TrackKeyState>(static_cast<size_t>(desc.track_key_count));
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
    c.dipped_into = -1;
    initial_ul_ += d.volume_ul;
    if (d.track_count > 0) {
      if (d.track_first < 0 || d.track_first + d.track_count > desc.track_key_count) {
        return WorldError::kBadScene;
      }
      for (int k = 0; k < d.track_count; ++k) {
        const TrackKey& tk = desc.track_keys[d.track_first + k];
        TrackKeyState& s = keys[d.track_first + k];
        s.t_us = ToMicros(tk.t);
        s.pos_e6[0] = tk.position.x.e6;
        s.pos_e6[1] = tk.position.y.e6;
        s.pos_e6[2] = tk.position.z.e6;
        s.deg_e6[0] = tk.theta.e6;
        s.deg_e6[1] = tk.phi.e6;
        s.deg_e6[2] = tk.psi.e6;
      }
      c.track = keys + d.track_first;
      c.track_count = static_cast<uint16_t>(d.track_count);
      UpdateTrack(&c);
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
  for (int i = 0; i < container_count_; ++i) {
    ContainerState<R>& c = containers_[i];
    c.level =
        Container_Level(c.geometry, Container_Up(c.rotation), FromMicrolitres<R>(c.volume_ul));
  }
  for (int i = 0; i < 3; ++i) UpdateContainers();  // settle any dipping at the start
  return WorldError::kOk;
}

template <class R>
void World<R>::SetParams(const ModelParams<R>& p) {
  params_ = p;
  if (params_.corners < 3) params_.corners = 3;
  if (params_.corners > kMaxRingCorners) params_.corners = kMaxRingCorners;
  const int a = params_.corners;
  for (int k = 0; k < a; ++k) {
    const Angle t{static_cast<uint32_t>((uint64_t{1} << 32) * static_cast<uint64_t>(k) /
                                        static_cast<uint64_t>(a))};
    ring_cos_[k] = Cos<R>(t);
    ring_sin_[k] = Sin<R>(t);
  }
  if (params_.container_nodes < kContainerMinNodes) params_.container_nodes = kContainerMinNodes;
  if (params_.container_nodes > kContainerMaxNodes) params_.container_nodes = kContainerMaxNodes;
  for (int i = 0; i < container_count_; ++i)
    containers_[i].geometry.nodes = params_.container_nodes;
  // An A-gon of circumradius rho has area (A/2) rho^2 sin(2 pi / A); make it pi r^2.
  const R area_factor = FromInt<R>(a) / FromInt<R>(2) * ring_sin_[1];
  ring_scale_ = Sqrt(Lit<R>(3.14159265358979323846) / area_factor);
}

template <class R>
int64_t World<R>::ScriptTime() const {
  const int64_t t = time_us();
  return loop_us_ > 0 ? t % loop_us_ : t;
}

template <class R>
void World<R>::UpdateTrack(ContainerState<R>* c) const {
  const TrackKeyState* k = c->track;
  const int n = c->track_count;
  const int64_t t = ScriptTime();
  if (t <= k[0].t_us || n == 1) {
    SetPose(c, k[0].pos_e6, k[0].deg_e6);
    c->velocity = Vec3_Zero<R>();
    return;
  }
  if (t >= k[n - 1].t_us) {
    SetPose(c, k[n - 1].pos_e6, k[n - 1].deg_e6);
    c->velocity = Vec3_Zero<R>();
    return;
  }
  int i = 0;
  while (k[i + 1].t_us <= t) ++i;  // k[i].t <= t < k[i+1].t
  const TrackKeyState& a = k[i];
  const TrackKeyState& b = k[i + 1];
  const int64_t dt = t - a.t_us, span = b.t_us - a.t_us;
  int64_t pos[3], deg[3], vel[3];
  for (int j = 0; j < 3; ++j) {
    pos[j] = LerpTime(a.pos_e6[j], b.pos_e6[j], dt, span);
    deg[j] = LerpTime(a.deg_e6[j], b.deg_e6[j], dt, span);
    // cm/s x 10^6 = (cm x 10^6 per µs) x 10^6; |delta| < 2^35, so scale in two steps.
    vel[j] = (b.pos_e6[j] - a.pos_e6[j]) * 1000 / (b.t_us - a.t_us) * 1000;
  }
  SetPose(c, pos, deg);
  c->velocity = Vec3FromE6<R>(vel);
}

template <class R>
void World<R>::UpdateContainers() {
  const R zero{};
  // Pose-dependent figures: up direction, outflow point, V_m.
  for (int i = 0; i < container_count_; ++i) {
    ContainerState<R>& c = containers_[i];
    c.up_local = {c.rotation.c0.y, c.rotation.c1.y, c.rotation.c2.y};  // R^T (0, 1, 0)
    c.outflow_local = Container_Outflow(c.geometry, c.up_local);
    c.outflow_world = c.pose.position + c.rotation * c.outflow_local;
    c.max_volume = Container_MaxVolume(c.geometry, c.up_local);
    c.max_volume_ul = ToMicrolitres(c.max_volume);
    c.dipped_into = -1;
  }
  // Dipping (eq. 2.8-2.11): a movable container i inside the opening of a larger container
  // j, whose sphere reaches below j's surface, displaces j's liquid. The surface and the
  // displacement depend on each other; each pass of surface -> displacement -> level shrinks
  // the error by the ratio of i's waterline area to j's (a few per cent), and every step
  // starts from the last step's level, so the pair stays converged while things move.
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < container_count_; ++j) {
      ContainerState<R>& cj = containers_[j];
      const R surface = cj.pose.position.y + cj.level;
      const Vec3<R> rim = cj.pose.position + cj.rotation * Vec3<R>{zero, cj.half_height, zero};
      int64_t displaced = 0;
      for (int i = 0; i < container_count_; ++i) {
        ContainerState<R>& ci = containers_[i];
        if (i == j || !ci.movable || !(ci.sphere_radius < cj.sphere_radius)) continue;
        if (!(ci.pose.position.y - ci.sphere_radius < surface)) continue;
        const R dx = ci.pose.position.x - rim.x, dz = ci.pose.position.z - rim.z;
        if (!(Length(Vec3<R>{dx, zero, dz}) < cj.opening_radius)) continue;
        ci.dipped_into = static_cast<int8_t>(j);
        const R depth = surface - ci.pose.position.y;  // j's surface relative to C_i
        // Displacement: i's outer volume below j's surface, less the part of it filled by
        // i's own liquid (that liquid is counted in i, not in j).
        const int64_t outer = ToMicrolitres(Container_OuterVolume(ci.geometry, ci.up_local, depth));
        const int64_t inner = ToMicrolitres(Container_Volume(ci.geometry, ci.up_local, depth));
        const int64_t own = ci.volume_ul < inner ? ci.volume_ul : inner;
        displaced += outer > own ? outer - own : 0;
      }
      cj.displaced_ul = displaced;
      // Newton from the last level: usually one or two volume evaluations.
      cj.level = Container_LevelFrom(cj.geometry, cj.up_local,
                                     FromMicrolitres<R>(cj.volume_ul + cj.displaced_ul),
                                     cj.max_volume, cj.level);
    }
  }
}

template <class R>
void World<R>::Scoop() {
  const R zero{};
  for (int i = 0; i < container_count_; ++i) {
    ContainerState<R>& ci = containers_[i];
    if (ci.dipped_into < 0) continue;
    ContainerState<R>& cj = containers_[ci.dipped_into];
    const R outer_surface = cj.pose.position.y + cj.level;
    const R inner_surface = ci.pose.position.y + ci.level;
    const R threshold =
        ci.volume_ul > 0 ? Max(ci.outflow_world.y, inner_surface) : ci.outflow_world.y;
    const R head = outer_surface - threshold;
    if (!(head > zero)) continue;
    const int64_t room = ci.max_volume_ul - ci.volume_ul;
    if (room <= 0 || cj.volume_ul <= 0) continue;
    // Torricelli through a fraction of the rim's area: q = c pi r^2 sqrt(2 g h).
    const R g = Abs(gravity_.y);
    const R speed = Sqrt(FromInt<R>(2) * g * head);
    const R area =
        SatMul(params_.inflow_coefficient * Lit<R>(3.14159265358979323846) * ci.opening_radius,
               ci.opening_radius);
    int64_t amount = ToMicrolitres(SatMul(area, speed * dt_));
    if (amount < 1) amount = 1;
    if (amount > room) amount = room;
    if (amount > cj.volume_ul) amount = cj.volume_ul;
    cj.volume_ul -= amount;
    ci.volume_ul += amount;
    ci.level = Container_LevelFrom(ci.geometry, ci.up_local, FromMicrolitres<R>(ci.volume_ul),
                                   ci.max_volume, ci.level);
  }
}

template <class R>
void World<R>::MoveParticles() {
  MovePool(&particles_);
  MovePool(&droplets_);
}

template <class R>
void World<R>::MovePool(Pool<KeyParticle<R>>* pool) {
  for (uint16_t s = 1; s <= pool->capacity(); ++s) {
    if (!pool->AliveAt(s)) continue;
    KeyParticle<R>& p = pool->At(s);
    // Verlet (eq. 2.1): P(t) = 2 P(t - dt) - P(t - 2 dt) + g dt^2.
    const Vec3<R> next = p.position + (p.position - p.previous) + gdt2_;
    p.previous = p.position;
    p.position = next;
    if (p.age < 0xffff) ++p.age;
  }
}

template <class R>
void World<R>::Emit(int e, int64_t volume_ul, Vec3<R> point, Vec3<R> velocity, uint8_t origin) {
  Emitter& em = emitters_[e];
  if (volume_ul <= 0) {
    // Nothing left this step: the next outflow starts a new segment (MODEL.md §6).
    if (Segment<R>* s = segments_.Get(em.segment)) s->emitter = 0;
    em.segment = kNullHandle;
    em.flowed = false;
    return;
  }
  Segment<R>* seg = em.flowed ? segments_.Get(em.segment) : nullptr;
  if (seg == nullptr && em.flowed) em.segment = kNullHandle;  // its segment was consumed
  KeyParticle<R>* rear = seg != nullptr ? &particles_.At(seg->rear) : nullptr;
  em.flowed = true;
  // Creation rule (eq. 3.1): the newest particle takes the outflow while within D of F.
  if (rear != nullptr && !(Length(rear->position - point) > params_.key_distance)) {
    rear->volume_ul += static_cast<int32_t>(volume_ul);
    falling_ul_ += volume_ul;
    return;
  }
  if (seg == nullptr) {
    const Handle h = segments_.Create();
    if (h.IsNull()) {
      ++degrade_.segment_pool_full;
      if (origin == 0)
        emitters_[e].backlog_ul += volume_ul;  // the tap holds it back
      else
        containers_[origin - 1].volume_ul += volume_ul;  // it stays in the container
      return;
    }
    em.segment = h;
    seg = segments_.Get(h);
    seg->emitter = static_cast<uint8_t>(e + 1);
  }
  const Handle ph = particles_.Create();
  if (ph.IsNull()) {
    ++degrade_.particle_pool_full;
    if (rear != nullptr) {  // the newest particle takes it, wherever it is
      rear->volume_ul += static_cast<int32_t>(volume_ul);
      falling_ul_ += volume_ul;
    } else {
      if (seg->count == 0) {
        segments_.Destroy(em.segment);
        em.segment = kNullHandle;
        em.flowed = false;
      }
      if (origin == 0)
        emitters_[e].backlog_ul += volume_ul;
      else
        containers_[origin - 1].volume_ul += volume_ul;
    }
    return;
  }
  KeyParticle<R>& p = *particles_.Get(ph);
  p.position = point;
  // Verlet starts exact for constant acceleration when P(-dt) = P(0) - v dt + g dt^2 / 2:
  // then P(n dt) = P(0) + v n dt + g (n dt)^2 / 2 at every step.
  p.previous = point - velocity * dt_ + gdt2_ * Lit<R>(0.5);
  p.volume_ul = static_cast<int32_t>(volume_ul);
  p.origin = origin;
  p.segment = em.segment.slot();
  p.older = seg->count > 0 ? seg->rear : 0;
  if (seg->count > 0)
    particles_.At(seg->rear).newer = ph.slot();
  else
    seg->front = ph.slot();
  seg->rear = ph.slot();
  ++seg->count;
  falling_ul_ += volume_ul;
}

template <class R>
R World<R>::TubeRadius(uint16_t slot) const {
  const KeyParticle<R>& p = particles_.At(slot);
  R length{}, cone{};
  int caps = 0;
  if (p.older != 0) {
    length += Length(p.position - particles_.At(p.older).position) / 2;
  } else {
    ++caps;  // the front's round cap
  }
  if (p.newer != 0) {
    length += Length(p.position - particles_.At(p.newer).position) / 2;
  } else {
    const uint8_t emitter = segments_.At(p.segment).emitter;
    if (emitter != 0) {
      cone = Length(p.position - EmitterPoint(emitter - 1));  // joined to the spout
    } else {
      ++caps;  // the rear's round cap
    }
  }
  return Envelope_TubeRadius(p.volume_ul, length, caps, cone, params_.min_radius);
}

template <class R>
Vec3<R> World<R>::EmitterPoint(int e) const {
  if (e < source_count_) return sources_[e].position;
  return containers_[e - source_count_].outflow_world;
}

template <class R>
EnvelopeEnds<R> Envelope_Ends(const World<R>& w, const Segment<R>& s, bool hold_front) {
  const Pool<KeyParticle<R>>& pool = w.particles();
  const KeyParticle<R>& f = pool.At(s.front);
  const KeyParticle<R>& r = pool.At(s.rear);
  const Vec3<R> down{R(), FromInt<R>(-1), R()};
  Vec3<R> uf = Normalize(f.position - f.previous);
  if (uf == Vec3_Zero<R>()) uf = down;
  Vec3<R> ur = Normalize(r.position - r.previous);
  if (ur == Vec3_Zero<R>()) ur = down;
  EnvelopeEnds<R> e;
  const R rf = w.TubeRadius(s.front);
  e.front = f.position + uf * rf;  // m_f = P(i,0) + a u(i,0), a = the front's radius
  if (hold_front && (s.flags & kSegmentFrontLanded) != 0 && uf.y < R()) {
    // The front entered a surface: m_f stays on it while the inflow lasts.
    R t = (s.land_y - f.position.y) / uf.y;
    t = Clamp(t, R(), FromInt<R>(50));
    e.front = f.position + uf * t;
  }
  e.rear = s.emitter != 0 ? w.EmitterPoint(s.emitter - 1)
                          : r.position - ur * w.TubeRadius(s.rear);  // m_r = P - b u
  return e;
}
template EnvelopeEnds<Fixed> Envelope_Ends(const World<Fixed>&, const Segment<Fixed>&, bool);
template EnvelopeEnds<float> Envelope_Ends(const World<float>&, const Segment<float>&, bool);
template EnvelopeEnds<double> Envelope_Ends(const World<double>&, const Segment<double>&, bool);

// Where a corner is absorbed: a container index, -1 for the ground, -2 for nowhere. A
// corner enters a container's liquid when it is inside the inner shape and below the
// surface, or when it left the inner shape through a wall or the bottom during this step
// (a fast corner must not pass through an empty container's bottom).
template <class R>
int World<R>::TargetAt(Vec3<R> corner, Vec3<R> previous, const KeyParticle<R>& p) const {
  for (int k = 0; k < container_count_; ++k) {
    const ContainerState<R>& c = containers_[k];
    if (p.origin == k + 1 && (p.flags & kParticleLeftOrigin) == 0) continue;
    // Broad phase: the corner's box this step against the container's sphere.
    const Vec3<R> d = corner - c.pose.position;
    const Vec3<R> e = previous - c.pose.position;
    const R reach = c.sphere_radius;
    if (Min(d.x, e.x) > reach || Max(d.x, e.x) < -reach || Min(d.y, e.y) > reach ||
        Max(d.y, e.y) < -reach || Min(d.z, e.z) > reach || Max(d.z, e.z) < -reach) {
      continue;
    }
    const Vec3<R> q = c.rotation.TransposeMul(d);
    if (Container_Contains(c.geometry, q)) {
      if (!(corner.y > c.pose.position.y + c.level)) return k;
      continue;
    }
    // The wall rule is not for liquid leaving the container it poured from: its ring
    // straddles that container's rim when it is made.
    if (p.origin != k + 1 && q.y < c.half_height &&
        Container_Contains(c.geometry, c.rotation.TransposeMul(e))) {
      return k;
    }
  }
  if (!(corner.y > ground_y_)) return -1;
  // Far outside any scene (a flung container): the liquid counts as spilled.
  const R far = FromInt<R>(30000);
  if (Abs(corner.x) > far || Abs(corner.z) > far || corner.y > far) return -1;
  return -2;
}

// Absorbs the corners of one particle's ring that reached a liquid or the ground (eq. 3.3)
// and returns the target of its first contact if that happened now (-2 otherwise). At first
// contact a particle may splash (MODEL.md §10) before its volume is shared out.
template <class R>
int World<R>::AbsorbCorners(KeyParticle<R>& p, const EnvelopeRing<R>& ring, bool first_of_segment) {
  const int corners = params_.corners;
  const Vec3<R> motion = p.position - p.previous;
  if (p.origin != 0 && (p.flags & kParticleLeftOrigin) == 0) {
    // Liquid poured from a container may enter it again only once its whole ring has been
    // outside the container's sphere: new outflow sits on the rim at the surface's height,
    // and its ring reaches back inside and below that surface.
    const ContainerState<R>& o = containers_[p.origin - 1];
    if (Length(p.position - o.pose.position) > o.sphere_radius + ring.radius) {
      p.flags |= kParticleLeftOrigin;
    }
  }
  // Broad phase: a particle whose ring, over this step's motion, is clear of the ground and
  // of every container's sphere has no corner to test.
  const R reach = ring.radius + Max(Abs(motion.x), Max(Abs(motion.y), Abs(motion.z)));
  bool near = !(p.position.y - reach > ground_y_);
  for (int k = 0; k < container_count_ && !near; ++k) {
    const ContainerState<R>& c = containers_[k];
    const R r = c.sphere_radius + reach;
    near =
        !(Abs(p.position.x - c.pose.position.x) > r || Abs(p.position.y - c.pose.position.y) > r ||
          Abs(p.position.z - c.pose.position.z) > r);
  }
  if (!near) return -2;
  int first_contact = -2;
  for (int k = 0; k < corners; ++k) {
    if ((p.absorbed >> k) & 1u) continue;
    const Vec3<R> corner =
        ring.center + (ring.ref * ring_cos_[k] + ring.side * ring_sin_[k]) * ring.radius;
    const int target = TargetAt(corner, corner - motion, p);
    if (target == -2) continue;
    if (p.absorbed == 0) {
      first_contact = target;
      if ((p.flags & kParticleDroplet) == 0 && droplets_.capacity() > 0) {
        Splash(p, target, first_of_segment);
      }
      p.entry_volume_ul = p.volume_ul;
    }
    const int before = __builtin_popcount(p.absorbed);
    p.absorbed = static_cast<uint16_t>(p.absorbed | (1u << k));
    // Exact a/A rule (eq. 3.3): after a of A corners, a/A of the entry volume has gone
    // (floor), so the last corner takes exactly what is left.
    const int64_t v0 = p.entry_volume_ul;
    const int64_t moved = v0 * (before + 1) / corners - v0 * before / corners;
    p.volume_ul -= static_cast<int32_t>(moved);
    if ((p.flags & kParticleDroplet) != 0) {
      droplets_ul_ -= moved;
    } else {
      falling_ul_ -= moved;
    }
    if (target == -1) {
      ground_ul_ += moved;
    } else {
      containers_[target].volume_ul += moved;
    }
  }
  return first_contact;
}

template <class R>
R World<R>::SurfaceHeight(int target) const {
  return target < 0 ? ground_y_ : containers_[target].pose.position.y + containers_[target].level;
}

template <class R>
void World<R>::Absorb() {
  const int corners = params_.corners;
  for (uint16_t ss = 1; ss <= segments_.capacity(); ++ss) {
    if (!segments_.AliveAt(ss)) continue;
    Segment<R>* seg = &segments_.At(ss);
    // Collect this step's absorptions first, then apply them: removing particles while
    // walking the rings would change the rings.
    uint16_t emptied[kMaxRingCorners * 4];
    int emptied_count = 0;
    Envelope_ForEachRing(*this, *seg, [&](const EnvelopeRing<R>& ring) {
      KeyParticle<R>& p = particles_.At(ring.slot);
      const bool first = (seg->flags & kSegmentFirstSplashDone) == 0;
      const int contact = AbsorbCorners(p, ring, first);
      if (contact != -2) {
        seg->flags |= kSegmentFirstSplashDone;  // the segment's first landing is past
        if (ring.slot == seg->front) {
          seg->flags |= kSegmentFrontLanded;
          seg->land_y = SurfaceHeight(contact);
        }
      }
      if (__builtin_popcount(p.absorbed) >= corners && emptied_count < kMaxRingCorners * 4) {
        emptied[emptied_count++] = ring.slot;
      }
    });
    for (int i = 0; i < emptied_count; ++i) RemoveParticle(emptied[i]);
  }
  // Droplets: key particles alone, landing by the same rule, never splashing again.
  for (uint16_t s = 1; s <= droplets_.capacity(); ++s) {
    if (!droplets_.AliveAt(s)) continue;
    KeyParticle<R>& p = droplets_.At(s);
    EnvelopeRing<R> ring{};
    ring.center = p.position;
    ring.normal = Normalize(p.position - p.previous);
    if (ring.normal == Vec3_Zero<R>()) ring.normal = Vec3<R>{R(), FromInt<R>(-1), R()};
    ring.ref = Envelope_Perpendicular(ring.normal);
    ring.side = Cross(ring.normal, ring.ref);
    ring.radius = DropletRadius(s) * ring_scale_;
    ring.slot = s;
    AbsorbCorners(p, ring, false);
    if (__builtin_popcount(p.absorbed) >= corners) {
      if (p.volume_ul != 0) {  // cannot happen with the exact rule; never lose liquid
        ground_ul_ += p.volume_ul;
        droplets_ul_ -= p.volume_ul;
      }
      droplets_.Destroy(droplets_.HandleAt(s));
    }
  }
}

template <class R>
R World<R>::DropletRadius(uint16_t slot) const {
  return Envelope_TubeRadius(droplets_.At(slot).volume_ul, R(), 2, R(), params_.min_radius);
}

template <class R>
uint32_t World<R>::NextRandom() {
  // xorshift32: small, fast, the same on every machine.
  uint32_t x = rng_state_;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  rng_state_ = x;
  return x;
}

template <class R>
R World<R>::RandomUnit() {
  return FromRatio<R>(NextRandom() >> 8, 1 << 24);  // [0, 1) in 2^-24 steps
}

// A splash (MODEL.md §10, eq. 3.4-3.5): a particle of volume V landing with velocity u makes
// n = ceil(V / (10 w)) droplets holding V / 10 in all (each at most w), placed at random in
// an elliptic cylinder standing on the impact point: long radius j |u_big| along u's
// horizontal direction, short radius j |u_small|, height j |u_y|, with j growing with V,
// larger for a segment's first impact and on liquid than on the ground. Thresholds: the
// first particle of a segment to land splashes above M_small, the others above M_big.
template <class R>
void World<R>::Splash(KeyParticle<R>& p, int target, bool first_of_segment) {
  const ModelParams<R>& m = params_;
  const int32_t threshold = first_of_segment ? m.splash_small_ul : m.splash_big_ul;
  if (p.volume_ul <= threshold || m.droplet_ul <= 0) return;
  const int32_t total = p.volume_ul / 10;
  int32_t n = (p.volume_ul + 10 * m.droplet_ul - 1) / (10 * m.droplet_ul);
  if (n > total) n = total;  // at least 1 µL a droplet
  if (n <= 0) return;
  const Vec3<R> u = (p.position - p.previous) * FromInt<R>(step_hz_);  // cm/s
  R j = m.splash_j * Cbrt(FromRatio<R>(p.volume_ul, 1000));
  if (first_of_segment) j = j * m.splash_first_factor;
  if (target >= 0) j = j * m.splash_liquid_factor;
  const R ux = Abs(u.x), uz = Abs(u.z), uy = Abs(u.y);
  // A nearly vertical impact still throws a crown: radii at least a fifth of j |u|.
  const R floor_r = j * Length(u) / FromInt<R>(5);
  const R long_r = Max(j * Max(ux, uz), floor_r), short_r = Max(j * Min(ux, uz), floor_r);
  const R height = Max(j * uy, Lit<R>(0.2));
  Vec3<R> e1 = Normalize(Vec3<R>{u.x, R(), u.z});
  if (e1 == Vec3_Zero<R>()) e1 = Vec3<R>{FromInt<R>(1), R(), R()};
  const Vec3<R> e2{-e1.z, R(), e1.x};
  const Vec3<R> impact{p.position.x, SurfaceHeight(target), p.position.z};
  // Launched from the impact point towards where it was placed, fast enough that the
  // highest droplets rise about the cylinder's height again: v = offset / sqrt(H / (2 g)).
  const R g = Max(Abs(gravity_.y), FromInt<R>(1));
  const R rate = Sqrt(FromInt<R>(2) * g / height);  // 1 / tau
  int32_t given = 0;
  for (int32_t i = 0; i < n; ++i) {
    const Handle h = droplets_.Create();
    if (h.IsNull()) {
      ++degrade_.droplet_pool_full;  // the rest stays in the landing particle
      break;
    }
    const int32_t share = total / n + (i < total % n ? 1 : 0);
    const R radial = Sqrt(RandomUnit());
    const Angle a{NextRandom()};
    const R up = height * (Lit<R>(0.1) + Lit<R>(0.9) * RandomUnit());
    const Vec3<R> offset = e1 * (long_r * radial * Cos<R>(a)) +
                           e2 * (short_r * radial * Sin<R>(a)) + Vec3<R>{R(), up, R()};
    KeyParticle<R>& d = *droplets_.Get(h);
    d.position = impact + offset;
    const Vec3<R> v = offset * rate;
    d.previous = d.position - v * dt_ + gdt2_ * Lit<R>(0.5);
    d.volume_ul = share;
    d.flags = kParticleDroplet;
    given += share;
    ++droplets_created_;
  }
  p.volume_ul -= given;
  falling_ul_ -= given;
  droplets_ul_ += given;
}

// Removes a particle whose volume is all gone; splits its segment if it was in the middle.
template <class R>
void World<R>::RemoveParticle(uint16_t slot) {
  KeyParticle<R>& p = particles_.At(slot);
  const uint16_t ss = p.segment;
  Segment<R>& seg = segments_.At(ss);
  if (p.volume_ul != 0) {  // cannot happen with the exact rule; never lose liquid
    ground_ul_ += p.volume_ul;
    falling_ul_ -= p.volume_ul;
    p.volume_ul = 0;
  }
  const uint16_t older = p.older, newer = p.newer;
  if (older != 0 && newer != 0) {
    if (CutAfter(ss, slot)) {  // slot is now the rear of the front part: drop it
      seg.rear = older;
      particles_.At(older).newer = 0;
    } else {  // no segment to split into: join its neighbours, the stream stays whole
      particles_.At(older).newer = newer;
      particles_.At(newer).older = older;
    }
    --seg.count;
  } else {
    if (older != 0) particles_.At(older).newer = 0;
    if (newer != 0) particles_.At(newer).older = 0;
    if (seg.front == slot) seg.front = newer;
    if (seg.rear == slot) seg.rear = older;
    --seg.count;
    if (seg.count == 0) {
      if (seg.emitter != 0) {
        emitters_[seg.emitter - 1].segment = kNullHandle;
        emitters_[seg.emitter - 1].flowed = false;
      }
      segments_.Destroy(segments_.HandleAt(ss));
    }
  }
  particles_.Destroy(particles_.HandleAt(slot));
}

// Cuts segment `ss` between particle `slot` and its newer neighbour: the newer part becomes
// a new segment that keeps the emitter (it is the part still joined to the spout).
template <class R>
bool World<R>::CutAfter(uint16_t ss, uint16_t slot) {
  KeyParticle<R>& p = particles_.At(slot);
  const uint16_t first_new = p.newer;
  if (first_new == 0) return false;
  const Handle h = segments_.Create();
  if (h.IsNull()) {
    ++degrade_.segment_pool_full;  // stays one segment: drawn joined, no liquid lost
    return false;
  }
  Segment<R>& seg = segments_.At(ss);
  Segment<R>& tail = *segments_.Get(h);
  tail.front = first_new;
  tail.rear = seg.rear;
  tail.emitter = seg.emitter;
  if (seg.emitter != 0) emitters_[seg.emitter - 1].segment = h;
  seg.emitter = 0;
  seg.rear = slot;
  p.newer = 0;
  particles_.At(first_new).older = 0;
  uint16_t n = 0;
  for (uint16_t s = first_new; s != 0; s = particles_.At(s).newer) {
    particles_.At(s).segment = h.slot();
    ++n;
  }
  tail.count = n;
  seg.count = static_cast<uint16_t>(seg.count - n);
  return true;
}

// Breaking up (3.2.3): the measure s grows with the time the stream between two neighbours
// has been falling (and so with their distance) and shrinks with their volume: s = age / T,
// T = capillary_constant * r^1.5 the Rayleigh breakup time of a jet of their tube radius r.
// Where s > S the segment is cut, so a thin trickle breaks up sooner than a thick stream.
template <class R>
void World<R>::SplitStretched() {
  for (uint16_t ss = 1; ss <= segments_.capacity(); ++ss) {
    if (!segments_.AliveAt(ss)) continue;
    for (uint16_t s = segments_.At(ss).front; s != 0;) {
      const KeyParticle<R>& p = particles_.At(s);
      const uint16_t next = p.newer;
      if (next == 0) break;
      const R radius = (TubeRadius(s) + TubeRadius(next)) / 2;
      const R breakup = params_.capillary_constant * radius * Sqrt(radius);
      const R age = dt_ * FromInt<R>(particles_.At(next).age);  // the younger one's
      if (age > params_.split_ratio * breakup) {
        CutAfter(ss, s);
        break;  // the rest is a segment of its own now, visited later or next step
      }
      s = next;
    }
  }
}

// ---- The conventional model (MODEL.md §9) ------------------------------------------------

template <class R>
R World<R>::RandomSigned() {
  return FromRatio<R>(static_cast<int64_t>(NextRandom() >> 8) - (1 << 23), 1 << 23);  // [-1, 1)
}

// Outflow becomes ceil(V / q) equal particles (q = 1000 / N µL), the volume shared out to
// the µL, spread a little around F.
template <class R>
void World<R>::EmitGrains(int e, int64_t volume_ul, Vec3<R> point, Vec3<R> velocity,
                          uint8_t origin) {
  if (volume_ul <= 0) return;
  const int64_t n = (volume_ul + grain_ul_ - 1) / grain_ul_;
  int64_t left = volume_ul;
  for (int64_t i = 0; i < n; ++i) {
    const Handle h = grains_.Create();
    if (h.IsNull()) {
      ++degrade_.particle_pool_full;
      // What found no particle waits: in the tap, or in the container it came from.
      if (origin == 0) {
        emitters_[e].backlog_ul += left;
      } else {
        containers_[origin - 1].volume_ul += left;
      }
      return;
    }
    const int64_t share = volume_ul / n + (i < volume_ul % n ? 1 : 0);
    Grain<R>& g = *grains_.Get(h);
    const Vec3<R> jitter{RandomSigned() * params_.spread, RandomSigned() * params_.spread,
                         RandomSigned() * params_.spread};
    g.position = point + jitter;
    g.previous = g.position - velocity * dt_ + gdt2_ * Lit<R>(0.5);
    g.volume_ul = static_cast<int32_t>(share);
    g.origin = origin;
    left -= share;
    falling_ul_ += share;
  }
}

template <class R>
void World<R>::MoveGrains() {
  for (uint16_t s = 1; s <= grains_.capacity(); ++s) {
    if (!grains_.AliveAt(s)) continue;
    Grain<R>& g = grains_.At(s);
    // eq. 2.1 with the random spread R(t).
    const Vec3<R> jitter{RandomSigned() * params_.spread, RandomSigned() * params_.spread,
                         RandomSigned() * params_.spread};
    const Vec3<R> next = g.position + (g.position - g.previous) + gdt2_ + jitter;
    g.previous = g.position;
    g.position = next;
  }
}

// A conventional particle converts whole when it reaches a surface (the same place test as
// a key particle's corner).
template <class R>
void World<R>::AbsorbGrains() {
  for (uint16_t s = 1; s <= grains_.capacity(); ++s) {
    if (!grains_.AliveAt(s)) continue;
    Grain<R>& g = grains_.At(s);
    KeyParticle<R> probe{};
    probe.origin = g.origin;
    if (g.origin != 0 && (g.flags & kParticleLeftOrigin) == 0) {
      const ContainerState<R>& o = containers_[g.origin - 1];
      if (Length(g.position - o.pose.position) > o.sphere_radius) g.flags |= kParticleLeftOrigin;
    }
    probe.flags = g.flags;
    const int target = TargetAt(g.position, g.previous, probe);
    if (target == -2) continue;
    if (target == -1) {
      ground_ul_ += g.volume_ul;
    } else {
      containers_[target].volume_ul += g.volume_ul;
    }
    falling_ul_ -= g.volume_ul;
    grains_.Destroy(grains_.HandleAt(s));
  }
}

template <class R>
void World<R>::Step() {
  // A source is open for the step [t, t + dt) when t lies in one of its intervals, so an
  // interval of length L at rate q emits exactly q L; poses are those at the step's end.
  const int64_t t = ScriptTime();
  ++steps_;
  for (int i = 0; i < container_count_; ++i) {
    ContainerState<R>& c = containers_[i];
    c.previous_rotation = c.rotation;
    if (c.pose_pending) {
      c.velocity = (c.pending.position - c.pose.position) * FromInt<R>(step_hz_);
      c.pose = c.pending;
      c.rotation = Mat3_FromTilt<R>(c.pose.theta, c.pose.phi, c.pose.psi);
      c.pose_pending = false;
    } else if (c.input_driven) {
      c.velocity = Vec3_Zero<R>();  // held where input left it
    } else if (c.track != nullptr) {
      UpdateTrack(&c);
    }
  }
  UpdateContainers();
  Scoop();
  MoveParticles();
  MoveGrains();
  // Sources: an exact share of the rate each step (the remainder is carried).
  for (int i = 0; i < source_count_; ++i) {
    SourceState<R>& s = sources_[i];
    bool open = s.input_open;
    if (s.has_open) {
      open = false;
      for (int k = 0; k < s.open_count; ++k) {
        if (ToMicros(s.open[k].from) <= t && t < ToMicros(s.open[k].to)) open = true;
      }
    }
    s.is_open = open;
    Emitter& em = emitters_[i];
    int64_t amount = em.backlog_ul;
    em.backlog_ul = 0;
    if (open) {
      em.accum += s.rate_ul_s;
      amount += em.accum / step_hz_;
      em.accum %= step_hz_;
    }
    if (amount > 0) emitted_ul_ += amount;
    if (model_ == ModelKind::kConventional) {
      EmitGrains(i, amount, s.position, s.velocity, 0);
    } else {
      Emit(i, amount, s.position, s.velocity, 0);
    }
    // What the pools refused is still in the tap: it was not emitted.
    if (em.backlog_ul > 0) emitted_ul_ -= em.backlog_ul;
  }
  // Containers over-full (eq. 2.12-2.14): V + U > V_m, the excess leaves at F.
  for (int i = 0; i < container_count_; ++i) {
    ContainerState<R>& c = containers_[i];
    int64_t excess = c.volume_ul + c.displaced_ul - c.max_volume_ul;
    if (excess > c.volume_ul) excess = c.volume_ul;
    Vec3<R> velocity = c.velocity;
    if (excess > 0) {
      c.volume_ul -= excess;
      // Initial velocity (MODEL.md §4): the rim point's own motion plus a small spill
      // speed along the rim's downhill direction.
      const Vec3<R> moved = c.rotation * c.outflow_local - c.previous_rotation * c.outflow_local;
      velocity = velocity + moved / dt_;
      const Vec3<R> rim_centre = c.pose.position + c.rotation * Vec3<R>{R(), c.half_height, R()};
      Vec3<R> out = c.outflow_world - rim_centre;
      out.y = R();
      velocity = velocity + Normalize(out) * params_.spill_speed;
    } else {
      excess = 0;
    }
    if (model_ == ModelKind::kConventional) {
      EmitGrains(source_count_ + i, excess, c.outflow_world, velocity, static_cast<uint8_t>(i + 1));
    } else {
      Emit(source_count_ + i, excess, c.outflow_world, velocity, static_cast<uint8_t>(i + 1));
    }
  }
  Absorb();
  AbsorbGrains();
  SplitStretched();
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
void World<R>::SetSourceOpen(int source, bool open) {
  if (source >= 0 && source < source_count_) sources_[source].input_open = open;
}

template <class R>
VolumeLedger World<R>::Ledger() const {
  VolumeLedger l{};
  l.initial_ul = initial_ul_;
  l.emitted_ul = emitted_ul_;
  for (int i = 0; i < container_count_; ++i) l.containers_ul += containers_[i].volume_ul;
  l.falling_ul = falling_ul_;
  l.droplets_ul = droplets_ul_;
  l.ground_ul = ground_ul_;
  l.error_ul = l.initial_ul + l.emitted_ul -
               (l.containers_ul + l.flows_ul + l.falling_ul + l.droplets_ul + l.ground_ul);
  return l;
}

template <class R>
uint64_t World<R>::StateHash() const {
  Hasher h;
  h.AddI64(steps_);
  h.AddU32(rng_state_);
  h.AddI64(emitted_ul_);
  h.AddI64(ground_ul_);
  h.AddI64(falling_ul_);
  h.AddI64(droplets_ul_);
  h.AddI64(droplets_created_);
  for (int i = 0; i < container_count_; ++i) {
    const ContainerState<R>& c = containers_[i];
    h.Add(c.pose.position.x);
    h.Add(c.pose.position.y);
    h.Add(c.pose.position.z);
    h.AddU32(c.pose.theta.turn);
    h.AddU32(c.pose.phi.turn);
    h.AddU32(c.pose.psi.turn);
    h.Add(c.velocity.x);
    h.Add(c.velocity.y);
    h.Add(c.velocity.z);
    h.AddI64(c.volume_ul);
    h.AddI64(c.displaced_ul);
    h.Add(c.level);
    h.AddU8(static_cast<uint8_t>((c.input_driven ? 1 : 0) | (c.pose_pending ? 2 : 0)));
  }
  for (int i = 0; i < source_count_; ++i) {
    h.AddU8(sources_[i].is_open ? 1 : 0);
    h.AddU8(sources_[i].input_open ? 1 : 0);
  }
  for (int i = 0; i < source_count_ + container_count_; ++i) {
    h.AddU32(emitters_[i].segment.bits);
    h.AddI64(emitters_[i].backlog_ul);
    h.AddI64(emitters_[i].accum);
    h.AddU8(emitters_[i].flowed ? 1 : 0);
  }
  auto add_particle = [&h](uint16_t slot, const KeyParticle<R>& p) {
    h.AddU32(slot);
    h.Add(p.position.x);
    h.Add(p.position.y);
    h.Add(p.position.z);
    h.Add(p.previous.x);
    h.Add(p.previous.y);
    h.Add(p.previous.z);
    h.AddU32(static_cast<uint32_t>(p.volume_ul));
    h.AddU32(p.absorbed);
  };
  for (uint16_t s = 1; s <= particles_.capacity(); ++s) {
    if (!particles_.AliveAt(s)) continue;
    const KeyParticle<R>& p = particles_.At(s);
    add_particle(s, p);
    h.AddU32(p.age);
    h.AddU32(static_cast<uint32_t>(p.older) << 16 | p.newer);
  }
  for (uint16_t s = 1; s <= droplets_.capacity(); ++s) {
    if (droplets_.AliveAt(s)) add_particle(s, droplets_.At(s));
  }
  for (uint16_t s = 1; s <= grains_.capacity(); ++s) {
    if (!grains_.AliveAt(s)) continue;
    const Grain<R>& g = grains_.At(s);
    h.AddU32(s);
    h.Add(g.position.x);
    h.Add(g.position.y);
    h.Add(g.position.z);
    h.AddU32(static_cast<uint32_t>(g.volume_ul));
  }
  for (uint16_t s = 1; s <= segments_.capacity(); ++s) {
    if (!segments_.AliveAt(s)) continue;
    const Segment<R>& g = segments_.At(s);
    h.AddU32(s);
    h.AddU32(static_cast<uint32_t>(g.front) << 16 | g.rear);
    h.AddU32(static_cast<uint32_t>(g.count) << 16 | static_cast<uint32_t>(g.emitter) << 8 |
             g.flags);
    h.Add(g.land_y);
  }
  return h.value();
}

template class World<Fixed>;
template class World<float>;
template class World<double>;

}  // namespace shizuku
