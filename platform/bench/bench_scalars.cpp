// `shizuku-bench scalars`: Fixed (Q16.16), float and double side by side.
//
// Cost: `lab` stepped in interleaved rounds of the three types (core step, and step + mesh).
// Accuracy, each against a double-precision reference with fine settings (240 Hz, A = 16
// corners, container nodes 8) and against double with the same settings (which isolates the
// scalar type's own error from the discretisation):
//  (a) level error: per container, the largest |level - level_ref| over the run at equal
//      simulated times (every 4th reference step);
//  (b) the ballistic stream (40 cm, 60 cm/s, released once): time of the first ground
//      contact and the landing point against sqrt(2 h / g) and v t;
//  (c) the volume ledger's error at every step (must be 0);
//  (d) the envelope's enclosed volume over the falling volume (tubes alone), mean over steps.
#include <algorithm>
#include <cmath>

#include "platform/bench/bench_measure.h"
#include "platform/bench/bench_models.h"

namespace shizuku {
namespace bench {
namespace {

struct CostRow {
  std::vector<std::vector<double>> core, total;     ///< [round][step], µs
  std::vector<double> core_profile, total_profile;  ///< each step's median over the rounds
};

template <class R>
void TimeRound(const SceneDesc& lab, CostRow* row) {
  const Timing t = TimeScene<R>(lab, Tweak{});
  row->core.push_back(t.core_us);
  row->total.push_back(t.total_us);
}

struct Accuracy {
  Trace trace;
  Landing landing;
};

template <class R>
Accuracy Measure(const SceneDesc& lab, const Tweak& t) {
  Accuracy a;
  a.trace = TraceScene<R>(lab, t, true);
  a.landing = MeasureLanding<R>(t.step_hz > 0 ? t.step_hz : 60, t);
  return a;
}

}  // namespace

void Scalars(const Options& o, Report* report) {
  std::unique_ptr<SceneDesc> lab = LoadBuiltin("lab");
  const int rounds = RoundsOf(o);
  const char* names[3] = {"fixed", "float", "double"};
  CostRow cost[3];
  TimeScene<Fixed>(*lab, Tweak{});  // warm-up
  TimeScene<float>(*lab, Tweak{});
  TimeScene<double>(*lab, Tweak{});
  for (int round = 0; round < rounds; ++round) {
    for (int k = 0; k < 3; ++k) {
      const int i = round % 2 == 0 ? k : 2 - k;
      if (i == 0) TimeRound<Fixed>(*lab, &cost[0]);
      if (i == 1) TimeRound<float>(*lab, &cost[1]);
      if (i == 2) TimeRound<double>(*lab, &cost[2]);
    }
  }
  for (CostRow& c : cost) {
    c.core_profile = StepwiseMedian(c.core);
    c.total_profile = StepwiseMedian(c.total);
  }
  std::printf(
      "\n### scalars: cost on lab (%lld steps, %d interleaved rounds; each step's median "
      "over the rounds)\n\n",
      static_cast<long long>(SceneSteps(*lab)), rounds);
  Table ct({"real", "step median us", "step p99 us", "step mean us", "step + mesh median us",
            "step + mesh p99 us", "median / fixed", "mean / fixed"});
  report->csv = "section,real,metric,value,unit\n";
  for (int i = 0; i < 3; ++i) {
    const CostRow& c = cost[i];
    const double med = Median(c.core_profile), p99 = Quantile(c.core_profile, 0.99);
    const double mean = Mean(c.core_profile), tmed = Median(c.total_profile);
    const double tp99 = Quantile(c.total_profile, 0.99);
    ct.Add({names[i], Fmt("%.2f", med), Fmt("%.1f", p99), Fmt("%.2f", mean), Fmt("%.2f", tmed),
            Fmt("%.1f", tp99), Fmt("%.2f", med / Median(cost[0].core_profile)),
            Fmt("%.2f", mean / Mean(cost[0].core_profile))});
    report->csv += Fmt("cost,%s,step_us_median,%.3f,us\n", names[i], med);
    report->csv += Fmt("cost,%s,step_us_p99,%.3f,us\n", names[i], p99);
    report->csv += Fmt("cost,%s,step_us_mean,%.3f,us\n", names[i], mean);
    report->csv += Fmt("cost,%s,step_mesh_us_median,%.3f,us\n", names[i], tmed);
    report->csv += Fmt("cost,%s,step_mesh_us_p99,%.3f,us\n", names[i], tp99);
  }
  std::fputs(ct.Markdown().c_str(), stdout);

  // Accuracy.
  Tweak fine;
  fine.step_hz = 240;
  fine.corners = 16;
  fine.nodes = 8;
  const Accuracy ref = Measure<double>(*lab, fine);
  const Accuracy acc[3] = {Measure<Fixed>(*lab, Tweak{}), Measure<float>(*lab, Tweak{}),
                           Measure<double>(*lab, Tweak{})};
  const int containers = lab->container_count;
  std::vector<std::string> header = {"real"};
  for (int c = 0; c < containers; ++c)
    header.push_back(std::string(lab->containers[c].name) + " level err mm (vs ref / vs double)");
  header.insert(header.end(), {"landing time err ms (contact / centre)", "landing x err mm",
                               "ledger error uL", "mesh volume ratio mean (min-max)"});
  Table at(header);
  const double T = BallisticTime(), X = BallisticX();
  auto row_for = [&](const char* name, const Accuracy& a, bool is_ref) {
    std::vector<std::string> row = {name};
    for (int c = 0; c < containers; ++c) {
      const double vs_ref =
          is_ref ? 0.0
                 : MaxDifferenceAtEqualTimes(a.trace.level_cm[c], 60, ref.trace.level_cm[c], 240) *
                       10.0;
      const double vs_double = is_ref ? 0.0
                                      : MaxDifferenceAtEqualTimes(a.trace.level_cm[c], 60,
                                                                  acc[2].trace.level_cm[c], 60) *
                                            10.0;
      row.push_back(is_ref ? std::string("(reference)") : Fmt("%.3f / %.4f", vs_ref, vs_double));
      if (!is_ref) {
        report->csv +=
            Fmt("accuracy,%s,level_err_vs_ref_%s,%.5f,mm\n", name, lab->containers[c].name, vs_ref);
        report->csv += Fmt("accuracy,%s,level_err_vs_double_%s,%.6f,mm\n", name,
                           lab->containers[c].name, vs_double);
      }
    }
    const Landing& l = a.landing;
    row.push_back(l.ok ? Fmt("%+.2f / %+.4f", (l.contact_s - T) * 1e3, (l.cross_s - T) * 1e3)
                       : std::string("no landing"));
    row.push_back(l.ok ? Fmt("%+.4f", (l.cross_x - X) * 10.0) : std::string("-"));
    const int64_t ledger = std::max(a.trace.max_ledger_error, l.max_ledger_error);
    row.push_back(Fmt("%lld", static_cast<long long>(ledger)));
    row.push_back(
        Fmt("%.3f (%.3f-%.3f)", a.trace.ratio_mean, a.trace.ratio_min, a.trace.ratio_max));
    at.Add(row);
    report->csv += Fmt("accuracy,%s,landing_contact_err,%.4f,ms\n", name, (l.contact_s - T) * 1e3);
    report->csv +=
        Fmt("accuracy,%s,landing_centre_time_err,%.6f,ms\n", name, (l.cross_s - T) * 1e3);
    report->csv += Fmt("accuracy,%s,landing_x_err,%.6f,mm\n", name, (l.cross_x - X) * 10.0);
    report->csv +=
        Fmt("accuracy,%s,ledger_error_max,%lld,uL\n", name, static_cast<long long>(ledger));
    report->csv += Fmt("accuracy,%s,mesh_volume_ratio_mean,%.5f,ratio\n", name, a.trace.ratio_mean);
    report->csv += Fmt("accuracy,%s,mesh_volume_ratio_min,%.5f,ratio\n", name, a.trace.ratio_min);
    report->csv += Fmt("accuracy,%s,mesh_volume_ratio_max,%.5f,ratio\n", name, a.trace.ratio_max);
    for (int c = 0; c < containers; ++c) {
      report->csv += Fmt("accuracy,%s,final_volume_%s,%.3f,mL\n", name, lab->containers[c].name,
                         static_cast<double>(a.trace.final_ul[c]) / 1000.0);
    }
  };
  for (int i = 0; i < 3; ++i) row_for(names[i], acc[i], false);
  row_for("ref: double 240 Hz A16 n8", ref, true);
  std::printf(
      "\n### scalars: accuracy on lab and the ballistic stream (h %.0f cm, v %.0f cm/s: "
      "closed form t = %.4f s, x = %.3f cm)\n\n",
      kBallisticHeight, kBallisticSpeed, T, X);
  std::fputs(at.Markdown().c_str(), stdout);
  std::printf(
      "\nLevel error: largest |level - level_ref| at equal simulated times over the 12 s run, "
      "against the fine reference (double, 240 Hz, A = 16, nodes 8) / against double with the "
      "same settings.\nLanding: the step whose ring first touched the table (quantised to a "
      "step, and the ring's lowest corner is below the centre) / the centre's crossing of "
      "y = 0 on the parabola through its last positions; x at that crossing.\nMesh volume "
      "ratio: Mesh_EnclosedVolume(Envelope_BuildMesh(w, &mesh, false)) / (falling + droplet "
      "volume), over the %d..%d steps with liquid in the air.\n",
      acc[0].trace.ratio_steps, ref.trace.ratio_steps);
  int64_t worst = 0;
  for (const Accuracy& a : acc)
    worst = std::max({worst, a.trace.max_ledger_error, a.landing.max_ledger_error});
  worst = std::max({worst, ref.trace.max_ledger_error, ref.landing.max_ledger_error});
  report->targets.push_back({"volume ledger error, every step, fixed/float/double", "0 uL",
                             Fmt("%lld uL", static_cast<long long>(worst)), worst == 0,
                             "lab and the ballistic stream, and the reference"});
}

}  // namespace bench
}  // namespace shizuku
