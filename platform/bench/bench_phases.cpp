// shizuku-bench phases: where a step's time goes, phase by phase (World::Step's PhaseClock),
// for key particles (alone, with splashes per droplet, with splashes as groups) and the
// conventional model at N = 40/mL, on `lab` and `heavy-pour`, in one process, interleaved.
//
// The falling liquid's own cost is its phases (StepPhase_IsFalling: emitting, flying,
// landing, splashing, shedding, splitting) plus the mesh a frame draws of it; the containers'
// phases (poses, levels, waves, dyes, flows, the pH) are the same work in both models, so a
// model's ratio over the whole step mixes in a cost that is neither model's. Both are printed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "platform/bench/bench_measure.h"
#include "platform/bench/bench_models.h"
#include "shizuku/splash_groups.h"

namespace shizuku {
namespace bench {
namespace {

struct PhaseVariant {
  const char* name;
  int splash;  ///< 0: none; 1: per droplet; 2: as groups
  ModelKind model;
  int per_ml;
};
constexpr PhaseVariant kPhaseVariants[] = {
    {"key", 0, ModelKind::kKey, 0},
    {"key+splash", 1, ModelKind::kKey, 0},
    {"key+groups", 2, ModelKind::kKey, 0},
    {"conv-40", 0, ModelKind::kConventional, 40},
};
constexpr int kPhaseVariantCount =
    static_cast<int>(sizeof kPhaseVariants / sizeof kPhaseVariants[0]);
constexpr int kConv = 3;

uint64_t NowNs(void*) {
  return static_cast<uint64_t>(MonotonicNs());
}

/// What one clock reading costs (ns): the median of many back-to-back pairs. It is taken off
/// every phase's time, since each phase is charged one reading.
double ClockCostNs() {
  std::vector<double> d;
  for (int i = 0; i < 20001; ++i) {
    const int64_t a = MonotonicNs();
    const int64_t b = MonotonicNs();
    d.push_back(static_cast<double>(b - a));
  }
  return Median(d);
}

/// One timed run: per step, the falling liquid's phases, the containers' phases and the mesh
/// (µs, the clock's cost taken off), and each phase's µs summed over the run.
struct PhaseRun {
  std::vector<double> falling, shared, mesh;
  double phase_us[kStepPhaseCount] = {};
  /// Per step, each phase's µs and then the mesh's (kStepPhaseCount + 1 a step).
  std::vector<double> step_phase;
  std::vector<int> in_air;  ///< elements in the air after each step
};

template <class R>
PhaseRun TimePhases(const SceneDesc& desc, const WorldCapacity& cap, double clock_ns) {
  static WorldBox<R> box;
  box.Init(desc, &cap);
  World<R>& w = box.world;
  MeshBuffer& mesh = SharedMesh();
  PhaseClock clock;
  clock.now = NowNs;
  PhaseRun r;
  const int64_t steps = SceneSteps(desc);
  for (int64_t s = 0; s < steps; ++s) {
    uint64_t before[kStepPhaseCount];
    std::copy(clock.ticks, clock.ticks + kStepPhaseCount, before);
    w.Step(&clock);
    const int64_t m0 = MonotonicNs();
    BuildDrawMesh(w, &mesh);
    const int64_t m1 = MonotonicNs();
    double falling = 0, shared = 0;
    r.step_phase.resize(r.step_phase.size() + kStepPhaseCount + 1, 0.0);
    for (int i = 0; i < kStepPhaseCount; ++i) {
      if (clock.ticks[i] == before[i]) continue;  // not run
      const double us =
          std::max(0.0, (static_cast<double>(clock.ticks[i] - before[i]) - clock_ns) / 1000.0);
      r.phase_us[i] += us;
      r.step_phase[r.step_phase.size() - kStepPhaseCount - 1 + static_cast<size_t>(i)] = us;
      (StepPhase_IsFalling(static_cast<StepPhase>(i)) ? falling : shared) += us;
    }
    r.falling.push_back(falling);
    r.shared.push_back(shared);
    r.mesh.push_back(std::max(0.0, (static_cast<double>(m1 - m0) - clock_ns) / 1000.0));
    r.step_phase.back() = r.mesh.back();
    r.in_air.push_back(w.model() == ModelKind::kConventional
                           ? w.grains().count()
                           : w.particles().count() + SplashGroups_DropletsInFlight(w));
  }
  return r;
}

struct PhaseResult {
  std::vector<std::vector<double>> falling, shared, mesh;  ///< [round][step]
  std::vector<std::vector<double>> phase;                  ///< [round][phase], µs per step
  std::vector<std::vector<double>> step_phase;             ///< [round]: PhaseRun's
  std::vector<int> in_air;
  WorldCapacity capacity{};
};

std::vector<double> Sum(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> s(a.size());
  for (size_t i = 0; i < a.size(); ++i) s[i] = a[i] + b[i];
  return s;
}

std::vector<double> Pick(const std::vector<double>& v, const std::vector<bool>& keep) {
  std::vector<double> out;
  for (size_t i = 0; i < v.size() && i < keep.size(); ++i) {
    if (keep[i]) out.push_back(v[i]);
  }
  return out;
}

// What lab's p99 / median is with each way of making splashes cheaper, in one interleaved
// run (TimeScene, per-step medians over the rounds): per droplet at A = 8 (the default), 6
// and 4 corners; fewer, larger droplets (w, the droplet's volume, 2, 4 and 8 times the
// default: n = ceil(V / 10 w) per splash); as groups; and without splashes. Each with the
// mesh and for the step alone (as if the droplets were drawn for nothing).
struct P99Option {
  const char* name;
  int splash;  ///< 0: none; 1: per droplet; 2: as groups
  Tweak tweak;
};
const P99Option kP99Options[] = {
    {"per droplet, A = 8 (default)", 1, Tweak{}},
    {"per droplet, A = 6", 1,
     [] {
       Tweak t;
       t.corners = 6;
       return t;
     }()},
    {"per droplet, A = 4", 1,
     [] {
       Tweak t;
       t.corners = 4;
       return t;
     }()},
    {"per droplet, 2 w", 1,
     [] {
       Tweak t;
       t.droplet_times = 2;
       return t;
     }()},
    {"per droplet, 4 w", 1,
     [] {
       Tweak t;
       t.droplet_times = 4;
       return t;
     }()},
    {"per droplet, 8 w", 1,
     [] {
       Tweak t;
       t.droplet_times = 8;
       return t;
     }()},
    {"as groups", 2, Tweak{}},
    {"no splashes", 0, Tweak{}},
};

template <class R>
int PeakDropletsInAir(const SceneDesc& desc, const Tweak& t) {
  static WorldBox<R> box;
  InitTweaked(&box, desc, t);
  int peak = 0;
  for (int64_t s = 0; s < SceneSteps(desc); ++s) {
    box.world.Step();
    peak = std::max(peak, SplashGroups_DropletsInFlight(box.world));
  }
  return peak;
}

template <class R>
void LabP99Options(const Options& o) {
  constexpr int n = static_cast<int>(sizeof kP99Options / sizeof kP99Options[0]);
  std::unique_ptr<SceneDesc> base = LoadBuiltin("lab");
  std::unique_ptr<SceneDesc> descs[n];
  for (int v = 0; v < n; ++v) {
    descs[v].reset(new SceneDesc(*base));
    SceneDesc& d = *descs[v];
    d.features &= ~static_cast<uint32_t>(kFeatureSplash | kFeatureSplashGroups);
    if (kP99Options[v].splash > 0) d.features |= kFeatureSplash;
    if (kP99Options[v].splash == 2) d.features |= kFeatureSplashGroups;
  }
  const std::vector<Timing> m = InterleavedTimings(
      n, RoundsOf(o), [&](int v) { return TimeScene<R>(*descs[v], kP99Options[v].tweak); });
  Table t({"lab (" + std::string(RealName<R>()) + ")", "step + mesh: median us", "p99 us",
           "p99 / median", "step alone: median us", "p99 us", "p99 / median",
           "droplets in the air, peak"});
  for (int v = 0; v < n; ++v) {
    const double tm = Median(m[v].total_us), tp = Quantile(m[v].total_us, 0.99);
    const double cm = Median(m[v].core_us), cp = Quantile(m[v].core_us, 0.99);
    t.Add({kP99Options[v].name, Fmt("%.2f", tm), Fmt("%.1f", tp), Fmt("%.1fx", tp / tm),
           Fmt("%.2f", cm), Fmt("%.1f", cp), Fmt("%.1fx", cp / cm),
           Fmt("%d", PeakDropletsInAir<R>(*descs[v], kP99Options[v].tweak))});
  }
  std::printf(
      "\n### lab's p99 / median, by how splashes are made and drawn (%d interleaved "
      "rounds)\n\n%s\n",
      RoundsOf(o), t.Markdown().c_str());
}

template <class R>
void PhasesOf(const Options& o, Report* report) {
  const char* scenes[] = {"lab", "heavy-pour"};
  const int rounds = RoundsOf(o);
  const double clock_ns = ClockCostNs();
  std::printf(
      "\nOne clock reading costs %.0f ns (median of back-to-back pairs); it is taken off "
      "each phase's time.\n",
      clock_ns);
  for (const char* scene : scenes) {
    std::unique_ptr<SceneDesc> base = LoadBuiltin(scene);
    std::unique_ptr<SceneDesc> descs[kPhaseVariantCount];
    PhaseResult res[kPhaseVariantCount];
    for (int v = 0; v < kPhaseVariantCount; ++v) {
      descs[v].reset(new SceneDesc(*base));
      SceneDesc& d = *descs[v];
      d.model = kPhaseVariants[v].model;
      if (kPhaseVariants[v].per_ml > 0) d.particles_per_ml = kPhaseVariants[v].per_ml;
      d.features &= ~static_cast<uint32_t>(kFeatureSplash | kFeatureSplashGroups);
      if (kPhaseVariants[v].splash > 0) d.features |= kFeatureSplash;
      if (kPhaseVariants[v].splash == 2) d.features |= kFeatureSplashGroups;
      res[v].capacity = World_DefaultCapacity(d);
      if (d.model == ModelKind::kConventional) {
        // The pool sized to the run, as `models` does: a probe with a large pool finds the peak.
        WorldCapacity big = res[v].capacity;
        big.grains = static_cast<uint16_t>(std::min<int>(65000, big.grains * 8));
        const PhaseRun probe = TimePhases<R>(d, big, clock_ns);
        const int peak = *std::max_element(probe.in_air.begin(), probe.in_air.end());
        res[v].capacity.grains = static_cast<uint16_t>(std::min<int>(65000, peak + peak / 8 + 16));
      }
      res[v].in_air = TimePhases<R>(d, res[v].capacity, clock_ns).in_air;  // warm-up
    }
    for (int round = 0; round < rounds; ++round) {
      for (int k = 0; k < kPhaseVariantCount; ++k) {
        const int v = round % 2 == 0 ? k : kPhaseVariantCount - 1 - k;
        const PhaseRun r = TimePhases<R>(*descs[v], res[v].capacity, clock_ns);
        res[v].falling.push_back(r.falling);
        res[v].shared.push_back(r.shared);
        res[v].mesh.push_back(r.mesh);
        const double n = static_cast<double>(r.falling.size());
        std::vector<double> per_step(kStepPhaseCount);
        for (int i = 0; i < kStepPhaseCount; ++i) per_step[i] = r.phase_us[i] / n;
        res[v].phase.push_back(per_step);
        res[v].step_phase.push_back(r.step_phase);
      }
    }
    const size_t steps = res[0].in_air.size();
    // Steps while liquid falls: either key+splash or conventional has some in the air.
    std::vector<bool> falls(steps);
    int falls_count = 0;
    for (size_t s = 0; s < steps; ++s) {
      falls[s] = res[1].in_air[s] > 0 || res[kConv].in_air[s] > 0;
      falls_count += falls[s] ? 1 : 0;
    }

    std::printf(
        "\n### phases: %s (%s, %zu steps, %d interleaved rounds; us per step, the "
        "phase's mean over the run, median over the rounds)\n\n",
        scene, RealName<R>(), steps, rounds);
    std::vector<std::string> header = {"phase", "falling liquid's"};
    for (const PhaseVariant& v : kPhaseVariants) header.push_back(v.name);
    Table table(header);
    double phase_median[kPhaseVariantCount][kStepPhaseCount] = {};
    for (int v = 0; v < kPhaseVariantCount; ++v) {
      for (int i = 0; i < kStepPhaseCount; ++i) {
        std::vector<double> x;
        for (const std::vector<double>& round : res[v].phase) x.push_back(round[i]);
        phase_median[v][i] = Median(x);
      }
    }
    for (int i = 0; i < kStepPhaseCount; ++i) {
      bool any = false;
      for (int v = 0; v < kPhaseVariantCount; ++v) any = any || phase_median[v][i] > 0;
      if (!any) continue;
      std::vector<std::string> row = {
          StepPhase_Name(static_cast<StepPhase>(i)),
          StepPhase_IsFalling(static_cast<StepPhase>(i)) ? "yes" : "no"};
      for (int v = 0; v < kPhaseVariantCount; ++v) row.push_back(Fmt("%.3f", phase_median[v][i]));
      table.Add(row);
    }
    {
      // The mesh a frame draws of the falling liquid (the bench builds it after each step).
      std::vector<std::string> row = {"mesh (drawn)", "yes"};
      for (int v = 0; v < kPhaseVariantCount; ++v) {
        std::vector<double> x;
        for (const std::vector<double>& round : res[v].mesh) x.push_back(Mean(round));
        row.push_back(Fmt("%.3f", Median(x)));
      }
      table.Add(row);
    }
    std::printf("%s\n", table.Markdown().c_str());

    // The falling liquid's cost per step (its phases + the mesh) and the whole step.
    Table costs({"variant", "falling + mesh: median us", "while liquid falls: median us", "p99 us",
                 "whole step + mesh: median us", "containers' phases: median us",
                 "conv-40 / this (falling, median while liquid falls)",
                 "conv-40 / this (whole step, median)"});
    struct Figures {
      double falling_median, falling_while, falling_p99, whole_median, shared_median;
    } fig[kPhaseVariantCount];
    for (int v = 0; v < kPhaseVariantCount; ++v) {
      std::vector<std::vector<double>> own(static_cast<size_t>(rounds)),
          whole(static_cast<size_t>(rounds));
      for (int r = 0; r < rounds; ++r) {
        own[r] = Sum(res[v].falling[r], res[v].mesh[r]);
        whole[r] = Sum(own[r], res[v].shared[r]);
      }
      const std::vector<double> own_steps = StepwiseMedian(own);
      fig[v].falling_median = Median(own_steps);
      fig[v].falling_while = Median(Pick(own_steps, falls));
      fig[v].falling_p99 = Quantile(own_steps, 0.99);
      fig[v].whole_median = Median(StepwiseMedian(whole));
      fig[v].shared_median = Median(StepwiseMedian(res[v].shared));
    }
    for (int v = 0; v < kPhaseVariantCount; ++v) {
      const Figures& f = fig[v];
      costs.Add({kPhaseVariants[v].name, Fmt("%.2f", f.falling_median),
                 Fmt("%.2f", f.falling_while), Fmt("%.1f", f.falling_p99),
                 Fmt("%.2f", f.whole_median), Fmt("%.2f", f.shared_median),
                 Fmt("%.1fx", fig[kConv].falling_while / f.falling_while),
                 Fmt("%.1fx", fig[kConv].whole_median / f.whole_median)});
      report->csv += Fmt("%s,%s,%s,%zu,%d,%.4f,%.4f,%.3f,%.4f,%.4f\n", scene,
                         kPhaseVariants[v].name, RealName<R>(), steps, rounds, f.falling_median,
                         f.falling_while, f.falling_p99, f.whole_median, f.shared_median);
    }
    std::printf(
        "Liquid falls in %d of %zu steps (key+splash or conv-40 has some in the air). "
        "Falling = the falling liquid's phases + building its mesh.\n\n%s\n",
        falls_count, steps, costs.Markdown().c_str());
    // The slowest steps: those at or above each variant's p99 of the whole step, each phase's
    // median over the rounds, averaged over them.
    Table slow_table({"variant", "whole step median us", "p99 us", "p99 / median",
                      "slowest 1 %: steps", "their falling phases us",
                      "their containers' phases us", "their mesh us", "largest phase there"});
    for (int v = 0; v < kPhaseVariantCount; ++v) {
      std::vector<std::vector<double>> whole(static_cast<size_t>(rounds));
      for (int r = 0; r < rounds; ++r) {
        whole[r] = Sum(Sum(res[v].falling[r], res[v].mesh[r]), res[v].shared[r]);
      }
      const std::vector<double> w_steps = StepwiseMedian(whole);
      const double median = Median(w_steps), p99 = Quantile(w_steps, 0.99);
      double per_phase[kStepPhaseCount + 1] = {};
      int picked = 0;
      for (size_t st = 0; st < w_steps.size(); ++st) {
        if (w_steps[st] < p99) continue;
        ++picked;
        for (int i = 0; i <= kStepPhaseCount; ++i) {
          std::vector<double> x;
          for (int r = 0; r < rounds; ++r) {
            x.push_back(res[v].step_phase[r][st * (kStepPhaseCount + 1) + static_cast<size_t>(i)]);
          }
          per_phase[i] += Median(x);
        }
      }
      double fall = 0, shared = 0;
      int largest = 0;
      for (int i = 0; i < kStepPhaseCount; ++i) {
        (StepPhase_IsFalling(static_cast<StepPhase>(i)) ? fall : shared) += per_phase[i];
        if (per_phase[i] > per_phase[largest]) largest = i;
      }
      const double n = picked > 0 ? picked : 1;
      const bool mesh_largest = per_phase[kStepPhaseCount] > per_phase[largest];
      slow_table.Add({kPhaseVariants[v].name, Fmt("%.2f", median), Fmt("%.1f", p99),
                      Fmt("%.1fx", p99 / median), Fmt("%d", picked), Fmt("%.1f", fall / n),
                      Fmt("%.1f", shared / n), Fmt("%.1f", per_phase[kStepPhaseCount] / n),
                      mesh_largest
                          ? std::string("the mesh")
                          : Fmt("%s (%.1f us)", StepPhase_Name(static_cast<StepPhase>(largest)),
                                per_phase[largest] / n)});
      if (std::string(scene) == "lab" && v >= 1 && v <= 2) {
        report->targets.push_back({Fmt("lab, %s: whole step p99 / median", kPhaseVariants[v].name),
                                   "<= 5x", Fmt("%.1fx", p99 / median), p99 / median <= 5.0,
                                   Fmt("p99 %.1f us, median %.2f us", p99, median)});
      }
    }
    std::printf("The whole step's p99, and what its slowest steps spend:\n\n%s\n",
                slow_table.Markdown().c_str());
    for (int v = 1; v <= 2; ++v) {
      const double ratio = fig[kConv].falling_while / fig[v].falling_while;
      report->targets.push_back(
          {Fmt("%s: conv-40 / %s, the falling liquid's own cost while it falls (median)", scene,
               kPhaseVariants[v].name),
           ">= 10x", Fmt("%.1fx", ratio), ratio >= 10.0,
           Fmt("%.2f us against %.2f us; whole step %.1fx", fig[v].falling_while,
               fig[kConv].falling_while, fig[kConv].whole_median / fig[v].whole_median)});
    }
  }
}

}  // namespace

void Phases(const Options& o, Report* report) {
  report->csv =
      "scene,variant,real,steps,rounds,falling_us_median,falling_us_median_while_falling,"
      "falling_us_p99,whole_us_median,containers_us_median\n";
  switch (o.real) {
    case Real::kFloat:
      PhasesOf<float>(o, report);
      break;
    case Real::kDouble:
      PhasesOf<double>(o, report);
      break;
    case Real::kFixed:
      PhasesOf<Fixed>(o, report);
      LabP99Options<Fixed>(o);
      break;
  }
}

int RunPhases(int argc, char** argv) {
  return RunBench(argc, argv, "phases", "--csv --real --rounds --quick",
                  "phases [--csv FILE] [--real fixed|float|double] [--rounds N] [--quick]", Phases);
}

}  // namespace bench
}  // namespace shizuku
