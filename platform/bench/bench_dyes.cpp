// `shizuku-bench dyes`: the dye grids' knobs (dye_field.h; `[scene] dye_grid`, `dye_layers`,
// `dye_sweeps`), cost against error, Fixed, float and double side by side in one run; and
// what the grids cost `lab` (the target: at most 1.5x the step without `color`).
//
//  settings  around the default 8/2/2 (grid/layers/sweeps) one knob at a time: dye_grid 4, 6,
//            12, 16; dye_layers 1, 4; dye_sweeps 1, 4, 8; 8/1/1, the cheapest (4/1/1) and the
//            reference's (16/4/16). dye_diffusion and dye_hz at their defaults (1 cm^2/s,
//            30 Hz).
//  cost      the built-in `dye-mix` (yellow glass, blue stream, poured into a third glass):
//            µs of World::Step, and of Step + the draw mesh, per step, each step's median over
//            interleaved rounds of every (setting, scalar type) and of the scene without
//            `color` (the same rounds), then the median and the mean over the steps; the
//            ratios to the scene without `color`; World::memory_bytes() with and without.
//  colour    against a fine reference run of dye-mix (16/4/16 in double): the largest
//            per-channel difference of any container's mean 1-cm transmittance (the
//            Beer-Lambert colour of its exact integer dye amounts, Dyes_Transmittance) over
//            samples every 0.5 s (both runs holding at least 1 mL there): what the third glass
//            receives depends on the composition at the outflow point; and the RMS difference
//            of the mixing glass's top-layer transmittance at 16 x 16 fixed local points (the
//            nearest column) at t = 1, 2 and 4 s.
//  spreading a point release on a wide shallow box (48 x 48 cm, 2 cm deep, as
//            tests/test_dye_field.cpp): sigma^2(t) - sigma^2(t0) against 4 D (t - t0) while
//            sigma lies between one column's width and a fifth of the box (the worst relative
//            error, and the error at the window's end), and over a fixed window 1..6 s.
//  lab       `lab` (which lists color) as it is and with `color` removed, in turn
//            (interleaved): µs of step + mesh (as `waves` measures lab), median and mean, their
//            ratio (target <= 1.5x), the world's bytes (target <= 64 KiB); the same ratio for
//            dye-mix, whose grids are awake for most of its run.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "platform/bench/bench_measure.h"
#include "platform/bench/bench_models.h"
#include "platform/bench/bench_svg.h"
#include "render_gles/render_dyes.h"
#include "shizuku/dye_field.h"

