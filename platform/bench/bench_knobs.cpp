// `shizuku-bench knobs`: each quality knob's cost against its error, one row per setting,
// the other knobs at their defaults, the scalar type of --real (Fixed by default). Costs are
// over interleaved rounds of all the knob's settings (each step's median over the rounds);
// errors are deterministic.
//
//  step rate   30..240 Hz. Cost: µs of step + mesh per simulated second of `lab`. Error: the
//              ballistic stream's landing time (the step whose ring touches the table) against
//              sqrt(2 h / g), mean over heights 20..60 cm; also its landing x, and lab's final
//              glass volume against double at 240 Hz.
//  corners A   3..16. Cost: µs per step of `trickle` (two streams with splashes: the knob's
//              work is per particle and droplet, which an idle step of `lab` hardly has).
//              Error: the conversion split (eq. 3.3): a lone 1 mL particle falling onto the
//              wall plane of a box at offsets -0.9..0.9 tube radii, the fraction that enters
//              the box against the area fraction of its disc (mean |difference|); also the
//              envelope's volume ratio deviation |ratio - 1| on `lab`.
//  distance D  0.25..4 cm. Cost: µs per step of `trickle`, and its key particles in flight.
//              Error: the tube radius along a 30 mL/s stream falling 40 cm (splitting off, so
//              that it stays one piece) against the ideal radius sqrt(q / (pi v)), RMS of the
//              relative error.
//  split S     0.5..4. Cost: µs per step of `trickle`. Error: pieces in flight of a 2 mL/s
//              trickle and a 30 mL/s stream falling 50 cm against the Rayleigh-Plateau
//              expectation (mean relative error of the two).
//  nodes       2..8 (ContainerShape::nodes). Cost: ns per Container_Level call. Error: level
//              against double with 8 nodes, a tilted cylinder and a frustum (lab's beaker and
//              glass), tilts 0..180 degrees, 2..98 % of V_m (largest |error|).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "platform/bench/bench_measure.h"
#include "platform/bench/bench_models.h"
#include "platform/bench/bench_svg.h"
#include "shizuku/container.h"

