// Experiments with closed-form answers on the surface waves and the vortex (wave_experiments.h).
#include "platform/bench/wave_experiments.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "shizuku/scene.h"

namespace shizuku {
namespace waves_lab {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 980.665;

// A world of its own over a heap buffer (the experiments are host programs, not the core).
template <class R>
struct Run {
  SceneDesc desc{};
  std::vector<unsigned char> buffer;
  World<R> world;
  bool ok = false;

  Run(const char* text, const WaveKnobs& k) {
    SceneStatus st{};
    if (!Scene_Parse(text, std::strlen(text), "experiment.scene", &desc, &st)) {
      std::fprintf(stderr, "wave experiment: %s\n", st.message);
      return;
    }
    desc.step_hz = k.step_hz;
    desc.wave_grid = k.grid;
    buffer.resize(World<R>::BufferBytes(desc) + 64);
    if (world.Init(desc, buffer.data(), buffer.size()) != WorldError::kOk) return;
    ModelParams<R> p = world.params();
    p.wave_courant = Lit<R>(k.courant);
    p.wave_decay = Lit<R>(k.decay);
    world.SetParams(p);
    ok = true;
  }
  WaveFigures<R> Figures(int container) const {
    return WaveField_Figures(*world.surface(container));
  }
};

// A track's keys, "t x y z theta phi psi" per line, appended to `out`.
void Key(std::string* out, double t, double x, double y, double z) {
  char line[160];
  std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f 0 0 0\n", t, x, y, z);
  *out += line;
}

// The frequency of a signal from its zero crossings about its mean (linear interpolation),
// with hysteresis: a crossing counts once the signal has been beyond a fifth of its largest
// excursion on the other side, so that ripples riding on the slosh add no crossings.
double CrossingHz(const std::vector<double>& v, double dt) {
  double mean = 0, peak = 0;
  for (double x : v) mean += x;
  mean /= v.empty() ? 1 : static_cast<double>(v.size());
  for (double x : v) peak = std::max(peak, std::fabs(x - mean));
  const double band = 0.2 * peak;
  double first = -1, last = -1, pending = -1;
  int crossings = 0, side = 0;  // side: +1 or -1 once the signal has left the band
  for (size_t i = 1; i < v.size(); ++i) {
    const double a = v[i - 1] - mean, b = v[i] - mean;
    if ((a < 0) != (b < 0) && a != b) pending = (static_cast<double>(i - 1) + a / (a - b)) * dt;
    const int now = b > band ? 1 : b < -band ? -1 : 0;
    if (now != 0 && now != side) {
      if (side != 0 && pending >= 0) {
        if (first < 0) first = pending;
        last = pending;
        ++crossings;
      }
      side = now;
    }
  }
  if (crossings < 3 || last <= first) return 0;
  return (crossings - 1) / (2.0 * (last - first));
}

// Shakes container 0 of `scene` (whose track starts with `shake`) and measures after release.
template <class R>
SloshResult Shake(const std::string& scene, double release_s, double analytic_hz,
                  const WaveKnobs& k) {
  SloshResult out{};
  out.analytic_hz = analytic_hz;
  Run<R> run(scene.c_str(), k);
  if (!run.ok) return out;
  World<R>& w = run.world;
  const int release = static_cast<int>(std::lround(release_s * k.step_hz));
  const int after = 3 * k.step_hz;
  std::vector<double> signal;
  double early = 0, late = 0;
  out.finite = true;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < release + after; ++s) {
    w.Step();
    const WaveFigures<R> f = run.Figures(0);
    const double x = ToDouble(f.at_x_wall);
    if (!std::isfinite(x) || !std::isfinite(ToDouble(f.rms))) out.finite = false;
    if (s >= release) {
      signal.push_back(x);
      if (s < release + k.step_hz) early = std::max(early, std::fabs(x));
      if (s >= release + 2 * k.step_hz) late = std::max(late, std::fabs(x));
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  out.seconds_per_step =
      std::chrono::duration<double>(t1 - t0).count() / static_cast<double>(release + after);
  out.measured_hz = CrossingHz(signal, 1.0 / k.step_hz);
  out.growth = early > 0 ? late / early : 0;
  out.ledger_error_ul = w.Ledger().error_ul;
  return out;
}

// Keys of a sideways shake along x at `hz`, amplitude `amp` cm, for `seconds`, then rest.
std::string ShakeTrack(const char* name, double y, double hz, double amp, double seconds) {
  std::string t = std::string("[track ") + name + "]\n";
  const int keys = static_cast<int>(seconds * hz * 16);
  for (int i = 0; i <= keys; ++i) {
    const double time = i / (hz * 16);
    Key(&t, time, i == keys ? 0 : amp * std::sin(2 * kPi * hz * time), y, 0);
  }
  Key(&t, seconds + 10, 0, y, 0);
  return t;
}

}  // namespace

double Slosh_CylinderHz(double a, double h, double g) {
  const double k = 1.841184 / a;
  return std::sqrt(g * k * std::tanh(k * h)) / (2 * kPi);
}
double Slosh_BoxHz(double length, double h, double g) {
  const double k = kPi / length;
  return std::sqrt(g * k * std::tanh(k * h)) / (2 * kPi);
}

double Rankine_DipBelowMean(double omega, double a, double radius, double g) {
  if (a >= radius) return omega * omega * radius * radius / (4 * g);
  const double q = a / radius;
  return omega * omega * a * a / g * (1 - q * q * (0.75 + std::log(radius / a)));
}

template <class R>
SloshResult Slosh_Cylinder(double radius, double depth, const WaveKnobs& k) {
  const double height = depth + 4, hz = Slosh_CylinderHz(radius, depth);
  const double y = height / 2 + 0.3;
  char head[512];
  std::snprintf(head, sizeof head,
                "[scene]\nfeatures = waves\n[container glass]\nshape = cylinder\nradius = %.4f\n"
                "height = %.4f\nwall = 0.3\nposition = 0 %.4f 0\nvolume = %.4f\nmovable = yes\n",
                radius, height, y, kPi * radius * radius * depth);
  return Shake<R>(std::string(head) + ShakeTrack("glass", y, hz, 0.1, 1.0), 1.0, hz, k);
}

template <class R>
SloshResult Slosh_Box(double length, double width, double depth, const WaveKnobs& k) {
  const double height = depth + 4, hz = Slosh_BoxHz(length, depth);
  const double y = height / 2 + 0.5;
  char head[512];
  std::snprintf(head, sizeof head,
                "[scene]\nfeatures = waves\n[container tank]\nshape = box\nsize = %.4f %.4f %.4f\n"
                "wall = 0.5\nposition = 0 %.4f 0\nvolume = %.4f\nmovable = yes\n",
                length, height, width, y, length * width * depth);
  return Shake<R>(std::string(head) + ShakeTrack("tank", y, hz, 0.1, 1.0), 1.0, hz, k);
}

// The time (s, from the first sample) a ring's front reaches a point. A landing presses the
// surface down and pushes the liquid aside: the ring is a crest (the crater's rim, a cell or
// so ahead of the front) followed by a trough, and the front itself is the zero crossing
// between them. Without a leading crest (beyond a tenth of the largest |value|) the front
// is the trough's onset: where it first passes that tenth (linear interpolation).
double FrontTime(const std::vector<double>& v, double dt) {
  double peak = 0;
  for (double x : v) peak = std::max(peak, std::fabs(x));
  const double level = 0.1 * peak;
  size_t i = 1;
  while (i < v.size() && std::fabs(v[i]) < level) ++i;
  if (i >= v.size() || peak == 0) return 0;
  if (v[i] < 0) {
    const double a = std::fabs(v[i - 1]), b = std::fabs(v[i]);
    return (static_cast<double>(i - 1) + (b > a ? (level - a) / (b - a) : 0)) * dt;
  }
  for (++i; i < v.size(); ++i) {
    if (v[i] < 0) {
      const double a = v[i - 1], b = v[i];
      return (static_cast<double>(i - 1) + a / (a - b)) * dt;
    }
  }
  return 0;
}

template <class R>
RippleResult Ripple_Speed(double length, double width, double depth, const WaveKnobs& k) {
  RippleResult out{};
  out.analytic_cm_s = std::sqrt(kG * depth);
  const double height = depth + 3;
  char text[768];
  std::snprintf(text, sizeof text,
                "[scene]\nfeatures = waves\n[container tray]\nshape = box\nsize = %.4f %.4f %.4f\n"
                "wall = 0.5\nposition = 0 %.4f 0\nvolume = %.4f\n"
                "[source drop]\nposition = 0 %.4f 0\nrate = 30\nopen = 0.1-0.11\n",
                length, height, width, height / 2 + 0.5, length * width * depth, depth + 2.5);
  Run<R> run(text, k);
  if (!run.ok) return out;
  World<R>& w = run.world;
  const int64_t before = w.container(0).volume_ul;
  int landed = -1;
  const double near_x = length / 6, far_x = length * 5 / 12;
  std::vector<double> wall, near, far;
  // Long enough for the front to reach the wall once, not for its reflection to come back.
  const int samples = static_cast<int>(1.5 * (length / 2) / out.analytic_cm_s * k.step_hz) + 2;
  for (int s = 0; s < 4 * k.step_hz && static_cast<int>(wall.size()) < samples; ++s) {
    w.Step();
    if (landed < 0 && w.container(0).volume_ul > before) landed = s;
    if (landed < 0) continue;
    const WaveField<R>& f = *w.surface(0);
    wall.push_back(ToDouble(run.Figures(0).at_x_wall));
    near.push_back(ToDouble(WaveField_HeightAt(f, Lit<R>(near_x), R())));
    far.push_back(ToDouble(WaveField_HeightAt(f, Lit<R>(far_x), R())));
  }
  const double dt = 1.0 / k.step_hz;
  const double t_wall = FrontTime(wall, dt), t_near = FrontTime(near, dt),
               t_far = FrontTime(far, dt);
  out.measured_cm_s = t_wall > 0 ? (length / 2) / t_wall : 0;
  out.probes_cm_s = t_far > t_near ? (far_x - near_x) / (t_far - t_near) : 0;
  return out;
}

template <class R>
VortexResult Vortex_Stir(double radius, double depth, double orbit, double turns_per_s,
                         double seconds, const WaveKnobs& k) {
  VortexResult out{};
  const double height = depth + 4, rod_length = depth + 6;
  const double rod_y = 0.3 + 0.5 + rod_length / 2;  // its foot 0.5 cm above the bottom
  char head[768];
  std::snprintf(
      head, sizeof head,
      "[scene]\nfeatures = waves vortex\n[container glass]\nshape = cylinder\n"
      "radius = %.4f\nheight = %.4f\nwall = 0.3\nposition = 0 %.4f 0\nvolume = %.4f\n"
      "[rod stirrer]\nradius = 0.3\nlength = %.4f\nposition = %.4f %.4f 0\nmovable = yes\n"
      "[track stirrer]\n",
      radius, height, height / 2 + 0.3, kPi * radius * radius * depth, rod_length, orbit, rod_y);
  std::string text = head;
  const int keys = static_cast<int>(seconds * turns_per_s * 12);
  for (int i = 0; i <= keys; ++i) {
    const double t = i / (turns_per_s * 12), a = 2 * kPi * turns_per_s * t;
    Key(&text, t, orbit * std::cos(a), rod_y, -orbit * std::sin(a));
  }
  Run<R> run(text.c_str(), k);
  if (!run.ok) return out;
  World<R>& w = run.world;
  const int stir = static_cast<int>(seconds * k.step_hz);
  double surface = 0;
  for (int s = 0; s < stir; ++s) {
    w.Step();
    const WaveField<R>& f = *w.surface(0);
    if (s >= stir - k.step_hz) surface -= ToDouble(WaveField_HeightAt(f, f.centre.x, f.centre.z));
  }
  out.surface_dip = surface / k.step_hz;
  const WaveFigures<R> f = run.Figures(0);
  out.omega = ToDouble(f.omega);
  out.core = ToDouble(f.core);
  out.dip = ToDouble(f.dip);
  out.rankine_dip = Rankine_DipBelowMean(out.omega, out.core, ToDouble(w.surface(0)->radius));
  for (int s = 0; s < 4 * k.step_hz; ++s) w.Step();
  out.omega_after = ToDouble(run.Figures(0).omega);
  return out;
}

#define SHIZUKU_X(R)                                                               \
  template SloshResult Slosh_Cylinder<R>(double, double, const WaveKnobs&);        \
  template SloshResult Slosh_Box<R>(double, double, double, const WaveKnobs&);     \
  template RippleResult Ripple_Speed<R>(double, double, double, const WaveKnobs&); \
  template VortexResult Vortex_Stir<R>(double, double, double, double, double, const WaveKnobs&);
SHIZUKU_X(Fixed)
SHIZUKU_X(float)
SHIZUKU_X(double)
#undef SHIZUKU_X

}  // namespace waves_lab
}  // namespace shizuku
