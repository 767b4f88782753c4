// `shizuku-bench waves`: the surface waves' and the vortex's knobs (waves.h), cost against
// error, Fixed, float and double side by side in one run; and what waves cost `lab`.
//
//  knobs   wave_grid 8..32 cells per side, wave_courant 0.25..0.7, wave_decay 1..10 s and the
//          step rate 30..240 Hz, one at a time, the others at their defaults (16, 0.5, 3 s,
//          60 Hz).
//  cost    µs per step (World::Step + the draw mesh) of the built-in `slosh` with the knob
//          applied: each step's median over interleaved rounds of every (setting, scalar type)
//          of the knob, then the median over the steps; µs per simulated second; the sub-steps
//          per step; bytes of the glass's surface (slosh's world with `waves` less without).
//  errors  (wave_experiments.h) the first sloshing mode's frequency of a cylinder (a 4, h 8) and
//          of a box (L 20 x 10, h 5) against linear theory, a ripple's speed in a 1 cm tray
//          (30 x 20) against sqrt(g d) (arrival at the wall; between two probes), a stirred
//          glass's dip (reported; the drawn surface at the axis) against the Rankine vortex of
//          its omega and core (Vortex_Stir(4, 8, 2, 2, 8)), and the `slosh` scene's frequency and
//          the 1/e time of its amplitude envelope against wave_decay (MeasureSlosh below).
//  lab     `lab` (which lists waves) as it is and with `waves` removed from its features, in
//          turn (interleaved): step medians, their ratio (target <= 2x), the world's bytes with
//          and without (target <= 64 KiB), for each scalar type.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "platform/bench/bench_measure.h"
#include "platform/bench/bench_models.h"
#include "platform/bench/bench_svg.h"
#include "platform/bench/wave_experiments.h"

