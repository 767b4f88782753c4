// `shizuku-bench chemistry`: what the pH costs and how true it is (issue 15), Fixed, float and
// double side by side in one run.
//
//  solve      Chem_PhOfAmounts (what the world calls for one place: the species' terms, then
//             the bisection of Chem_Ph) on eight mixtures, from one strong acid to four
//             species and an indicator (which colours but sets no pH: Chem_Terms gives it no
//             term of the balance): ns per solve, each the median over interleaved rounds
//             (the order reversed every other round) of a batch of solves of every (mixture,
//             scalar type); the fixed/float ratio. Target: <= 5 us in Fixed.
//  how often  the built-in ph-lab, untimed: SoluteState::solves after each step (the pH is
//             solved only where two mixtures met), per step: mean, max, the steps that solved;
//             every species' ledger error at every step.
//  steps      us of World::Step (and of Step + the draw mesh) of ph-lab as it is, of ph-lab
//             with `chemistry` removed, and of lab (which names no species), each step's
//             median over interleaved rounds; lab's world bytes. (lab's instruction count
//             before and after solutes came is callgrind's: docs/performance.md.)
//  titration  ph-lab stepped in every type: after each step the pH of `titrand` (25 mL of
//             0.1 M acetic acid with phenolphthalein, under the NaOH burette) and of `acid`
//             (50 mL of 0.1 M HCl with BTB, into which `base` is poured) against the mL of
//             NaOH each has received (its volume less its start), compared with the analytic
//             curve: the charge balance of the two solutions mixed, with the dilution, in
//             double with libm (read from the scene's own solutions; indicators, of
//             negligible amount, set no pH). Errors: the largest |pH error| where the analytic
//             curve is flatter
//             than 1 pH per mL, and where it is steeper (about the equivalence point) the
//             largest error in volume (the mL at which the analytic curve has the engine's
//             pH, less the mL received). CSV (Fixed and double) and an SVG of the curves.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "platform/bench/bench_measure.h"
#include "platform/bench/bench_models.h"
#include "platform/bench/bench_svg.h"
#include "shizuku/chemistry.h"

