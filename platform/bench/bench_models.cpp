// `shizuku-bench models`, `memory` and `all` (bench_models.h).
//
// models: each scene runs as four variants: key particles without splashes (the scene's
// `splash` feature removed), key particles with splashes, and the conventional model at
// N = 10 and N = 40 particles per mL; then (after the no-liquid baseline) key particles with
// splashes as groups (`groups`, thesis 3.5.1). A step's cost is the core step plus building what a
// frame draws from it (Envelope_BuildMesh with held fronts, or Conventional_BuildQuads) into
// static buffers. The conventional model's particle pool is sized to what the run needs
// (its peak in an untimed run with a large pool, plus an eighth): it never degrades (which
// would hold liquid back in a container) and does not pay for walking a larger pool than it
// uses (every pass over the particles walks the pool's slots; the default pool, 40 mL in the
// air per emitter, is two to three times what these scenes need).
#include "platform/bench/bench_models.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "shizuku/splash_groups.h"

namespace shizuku {
namespace bench {
namespace {

struct Variant {
  const char* name;
  int splash;  ///< 0: none; 1: per droplet; 2: as groups (the scene's `groups`)
  ModelKind model;
  int per_ml;
  bool default_pool;  ///< conventional: keep World_DefaultCapacity's pool (else sized to the run)
  bool empty;         ///< no liquid at all (taps shut, containers empty): the baseline
  int64_t stream_shed_e6 = 0;  ///< [scene] stream_shed x 10^6: splashes along the stream
};
constexpr Variant kVariants[] = {
    {"key", false, ModelKind::kKey, 0, true, false},
    {"key+splash", true, ModelKind::kKey, 0, true, false},
    {"conv-10", false, ModelKind::kConventional, 10, false, false},
    {"conv-40", false, ModelKind::kConventional, 40, false, false},
    {"conv-40 default pool", false, ModelKind::kConventional, 40, true, false},
    {"no liquid (baseline)", false, ModelKind::kKey, 0, true, true},
    {"key+groups", 2, ModelKind::kKey, 0, true, false},
    {"key+splash+shed 0.05", 1, ModelKind::kKey, 0, true, false, 50000},
};
constexpr int kBaseline = 5;
constexpr int kVariantCount = static_cast<int>(sizeof kVariants / sizeof kVariants[0]);
constexpr int kReference = 1;  // key+splash: the scene as written
constexpr int kGroups = 6;     // key+groups
constexpr int kShed = 7;       // key+splash with splashes along the stream

/// One run of a scene: per-step times and what the world did.
struct Run {
  std::vector<double> total_us, core_us, mesh_us;
  int peak_elements = 0;
  double mean_elements = 0;
  /// Per step (the outcome run's), after the step; droplets in the air count a group's each,
  /// slots are the droplet pool's in use (droplets, or groups).
  std::vector<int> elements, droplets, slots;
  std::vector<int64_t> place_ul;  ///< each container, then the ground (+ anything in the air)
  int64_t max_ledger_error = 0;
  DegradeCounters degrade{};
  uint64_t hash = 0;
};

int Elements(ModelKind model, int particles, int droplets, int grains) {
  return model == ModelKind::kConventional ? grains : particles + droplets;
}

template <class R>
Run RunScene(const SceneDesc& desc, const WorldCapacity* capacity, bool timed) {
  static WorldBox<R> box;
  box.Init(desc, capacity);
  World<R>& w = box.world;
  MeshBuffer& mesh = SharedMesh();
  const int64_t steps = SceneSteps(desc);
  Run r;
  if (timed) {
    r.total_us.reserve(static_cast<size_t>(steps));
    r.core_us.reserve(static_cast<size_t>(steps));
    r.mesh_us.reserve(static_cast<size_t>(steps));
  }
  double elements_sum = 0;
  for (int64_t s = 0; s < steps; ++s) {
    const int64_t t0 = MonotonicNs();
    w.Step();
    const int64_t t1 = MonotonicNs();
    BuildDrawMesh(w, &mesh);
    const int64_t t2 = MonotonicNs();
    if (timed) {
      r.core_us.push_back(static_cast<double>(t1 - t0) / 1000.0);
      r.mesh_us.push_back(static_cast<double>(t2 - t1) / 1000.0);
      r.total_us.push_back(static_cast<double>(t2 - t0) / 1000.0);
    }
    const int e =
        Elements(w.model(), w.particles().count(), w.droplets().count(), w.grains().count());
    r.peak_elements = std::max(r.peak_elements, e);
    elements_sum += e;
    if (!timed) {
      r.elements.push_back(e);
      r.droplets.push_back(SplashGroups_DropletsInFlight(w));
      r.slots.push_back(w.droplets().count());
    }
    const int64_t err = w.Ledger().error_ul;
    r.max_ledger_error = std::max(r.max_ledger_error, err < 0 ? -err : err);
  }
  r.mean_elements = steps > 0 ? elements_sum / static_cast<double>(steps) : 0.0;
  const VolumeLedger l = w.Ledger();
  for (int i = 0; i < w.container_count(); ++i) r.place_ul.push_back(w.container(i).volume_ul);
  r.place_ul.push_back(l.ground_ul + l.falling_ul + l.droplets_ul + l.flows_ul);
  r.degrade = w.degrade();
  r.hash = w.StateHash();
  return r;
}

/// Per variant: the figures of each round, and the (deterministic) outcome.
struct VariantResult {
  std::vector<std::vector<double>> total, core, mesh;  ///< [round][step], µs
  /// Of the step-wise medians over the rounds (StepwiseMedian).
  double median = 0, p99 = 0, mean = 0, core_median = 0, mesh_median = 0;
  std::vector<double> profile;  ///< step + mesh of each step, median over the rounds
  Run outcome;
  WorldCapacity capacity{};
  uint16_t default_grains = 0;
  bool hash_stable = true;
};

std::string Ml(int64_t ul) {
  return Fmt("%.1f", static_cast<double>(ul) / 1000.0);
}

template <class R>
void ModelsOf(const Options& o, Report* report) {
  const char* scenes[] = {"lab", "heavy-pour"};
  const int rounds = RoundsOf(o);
  for (const char* scene : scenes) {
    std::unique_ptr<SceneDesc> base = LoadBuiltin(scene);
    std::unique_ptr<SceneDesc> descs[kVariantCount];
    VariantResult res[kVariantCount];
    for (int v = 0; v < kVariantCount; ++v) {
      descs[v].reset(new SceneDesc(*base));
      SceneDesc& d = *descs[v];
      d.model = kVariants[v].model;
      if (kVariants[v].per_ml > 0) d.particles_per_ml = kVariants[v].per_ml;
      d.stream_shed.e6 = kVariants[v].stream_shed_e6;
      if (kVariants[v].empty) {
        // The same containers on the same tracks, with nothing to pour: what every model pays.
        for (int i = 0; i < d.source_count; ++i) d.sources[i].rate.e6 = 0;
        for (int i = 0; i < d.container_count; ++i) d.containers[i].volume_ul = 0;
      }
      d.features &= ~static_cast<uint32_t>(kFeatureSplash | kFeatureSplashGroups);
      if (kVariants[v].splash > 0) d.features |= kFeatureSplash;
      if (kVariants[v].splash == 2) d.features |= kFeatureSplashGroups;
      res[v].capacity = World_DefaultCapacity(d);
      res[v].default_grains = res[v].capacity.grains;
      if (d.model == ModelKind::kConventional && !kVariants[v].default_pool) {
        // Size the particle pool to the run: an untimed run with a large pool finds the peak.
        WorldCapacity big = res[v].capacity;
        big.grains = static_cast<uint16_t>(std::min<int>(65000, big.grains * 8));
        const Run probe = RunScene<R>(d, &big, false);
        const int need = probe.peak_elements + probe.peak_elements / 8 + 16;
        res[v].capacity.grains = static_cast<uint16_t>(std::min<int>(65000, need));
      }
      res[v].outcome = RunScene<R>(d, &res[v].capacity, false);  // warm-up, and the outcome
    }
    for (int round = 0; round < rounds; ++round) {
      for (int k = 0; k < kVariantCount; ++k) {
        const int v = round % 2 == 0 ? k : kVariantCount - 1 - k;
        const Run r = RunScene<R>(*descs[v], &res[v].capacity, true);
        res[v].total.push_back(r.total_us);
        res[v].core.push_back(r.core_us);
        res[v].mesh.push_back(r.mesh_us);
        if (r.hash != res[v].outcome.hash) res[v].hash_stable = false;
      }
    }
    for (VariantResult& x : res) {
      x.profile = StepwiseMedian(x.total);
      x.median = Median(x.profile);
      x.p99 = Quantile(x.profile, 0.99);
      x.mean = Mean(x.profile);
      x.core_median = Median(StepwiseMedian(x.core));
      x.mesh_median = Median(StepwiseMedian(x.mesh));
    }

    // Table. Every place's volume adds up to the scene's liquid (initial + emitted).
    const int places = base->container_count + 1;
    double total_ul = 0;
    for (int64_t v : res[0].outcome.place_ul) total_ul += static_cast<double>(v);
    auto place_name = [&](int i) { return i + 1 < places ? base->containers[i].name : "ground"; };
    // Largest |V_a - V_b| over the places, in % of the liquid.
    auto max_diff = [&](int a, int b) {
      double m = 0;
      for (int i = 0; i < places; ++i) {
        const double d =
            static_cast<double>(res[a].outcome.place_ul[i] - res[b].outcome.place_ul[i]);
        m = std::max(m, std::fabs(d) / total_ul * 100.0);
      }
      return m;
    };
    std::vector<std::string> header = {"variant",       "step median us", "p99 us",
                                       "mean us",       "core median us", "mesh median us",
                                       "elements peak", "elements mean"};
    for (int i = 0; i < places; ++i) header.push_back(std::string(place_name(i)) + " mL");
    header.push_back("max diff vs key");
    header.push_back("vs key+splash");
    Table table(header);
    std::printf(
        "\n### models: %s (%s, %lld steps at %d Hz, %d interleaved rounds; each step's "
        "median over the rounds)\n\n",
        scene, RealName<R>(), static_cast<long long>(SceneSteps(*base)), base->step_hz, rounds);
    for (int v = 0; v < kVariantCount; ++v) {
      const VariantResult& x = res[v];
      std::vector<std::string> row = {kVariants[v].name,
                                      Fmt("%.2f", x.median),
                                      Fmt("%.1f", x.p99),
                                      Fmt("%.2f", x.mean),
                                      Fmt("%.2f", x.core_median),
                                      Fmt("%.2f", x.mesh_median),
                                      Fmt("%d", x.outcome.peak_elements),
                                      Fmt("%.1f", x.outcome.mean_elements)};
      for (int i = 0; i < places; ++i) row.push_back(Ml(x.outcome.place_ul[i]));
      row.push_back(kVariants[v].empty ? std::string("-") : Fmt("%.2f %%", max_diff(v, 0)));
      row.push_back(kVariants[v].empty ? std::string("-")
                                       : Fmt("%.2f %%", max_diff(v, kReference)));
      table.Add(row);
      for (int i = 0; i < places; ++i) {
        const double diff = static_cast<double>(x.outcome.place_ul[i] - res[0].outcome.place_ul[i]);
        report->csv += Fmt(
            "%s,%s,%s,%lld,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%.2f,%d,%d,%u,%lld,%s,%.3f,%.3f,%.3f\n",
            scene, kVariants[v].name, RealName<R>(), static_cast<long long>(SceneSteps(*base)),
            rounds, x.median, x.p99, x.mean, x.core_median, x.mesh_median, x.outcome.peak_elements,
            x.outcome.mean_elements, x.default_grains, x.capacity.grains,
            x.outcome.degrade.particle_pool_full + x.outcome.degrade.segment_pool_full +
                x.outcome.degrade.droplet_pool_full,
            static_cast<long long>(x.outcome.max_ledger_error), place_name(i),
            static_cast<double>(x.outcome.place_ul[i]) / 1000.0, diff / 1000.0,
            diff / total_ul * 100.0);
      }
    }
    std::fputs(table.Markdown().c_str(), stdout);
    std::printf(
        "\nStep = core step + building its mesh; elements = key particles + droplets, or "
        "conventional particles. Diff: largest |V - V(key)| (and |V - V(key+splash)|) "
        "over the places, in %% of the scene's liquid (%.1f mL).\n",
        total_ul / 1000.0);
    for (int v = 0; v < kVariantCount; ++v) {
      const VariantResult& x = res[v];
      const DegradeCounters& dg = x.outcome.degrade;
      if (x.outcome.max_ledger_error != 0 || !x.hash_stable ||
          dg.particle_pool_full + dg.segment_pool_full + dg.droplet_pool_full > 0) {
        std::printf("%s: ledger error %lld uL, degraded %u/%u/%u, %s\n", kVariants[v].name,
                    static_cast<long long>(x.outcome.max_ledger_error), dg.particle_pool_full,
                    dg.segment_pool_full, dg.droplet_pool_full,
                    x.hash_stable ? "same state every round" : "STATE DIFFERS BETWEEN ROUNDS");
      }
      if (kVariants[v].model == ModelKind::kConventional && !kVariants[v].default_pool) {
        std::printf("%s: particle pool %u, sized to the run (the default is %u)\n",
                    kVariants[v].name, x.capacity.grains, x.default_grains);
      }
    }
    const double key = res[0].median, key_splash = res[1].median;
    const double conv40 = res[3].median, conv40_default = res[4].median;
    const double key_mean = res[0].mean, key_splash_mean = res[1].mean;
    const double conv40_mean = res[3].mean;
    std::printf(
        "conv-40 / key: %.1fx (median step), %.1fx (mean step); "
        "conv-40 / key+splash: %.1fx (median), %.1fx (mean); conv-10 / key: %.1fx; "
        "with the default pool, conv-40 / key: %.1fx, / key+splash: %.1fx (median)\n",
        conv40 / key, conv40_mean / key_mean, conv40 / key_splash, conv40_mean / key_splash_mean,
        res[2].median / key, conv40_default / key, conv40_default / key_splash);
    // The cost of the falling liquid alone: each step's cost above the baseline's.
    auto above = [&](int v) {
      std::vector<double> d;
      for (size_t k = 0; k < res[v].profile.size() && k < res[kBaseline].profile.size(); ++k)
        d.push_back(res[v].profile[k] - res[kBaseline].profile[k]);
      return Median(d);
    };
    std::printf(
        "Above the baseline (step + mesh minus the same step with no liquid, median): "
        "key %.2f us, key+splash %.2f us, conv-40 %.2f us: conv-40 / key %.1fx, "
        "conv-40 / key+splash %.1fx\n",
        above(0), above(1), above(3), above(3) / above(0), above(3) / above(1));
    // The steps while liquid falls (either model has some in the air after the step): a lab
    // step's median has none, and then both models cost the same fixed part.
    std::vector<double> falling[kVariantCount];
    for (size_t k = 0; k < res[1].profile.size(); ++k) {
      if (res[1].outcome.elements[k] == 0 && res[3].outcome.elements[k] == 0) continue;
      for (int v = 0; v < kVariantCount; ++v) falling[v].push_back(res[v].profile[k]);
    }
    if (!falling[1].empty()) {
      std::printf(
          "While liquid falls (%zu of %zu steps; median): key %.2f us, key+splash %.2f us, "
          "conv-40 %.2f us: conv-40 / key %.1fx, conv-40 / key+splash %.1fx\n",
          falling[1].size(), res[1].profile.size(), Median(falling[0]), Median(falling[1]),
          Median(falling[3]), Median(falling[3]) / Median(falling[0]),
          Median(falling[3]) / Median(falling[1]));
    }
    // What a droplet costs: the key+splash step minus the key step, over the droplet-steps;
    // the same for key+groups (a group's droplets each), and the groups' own steps.
    auto droplet_cost = [&](int v, double* droplet_steps, double* slot_steps) {
      double extra_us = 0;
      *droplet_steps = *slot_steps = 0;
      for (size_t k = 0; k < res[v].profile.size() && k < res[0].profile.size(); ++k) {
        extra_us += res[v].profile[k] - res[0].profile[k];
        *droplet_steps += res[v].outcome.droplets[k];
        *slot_steps += res[v].outcome.slots[k];
      }
      return *droplet_steps > 0 ? extra_us * 1000.0 / *droplet_steps : 0.0;
    };
    double droplet_steps = 0, group_droplet_steps = 0, unused = 0, group_steps = 0;
    const double per_droplet_ns = droplet_cost(1, &droplet_steps, &unused);
    const double per_group_droplet_ns = droplet_cost(kGroups, &group_droplet_steps, &group_steps);
    if (droplet_steps > 0) {
      std::printf(
          "Splashes: %.0f ns per droplet per step (key+splash minus key, summed over the run, "
          "over %.0f droplet-steps: the step, its corner tests and its mesh); a conventional "
          "particle %.0f ns (conv-40's step minus the baseline's, over its particle-steps)\n",
          per_droplet_ns, droplet_steps, [&] {
            double us = 0, n = 0;
            for (size_t k = 0; k < res[3].profile.size(); ++k) {
              us += res[3].profile[k] - res[kBaseline].profile[k];
              n += res[3].outcome.elements[k];
            }
            return n > 0 ? us * 1000.0 / n : 0.0;
          }());
      std::printf(
          "Splashes as groups: %.0f ns per droplet per step (key+groups minus key, over %.0f "
          "droplet-steps in %.0f group-steps); key+groups / key+splash %.2fx (median step), "
          "per droplet %.2fx\n",
          per_group_droplet_ns, group_droplet_steps, group_steps,
          res[kGroups].median / res[kReference].median,
          per_droplet_ns > 0 ? per_group_droplet_ns / per_droplet_ns : 0.0);
    }
    std::printf(
        "Splashes along the stream (stream_shed 0.05): step %.2f us against key+splash %.2f us "
        "(%.2fx), above the baseline %.2f us against %.2f us; droplets peak %d against %d\n",
        res[kShed].median, key_splash, res[kShed].median / key_splash, above(kShed), above(1),
        res[kShed].outcome.peak_elements, res[1].outcome.peak_elements);
    if (std::strcmp(scene, "lab") == 0) {
      const double m = res[1].median;
      report->targets.push_back(
          {"lab with splashes: step + mesh median (" + std::string(RealName<R>()) + ")", "<= 20 us",
           Fmt("%.2f us (p99 %.1f us, mean %.2f us)", m, res[1].p99, res[1].mean), m <= 20.0,
           m <= 20.0 ? Fmt("margin %.1f us (%.0fx under)", 20.0 - m, 20.0 / m)
                     : Fmt("missed by %.1f us", m - 20.0)});
    }
    auto ratio_target = [&](int v, const char* what) {
      const double ratio = conv40 / res[v].median;
      const double d = max_diff(3, v);
      report->targets.push_back(
          {std::string(scene) + ": conventional N=40 / " + what + ", step + mesh (" +
               RealName<R>() + ")",
           ">= 10x",
           Fmt("%.1fx median, %.1fx mean, %.1fx while liquid falls", ratio,
               conv40_mean / res[v].mean,
               falling[v].empty() ? 0.0 : Median(falling[3]) / Median(falling[v])),
           ratio >= 10.0,
           Fmt("delivered volumes differ by at most %.2f %% of the liquid (%.1f mL); "
               "falling liquid alone (above the no-liquid baseline) %.1fx; with the "
               "conventional model's default (larger) pool %.1fx",
               d, d / 100.0 * total_ul / 1000.0, above(3) / above(v),
               conv40_default / res[v].median) +
               (ratio >= 10.0 ? "" : Fmt("; missed by %.1fx", 10.0 - ratio))});
    };
    ratio_target(0, "key particles");
    ratio_target(1, "key particles + splashes");
    ratio_target(6, "key particles + splashes as groups");
    // The same medians over the steps while liquid falls (either model has some in the air):
    // the whole step with the containers' phases, where the falling liquid's cost shows.
    auto falling_target = [&](int v, const char* what) {
      if (falling[v].empty()) return;
      const double ratio = Median(falling[3]) / Median(falling[v]);
      report->targets.push_back(
          {std::string(scene) + ": conventional N=40 / " + what +
               ", step + mesh median while liquid falls (" + RealName<R>() + ")",
           ">= 10x", Fmt("%.1fx", ratio), ratio >= 10.0,
           Fmt("%.2f us against %.2f us over %zu of %zu steps", Median(falling[v]),
               Median(falling[3]), falling[v].size(), res[v].profile.size()) +
               (ratio >= 10.0 ? "" : Fmt("; missed by %.1fx", 10.0 - ratio))});
    };
    falling_target(1, "key particles + splashes");
    falling_target(6, "key particles + splashes as groups");
    if (std::strcmp(scene, "lab") == 0) {
      for (int v : {1, 6}) {
        const double q = res[v].p99 / res[v].median;
        report->targets.push_back(
            {std::string("lab: ") + kVariants[v].name + " step p99 / median (" + RealName<R>() +
                 ")",
             "<= 5x", Fmt("%.1fx (p99 %.1f us, median %.2f us)", q, res[v].p99, res[v].median),
             q <= 5.0,
             q <= 5.0 ? ""
                      : Fmt("missed by %.1fx: the steps while a splash's droplets fly", q / 5.0)});
      }
    }
  }
}

const char* kModelsUsage = "models [--csv FILE] [--real fixed|float|double] [--rounds N] [--quick]";

// ---- memory -------------------------------------------------------------------------------

struct Profile {
  const char* name;
  int num, den;  ///< pools scaled by num / den from the default
};
constexpr Profile kProfiles[] = {{"default", 1, 1}, {"tight", 1, 2}, {"roomy", 2, 1}};

WorldCapacity Scaled(WorldCapacity c, const Profile& p) {
  auto s = [&p](uint16_t n) -> uint16_t {
    if (n == 0) return 0;
    const int v = n * p.num / p.den;
    return static_cast<uint16_t>(std::max(1, std::min(v, 65000)));
  };
  return {s(c.particles), s(c.segments), s(c.droplets), s(c.grains), c.groups};
}

struct MemoryRow {
  size_t memory_bytes, object_bytes, buffer_bytes, particles, segments, droplets, grains;
  WorldCapacity capacity;
};

template <class R>
MemoryRow MemoryOf(const SceneDesc& desc, const WorldCapacity& cap) {
  static WorldBox<R> box;
  box.Init(desc, &cap);
  const World<R>& w = box.world;
  MemoryRow r{};
  r.memory_bytes = w.memory_bytes();
  r.object_bytes = sizeof(World<R>);
  r.buffer_bytes = World<R>::BufferBytes(desc, &cap);
  // Pool::bytes() of a pool that was never carved (capacity 0) still counts slot 0.
  r.particles = w.particles().capacity() > 0 ? w.particles().bytes() : 0;
  r.segments = w.segments().capacity() > 0 ? w.segments().bytes() : 0;
  r.droplets = w.droplets().capacity() > 0 ? w.droplets().bytes() : 0;
  r.grains = w.grains().capacity() > 0 ? w.grains().bytes() : 0;
  r.capacity = w.capacity();
  return r;
}

MemoryRow MemoryFor(Real real, const SceneDesc& desc, const WorldCapacity& cap) {
  switch (real) {
    case Real::kFloat:
      return MemoryOf<float>(desc, cap);
    case Real::kDouble:
      return MemoryOf<double>(desc, cap);
    case Real::kFixed:
      break;
  }
  return MemoryOf<Fixed>(desc, cap);
}

std::string Bytes(size_t b) {
  return b >= 10240 ? Fmt("%zu (%.1f KiB)", b, static_cast<double>(b) / 1024.0) : Fmt("%zu", b);
}

}  // namespace

void Models(const Options& o, Report* report) {
  report->csv =
      "scene,variant,real,steps,rounds,step_us_median,step_us_p99,step_us_mean,core_us_median,"
      "mesh_us_median,elements_peak,elements_mean,grain_pool_default,grain_pool_used,"
      "degrade_events,ledger_error_ul,place,delivered_ml,diff_ml,diff_pct_of_liquid\n";
  switch (o.real) {
    case Real::kFloat:
      ModelsOf<float>(o, report);
      break;
    case Real::kDouble:
      ModelsOf<double>(o, report);
      break;
    case Real::kFixed:
      ModelsOf<Fixed>(o, report);
      break;
  }
}

void Memory(const Options&, Report* report) {
  report->csv =
      "scene,real,profile,memory_bytes,sizeof_world,buffer_bytes,particles,segments,droplets,"
      "grains,particles_bytes,segments_bytes,droplets_bytes,grains_bytes\n";
  const Real reals[] = {Real::kFixed, Real::kFloat, Real::kDouble};
  Table summary({"scene", "fixed", "float", "double", "fixed tight", "fixed roomy"});
  Table pools({"scene (fixed, default)", "sizeof(World)", "buffer", "particles", "segments",
               "droplets", "grains"});
  size_t lab_bytes = 0, tap_cup_bytes = 0;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    std::unique_ptr<SceneDesc> desc = LoadBuiltin(Scene_BuiltinName(i));
    const WorldCapacity def = World_DefaultCapacity(*desc);
    std::vector<std::string> row = {desc->name};
    std::string tight, roomy;
    for (Real real : reals) {
      for (const Profile& p : kProfiles) {
        const MemoryRow m = MemoryFor(real, *desc, Scaled(def, p));
        report->csv += Fmt("%s,%s,%s,%zu,%zu,%zu,%u,%u,%u,%u,%zu,%zu,%zu,%zu\n", desc->name,
                           RealText(real), p.name, m.memory_bytes, m.object_bytes, m.buffer_bytes,
                           m.capacity.particles, m.capacity.segments, m.capacity.droplets,
                           m.capacity.grains, m.particles, m.segments, m.droplets, m.grains);
        if (p.num == p.den) row.push_back(Bytes(m.memory_bytes));
        if (real == Real::kFixed && p.num < p.den) tight = Bytes(m.memory_bytes);
        if (real == Real::kFixed && p.num > p.den) roomy = Bytes(m.memory_bytes);
        if (real == Real::kFixed && p.num == p.den) {
          if (std::strcmp(desc->name, "lab") == 0) lab_bytes = m.memory_bytes;
          if (std::strcmp(desc->name, "tap-cup") == 0) tap_cup_bytes = m.memory_bytes;
          auto pool = [](size_t bytes, uint16_t n) {
            return n == 0 ? std::string("-") : Fmt("%zu (%u)", bytes, n);
          };
          pools.Add({desc->name, Fmt("%zu", m.object_bytes),
                     Fmt("%zu", m.memory_bytes - m.object_bytes),
                     pool(m.particles, m.capacity.particles), pool(m.segments, m.capacity.segments),
                     pool(m.droplets, m.capacity.droplets), pool(m.grains, m.capacity.grains)});
        }
      }
    }
    row.push_back(tight);
    row.push_back(roomy);
    summary.Add(row);
  }
  std::printf(
      "\n### memory: bytes of each built-in scene's world (World::memory_bytes() after "
      "Init: sizeof(World) + the buffer it uses)\n\n%s",
      summary.Markdown().c_str());
  std::printf(
      "\nPools (fixed, default capacities): bytes (items); a pool of n items takes "
      "(n + 1) x (sizeof(item) + 4) bytes (slot 0 is null).\n\n%s",
      pools.Markdown().c_str());
  std::printf(
      "\nItem sizes (fixed/float/double): KeyParticle %zu/%zu/%zu, Segment %zu/%zu/%zu, "
      "Grain %zu/%zu/%zu bytes; sizeof(World) %zu/%zu/%zu.\n",
      sizeof(KeyParticle<Fixed>), sizeof(KeyParticle<float>), sizeof(KeyParticle<double>),
      sizeof(Segment<Fixed>), sizeof(Segment<float>), sizeof(Segment<double>), sizeof(Grain<Fixed>),
      sizeof(Grain<float>), sizeof(Grain<double>), sizeof(World<Fixed>), sizeof(World<float>),
      sizeof(World<double>));
  auto target = [report](const char* what, size_t bytes, size_t limit) {
    const bool pass = bytes <= limit;
    const double margin =
        static_cast<double>(static_cast<long long>(limit) - static_cast<long long>(bytes));
    report->targets.push_back(
        {what, Fmt("<= %zu bytes (%zu KiB)", limit, limit / 1024), Fmt("%zu bytes", bytes), pass,
         pass
             ? Fmt("margin %.0f bytes (%.1f %%)", margin, margin / static_cast<double>(limit) * 100)
             : Fmt("over by %.0f bytes", -margin)});
    std::printf("%s: %zu bytes, target <= %zu: %s (%s %lld bytes)\n", what, bytes, limit,
                pass ? "PASS" : "MISS", pass ? "margin" : "over by",
                static_cast<long long>(pass ? margin : -margin));
  };
  std::printf("\n");
  target("lab world (fixed)", lab_bytes, 64 * 1024);
  target("tap-cup world (fixed)", tap_cup_bytes, 4 * 1024);
}

int RunBench(int argc, char** argv, const char* command, const char* allowed, const char* usage,
             void (*bench)(const Options&, Report*), const char* default_csv,
             const char* default_svg) {
  Options o;
  ParseOptions(argc, argv, allowed, command, usage, &o);
  if (o.csv == nullptr) o.csv = default_csv;
  if (o.svg == nullptr) o.svg = default_svg;
  const std::string program = std::string("shizuku-bench ") + command;
  CheckOutputPath(program.c_str(), "--csv", o.csv);
  CheckOutputPath(program.c_str(), "--svg", o.svg);
  std::printf("shizuku-bench %s", command);
  for (int i = 1; i < argc; ++i) std::printf(" %s", argv[i]);
  std::printf("\nmachine: %s\n", MachineLine().c_str());
  const int64_t t0 = MonotonicNs();
  Report r;
  bench(o, &r);
  std::printf("\n(%.1f s)\n", static_cast<double>(MonotonicNs() - t0) / 1e9);
  // "wrote" names only the files that were written.
  const bool csv = o.csv != nullptr && WriteFile(o.csv, r.csv);
  const bool svg = o.svg != nullptr && WriteFile(o.svg, r.svg);
  if (csv || svg) {
    std::printf("wrote%s%s%s%s\n", csv ? " " : "", csv ? o.csv : "", svg ? " " : "",
                svg ? o.svg : "");
  }
  return csv == (o.csv != nullptr) && svg == (o.svg != nullptr) ? 0 : 1;
}

int RunModels(int argc, char** argv) {
  return RunBench(argc, argv, "models", "--csv --real --rounds --quick", kModelsUsage, Models);
}

int RunMemory(int argc, char** argv) {
  return RunBench(argc, argv, "memory", "--csv", "memory [--csv FILE]", Memory);
}

int RunScalars(int argc, char** argv) {
  return RunBench(argc, argv, "scalars", "--csv --rounds --quick",
                  "scalars [--csv FILE] [--rounds N] [--quick]", Scalars);
}

int RunKnobs(int argc, char** argv) {
  return RunBench(argc, argv, "knobs", "--csv --svg --real --rounds --quick",
                  "knobs [--csv FILE] [--svg FILE] [--real fixed|float|double] [--rounds N] "
                  "[--quick]",
                  Knobs, "docs/data/knobs.csv", "docs/data/knobs.svg");
}

int RunAll(int argc, char** argv) {
  Options o;
  ParseOptions(argc, argv, "--out --quick --rounds", "all",
               "all [--out DIR] [--quick] [--rounds N]", &o);
  const std::string dir = o.out != nullptr ? o.out : "docs/data";
  if (!MakeDirs(dir)) {  // --out DIR is made (mkdir -p); the file names are then fine
    std::fprintf(stderr, "shizuku-bench all: --out: cannot create '%s': %s\n", dir.c_str(),
                 std::strerror(errno));
    return 2;
  }
  std::printf("shizuku-bench all");
  for (int i = 1; i < argc; ++i) std::printf(" %s", argv[i]);
  std::printf("\nmachine: %s\n", MachineLine().c_str());
  const int64_t t0 = MonotonicNs();
  struct Step {
    const char* name;
    void (*bench)(const Options&, Report*);
  };
  const Step steps[] = {{"models", Models},
                        {"phases", Phases},
                        {"scalars", Scalars},
                        {"knobs", Knobs},
                        {"memory", Memory}};
  std::vector<Target> targets;
  bool ok = true;
  for (const Step& s : steps) {
    const int64_t ts = MonotonicNs();
    std::printf("\n## %s\n", s.name);
    Report r;
    s.bench(o, &r);
    std::printf("\n(%s: %.1f s)\n", s.name, static_cast<double>(MonotonicNs() - ts) / 1e9);
    ok = WriteFile((dir + "/" + s.name + ".csv").c_str(), r.csv) && ok;
    if (!r.svg.empty()) ok = WriteFile((dir + "/" + s.name + ".svg").c_str(), r.svg) && ok;
    targets.insert(targets.end(), r.targets.begin(), r.targets.end());
  }
  std::printf("\n## targets (issue 4)\n\n");
  Table t({"target", "goal", "measured", "result", "note"});
  for (const Target& x : targets)
    t.Add({x.what, x.goal, x.measured, x.pass ? "PASS" : "MISS", x.note});
  std::fputs(t.Markdown().c_str(), stdout);
  if (ok) {
    std::printf("\nfiles: %s/{models,phases,scalars,knobs,memory}.csv, %s/knobs.svg\n", dir.c_str(),
                dir.c_str());
  }
  std::printf("(all: %.1f s%s)\n", static_cast<double>(MonotonicNs() - t0) / 1e9,
              o.quick ? ", --quick" : "");
  return ok ? 0 : 1;
}

}  // namespace bench
}  // namespace shizuku
