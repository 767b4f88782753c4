// The Pareto plot of `shizuku-bench knobs` and the curve figure of `chemistry` (bench_svg.h).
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

/// Where a panel's plot lies on the page, and its two axes.
struct Frame {
  Axis ax, ay;
  double x0, x1, y0, y1;  ///< left, right, bottom, top, px
  double X(double v) const { return x0 + (x1 - x0) * ax.Frac(v); }
  double Y(double v) const { return y0 - (y0 - y1) * ay.Frac(v); }
};

/// The plot's white box, the panel's title above it, the ticks with their grid lines and
/// the two axis labels.
std::string FrameSvg(const Frame& f, const std::string& title, const std::string& x_unit,
                     const std::string& y_unit, double ox, double oy, double panel_w) {
  std::string s;
  s +=
      Fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='white' "
          "stroke='#bbb'/>\n",
          f.x0, f.y1, f.x1 - f.x0, f.y0 - f.y1);
  s += "<text x='" + Fmt("%.1f", ox + panel_w / 2) + "' y='" + Fmt("%.1f", oy + 18) +
       "' text-anchor='middle' font-weight='bold'>" + Escape(title) + "</text>\n";
  const std::vector<double> xt = f.ax.Ticks(), yt = f.ay.Ticks();
  const double xstep = !f.ax.log && xt.size() > 1 ? xt[1] - xt[0] : 0;
  const double ystep = !f.ay.log && yt.size() > 1 ? yt[1] - yt[0] : 0;
  for (double t : xt) {
    if (t < f.ax.lo - 1e-12 || t > f.ax.hi + 1e-12) continue;
    s += Fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#eee'/>", f.X(t), f.y0, f.X(t),
             f.y1);
    s += Fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='10'>", f.X(t), f.y0 + 13) +
         TickText(t, xstep) + "</text>\n";
  }
  for (double t : yt) {
    if (t < f.ay.lo - 1e-12 || t > f.ay.hi + 1e-12) continue;
    s += Fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#eee'/>", f.x0, f.Y(t), f.x1,
             f.Y(t));
    s += Fmt("<text x='%.1f' y='%.1f' text-anchor='end' font-size='10'>", f.x0 - 4, f.Y(t) + 3) +
         TickText(t, ystep) + "</text>\n";
  }
  s += Fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='11'>", (f.x0 + f.x1) / 2,
           f.y0 + 30) +
       Escape(x_unit) + "</text>\n";
  s += Fmt("<text x='%.1f' y='%.1f' text-anchor='middle' font-size='11' "
           "transform='rotate(-90 %.1f %.1f)'>",
           ox + 14, (f.y0 + f.y1) / 2, ox + 14, (f.y0 + f.y1) / 2) +
       Escape(y_unit) + (f.ay.log ? " (log)" : "") + "</text>\n";
  return s;
}