namespace shizuku {
namespace bench {
namespace {

struct DyeKnobs {
  int grid = kDyeGridDefault;
  int layers = kDyeLayersDefault;
  int sweeps = kDyeSweepsDefault;
};

std::string KnobsText(const DyeKnobs& k) {
  return Fmt("%d/%d/%d", k.grid, k.layers, k.sweeps);
}

/// The reference of the colour errors: the finest grid, layers and sweeps, in double.
constexpr DyeKnobs kReference = {kDyeGridMax, kDyeLayersMax, kDyeSweepsMax};

struct Setting {
  std::string knob;   ///< "dye_grid", "default", ...
  std::string label;  ///< "4"
  DyeKnobs k;
};

std::vector<Setting> AllSettings() {
  std::vector<Setting> s;
  const DyeKnobs def;
  s.push_back({"default", KnobsText(def), def});
  for (int n : {4, 6, 12, 16}) {
    DyeKnobs k = def;
    k.grid = n;
    s.push_back({"dye_grid", Fmt("%d", n), k});
  }
  for (int l : {1, 4}) {
    DyeKnobs k = def;
    k.layers = l;
    s.push_back({"dye_layers", Fmt("%d", l), k});
  }
  for (int w : {1, 4, 8}) {
    DyeKnobs k = def;
    k.sweeps = w;
    s.push_back({"dye_sweeps", Fmt("%d", w), k});
  }
  s.push_back({"lean", "8/1/1", DyeKnobs{8, 1, 1}});
  s.push_back({"cheapest", "4/1/1", DyeKnobs{4, 1, 1}});
  s.push_back({"reference", KnobsText(kReference), kReference});
  return s;
}

std::unique_ptr<SceneDesc> WithKnobs(const SceneDesc& desc, const DyeKnobs& k, bool color) {
  std::unique_ptr<SceneDesc> d(new SceneDesc(desc));
  d->dye_grid = k.grid;
  d->dye_layers = k.layers;
  d->dye_sweeps = k.sweeps;
  if (!color) d->features &= ~static_cast<uint32_t>(kFeatureColor);
  return d;
}

// ---- cost -----------------------------------------------------------------------------------

/// How busy the grids are in a run (untimed): the steps in which at least one grid was awake
/// after the step, and the grid updates that changed a grid (its version), per simulated s.
struct Awake {
  double steps_fraction = 0;
  double updates_per_s = 0;
};

template <class R>
Awake AwakeOf(const SceneDesc& desc) {
  static WorldBox<R> box;
  box.Init(desc);
  World<R>& w = box.world;
  const int64_t steps = SceneSteps(desc);
  std::vector<uint32_t> version(static_cast<size_t>(w.container_count()), 0);
  int64_t awake = 0, updates = 0;
  for (int64_t s = 0; s < steps; ++s) {
    w.Step();
    bool any = false;
    for (int i = 0; i < w.container_count(); ++i) {
      const DyeField<R>* f = w.dye_field(i);
      if (f == nullptr) continue;
      any = any || !f->asleep;
      if (f->version != version[static_cast<size_t>(i)]) ++updates;
      version[static_cast<size_t>(i)] = f->version;
    }
    awake += any ? 1 : 0;
  }
  Awake a;
  if (steps > 0) {
    a.steps_fraction = static_cast<double>(awake) / static_cast<double>(steps);
    a.updates_per_s = static_cast<double>(updates) * desc.step_hz / static_cast<double>(steps);
  }
  return a;
}

// ---- colour ---------------------------------------------------------------------------------

constexpr int kFieldPoints = 16;                   ///< per side of the sampled field
constexpr double kFieldTimes[] = {1.0, 2.0, 4.0};  ///< s
constexpr int kFieldTimeCount = 3;
constexpr double kSampleEvery = 0.5;  ///< s, the containers' mean colours
constexpr int64_t kMinSampleUl = 1000;

struct ColourTrace {
  /// Per sample (every 0.5 s): per container its volume and mean 1-cm RGB transmittance.
  std::vector<std::vector<int64_t>> volume;
  std::vector<std::vector<double>> rgb;
  /// Per field time: kFieldPoints^2 x 3 transmittances of the mixing glass's top layer
  /// (NaN outside the glass's widest cross-section).
  std::vector<std::vector<double>> field;
  int64_t ledger_error = 0;  ///< the largest |error| of any dye's ledger and the volume's
  bool in_range = true;      ///< every concentration of every grid in [0, 1] at every sample
};

/// The 1-cm transmittance of a column's cell from its concentrations (Beer-Lambert).
template <class R>
void CellTransmittance(const DyeState& dyes, const DyeField<R>& f, int layer, int col,
                       double rgb[3]) {
  constexpr double kScale = 1073741824.0;  // concentrations as amounts in a volume of 2^30
  double amounts[kMaxDyes] = {};
  for (int d = 0; d < f.count; ++d) {
    amounts[d] =
        ToDouble(f.c[(static_cast<size_t>(layer) * f.n * f.n + col) * f.count + d]) * kScale;
  }
  Dyes_Transmittance(dyes, amounts, static_cast<int64_t>(kScale), rgb);
}

template <class R>
ColourTrace ColourRun(const SceneDesc& desc) {
  static WorldBox<R> box;
  box.Init(desc);
  World<R>& w = box.world;
  const DyeState& dyes = *w.dyes();
  const int64_t steps = SceneSteps(desc);
  const int every = std::max(1, static_cast<int>(std::lround(kSampleEvery * desc.step_hz)));
  ColourTrace tr;
  for (int64_t s = 1; s <= steps; ++s) {
    w.Step();
    const int64_t e = w.Ledger().error_ul;
    tr.ledger_error = std::max<int64_t>(tr.ledger_error, e < 0 ? -e : e);
    for (int d = 0; d < dyes.count; ++d) {
      const int64_t de = w.DyeLedgerOf(d).error;
      tr.ledger_error = std::max<int64_t>(tr.ledger_error, de < 0 ? -de : de);
    }
    if (s % every == 0) {
      std::vector<int64_t> v;
      std::vector<double> c;
      for (int i = 0; i < w.container_count(); ++i) {
        double rgb[3];
        Dyes_Transmittance(dyes, dyes.container + static_cast<size_t>(i) * dyes.count,
                           w.container(i).volume_ul, rgb);
        v.push_back(w.container(i).volume_ul);
        c.insert(c.end(), rgb, rgb + 3);
        const DyeField<R>* f = w.dye_field(i);
        if (f == nullptr) continue;
        for (int q = 0; q < f->n * f->n * f->layers * f->count; ++q) {
          const double x = ToDouble(f->c[q]);
          tr.in_range = tr.in_range && x >= 0 && x <= 1;
        }
      }
      tr.volume.push_back(v);
      tr.rgb.push_back(c);
    }
    for (double ft : kFieldTimes) {
      if (s != std::lround(ft * desc.step_hz)) continue;
      const DyeField<R>& f = *w.dye_field(0);
      const double hx = ToDouble(f.cell_x) * f.n / 2, hz = ToDouble(f.cell_z) * f.n / 2;
      std::vector<double> field;
      for (int b = 0; b < kFieldPoints; ++b) {
        for (int a = 0; a < kFieldPoints; ++a) {
          const double u = (a + 0.5) * 2.0 / kFieldPoints - 1,
                       v = (b + 0.5) * 2.0 / kFieldPoints - 1;
          double rgb[3] = {std::nan(""), std::nan(""), std::nan("")};
          if (u * u + v * v <= 1) {
            const int col = DyeField_ColumnAt(f, FromDouble<R>(u * hx), FromDouble<R>(v * hz));
            CellTransmittance(dyes, f, 0, col, rgb);
          }
          field.insert(field.end(), rgb, rgb + 3);
        }
      }
      tr.field.push_back(field);
    }
  }
  return tr;
}

struct ColourError {
  double outflow = 0;  ///< the largest |dT| of any container's mean, channel and sample
  double third = 0;    ///< the same for the glass poured into (container 1)
  double field_rms = 0;
  double field_rms_at[kFieldTimeCount] = {};
};

ColourError CompareColour(const ColourTrace& a, const ColourTrace& ref) {
  ColourError e;
  for (size_t s = 0; s < a.rgb.size() && s < ref.rgb.size(); ++s) {
    for (size_t i = 0; i < a.volume[s].size(); ++i) {
      if (a.volume[s][i] < kMinSampleUl || ref.volume[s][i] < kMinSampleUl) continue;
      for (size_t ch = 0; ch < 3; ++ch) {
        const double d = std::fabs(a.rgb[s][i * 3 + ch] - ref.rgb[s][i * 3 + ch]);
        e.outflow = std::max(e.outflow, d);
        if (i == 1) e.third = std::max(e.third, d);
      }
    }
  }
  double sum = 0;
  int n = 0;
  for (size_t t = 0; t < a.field.size() && t < ref.field.size(); ++t) {
    double st = 0;
    int nt = 0;
    for (size_t q = 0; q < a.field[t].size(); ++q) {
      if (std::isnan(a.field[t][q]) || std::isnan(ref.field[t][q])) continue;
      const double d = a.field[t][q] - ref.field[t][q];
      st += d * d;
      ++nt;
    }
    if (t < static_cast<size_t>(kFieldTimeCount) && nt > 0) e.field_rms_at[t] = std::sqrt(st / nt);
    sum += st;
    n += nt;
  }
  e.field_rms = n > 0 ? std::sqrt(sum / n) : 0;
  return e;
}

// ---- spreading ------------------------------------------------------------------------------

constexpr double kBox = 48;  ///< cm, the tank's inner side

std::string SpreadScene(const DyeKnobs& k) {
  // As tests/test_dye_field.cpp's APointReleaseSpreadsAsFourDT, with the knobs, dye_hz and
  // dye_diffusion at their defaults; 2 mL of blue dropped on the centre of a tank of pale
  // yellow water 2 cm deep.
  return Fmt(
      "[scene]\nname = spread\nstep_hz = 60\nduration = 40\nfeatures = color\n"
      "dye_grid = %d\ndye_layers = %d\ndye_sweeps = %d\n"
      "[container tank]\nshape = box\nsize = 48 4 48\nwall = 0.5\nposition = 0 2.5 0\n"
      "volume = 4608\ncolor = 1 1 0.2 0.3\n"
      "[source drop]\nposition = 0 10 0\nrate = 20\ncolor = 0.2 0.3 1 0.6\nopen = 0-0.1\n",
      k.grid, k.layers, k.sweeps);
}

// The grid's amount of dye d and its variance (render_dyes.h).
template <class R>
DyeMoments MomentsOf(const World<R>& w, int i, int d) {
  return Dyes_GridMoments(*w.dye_field(i), w.container(i).volume_ul, d);
}

struct Spread {
  double worst = std::nan("");  ///< %, the largest |relative error| over the window
  double end = std::nan("");    ///< %, signed, at the window's last sample
  double fixed = std::nan("");  ///< %, signed, sigma^2(6 s) - sigma^2(1 s) against 4 D 5 s
  double t0 = 0, t1 = 0;        ///< s, the window
  int samples = 0;
};

/// Fewer samples than this in the window: the grid does not resolve the release ("none").
constexpr int kMinSpreadSamples = 3;

template <class R>
Spread MeasureSpread(const DyeKnobs& k) {
  const std::unique_ptr<SceneDesc> desc = ParseScene(SpreadScene(k), "spread");
  static WorldBox<R> box;
  box.Init(*desc);
  World<R>& w = box.world;
  const DyeState& dyes = *w.dyes();
  const int b = Dyes_Find(dyes.color, dyes.count, desc->sources[0].color);
  const double D = static_cast<double>(kDyeDiffusionDefaultE6) * 1e-6;
  const double cell = kBox / k.grid;
  const int hz = desc->step_hz, every = hz / 2;
  const int64_t steps = SceneSteps(*desc);
  Spread sp;
  double t0 = -1, v0 = 0, v_1s = -1, t_1s = 1, worst = 0;
  bool window_done = false;
  for (int64_t s = 1; s <= steps && b >= 0; ++s) {
    w.Step();
    if (s % every != 0) continue;
    const double t = static_cast<double>(s) / hz;
    // The grid holds the state of its last update (every dye_hz-th of a second), which need
    // not fall on this sample: its time is what the variance is measured against.
    const double tg = static_cast<double>(s - w.dye_field(0)->since_update) / hz;
    const DyeMoments m = MomentsOf(w, 0, b);
    if (std::fabs(t - 1.0) < 1e-9) v_1s = m.variance, t_1s = tg;
    if (std::fabs(t - 6.0) < 1e-9 && v_1s >= 0) {
      sp.fixed = ((m.variance - v_1s) / (4 * D * (tg - t_1s)) - 1) * 100;
    }
    if (window_done || w.dye_field(0)->asleep) {
      if (t >= 6.0) break;
      continue;
    }
    const double sigma = std::sqrt(m.variance);
    if (t0 < 0) {
      if (sigma > cell && sigma <= kBox / 5 && t > 0.5) t0 = tg, v0 = m.variance;
      continue;
    }
    if (sigma > kBox / 5) {  // the walls start to hold it back
      window_done = true;
      continue;
    }
    const double expect = 4 * D * (tg - t0);
    const double err = ((m.variance - v0) - expect) / expect;
    worst = std::max(worst, std::fabs(err));
    sp.end = err * 100;
    sp.t1 = t;
    ++sp.samples;
  }
  sp.t0 = t0 < 0 ? 0 : t0;
  if (sp.samples >= kMinSpreadSamples) {
    sp.worst = worst * 100;
  } else {
    sp.end = std::nan("");
  }
  return sp;
}

// ---- the trade table ------------------------------------------------------------------------

struct Row {
  Setting s;
  Real real;
  double core_median = 0, core_mean = 0, total_median = 0, total_mean = 0;
  double ratio_median = 0, ratio_mean = 0;              ///< core, against without `color`
  double total_ratio_median = 0, total_ratio_mean = 0;  ///< step + mesh
  size_t bytes = 0, bytes_without = 0;
  ColourError colour;
  Spread spread;
  int64_t ledger_error = 0;
  bool in_range = true;
  Awake awake;
};

std::string Plain(double v) {
  return std::isnan(v) ? std::string("none") : Fmt("%.3g", v);
}

// ---- lab ------------------------------------------------------------------------------------

struct Ratio {
  double with_median, without_median, with_mean, without_mean;
  double median() const { return with_median / without_median; }
  double mean() const { return with_mean / without_mean; }
};

void Lab(const Options& o, const std::vector<Row>& rows, Report* report) {
  std::unique_ptr<SceneDesc> lab = LoadBuiltin("lab");
  if ((lab->features & kFeatureColor) == 0) {
    std::printf("\nlab does not list color: nothing to compare\n");
    return;
  }
  std::unique_ptr<SceneDesc> without(new SceneDesc(*lab));
  without->features &= ~static_cast<uint32_t>(kFeatureColor);
  const std::vector<Timing> t = InterleavedTimings(2 * kRealCount, RoundsOf(o), [&](int i) {
    const SceneDesc& d = i % 2 == 0 ? *lab : *without;
    return SHIZUKU_BENCH_AS(kReals[i / 2], TimeScene, d, Tweak{});
  });
  report->csv +=
      "\npart,real,variant,median_us,p99_us,mean_us,core_median_us,core_mean_us,ratio_median,"
      "ratio_mean,world_bytes,awake_steps_fraction,grid_updates_per_s\n";
  Table tab({"real", "lab", "step+mesh median us", "p99 us", "mean us", "median / without",
             "mean / without", "core median / without", "world bytes", "awake steps",
             "target <= 1.5x"});
  for (int r = 0; r < kRealCount; ++r) {
    const Real real = kReals[r];
    const Timing& a = t[static_cast<size_t>(2 * r)];
    const Timing& b = t[static_cast<size_t>(2 * r + 1)];
    const Ratio total{Median(a.total_us), Median(b.total_us), Mean(a.total_us), Mean(b.total_us)};
    const Ratio core{Median(a.core_us), Median(b.core_us), Mean(a.core_us), Mean(b.core_us)};
    const size_t bytes = SHIZUKU_BENCH_AS(real, WorldBytes, *lab);
    const size_t bytes_without = SHIZUKU_BENCH_AS(real, WorldBytes, *without);
    const Awake awake = SHIZUKU_BENCH_AS(real, AwakeOf, *lab);
    const bool ok = total.median() <= 1.5;
    tab.Add({RealText(real), "as it is", Fmt("%.3g", total.with_median),
             Fmt("%.3g", Quantile(a.total_us, 0.99)), Fmt("%.3g", total.with_mean),
             Fmt("%.2fx", total.median()), Fmt("%.2fx", total.mean()), Fmt("%.2fx", core.median()),
             Fmt("%zu", bytes), Fmt("%.0f %%", 100 * awake.steps_fraction), ok ? "PASS" : "MISS"});
    tab.Add({RealText(real), "without color", Fmt("%.3g", total.without_median),
             Fmt("%.3g", Quantile(b.total_us, 0.99)), Fmt("%.3g", total.without_mean), "1", "1",
             "1", Fmt("%zu", bytes_without), "", ""});
    report->csv += Fmt("lab,%s,as it is,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%zu,%.4g,%.4g\n",
                       RealText(real), total.with_median, Quantile(a.total_us, 0.99),
                       total.with_mean, core.with_median, core.with_mean, total.median(),
                       total.mean(), bytes, awake.steps_fraction, awake.updates_per_s);
    report->csv += Fmt("lab,%s,without color,%.6g,%.6g,%.6g,%.6g,%.6g,1,1,%zu,,\n", RealText(real),
                       total.without_median, Quantile(b.total_us, 0.99), total.without_mean,
                       core.without_median, core.without_mean, bytes_without);
    report->targets.push_back(
        {Fmt("lab: step + mesh median with color / without (%s)", RealText(real)), "<= 1.5x",
         Fmt("%.2fx (%.3g / %.3g us)", total.median(), total.with_median, total.without_median), ok,
         ok ? Fmt("margin %.2fx; mean %.2fx", 1.5 - total.median(), total.mean())
            : Fmt("over by %.2fx; mean %.2fx", total.median() - 1.5, total.mean())});
    const size_t limit = 64 * 1024;
    report->targets.push_back(
        {Fmt("lab world with color (%s)", RealText(real)), "<= 65536 bytes (64 KiB)",
         Fmt("%zu bytes (without: %zu)", bytes, bytes_without), bytes <= limit,
         bytes <= limit ? Fmt("margin %zu bytes", limit - bytes)
                        : Fmt("over by %zu bytes", bytes - limit)});
  }
  std::printf(
      "\n### dyes: lab (features %s, dye_grid %d, dye_layers %d, dye_sweeps %d) as it is and "
      "without `color`, in turn (%d interleaved rounds; us of step + mesh as `waves` measures "
      "lab, over each step's median; 'core': World::Step alone; awake steps: the steps after "
      "which some grid was awake)\n\n%s",
      FeaturesText(lab->features).c_str(), lab->dye_grid, lab->dye_layers, lab->dye_sweeps,
      RoundsOf(o), tab.Markdown().c_str());
  // dye-mix at the default, from the trade table's run (the same interleaved rounds).
  Table mix({"real", "dye-mix (default 8/2/2)", "step+mesh median / without",
             "step+mesh mean / without", "core median / without", "core mean / without",
             "awake steps", "grid updates per s"});
  for (const Row& r : rows) {
    if (r.s.knob != "default") continue;
    mix.Add({RealText(r.real),
             Fmt("%.3g us (without %.3g)", r.total_median, r.total_median / r.total_ratio_median),
             Fmt("%.2fx", r.total_ratio_median), Fmt("%.2fx", r.total_ratio_mean),
             Fmt("%.2fx", r.ratio_median), Fmt("%.2fx", r.ratio_mean),
             Fmt("%.0f %%", 100 * r.awake.steps_fraction), Fmt("%.1f", r.awake.updates_per_s)});
  }
  std::printf(
      "\n### dyes: the same ratio for dye-mix, whose grids are awake (from the trade table's "
      "rounds)\n\n%s",
      mix.Markdown().c_str());
}

}  // namespace

void Dyes(const Options& o, Report* report) {
  std::unique_ptr<SceneDesc> mix = LoadBuiltin("dye-mix");
  const std::vector<Setting> settings = AllSettings();
  const int ns = static_cast<int>(settings.size());
  // Variants: (setting, type) for every setting, then the scene without `color` per type.
  const int variants = (ns + 1) * kRealCount;
  std::vector<std::unique_ptr<SceneDesc>> descs;
  for (const Setting& s : settings) descs.push_back(WithKnobs(*mix, s.k, true));
  descs.push_back(WithKnobs(*mix, DyeKnobs(), false));
  const std::vector<Timing> timed = InterleavedTimings(variants, RoundsOf(o), [&](int v) {
    return SHIZUKU_BENCH_AS(kReals[v % kRealCount], TimeScene,
                            *descs[static_cast<size_t>(v / kRealCount)], Tweak{});
  });
  const ColourTrace ref = ColourRun<double>(*WithKnobs(*mix, kReference, true));
  std::vector<Row> rows;
  for (int v = 0; v < ns * kRealCount; ++v) {
    Row r;
    r.s = settings[static_cast<size_t>(v / kRealCount)];
    r.real = kReals[v % kRealCount];
    const Timing& t = timed[static_cast<size_t>(v)];
    const Timing& base = timed[static_cast<size_t>(ns * kRealCount + v % kRealCount)];
    r.core_median = Median(t.core_us);
    r.core_mean = Mean(t.core_us);
    r.total_median = Median(t.total_us);
    r.total_mean = Mean(t.total_us);
    r.ratio_median = r.core_median / Median(base.core_us);
    r.ratio_mean = r.core_mean / Mean(base.core_us);
    r.total_ratio_median = r.total_median / Median(base.total_us);
    r.total_ratio_mean = r.total_mean / Mean(base.total_us);
    const SceneDesc& d = *descs[static_cast<size_t>(v / kRealCount)];
    r.bytes = SHIZUKU_BENCH_AS(r.real, WorldBytes, d);
    r.bytes_without = SHIZUKU_BENCH_AS(r.real, WorldBytes, *descs.back());
    const ColourTrace tr = SHIZUKU_BENCH_AS(r.real, ColourRun, d);
    r.colour = CompareColour(tr, ref);
    r.ledger_error = tr.ledger_error;
    r.in_range = tr.in_range;
    r.spread = SHIZUKU_BENCH_AS(r.real, MeasureSpread, r.s.k);
    r.awake = SHIZUKU_BENCH_AS(r.real, AwakeOf, d);
    rows.push_back(r);
  }

  report->csv =
      "knob,setting,real,dye_grid,dye_layers,dye_sweeps,core_median_us,core_mean_us,"
      "total_median_us,total_mean_us,core_ratio_median,core_ratio_mean,total_ratio_median,"
      "total_ratio_mean,world_bytes,world_bytes_without_color,outflow_dT_max,third_dT_max,"
      "field_rms,field_rms_1s,field_rms_2s,field_rms_4s,spread_worst_pct,spread_end_pct,"
      "spread_t0_s,spread_t1_s,spread_samples,spread_1_6s_pct,awake_steps_fraction,"
      "grid_updates_per_s,ledger_error,in_range\n";
  auto num = [](double v) { return std::isnan(v) ? std::string() : Fmt("%.6g", v); };
  for (const Row& r : rows) {
    report->csv +=
        Fmt("%s,%s,%s,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%zu,%zu,%.6g,%.6g,%.6g,%.6g,"
            "%.6g,%.6g,%s,%s,%.4g,%.4g,%d,%s,%.4g,%.4g,%lld,%d\n",
            r.s.knob.c_str(), r.s.label.c_str(), RealText(r.real), r.s.k.grid, r.s.k.layers,
            r.s.k.sweeps, r.core_median, r.core_mean, r.total_median, r.total_mean, r.ratio_median,
            r.ratio_mean, r.total_ratio_median, r.total_ratio_mean, r.bytes, r.bytes_without,
            r.colour.outflow, r.colour.third, r.colour.field_rms, r.colour.field_rms_at[0],
            r.colour.field_rms_at[1], r.colour.field_rms_at[2], num(r.spread.worst).c_str(),
            num(r.spread.end).c_str(), r.spread.t0, r.spread.t1, r.spread.samples,
            num(r.spread.fixed).c_str(), r.awake.steps_fraction, r.awake.updates_per_s,
            static_cast<long long>(r.ledger_error), r.in_range ? 1 : 0);
  }

  std::printf(
      "\nCost: us per step of `dye-mix` (12 s at 60 Hz; features splash waves color), World::Step "
      "alone, each step's median over %d interleaved rounds of every setting and scalar type "
      "and of dye-mix without `color`, then the median and the mean over the steps; 'x "
      "without': against dye-mix without `color` in the same rounds and type. Bytes: "
      "World::memory_bytes(), and the dye grids' part (with `color` less without). Colour "
      "errors against dye-mix at %s (grid/layers/sweeps) in double: 'outflow dT': the largest "
      "per-channel difference of any container's mean 1-cm transmittance (Beer-Lambert of its "
      "exact dye amounts), sampled every %.1f s where both runs hold >= %lld uL; 'third dT' "
      "the same for the glass poured into; 'field RMS': the mixing glass's top-layer "
      "transmittance at %d x %d local points inside its rim (nearest column) at t = 1, 2, 4 "
      "s. Spreading: 2 mL of blue dropped on the centre of a 48 x 48 cm box, 2 cm deep; "
      "sigma^2 - sigma0^2 against 4 D t (D %.3g cm^2/s, dye_hz %d): the worst |error| while "
      "sigma lies between a column's width and 48/5 cm (none: fewer than %d samples there, "
      "the grid does not resolve it), and signed over 1..6 s. dye_diffusion and dye_hz at "
      "their defaults.\n",
      RoundsOf(o), KnobsText(kReference).c_str(), kSampleEvery,
      static_cast<long long>(kMinSampleUl), kFieldPoints, kFieldPoints,
      static_cast<double>(kDyeDiffusionDefaultE6) * 1e-6, kDyeHzDefault, kMinSpreadSamples);
  Table t({"knob", "setting", "real", "us/step", "mean us", "x without", "mean x without",
           "world bytes", "grid bytes", "outflow dT", "third dT", "field RMS", "spread worst %",
           "spread 1-6 s %"});
  std::vector<PlotPanel> panels;
  for (Real real : kReals) {
    PlotPanel p;
    p.title = Fmt("%s: outflow dT (any container's mean)", RealText(real));
    p.x_unit = "cost: mean us per step (dye-mix)";
    p.y_unit = "max |dT| (1-cm transmittance)";
    panels.push_back(p);
  }
  for (Real real : kReals) {
    PlotPanel p;
    p.title = Fmt("%s: field RMS (mixing glass's top layer)", RealText(real));
    p.x_unit = "cost: mean us per step (dye-mix)";
    p.y_unit = "RMS dT";
    panels.push_back(p);
  }
  for (const Row& r : rows) {
    t.Add({r.s.knob, r.s.label, RealText(r.real), Fmt("%.3g", r.core_median),
           Fmt("%.3g", r.core_mean), Fmt("%.2fx", r.ratio_median), Fmt("%.2fx", r.ratio_mean),
           Fmt("%zu", r.bytes), Fmt("%zu", r.bytes - r.bytes_without),
           Fmt("%.3g", r.colour.outflow), Fmt("%.3g", r.colour.third),
           Fmt("%.3g", r.colour.field_rms), Plain(r.spread.worst), Signed(r.spread.fixed)});
    if (r.s.knob == "reference") continue;  // what the errors are against: not plotted
    const int ri = r.real == Real::kFixed ? 0 : r.real == Real::kFloat ? 1 : 2;
    const std::string label = (r.s.knob == "default" || r.s.knob == "cheapest" ||
                                       r.s.knob == "lean" || r.s.knob == "reference"
                                   ? r.s.label
                                   : r.s.knob.substr(4) + " " + r.s.label) +
                              "/" + RealLetter(r.real);
    panels[static_cast<size_t>(ri)].points.push_back({label, r.core_mean, r.colour.outflow, false});
    panels[static_cast<size_t>(3 + ri)].points.push_back(
        {label, r.core_mean, r.colour.field_rms, false});
  }
  for (PlotPanel& p : panels) ParetoFront(&p.points);
  std::printf("\n### dyes: the knobs on dye-mix (fixed, float, double)\n\n%s",
              t.Markdown().c_str());
  int64_t ledger = 0;
  bool in_range = true;
  for (const Row& r : rows) {
    ledger = std::max(ledger, r.ledger_error);
    in_range = in_range && r.in_range;
  }
  std::printf(
      "\nEvery colour run: volume and dye ledger errors %lld uL at most; every concentration "
      "in [0, 1] at every sample: %s.\n",
      static_cast<long long>(ledger), in_range ? "yes" : "NO");
  Table sp({"knob", "setting", "real", "window s", "samples", "spread worst %", "spread end %",
            "spread 1-6 s %"});
  for (const Row& r : rows) {
    sp.Add({r.s.knob, r.s.label, RealText(r.real),
            r.spread.samples > 0 ? Fmt("%.1f-%.1f", r.spread.t0, r.spread.t1) : "",
            Fmt("%d", r.spread.samples), Plain(r.spread.worst), Signed(r.spread.end),
            Signed(r.spread.fixed)});
  }
  std::printf("\n### dyes: spreading of a point release against 4 D t\n\n%s",
              sp.Markdown().c_str());
  Lab(o, rows, report);
  std::printf("\n");
  for (const Target& x : report->targets) {
    std::printf("%s: %s, target %s: %s (%s)\n", x.what.c_str(), x.measured.c_str(), x.goal.c_str(),
                x.pass ? "PASS" : "MISS", x.note.c_str());
  }
  report->svg = ParetoSvg(std::string("Shizuku dye grids on dye-mix: cost against colour error "
                                      "(setting/type: Q fixed, f float, d double; ") +
                              MachineLine() + ")",
                          panels, kRealCount);
}

int RunDyes(int argc, char** argv) {
  return RunBench(argc, argv, "dyes", "--csv --svg --rounds --quick",
                  "dyes [--csv FILE] [--svg FILE] [--rounds N] [--quick]", Dyes,
                  "docs/data/dyes.csv", "docs/data/dyes.svg");
}

}  // namespace bench
}  // namespace shizuku