namespace shizuku {
namespace bench {
namespace {

using waves_lab::WaveKnobs;

/// Runs `time(variant)` for every variant in interleaved rounds (InterleavedRounds); returns
/// each variant's per-step medians over the rounds (StepwiseMedian).
std::vector<std::vector<double>> Interleaved(int variants, int rounds,
                                             const std::function<std::vector<double>(int)>& time) {
  const auto samples = InterleavedRounds<std::vector<double>>(variants, rounds, time);
  std::vector<std::vector<double>> m;
  for (const auto& s : samples) m.push_back(StepwiseMedian(s));
  return m;
}

/// The scene with the knobs' grid and step rate.
std::unique_ptr<SceneDesc> WithKnobs(const SceneDesc& desc, const WaveKnobs& k) {
  std::unique_ptr<SceneDesc> d(new SceneDesc(desc));
  d->step_hz = k.step_hz;
  d->wave_grid = k.grid;
  return d;
}

/// Builds the world of `desc` and sets the knobs' wave_courant and wave_decay (as the
/// experiments do).
template <class R>
void InitWithKnobs(WorldBox<R>* box, const SceneDesc& desc, const WaveKnobs& k) {
  box->Init(desc);
  ModelParams<R> p = box->world.params();
  p.wave_courant = Lit<R>(k.courant);
  p.wave_decay = Lit<R>(k.decay);
  box->world.SetParams(p);
}

// ---- cost -----------------------------------------------------------------------------------

struct SloshRun {
  std::vector<double> total_us;
  int substeps = 0;  ///< container 0's sub-steps per step (the largest seen)
};

/// One timed run of the scene with the knobs: per-step µs of World::Step + the draw mesh.
template <class R>
SloshRun TimeRun(const SceneDesc& scene, const WaveKnobs& k) {
  std::unique_ptr<SceneDesc> d = WithKnobs(scene, k);
  static WorldBox<R> box;
  InitWithKnobs(&box, *d, k);
  World<R>& w = box.world;
  MeshBuffer& mesh = SharedMesh();
  const int64_t steps = SceneSteps(*d);
  SloshRun run;
  run.total_us.reserve(static_cast<size_t>(steps));
  for (int64_t s = 0; s < steps; ++s) {
    const int64_t t0 = MonotonicNs();
    w.Step();
    BuildDrawMesh(w, &mesh);
    const int64_t t1 = MonotonicNs();
    run.total_us.push_back(static_cast<double>(t1 - t0) / 1000.0);
    if (w.surface(0) != nullptr) run.substeps = std::max(run.substeps, w.surface(0)->substeps);
  }
  return run;
}

SloshRun TimeRunAs(Real real, const SceneDesc& slosh, const WaveKnobs& k) {
  switch (real) {
    case Real::kFloat:
      return TimeRun<float>(slosh, k);
    case Real::kDouble:
      return TimeRun<double>(slosh, k);
    case Real::kFixed:
      break;
  }
  return TimeRun<Fixed>(slosh, k);
}

/// World::memory_bytes() of the scene after Init, with its features less `remove`.
template <class R>
size_t WorldBytes(const SceneDesc& desc, uint32_t remove, int grid) {
  std::unique_ptr<SceneDesc> d(new SceneDesc(desc));
  d->features &= ~remove;
  d->wave_grid = grid;
  static WorldBox<R> box;
  box.Init(*d);
  return box.world.memory_bytes();
}

size_t WorldBytesAs(Real real, const SceneDesc& desc, uint32_t remove, int grid) {
  switch (real) {
    case Real::kFloat:
      return WorldBytes<float>(desc, remove, grid);
    case Real::kDouble:
      return WorldBytes<double>(desc, remove, grid);
    case Real::kFixed:
      break;
  }
  return WorldBytes<Fixed>(desc, remove, grid);
}

/// sizeof(WaveField<R>) and sizeof(R).
size_t FieldBytes(Real real) {
  return real == Real::kFixed   ? sizeof(WaveField<Fixed>)
         : real == Real::kFloat ? sizeof(WaveField<float>)
                                : sizeof(WaveField<double>);
}

// ---- the slosh's envelope ---------------------------------------------------------------------

struct SloshFit {
  double decay_s = 0;  ///< the fitted 1/e time of the amplitude envelope
  double hz = 0;       ///< the frequency from the half-cycles' crossing times
  int half_cycles = 0;
};

/// Least-squares slope of y against x.
double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0;
}

/// The built-in `slosh` (the glass of Slosh_Cylinder: a 4, h 8) after its shaking stops
/// (1.18 s), from 0.3 s after that over 2 x wave_decay (3..8 s): the wall signal's half-cycles
/// with hysteresis (a sign change counts once the signal has gone a quarter of the last
/// half-cycle's peak beyond zero, so that the higher modes' ripple about a zero crossing does
/// not count twice). The crossing times give the frequency (least squares); the half-cycles'
/// peaks |x| (above 1e-3 cm) give the 1/e time of the envelope, ln|x| = a - t / tau. The
/// damping acts on every mode alike, so the envelope of the mixture decays at tau too.
template <class R>
SloshFit MeasureSlosh(const SceneDesc& slosh, const WaveKnobs& k) {
  std::unique_ptr<SceneDesc> d = WithKnobs(slosh, k);
  static WorldBox<R> box;
  InitWithKnobs(&box, *d, k);
  World<R>& w = box.world;
  const double start = 1.5, window = std::min(8.0, std::max(3.0, 2.0 * k.decay));
  const int first = static_cast<int>(std::lround(start * k.step_hz));
  const int last = static_cast<int>(std::lround((start + window) * k.step_hz));
  std::vector<double> t, x;
  for (int s = 1; s <= last; ++s) {
    w.Step();
    if (s < first || w.surface(0) == nullptr) continue;
    t.push_back(static_cast<double>(s) / k.step_hz);
    x.push_back(ToDouble(WaveField_Figures(*w.surface(0)).at_x_wall));
  }
  std::vector<double> crossing, index, peak_t, peak_ln;
  bool positive = !x.empty() && x[0] > 0;
  double peak = x.empty() ? 0 : std::fabs(x[0]), peak_at = 0, candidate = -1;
  for (size_t i = 1; i < x.size(); ++i) {
    if ((x[i] > 0) == positive) {
      candidate = -1;  // back on this half-cycle's side: the sign change was ripple
      if (std::fabs(x[i]) > peak) peak = std::fabs(x[i]), peak_at = t[i];
      continue;
    }
    if (candidate < 0) {
      const double a = x[i - 1], b = x[i];
      candidate = t[i - 1] + (t[i] - t[i - 1]) * (a != b ? a / (a - b) : 0.5);
    }
    if (std::fabs(x[i]) < 0.25 * peak) continue;
    // A new half-cycle from `candidate`; the one it ends is whole if it began at a crossing.
    if (!crossing.empty() && peak > 1e-3) {
      peak_t.push_back(peak_at);
      peak_ln.push_back(std::log(peak));
    }
    index.push_back(static_cast<double>(crossing.size()));
    crossing.push_back(candidate);
    positive = x[i] > 0;
    peak = std::fabs(x[i]);
    peak_at = t[i];
    candidate = -1;
  }
  SloshFit fit;
  fit.half_cycles = static_cast<int>(crossing.size());
  if (crossing.size() >= 4) {
    const double half_period = Slope(index, crossing);
    fit.hz = half_period > 0 ? 0.5 / half_period : 0;
  }
  if (peak_t.size() >= 4) {
    const double slope = Slope(peak_t, peak_ln);
    fit.decay_s = slope < 0 ? -1.0 / slope : 0;
  }
  return fit;
}

// ---- errors ---------------------------------------------------------------------------------

struct Errors {
  double cylinder_hz = 0, box_hz = 0, ripple_cm_s = 0, dip_cm = 0;  ///< measured
  double cylinder_ref = 0, box_ref = 0, ripple_ref = 0, dip_ref = 0;
  double cylinder_growth = 0, box_growth = 0;
  double vortex_omega = 0, vortex_core = 0;
  int64_t ledger_error_ul = 0;
  bool finite = true;
  double ripple_probes_cm_s = 0;
  double surface_dip_cm = 0;  ///< the drawn surface at the vortex's axis
  SloshFit slosh;             ///< the built-in slosh's frequency and decay
};

/// (measured / ref - 1) in %; NaN when nothing was measured (an experiment gives 0 when its
/// signal never showed what it looks for, such as a ripple's front).
double RelPercent(double measured, double ref) {
  return ref != 0 && measured != 0 ? (measured / ref - 1.0) * 100.0 : std::nan("");
}

template <class R>
Errors ErrorsOf(const SceneDesc& slosh, const WaveKnobs& k) {
  Errors e;
  const waves_lab::SloshResult c = waves_lab::Slosh_Cylinder<R>(4, 8, k);
  const waves_lab::SloshResult b = waves_lab::Slosh_Box<R>(20, 10, 5, k);
  const waves_lab::RippleResult r = waves_lab::Ripple_Speed<R>(30, 20, 1, k);
  const waves_lab::VortexResult v = waves_lab::Vortex_Stir<R>(4, 8, 2, 2, 8, k);
  e.cylinder_hz = c.measured_hz;
  e.cylinder_ref = c.analytic_hz;
  e.cylinder_growth = c.growth;
  e.box_hz = b.measured_hz;
  e.box_ref = b.analytic_hz;
  e.box_growth = b.growth;
  e.ripple_cm_s = r.measured_cm_s;
  e.ripple_ref = r.analytic_cm_s;
  e.dip_cm = v.dip;
  e.dip_ref = v.rankine_dip;
  e.vortex_omega = v.omega;
  e.vortex_core = v.core;
  e.ledger_error_ul = std::max(std::llabs(c.ledger_error_ul), std::llabs(b.ledger_error_ul));
  e.finite = c.finite && b.finite;
  e.ripple_probes_cm_s = r.probes_cm_s;
  e.surface_dip_cm = v.surface_dip;
  e.slosh = MeasureSlosh<R>(slosh, k);
  return e;
}

Errors ErrorsOf(Real real, const SceneDesc& slosh, const WaveKnobs& k) {
  switch (real) {
    case Real::kFloat:
      return ErrorsOf<float>(slosh, k);
    case Real::kDouble:
      return ErrorsOf<double>(slosh, k);
    case Real::kFixed:
      break;
  }
  return ErrorsOf<Fixed>(slosh, k);
}

Errors ErrorsAs(Real real, const SceneDesc& slosh, const WaveKnobs& k) {
  // The experiments are deterministic: each knob's default setting is measured once.
  static std::vector<std::pair<std::string, Errors>> done;
  const std::string key =
      Fmt("%d %d %d %.6g %.6g", static_cast<int>(real), k.grid, k.step_hz, k.courant, k.decay);
  for (const auto& d : done)
    if (d.first == key) return d.second;
  done.push_back({key, ErrorsOf(real, slosh, k)});
  return done.back().second;
}

// ---- the knobs ------------------------------------------------------------------------------

struct Knob {
  const char* name;
  std::vector<WaveKnobs> settings;
  std::vector<std::string> labels;
};

std::vector<Knob> AllKnobs() {
  std::vector<Knob> knobs;
  const WaveKnobs def;
  Knob grid{"wave_grid", {}, {}};
  for (int n : {8, 12, 16, 24, 32}) {
    WaveKnobs k = def;
    k.grid = n;
    grid.settings.push_back(k);
    grid.labels.push_back(Fmt("%d", n));
  }
  Knob courant{"wave_courant", {}, {}};
  for (double c : {0.25, 0.5, 0.6, 0.65}) {
    WaveKnobs k = def;
    k.courant = c;
    courant.settings.push_back(k);
    courant.labels.push_back(Fmt("%g", c));
  }
  Knob decay{"wave_decay", {}, {}};
  for (double s : {1.0, 3.0, 10.0}) {
    WaveKnobs k = def;
    k.decay = s;
    decay.settings.push_back(k);
    decay.labels.push_back(Fmt("%g s", s));
  }
  Knob rate{"step rate", {}, {}};
  for (int hz : {30, 60, 120, 240}) {
    WaveKnobs k = def;
    k.step_hz = hz;
    rate.settings.push_back(k);
    rate.labels.push_back(Fmt("%d Hz", hz));
  }
  knobs.push_back(grid);
  knobs.push_back(courant);
  knobs.push_back(decay);
  knobs.push_back(rate);
  return knobs;
}

struct Row {
  std::string knob, setting;
  Real real;
  WaveKnobs k;
  double us_per_step = 0, us_per_second = 0;
  int substeps = 0;
  size_t surface_bytes = 0;
  Errors e;
};

/// The error columns: what each measures, its value (signed, %) in a row, and whether the
/// plot has a panel for it.
struct ErrorColumn {
  const char* title;
  const char* header;
  double (*of)(const Row&);
  bool plotted;
};
const ErrorColumn kErrorColumns[] = {
    {"cylinder slosh Hz", "cylinder Hz %",
     [](const Row& r) { return RelPercent(r.e.cylinder_hz, r.e.cylinder_ref); }, true},
    {"slosh scene Hz (hysteresis)", "slosh Hz % (hyst.)",
     [](const Row& r) { return RelPercent(r.e.slosh.hz, r.e.cylinder_ref); }, false},
    {"box slosh Hz", "box Hz %", [](const Row& r) { return RelPercent(r.e.box_hz, r.e.box_ref); },
     true},
    {"ripple speed (wall)", "ripple wall %",
     [](const Row& r) { return RelPercent(r.e.ripple_cm_s, r.e.ripple_ref); }, true},
    {"ripple speed (probes)", "ripple probes %",
     [](const Row& r) { return RelPercent(r.e.ripple_probes_cm_s, r.e.ripple_ref); }, false},
    {"vortex dip (reported)", "vortex dip %",
     [](const Row& r) { return RelPercent(r.e.dip_cm, r.e.dip_ref); }, false},
    {"vortex dip (drawn surface)", "surface dip %",
     [](const Row& r) { return RelPercent(r.e.surface_dip_cm, r.e.dip_ref); }, true},
    {"decay 1/e time", "decay %",
     [](const Row& r) { return RelPercent(r.e.slosh.decay_s, r.k.decay); }, true},
};

void KnobRows(const Options& o, const SceneDesc& slosh, const Knob& knob, std::vector<Row>* rows) {
  const int settings = static_cast<int>(knob.settings.size());
  const int variants = settings * kRealCount;
  std::vector<int> substeps(static_cast<size_t>(variants), 0);
  const std::vector<std::vector<double>> steps = Interleaved(variants, RoundsOf(o), [&](int v) {
    const SloshRun run = TimeRunAs(kReals[v % kRealCount], slosh,
                                   knob.settings[static_cast<size_t>(v / kRealCount)]);
    substeps[static_cast<size_t>(v)] = run.substeps;
    return run.total_us;
  });
  for (int v = 0; v < variants; ++v) {
    const size_t setting = static_cast<size_t>(v / kRealCount);
    const WaveKnobs& k = knob.settings[setting];
    const Real real = kReals[v % kRealCount];
    Row r;
    r.knob = knob.name;
    r.setting = knob.labels[setting];
    r.real = real;
    r.k = k;
    const std::vector<double>& s = steps[static_cast<size_t>(v)];
    r.us_per_step = Median(s);
    r.us_per_second = Mean(s) * k.step_hz;
    r.substeps = substeps[static_cast<size_t>(v)];
    r.surface_bytes = WorldBytesAs(real, slosh, 0, k.grid) -
                      WorldBytesAs(real, slosh, kFeatureWaves | kFeatureVortex, k.grid);
    r.e = ErrorsAs(real, slosh, k);
    rows->push_back(r);
  }
}

// ---- lab with and without waves ---------------------------------------------------------------

/// A variant of `lab`: its waves as they are, removed, or with other knobs.
struct LabVariant {
  std::string name;
  bool waves;
  int grid;  ///< 0: the scene's
  double courant;
};

std::vector<double> TimeLabAs(Real real, const SceneDesc& lab, const LabVariant& v) {
  std::unique_ptr<SceneDesc> d(new SceneDesc(lab));
  if (!v.waves) d->features &= ~static_cast<uint32_t>(kFeatureWaves);
  WaveKnobs k;
  k.step_hz = lab.step_hz;
  k.grid = v.grid > 0 ? v.grid : lab.wave_grid;
  k.courant = v.courant;
  switch (real) {
    case Real::kFloat:
      return TimeRun<float>(*d, k).total_us;
    case Real::kDouble:
      return TimeRun<double>(*d, k).total_us;
    case Real::kFixed:
      break;
  }
  return TimeRun<Fixed>(*d, k).total_us;
}

void Lab(const Options& o, Report* report) {
  std::unique_ptr<SceneDesc> lab = LoadBuiltin("lab");
  if ((lab->features & kFeatureWaves) == 0) {
    std::printf("\nlab does not list waves: nothing to compare\n");
    return;
  }
  const WaveKnobs def;
  const std::vector<LabVariant> variants = {
      {Fmt("as it is (wave_grid %d)", lab->wave_grid), true, 0, def.courant},
      {"without waves", false, 0, def.courant},
      {"wave_grid 12", true, 12, def.courant},
      {"wave_grid 8", true, 8, def.courant},
      {"wave_grid 8, courant 0.7", true, 8, 0.7},
  };
  const int nv = static_cast<int>(variants.size());
  const std::vector<std::vector<double>> steps =
      Interleaved(nv * kRealCount, RoundsOf(o), [&](int i) {
        return TimeLabAs(kReals[i / nv], *lab, variants[static_cast<size_t>(i % nv)]);
      });
  report->csv +=
      "\npart,real,variant,median_us,p99_us,mean_us,ratio_median,ratio_mean,world_bytes\n";
  Table t({"real", "lab", "median us", "p99 us", "mean us", "median / without", "mean / without",
           "world bytes", "target <= 2x"});
  for (int r = 0; r < kRealCount; ++r) {
    const std::vector<double>& base = steps[static_cast<size_t>(r * nv + 1)];
    const double base_median = Median(base), base_mean = Mean(base);
    for (int v = 0; v < nv; ++v) {
      const LabVariant& lv = variants[static_cast<size_t>(v)];
      const std::vector<double>& s = steps[static_cast<size_t>(r * nv + v)];
      const double median = Median(s), mean = Mean(s);
      const double ratio = median / base_median, mean_ratio = mean / base_mean;
      const size_t bytes =
          WorldBytesAs(kReals[r], *lab, lv.waves ? 0u : static_cast<uint32_t>(kFeatureWaves),
                       lv.grid > 0 ? lv.grid : lab->wave_grid);
      t.Add({RealText(kReals[r]), lv.name, Fmt("%.3g", median), Fmt("%.3g", Quantile(s, 0.99)),
             Fmt("%.3g", mean), lv.waves ? Fmt("%.2fx", ratio) : "1",
             lv.waves ? Fmt("%.2fx", mean_ratio) : "1", Fmt("%zu", bytes),
             lv.waves ? (ratio <= 2.0 ? "PASS" : "MISS") : ""});
      const std::string name =
          lv.name.find(',') == std::string::npos ? lv.name : '"' + lv.name + '"';
      report->csv += Fmt("lab,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%zu\n", RealText(kReals[r]),
                         name.c_str(), median, Quantile(s, 0.99), mean, ratio, mean_ratio, bytes);
      if (v != 0) continue;  // the targets are the scene as it is
      const bool ratio_ok = ratio <= 2.0;
      report->targets.push_back(
          {Fmt("lab: step median with waves / without (%s)", RealText(kReals[r])), "<= 2x",
           Fmt("%.2fx (%.3g / %.3g us)", ratio, median, base_median), ratio_ok,
           ratio_ok ? Fmt("margin %.2fx; mean %.2fx", 2.0 - ratio, mean_ratio)
                    : Fmt("over by %.2fx; mean %.2fx", ratio - 2.0, mean_ratio)});
      const size_t limit = 64 * 1024;
      const size_t without = WorldBytesAs(kReals[r], *lab, kFeatureWaves, lab->wave_grid);
      const bool bytes_ok = bytes <= limit;
      report->targets.push_back({Fmt("lab world with waves (%s)", RealText(kReals[r])),
                                 "<= 65536 bytes (64 KiB)",
                                 Fmt("%zu bytes (without: %zu)", bytes, without), bytes_ok,
                                 bytes_ok ? Fmt("margin %zu bytes", limit - bytes)
                                          : Fmt("over by %zu bytes", bytes - limit)});
    }
  }
  std::printf(
      "\n### waves: lab (features %s; %d containers) as it is, without `waves`, and with other "
      "wave knobs, in turn (%d interleaved rounds; us of step + mesh, over each step's median)"
      "\n\n%s",
      FeaturesText(lab->features).c_str(), lab->container_count, RoundsOf(o), t.Markdown().c_str());
}

}  // namespace

void Waves(const Options& o, Report* report) {
  std::unique_ptr<SceneDesc> slosh = LoadBuiltin("slosh");
  const std::vector<Knob> knobs = AllKnobs();
  std::vector<Row> rows;
  for (const Knob& knob : knobs) KnobRows(o, *slosh, knob, &rows);

  report->csv =
      "knob,setting,real,grid,step_hz,courant,decay_s,us_per_step,us_per_sim_s,substeps,"
      "surface_bytes,cylinder_hz,cylinder_ref_hz,slosh_hz,box_hz,box_ref_hz,ripple_wall_cm_s,"
      "ripple_probes_cm_s,ripple_ref_cm_s,dip_cm,surface_dip_cm,rankine_dip_cm,decay_measured_s";
  for (const ErrorColumn& c : kErrorColumns) report->csv += "," + std::string(c.title) + " %";
  report->csv += ",cylinder_growth,box_growth,vortex_omega,vortex_core_cm,ledger_error_ul\n";
  for (const Row& r : rows) {
    report->csv += Fmt(
        "%s,%s,%s,%d,%d,%g,%g,%.6g,%.6g,%d,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
        "%.6g,%.6g",
        r.knob.c_str(), r.setting.c_str(), RealText(r.real), r.k.grid, r.k.step_hz, r.k.courant,
        r.k.decay, r.us_per_step, r.us_per_second, r.substeps, r.surface_bytes, r.e.cylinder_hz,
        r.e.cylinder_ref, r.e.slosh.hz, r.e.box_hz, r.e.box_ref, r.e.ripple_cm_s,
        r.e.ripple_probes_cm_s, r.e.ripple_ref, r.e.dip_cm, r.e.surface_dip_cm, r.e.dip_ref,
        r.e.slosh.decay_s);
    for (const ErrorColumn& c : kErrorColumns) {
      report->csv += std::isnan(c.of(r)) ? std::string(",") : Fmt(",%.6g", c.of(r));
    }
    report->csv +=
        Fmt(",%.4g,%.4g,%.6g,%.6g,%lld\n", r.e.cylinder_growth, r.e.box_growth, r.e.vortex_omega,
            r.e.vortex_core, static_cast<long long>(r.e.ledger_error_ul));
  }

  std::printf(
      "\nCost: us per step (World::Step + the draw mesh) of `slosh` (6 s), the median of each "
      "step's median over %d interleaved rounds of every setting and scalar type of the knob; "
      "per simulated second: the mean step x the rate. Errors, signed, %% of the closed form: "
      "the first sloshing mode of a cylinder (a 4, h 8: %.4f Hz; Slosh_Cylinder, and the "
      "`slosh` scene's same glass with hysteresis crossings) and of a box (L 20, h 5: %.4f Hz), "
      "a ripple's speed in a 1 cm tray against sqrt(g d) = %.2f cm/s (its arrival at the wall; "
      "between two probes), the stirred glass's dip (as reported, and the drawn surface at the "
      "axis over the last second of stirring) against the Rankine vortex of its omega and core, "
      "and the `slosh` scene's 1/e amplitude time against wave_decay ('none': the experiment "
      "found nothing to time). Growth: the "
      "largest wall displacement in the third second after release over that in the first "
      "(e^(-2 / decay) = %.2f at the default). Defaults: grid %d, courant %g, decay %g s, %d Hz.\n",
      RoundsOf(o), waves_lab::Slosh_CylinderHz(4, 8), waves_lab::Slosh_BoxHz(20, 5),
      std::sqrt(kGravity * 1.0), std::exp(-2.0 / WaveKnobs().decay), WaveKnobs().grid,
      WaveKnobs().courant, WaveKnobs().decay, WaveKnobs().step_hz);
  std::vector<PlotPanel> panels;
  int plotted = 0;
  for (const ErrorColumn& c : kErrorColumns) plotted += c.plotted ? 1 : 0;
  for (const Knob& knob : knobs) {
    std::vector<std::string> header = {"setting",      "real",      "us/step",
                                       "us per sim s", "sub-steps", "surface bytes"};
    for (const ErrorColumn& c : kErrorColumns) header.push_back(c.header);
    header.push_back("decay 1/e s");
    header.push_back("growth (cyl, box)");
    Table t(header);
    const bool rate = std::string(knob.name) == "step rate";
    std::vector<PlotPanel> kp;
    for (const ErrorColumn& c : kErrorColumns) {
      if (!c.plotted) continue;
      PlotPanel p;
      p.title = std::string(knob.name) + ": " + c.title;
      p.x_unit = rate ? "cost: us per simulated s (slosh)" : "cost: us per step (slosh)";
      p.y_unit = "|error| %";
      kp.push_back(p);
    }
    for (const Row& r : rows) {
      if (r.knob != knob.name) continue;
      std::vector<std::string> cells = {r.setting,
                                        RealText(r.real),
                                        Fmt("%.3g", r.us_per_step),
                                        Fmt("%.4g", r.us_per_second),
                                        Fmt("%d", r.substeps),
                                        Fmt("%zu", r.surface_bytes)};
      for (const ErrorColumn& c : kErrorColumns) cells.push_back(Signed(c.of(r)));
      cells.push_back(Fmt("%.3g", r.e.slosh.decay_s));
      cells.push_back(Fmt("%.2f, %.2f", r.e.cylinder_growth, r.e.box_growth));
      t.Add(cells);
      const double cost = rate ? r.us_per_second : r.us_per_step;
      size_t panel = 0;
      for (const ErrorColumn& c : kErrorColumns) {
        if (!c.plotted) continue;
        const double e = c.of(r);
        if (!std::isnan(e)) {  // nothing measured: no point
          kp[panel].points.push_back(
              {r.setting + "/" + RealLetter(r.real), cost, std::fabs(e), false});
        }
        ++panel;
      }
    }
    for (PlotPanel& p : kp) {
      ParetoFront(&p.points);
      panels.push_back(p);
    }
    std::printf("\n### waves: %s (fixed, float, double; the other knobs at their defaults)\n\n%s",
                knob.name, t.Markdown().c_str());
  }
  int64_t ledger = 0;
  bool finite = true;
  for (const Row& r : rows) {
    ledger = std::max<int64_t>(ledger, r.e.ledger_error_ul);
    finite = finite && r.e.finite;
  }
  std::printf(
      "\nEvery sloshing run: volume ledger error at the end %lld uL at most; every wave "
      "figure finite: %s.\n",
      static_cast<long long>(ledger), finite ? "yes" : "NO");
  // Bytes of one surface against N: sizeof(WaveField) + N^2 (3 int32 + 2 R + 1 wet byte).
  Table mem({"N", "fixed", "float", "double", "formula fixed, float", "formula double"});
  for (int n : {8, 12, 16, 24, 32}) {
    std::vector<std::string> cells = {Fmt("%d", n)};
    for (Real real : kReals) {
      cells.push_back(Fmt(
          "%zu", WorldBytesAs(real, *slosh, 0, n) - WorldBytesAs(real, *slosh, kFeatureWaves, n)));
    }
    for (Real real : {Real::kFixed, Real::kDouble}) {
      cells.push_back(Fmt("%zu", FieldBytes(real) + static_cast<size_t>(n * n) * (5 * 4 + 1)));
    }
    mem.Add(cells);
  }
  std::printf(
      "\n### waves: bytes of one container's surface (slosh's world with `waves` less without)"
      "\n\n%s\nformula: sizeof(WaveField) + N^2 (5 x 4 + 1) = %zu + 21 N^2 (fixed, "
      "float), %zu + 21 N^2 (double); with `vortex` 16 N^2 more\n",
      mem.Markdown().c_str(), FieldBytes(Real::kFixed), FieldBytes(Real::kDouble));
  Lab(o, report);
  std::printf("\n");
  for (const Target& x : report->targets) {
    std::printf("%s: %s, target %s: %s (%s)\n", x.what.c_str(), x.measured.c_str(), x.goal.c_str(),
                x.pass ? "PASS" : "MISS", x.note.c_str());
  }
  report->svg = ParetoSvg(std::string("Shizuku surface waves: cost against |error| per knob "
                                      "(labels: setting/type, Q fixed, f float, d double; ") +
                              MachineLine() + ")",
                          panels, plotted);
}

int RunWaves(int argc, char** argv) {
  return RunBench(argc, argv, "waves", "--csv --svg --rounds --quick",
                  "waves [--csv FILE] [--svg FILE] [--rounds N] [--quick]", Waves,
                  "docs/data/waves.csv", "docs/data/waves-knobs.svg");
}

}  // namespace bench
}  // namespace shizuku
