// The defaults of a world: pool capacities from a scene, and the model's constants.
#include "shizuku/world.h"

namespace shizuku {

namespace {

// The highest a container's centre goes: where it starts, or its track's highest key
// (cm x 10^6).
int64_t HighestCentreE6(const SceneDesc& desc, const ContainerDesc& d) {
  int64_t top = d.position.y.e6;
  for (int k = 0; k < d.track_count; ++k) {
    const int64_t y = desc.track_keys[d.track_first + k].position.y.e6;
    if (y > top) top = y;
  }
  return top;
}

}  // namespace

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
    const int64_t top = HighestCentreE6(desc, d);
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
  // Splash groups: a splash takes one slot, not n; 64 are a second of one splash a step.
  if ((desc.features & kFeatureSplashGroups) != 0 && c.droplets > 0) {
    c.droplets = 64;
    c.groups = 1;
  }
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
      const int64_t top = HighestCentreE6(desc, desc.containers[i]);
      ml += 300000 * fall_steps(top) / (desc.step_hz > 0 ? desc.step_hz : 60) + 5000;
    }
    const int64_t n = desc.particles_per_ml > 0 ? desc.particles_per_ml : 10;
    const int64_t grains = n * ml / 1000;
    c.grains = static_cast<uint16_t>(grains > 65000 ? 65000 : grains < 64 ? 64 : grains);
    c.particles = 0;
    c.segments = 0;
    c.droplets = 0;
    c.groups = 0;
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
  p.stream_shed = R();  // off; a scene's stream_shed sets it (World::Init)
  // A liquid cylinder longer than its circumference is unstable (Plateau-Rayleigh).
  p.shed_stretch = Lit<R>(6.283185307179586);
  p.spread = Lit<R>(0.01);
  p.container_nodes = kContainerDefaultNodes;
  // Waves: sub-steps within Courant 0.6 (the 2D scheme's bound is 1/sqrt 2); a glass's
  // sloshing dies down in a few seconds (water in a 4 cm glass: about 3 s to 1/e, from the
  // wall and contact-line damping; docs/model.md).
  p.wave_courant = Lit<R>(0.6);
  p.wave_decay = Lit<R>(3.0);
  p.impact_factor = Lit<R>(0.15);
  p.rod_drag = Lit<R>(1.2);
  p.viscosity = Lit<R>(0.01);
  p.core_time = Lit<R>(0.5);
  p.splash_groups = 0;  // per droplet (the thesis's choice); `groups` in a scene sets 1
  p.corner_hints = 1;
  return p;
}
template ModelParams<Fixed> World_DefaultParams<Fixed>();
template ModelParams<float> World_DefaultParams<float>();
template ModelParams<double> World_DefaultParams<double>();

}  // namespace shizuku
