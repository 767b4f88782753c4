// The Pareto plot of `shizuku-bench knobs` (bench_svg.h).
#include "platform/bench/bench_svg.h"

#include <algorithm>
#include <cmath>

#include "platform/bench/bench_common.h"

namespace shizuku {
namespace bench {
namespace {

constexpr double kPanelW = 400, kPanelH = 300;
constexpr double kLeft = 64, kRight = 16, kTop = 30, kBottom = 44;  // plot margins in a panel

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}

/// "Nice" linear ticks covering [lo, hi].
std::vector<double> LinearTicks(double lo, double hi) {
  const double span = hi - lo > 0 ? hi - lo : 1;
  const double raw = span / 4;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-6; v += step) {
    t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  }
  return t;
}

/// A tick's text with as many decimals as the tick step needs (`step` 0: a log axis).
std::string TickText(double v, double step) {
  const double a = std::fabs(v);
  if (a == 0) return "0";
  if (step <= 0) return a >= 1e4 || a < 1e-3 ? Fmt("%.0e", v) : Fmt("%g", v);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return Fmt("%.*f", decimals, v);
}

/// One axis: a linear range from 0 (or from the data's low end) or a log range by decades.
struct Axis {
  bool log = false;
  double lo = 0, hi = 1;

  static Axis For(const std::vector<double>& values, bool from_zero) {
    Axis a;
    double mn = 1e300, mx = -1e300, min_pos = 1e300;
    for (double v : values) {
      mn = std::min(mn, v);
      mx = std::max(mx, v);
      if (v > 0) min_pos = std::min(min_pos, v);
    }
    if (values.empty()) return a;
    if (mx > 0 && min_pos < 1e300 && mx / min_pos > 30) {
      a.log = true;
      a.lo = std::pow(10.0, std::floor(std::log10(min_pos)));
      a.hi = std::pow(10.0, std::ceil(std::log10(mx)));
      if (a.hi <= a.lo) a.hi = a.lo * 10;
      return a;
    }
    const double pad = (mx - mn) * 0.08 + (mx == mn ? std::fabs(mx) * 0.1 + 1e-9 : 0);
    a.lo = from_zero && mn >= 0 ? 0.0 : mn - pad;
    a.hi = mx + pad;
    return a;
  }
  /// 0..1 along the axis (values at or below 0 on a log axis go to its low end).
  double Frac(double v) const {
    if (log) {
      if (v <= lo) return 0;
      return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    }
    return (v - lo) / (hi - lo);
  }
  std::vector<double> Ticks() const {
    if (!log) return LinearTicks(lo, hi);
    std::vector<double> t;
    for (double v = lo; v <= hi * 1.0001; v *= 10) t.push_back(v);
    return t;
  }
};

std::string Panel(const PlotPanel& p, double ox, double oy) {
  std::vector<double> xs, ys;
  for (const PlotPoint& q : p.points) {
    xs.push_back(q.cost);
    ys.push_back(q.error);
  }
  const Axis ax = Axis::For(xs, false), ay = Axis::For(ys, true);
  const double x0 = ox + kLeft, x1 = ox + kPanelW - kRight, y0 = oy + kPanelH - kBottom,
               y1 = oy + kTop;
  auto X = [&](double v) { return x0 + (x1 - x0) * ax.Frac(v); };
  auto Y = [&](double v) { return y0 - (y0 - y1) * ay.Frac(v); };
  std::string s;
  s +=
      Fmt("<g>\n<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='white' "
          "stroke='#bbb'/>\n",
          x0, y1, x1 - x0, y0 - y1);
  s += "<text x='" + Fmt("%.1f", ox + kPanelW / 2) + "' y='" + Fmt("%.1f", oy + 18) +
       "' text-anchor='middle' font-weight='bold'>" + Escape(p.title) + "</text>\n";
  const std::vector<double> xt = ax.Ticks(), yt = ay.Ticks();
  const double xstep = !ax.log && xt.size() > 1 ? xt[1] - xt[0] : 0;
  const double ystep = !ay.log && yt.size() > 1 ? yt[1] - yt[0] : 0;
  for (double t : xt) {
    if (t < ax.lo - 1e-12 || t > ax.hi + 1e-12) continue;
    s += Fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#eee'/>", X(t), y0, X(t), y1);
    s += Fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='10'>", X(t), y0 + 13) +
         TickText(t, xstep) + "</text>\n";
  }
  for (double t : yt) {
    if (t < ay.lo - 1e-12 || t > ay.hi + 1e-12) continue;
    s += Fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#eee'/>", x0, Y(t), x1, Y(t));
    s += Fmt("<text x='%.1f' y='%.1f' text-anchor='end' font-size='10'>", x0 - 4, Y(t) + 3) +
         TickText(t, ystep) + "</text>\n";
  }
  s += Fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='11'>", (x0 + x1) / 2, y0 + 30) +
       Escape(p.x_unit) + "</text>\n";
  s += Fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='11' "
           "transform='rotate(-90 %.1f %.1f)'>",
           ox + 14, (y0 + y1) / 2, ox + 14, (y0 + y1) / 2) +
       Escape(p.y_unit) + (ay.log ? " (log)" : "") + "</text>\n";
  // The front, in order of cost.
  std::vector<const PlotPoint*> front;
  for (const PlotPoint& q : p.points)
    if (q.pareto) front.push_back(&q);
  std::sort(front.begin(), front.end(),
            [](const PlotPoint* a, const PlotPoint* b) { return a->cost < b->cost; });
  if (front.size() > 1) {
    s += "<polyline fill='none' stroke='#d62728' stroke-width='1.5' points='";
    for (const PlotPoint* q : front) s += Fmt("%.1f,%.1f ", X(q->cost), Y(q->error));
    s += "'/>\n";
  }
  // Labels beside their points: the first of a few places around the point that overlaps
  // neither a label already placed nor another point (boxes estimated at 6 px a character).
  struct Box {
    double x0, y0, x1, y1;
  };
  auto overlaps = [](const Box& a, const Box& b) {
    return !(a.x1 < b.x0 || a.x0 > b.x1 || a.y1 < b.y0 || a.y0 > b.y1);
  };
  std::vector<Box> taken;
  for (const PlotPoint& q : p.points) {
    const double cx = X(q.cost), cy = Y(q.error);
    taken.push_back({cx - 4, cy - 4, cx + 4, cy + 4});
    s += q.pareto ? Fmt("<circle cx='%.1f' cy='%.1f' r='4' fill='#d62728'/>", cx, cy)
                  : Fmt("<circle cx='%.1f' cy='%.1f' r='4' fill='white' stroke='#555'/>", cx, cy);
  }
  for (const PlotPoint& q : p.points) {
    const double cx = X(q.cost), cy = Y(q.error);
    const double w = 6.0 * static_cast<double>(q.label.size());
    const double right = cx + 6, left = cx - 6 - w;
    const double places[][2] = {{right, cy - 5},  {right, cy + 13}, {left, cy - 5},
                                {left, cy + 13},  {right, cy - 18}, {left, cy - 18},
                                {right, cy + 26}, {left, cy + 26}};
    double lx = right, ly = cy - 5;
    for (const auto& pl : places) {
      const Box b{pl[0], pl[1] - 9, pl[0] + w, pl[1]};
      if (b.x1 > x1 || b.x0 < x0 || b.y0 < y1) continue;  // keep it inside the plot
      bool clear = true;
      for (const Box& o : taken) clear = clear && !overlaps(b, o);
      if (clear) {
        lx = pl[0];
        ly = pl[1];
        break;
      }
    }
    taken.push_back({lx, ly - 9, lx + w, ly});
    s += Fmt("<text x='%.1f' y='%.1f' font-size='10' fill='#333'>", lx, ly) + Escape(q.label) +
         "</text>\n";
  }
  s += "</g>\n";
  return s;
}

}  // namespace