namespace shizuku {
namespace bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Extra {
  std::string name;
  double value;
  std::string unit;
};

struct Row {
  std::string knob, setting;
  double cost;
  std::string cost_unit;
  double error;
  std::string error_unit;
  std::vector<Extra> extras;
  bool pareto = false;
};

/// Runs `time(setting index)` (a deterministic run's per-step times, or one batch's time) for
/// every setting in interleaved rounds (order reversed every other round), takes each step's
/// median over the rounds (StepwiseMedian) and returns `reduce` of that for each setting.
template <class F, class G>
std::vector<double> Interleaved(int settings, int rounds, F&& time, G&& reduce) {
  std::vector<std::vector<std::vector<double>>> samples(static_cast<size_t>(settings));
  for (int i = 0; i < settings; ++i) time(i);  // warm-up
  for (int r = 0; r < rounds; ++r) {
    for (int k = 0; k < settings; ++k) {
      const int i = r % 2 == 0 ? k : settings - 1 - k;
      samples[i].push_back(time(i));
    }
  }
  std::vector<double> m;
  for (const auto& s : samples) m.push_back(reduce(StepwiseMedian(s)));
  return m;
}

double MedianOf(const std::vector<double>& v) {
  return Median(v);
}

int ContainerIndex(const SceneDesc& d, const char* name) {
  for (int i = 0; i < d.container_count; ++i)
    if (std::strcmp(d.containers[i].name, name) == 0) return i;
  return 0;
}

// ---- step rate ----------------------------------------------------------------------------

template <class R>
void StepRate(const Options& o, std::vector<Row>* rows) {
  const int hz[] = {30, 45, 60, 90, 120, 180, 240};
  const int n = static_cast<int>(sizeof hz / sizeof hz[0]);
  std::unique_ptr<SceneDesc> lab = LoadBuiltin("lab");
  const double seconds = static_cast<double>(lab->duration.e6) / 1e6;
  const std::vector<double> cost = Interleaved(
      n, RoundsOf(o),
      [&](int i) {
        Tweak t;
        t.step_hz = hz[i];
        return TimeScene<R>(*lab, t).total_us;
      },
      [seconds](const std::vector<double>& steps) {
        double sum = 0;
        for (double x : steps) sum += x;
        return sum / seconds;
      });
  Tweak ref_tweak;
  ref_tweak.step_hz = 240;
  const int glass = ContainerIndex(*lab, "glass");
  const double ref_glass =
      static_cast<double>(TraceScene<double>(*lab, ref_tweak, false).final_ul[glass]) / 1000.0;
  for (int i = 0; i < n; ++i) {
    Tweak t;
    t.step_hz = hz[i];
    // Landing: the mean over release heights 20..60 cm (one height alone shows the step's
    // quantisation by chance: from 40 cm, 30 Hz and 60 Hz both see the landing at 0.3 s).
    double time_err = 0, x_err = 0;
    int heights = 0;
    for (int h = 20; h <= 60; ++h, ++heights) {
      const Landing l = MeasureLanding<R>(hz[i], t, h);
      time_err += std::fabs(l.contact_s - BallisticTime(h));
      x_err += std::fabs(l.cross_x - BallisticX(h));
    }
    time_err /= heights;
    x_err /= heights;
    const double glass_ml =
        static_cast<double>(TraceScene<R>(*lab, t, false).final_ul[glass]) / 1000.0;
    rows->push_back({"step rate",
                     Fmt("%d Hz", hz[i]),
                     cost[i],
                     "us per simulated s (lab)",
                     time_err * 1e3,
                     "ms landing time (mean, 20-60 cm)",
                     {{"landing x error", x_err * 10.0, "mm"},
                      {"lab glass volume error", std::fabs(glass_ml - ref_glass), "mL"},
                      {"lab glass volume", glass_ml, "mL"}}});
  }
}

// ---- corners ------------------------------------------------------------------------------

/// Fraction of a disc of radius 1 on the near side of a line at signed distance u from its
/// centre (u > 0: the centre is on the near side).
double DiscFraction(double u) {
  u = std::max(-1.0, std::min(1.0, u));
  return 1.0 - (std::acos(u) - u * std::sqrt(1 - u * u)) / kPi;
}

constexpr int kSplitOffsets = 19;  // u = -0.9, -0.8, ..., 0.9

double SplitOffset(int i) {
  return -0.9 + 0.1 * i;
}

/// Mean |fraction into the box - disc fraction| over the offsets, for A corners.
template <class R>
double SplitError(int corners) {
  // A lone particle (released for one step at 60 mL/s: 1 mL) is a double cone holding V:
  // tube radius r = cbrt(3 V / (2 pi)).
  const double r = std::cbrt(3.0 * 1.0 / (2.0 * kPi));
  double sum = 0;
  for (int i = 0; i < kSplitOffsets; ++i) {
    const double u = SplitOffset(i);
    const double x = 5.0 - u * r;  // the box's inner wall plane is x = 5
    const std::string text =
        Fmt("[scene]\nname = split\nstep_hz = 60\nduration = 2\n[container box]\nshape = box\n"
            "size = 10 4 10\nwall = 0.5\nposition = 0 2.5 0\n[source tap]\nposition = %.6f 20 0\n"
            "rate = 60\nopen = 0-0.001\n",
            x);
    std::unique_ptr<SceneDesc> d = ParseScene(text, "split");
    Tweak t;
    t.corners = corners;
    static WorldBox<R> box;
    InitTweaked(&box, *d, t);
    World<R>& w = box.world;
    for (int k = 0; k < 120; ++k) w.Step();
    const double in_box = static_cast<double>(w.container(0).volume_ul) /
                          static_cast<double>(w.container(0).volume_ul + w.ground_ul());
    sum += std::fabs(in_box - DiscFraction(u));
  }
  return sum / kSplitOffsets;
}

/// The same error for the corner rule's limit of many corners (a fraction of the circle's
/// perimeter instead of its area): the floor that more corners cannot go below.
double SplitErrorLimit() {
  double sum = 0;
  for (int i = 0; i < kSplitOffsets; ++i) {
    const double u = SplitOffset(i);
    sum += std::fabs((1.0 - std::acos(u) / kPi) - DiscFraction(u));
  }
  return sum / kSplitOffsets;
}

template <class R>
void Corners(const Options& o, std::vector<Row>* rows) {
  const int corners[] = {3, 4, 6, 8, 12, 16};
  const int n = static_cast<int>(sizeof corners / sizeof corners[0]);
  std::unique_ptr<SceneDesc> lab = LoadBuiltin("lab"), trickle = LoadBuiltin("trickle");
  const std::vector<double> cost = Interleaved(
      n, RoundsOf(o),
      [&](int i) {
        Tweak t;
        t.corners = corners[i];
        return TimeScene<R>(*trickle, t).total_us;
      },
      MedianOf);
  for (int i = 0; i < n; ++i) {
    Tweak t;
    t.corners = corners[i];
    const Trace tr = TraceScene<R>(*lab, t, true);
    rows->push_back({"corners A",
                     Fmt("A=%d", corners[i]),
                     cost[i],
                     "us per step (trickle)",
                     SplitError<R>(corners[i]) * 100.0,
                     "% split error",
                     {{"mesh volume |ratio - 1| mean", tr.ratio_dev_mean * 100.0, "%"},
                      {"mesh volume ratio min", tr.ratio_min, "ratio"},
                      {"mesh volume ratio max", tr.ratio_max, "ratio"}}});
  }
}

// ---- distance D ---------------------------------------------------------------------------

struct RadiusProfile {
  double rms = 0, bias = 0;
  int samples = 0;
};

template <class R>
RadiusProfile StreamRadius(double distance) {
  const double q = 30, h = 40;
  const std::string text =
      Fmt("[scene]\nname = radius\nstep_hz = 60\nduration = 3\n[source tap]\nposition = 0 %.0f 0\n"
          "rate = %.0f\nopen = 0-3\n",
          h, q);
  std::unique_ptr<SceneDesc> d = ParseScene(text, "radius");
  Tweak t;
  t.key_distance = distance;
  t.split_ratio = 1000;  // never cut (age / breakup time stays below 100): one piece
  static WorldBox<R> box;
  InitTweaked(&box, *d, t);
  World<R>& w = box.world;
  RadiusProfile rp;
  double sq = 0, sum = 0;
  for (int step = 1; step <= 180; ++step) {
    w.Step();
    if (step <= 60) continue;  // 1 s: the stream has reached the table
    for (uint16_t ss = 1; ss <= w.segments().capacity(); ++ss) {
      if (!w.segments().AliveAt(ss)) continue;
      const Segment<R>& seg = w.segments().At(ss);
      for (uint16_t s = seg.front; s != 0; s = w.particles().At(s).newer) {
        const KeyParticle<R>& p = w.particles().At(s);
        const double depth = h - ToDouble(p.position.y);
        if (s == seg.front || p.absorbed != 0 || depth < 0.5) continue;
        const double ideal = std::sqrt(q / (kPi * std::sqrt(2 * kGravity * depth)));
        const double rel = ToDouble(w.TubeRadius(s)) / ideal - 1.0;
        sq += rel * rel;
        sum += rel;
        ++rp.samples;
      }
    }
  }
  if (rp.samples > 0) {
    rp.rms = std::sqrt(sq / rp.samples);
    rp.bias = sum / rp.samples;
  }
  return rp;
}

template <class R>
void Distance(const Options& o, std::vector<Row>* rows) {
  const double ds[] = {0.25, 0.5, 1, 2, 4};
  const int n = static_cast<int>(sizeof ds / sizeof ds[0]);
  std::unique_ptr<SceneDesc> trickle = LoadBuiltin("trickle");
  const std::vector<double> cost = Interleaved(
      n, RoundsOf(o),
      [&](int i) {
        Tweak t;
        t.key_distance = ds[i];
        return TimeScene<R>(*trickle, t).total_us;
      },
      MedianOf);
  for (int i = 0; i < n; ++i) {
    Tweak t;
    t.key_distance = ds[i];
    const Trace tr = TraceScene<R>(*trickle, t, false);
    const RadiusProfile rp = StreamRadius<R>(ds[i]);
    rows->push_back(
        {"distance D",
         Fmt("D=%g", ds[i]),
         cost[i],
         "us per step (trickle)",
         rp.rms * 100.0,
         "% RMS radius error",
         {{"particles in flight, peak", static_cast<double>(tr.peak_particles), "particles"},
          {"particles in flight, mean", tr.mean_particles, "particles"},
          {"radius bias", rp.bias * 100.0, "%"}}});
  }
}

// ---- split S ------------------------------------------------------------------------------

/// Rayleigh-Plateau expectation for a stream of q mL/s released at rest, falling `fall` cm:
/// it breaks where its fall time equals the breakup time c r^1.5 of its radius there
/// (r = sqrt(q / (pi v))), into drops of the fastest mode's wavelength 9.02 r; the pieces
/// in flight are the unbroken part plus the drops between there and the table.
struct Expectation {
  double breakup_depth, pieces;
};

Expectation Rayleigh(double q, double fall, double capillary) {
  auto radius = [q](double depth) {
    return std::sqrt(q / (kPi * std::sqrt(2 * kGravity * depth)));
  };
  double lo = 1e-4, hi = fall;
  for (int i = 0; i < 100; ++i) {
    const double mid = std::sqrt(lo * hi);
    const double t = std::sqrt(2 * mid / kGravity);
    const double r = radius(mid);
    if (t < capillary * r * std::sqrt(r)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  Expectation e{lo, 1.0};
  if (lo < fall) {
    const double r = radius(lo);
    const double drop = kPi * r * r * 9.02 * r;
    e.pieces = 1.0 + q * (std::sqrt(2 * fall / kGravity) - std::sqrt(2 * lo / kGravity)) / drop;
  }
  return e;
}

struct Pieces {
  double mean_pieces = 0;    ///< segments in flight, mean over the steady steps
  double breakup_depth = 0;  ///< cm below the tap of the cuts that part the stream from the tap
  int cuts = 0;
};

template <class R>
Pieces CountPieces(double q, double split) {
  const double h = 50;
  const std::string text =
      Fmt("[scene]\nname = pieces\nstep_hz = 60\nduration = 3\n[source tap]\nposition = 0 %.0f 0\n"
          "rate = %g\nopen = 0-3\n",
          h, q);
  std::unique_ptr<SceneDesc> d = ParseScene(text, "pieces");
  Tweak t;
  t.split_ratio = split;
  static WorldBox<R> box;
  InitTweaked(&box, *d, t);
  World<R>& w = box.world;
  Pieces p;
  int samples = 0;
  uint32_t attached = 0;  // segment slot << 16 | front slot of the piece joined to the tap
  double depth_sum = 0;
  for (int step = 1; step <= 180; ++step) {
    w.Step();
    // A cut makes a new piece joined to the tap, whose front is where the stream was cut.
    uint32_t now = 0;
    double depth = 0;
    for (uint16_t ss = 1; ss <= w.segments().capacity(); ++ss) {
      if (!w.segments().AliveAt(ss)) continue;
      const Segment<R>& seg = w.segments().At(ss);
      if (seg.emitter == kSegmentDetached || (seg.flags & kSegmentFrontLanded) != 0) continue;
      now = uint32_t{ss} << 16 | seg.front;
      depth = h - ToDouble(w.particles().At(seg.front).position.y);
    }
    if (step > 60 && now != 0 && attached != 0 && now != attached) {
      depth_sum += depth;
      ++p.cuts;
    }
    attached = now;
    if (step <= 60) continue;  // the first second: the stream on its way down
    p.mean_pieces += w.segments().count();
    ++samples;
  }
  p.mean_pieces /= samples;
  p.breakup_depth = p.cuts > 0 ? depth_sum / p.cuts : h;  // no cut: whole down to the table
  return p;
}

template <class R>
void Split(const Options& o, std::vector<Row>* rows) {
  const double ss[] = {0.5, 1, 2, 4};
  const int n = static_cast<int>(sizeof ss / sizeof ss[0]);
  std::unique_ptr<SceneDesc> trickle = LoadBuiltin("trickle");
  const std::vector<double> cost = Interleaved(
      n, RoundsOf(o),
      [&](int i) {
        Tweak t;
        t.split_ratio = ss[i];
        return TimeScene<R>(*trickle, t).total_us;
      },
      MedianOf);
  const double c = ToDouble(World_DefaultParams<double>().capillary_constant);
  const Expectation thin = Rayleigh(2, 50, c), thick = Rayleigh(30, 50, c);
  for (int i = 0; i < n; ++i) {
    const Pieces a = CountPieces<R>(2, ss[i]), b = CountPieces<R>(30, ss[i]);
    const double err = (std::fabs(a.mean_pieces - thin.pieces) / thin.pieces +
                        std::fabs(b.mean_pieces - thick.pieces) / thick.pieces) /
                       2;
    rows->push_back(
        {"split S",
         Fmt("S=%g", ss[i]),
         cost[i],
         "us per step (trickle)",
         err * 100.0,
         "% pieces error",
         {{"2 mL/s pieces (expected " + Fmt("%.1f", thin.pieces) + ")", a.mean_pieces, "pieces"},
          {"30 mL/s pieces (expected " + Fmt("%.1f", thick.pieces) + ")", b.mean_pieces, "pieces"},
          {"2 mL/s breakup depth (expected " + Fmt("%.1f", thin.breakup_depth) + ")",
           a.breakup_depth, "cm"},
          {"30 mL/s breakup depth (expected " + Fmt("%.1f", thick.breakup_depth) + ")",
           b.breakup_depth, "cm"}}});
  }
}

// ---- container nodes ----------------------------------------------------------------------

struct LevelQuery {
  int shape;  ///< 0 cylinder, 1 frustum
  Angle tilt;
  double volume;  ///< mL
};

template <class R>
struct LevelBatch {
  ContainerShape<R> shapes[2];
  std::vector<Vec3<R>> up;
  std::vector<R> volume;
  std::vector<int> shape;
};

template <class R>
LevelBatch<R> MakeBatch(const SceneDesc& d, const std::vector<LevelQuery>& qs, int nodes) {
  LevelBatch<R> b;
  for (int s = 0; s < 2; ++s) {
    b.shapes[s] = ContainerShape_FromDesc<R>(d.containers[s]);
    b.shapes[s].nodes = nodes;
  }
  for (const LevelQuery& q : qs) {
    b.up.push_back(Container_Up(Mat3_FromTilt<R>(q.tilt, Angle{0}, Angle{0})));
    b.volume.push_back(FromDouble<R>(q.volume));
    b.shape.push_back(q.shape);
  }
  return b;
}

volatile double g_sink;  // keeps the timed results alive

template <class R>
double TimeBatch(const LevelBatch<R>& b, int repeats) {
  double sink = 0;
  const int64_t t0 = MonotonicNs();
  for (int r = 0; r < repeats; ++r) {
    for (size_t i = 0; i < b.up.size(); ++i) {
      sink += ToDouble(Container_Level(b.shapes[b.shape[i]], b.up[i], b.volume[i]));
    }
  }
  const int64_t t1 = MonotonicNs();
  g_sink = sink;
  return static_cast<double>(t1 - t0) /
         (static_cast<double>(repeats) * static_cast<double>(b.up.size()));
}

template <class R>
void Nodes(const Options& o, std::vector<Row>* rows) {
  const std::string text =
      "[container beaker]\nshape = cylinder\nradius = 4\nheight = 10\nwall = 0.3\n"
      "position = 0 0 0\n"
      "[container glass]\nshape = frustum\nradius_bottom = 3\nradius_top = 4.5\nheight = 12\n"
      "wall = 0.2\nposition = 0 0 0\n";
  std::unique_ptr<SceneDesc> d = ParseScene(text, "nodes");
  // Queries: tilts 0..180 degrees by 5, volumes 2..98 % of V_m at that tilt (double).
  std::vector<LevelQuery> qs;
  const double fractions[] = {0.02, 0.1, 0.25, 0.5, 0.75, 0.9, 0.98};
  for (int s = 0; s < 2; ++s) {
    const ContainerShape<double> shape = ContainerShape_FromDesc<double>(d->containers[s]);
    for (int deg = 0; deg <= 180; deg += 5) {
      const Angle a = Angle_FromDegreesE6(int64_t{deg} * 1000000);
      const double vm =
          Container_MaxVolume(shape, Container_Up(Mat3_FromTilt<double>(a, Angle{0}, Angle{0})));
      if (vm < 1) continue;
      for (double f : fractions) qs.push_back({s, a, vm * f});
    }
  }
  const LevelBatch<double> ref = MakeBatch<double>(*d, qs, 8);
  const int first = kContainerMinNodes, n = kContainerMaxNodes - kContainerMinNodes + 1;
  std::vector<LevelBatch<R>> batches;
  for (int i = 0; i < n; ++i) batches.push_back(MakeBatch<R>(*d, qs, first + i));
  const int repeats = o.quick ? 4 : 20;
  const std::vector<double> cost = Interleaved(
      n, RoundsOf(o), [&](int i) { return std::vector<double>{TimeBatch(batches[i], repeats)}; },
      MedianOf);
  for (int i = 0; i < n; ++i) {
    const LevelBatch<double> same_type_ref = MakeBatch<double>(*d, qs, first + i);
    double worst[2] = {0, 0}, worst_double = 0, sum = 0;
    for (size_t k = 0; k < qs.size(); ++k) {
      const int s = qs[k].shape;
      const double want = Container_Level(ref.shapes[s], ref.up[k], ref.volume[k]);
      const double got =
          ToDouble(Container_Level(batches[i].shapes[s], batches[i].up[k], batches[i].volume[k]));
      const double got_double =
          Container_Level(same_type_ref.shapes[s], same_type_ref.up[k], same_type_ref.volume[k]);
      const double e = std::fabs(got - want) * 1e4;  // µm
      worst[s] = std::max(worst[s], e);
      worst_double = std::max(worst_double, std::fabs(got_double - want) * 1e4);
      sum += e;
    }
    rows->push_back({"container nodes",
                     Fmt("n=%d", first + i),
                     cost[i],
                     "ns per Container_Level",
                     std::max(worst[0], worst[1]),
                     "um level error",
                     {{"cylinder max", worst[0], "um"},
                      {"frustum max", worst[1], "um"},
                      {"mean", sum / static_cast<double>(qs.size()), "um"},
                      {"double with these nodes, max", worst_double, "um"}}});
  }
}

template <class R>
void KnobsOf(const Options& o, std::vector<Row>* rows) {
  StepRate<R>(o, rows);
  Corners<R>(o, rows);
  Distance<R>(o, rows);
  Split<R>(o, rows);
  Nodes<R>(o, rows);
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void Knobs(const Options& o, Report* report) {
  std::vector<Row> rows;
  switch (o.real) {
    case Real::kFloat:
      KnobsOf<float>(o, &rows);
      break;
    case Real::kDouble:
      KnobsOf<double>(o, &rows);
      break;
    case Real::kFixed:
      KnobsOf<Fixed>(o, &rows);
      break;
  }
  // Pareto fronts per knob, the table, the CSV and the plot.
  std::vector<PlotPanel> panels;
  for (size_t i = 0; i < rows.size();) {
    size_t j = i;
    PlotPanel panel;
    panel.title = rows[i].knob;
    panel.x_unit = "cost: " + rows[i].cost_unit;
    panel.y_unit = "error: " + rows[i].error_unit;
    while (j < rows.size() && rows[j].knob == rows[i].knob) {
      panel.points.push_back({rows[j].setting, rows[j].cost, rows[j].error, false});
      ++j;
    }
    ParetoFront(&panel.points);
    for (size_t k = i; k < j; ++k) rows[k].pareto = panel.points[k - i].pareto;
    panels.push_back(panel);
    i = j;
  }
  report->csv =
      "knob,setting,cost,cost_unit,error,error_unit,pareto,error2_name,error2,error2_unit,"
      "error3_name,error3,error3_unit,error4_name,error4,error4_unit,error5_name,error5,"
      "error5_unit\n";
  std::string knob;
  Table* table = nullptr;
  std::vector<std::unique_ptr<Table>> tables;
  std::vector<std::string> titles;
  for (const Row& r : rows) {
    std::string line = CsvField(r.knob) + "," + CsvField(r.setting) + Fmt(",%.6g,", r.cost) +
                       CsvField(r.cost_unit) + Fmt(",%.6g,", r.error) + CsvField(r.error_unit) +
                       (r.pareto ? ",yes" : ",no");
    for (size_t k = 0; k < 4; ++k) {
      if (k < r.extras.size()) {
        line += "," + CsvField(r.extras[k].name) + Fmt(",%.6g,", r.extras[k].value) +
                CsvField(r.extras[k].unit);
      } else {
        line += ",,,";
      }
    }
    report->csv += line + "\n";
    if (r.knob != knob) {
      knob = r.knob;
      std::vector<std::string> header = {"setting", r.cost_unit, r.error_unit, "Pareto"};
      for (const Extra& e : r.extras) header.push_back(e.name + " (" + e.unit + ")");
      tables.emplace_back(new Table(header));
      titles.push_back(r.knob);
      table = tables.back().get();
    }
    std::vector<std::string> cells = {r.setting, Fmt("%.4g", r.cost), Fmt("%.4g", r.error),
                                      r.pareto ? "yes" : ""};
    for (const Extra& e : r.extras) cells.push_back(Fmt("%.4g", e.value));
    table->Add(cells);
  }
  const char* real = RealText(o.real);
  for (size_t i = 0; i < tables.size(); ++i) {
    std::printf(
        "\n### knobs: %s (%s; cost: %d interleaved rounds, each step's median over them)\n\n%s",
        titles[i].c_str(), real, RoundsOf(o), tables[i]->Markdown().c_str());
    if (titles[i] == "corners A") {
      std::printf(
          "\nThe split error's floor for many corners (the corner rule counts a "
          "fraction of the ring's perimeter, not of its area): %.2f %%.\n",
          SplitErrorLimit() * 100.0);
    }
  }
  report->svg = ParetoSvg(std::string("Shizuku quality knobs: cost against error (") + real + ", " +
                              MachineLine() + ")",
                          panels, 3);
}

}  // namespace bench
}  // namespace shizuku