namespace shizuku {
namespace bench {
namespace {

// ---- one solve ------------------------------------------------------------------------------

struct Part {
  const char* species;  ///< a built-in species
  double molar;         ///< mol/L in the mixture
};

struct Mixture {
  const char* what;
  int64_t volume_ul;
  std::vector<Part> parts;
};

/// The mixtures timed; "ph-lab titrand half way" is one of those ph-lab solves every step.
std::vector<Mixture> Mixtures() {
  return {
      {"strong acid: 0.01 M HCl", 25000, {{"HCl", 0.01}}},
      {"1e-8 M HCl", 25000, {{"HCl", 1e-8}}},
      {"weak acid: 0.1 M CH3COOH", 25000, {{"CH3COOH", 0.1}}},
      {"weak base: 0.1 M NH3", 25000, {{"NH3", 0.1}}},
      {"buffer: 0.1 M CH3COOH + 0.1 M CH3COONa", 50000, {{"CH3COOH", 0.1}, {"CH3COONa", 0.1}}},
      {"equivalence: 0.05 M CH3COOH + 0.05 M NaOH", 50000, {{"CH3COOH", 0.05}, {"NaOH", 0.05}}},
      {"ph-lab titrand half way (+ phenolphthalein)",
       37500,
       {{"CH3COOH", 0.0667}, {"NaOH", 0.0333}, {"phenolphthalein", 3.33e-5}}},
      {"4 species + indicator: HF, NaF, NH4Cl, CH3COOH, BTB",
       50000,
       {{"HF", 0.02}, {"NaF", 0.03}, {"NH4Cl", 0.01}, {"CH3COOH", 0.01}, {"BTB", 5e-5}}},
  };
}

/// The mixture's species and amounts as a world holds them (pmol in its µL).
template <class R>
void SetUp(const Mixture& m, SoluteState<R>* s, int64_t* pmol) {
  s->count = static_cast<int>(m.parts.size());
  for (int j = 0; j < s->count; ++j) {
    const Part& p = m.parts[static_cast<size_t>(j)];
    const SpeciesDesc* sp = Species_FindBuiltin(p.species);
    if (sp == nullptr) {
      std::fprintf(stderr, "shizuku-bench chemistry: no built-in species %s\n", p.species);
      std::exit(1);
    }
    s->species[j] = *sp;
    pmol[j] = Chem_AmountIn(std::llround(p.molar * 1e12), m.volume_ul);
  }
}

template <class R>
double PhOf(const Mixture& m) {
  static SoluteState<R> s;
  int64_t pmol[kMaxSpecies] = {};
  SetUp(m, &s, pmol);
  return ToDouble(Chem_PhOfAmounts(s, pmol, m.volume_ul));
}

volatile double g_sink;  // keeps the timed results alive

/// ns per solve over a batch of `batch` solves of the same mixture.
template <class R>
double NsPerSolve(const Mixture& m, int batch) {
  static SoluteState<R> s;
  int64_t pmol[kMaxSpecies] = {};
  SetUp(m, &s, pmol);
  double sum = 0;  // used, so the solves cannot be dropped
  const int64_t t0 = MonotonicNs();
  for (int i = 0; i < batch; ++i) sum += ToDouble(Chem_PhOfAmounts(s, pmol, m.volume_ul));
  const int64_t t1 = MonotonicNs();
  g_sink = sum;
  return static_cast<double>(t1 - t0) / batch;
}

constexpr double kSolveTarget = 5000;  ///< ns in Fixed (the issue's Done-when)

struct SolveRow {
  double ns[kRealCount];
  double ph[kRealCount];
};

/// Times the solves and prints them; returns whether every figure is sane.
bool Solves(const Options& o, const std::vector<Mixture>& mixes, Report* report) {
  const int batch = o.quick ? 50 : 200;
  const int rounds = 10 * RoundsOf(o) + 1;
  const int n = static_cast<int>(mixes.size());
  const std::vector<std::vector<double>> ns =
      InterleavedRounds<double>(n * kRealCount, rounds, [&](int v) {
        return SHIZUKU_BENCH_AS(kReals[v % kRealCount], NsPerSolve,
                                mixes[static_cast<size_t>(v / kRealCount)], batch);
      });
  Table t({"mixture", "volume mL", "pH fixed", "pH float", "pH double", "ns fixed", "ns float",
           "ns double", "fixed / float"});
  bool sane = true;
  double worst_fixed = 0, ratio_sum = 0;
  for (int i = 0; i < n; ++i) {
    const Mixture& m = mixes[static_cast<size_t>(i)];
    SolveRow r;
    for (int k = 0; k < kRealCount; ++k) {
      r.ns[k] = Median(ns[static_cast<size_t>(i * kRealCount + k)]);
      r.ph[k] = SHIZUKU_BENCH_AS(kReals[k], PhOf, m);
    }
    for (int k = 0; k < kRealCount; ++k) {
      sane = sane && r.ns[k] > 0 && r.ph[k] >= 0 && r.ph[k] <= 14 &&
             std::fabs(r.ph[k] - r.ph[kRealCount - 1]) < 1e-3;
    }
    worst_fixed = std::max(worst_fixed, r.ns[0]);
    ratio_sum += r.ns[0] / r.ns[1];
    t.Add({m.what, Fmt("%.1f", static_cast<double>(m.volume_ul) / 1000), Fmt("%.4f", r.ph[0]),
           Fmt("%.4f", r.ph[1]), Fmt("%.4f", r.ph[2]), Fmt("%.0f", r.ns[0]), Fmt("%.0f", r.ns[1]),
           Fmt("%.0f", r.ns[2]), Fmt("%.2fx", r.ns[0] / r.ns[1])});
  }
  std::printf(
      "\n### chemistry: one solve (Chem_PhOfAmounts: the species' terms and the bisection), ns "
      "per solve, the median over %d interleaved rounds of %d solves of every mixture and "
      "type (the same mixture over and over: the branches are learnt, as for a place solved "
      "step after step)\n\n%s",
      rounds, batch, t.Markdown().c_str());
  std::printf("\nfixed / float over the mixtures: %.2fx on average\n", ratio_sum / n);
  const bool ok = worst_fixed <= kSolveTarget;
  report->targets.push_back({"one solve in Fixed, the dearest mixture", "<= 5 us",
                             Fmt("%.0f ns", worst_fixed), ok,
                             ok ? Fmt("margin %.0f ns", kSolveTarget - worst_fixed)
                                : Fmt("over by %.0f ns", worst_fixed - kSolveTarget)});
  return sane;
}

// ---- ph-lab: how often, and the titration -----------------------------------------------------

/// One container of ph-lab followed through the run.
struct Followed {
  std::vector<double> ml;  ///< mL of NaOH received after each step (its volume less its start)
  std::vector<double> ph;  ///< its pH after each step
};

struct LabRun {
  std::vector<double> t;        ///< s, after each step
  std::vector<int64_t> solves;  ///< solves in each step
  int64_t init_solves = 0;      ///< at World::Init (every source and filled container)
  /// Arrivals into a container that held liquid (each marks it for a solve): the solves of
  /// containers; the rest are of falling liquid (particles that merged).
  int64_t container_solves = 0;
  int64_t ledger_error = 0;        ///< the largest |error| of any species' ledger
  std::vector<Followed> followed;  ///< as the titrations ask
  std::vector<uint8_t> in_flight;  ///< liquid in the air (anywhere) after the step
};

int ContainerIndex(const SceneDesc& d, const char* name) {
  for (int i = 0; i < d.container_count; ++i)
    if (std::strcmp(d.containers[i].name, name) == 0) return i;
  return -1;
}

int SourceIndex(const SceneDesc& d, const char* name) {
  for (int i = 0; i < d.source_count; ++i)
    if (std::strcmp(d.sources[i].name, name) == 0) return i;
  return -1;
}

template <class R>
LabRun RunLab(const SceneDesc& desc, const std::vector<int>& follow) {
  static WorldBox<R> box;
  box.Init(desc);
  World<R>& w = box.world;
  const SoluteState<R>* s = w.solutes();
  LabRun run;
  if (s == nullptr) return run;
  run.init_solves = s->solves;
  run.followed.resize(follow.size());
  std::vector<int64_t> start, held(static_cast<size_t>(w.container_count()));
  for (int i : follow) start.push_back(w.container(i).volume_ul);
  for (int i = 0; i < w.container_count(); ++i)
    held[static_cast<size_t>(i)] = w.container(i).volume_ul;
  const int64_t steps = SceneSteps(desc);
  int64_t before = s->solves;
  for (int64_t k = 1; k <= steps; ++k) {
    w.Step();
    run.t.push_back(static_cast<double>(k) / desc.step_hz);
    run.solves.push_back(s->solves - before);
    before = s->solves;
    for (int j = 0; j < s->count; ++j) {
      const int64_t e = w.SoluteLedgerOf(j).error;
      run.ledger_error = std::max(run.ledger_error, e < 0 ? -e : e);
    }
    for (int i = 0; i < w.container_count(); ++i) {
      const int64_t v = w.container(i).volume_ul, was = held[static_cast<size_t>(i)];
      run.container_solves += v > was && was > 0 ? 1 : 0;
      held[static_cast<size_t>(i)] = v;
    }
    const VolumeLedger l = w.Ledger();
    run.in_flight.push_back(l.falling_ul + l.droplets_ul > 0 ? 1 : 0);
    for (size_t f = 0; f < follow.size(); ++f) {
      const int i = follow[f];
      run.followed[f].ml.push_back(static_cast<double>(w.container(i).volume_ul - start[f]) / 1000);
      run.followed[f].ph.push_back(ToDouble(w.ContainerPh(i)));
    }
  }
  return run;
}

// The analytic curve: two solutions mixed, by charge balance in double with libm.
constexpr double kKw = 1e-14;

/// A solution as mol/L of each kind of charge it brings.
struct Solution {
  double strong = 0;                             ///< strong cations less strong anions, mol/L
  std::vector<std::pair<double, double>> acids;  ///< weak acids: (mol/L, pKa)
  std::vector<std::pair<double, double>> bases;  ///< weak bases: (mol/L, pKa of BH+)
  double acid_equivalents = 0;  ///< what a strong base titrates: strong and weak acid, mol/L
  double base_equivalents = 0;
};

Solution SolutionOf(const SceneDesc& d, const SolutionDesc& sol) {
  Solution s;
  for (int p = 0; p < sol.count; ++p) {
    const SpeciesDesc& sp = d.species[sol.part[p].species];
    const double c = static_cast<double>(sol.part[p].pmol_per_l) * 1e-12;
    const double pka = static_cast<double>(sp.pka.e6) * 1e-6;
    switch (sp.kind) {
      case SpeciesKind::kStrongAcid:
        s.strong -= c, s.acid_equivalents += c;
        break;
      case SpeciesKind::kStrongBase:
        s.strong += c, s.base_equivalents += c;
        break;
      case SpeciesKind::kWeakAcid:
        s.acids.push_back({c, pka}), s.acid_equivalents += c;
        break;
      case SpeciesKind::kWeakBase:
        s.bases.push_back({c, pka}), s.base_equivalents += c;
        break;
      case SpeciesKind::kSaltOfWeakAcid:  // Na+ and the acid's total
        s.strong += c, s.acids.push_back({c, pka});
        break;
      case SpeciesKind::kSaltOfWeakBase:  // Cl- and the base's total
        s.strong -= c, s.bases.push_back({c, pka});
        break;
      case SpeciesKind::kIndicator:  // of negligible amount: it colours, it sets no pH
        break;
    }
  }
  return s;
}

/// The pH of v0 mL of `a` with v mL of `b` (each species diluted into v0 + v): the root of
/// [H+] + strong + sum BH+ - [OH-] - sum A- = 0, found by halving the pH interval [-2, 16]
/// to 1e-12 (the left side falls as the pH rises).
double MixedPh(const Solution& a, double v0, const Solution& b, double v) {
  const double fa = v0 / (v0 + v), fb = v / (v0 + v);
  auto excess = [&](double ph) {
    const double h = std::pow(10.0, -ph);
    double q = h - kKw / h + fa * a.strong + fb * b.strong;
    for (int side = 0; side < 2; ++side) {
      const Solution& s = side == 0 ? a : b;
      const double f = side == 0 ? fa : fb;
      for (const auto& x : s.acids) q -= f * x.first / (1 + std::pow(10.0, x.second - ph));
      for (const auto& x : s.bases) q += f * x.first / (1 + std::pow(10.0, ph - x.second));
    }
    return q;
  };
  double lo = -2, hi = 16;
  while (hi - lo > 1e-12) {
    const double mid = (lo + hi) / 2;
    if (excess(mid) > 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return (lo + hi) / 2;
}

/// A titration of ph-lab: `container` receives `added` (a source's or another container's
/// solution).
struct Titration {
  const char* container;
  const char* from;  ///< what pours into it
  bool from_source;  ///< `from` is a source (else a container)
  double x_max;      ///< mL, the figure's range
  Solution initial, added;
  double v0 = 0;     ///< mL at the start
  double v_eq = 0;   ///< mL of `added` at the equivalence point
  double ph_eq = 0;  ///< the analytic pH there
  const SpeciesDesc* indicator = nullptr;
  int index = -1;

  double Analytic(double v) const { return MixedPh(initial, v0, added, v); }
  /// |dpH/dV| of the analytic curve, pH per mL.
  double Slope(double v) const {
    const double h = 0.02;
    const double a = Analytic(std::max(0.0, v - h)), b = Analytic(v + h);
    return std::fabs(b - a) / (v + h - std::max(0.0, v - h));
  }
  /// The mL at which the analytic curve has this pH, searched within 2 mL of v.
  double VolumeAt(double ph, double v) const {
    double lo = std::max(0.0, v - 2), hi = v + 2;
    const bool rising = Analytic(hi) > Analytic(lo);
    for (int i = 0; i < 60; ++i) {
      const double mid = (lo + hi) / 2;
      if ((Analytic(mid) < ph) == rising) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return (lo + hi) / 2;
  }
};

std::vector<Titration> Titrations(const SceneDesc& d) {
  std::vector<Titration> out;
  const Titration wanted[] = {{"titrand", "burette", true, 30, {}, {}},
                              {"acid", "base", false, 60, {}, {}}};
  for (Titration t : wanted) {
    t.index = ContainerIndex(d, t.container);
    const int from = t.from_source ? SourceIndex(d, t.from) : ContainerIndex(d, t.from);
    if (t.index < 0 || from < 0) continue;
    const ContainerDesc& c = d.containers[t.index];
    t.initial = SolutionOf(d, c.solution);
    t.added = SolutionOf(d, t.from_source ? d.sources[from].solution : d.containers[from].solution);
    t.v0 = static_cast<double>(c.volume_ul) / 1000;
    t.v_eq = t.added.base_equivalents > 0
                 ? t.v0 * (t.initial.acid_equivalents - t.initial.base_equivalents) /
                       t.added.base_equivalents
                 : 0;
    t.ph_eq = t.Analytic(t.v_eq);
    for (int p = 0; p < c.solution.count; ++p) {
      const SpeciesDesc& sp = d.species[c.solution.part[p].species];
      if (sp.kind == SpeciesKind::kIndicator) t.indicator = &sp;
    }
    out.push_back(t);
  }
  return out;
}

constexpr double kSteepSlope = 1.0;  ///< pH per mL: steeper than this is "the steep part"
constexpr double kFlatLimit = 0.05;  ///< pH: the sanity check's bound away from the steep part

struct CurveError {
  double flat = 0;      ///< the largest |pH error| where the curve is flat
  double flat_at = 0;   ///< mL where `flat` is
  double steep_ul = 0;  ///< the largest |volume error| in the steep part, µL
  double steep_at = 0;  ///< mL there
  int flat_samples = 0, steep_samples = 0;
  double final_ml = 0, final_ph = 0, final_analytic = 0;
};

CurveError ErrorOf(const Titration& t, const Followed& f) {
  CurveError e;
  for (size_t k = 0; k < f.ml.size(); ++k) {
    const double v = f.ml[k], ph = f.ph[k];
    if (v < 0) continue;
    if (t.Slope(v) <= kSteepSlope) {
      ++e.flat_samples;
      const double d = std::fabs(ph - t.Analytic(v));
      if (d > e.flat) e.flat = d, e.flat_at = v;
    } else {
      ++e.steep_samples;
      const double d = std::fabs(t.VolumeAt(ph, v) - v) * 1000;
      if (d > e.steep_ul) e.steep_ul = d, e.steep_at = v;
    }
  }
  if (!f.ml.empty()) {
    e.final_ml = f.ml.back();
    e.final_ph = f.ph.back();
    e.final_analytic = t.Analytic(e.final_ml);
  }
  return e;
}

/// The samples the CSV and the figure keep: the first, the last, and every one at least
/// 0.1 mL or 0.1 pH away from the last kept.
std::vector<size_t> Thinned(const Followed& f) {
  std::vector<size_t> keep;
  for (size_t k = 0; k < f.ml.size(); ++k) {
    if (f.ml[k] < 0) continue;
    const bool last = k + 1 == f.ml.size();
    if (keep.empty() || last || std::fabs(f.ml[k] - f.ml[keep.back()]) >= 0.1 ||
        std::fabs(f.ph[k] - f.ph[keep.back()]) >= 0.1) {
      if (!keep.empty() && f.ml[k] == f.ml[keep.back()] && f.ph[k] == f.ph[keep.back()]) continue;
      keep.push_back(k);
    }
  }
  return keep;
}

std::string Hex(const Rgba& c) {
  auto ch = [](Dec d) {
    return static_cast<int>(
        std::lround(std::min(1.0, std::max(0.0, static_cast<double>(d.e6) * 1e-6)) * 255));
  };
  return Fmt("#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
}

/// The analytic curve's points: every 0.05 mL, every 0.002 mL within 0.5 mL of the
/// equivalence point.
void AnalyticLine(const Titration& t, CurveSeries* s) {
  for (double v = 0; v <= t.x_max + 1e-9;) {
    s->x.push_back(v);
    s->y.push_back(t.Analytic(v));
    v += std::fabs(v - t.v_eq) < 0.5 ? 0.002 : 0.05;
  }
}

}  // namespace

void Chemistry(const Options& o, Report* report) {
  // One solve.
  const std::vector<Mixture> mixes = Mixtures();
  bool sane = Solves(o, mixes, report);

  // ph-lab, untimed: how often, and the titrations.
  std::unique_ptr<SceneDesc> phlab = LoadBuiltin("ph-lab");
  const std::vector<Titration> titrations = Titrations(*phlab);
  std::vector<int> follow;
  for (const Titration& t : titrations) follow.push_back(t.index);
  std::vector<LabRun> runs;
  for (Real real : kReals) runs.push_back(SHIZUKU_BENCH_AS(real, RunLab, *phlab, follow));

  // Steps, timed: ph-lab, ph-lab without chemistry, lab; per type.
  std::unique_ptr<SceneDesc> bare(new SceneDesc(*phlab));
  bare->features &= ~static_cast<uint32_t>(kFeatureChemistry);
  std::unique_ptr<SceneDesc> lab = LoadBuiltin("lab");
  const SceneDesc* scenes[] = {phlab.get(), bare.get(), lab.get()};
  constexpr int kScenes = 3;
  const std::vector<Timing> timed =
      InterleavedTimings(kScenes * kRealCount, RoundsOf(o), [&](int v) {
        return SHIZUKU_BENCH_AS(kReals[v % kRealCount], TimeScene, *scenes[v / kRealCount],
                                Tweak{});
      });
  auto timing = [&](int scene, int real) -> const Timing& {
    return timed[static_cast<size_t>(scene * kRealCount + real)];
  };

  Table often({"real", "solves at Init", "solves in the run", "of containers", "per step: mean",
               "max", "steps that solved", "ledger error", "step us median (mean)",
               "without chemistry", "chemistry's share of the mean step", "world bytes (without)"});
  for (int k = 0; k < kRealCount; ++k) {
    const LabRun& r = runs[static_cast<size_t>(k)];
    int64_t total = 0, peak = 0, solving = 0;
    for (int64_t n : r.solves) {
      total += n;
      peak = std::max(peak, n);
      solving += n > 0 ? 1 : 0;
    }
    const double steps = static_cast<double>(std::max<size_t>(1, r.solves.size()));
    const Timing& with = timing(0, k);
    const Timing& without = timing(1, k);
    const double share = (Mean(with.core_us) - Mean(without.core_us)) / Mean(with.core_us);
    often.Add({RealText(kReals[k]), Fmt("%lld", static_cast<long long>(r.init_solves)),
               Fmt("%lld", static_cast<long long>(total)),
               Fmt("%lld", static_cast<long long>(r.container_solves)),
               Fmt("%.3f", static_cast<double>(total) / steps),
               Fmt("%lld", static_cast<long long>(peak)),
               Fmt("%lld of %zu", static_cast<long long>(solving), r.solves.size()),
               Fmt("%lld", static_cast<long long>(r.ledger_error)),
               Fmt("%.3g (%.3g)", Median(with.core_us), Mean(with.core_us)),
               Fmt("%.3g (%.3g)", Median(without.core_us), Mean(without.core_us)),
               Fmt("%.0f %%", 100 * share),
               Fmt("%zu (%zu)", SHIZUKU_BENCH_AS(kReals[k], WorldBytes, *phlab),
                   SHIZUKU_BENCH_AS(kReals[k], WorldBytes, *bare))});
    sane = sane && r.ledger_error == 0 && total > 0;
  }
  std::printf(
      "\n### chemistry: how often it runs in ph-lab (%.0f s at %d Hz; features %s): "
      "SoluteState::solves after each step (of containers: the arrivals into one that held "
      "liquid; the rest are falling particles that merged); us of World::Step over each step's "
      "median of %d "
      "interleaved rounds, as it is and with `chemistry` removed (no solutes carried, none "
      "solved); chemistry's share: (mean with - mean without) / mean with\n\n%s",
      static_cast<double>(phlab->duration.e6) * 1e-6, phlab->step_hz,
      FeaturesText(phlab->features).c_str(), RoundsOf(o), often.Markdown().c_str());

  Table labt(
      {"real", "lab step us median", "p99", "mean", "step+mesh median", "world bytes", "solutes"});
  for (int k = 0; k < kRealCount; ++k) {
    const Timing& t = timing(2, k);
    const size_t bytes = SHIZUKU_BENCH_AS(kReals[k], WorldBytes, *lab);
    labt.Add({RealText(kReals[k]), Fmt("%.3g", Median(t.core_us)),
              Fmt("%.3g", Quantile(t.core_us, 0.99)), Fmt("%.3g", Mean(t.core_us)),
              Fmt("%.3g", Median(t.total_us)), Fmt("%zu", bytes),
              lab->species_count == 0 ? "none" : "SOME"});
    sane = sane && lab->species_count == 0;
  }
  std::printf(
      "\n### chemistry: lab (features %s) names no species, so it carries no solutes and "
      "never solves (the same rounds)\n\n%s",
      FeaturesText(lab->features).c_str(), labt.Markdown().c_str());

  // The titrations.
  Table tt({"container", "real", "flat samples", "max |pH error| flat", "at mL", "steep samples",
            "max volume error steep, uL", "at mL", "end: mL, pH (analytic)"});
  report->csv = "container,real,t_s,received_ml,ph,analytic_ph,error_ph,in_flight\n";
  std::vector<CurvePanel> panels;
  for (size_t ti = 0; ti < titrations.size(); ++ti) {
    const Titration& t = titrations[ti];
    for (int k = 0; k < kRealCount; ++k) {
      const Followed& f = runs[static_cast<size_t>(k)].followed[ti];
      const CurveError e = ErrorOf(t, f);
      tt.Add({t.container, RealText(kReals[k]), Fmt("%d", e.flat_samples), Fmt("%.5f", e.flat),
              Fmt("%.2f", e.flat_at), Fmt("%d", e.steep_samples), Fmt("%.3g", e.steep_ul),
              Fmt("%.2f", e.steep_at),
              Fmt("%.3f, %.4f (%.4f)", e.final_ml, e.final_ph, e.final_analytic)});
      sane = sane && e.flat_samples > 0 && e.flat < kFlatLimit;
    }
    CurvePanel p;
    p.title = Fmt("%s: %.0f mL with %s, pH against mL received", t.container, t.v0,
                  t.indicator != nullptr ? t.indicator->name : "no indicator");
    p.x_unit = Fmt("mL of NaOH received (from %s)", t.from);
    p.y_unit = "pH";
    p.x_lo = 0, p.x_hi = t.x_max, p.y_lo = 0, p.y_hi = 14;
    if (t.indicator != nullptr) {
      const double pk = static_cast<double>(t.indicator->pka.e6) * 1e-6;
      p.bands.push_back({Fmt("%s turns: pK %.1f +- 1", t.indicator->name, pk), pk - 1, pk + 1,
                         Hex(t.indicator->color_acid), Hex(t.indicator->color_base)});
    }
    p.marks.push_back({Fmt("equivalence %.2f mL, pH %.2f", t.v_eq, t.ph_eq), t.v_eq});
    CurveSeries line{"analytic (charge balance, libm)", "#999999", true, 3, false, {}, {}};
    AnalyticLine(t, &line);
    p.series.push_back(line);
    for (int k : {0, 2}) {  // Fixed and double
      const LabRun& r = runs[static_cast<size_t>(k)];
      const Followed& f = r.followed[ti];
      const bool fixed = k == 0;
      CurveSeries pts{Fmt("shizuku, %s", RealText(kReals[k])),
                      fixed ? "#d62728" : "#1f77b4",
                      false,
                      fixed ? 3.2 : 1.4,
                      !fixed,
                      {},
                      {}};
      for (size_t s : Thinned(f)) {
        pts.x.push_back(f.ml[s]);
        pts.y.push_back(f.ph[s]);
        const double a = t.Analytic(f.ml[s]);
        report->csv += Fmt("%s,%s,%.4f,%.3f,%.5f,%.5f,%.5f,%d\n", t.container, RealText(kReals[k]),
                           r.t[s], f.ml[s], f.ph[s], a, f.ph[s] - a, r.in_flight[s]);
      }
      p.series.push_back(pts);
    }
    panels.push_back(p);
  }
  std::printf(
      "\n### chemistry: ph-lab's titrations against the analytic curve (the scene's two "
      "solutions mixed, with the dilution, charge balance in double with libm; Kw 1e-14), "
      "every step: flat where the analytic curve's slope is <= %.0f pH/mL; in the steep part "
      "the error in volume (the mL at which the analytic curve has the engine's pH, less the "
      "mL received)\n\n%s",
      kSteepSlope, tt.Markdown().c_str());
  for (const Titration& t : titrations) {
    std::printf("%s: %.0f mL at the start, equivalence at %.3f mL of %s (analytic pH %.3f)\n",
                t.container, t.v0, t.v_eq, t.from, t.ph_eq);
  }

  std::printf("\n");
  for (const Target& x : report->targets) {
    std::printf("%s: %s, target %s: %s (%s)\n", x.what.c_str(), x.measured.c_str(), x.goal.c_str(),
                x.pass ? "PASS" : "MISS", x.note.c_str());
  }
  std::printf(
      "checks: every solve timed and within 0.001 of double, every pH in [0, 14], ph-lab's "
      "ledgers exact and solving, lab without solutes, every titration within %.2f pH away "
      "from the steep part: %s\n",
      kFlatLimit, sane ? "yes" : "NO");
  report->svg = CurveSvg(
      "Shizuku ph-lab: titration curves against the analytic charge balance (" + MachineLine() +
          ")",
      "points: the container's pH after each step (thinned to 0.1 mL or 0.1 pH) against the mL "
      "of NaOH it holds; lines: the charge balance in double; band: the indicator's turn",
      panels, 2);
}

int RunChemistry(int argc, char** argv) {
  return RunBench(argc, argv, "chemistry", "--csv --svg --rounds --quick",
                  "chemistry [--csv FILE] [--svg FILE] [--rounds N] [--quick]", Chemistry,
                  "docs/data/titration.csv", "docs/data/titration.svg");
}

}  // namespace bench
}  // namespace shizuku