void ParetoFront(std::vector<PlotPoint>* points) {
  for (PlotPoint& a : *points) {
    a.pareto = true;
    for (const PlotPoint& b : *points) {
      if (&a == &b) continue;
      const bool no_worse = b.cost <= a.cost && b.error <= a.error;
      const bool better = b.cost < a.cost || b.error < a.error;
      if (no_worse && better) {
        a.pareto = false;
        break;
      }
    }
  }
}

std::string ParetoSvg(const std::string& title, const std::vector<PlotPanel>& panels, int columns) {
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const double w = kPanelW * columns, h = kPanelH * rows + 60;
  std::string s =
      Fmt("<?xml version='1.0' encoding='UTF-8'?>\n"
          "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' "
          "viewBox='0 0 %.0f %.0f' font-family='sans-serif' font-size='12'>\n",
          w, h, w, h);
  s += Fmt("<rect width='%.0f' height='%.0f' fill='#fafafa'/>\n", w, h);
  s += "<text x='" + Fmt("%.0f", w / 2) + "' y='22' text-anchor='middle' font-size='15'>" +
       Escape(title) + "</text>\n";
  s +=
      Fmt("<text x='%.0f' y='40' text-anchor='middle' font-size='11' fill='#555'>lower left is "
          "better; filled red points joined by the line: the Pareto front (not beaten in both "
          "cost and error); hollow: dominated</text>\n",
          w / 2);
  for (size_t i = 0; i < panels.size(); ++i) {
    const double ox = kPanelW * static_cast<double>(static_cast<int>(i) % columns);
    const double oy = 50 + kPanelH * static_cast<double>(static_cast<int>(i) / columns);
    s += Panel(panels[i], ox, oy);
  }
  s += "</svg>\n";
  return s;
}

}  // namespace bench
}  // namespace shizuku