std::string Panel(const PlotPanel& p, double ox, double oy) {
  std::vector<double> xs, ys;
  for (const PlotPoint& q : p.points) {
    xs.push_back(q.cost);
    ys.push_back(q.error);
  }
  const Frame f{Axis::For(xs, false),  Axis::For(ys, true),    ox + kLeft,
                ox + kPanelW - kRight, oy + kPanelH - kBottom, oy + kTop};
  const double x0 = f.x0, x1 = f.x1, y1 = f.y1;
  auto X = [&](double v) { return f.X(v); };
  auto Y = [&](double v) { return f.Y(v); };
  std::string s = "<g>\n" + FrameSvg(f, p.title, p.x_unit, p.y_unit, ox, oy, kPanelW);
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

constexpr double kCurveW = 560, kCurveH = 420;  // a curve figure's panel

std::string CurvePanelSvg(const CurvePanel& p, double ox, double oy, int index) {
  Axis ax, ay;
  ax.lo = p.x_lo, ax.hi = p.x_hi, ay.lo = p.y_lo, ay.hi = p.y_hi;
  const Frame f{ax, ay, ox + kLeft, ox + kCurveW - kRight, oy + kCurveH - kBottom, oy + kTop};
  std::string s = "<g>\n" + FrameSvg(f, p.title, p.x_unit, p.y_unit, ox, oy, kCurveW);
  for (size_t b = 0; b < p.bands.size(); ++b) {
    const CurveBand& band = p.bands[b];
    const std::string id = Fmt("band%d_%zu", index, b);
    s +=
        Fmt("<defs><linearGradient id='%s' x1='0' y1='1' x2='0' y2='0'>"
            "<stop offset='0' stop-color='%s'/><stop offset='1' stop-color='%s'/>"
            "</linearGradient></defs>\n",
            id.c_str(), band.color_low.c_str(), band.color_high.c_str());
    const double top = f.Y(band.y1), bottom = f.Y(band.y0);
    s +=
        Fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='url(#%s)' "
            "opacity='0.45'/>\n",
            f.x0, top, f.x1 - f.x0, bottom - top, id.c_str());
    s += Fmt("<text x='%.1f' y='%.1f' font-size='10' fill='#444'>", f.x0 + 4, top + 11) +
         Escape(band.label) + "</text>\n";
  }
  for (const CurveMark& m : p.marks) {
    s +=
        Fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#555' "
            "stroke-dasharray='4 3'/>\n",
            f.X(m.x), f.y0, f.X(m.x), f.y1);
    s += Fmt("<text x='%.1f' y='%.1f' text-anchor='end' font-size='10' fill='#333'>", f.X(m.x) - 3,
             f.y0 - 6) +
         Escape(m.label) + "</text>\n";
  }
  auto circle = [](double x, double y, const CurveSeries& c) {
    return c.filled ? Fmt("<circle cx='%.1f' cy='%.1f' r='%.1f' fill='%s'/>", x, y, c.size,
                          c.color.c_str())
                    : Fmt("<circle cx='%.1f' cy='%.1f' r='%.1f' fill='none' stroke='%s'/>", x, y,
                          c.size, c.color.c_str());
  };
  for (const CurveSeries& c : p.series) {
    if (c.line) {
      s += "<polyline fill='none' stroke='" + c.color +
           Fmt("' stroke-width='%.1f' points='", c.size);
      for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i)
        s += Fmt("%.1f,%.1f ", f.X(c.x[i]), f.Y(c.y[i]));
      s += "'/>\n";
    } else {
      for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i)
        s += circle(f.X(c.x[i]), f.Y(c.y[i]), c);
      s += "\n";
    }
  }
  // The legend, top left inside the plot (a curve that rises leaves it empty).
  double width = 0;
  for (const CurveSeries& c : p.series)
    width = std::max(width, 6.0 * static_cast<double>(c.label.size()));
  const double lx = f.x0 + 8;
  double ly = f.y1 + 16;
  s += Fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='white' opacity='0.85'/>\n",
           lx - 4, ly - 12, width + 34, 14.0 * static_cast<double>(p.series.size()) + 6);
  for (const CurveSeries& c : p.series) {
    s += c.line ? Fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='%s' "
                      "stroke-width='%.1f'/>",
                      lx, ly - 4, lx + 16, ly - 4, c.color.c_str(), c.size)
                : circle(lx + 8, ly - 4, c);
    s +=
        Fmt("<text x='%.1f' y='%.1f' font-size='10'>", lx + 22, ly) + Escape(c.label) + "</text>\n";
    ly += 14;
  }
  s += "</g>\n";
  return s;
}

std::string SvgHeader(double w, double h, const std::string& title) {
  std::string s =
      Fmt("<?xml version='1.0' encoding='UTF-8'?>\n"
          "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' "
          "viewBox='0 0 %.0f %.0f' font-family='sans-serif' font-size='12'>\n",
          w, h, w, h);
  s += Fmt("<rect width='%.0f' height='%.0f' fill='#fafafa'/>\n", w, h);
  s += "<text x='" + Fmt("%.0f", w / 2) + "' y='22' text-anchor='middle' font-size='15'>" +
       Escape(title) + "</text>\n";
  return s;
}

}  // namespace

std::string CurveSvg(const std::string& title, const std::string& note,
                     const std::vector<CurvePanel>& panels, int columns) {
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const double w = kCurveW * columns, h = kCurveH * rows + 60;
  std::string s = SvgHeader(w, h, title);
  s += Fmt("<text x='%.0f' y='40' text-anchor='middle' font-size='11' fill='#555'>", w / 2) +
       Escape(note) + "</text>\n";
  for (size_t i = 0; i < panels.size(); ++i) {
    const double ox = kCurveW * static_cast<double>(static_cast<int>(i) % columns);
    const double oy = 50 + kCurveH * static_cast<double>(static_cast<int>(i) / columns);
    s += CurvePanelSvg(panels[i], ox, oy, static_cast<int>(i));
  }
  s += "</svg>\n";
  return s;
}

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
  std::string s = SvgHeader(w, h, title);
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
