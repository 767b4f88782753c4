// Measurements shared by `shizuku-bench scalars` and `knobs`: a scene run with some model
// constants changed (a Tweak), traced step by step (levels, volumes, envelope volume), timed,
// and the ballistic stream whose landing has a closed form.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "platform/bench/bench_common.h"

namespace shizuku {
namespace bench {

constexpr double kGravity = 980.665;  ///< cm/s^2, the scenes' default

/// Model constants to change from the defaults (0: keep the default).
struct Tweak {
  int step_hz = 0;          ///< steps per second (the scene's when 0)
  int corners = 0;          ///< A
  int nodes = 0;            ///< ContainerShape::nodes of every container
  double key_distance = 0;  ///< D, cm
  double split_ratio = 0;   ///< S
  int droplet_times = 0;    ///< w, the droplet's volume, this many times the default
};

/// The scene with the tweak's step rate.
inline std::unique_ptr<SceneDesc> Tweaked(const SceneDesc& desc, const Tweak& t) {
  std::unique_ptr<SceneDesc> d(new SceneDesc(desc));
  if (t.step_hz > 0) d->step_hz = t.step_hz;
  return d;
}

/// Builds the world and applies the tweak's constants (ModelParams, container nodes too).
template <class R>
void InitTweaked(WorldBox<R>* box, const SceneDesc& desc, const Tweak& t,
                 const WorldCapacity* capacity = nullptr) {
  box->Init(desc, capacity);
  World<R>& w = box->world;
  ModelParams<R> p = w.params();
  if (t.corners > 0) p.corners = t.corners;
  if (t.key_distance > 0) p.key_distance = FromDouble<R>(t.key_distance);
  if (t.split_ratio > 0) p.split_ratio = FromDouble<R>(t.split_ratio);
  if (t.nodes > 0) p.container_nodes = t.nodes;
  if (t.droplet_times > 0) p.droplet_ul *= t.droplet_times;
  w.SetParams(p);
}

/// What a traced run saw.
struct Trace {
  std::vector<std::vector<double>> level_cm;  ///< [container][step]: level after each step
  std::vector<int64_t> final_ul;              ///< each container's volume at the end
  int64_t ground_ul = 0;                      ///< ground + anything still in the air, at the end
  int64_t max_ledger_error = 0;               ///< largest |ledger error| over the steps, µL
  int ratio_steps = 0;                        ///< steps with liquid in the air
  double ratio_mean = 0, ratio_min = 0, ratio_max = 0;
  double ratio_dev_mean = 0;  ///< mean |ratio - 1|
  int peak_particles = 0;     ///< key particles (no droplets)
  double mean_particles = 0;
  int peak_segments = 0;
  int64_t steps = 0;
};

template <class R>
Trace TraceScene(const SceneDesc& desc, const Tweak& t, bool mesh_ratio) {
  std::unique_ptr<SceneDesc> d = Tweaked(desc, t);
  static WorldBox<R> box;
  InitTweaked(&box, *d, t);
  World<R>& w = box.world;
  Trace tr;
  tr.steps = SceneSteps(*d);
  tr.level_cm.assign(static_cast<size_t>(w.container_count()), std::vector<double>());
  double sum = 0, dev = 0, particles = 0;
  tr.ratio_min = 1e300;
  for (int64_t s = 0; s < tr.steps; ++s) {
    w.Step();
    for (int i = 0; i < w.container_count(); ++i)
      tr.level_cm[i].push_back(ToDouble(w.container(i).level));
    const int64_t e = w.Ledger().error_ul;
    tr.max_ledger_error = std::max(tr.max_ledger_error, e < 0 ? -e : e);
    tr.peak_particles = std::max<int>(tr.peak_particles, w.particles().count());
    tr.peak_segments = std::max<int>(tr.peak_segments, w.segments().count());
    particles += w.particles().count();
    double ratio = 0;
    if (mesh_ratio && MeshVolumeRatio(w, &ratio)) {
      ++tr.ratio_steps;
      sum += ratio;
      dev += std::fabs(ratio - 1.0);
      tr.ratio_min = std::min(tr.ratio_min, ratio);
      tr.ratio_max = std::max(tr.ratio_max, ratio);
    }
  }
  if (tr.ratio_steps > 0) {
    tr.ratio_mean = sum / tr.ratio_steps;
    tr.ratio_dev_mean = dev / tr.ratio_steps;
  } else {
    tr.ratio_min = 0;
  }
  tr.mean_particles = tr.steps > 0 ? particles / static_cast<double>(tr.steps) : 0;
  for (int i = 0; i < w.container_count(); ++i) tr.final_ul.push_back(w.container(i).volume_ul);
  const VolumeLedger l = w.Ledger();
  tr.ground_ul = l.ground_ul + l.falling_ul + l.droplets_ul + l.flows_ul;
  return tr;
}

/// Times one run of the scene: per-step microseconds of the core step, and of the step plus
/// building its draw mesh.
struct Timing {
  std::vector<double> core_us, total_us;
  double sum_us = 0;  ///< the whole run, step + mesh
};

template <class R>
Timing TimeScene(const SceneDesc& desc, const Tweak& t) {
  std::unique_ptr<SceneDesc> d = Tweaked(desc, t);
  static WorldBox<R> box;
  InitTweaked(&box, *d, t);
  World<R>& w = box.world;
  MeshBuffer& mesh = SharedMesh();
  const int64_t steps = SceneSteps(*d);
  Timing tm;
  tm.core_us.reserve(static_cast<size_t>(steps));
  tm.total_us.reserve(static_cast<size_t>(steps));
  for (int64_t s = 0; s < steps; ++s) {
    const int64_t t0 = MonotonicNs();
    w.Step();
    const int64_t t1 = MonotonicNs();
    BuildDrawMesh(w, &mesh);
    const int64_t t2 = MonotonicNs();
    tm.core_us.push_back(static_cast<double>(t1 - t0) / 1000.0);
    tm.total_us.push_back(static_cast<double>(t2 - t0) / 1000.0);
    tm.sum_us += static_cast<double>(t2 - t0) / 1000.0;
  }
  return tm;
}

// ---- Scalar types side by side ---------------------------------------------------------------

constexpr Real kReals[] = {Real::kFixed, Real::kFloat, Real::kDouble};
constexpr int kRealCount = 3;

/// The scalar type's letter in plots' labels: Q (Q16.16), f, d.
inline const char* RealLetter(Real r) {
  return r == Real::kFixed ? "Q" : r == Real::kFloat ? "f" : "d";
}

/// Calls f<R>(args...) for the scalar type `real`.
#define SHIZUKU_BENCH_AS(real, f, ...)                \
  ((real) == Real::kFloat    ? f<float>(__VA_ARGS__)  \
   : (real) == Real::kDouble ? f<double>(__VA_ARGS__) \
                             : f<Fixed>(__VA_ARGS__))

/// World::memory_bytes() of the scene's world.
template <class R>
size_t WorldBytes(const SceneDesc& desc) {
  static WorldBox<R> box;
  box.Init(desc);
  return box.world.memory_bytes();
}

// ---- Interleaved rounds -------------------------------------------------------------------

/// Calls `run(variant)` for every variant in interleaved rounds, the order reversed every
/// other round, after one warm-up call each (what the machine does to one round then lands
/// on different variants); returns each variant's results, one per round.
template <class T>
std::vector<std::vector<T>> InterleavedRounds(int variants, int rounds,
                                              const std::function<T(int)>& run) {
  std::vector<std::vector<T>> out(static_cast<size_t>(variants));
  for (int i = 0; i < variants; ++i) run(i);  // warm-up
  for (int r = 0; r < rounds; ++r) {
    for (int k = 0; k < variants; ++k) {
      const int i = r % 2 == 0 ? k : variants - 1 - k;
      out[static_cast<size_t>(i)].push_back(run(i));
    }
  }
  return out;
}

/// Timed scene runs (TimeScene) of every variant in interleaved rounds: each variant's
/// per-step medians over the rounds (StepwiseMedian), of the step and of step + mesh.
inline std::vector<Timing> InterleavedTimings(int variants, int rounds,
                                              const std::function<Timing(int)>& time) {
  const std::vector<std::vector<Timing>> runs = InterleavedRounds<Timing>(variants, rounds, time);
  std::vector<Timing> m(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::vector<double>> core, total;
    for (const Timing& t : runs[i]) {
      core.push_back(t.core_us);
      total.push_back(t.total_us);
    }
    m[i].core_us = StepwiseMedian(core);
    m[i].total_us = StepwiseMedian(total);
  }
  return m;
}

// ---- The ballistic stream -------------------------------------------------------------------

constexpr double kBallisticHeight = 40;  ///< cm above the table
constexpr double kBallisticSpeed = 60;   ///< cm/s along +x

/// Closed form: released at height h, it lands after sqrt(2 h / g) at x = v t.
inline double BallisticTime(double height = kBallisticHeight) {
  return std::sqrt(2.0 * height / kGravity);
}
inline double BallisticX(double height = kBallisticHeight) {
  return kBallisticSpeed * BallisticTime(height);
}

inline std::string BallisticScene(int hz, double height) {
  // Open for 1 ms: exactly the first step, so one particle of rate / hz.
  return Fmt(
      "[scene]\nname = ballistic\nstep_hz = %d\nduration = 2\n[source tap]\n"
      "position = 0 %.3f 0\nvelocity = %.0f 0 0\nrate = 10\nopen = 0-0.001\n",
      hz, height, kBallisticSpeed);
}

struct Landing {
  double contact_s = 0;  ///< flight time to the step whose ring first touched the table
  double cross_s = 0;    ///< flight time to the centre crossing y = 0 (see below)
  double cross_x = 0;    ///< cm, x there
  int64_t max_ledger_error = 0;
  bool ok = false;
};

/// One particle released at the end of step 1 (flight time 0) from `height` at 60 cm/s. After
/// step k its flight time is (k - 1) dt. The centre's crossing of y = 0 is found on the
/// parabola through its last three positions (Verlet's positions lie on the exact parabola
/// up to rounding, so this interpolation adds no error of its own).
template <class R>
Landing MeasureLanding(int hz, const Tweak& t, double height = kBallisticHeight) {
  std::unique_ptr<SceneDesc> desc = ParseScene(BallisticScene(hz, height), "ballistic");
  static WorldBox<R> box;
  InitTweaked(&box, *desc, t);
  World<R>& w = box.world;
  Landing l;
  const double dt = 1.0 / hz;
  std::vector<Vec3<double>> path;  // centre after each step from step 1
  bool contact = false;
  for (int k = 1; k <= 4 * hz; ++k) {
    w.Step();
    const int64_t e = w.Ledger().error_ul;
    l.max_ledger_error = std::max(l.max_ledger_error, e < 0 ? -e : e);
    if (!contact && w.ground_ul() > 0) {
      contact = true;
      l.contact_s = (k - 1) * dt;
    }
    bool alive = false;
    for (uint16_t s = 1; s <= w.particles().capacity(); ++s) {
      if (!w.particles().AliveAt(s)) continue;
      const Vec3<R> p = w.particles().At(s).position;
      path.push_back({ToDouble(p.x), ToDouble(p.y), ToDouble(p.z)});
      alive = true;
      break;
    }
    if (!alive && path.size() >= 2) {  // gone this step: its next position by Verlet
      const Vec3<double> a = path[path.size() - 2], b = path.back();
      path.push_back({2 * b.x - a.x, 2 * b.y - a.y - kGravity * dt * dt, 2 * b.z - a.z});
    }
    if (path.size() >= 3 && path.back().y <= 0 && contact) break;
    if (!alive && path.size() < 2) break;
  }
  size_t n = 0;  // one past the first sample at or below the table, with two before it
  for (size_t j = 2; j < path.size() && n == 0; ++j) {
    if (path[j].y <= 0 && path[j - 1].y > 0) n = j + 1;
  }
  if (n == 0) return l;
  const Vec3<double> p0 = path[n - 3], p1 = path[n - 2], p2 = path[n - 1];
  // Lagrange through s = 0, 1, 2: y(s) = y0 + s (y1 - y0) + s (s - 1) / 2 (y2 - 2 y1 + y0).
  auto at = [](double a, double b, double c, double s) {
    return a + s * (b - a) + s * (s - 1) / 2 * (c - 2 * b + a);
  };
  double lo = 1, hi = 2;  // y(1) > 0 >= y(2)
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    if (at(p0.y, p1.y, p2.y, mid) > 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // Sample n - 1 (s = 2) is the position after step n, flight time (n - 1) dt.
  l.cross_s = (static_cast<double>(n - 3) + lo) * dt;
  l.cross_x = at(p0.x, p1.x, p2.x, lo);
  l.ok = contact;
  return l;
}

/// Largest |a - b| over equal times: `a` after each step at a_hz, `b` at b_hz (a multiple).
inline double MaxDifferenceAtEqualTimes(const std::vector<double>& a, int a_hz,
                                        const std::vector<double>& b, int b_hz) {
  const size_t f = static_cast<size_t>(b_hz / a_hz);
  double m = 0;
  for (size_t k = 1; k <= a.size() && k * f <= b.size(); ++k) {
    m = std::max(m, std::fabs(a[k - 1] - b[k * f - 1]));
  }
  return m;
}

}  // namespace bench
}  // namespace shizuku
